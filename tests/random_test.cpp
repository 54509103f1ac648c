#include "armkin/random.hpp"

#include <gtest/gtest.h>

#include <set>

namespace armkin {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Rng, UniformStaysInRangeAndCoversIt) {
  Rng rng(1);
  double lo = 1, hi = 0, sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
  EXPECT_NEAR(sum / n, 0.5, 0.01);
}

Chain two_joint_chain() {
  Chain c;
  c.bodies.push_back({"a", 1, {0, 0, 0}, {1, 0, 0, 0}, 0, 2});
  ChainJoint limited;
  limited.name = "limited";
  limited.limited = true;
  limited.lower = -0.5;
  limited.upper = 0.25;
  limited.coord = 0;
  ChainJoint free_hinge;
  free_hinge.name = "unlimited";
  free_hinge.coord = 1;
  c.joints = {limited, free_hinge};
  c.coord_joint = {0, 1};
  return c;
}

TEST(SampleQ, LimitedWithinRangeUnlimitedWithinPi) {
  const Chain c = two_joint_chain();
  Rng rng(7);
  double q[2];
  double seen_hi = -10;
  for (int i = 0; i < 10000; ++i) {
    sample_q(c, rng, q);
    ASSERT_GE(q[0], -0.5);
    ASSERT_LT(q[0], 0.25);
    ASSERT_GE(q[1], -3.1415926535897932);
    ASSERT_LT(q[1], 3.1415926535897932);
    seen_hi = std::max(seen_hi, q[1]);
  }
  EXPECT_GT(seen_hi, 3.1);
  EXPECT_TRUE(std::isinf(limit_range(c, 1).upper));
}

}  // namespace
}  // namespace armkin
