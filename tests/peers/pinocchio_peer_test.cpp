// Pinocchio's model of armkin's chain (bench/pinocchio_peer.cpp) is the same arm: its end frame
// agrees with armkin's FK within 1e-14 m, and its frame Jacobian with armkin's, over 1000 poses,
// on the embedded MJCF and on the makers' URDF (issue 28); and its rnea and generalized gravity,
// with the chain's loads, agree with armkin's inverse dynamics (issue 41). Built only with the
// Pinocchio peer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "armkin/dynamics.hpp"
#include "armkin/fk.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "pinocchio_peer.hpp"

namespace armkin {
namespace {

void expect_same_arm(const mj::Arm& arm) {
  const Chain& chain = arm.chain;
  peer::PinocchioArm pin(chain);
  const int n = chain.dof();
  ASSERT_EQ(pin.dof(), n);
  FkWorkspace ws(chain);
  Rng rng(28);
  std::vector<double> q(n), jacp(3 * n), jacr(3 * n), jac(6 * n);
  double p[3], R[9], worst_p = 0, worst_R = 0, worst_J = 0;
  for (int i = 0; i < 1000; ++i) {
    sample_q(chain, rng, q.data());
    forward_kinematics(chain, q.data(), ws);
    jacobian(chain, ws, jacp.data(), jacr.data());
    pin.fk(q.data(), p, R);
    pin.jacobian(q.data(), jac.data());
    for (int k = 0; k < 3; ++k) worst_p = std::max(worst_p, std::abs(p[k] - ws.p_WE[k]));
    for (int k = 0; k < 9; ++k) worst_R = std::max(worst_R, std::abs(R[k] - ws.R_WE[k]));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < n; ++c) {
        worst_J = std::max(worst_J, std::abs(jac[r * n + c] - jacp[r * n + c]));
        worst_J = std::max(worst_J, std::abs(jac[(r + 3) * n + c] - jacr[r * n + c]));
      }
  }
  EXPECT_LE(worst_p, 1e-14);
  EXPECT_LE(worst_R, 1e-14);
  EXPECT_LE(worst_J, 1e-14);
  EXPECT_EQ(peer::PinocchioArm::version(), "3.8.0");
}

TEST(PinocchioPeer, SameArmOnTheEmbeddedMjcf) { expect_same_arm(mj::load_arm("", ChainSpec{})); }

TEST(PinocchioPeer, SameArmOnTheMakersUrdf) {
  const std::string urdf = std::string(ARMKIN_SOURCE_DIR) + "/../shared/models/so-arm100/so101_new_calib.urdf";
  ASSERT_TRUE(std::filesystem::exists(urdf)) << urdf;
  ChainSpec spec;
  spec.body = "gripper_frame_link";
  expect_same_arm(mj::load_arm(urdf, spec));
}

// The same loads and gravity: relative to max(1 N m, the pose's largest torque), as dynamics-diff.
TEST(PinocchioPeer, SameInverseDynamicsOnTheEmbeddedMjcf) {
  const mj::Arm arm = mj::load_arm("", ChainSpec{});
  const Chain& chain = arm.chain;
  peer::PinocchioArm pin(chain);
  const int n = chain.dof();
  DynamicsWorkspace ws(chain);
  Rng rng(41);
  std::vector<double> q(n), qd(n), qdd(n), ours(n), theirs(n);
  double worst_rne = 0, worst_gravity = 0, largest_gravity = 0;
  for (int i = 0; i < 1000; ++i) {
    sample_q(chain, rng, q.data());
    for (int c = 0; c < n; ++c) {
      qd[c] = rng.uniform(-3, 3);
      qdd[c] = rng.uniform(-10, 10);
    }
    inverse_dynamics(chain, ws, q.data(), qd.data(), qdd.data(), ours.data());
    pin.rne(q.data(), qd.data(), qdd.data(), theirs.data());
    double scale = 1, diff = 0;
    for (int c = 0; c < n; ++c) {
      scale = std::max(scale, std::abs(ours[c]));
      diff = std::max(diff, std::abs(ours[c] - theirs[c]));
    }
    worst_rne = std::max(worst_rne, diff / scale);
    gravity_torques(chain, ws, q.data(), ours.data());
    pin.gravity(q.data(), theirs.data());
    for (int c = 0; c < n; ++c) {
      worst_gravity = std::max(worst_gravity, std::abs(ours[c] - theirs[c]));
      largest_gravity = std::max(largest_gravity, std::abs(ours[c]));
    }
  }
  EXPECT_LE(worst_rne, 1e-12);
  EXPECT_LE(worst_gravity, 1e-12);
  EXPECT_GT(largest_gravity, 0.1);  // the arm's weight is there to compare
}

}  // namespace
}  // namespace armkin
