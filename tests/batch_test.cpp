// The batch API against the single calls: every result equal to the last bit, on 1 and 2
// threads, for FK (end frame), Jacobians and IK.
#include "armkin/batch.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "armkin/error.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

// Bitwise equality of two double arrays (== would let -0 and +0, or two NaNs, pass or fail).
bool same_bits(const double* a, const double* b, size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

std::vector<double> random_poses(const Chain& chain, int count, uint64_t seed) {
  std::vector<double> q(static_cast<size_t>(count) * chain.dof());
  Rng rng(seed);
  for (int i = 0; i < count; ++i) sample_q(chain, rng, &q[static_cast<size_t>(i) * chain.dof()]);
  return q;
}

void expect_fk_and_jacobian_match(const Chain& chain, int count) {
  const size_t n = chain.dof();
  std::vector<double> q = random_poses(chain, count, 3);
  // A pose at qpos0 exercises the exact zero-angle shortcut.
  for (size_t c = 0; c < n; ++c) q[c] = chain.joints()[chain.coord_joint()[c]].qpos0;
  // Single-call references.
  FkWorkspace ws(chain);
  std::vector<double> p_ref(3 * count), R_ref(9 * count), jp_ref(3 * n * count), jr_ref(3 * n * count);
  for (int i = 0; i < count; ++i) {
    forward_kinematics(chain, &q[n * i], ws);
    std::copy(ws.p_WE.begin(), ws.p_WE.end(), &p_ref[3 * i]);
    std::copy(ws.R_WE.begin(), ws.R_WE.end(), &R_ref[9 * i]);
    jacobian(chain, ws, &jp_ref[3 * n * i], &jr_ref[3 * n * i]);
  }
  for (int threads : {1, 2}) {
    BatchWorkspace batch(chain, threads);
    std::vector<double> p(3 * count), R(9 * count), jp(3 * n * count), jr(3 * n * count);
    batch_fk(chain, batch, q.data(), count, p.data(), R.data());
    EXPECT_TRUE(same_bits(p.data(), p_ref.data(), p.size())) << threads << " threads";
    EXPECT_TRUE(same_bits(R.data(), R_ref.data(), R.size())) << threads << " threads";
    // Positions only: the rotations are optional.
    std::vector<double> p2(3 * count);
    batch_fk(chain, batch, q.data(), count, p2.data(), nullptr);
    EXPECT_TRUE(same_bits(p2.data(), p_ref.data(), p2.size())) << threads << " threads";
    batch_jacobian(chain, batch, q.data(), count, jp.data(), jr.data());
    EXPECT_TRUE(same_bits(jp.data(), jp_ref.data(), jp.size())) << threads << " threads";
    EXPECT_TRUE(same_bits(jr.data(), jr_ref.data(), jr.size())) << threads << " threads";
  }
}

TEST(Batch, So101FkAndJacobianEqualSingleCallsBitForBit) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  expect_fk_and_jacobian_match(arm.chain, 2000);
}

TEST(Batch, TrapChainsFkAndJacobianEqualSingleCalls) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    auto m = test::load_xml(test::trap_model_xml(seed, 3));
    const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), ChainSpec{"tip", "", {}});
    expect_fk_and_jacobian_match(chain, 300);
  }
}

TEST(Batch, EndFrameFkEqualsFullFk) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  FkWorkspace full(arm.chain), end(arm.chain);
  const std::vector<double> q = random_poses(arm.chain, 1000, 9);
  for (int i = 0; i < 1000; ++i) {
    forward_kinematics(arm.chain, &q[i * arm.chain.dof()], full);
    forward_kinematics_end(arm.chain, &q[i * arm.chain.dof()], end);
    ASSERT_TRUE(same_bits(full.p_WE.data(), end.p_WE.data(), 3));
    ASSERT_TRUE(same_bits(full.R_WE.data(), end.R_WE.data(), 9));
  }
}

void expect_ik_matches(const IkOptions& options, bool with_direction, bool seeded) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const Chain& chain = arm.chain;
  const size_t n = chain.dof();
  constexpr int kCount = 24;
  // Reachable targets: the end frame of random poses.
  const std::vector<double> q_goal = random_poses(chain, kCount, 5);
  std::vector<IkTarget> targets(kCount);
  FkWorkspace ws(chain);
  for (int i = 0; i < kCount; ++i) {
    forward_kinematics(chain, &q_goal[n * i], ws);
    targets[i].p_WE = ws.p_WE;
    if (with_direction) {
      targets[i].has_direction = true;
      targets[i].axis = 2;
      targets[i].direction_W = {ws.R_WE[2], ws.R_WE[5], ws.R_WE[8]};
    }
  }
  // A zero seed from the caller (within the SO-101's limits), or the solver's own seeds.
  const std::vector<double> zeros(n * kCount, 0.0);
  const double* q_init = seeded ? zeros.data() : nullptr;
  IkWorkspace iws(chain);
  IkResult single;
  std::vector<double> q_ref(n * kCount), res_ref(kCount);
  std::vector<IkStatus> st_ref(kCount);
  std::vector<int> it_ref(kCount);
  for (int i = 0; i < kCount; ++i) {
    solve_ik(chain, targets[i], q_init ? q_init + n * i : nullptr, options, iws, single);
    std::copy(single.q.begin(), single.q.end(), &q_ref[n * i]);
    st_ref[i] = single.status;
    res_ref[i] = single.residual;
    it_ref[i] = single.iterations;
  }
  int solved = 0;
  for (IkStatus s : st_ref) solved += s == IkStatus::kSolved;
  EXPECT_GE(solved, kCount - 1) << "the references should be mostly solved";
  for (int threads : {1, 2}) {
    BatchWorkspace batch(chain, threads);
    std::vector<double> q(n * kCount), res(kCount);
    std::vector<IkStatus> st(kCount);
    std::vector<int> it(kCount);
    batch_ik(chain, batch, targets.data(), kCount, q_init, options, q.data(), st.data(),
             res.data(), it.data());
    EXPECT_TRUE(same_bits(q.data(), q_ref.data(), q.size())) << threads << " threads";
    EXPECT_TRUE(same_bits(res.data(), res_ref.data(), res.size())) << threads << " threads";
    EXPECT_EQ(st, st_ref) << threads << " threads";
    EXPECT_EQ(it, it_ref) << threads << " threads";
  }
}

TEST(Batch, IkDefaultEqualsSingleCalls) {
  IkOptions o = IkOptions::default_solver();
  o.tolerance = 1e-6;
  expect_ik_matches(o, false, true);
  expect_ik_matches(o, false, false);
}
TEST(Batch, IkDlsEqualsSingleCalls) { expect_ik_matches(IkOptions::dls(), false, true); }
TEST(Batch, IkDirectionTaskEqualsSingleCalls) { expect_ik_matches(IkOptions::default_solver(), true, false); }

TEST(Batch, RepeatedRunsAndEmptyBatches) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  BatchWorkspace batch(arm.chain, 2);
  const std::vector<double> q = random_poses(arm.chain, 64, 11);
  std::vector<double> a(3 * 64), b(3 * 64);
  batch_fk(arm.chain, batch, q.data(), 64, a.data(), nullptr);
  for (int k = 0; k < 50; ++k) batch_fk(arm.chain, batch, q.data(), 64, b.data(), nullptr);
  EXPECT_TRUE(same_bits(a.data(), b.data(), a.size()));
  batch_fk(arm.chain, batch, q.data(), 0, nullptr, nullptr);  // nothing to do, nothing touched
  batch_fk(arm.chain, batch, q.data(), 1, b.data(), nullptr);
  EXPECT_TRUE(same_bits(a.data(), b.data(), 3));
}

TEST(Batch, BadThreadCountOrChainIsInputError) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  EXPECT_THROW(BatchWorkspace(arm.chain, 0), InputError);
  const mj::Arm sub = mj::load_arm(test::embedded_so101(), {"gripperframe", "", {"elbow_flex"}});
  BatchWorkspace batch(sub.chain, 1);
  std::vector<double> q(5), p(3);
  EXPECT_THROW(batch_fk(arm.chain, batch, q.data(), 1, p.data(), nullptr), InputError);
}

}  // namespace
}  // namespace armkin
