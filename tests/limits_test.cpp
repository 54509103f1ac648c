// Every count flag's maximum, in one table.
#include "armkin/experiments/limits.hpp"

#include <gtest/gtest.h>

#include "armkin/error.hpp"

namespace armkin::experiments {
namespace {

TEST(Limits, CheckCount) {
  EXPECT_NO_THROW(check_count("--poses", 1, kMaxPoses));
  EXPECT_NO_THROW(check_count("--poses", kMaxPoses, kMaxPoses));
  try {
    check_count("--poses", kMaxPoses + 1LL, kMaxPoses);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--poses must be from 1 to 1000000, got 1000001");
  }
  EXPECT_THROW(check_count("--targets", 0, kMaxIkTargets), InputError);
  EXPECT_THROW(check_count("--targets", -5, kMaxIkTargets), InputError);
}

TEST(Limits, BoundsAreOrdered) {
  // The physics and the sweep run a pose many times over: their bounds are the tighter ones.
  EXPECT_LT(kMaxSettleTargets, kMaxIkTargets);
  EXPECT_LT(kMaxSweepPoses, kMaxPoses);
  EXPECT_GE(kMaxEpsSteps, 25);  // --fine's grid fits
}

}  // namespace
}  // namespace armkin::experiments
