// The reference source shared by fk-diff and jacobian-diff: the linked MuJoCo's answers through it
// are exactly what MuJoCo itself gives.
#include "armkin/experiments/reference.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

// Checked against MuJoCo called here by hand, by names, not against mj::reference itself: every
// pose's qpos written joint by joint, mj_kinematics, mj_comPos and mj_jacSite, then the tool
// site, the chain's bodies and the Jacobian's columns read out. A reference that lags a pose,
// skips one, writes a joint into another's slot, forgets mj_comPos or reads the wrong site or
// column fails here.
TEST(Reference, LinkedMujocoVisitsEveryPoseInOrderWithMujocosOwnAnswers) {
  ChainSpec spec;
  spec.site = "tool";
  ReferenceArm arm = load_reference_arm(test::arm6(), spec);
  EXPECT_EQ(arm.mujoco_version, mj::version());
  const int n = arm.chain.dof(), poses = 7;
  ASSERT_EQ(n, 6);
  Rng rng(4);
  std::vector<double> qs(static_cast<size_t>(poses) * n);
  for (int k = 0; k < poses; ++k) sample_q(arm.chain, rng, qs.data() + k * n);

  char error[1000] = "";
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_loadXML(test::arm6().c_str(), nullptr, error, sizeof error),
                                                 mj_deleteModel);
  ASSERT_TRUE(m) << error;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "tool");
  ASSERT_GE(site, 0);
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  int visited = 0;
  visit_references(arm, qs, true, [&](int k, const mj::ReferencePose& ref) {
    SCOPED_TRACE("pose " + std::to_string(k));
    EXPECT_EQ(k, visited++);
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (int j = 0; j < n; ++j) {
      const int id = mj_name2id(m.get(), mjOBJ_JOINT, arm.chain.joints()[j].name.c_str());
      ASSERT_GE(id, 0);
      d->qpos[m->jnt_qposadr[id]] = qs[static_cast<size_t>(k) * n + j];
    }
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), site);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(ref.p_WE[i], d->site_xpos[3 * site + i]) << i;
    for (int i = 0; i < 9; ++i) EXPECT_EQ(ref.R_WE[i], d->site_xmat[9 * site + i]) << i;
    ASSERT_EQ(ref.jacp.size(), static_cast<size_t>(3 * n));
    ASSERT_EQ(ref.jacr.size(), static_cast<size_t>(3 * n));
    for (int j = 0; j < n; ++j) {
      const int id = mj_name2id(m.get(), mjOBJ_JOINT, arm.chain.joints()[j].name.c_str());
      const int col = m->jnt_dofadr[id];
      for (int r = 0; r < 3; ++r) {
        EXPECT_EQ(ref.jacp[r * n + j], jacp[r * m->nv + col]) << "row " << r << " joint " << j;
        EXPECT_EQ(ref.jacr[r * n + j], jacr[r * m->nv + col]) << "row " << r << " joint " << j;
      }
    }
    ASSERT_EQ(ref.p_WB.size(), arm.chain.bodies().size());
    for (size_t b = 0; b < ref.p_WB.size(); ++b) {
      const int id = mj_name2id(m.get(), mjOBJ_BODY, arm.chain.bodies()[b].name.c_str());
      ASSERT_GE(id, 0);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(ref.p_WB[b][i], d->xpos[3 * id + i]) << arm.chain.bodies()[b].name;
    }
  });
  EXPECT_EQ(visited, poses);
  visit_references(arm, {}, true, [&](int, const mj::ReferencePose&) { ADD_FAILURE() << "no poses, no visits"; });
}

}  // namespace
}  // namespace armkin::experiments
