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

TEST(RotationVector, RoundTripsNearZeroAndNearPi) {
  for (const Vec3 w : {Vec3{1e-9, -2e-9, 3e-9}, Vec3{0.3, -0.2, 0.1}, Vec3{0, kPi - 1e-7, 0}, Vec3{0, 0, kPi}}) {
    const Vec3 back = rotvec_from_matrix(matrix_from_rotvec(w));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], w[i], 1e-12) << i;
  }
  EXPECT_NEAR(rotation_angle(matrix_from_rotvec({0, 0.5, 0}), matrix_from_rotvec({0, -0.25, 0})), 0.75, 1e-15);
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
}

}  // namespace
}  // namespace armkin
