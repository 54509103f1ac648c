// Jacobians: analytic and complex step against mj_jacSite at ULP level; finite differences
// against the analytic one at the finite-difference level. The two tolerances are kept apart.
#include "armkin/jacobian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

constexpr double kMatchesMujoco = 1e-14;    // m/rad: rounding only
constexpr double kFiniteDifference = 1e-6;  // m/rad: truncation and cancellation

struct JacGaps {
  double analytic_p = 0, analytic_r = 0, complex_p = 0, central_p = 0;
  double one_output = 0;  // jacp or jacr alone against the call that fills both: exactly 0
};

JacGaps worst_jacobian_gaps(const std::string& path, const ChainSpec& spec, int poses) {
  auto m = mj::load_model(path);
  auto d = mj::make_data(m.get());
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), spec);
  const int n = chain.dof();
  FkWorkspace ws(chain);
  DerivativeWorkspace dws(chain);
  mj::ReferencePose ref;
  std::vector<double> q(n), jp(3 * n), jr(3 * n), jc(3 * n), jf(3 * n), jp_only(3 * n), jr_only(3 * n);
  Rng rng(11);
  JacGaps g;
  for (int k = 0; k < poses; ++k) {
    sample_q(chain, rng, q.data());
    forward_kinematics(chain, q.data(), ws);
    jacobian(chain, ws, jp.data(), jr.data());
    jacobian(chain, ws, jp_only.data(), nullptr);
    jacobian(chain, ws, nullptr, jr_only.data());
    g.one_output = std::max({g.one_output, max_abs_diff(jp_only.data(), jp.data(), 3 * n),
                             max_abs_diff(jr_only.data(), jr.data(), 3 * n)});
    jacobian_complex_step(chain, q.data(), 1e-20, dws, jc.data());
    jacobian_fd(chain, q.data(), 1e-6, FdScheme::kCentral, dws, jf.data());
    mj::reference(m.get(), d.get(), chain, q.data(), true, ref);
    g.analytic_p = std::max(g.analytic_p, max_abs_diff(jp.data(), ref.jacp.data(), 3 * n));
    g.analytic_r = std::max(g.analytic_r, max_abs_diff(jr.data(), ref.jacr.data(), 3 * n));
    g.complex_p = std::max(g.complex_p, max_abs_diff(jc.data(), ref.jacp.data(), 3 * n));
    g.central_p = std::max(g.central_p, max_abs_diff(jf.data(), jp.data(), 3 * n));
  }
  return g;
}

void expect_all(const JacGaps& g) {
  EXPECT_LE(g.analytic_p, kMatchesMujoco);
  EXPECT_LE(g.analytic_r, kMatchesMujoco);
  EXPECT_LE(g.complex_p, kMatchesMujoco);
  EXPECT_LE(g.central_p, kFiniteDifference);
  EXPECT_GT(g.central_p, 0.0);  // a finite difference is never exact: the check is live
  EXPECT_EQ(g.one_output, 0.0);
}

TEST(Jacobian, So101MatchesMjJacSite) { expect_all(worst_jacobian_gaps(test::embedded_so101(), {}, 500)); }

TEST(Jacobian, BodyEndFrameMatchesMjJacBody) {
  expect_all(worst_jacobian_gaps(test::embedded_so101(), {"", "lower_arm", {}}, 200));
}

TEST(Jacobian, SixJointArm) { expect_all(worst_jacobian_gaps(test::arm6(), {"tool", "", {}}, 200)); }

TEST(Jacobian, RandomTrapChains) {
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("trap seed " + std::to_string(seed));
    const std::string path = test::write_temp_xml(test::trap_model_xml(seed), "trap");
    expect_all(worst_jacobian_gaps(path, {"tip", "", {}}, 50));
  }
}

TEST(Jacobian, HeldJointHasNoColumn) {
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {"gripperframe", "", {"wrist_flex", "shoulder_pan"}});
  ASSERT_EQ(chain.dof(), 2);
  auto d = mj::make_data(m.get());
  FkWorkspace ws(chain);
  const double q[2] = {0.3, -0.4};
  std::vector<double> jp(6), jr(6);
  forward_kinematics(chain, q, ws);
  jacobian(chain, ws, jp.data(), jr.data());
  mj::ReferencePose ref;
  mj::reference(m.get(), d.get(), chain, q, true, ref);
  EXPECT_LE(max_abs_diff(jp.data(), ref.jacp.data(), 6), kMatchesMujoco);
  EXPECT_LE(max_abs_diff(jr.data(), ref.jacr.data(), 6), kMatchesMujoco);
}

}  // namespace
}  // namespace armkin

namespace armkin {
namespace {

TEST(Jacobian, WrongWorkspaceGivesNan) {
  const auto [full, shorter] = test::so101_full_and_shorter();
  const FkWorkspace ws(shorter);
  std::vector<double> jacp(3 * full.dof(), 0.0), jacr(3 * full.dof(), 0.0);
  jacobian(full, ws, jacp.data(), jacr.data());
  for (double v : jacp) EXPECT_TRUE(std::isnan(v));
  for (double v : jacr) EXPECT_TRUE(std::isnan(v));
}

}  // namespace
}  // namespace armkin
