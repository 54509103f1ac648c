// The Jacobian experiments end to end through the library: jacobian-diff at ULP level, the
// finite-difference valley at the finite-difference level, and the rank of the Jacobian.
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/lesson/figures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cfloat>
#include <cmath>
#include <limits>

#include "armkin/error.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

constexpr double kMatchesMujoco = 1e-14;  // m/rad: rounding only

const EpsRow& row_at(const EpsSweepResult& r, double eps) {
  for (const auto& row : r.rows)
    if (std::abs(row.eps - eps) <= 1e-9 * eps) return row;
  throw std::runtime_error("no row for eps " + std::to_string(eps));
}

// "Within a decade of centre": centre / 10 <= eps <= centre * 10.
void expect_within_a_decade(double eps, double centre) {
  EXPECT_GE(eps, centre / 10 * (1 - 1e-9)) << eps;
  EXPECT_LE(eps, centre * 10 * (1 + 1e-9)) << eps;
}

// run refuses (InputError) its default config with member set to each of values, one at a time.
template <class Config, class T, class Run>
void expect_refused(Run run, T Config::*member, std::initializer_list<T> values) {
  for (const T& v : values) {
    Config cfg;
    cfg.*member = v;
    EXPECT_THROW(run(cfg), InputError) << v;
  }
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- jacobian-diff ------------------------------------------------------------------------

TEST(JacobianDiff, So101AnalyticAndComplexStepMatchMjJacSite) {
  JacobianDiffConfig cfg;  // the embedded SO-101, 2000 poses, seed 1
  const auto r = run_jacobian_diff(cfg);
  EXPECT_EQ(r.run.count, 2000);
  EXPECT_EQ(r.run.end_frame, "gripperframe");
  EXPECT_EQ(r.run.joints.size(), 5u);
  EXPECT_LE(r.worst_position_jacobian, kMatchesMujoco);
  EXPECT_LE(r.worst_rotation_jacobian, kMatchesMujoco);
  EXPECT_LE(r.worst_complex_step, kMatchesMujoco);
  // From the MuJoCo-order kernel's frames: the position rows to rounding, the rotation rows (the
  // joint axes themselves) bit for bit.
  EXPECT_LE(r.mujoco_kernel_worst_position_jacobian, 1e-15);
  EXPECT_EQ(r.mujoco_kernel_worst_rotation_jacobian, 0.0);
  for (int pose : {r.worst_position_pose, r.worst_rotation_pose, r.worst_complex_step_pose}) {
    EXPECT_GE(pose, 0);
    EXPECT_LT(pose, 2000);
  }
}

TEST(JacobianDiff, SixJointArmAndBodyEndFrame) {
  JacobianDiffConfig cfg;
  cfg.model = test::arm6();
  cfg.chain = {"tool", "", {}};
  cfg.poses = 300;
  auto r = run_jacobian_diff(cfg);
  EXPECT_EQ(r.run.joints.size(), 6u);
  EXPECT_LE(r.worst_position_jacobian, kMatchesMujoco);
  EXPECT_LE(r.worst_rotation_jacobian, kMatchesMujoco);
  EXPECT_LE(r.worst_complex_step, kMatchesMujoco);

  cfg = {};
  cfg.chain = {"", "lower_arm", {}};  // mj_jacBody
  cfg.poses = 300;
  r = run_jacobian_diff(cfg);
  EXPECT_EQ(r.run.end_frame, "lower_arm");
  EXPECT_LE(r.worst_position_jacobian, kMatchesMujoco);
  EXPECT_LE(r.worst_rotation_jacobian, kMatchesMujoco);
  EXPECT_LE(r.worst_complex_step, kMatchesMujoco);
}

TEST(JacobianDiff, TrapChains) {
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("trap seed " + std::to_string(seed));
    JacobianDiffConfig cfg;
    cfg.model = test::write_temp_xml(test::trap_model_xml(seed, 3), "trap");
    cfg.chain = {"tip", "", {}};
    cfg.poses = 100;
    cfg.seed = seed;
    const auto r = run_jacobian_diff(cfg);
    EXPECT_LE(r.worst_position_jacobian, kMatchesMujoco);
    EXPECT_LE(r.worst_rotation_jacobian, kMatchesMujoco);
    EXPECT_LE(r.worst_complex_step, kMatchesMujoco);
  }
}

TEST(JacobianDiff, RejectsBadInput) {
  expect_refused(run_jacobian_diff, &JacobianDiffConfig::poses, {0, -1});
  expect_refused(run_jacobian_diff, &JacobianDiffConfig::complex_step_h, {0.0, -1e-20, kNan, kInf});
}

// ---- eps-sweep ----------------------------------------------------------------------------

TEST(EpsSweep, LessonListReproducesTheValley) {
  EpsSweepConfig cfg;  // the lesson's six steps, 200 poses, seed 1
  const auto r = run_eps_sweep(cfg);
  ASSERT_EQ(r.rows.size(), 6u);
  const std::vector<double> lesson_steps{1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12};  // the lesson's table
  EXPECT_EQ(lesson_eps(), lesson_steps);
  for (size_t i = 0; i < r.rows.size(); ++i) EXPECT_EQ(r.rows[i].eps, lesson_steps[i]);

  // Forward: truncation on the left, cancellation on the right, bottom near sqrt(u).
  expect_within_a_decade(r.forward.eps, 1e-8);
  EXPECT_LE(r.forward.worst, 1e-7);
  EXPECT_GE(row_at(r, 1e-2).forward, 1e-3);  // the lesson's 2.2e-3
  EXPECT_LE(row_at(r, 1e-2).forward, 5e-3);
  EXPECT_GE(row_at(r, 1e-12).forward, 1e-5);  // the lesson's 1.7e-4

  // Central: bottom near cbrt(u), and deeper.
  expect_within_a_decade(r.central.eps, 1e-5);
  EXPECT_LT(r.central.worst, r.forward.worst);

  // Complex step: no subtraction, so no cancellation at small steps.
  for (const auto& row : r.rows) {
    if (row.eps <= 1e-8) {
      EXPECT_LE(row.complex_step, kMatchesMujoco) << row.eps;
    }
  }

  EXPECT_EQ(r.machine_eps, DBL_EPSILON);
  EXPECT_NEAR(r.sqrt_machine_eps, 1.49e-8, 0.01e-8);
  EXPECT_NEAR(r.cbrt_machine_eps, 6.06e-6, 0.01e-6);
}

TEST(EpsSweep, FineGridLocatesEachMinimum) {
  const auto grid = fine_eps_grid();
  ASSERT_EQ(grid.size(), 53u);
  EXPECT_DOUBLE_EQ(grid.front(), 1e-1);
  EXPECT_DOUBLE_EQ(grid.back(), 1e-14);
  EXPECT_DOUBLE_EQ(grid[4], 1e-2);

  EpsSweepConfig cfg;
  cfg.fine = true;
  cfg.poses = 100;
  const auto r = run_eps_sweep(cfg);
  ASSERT_EQ(r.rows.size(), 53u);
  expect_within_a_decade(r.forward.eps, 1e-8);
  EXPECT_LE(r.forward.worst, 1e-7);
  expect_within_a_decade(r.central.eps, 1e-5);
  EXPECT_LT(r.central.worst, r.forward.worst);
  for (const auto& row : r.rows) {
    if (row.eps <= 1e-8) {
      EXPECT_LE(row.complex_step, kMatchesMujoco) << row.eps;
    }
  }
  // The valley is a valley: both walls rise by orders of magnitude.
  EXPECT_GT(r.rows.front().forward, 1e4 * r.forward.worst);
  EXPECT_GT(r.rows.back().forward, 1e4 * r.forward.worst);
}

TEST(EpsSweep, SameSeedSameRows) {
  EpsSweepConfig cfg;
  cfg.eps = {1e-3, 1e-9};
  cfg.poses = 30;
  cfg.seed = 4;
  const auto a = run_eps_sweep(cfg), b = run_eps_sweep(cfg);
  ASSERT_EQ(a.rows.size(), 2u);
  EXPECT_EQ(to_json(a).dump(), to_json(b).dump());  // every figure, to the last digit
  cfg.seed = 5;
  EXPECT_NE(run_eps_sweep(cfg).rows[0].forward, a.rows[0].forward);
}

TEST(EpsSweep, RejectsBadSteps) {
  for (const std::vector<double>& eps : std::vector<std::vector<double>>{{0.0}, {1e-3, -1e-3}, {kNan}, {kInf}}) {
    EpsSweepConfig cfg;
    cfg.eps = eps;
    cfg.poses = 2;
    EXPECT_THROW(run_eps_sweep(cfg), InputError);
  }
  EpsSweepConfig cfg;
  cfg.fine = true;
  cfg.eps = {1e-3};
  EXPECT_THROW(run_eps_sweep(cfg), InputError);
  cfg = {};
  cfg.poses = 0;
  EXPECT_THROW(run_eps_sweep(cfg), InputError);
}

// ---- rank ---------------------------------------------------------------------------------

TEST(Rank, So101IsFiveOfSixAndThreeOfThree) {
  RankConfig cfg;  // 2000 poses, seed 1
  const auto r = run_rank(cfg);
  EXPECT_EQ(r.dof, 5);
  EXPECT_EQ(r.rank_full, 5);      // 6 x 5: at most 5, and 5 away from singularities
  EXPECT_EQ(r.rank_position, 3);  // 3 x 5
  EXPECT_GT(r.min_singular.min, 0.0);
  EXPECT_LE(r.min_singular.min, r.min_singular.median);
  EXPECT_LE(r.min_singular.median, r.min_singular.max);
  EXPECT_LE(r.min_singular_position.min, r.min_singular_position.median);
  ASSERT_EQ(r.nearest_full.size(), 5u);
  ASSERT_EQ(r.nearest_position.size(), 5u);
  EXPECT_EQ(r.nearest_full.front().min_singular_full, r.min_singular.min);
  EXPECT_EQ(r.nearest_position.front().min_singular_position, r.min_singular_position.min);
  for (size_t i = 1; i < r.nearest_full.size(); ++i)
    EXPECT_LE(r.nearest_full[i - 1].min_singular_full, r.nearest_full[i].min_singular_full);
  EXPECT_EQ(r.nearest_full.front().q.size(), 5u);
}

TEST(Rank, SixJointArmIsFullRank) {
  RankConfig cfg;
  cfg.model = test::arm6();
  cfg.chain = {"tool", "", {}};
  cfg.poses = 500;
  const auto r = run_rank(cfg);
  EXPECT_EQ(r.rank_full, 6);
  EXPECT_EQ(r.rank_position, 3);
}

// Two hinges about one axis through one anchor give two identical columns: the tolerance must
// see through the rounding and report rank 1.
TEST(Rank, CoaxialHingesAreRankOne) {
  const std::string path = test::write_temp_xml(R"(
    <mujoco>
      <worldbody>
        <body name="link" pos="0 0 0.1">
          <!-- armature: two coaxial hinges make the mass matrix singular, which MuJoCo 4 warns about -->
          <joint name="a" type="hinge" axis="0.3 0.4 0.866" pos="0.01 0 0" armature="0.01"/>
          <joint name="b" type="hinge" axis="0.3 0.4 0.866" pos="0.01 0 0" armature="0.01"/>
          <geom type="box" size="0.1 0.02 0.02" pos="0.1 0 0"/>
          <site name="tip" pos="0.2 0.05 0"/>
        </body>
      </worldbody>
    </mujoco>)", "coaxial");
  RankConfig cfg;
  cfg.model = path;
  cfg.chain = {"tip", "", {}};
  cfg.poses = 50;
  const auto r = run_rank(cfg);
  EXPECT_EQ(r.rank_full, 1);
  EXPECT_EQ(r.rank_position, 1);
  ASSERT_EQ(r.ranks_full.size(), 1u);
  EXPECT_EQ(r.ranks_full[0].poses, 50);
}

TEST(Rank, SameSeedSameResult) {
  RankConfig cfg;
  cfg.poses = 100;
  cfg.seed = 7;
  const auto a = run_rank(cfg), b = run_rank(cfg);
  EXPECT_EQ(a.min_singular.median, b.min_singular.median);
  EXPECT_EQ(a.nearest_full.front().q, b.nearest_full.front().q);
  cfg.seed = 8;
  EXPECT_NE(run_rank(cfg).min_singular.median, a.min_singular.median);
}

TEST(Rank, RejectsBadInput) {
  expect_refused(run_rank, &RankConfig::poses, {0, -1});
  expect_refused(run_rank, &RankConfig::rel_tol, {0.0, 1.0, -0.5, kNan});
}

}  // namespace
}  // namespace armkin::experiments

namespace armkin::experiments {
namespace {

// The complex step at eps 1e3 used to read 0.0: cosh(1e3) overflows, every entry was inf or NaN,
// and the summary dropped them. Steps above 1 are now refused; at 1 every column is a number.
TEST(EpsSweep, StepsAboveOneAreRefusedAndOneIsHonest) {
  EpsSweepConfig c;
  c.poses = 5;
  c.eps = {1e3};
  EXPECT_THROW(run_eps_sweep(c), InputError);
  c.eps = {1e300, 1e-6};
  EXPECT_THROW(run_eps_sweep(c), InputError);
  c.eps = {1, 1e-6};
  const EpsSweepResult r = run_eps_sweep(c);
  ASSERT_EQ(r.rows.size(), 2u);
  for (const auto& row : r.rows) {
    EXPECT_TRUE(std::isfinite(row.forward));
    EXPECT_TRUE(std::isfinite(row.central));
    EXPECT_TRUE(std::isfinite(row.complex_step));
  }
  EXPECT_GT(r.rows[0].complex_step, 1e-3);  // truncation at a 1 rad step is large, not 0
  EXPECT_LT(r.rows[1].complex_step, 1e-12);
}

}  // namespace
}  // namespace armkin::experiments
