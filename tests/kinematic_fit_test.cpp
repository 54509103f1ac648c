// The fitting engine on its own: known perturbations of one chain are recovered to rounding, the
// multi-start search leaves wrong basins, and the rank of the fit's Jacobian names the pairs of
// parameters that are the same motion.
#include "armkin/kinematic_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "armkin/chain.hpp"
#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

constexpr double kPi = std::numbers::pi;

Chain so101() { return mj::load_arm(test::embedded_so101(), ChainSpec{}).chain; }

// Observations of the chain under `truth`, at seeded random poses.
PoseObservations observe(const Chain& chain, const KinematicParams& truth, int poses, uint64_t seed) {
  PoseObservations obs;
  obs.dof = chain.dof();
  Rng rng(seed);
  std::vector<double> q(chain.dof());
  for (int k = 0; k < poses; ++k) {
    sample_q(chain, rng, q.data());
    obs.q.insert(obs.q.end(), q.begin(), q.end());
    Vec3 p;
    Mat3 R;
    predict_pose(chain, truth, q.data(), p, R);
    obs.p_WE.push_back(p);
    obs.R_WE.push_back(R);
  }
  return obs;
}

TEST(KinematicFit, RecoversJointOffsetsAndSigns) {
  const Chain chain = so101();
  KinematicParams truth = KinematicParams::identity(chain);
  truth.offset = {0, 0.1, -1.2, 0.05, 0};  // elbow: more than a quarter turn away from zero
  truth.sign = {1, 1, 1, -1, 1};
  const PoseObservations obs = observe(chain, truth, 300, 3);
  const FitResult r = fit_kinematic_params(chain, joint_offset_params(chain), obs, {KinematicParams::identity(chain)});
  for (int c = 0; c < chain.dof(); ++c) {
    EXPECT_NEAR(r.values.offset[c], truth.offset[c], 1e-9) << c;
    EXPECT_EQ(r.values.sign[c], truth.sign[c]) << c;
  }
  EXPECT_LT(r.cost, 1e-20);
  EXPECT_EQ(r.rank, 5);
  EXPECT_TRUE(r.unidentifiable.empty());
}

TEST(KinematicFit, WithoutTheStartSearchAPlainStartStopsShort) {
  // The same problem with only the zero start and no search: the sign flip is out of reach.
  const Chain chain = so101();
  KinematicParams truth = KinematicParams::identity(chain);
  truth.sign = {1, 1, -1, 1, 1};
  const PoseObservations obs = observe(chain, truth, 200, 4);
  FitOptions plain;
  plain.search_starts = false;
  const FitResult stuck = fit_kinematic_params(chain, joint_offset_params(chain), obs, {KinematicParams::identity(chain)}, plain);
  const FitResult found = fit_kinematic_params(chain, joint_offset_params(chain), obs, {KinematicParams::identity(chain)});
  EXPECT_GT(stuck.cost, 1e-4);
  EXPECT_LT(found.cost, 1e-20);
  EXPECT_EQ(found.values.sign[2], -1);
}

TEST(KinematicFit, RecoversBaseAndToolFromKabschStart) {
  const Chain chain = so101();
  KinematicParams truth = KinematicParams::identity(chain);
  truth.base = {matrix_from_rotvec({0.2, -2.5, 0.4}), {0.3, -0.1, 0.05}};
  truth.tool = {matrix_from_rotvec({0, kPi / 2, 0}), {-0.0199, 0.001, 0.002}};
  const PoseObservations obs = observe(chain, truth, 300, 5);
  const FitResult r = fit_kinematic_params(chain, frame_params(), obs, {KinematicParams::identity(chain)});
  EXPECT_LT(rotation_angle(r.values.base.R, truth.base.R), 1e-10);
  EXPECT_LT(rotation_angle(r.values.tool.R, truth.tool.R), 1e-10);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.values.base.p[i], truth.base.p[i], 1e-10);
    EXPECT_NEAR(r.values.tool.p[i], truth.tool.p[i], 1e-10);
  }
  EXPECT_EQ(r.rank, 12);
}

TEST(KinematicFit, RankNamesTheSameMotionPairsAndReportsTheirSumOnce) {
  // A base yaw about the first joint's axis plus that joint's zero, and a tool turn about the
  // last joint's axis plus its zero: each pair is one motion, so the rank is two short and the
  // combined angle lands in the joint's offset.
  const Chain chain = so101();
  KinematicParams truth = KinematicParams::identity(chain);
  truth.offset = {0.3, 0, 0, 0, -0.2};
  const PoseObservations obs = observe(chain, truth, 300, 6);
  auto params = joint_offset_params(chain);
  const auto frames = frame_params();
  params.insert(params.end(), frames.begin(), frames.end());
  const FitResult r = fit_kinematic_params(chain, params, obs, {KinematicParams::identity(chain)});
  EXPECT_EQ(static_cast<int>(params.size()), 17);
  EXPECT_EQ(r.rank, 15);
  ASSERT_EQ(r.unidentifiable.size(), 2u);
  bool pan = false, roll = false;
  for (const auto& g : r.unidentifiable)
    for (int i : g.params) {
      pan |= params[i].name == "shoulder_pan offset";
      roll |= params[i].name == "wrist_roll offset";
    }
  EXPECT_TRUE(pan);
  EXPECT_TRUE(roll);
  EXPECT_NEAR(r.values.offset[0], 0.3, 1e-9);
  EXPECT_NEAR(r.values.offset[4], -0.2, 1e-9);
  EXPECT_LT(rotation_angle(r.values.base.R, truth.base.R), 1e-9);
  EXPECT_LT(rotation_angle(r.values.tool.R, truth.tool.R), 1e-9);
  EXPECT_LT(r.cost, 1e-20);
}

TEST(KinematicFit, BodyShiftIsALinkLength) {
  const Chain chain = so101();
  KinematicParams truth = KinematicParams::identity(chain);
  truth.body_shift[2] = {-0.005, 0.0007, 0};  // lower_arm's offset in upper_arm
  const PoseObservations obs = observe(chain, truth, 200, 7);
  const FitResult r = fit_kinematic_params(chain, body_shift_params(chain, 2), obs, {KinematicParams::identity(chain)});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.values.body_shift[2][i], truth.body_shift[2][i], 1e-10) << i;
  EXPECT_EQ(r.rank, 3);
}

TEST(KinematicFit, BadInput) {
  const Chain chain = so101();
  PoseObservations empty;
  empty.dof = chain.dof();
  EXPECT_THROW(fit_kinematic_params(chain, frame_params(), empty, {KinematicParams::identity(chain)}), InputError);
  EXPECT_THROW(body_shift_params(chain, 99), InputError);
  // An incremental rotation has no value to read or set; an Euler angle has.
  KinematicParams v = KinematicParams::identity(chain);
  EXPECT_THROW(param_value(v, {ParamKind::kBaseRotation, 0, 1, "base ry"}), InputError);
  EXPECT_THROW(param_value(v, {ParamKind::kToolRotation, 0, 2, "tool rz"}), InputError);
  param_value(v, {ParamKind::kToolEuler, 0, 2, "tool ez"}) = 0.25;
  EXPECT_EQ(v.tool_euler[2], 0.25);
}

}  // namespace
}  // namespace armkin

namespace armkin {
namespace {

// Every calibration parameter kind, at a state away from the model (so that the Euler angles'
// axes are not the plain ones), on a trap chain.
std::vector<KinematicParam> every_additive_kind(const Chain& chain) {
  std::vector<KinematicParam> out = joint_offset_params(chain);
  for (int a = 0; a < 3; ++a) {
    out.push_back({ParamKind::kBaseTranslation, 0, a, "base t"});
    out.push_back({ParamKind::kBaseEuler, 0, a, "base e"});
    out.push_back({ParamKind::kToolTranslation, 0, a, "tool t"});
    out.push_back({ParamKind::kToolEuler, 0, a, "tool e"});
    for (int i = 0; i + 1 < chain.num_link_offsets(); ++i) {
      out.push_back({ParamKind::kBodyShift, i, a, "shift"});
      out.push_back({ParamKind::kBodyEuler, i, a, "turn"});
    }
  }
  return out;
}

// The analytic Jacobian of the point and pose rows against central differences of the residuals
// (the pose rows' rotation part is exact where the rotation residual is zero: observed = model).
TEST(KinematicFitJacobian, EulerShiftAndJointColumnsMatchCentralDifferences) {
  for (uint64_t seed : {2, 5, 9}) {
    SCOPED_TRACE(seed);
    const mj::Arm arm = mj::load_arm(test::write_temp_xml(test::trap_model_xml(seed, 3), "trap"), ChainSpec{"tip", "", {}});
    const Chain& chain = arm.chain;
    const auto params = every_additive_kind(chain);
    Rng rng(seed);
    KinematicParams v = KinematicParams::identity(chain);
    for (const auto& p : params) param_value(v, p) = rng.uniform(-0.05, 0.05);
    const PoseObservations obs = observe(chain, v, 6, seed);
    for (ResidualRows rows : {ResidualRows::kPoint, ResidualRows::kPose, ResidualRows::kPoseMatrix}) {
      FitOptions o;
      o.rows = rows;
      std::vector<double> J;
      fit_residuals(chain, params, obs, v, o, nullptr, &J);
      const int m = static_cast<int>(params.size());
      const int n_rows = static_cast<int>(J.size()) / m;
      EXPECT_EQ(n_rows, rows_per_pose(rows) * obs.size());
      const double h = 1e-6;
      for (int c = 0; c < m; ++c) {
        KinematicParams a = v, b = v;
        param_value(a, params[c]) += h;
        param_value(b, params[c]) -= h;
        std::vector<double> ra, rb;
        fit_residuals(chain, params, obs, a, o, &ra, nullptr);
        fit_residuals(chain, params, obs, b, o, &rb, nullptr);
        for (int i = 0; i < n_rows; ++i)
          EXPECT_NEAR(J[static_cast<size_t>(i) * m + c], (ra[i] - rb[i]) / (2 * h), 1e-6) << params[c].name << " row " << i;
      }
    }
  }
}

// The fit restricted to the identifiable subspace: exact symmetries of the SO-101 become one held
// parameter each, named in the reduced form, and the noise-free fit recovers the rest exactly.
TEST(KinematicFitHold, HoldsOneOfEachSymmetryAndRecoversTheRest) {
  const Chain chain = so101();
  std::vector<KinematicParam> params = joint_offset_params(chain);
  for (int a = 0; a < 3; ++a) params.push_back({ParamKind::kBaseEuler, 0, a, "base e"});
  for (int a = 0; a < 3; ++a) params.push_back({ParamKind::kToolEuler, 0, a, "tool e"});
  FitOptions o;
  o.rows = ResidualRows::kPose;
  o.hold_unidentifiable = true;
  o.search_starts = false;
  KinematicParams truth = KinematicParams::identity(chain);
  truth.offset = {0.02, -0.01, 0.03, 0.015, -0.02};
  truth.base_euler = {0.004, -0.006, 0};  // base rz is the pan zero: held, so the truth leaves it alone
  // Tool rx turns about the roll axis (the tool's x), as the roll zero does, but the roll zero
  // also moves the tool point, 12 mm off that axis: both are identifiable.
  truth.tool_euler = {0.005, 0.007, -0.003};
  const PoseObservations obs = observe(chain, truth, 40, 4);
  const FitResult r = fit_kinematic_params(chain, params, obs, {KinematicParams::identity(chain)}, o);
  EXPECT_EQ(r.rank, 10);
  ASSERT_EQ(r.held.size(), 1u);
  ASSERT_EQ(r.unidentifiable.size(), 1u);
  for (const auto& g : r.unidentifiable) {
    ASSERT_EQ(g.params.size(), 2u);
    EXPECT_EQ(g.params[0], g.held);
    EXPECT_EQ(params[g.params[1]].kind, ParamKind::kJointOffset);
    EXPECT_NEAR(std::abs(g.weights[1]), 1, 1e-9);  // the same turn
  }
  EXPECT_EQ(params[r.held[0]].kind, ParamKind::kBaseEuler);
  EXPECT_EQ(params[r.held[0]].axis, 2);
  EXPECT_EQ(r.unidentifiable[0].params[1], 0);  // carried by the pan zero
  for (int c = 0; c < chain.dof(); ++c) EXPECT_NEAR(r.values.offset[c], truth.offset[c], 1e-10) << c;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(r.values.base_euler[a], truth.base_euler[a], 1e-10) << a;
    EXPECT_NEAR(r.values.tool_euler[a], truth.tool_euler[a], 1e-10) << a;
  }
  EXPECT_EQ(r.values.base_euler[2], 0);  // held exactly
  EXPECT_LE(r.cost, 1e-24);
  for (int i : r.held) EXPECT_TRUE(std::isnan(r.standard_error[i]));
}

}  // namespace
}  // namespace armkin
