// Experiment 2: the end-frame Jacobian three ways (analytic, finite differences, complex step)
// against mj_jacSite, the finite-difference step sweep, and the rank of the Jacobian.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "armkin/chain.hpp"
#include <nlohmann/json_fwd.hpp>

#include "armkin/experiments/params.hpp"
#include "armkin/experiments/run_info.hpp"

namespace armkin::experiments {

template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp

// ---- jacobian-diff ------------------------------------------------------------------------

struct JacobianDiffConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  int poses = 2000;
  uint64_t seed = 1;
  double complex_step_h = 1e-20;  // rad or m; tiny, since the complex step has no cancellation
};

struct JacobianDiffResult {
  RunInfo run;  // model, end frame, joints, poses, seed
  std::string mujoco_version;
  double complex_step_h = 0;
  // Each: max over poses and entries of |ours - mj_jacSite| (mj_jacBody for a body end frame).
  double worst_position_jacobian = 0;  // analytic jacp, m/rad (m/m for a slide)
  int worst_position_pose = -1;        // index of the pose that gave it
  double worst_rotation_jacobian = 0;  // analytic jacr, rad/rad
  int worst_rotation_pose = -1;
  double worst_complex_step = 0;  // complex-step jacp, m/rad
  int worst_complex_step_pose = -1;
  // The analytic Jacobian from the MuJoCo-order FK kernel's frames instead of the fast kernel's.
  double mujoco_kernel_worst_position_jacobian = 0;
  double mujoco_kernel_worst_rotation_jacobian = 0;
};

JacobianDiffResult run_jacobian_diff(const JacobianDiffConfig& config);

// The result as its --json object, and the spec (src/experiments/jacobian_diff/).
nlohmann::json to_json(const JacobianDiffResult& r);
const Spec<JacobianDiffConfig, JacobianDiffResult>& jacobian_diff_spec();

// ---- eps-sweep ----------------------------------------------------------------------------

// The --fine grid: 1e-1 down to 1e-14, four points a decade (53 steps).
std::vector<double> fine_eps_grid();

// The steps eps-sweep accepts. Above 1 the complex step is meaningless: sin(q + i h) grows as
// cosh(h), which overflows past h = 710 (at 1e3 and 1e300 every complex-step entry was inf or
// NaN, which a summary that dropped NaN showed as 0.0). Below 1e-300 the step is subnormal.
inline constexpr double kMinEps = 1e-300, kMaxEps = 1;

struct EpsSweepConfig {
  std::string model;
  ChainSpec chain;
  std::vector<double> eps;  // empty: the lesson's steps, lesson_eps() (or the fine grid with fine)
  bool fine = false;        // use fine_eps_grid(); not together with a non-empty eps
  int poses = 200;
  uint64_t seed = 1;
};

struct EpsRow {
  double eps = 0;           // step, rad or m (also the complex step's h)
  double forward = 0;       // worst |forward difference - mj_jacSite| over poses and jacp entries
  double central = 0;       // the same for central differences
  double complex_step = 0;  // the same for the complex step with h = eps
};

struct Valley {
  double eps = 0;    // the step with the smallest worst disagreement
  double worst = 0;  // that disagreement, m/rad
  int row = -1;      // its index in rows
};

struct EpsSweepResult {
  RunInfo run;  // model, end frame, joints, poses, seed
  std::vector<EpsRow> rows;  // in the order the steps were given
  Valley forward, central;
  double machine_eps = 0;  // DBL_EPSILON, the unit of round-off u
  double sqrt_machine_eps = 0;  // where theory puts the forward valley
  double cbrt_machine_eps = 0;  // where theory puts the central valley
};

// Throws InputError for poses < 1, an empty step list, or a step that is not finite and > 0.
EpsSweepResult run_eps_sweep(const EpsSweepConfig& config);

nlohmann::json to_json(const EpsSweepResult& r);
const Spec<EpsSweepConfig, EpsSweepResult>& eps_sweep_spec();  // src/experiments/eps_sweep/

// ---- rank ---------------------------------------------------------------------------------

struct RankConfig {
  std::string model;
  ChainSpec chain;
  int poses = 2000;
  uint64_t seed = 1;
  // A singular value counts towards the rank when it exceeds rel_tol times the largest one. Far
  // above rounding (~1e-16) and far below what random poses come near (see docs/jacobians.md).
  double rel_tol = 1e-10;
  int nearest = 5;  // how many poses nearest to a singularity to report
};

struct SingularPose {
  int pose = -1;
  double min_singular_full = 0;      // smallest singular value of the 6 x n Jacobian
  double min_singular_position = 0;  // smallest singular value of the 3 x n jacp
  std::vector<double> q;             // (dof) the pose's coordinates, rad or m
};

struct SingularStats {
  double median = 0, min = 0, max = 0;  // of the smallest singular value over the poses
};

struct RankCount {
  int rank = 0;
  int poses = 0;
};

struct RankResult {
  RunInfo run;  // model, end frame, joints, poses, seed
  int dof = 0;
  double rel_tol = 0;
  int rank_full = 0;      // the most common rank of the 6 x n Jacobian [jacp; jacr]
  int rank_position = 0;  // the most common rank of the 3 x n jacp
  std::vector<RankCount> ranks_full, ranks_position;  // every rank seen, ascending
  SingularStats min_singular;           // full Jacobian (mixed units: m/rad and rad/rad)
  SingularStats min_singular_position;  // jacp, m/rad
  std::vector<SingularPose> nearest_full;      // smallest min_singular_full first
  std::vector<SingularPose> nearest_position;  // smallest min_singular_position first
};

// Singular values by Eigen's JacobiSVD of the analytic Jacobian (which matches mj_jacSite).
RankResult run_rank(const RankConfig& config);

nlohmann::json to_json(const RankResult& r);
const Spec<RankConfig, RankResult>& rank_spec();  // src/experiments/rank/

}  // namespace armkin::experiments
