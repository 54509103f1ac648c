// The reference source shared by fk-diff and jacobian-diff: the linked MuJoCo's answers through it
// are exactly mj::reference's.
#include "armkin/experiments/reference.hpp"

#include <gtest/gtest.h>

#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

TEST(Reference, LinkedMujocoVisitsEveryPoseInOrderWithMjReferenceAnswers) {
  ChainSpec spec;
  spec.site = "tool";
  ReferenceArm arm = load_reference_arm(test::arm6(), spec);
  EXPECT_EQ(arm.mujoco_version, mj::version());
  const int n = arm.chain.dof(), poses = 7;
  Rng rng(4);
  std::vector<double> qs(static_cast<size_t>(poses) * n);
  for (int k = 0; k < poses; ++k) sample_q(arm.chain, rng, qs.data() + k * n);

  mj::Arm direct = mj::load_arm(test::arm6(), spec);
  mj::DataPtr data = mj::make_data(direct.model.get());
  mj::ReferencePose expected;
  int visited = 0;
  visit_references(arm, qs, true, [&](int k, const mj::ReferencePose& ref) {
    EXPECT_EQ(k, visited++);
    mj::reference(direct.model.get(), data.get(), direct.chain, qs.data() + k * n, true, expected);
    EXPECT_EQ(ref.p_WE, expected.p_WE);
    EXPECT_EQ(ref.R_WE, expected.R_WE);
    EXPECT_EQ(ref.jacp, expected.jacp);
    EXPECT_EQ(ref.jacr, expected.jacr);
    EXPECT_EQ(ref.p_WB, expected.p_WB);
  });
  EXPECT_EQ(visited, poses);
  visit_references(arm, {}, true, [&](int, const mj::ReferencePose&) { ADD_FAILURE() << "no poses, no visits"; });
}

}  // namespace
}  // namespace armkin::experiments
