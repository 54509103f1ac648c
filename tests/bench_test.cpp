// The bench experiment: every figure measured and positive on a tiny budget, the inputs recorded,
// bad counts rejected. No timing is asserted.
#include "armkin/experiments/bench.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "armkin/error.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

TEST(Bench, QuickRunMeasuresEverything) {
  BenchConfig c = BenchConfig::quick();
  c.seed = 7;
  const BenchResult r = run_bench(c);
  EXPECT_EQ(r.run.seed, 7u);
  EXPECT_EQ(r.dof, 5);
  EXPECT_EQ(r.run.end_frame, "gripperframe");
  EXPECT_EQ(r.run.count, c.poses);
  for (double x : {r.fk_ns, r.fk_all_frames_ns, r.fk_jacobian_ns, r.fk_mujoco_kernel_ns, r.ik_us, r.ik_dls_us,
                   r.mj_kinematics_ns, r.mj_jacobian_ns, r.batch_fk_poses_per_s_1, r.batch_fk_poses_per_s_2})
    EXPECT_GT(x, 0);
  EXPECT_TRUE(r.fk_simd == "avx2" || r.fk_simd == "baseline") << r.fk_simd;
  EXPECT_TRUE(r.batch_fk_simd == "avx512" || r.batch_fk_simd == "avx2" || r.batch_fk_simd == "baseline")
      << r.batch_fk_simd;
  // The IK targets are reachable end-frame positions: the default solver gets them all.
  EXPECT_EQ(r.ik_solved_fraction, 1.0);
  if (r.kdl_available) {
    for (double x : {r.kdl_fk_ns, r.kdl_jacobian_ns, r.kdl_lma_us}) EXPECT_GT(x, 0);
    // A fraction of whole targets, and KDL's LMA solves most of them (7 of 8 here).
    const double solved = r.kdl_lma_solved_fraction * c.targets;
    EXPECT_EQ(solved, std::round(solved));
    EXPECT_GE(solved, c.targets / 2);
    EXPECT_LE(solved, c.targets);
  } else {
    EXPECT_TRUE(std::isnan(r.kdl_fk_ns));
  }
}

// The ratios are "how many times faster armkin is": the peer's time over ours, each the right pair.
TEST(Bench, RatiosDivideThePeerByArmkin) {
  BenchResult r;
  r.fk_ns = 40;
  r.fk_jacobian_ns = 50;
  r.ik_us = 2;
  r.mj_kinematics_ns = 1000;
  r.kdl_fk_ns = 500;
  r.mj_jacobian_ns = 1200;
  r.kdl_jacobian_ns = 1250;
  r.kdl_lma_us = 30;
  EXPECT_EQ(r.fk_vs_mj(), 25);
  EXPECT_EQ(r.fk_vs_kdl(), 12.5);
  EXPECT_EQ(r.jacobian_vs_mj(), 24);
  EXPECT_EQ(r.jacobian_vs_kdl(), 25);
  EXPECT_EQ(r.ik_vs_kdl_lma(), 15);
}

TEST(Bench, BadCountsAreInputErrors) {
  BenchConfig c = BenchConfig::quick();
  c.poses = 0;
  EXPECT_THROW(run_bench(c), InputError);
  c = BenchConfig::quick();
  c.targets = -1;
  EXPECT_THROW(run_bench(c), InputError);
}

}  // namespace
}  // namespace armkin::experiments
