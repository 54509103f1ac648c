// The bare MuJoCo calls the benchmarks time give MuJoCo's own answers (the same as mj::reference).
#include "armkin/mujoco/calls.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

TEST(MujocoCalls, KinematicsAndJacobianMatchReference) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const mjModel* m = arm.model.get();
  auto d = mj::make_data(m);
  auto d_ref = mj::make_data(m);
  const int n = arm.chain.dof();
  std::vector<double> q(n), qpos(m->nq), jacp(3 * m->nv), jacr(3 * m->nv);
  mj::ReferencePose ref;
  Rng rng(4);
  for (int k = 0; k < 20; ++k) {
    sample_q(arm.chain, rng, q.data());
    chain_to_qpos(arm.chain, arm.arrays, q.data(), qpos.data());
    mj::reference(m, d_ref.get(), arm.chain, q.data(), true, ref);
    mj::kinematics(m, d.get(), qpos.data());
    const int site = arm.chain.end().mj_id;
    for (int r = 0; r < 3; ++r) EXPECT_EQ(d->site_xpos[3 * site + r], ref.p_WE[r]);
    mj::end_jacobian(m, d.get(), qpos.data(), arm.chain.end(), jacp.data(), jacr.data());
    for (int c = 0; c < n; ++c) {
      const int dof = arm.chain.joints()[arm.chain.coord_joint()[c]].dofadr;
      for (int r = 0; r < 3; ++r) {
        EXPECT_EQ(jacp[r * m->nv + dof], ref.jacp[r * n + c]);
        EXPECT_EQ(jacr[r * m->nv + dof], ref.jacr[r * n + c]);
      }
    }
  }
}

}  // namespace
}  // namespace armkin
