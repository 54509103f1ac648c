// The KDL conversion: KDL's FK of the converted chain equals armkin's (and so MuJoCo's) to
// rounding, on the SO-101, arm6 and random trap chains.
#include <gtest/gtest.h>

#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

// Without KDL (the sanitized build) there is nothing to convert, and no test.
#ifdef ARMKIN_HAVE_KDL
#include "kdl/kdl_chain.hpp"
#include <kdl/chainfksolverpos_recursive.hpp>
#endif

namespace armkin {
namespace {

#ifdef ARMKIN_HAVE_KDL
// Two implementations composing the same transforms in a different order: rounding only.
constexpr double kSameKinematics = 1e-12;

double worst_fk_gap(const mj::ModelPtr& m, const std::string& site, int poses) {
  ChainSpec spec;
  spec.site = site;
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), spec);
  const kdl::KdlChain k = kdl::to_kdl(chain);
  EXPECT_EQ(static_cast<int>(k.chain.getNrOfJoints()), chain.dof());
  KDL::ChainFkSolverPos_recursive fk(k.chain);
  KDL::JntArray qk(chain.dof());
  KDL::Frame f;
  FkWorkspace ws(chain);
  std::vector<double> q(chain.dof());
  Rng rng(21);
  double worst = 0;
  for (int i = 0; i < poses; ++i) {
    sample_q(chain, rng, q.data());
    forward_kinematics(chain, q.data(), ws);
    kdl::to_kdl_q(k, q.data(), qk);
    EXPECT_GE(fk.JntToCart(qk, f), 0);
    for (int r = 0; r < 3; ++r) {
      worst = std::max(worst, std::abs(f.p(r) - ws.p_WE[r]));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(f.M(r, c) - ws.R_WE[3 * r + c]));
    }
  }
  return worst;
}

TEST(KdlChain, So101FkMatchesArmkin) {
  auto m = mj::load_model(test::embedded_so101());
  const double gap = worst_fk_gap(m, "gripperframe", 1000);
  std::printf("SO-101: worst KDL-armkin FK gap %.3g\n", gap);
  EXPECT_LE(gap, kSameKinematics);
}

TEST(KdlChain, Arm6FkMatchesArmkin) {
  auto m = mj::load_model(test::arm6());
  EXPECT_LE(worst_fk_gap(m, "tool", 1000), kSameKinematics);
}

TEST(KdlChain, TrapChainsFkMatchArmkin) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("trap chain seed " + std::to_string(seed));
    auto m = test::load_xml(test::trap_model_xml(seed, 1));
    EXPECT_LE(worst_fk_gap(m, "tip", 200), kSameKinematics);
  }
}

TEST(KdlChain, JointSubsetIsMappedByName) {
  auto m = mj::load_model(test::embedded_so101());
  ChainSpec spec;
  spec.joints = {"elbow_flex", "shoulder_pan"};  // out of chain order; the rest held at qpos0
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), spec);
  const kdl::KdlChain k = kdl::to_kdl(chain);
  ASSERT_EQ(k.chain.getNrOfJoints(), 2u);
  EXPECT_EQ(k.kdl_index[0], 1);
  EXPECT_EQ(k.kdl_index[1], 0);
}
#endif

}  // namespace
}  // namespace armkin
