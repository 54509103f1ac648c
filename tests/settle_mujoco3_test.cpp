// The settle experiment with MuJoCo 3.3.8 (the Node oracle) as the physics: same targets and
// solutions as the native run, and on the embedded model the same end points.
#include <gtest/gtest.h>

#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/mujoco/oracle3.hpp"
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"
#include "oracle3_skip.hpp"

namespace armkin::experiments {
namespace {


TEST(SettleMujoco3, SameTargetsAndEndPointsAsTheLinkedMujocoOnTheEmbeddedModel) {
  SKIP_WITHOUT_ORACLE();
  SettleConfig c;
  c.targets = 12;
  const SettleResult native = run_settle(c);
  c.oracle = Oracle::kMujoco3;
  const SettleResult r = run_settle(c);
  EXPECT_EQ(r.engine, "mujoco 3.3.8");
  EXPECT_EQ(r.steps, native.steps);
  EXPECT_EQ(r.kp, native.kp);
  EXPECT_EQ(r.warnings, 0) << r.first_warning;
  ASSERT_EQ(r.poses.size(), native.poses.size());
  int free = 0;
  for (size_t k = 0; k < r.poses.size(); ++k) {
    SCOPED_TRACE(k);
    const PoseRecord &a = r.poses[k], &b = native.poses[k];
    EXPECT_EQ(a.target, b.target);
    EXPECT_EQ(a.q_cmd, b.q_cmd);
    EXPECT_LT(a.predicted_m, 0);  // not available from the oracle
    if (a.group != PoseGroup::kFree || b.group != PoseGroup::kFree) continue;
    ++free;
    // A settled free-space pose is a static equilibrium, kp (ctrl - q) = gravity: both engines
    // land on it to rounding (measured at most 3.4e-16 m over 200 targets).
    EXPECT_LE(norm(sub(a.p_WE, b.p_WE)), 1e-12);
  }
  EXPECT_GT(free, 3);
  EXPECT_EQ(r.free.poses, free);
}

TEST(SettleMujoco3, StartAtTheSolutionAndDlsReachTheOracle) {
  SKIP_WITHOUT_ORACLE();
  SettleConfig c;
  c.targets = 8;
  c.start = SettleStart::kSolution;
  c.method = IkMethod::kDls;
  const SettleResult native = run_settle(c);
  c.oracle = Oracle::kMujoco3;
  const SettleResult r = run_settle(c);
  EXPECT_EQ(r.start, SettleStart::kSolution);
  EXPECT_EQ(r.method, IkMethod::kDls);
  ASSERT_EQ(r.poses.size(), native.poses.size());
  int free = 0;
  for (size_t k = 0; k < r.poses.size(); ++k) {
    const PoseRecord &a = r.poses[k], &b = native.poses[k];
    EXPECT_EQ(a.q_cmd, b.q_cmd);  // the dls solutions, the same in both
    if (a.group != PoseGroup::kFree || b.group != PoseGroup::kFree) continue;
    ++free;
    EXPECT_LE(norm(sub(a.p_WE, b.p_WE)), 1e-12) << k;
  }
  EXPECT_GT(free, 2);
}

TEST(SettleMujoco3, KpOverrideAndGravityCompReachTheOracle) {
  SKIP_WITHOUT_ORACLE();
  SettleConfig c;
  c.targets = 6;
  c.oracle = Oracle::kMujoco3;
  c.kp = 4000;
  const SettleResult stiff = run_settle(c);
  EXPECT_EQ(stiff.kp, 4000);
  c.kp.reset();
  c.gravity_comp = true;
  const SettleResult comp = run_settle(c);
  ASSERT_GT(stiff.free.poses, 0);
  ASSERT_GT(comp.free.poses, 0);
  // A 4x stiffer servo sags about 4x less; ideal gravity compensation leaves almost nothing.
  EXPECT_LT(stiff.free.median_gap_m, 0.1e-3);
  EXPECT_LT(comp.free.median_gap_m, 0.01e-3);
}

TEST(SettleMujoco3, Command) {
  test::expect_bad_input("settle --oracle mujoco9 --targets 2", "unknown oracle 'mujoco9'; oracles: mujoco2, mujoco3");
  SKIP_WITHOUT_ORACLE();
  const test::RunResult r = test::run_armkin("settle --oracle mujoco3 --targets 4 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["engine"], "mujoco 3.3.8");
  EXPECT_EQ(r.json()["solved"], 4);
  const std::string no_servo = test::write_temp_xml(
      "<mujoco><worldbody><geom name='floor' type='plane' size='1 1 0.1'/><body pos='0 0 0.5'>"
      "<joint name='hinge' axis='0 1 0'/><geom type='capsule' size='0.05' fromto='0 0 0 0.3 0 0'/>"
      "<site name='gripperframe' pos='0.3 0 0'/></body></worldbody></mujoco>");
  test::expect_bad_input("settle --oracle mujoco3 --targets 2 --model " + no_servo,
                         "no position actuator (joint transmission, gain kp > 0, bias 0,-kp,-kv) on joint hinge");
}

}  // namespace
}  // namespace armkin::experiments
