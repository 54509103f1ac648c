// The IK experiments: the batch's counts, the usable search (no returned solution penetrates the
// floor), one target with and without a direction, and bad input.
#include "armkin/experiments/ik.hpp"

#include <gtest/gtest.h>

#include "armkin/mujoco/collision.hpp"
#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

TEST(IkExperiment, BatchCountsAndPerTargetRecords) {
  IkBatchConfig cfg;
  cfg.targets = 200;
  const IkBatchResult r = run_ik_batch(cfg);
  EXPECT_EQ(r.run.count, 200);
  EXPECT_EQ(r.solved, 200);
  EXPECT_LE(r.median_iterations, 8);
  EXPECT_LE(r.worst_residual_m, 1e-9);
  // About a quarter of FK-made targets are underground (the lesson: 49 of 200).
  EXPECT_GT(r.below_floor, 30);
  EXPECT_LT(r.below_floor, 70);
  ASSERT_EQ(r.iterations.size(), 200u);
  ASSERT_EQ(r.q.size(), 200u);
  int below = 0;
  for (int k = 0; k < 200; ++k) below += r.target[k][2] < 0;
  EXPECT_EQ(below, r.below_floor);
  // Deterministic: the same seed, the same answers.
  const IkBatchResult again = run_ik_batch(cfg);
  EXPECT_EQ(again.iterations, r.iterations);
  EXPECT_EQ(again.q, r.q);
}

TEST(IkExperiment, DlsBatchMatchesTheLesson) {
  IkBatchConfig cfg;
  cfg.method = IkMethod::kDls;
  const IkBatchResult r = run_ik_batch(cfg);
  EXPECT_GE(r.solved, 195);
  EXPECT_LE(r.worst_residual_m, 1e-4);
  EXPECT_EQ(r.tolerance_m, 1e-4);
}

TEST(IkExperiment, UsableSolutionsNeverPenetrateTheFloor) {
  IkBatchConfig cfg;
  cfg.targets = 100;
  cfg.usable = true;
  const IkBatchResult r = run_ik_batch(cfg);
  EXPECT_TRUE(r.usable_checked);
  EXPECT_GT(r.usable, 0);
  EXPECT_LE(r.usable, r.run.count - r.below_floor);
  // Re-check every usable solution with a fresh floor check, independently of the solver.
  mj::Arm arm = mj::load_arm("", ChainSpec{});
  mj::FloorCheck fc(arm.model.get(), arm.chain);
  FkWorkspace fk(arm.chain);
  int usable = 0;
  for (int k = 0; k < r.run.count; ++k) {
    if (r.is_below_floor[k]) {
      EXPECT_FALSE(r.is_usable[k]);
    }
    if (!r.is_usable[k]) continue;
    ++usable;
    EXPECT_EQ(mj::floor_contact(fc, r.q[k].data()).contacts, 0) << "target " << k;
    forward_kinematics(arm.chain, r.q[k].data(), fk);
    EXPECT_LE(norm(sub(fk.p_WE, r.target[k])), 1e-9);
  }
  EXPECT_EQ(usable, r.usable);
}

TEST(IkExperiment, SingleTargetWithDirection) {
  mj::Arm arm = mj::load_arm("", ChainSpec{});
  FkWorkspace fk(arm.chain);
  const std::vector<double> q{0.4, -0.3, 0.6, 0.5, -0.2};
  forward_kinematics(arm.chain, q.data(), fk);
  IkSingleConfig cfg;
  cfg.target = fk.p_WE;
  cfg.direction = IkDirection{0, {fk.R_WE[0], fk.R_WE[3], fk.R_WE[6]}};
  const IkSingleResult r = run_ik_single(cfg);
  EXPECT_EQ(r.ik.status, IkStatus::kSolved);
  EXPECT_LE(norm(sub(r.p_WE, cfg.target)), 1e-9);
  EXPECT_NEAR(dot(r.axis_W, cfg.direction->direction_W), 1.0, 1e-12);
}

TEST(IkExperiment, SingleTargetBelowTheFloorHasNoUsableSolution) {
  IkSingleConfig cfg;
  cfg.target = {0.2, 0.05, -0.01};
  cfg.usable = true;
  const IkSingleResult r = run_ik_single(cfg);
  EXPECT_TRUE(r.below_floor);
  EXPECT_EQ(r.ik.status, IkStatus::kUnreachable);
  cfg.usable = false;
  EXPECT_EQ(run_ik_single(cfg).ik.status, IkStatus::kSolved);  // reachable, though
}

TEST(IkExperiment, BadInput) {
  IkSingleConfig cfg;
  cfg.target = {0.2, 0.0, 0.1};
  cfg.from = {0.0, 0.0};
  EXPECT_THROW(run_ik_single(cfg), InputError);
  cfg.from = {0.0, 5.0, 0.0, 0.0, 0.0};
  try {
    run_ik_single(cfg);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shoulder_lift"), std::string::npos) << e.what();
  }
  cfg.from.clear();
  cfg.direction = IkDirection{2, {0, 0, 0}};
  EXPECT_THROW(run_ik_single(cfg), InputError);
  cfg.direction = IkDirection{3, {0, 0, 1}};
  EXPECT_THROW(run_ik_single(cfg), InputError);
  cfg.direction.reset();
  cfg.target = {std::nan(""), 0, 0};
  EXPECT_THROW(run_ik_single(cfg), InputError);
  IkBatchConfig b;
  b.targets = 0;
  EXPECT_THROW(run_ik_batch(b), InputError);
}

}  // namespace
}  // namespace armkin::experiments
