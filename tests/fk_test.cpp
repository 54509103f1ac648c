// armkin's FK against mj_kinematics: the "matches MuJoCo" tolerance is rounding (1e-15 m for the
// SO-101, 1e-14 for the random trap chains).
#include "armkin/fk.hpp"

#include <gtest/gtest.h>

#include "armkin/mujoco.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

struct Gap {
  double position = 0, rotation = 0, body_position = 0, body_rotation = 0;
};

Gap worst_gap(const mjModel_* m, const Chain& chain, int poses, uint64_t seed) {
  auto d = mj::make_data(m);
  FkWorkspace ws(chain);
  mj::ReferencePose ref;
  Rng rng(seed);
  std::vector<double> q(chain.dof());
  Gap g;
  for (int k = 0; k < poses; ++k) {
    sample_q(chain, rng, q.data());
    forward_kinematics(chain, q.data(), ws);
    mj::reference(m, d.get(), chain, q.data(), false, ref);
    g.position = std::max(g.position, norm(sub(ws.p_WE, ref.p_WE)));
    g.rotation = std::max(g.rotation, max_abs_diff(ws.R_WE.data(), ref.R_WE.data(), 9));
    for (size_t b = 0; b < chain.bodies.size(); ++b) {
      g.body_position = std::max(g.body_position, norm(sub(ws.p_WB[b], ref.p_WB[b])));
      g.body_rotation = std::max(g.body_rotation, max_abs_diff(ws.R_WB[b].data(), ref.R_WB[b].data(), 9));
    }
  }
  return g;
}

void expect_matches(const std::string& path, const ChainSpec& spec, double tol, int poses = 2000) {
  auto m = mj::load_model(path);
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), spec);
  const Gap g = worst_gap(m.get(), chain, poses, 1);
  EXPECT_LE(g.position, tol) << path;
  EXPECT_LE(g.rotation, tol) << path;
  EXPECT_LE(g.body_position, tol) << path;
  EXPECT_LE(g.body_rotation, tol) << path;
}

TEST(ForwardKinematics, EmbeddedSo101MatchesMujoco) { expect_matches(test::embedded_so101(), {}, 1e-15); }

TEST(ForwardKinematics, ReferenceSo101WithMeshesMatchesMujoco) {
  if (test::reference_so101().empty()) GTEST_SKIP() << "../shared/models/so101-mujoco2 not present";
  expect_matches(test::reference_so101(), {}, 1e-15);
}

TEST(ForwardKinematics, BodyEndFrameAndJointSubset) {
  expect_matches(test::embedded_so101(), {"", "wrist", {}}, 1e-15);
  expect_matches(test::embedded_so101(), {"gripperframe", "", {"elbow_flex", "shoulder_pan"}}, 1e-15);
}

TEST(ForwardKinematics, SixJointArmMatchesMujoco) { expect_matches(test::arm6(), {"tool", "", {}}, 1e-14); }

TEST(ForwardKinematics, RandomTrapChainsMatchMujoco) {
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("trap seed " + std::to_string(seed));
    auto m = test::load_xml(test::trap_model_xml(seed));
    const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}});
    const Gap g = worst_gap(m.get(), chain, 300, seed);
    EXPECT_LE(g.position, 1e-14);
    EXPECT_LE(g.rotation, 1e-14);
    EXPECT_LE(g.body_position, 1e-14);
  }
}

TEST(ForwardKinematics, TrapChainsCarryEveryTrap) {
  // The generator must actually produce the traps the test above claims to cover.
  int slides = 0, multi = 0, empty = 0, refs = 0, anchors = 0, tilted = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    auto m = test::load_xml(test::trap_model_xml(seed));
    const Chain c = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}});
    for (const auto& b : c.bodies) {
      multi += b.joint_end - b.joint_begin >= 2;
      empty += b.joint_end == b.joint_begin;
    }
    for (const auto& j : c.joints) {
      slides += j.type == JointType::kSlide;
      refs += j.qpos0 != 0;
      anchors += norm(j.pos) > 0;
      tilted += std::abs(j.axis[2]) < 0.99;
      EXPECT_GE(j.qposadr, 7);  // the distractor free body comes first
    }
    EXPECT_NE(c.end.quat, kIdentityQuat);
  }
  EXPECT_GT(slides, 5);
  EXPECT_GT(multi, 5);
  EXPECT_GT(empty, 5);
  EXPECT_GT(refs, 20);
  EXPECT_GT(anchors, 20);
  EXPECT_GT(tilted, 20);
}

TEST(ForwardKinematics, SwappedOffsetsAreCaught) {
  // The test has teeth: a chain with two offsets exchanged is centimetres away from MuJoCo.
  auto m = mj::load_model(test::embedded_so101());
  const Chain intact = extract_chain(mj::kinematic_arrays(m.get()), {});
  const Chain broken = swap_offsets(intact, 1, 2);  // upper_arm <-> lower_arm
  const Gap g = worst_gap(m.get(), broken, 200, 1);
  EXPECT_GT(g.position, 0.01);
}

TEST(ForwardKinematics, ComplexScalarAgreesWithDouble) {
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {});
  FkWorkspace ws(chain);
  FkWorkspaceC wc(chain);
  Rng rng(3);
  std::vector<double> q(chain.dof());
  std::vector<std::complex<double>> qc(chain.dof());
  for (int k = 0; k < 100; ++k) {
    sample_q(chain, rng, q.data());
    for (int c = 0; c < chain.dof(); ++c) qc[c] = q[c];
    forward_kinematics(chain, q.data(), ws);
    forward_kinematics(chain, qc.data(), wc);
    for (int r = 0; r < 3; ++r) EXPECT_EQ(wc.p_WE[r].real(), ws.p_WE[r]);
  }
}

}  // namespace
}  // namespace armkin
