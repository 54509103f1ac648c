// The settle experiment, the kp sweep and the ladder, end to end through the library. The issue's
// acceptance figures are asserted on the full 200 targets in optimised builds; a debug build
// (Debug + sanitizers in CI, about 10x slower) runs the same checks on fewer targets.
#include "armkin/experiments/settle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/mujoco/model.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

#ifdef NDEBUG
constexpr int kTargets = 200;
#else
constexpr int kTargets = 24;
#endif

SettleConfig config(const std::string& model = "") {
  SettleConfig c;
  c.model = model;
  c.targets = kTargets;
  return c;
}

// The default run, computed once for the tests that compare against it.
const SettleResult& baseline() {
  static const SettleResult r = run_settle(config());
  return r;
}

TEST(Settle, EmbeddedSo101Acceptance) {
  const SettleResult& r = baseline();
  EXPECT_EQ(r.run.count, kTargets);
  EXPECT_EQ(r.solved, kTargets);
  EXPECT_EQ(r.kp, 998.22);
  EXPECT_EQ(r.steps, 400);
  EXPECT_EQ(r.warnings, 0) << r.first_warning;
  EXPECT_EQ(r.free.poses + r.contact.poses + r.self_contact.poses + r.unsettled, r.solved);
  // Free space: the servo's standing error against gravity, a fifth of a millimetre.
  EXPECT_GE(r.free.median_gap_m, 0.05e-3);
  EXPECT_LE(r.free.median_gap_m, 1e-3);
  EXPECT_GT(r.free.poses, kTargets / 2);
  // Pressed into the floor: centimetres.
  EXPECT_GT(r.contact.median_gap_m, 10e-3);
  EXPECT_GT(r.contact.poses, kTargets / 10);
  // The prediction (gravity bias / kp through the Jacobian).
  EXPECT_GE(r.predicted_over_measured, 0.7);
  EXPECT_LE(r.predicted_over_measured, 1.3);
  EXPECT_GT(r.friction_band_median_m, 0);
  EXPECT_LT(r.friction_band_median_m, r.free.median_gap_m);
  EXPECT_LE(r.unsettled, kTargets / 10);
  EXPECT_EQ(r.poses.size(), static_cast<size_t>(kTargets));
}

TEST(Settle, StifferServoShrinksTheFreeGapOnly) {
  SettleConfig c = config();
  c.kp = 4000;
  const SettleResult r = run_settle(c);
  const SettleResult& b = baseline();
  EXPECT_EQ(r.kp, 4000);
  EXPECT_LE(r.free.median_gap_m, 0.7 * b.free.median_gap_m);
  EXPECT_LT(std::abs(r.contact.median_gap_m - b.contact.median_gap_m), 0.25 * b.contact.median_gap_m);
  EXPECT_GE(r.predicted_over_measured, 0.7);
  EXPECT_LE(r.predicted_over_measured, 1.3);
}

TEST(Settle, GravityCompensationRemovesTheFreeGapNotTheContactGap) {
  SettleConfig c = config();
  c.gravity_comp = true;
  const SettleResult r = run_settle(c);
  const SettleResult& b = baseline();
  EXPECT_TRUE(r.gravity_comp);
  EXPECT_TRUE(std::isnan(r.predicted_over_measured));  // nothing left to predict
  EXPECT_LE(r.free.median_gap_m, b.free.median_gap_m / 3);
  EXPECT_GT(r.contact.median_gap_m, 10e-3);
  // What remains is far inside the friction-loss band: MuJoCo's friction loss is a soft
  // constraint, so the servo creeps through it.
  EXPECT_LT(r.free.median_gap_m, r.friction_band_median_m);
  EXPECT_EQ(r.warnings, 0) << r.first_warning;
}

// armkin's own gravity torques predict the same sag as MuJoCo's bias, to rounding.
TEST(Settle, OurGravityTorquesPredictTheSameSag) {
  const SettleResult& b = baseline();
  EXPECT_LE(b.gravity_ours_vs_mujoco_nm, 1e-12);
  EXPECT_NEAR(b.predicted_ours_median_m, b.predicted_median_m, 1e-9 * b.predicted_median_m);
  EXPECT_NEAR(b.predicted_ours_over_measured, b.predicted_over_measured, 1e-9);
  EXPECT_FALSE(b.compensate);
}

// The servo targets that make each solution the equilibrium cancel the free-space sag (down to
// what friction loss leaves), and leave the floor's refusal as it was.
TEST(Settle, CompensateCancelsTheFreeSagNotTheContactGap) {
  SettleConfig c = config();
  c.compensate = true;
  const SettleResult r = run_settle(c);
  const SettleResult& b = baseline();
  EXPECT_TRUE(r.compensate);
  EXPECT_TRUE(std::isnan(r.predicted_over_measured));
  EXPECT_EQ(r.warnings, 0) << r.first_warning;
#ifdef NDEBUG
  EXPECT_LE(r.free.median_gap_m, 0.02e-3);
#else
  EXPECT_LE(r.free.median_gap_m, b.free.median_gap_m / 3);
#endif
  EXPECT_LT(std::abs(r.contact.median_gap_m - b.contact.median_gap_m), 0.25 * b.contact.median_gap_m);
  // Clipped poses are named, each with its joints.
  for (int k : r.clipped_poses) EXPECT_FALSE(r.poses[k].clipped.empty()) << k;
  SettleConfig both = c;
  both.gravity_comp = true;
  EXPECT_THROW(run_settle(both), ParamError);
}

// With the dls solver the gap to the target keeps the solver's residual; the sag (settled tool
// against the commanded solution's) is what the compensation cancels.
TEST(Settle, CompensateWithDlsCancelsTheSag) {
  SettleConfig c = config();
  c.compensate = true;
  c.method = IkMethod::kDls;
  c.start = SettleStart::kSolution;
  const SettleResult r = run_settle(c);
#ifdef NDEBUG
  EXPECT_LE(r.free.median_sag_m, 0.02e-3);
#else
  EXPECT_LE(r.free.median_sag_m, 0.1e-3);
#endif
  EXPECT_LE(r.free.median_sag_m, r.free.median_gap_m);
}

TEST(Settle, ReferenceModelWithMeshesAgrees) {
  const std::string ref = test::reference_so101();
  if (ref.empty()) ARMKIN_MISSING("../shared/models/so101-mujoco2 not found");
  const SettleResult r = run_settle(config(ref));
  const SettleResult& b = baseline();
  EXPECT_EQ(r.warnings, 0) << r.first_warning;
  EXPECT_GE(r.free.median_gap_m, 0.05e-3);
  EXPECT_LE(r.free.median_gap_m, 1e-3);
  EXPECT_GT(r.contact.median_gap_m, 10e-3);
  EXPECT_GE(r.predicted_over_measured, 0.7);
  EXPECT_LE(r.predicted_over_measured, 1.3);
  EXPECT_LT(std::abs(r.free.median_gap_m - b.free.median_gap_m), 0.2 * b.free.median_gap_m);
}

TEST(Settle, SameSeedSameResult) {
  SettleConfig c = config();
  c.targets = 4;
  c.seconds = 0.5;
  const SettleResult a = run_settle(c), b = run_settle(c);
  ASSERT_EQ(a.poses.size(), 4u);
  for (size_t k = 0; k < a.poses.size(); ++k) {
    EXPECT_EQ(a.poses[k].target, b.poses[k].target);
    EXPECT_EQ(a.poses[k].p_WE, b.poses[k].p_WE);
  }
  c.seed = 2;
  EXPECT_NE(run_settle(c).poses[0].target, a.poses[0].target);
}

#ifdef NDEBUG
constexpr int kStartTargets = 60;
#else
constexpr int kStartTargets = 12;
#endif

// Both starts for one solver, on the same targets and solutions.
std::pair<SettleResult, SettleResult> home_and_solution(IkMethod method) {
  SettleConfig c = config();
  c.targets = kStartTargets;
  c.method = method;
  SettleResult home = run_settle(c);
  c.start = SettleStart::kSolution;
  return {std::move(home), run_settle(c)};
}

TEST(Settle, FreeSpaceDoesNotMoveWithTheStartButContactDoes) {
  for (IkMethod method : {IkMethod::kDefault, IkMethod::kDls}) {
    SCOPED_TRACE(to_string(method));
    const auto [home, solution] = home_and_solution(method);
    EXPECT_EQ(home.start, SettleStart::kHome);
    EXPECT_EQ(solution.start, SettleStart::kSolution);
    EXPECT_EQ(solution.method, method);
    EXPECT_EQ(solution.warnings, 0) << solution.first_warning;
    ASSERT_EQ(home.poses.size(), solution.poses.size());
    for (size_t k = 0; k < home.poses.size(); ++k) EXPECT_EQ(home.poses[k].q_cmd, solution.poses[k].q_cmd);
    // A static equilibrium does not care where it started.
    ASSERT_GT(home.free.poses, kStartTargets / 3);
    ASSERT_GT(solution.free.poses, kStartTargets / 3);
    EXPECT_NEAR(solution.free.median_gap_m / home.free.median_gap_m, 1.0, 0.02);
#ifdef NDEBUG
    // Contact does: starting at the solution, the arm does not swing down into the floor from
    // home (200 targets: 196 to 72 mm for the default solver, 173 to 88 mm for dls).
    ASSERT_GT(home.contact.poses, 5);
    ASSERT_GT(solution.contact.poses, 5);
    EXPECT_LT(solution.contact.median_gap_m, 0.8 * home.contact.median_gap_m);
#endif
  }
}

TEST(Settle, DlsCommandsTheSolutionsOfIkMethodDls) {
  const mj::Arm arm = mj::load_arm("", ChainSpec{});
  IkBatchConfig ik;
  ik.targets = 10;
  ik.method = IkMethod::kDls;
  const IkBatchResult batch = run_ik_batch(ik);
  const std::vector<PoseRecord> poses = settle_targets(arm.chain, 10, 1, IkMethod::kDls);
  ASSERT_EQ(poses.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(poses[k].q_cmd, batch.q[k]) << k;
    EXPECT_EQ(poses[k].solved, batch.status[k] == IkStatus::kSolved) << k;
  }
  // And they are not the default solver's.
  EXPECT_NE(settle_targets(arm.chain, 10, 1, IkMethod::kDefault)[0].q_cmd, poses[0].q_cmd);
}

TEST(Settle, StartNames) {
  EXPECT_EQ(parse_settle_start("home"), SettleStart::kHome);
  EXPECT_EQ(parse_settle_start("solution"), SettleStart::kSolution);
  EXPECT_STREQ(to_string(SettleStart::kSolution), "solution");
  EXPECT_THROW(parse_settle_start("qpos0"), InputError);
}

TEST(Settle, RejectsBadInput) {
  auto expect_bad = [](SettleConfig c, const std::string& needle) {
    try {
      run_settle(c);
      ADD_FAILURE() << "expected InputError: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  SettleConfig c = config();
  c.targets = 1;
  for (double kp : {0.0, -5.0, std::nan(""), double(INFINITY)}) {
    SettleConfig k = c;
    k.kp = kp;
    expect_bad(k, "kp: every gain must be");  // the parameter; the CLI says --kp
  }
  for (double s : {0.0, -1.0, 3601.0, std::nan("")}) {
    SettleConfig k = c;
    k.seconds = s;
    expect_bad(k, "seconds must be a finite number");
  }
  SettleConfig t = c;
  t.targets = 0;
  expect_bad(t, "targets must be from 1");
  SettleConfig f = c;
  f.floor = "ground";
  expect_bad(f, "'ground'");
}

TEST(Settle, SummarizeGroupsRecords) {
  SettleResult r;
  r.unsettled_speed = 1e-2;
  auto rec = [](double gap_x, bool floor, bool self, double speed, bool solved, double predicted) {
    PoseRecord p;
    p.target = {0, 0, 0};
    p.p_WE = {gap_x, 0, 0};
    p.floor_contact = floor;
    p.self_contact = self;
    p.speed = speed;
    p.solved = solved;
    p.predicted_m = predicted;
    p.friction_band_m = 1e-5;
    return p;
  };
  r.poses = {rec(1e-4, false, false, 0, true, 1.2e-4), rec(3e-4, false, false, 0, true, 2.7e-4),
             rec(2e-4, false, false, 0, true, 2e-4),   rec(0.1, true, false, 0, true, 1e-4),
             rec(0.2, true, true, 0, true, 1e-4),      rec(0.05, false, true, 0, true, 1e-4),
             rec(0.3, true, false, 0.5, true, 1e-4),   rec(9, false, false, 0, false, 1e-4)};
  summarize_settle(r);
  EXPECT_EQ(r.solved, 7);
  EXPECT_EQ(r.free.poses, 3);
  EXPECT_DOUBLE_EQ(r.free.median_gap_m, 2e-4);
  EXPECT_DOUBLE_EQ(r.free.worst_gap_m, 3e-4);
  EXPECT_EQ(r.contact.poses, 2);  // floor wins over self contact
  EXPECT_DOUBLE_EQ(r.contact.median_gap_m, 0.15);
  EXPECT_EQ(r.self_contact.poses, 1);
  EXPECT_EQ(r.unsettled, 1);
  EXPECT_DOUBLE_EQ(r.predicted_over_measured, 1.0);  // ratios 1.2, 0.9, 1.0
  EXPECT_EQ(r.poses[6].group, PoseGroup::kUnsettled);
  EXPECT_EQ(r.poses[7].group, PoseGroup::kUnsolved);
  EXPECT_TRUE(std::isnan(r.poses[7].gap_m));
  SettleResult empty;
  empty.unsettled_speed = 1;
  summarize_settle(empty);
  EXPECT_TRUE(std::isnan(empty.free.median_gap_m));
}

TEST(KpSweep, FreeGapFallsAsKpRises) {
  KpSweepConfig c;
  c.targets = 12;
  c.kp_list = {500, 2000};
  const KpSweepResult r = run_kp_sweep(c);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0].kp, 500);
  ASSERT_GT(r.rows[0].free.poses, 0);
  // The sag is g / kp: four times the gain, about a quarter of the gap.
  EXPECT_NEAR(r.rows[1].free.median_gap_m / r.rows[0].free.median_gap_m, 0.25, 0.08);
  c.kp_list = {};
  EXPECT_THROW(run_kp_sweep(c), InputError);
  c.kp_list = {500, 0};
  EXPECT_THROW(run_kp_sweep(c), InputError);
}

TEST(Ladder, RungsClimbFromRoundingToContact) {
  LadderConfig c;
  c.fk_poses = 200;
  c.fd_poses = 20;
  c.targets = kTargets / 2;
  const LadderResult r = run_ladder(c);
  ASSERT_EQ(r.rows.size(), 5u);
  EXPECT_LE(r.rows[0].value, 1e-15);                // geometry: rounding
  EXPECT_GT(r.rows[1].value, 1e-10);                // finite differences
  EXPECT_LT(r.rows[1].value, 1e-6);
  EXPECT_GT(r.rows[2].value, 0.05e-3);              // servo
  EXPECT_GT(r.rows[3].value, 10 * r.rows[2].value);  // contact
  EXPECT_EQ(r.rows[0].lesson, 3.5e-16);
  EXPECT_EQ(r.rows[3].lesson, 86.3e-3);
  // Our gravity torques against mj_rne's: rounding, and no lesson figure to compare with.
  EXPECT_EQ(r.rows[4].unit, "N m");
  EXPECT_LE(r.rows[4].value, 1e-13);
  EXPECT_TRUE(std::isnan(r.rows[4].lesson));
}

}  // namespace
}  // namespace armkin::experiments
