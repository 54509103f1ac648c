// The frame numbers two KinematicArrays must share bit for bit: the tests' one comparison of a
// model read two ways (text against compiled, edited against fresh).
#pragma once

#include <gtest/gtest.h>

#include "armkin/chain.hpp"

namespace armkin::test {

// Every offset, axis, limit flag and qpos0 exactly; the joint ranges within range_tol (a compiler
// may convert degrees to radians by another rounding).
inline void expect_same_frames(const KinematicArrays& a, const KinematicArrays& b, double range_tol = 0) {
  EXPECT_EQ(a.body_pos, b.body_pos);
  EXPECT_EQ(a.body_quat, b.body_quat);
  EXPECT_EQ(a.jnt_axis, b.jnt_axis);
  EXPECT_EQ(a.jnt_pos, b.jnt_pos);
  EXPECT_EQ(a.jnt_limited, b.jnt_limited);
  EXPECT_EQ(a.qpos0, b.qpos0);
  EXPECT_EQ(a.site_pos, b.site_pos);
  EXPECT_EQ(a.site_quat, b.site_quat);
  ASSERT_EQ(a.jnt_range.size(), b.jnt_range.size());
  for (size_t i = 0; i < a.jnt_range.size(); ++i) EXPECT_NEAR(a.jnt_range[i], b.jnt_range[i], range_tol) << i;
}

}  // namespace armkin::test
