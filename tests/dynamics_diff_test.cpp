// The dynamics-diff experiment: armkin's inverse dynamics against mj_rne through the experiment
// layer, on the SO-101, arm6, a chain to the upper arm and the reference model with meshes.
#include "armkin/experiments/dynamics_diff.hpp"

#include <gtest/gtest.h>

#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

// The acceptance bounds of issue 41, relative to max(1 N m, the pose's largest torque).
constexpr double kGravityRelative = 1e-12, kRneRelative = 1e-11;

ChainSpec to_site(const std::string& site) {
  ChainSpec spec;
  spec.site = site;
  return spec;
}

DynamicsDiffResult run(const std::string& model, const ChainSpec& spec, int poses, uint64_t seed = 1) {
  DynamicsDiffConfig c;
  c.model = model;
  c.chain = spec;
  c.poses = poses;
  c.seed = seed;
  return run_dynamics_diff(c);
}

void expect_within_bounds(const DynamicsDiffResult& r) {
  EXPECT_LE(r.worst_gravity_relative, kGravityRelative) << r.run.model;
  EXPECT_LE(r.worst_rne_relative, kRneRelative) << r.run.model;
  EXPECT_LE(r.worst_gravity_nm, r.worst_gravity_relative * 1e6);  // a gap over a scale >= 1 N m
  EXPECT_GE(r.worst_gravity_pose, 0);
  EXPECT_GE(r.worst_rne_relative_pose, 0);
  EXPECT_EQ(r.first_divergence, "");
  EXPECT_EQ(r.per_body.size(), r.run.joints.size());
}

TEST(DynamicsDiff, So101WithinTheBounds) {
  const DynamicsDiffResult r = run("", {}, 2000);
  expect_within_bounds(r);
  EXPECT_EQ(r.run.count, 2000);
  // The torques are real ones: the shoulder lift holds the arm against gravity.
  double largest = 0;
  for (const auto& f : r.per_body) largest = std::max(largest, std::abs(f.mujoco));
  EXPECT_GT(largest, 0.05);
  EXPECT_EQ(r.per_body[1].joint, "shoulder_lift");
  EXPECT_EQ(r.per_body[1].body, "upper_arm");
}

TEST(DynamicsDiff, OtherArmsAndChainsWithinTheBounds) {
  expect_within_bounds(run(test::arm6(), to_site("tool"), 500));
  ChainSpec upper;
  upper.body = "upper_arm";
  expect_within_bounds(run("", upper, 500));
  expect_within_bounds(run(test::write_temp_xml(test::trap_model_xml(11)), to_site("tip"), 300));
}

TEST(DynamicsDiff, ReferenceModelWithMeshes) {
  if (test::reference_so101().empty()) ARMKIN_MISSING("reference model not present");
  expect_within_bounds(run(test::reference_so101(), {}, 500));
}

TEST(DynamicsDiff, SameSeedSameAnswer) {
  const DynamicsDiffResult a = run("", {}, 100, 7), b = run("", {}, 100, 7);
  EXPECT_EQ(a.worst_rne_nm, b.worst_rne_nm);
  EXPECT_EQ(a.worst_rne_pose, b.worst_rne_pose);
  EXPECT_EQ(a.per_body[0].ours, b.per_body[0].ours);
}

TEST(DynamicsDiff, RefusesBadCounts) {
  for (int poses : {0, -1, kMaxPoses + 1}) {
    try {
      run("", {}, poses);
      ADD_FAILURE() << poses;
    } catch (const ParamError& e) {
      EXPECT_NE(std::string(e.what()).find("poses must be from 1 to"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace armkin::experiments
