#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/params.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "armkin/error.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/lesson.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/reference.hpp"
#include "armkin/fk.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"

namespace armkin::experiments {

namespace {

// Keeps the largest value seen and the pose it came from (the first pose on a tie).
void keep_worst(double gap, int pose, double& worst, int& worst_pose) {
  if (gap > worst || worst_pose < 0) {
    worst = gap;
    worst_pose = pose;
  }
}

}  // namespace

JacobianDiffResult run_jacobian_diff(const JacobianDiffConfig& config) {
  check_count("{poses}", config.poses, kMaxPoses);
  if (!(std::isfinite(config.complex_step_h) && config.complex_step_h > 0))
    throw InputError("the complex step h must be a finite number > 0");
  ReferenceArm arm = load_reference_arm(config.model, config.chain);
  const Chain& chain = arm.chain;
  const int n = chain.dof();

  JacobianDiffResult r;
  r.run = run_info(arm.model_path, chain, RunInfo::Items::kPoses, config.poses, config.seed);
  r.mujoco_version = arm.mujoco_version;
  r.complex_step_h = config.complex_step_h;

  // Every pose first, then MuJoCo's answers pose by pose.
  Rng rng(config.seed);
  const MemoryRequest memory = count_memory("{poses}", config.poses, 8.0 * n, "for their joint coordinates");
  std::vector<double> qs(static_cast<size_t>(config.poses) * n);
  for (int k = 0; k < config.poses; ++k) sample_q(chain, rng, qs.data() + static_cast<size_t>(k) * n);

  FkWorkspace ws(chain);
  DerivativeWorkspace dws(chain);
  std::vector<double> jacp(3 * n), jacr(3 * n), jacp_cs(3 * n);
  // The reference: mj_kinematics, mj_comPos, then mj_jacSite (mj_jacBody for a body end frame).
  visit_references(arm, qs, true, [&](int k, const mj::ReferencePose& ref) {
    const double* q = qs.data() + static_cast<size_t>(k) * n;
    forward_kinematics(chain, q, ws);
    jacobian(chain, ws, jacp.data(), jacr.data());
    jacobian_complex_step(chain, q, config.complex_step_h, dws, jacp_cs.data());
    keep_worst(max_abs_diff(jacp.data(), ref.jacp.data(), 3 * n), k, r.worst_position_jacobian,
               r.worst_position_pose);
    keep_worst(max_abs_diff(jacr.data(), ref.jacr.data(), 3 * n), k, r.worst_rotation_jacobian,
               r.worst_rotation_pose);
    keep_worst(max_abs_diff(jacp_cs.data(), ref.jacp.data(), 3 * n), k, r.worst_complex_step,
               r.worst_complex_step_pose);
    forward_kinematics(chain, q, ws, FkKernel::kMujoco);
    jacobian(chain, ws, jacp.data(), jacr.data());
    r.mujoco_kernel_worst_position_jacobian =
        worst_of(r.mujoco_kernel_worst_position_jacobian, max_abs_diff(jacp.data(), ref.jacp.data(), 3 * n));
    r.mujoco_kernel_worst_rotation_jacobian =
        worst_of(r.mujoco_kernel_worst_rotation_jacobian, max_abs_diff(jacr.data(), ref.jacr.data(), 3 * n));
  });
  return r;
}

std::vector<double> fine_eps_grid() {
  std::vector<double> grid;
  for (int k = 4; k <= 56; ++k) grid.push_back(std::pow(10.0, -k / 4.0));
  return grid;
}

namespace {

std::vector<double> sweep_steps(const EpsSweepConfig& config) {
  if (config.fine && !config.eps.empty())
    throw ParamError("{fine} chooses its own steps; give either {fine} or {eps}, not both");
  std::vector<double> steps = config.fine ? fine_eps_grid() : config.eps;
  if (steps.empty()) steps = lesson_eps();
  check_count("{eps} (the number of steps)", static_cast<long long>(steps.size()), kMaxEpsSteps);
  for (double e : steps) {
    if (!std::isfinite(e)) throw ParamError("{eps}: every step must be a finite number > 0, got a non-finite one");
    if (!(e >= kMinEps && e <= kMaxEps))
      throw ParamError("{eps}: every step must be from 1e-300 to 1 (rad or m), got " + number_text(e));
  }
  return steps;
}

Valley valley_bottom(const std::vector<EpsRow>& rows, double EpsRow::*column) {
  Valley v;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!std::isfinite(rows[i].*column)) continue;  // a failed row is never the bottom
    if (v.row < 0 || rows[i].*column < v.worst) {
      v.row = static_cast<int>(i);
      v.worst = rows[i].*column;
      v.eps = rows[i].eps;
    }
  }
  return v;
}

}  // namespace

EpsSweepResult run_eps_sweep(const EpsSweepConfig& config) {
  check_count("{poses}", config.poses, kMaxSweepPoses);
  const std::vector<double> steps = sweep_steps(config);
  mj::Arm arm = mj::load_arm(config.model, config.chain);
  const Chain& chain = arm.chain;
  const int n = chain.dof();
  mj::DataPtr data = mj::make_data(arm.model.get());

  EpsSweepResult r;
  r.run = run_info(arm.model_path, chain, RunInfo::Items::kPoses, config.poses, config.seed);
  r.machine_eps = DBL_EPSILON;
  r.sqrt_machine_eps = std::sqrt(DBL_EPSILON);
  r.cbrt_machine_eps = std::cbrt(DBL_EPSILON);

  // The poses and MuJoCo's Jacobian at each, computed once and shared by every step.
  Rng rng(config.seed);
  const size_t dof = static_cast<size_t>(n);
  const MemoryRequest memory =
      count_memory("{poses}", config.poses, 8.0 * 4 * dof, "for their joint coordinates and reference Jacobians");
  std::vector<double> qs(config.poses * dof), ref_jacp(config.poses * 3 * dof);
  mj::ReferencePose ref;
  for (int k = 0; k < config.poses; ++k) {
    sample_q(chain, rng, qs.data() + k * dof);
    mj::reference(arm.model.get(), data.get(), chain, qs.data() + k * dof, true, ref);
    std::copy(ref.jacp.begin(), ref.jacp.end(), ref_jacp.begin() + k * 3 * dof);
  }

  DerivativeWorkspace dws(chain);
  std::vector<double> jac(3 * dof);
  for (double eps : steps) {
    EpsRow row;
    row.eps = eps;
    for (int k = 0; k < config.poses; ++k) {
      const double* q = qs.data() + k * dof;
      const double* want = ref_jacp.data() + k * 3 * dof;
      jacobian_fd(chain, q, eps, FdScheme::kForward, dws, jac.data());
      row.forward = worst_of(row.forward, max_abs_diff(jac.data(), want, 3 * n));
      jacobian_fd(chain, q, eps, FdScheme::kCentral, dws, jac.data());
      row.central = worst_of(row.central, max_abs_diff(jac.data(), want, 3 * n));
      jacobian_complex_step(chain, q, eps, dws, jac.data());
      row.complex_step = worst_of(row.complex_step, max_abs_diff(jac.data(), want, 3 * n));
    }
    r.rows.push_back(row);
  }
  r.forward = valley_bottom(r.rows, &EpsRow::forward);
  r.central = valley_bottom(r.rows, &EpsRow::central);
  return r;
}

namespace {

int numerical_rank(const Eigen::VectorXd& sigma, double rel_tol) {
  if (sigma.size() == 0) return 0;
  const double cutoff = rel_tol * sigma(0);  // JacobiSVD sorts them in decreasing order
  int rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) rank += sigma(i) > cutoff;
  return rank;
}

// seen[rank] is the number of poses with that rank; the ranks seen, ascending.
std::vector<RankCount> counts(const std::vector<int>& seen) {
  std::vector<RankCount> out;
  for (size_t rank = 0; rank < seen.size(); ++rank)
    if (seen[rank] > 0) out.push_back({static_cast<int>(rank), seen[rank]});
  return out;
}

// The most common rank; on a tie, the higher one.
int most_common(const std::vector<int>& seen) {
  int best = 0;
  for (size_t rank = 0; rank < seen.size(); ++rank)
    if (seen[rank] > 0 && seen[rank] >= seen[best]) best = static_cast<int>(rank);
  return best;
}

SingularStats stats_of(const std::vector<double>& v) {
  return {median(v), *std::min_element(v.begin(), v.end()), max_of(v)};
}

// The count poses with the smallest key, smallest first (the earlier pose on a tie).
std::vector<SingularPose> nearest(const std::vector<double>& key, const std::vector<double>& min_full,
                                  const std::vector<double>& min_position, const std::vector<double>& qs,
                                  int dof, int count) {
  std::vector<int> order(key.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&key](int a, int b) { return key[a] < key[b]; });
  order.resize(std::min<size_t>(order.size(), std::max(count, 0)));
  std::vector<SingularPose> out;
  for (int k : order) {
    const double* q = qs.data() + static_cast<size_t>(k) * dof;
    out.push_back({k, min_full[k], min_position[k], std::vector<double>(q, q + dof)});
  }
  return out;
}

}  // namespace

RankResult run_rank(const RankConfig& config) {
  check_count("{poses}", config.poses, kMaxPoses);
  if (!(std::isfinite(config.rel_tol) && config.rel_tol > 0 && config.rel_tol < 1))
    throw InputError("the rank tolerance must be a number in (0, 1)");
  mj::Arm arm = mj::load_arm(config.model, config.chain);
  const Chain& chain = arm.chain;
  const int n = chain.dof();

  RankResult r;
  r.run = run_info(arm.model_path, chain, RunInfo::Items::kPoses, config.poses, config.seed);
  r.dof = n;
  r.rel_tol = config.rel_tol;

  Rng rng(config.seed);
  FkWorkspace ws(chain);
  const size_t dof = static_cast<size_t>(n);
  const MemoryRequest memory = count_memory("{poses}", config.poses, 8.0 * (dof + 2), "for their joint coordinates");
  std::vector<double> qs(config.poses * dof), jac(6 * dof);
  // jacobian() writes row-major jacp then jacr, so the buffer is the 6 x n matrix [jacp; jacr].
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J_map(
      jac.data(), 6, n);
  Eigen::MatrixXd J(6, n), Jp(3, n);  // column-major copies, so that compute() makes no temporary
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_full(6, n), svd_position(3, n);
  // Counts by rank, sized for every possible rank so that the loop never allocates.
  std::vector<int> seen_full(std::min(6, n) + 1), seen_position(std::min(3, n) + 1);
  std::vector<double> min_full(config.poses), min_position(config.poses);
  for (int k = 0; k < config.poses; ++k) {
    double* q = qs.data() + k * dof;
    sample_q(chain, rng, q);
    forward_kinematics(chain, q, ws);
    jacobian(chain, ws, jac.data(), jac.data() + 3 * dof);
    J = J_map;
    Jp = J_map.topRows(3);
    svd_full.compute(J);
    svd_position.compute(Jp);
    // Singular values come sorted in decreasing order: the last is the smallest.
    const Eigen::VectorXd& s_full = svd_full.singularValues();
    const Eigen::VectorXd& s_pos = svd_position.singularValues();
    ++seen_full[numerical_rank(s_full, config.rel_tol)];
    ++seen_position[numerical_rank(s_pos, config.rel_tol)];
    min_full[k] = s_full(s_full.size() - 1);
    min_position[k] = s_pos(s_pos.size() - 1);
  }
  r.rank_full = most_common(seen_full);
  r.rank_position = most_common(seen_position);
  r.ranks_full = counts(seen_full);
  r.ranks_position = counts(seen_position);
  r.min_singular = stats_of(min_full);
  r.min_singular_position = stats_of(min_position);
  r.nearest_full = nearest(min_full, min_full, min_position, qs, n, config.nearest);
  r.nearest_position = nearest(min_position, min_full, min_position, qs, n, config.nearest);
  return r;
}

namespace {
Param poses_param(int def, int max) {
  return {"poses", ArgKind::kInt, std::to_string(def), "", 1, static_cast<double>(max), {}, "number of random poses"};
}
const Param kSeedParam{"seed", ArgKind::kSeed, "1", "", 0, 0, {}, "random seed"};

// The chain, poses and seed: all that jacobian-diff and rank take.
template <class Config>
Config poses_config(const Args& args) {
  Config c = chain_config<Config>(args);
  c.poses = static_cast<int>(args.integer("poses"));
  c.seed = args.seed("seed");
  return c;
}
}  // namespace

const ExperimentParams& jacobian_diff_params() {
  static const ExperimentParams d{"jacobian-diff", "analytic and complex-step Jacobians against mj_jacSite",
                                  {poses_param(2000, kMaxPoses), kSeedParam}};
  return d;
}

JacobianDiffConfig jacobian_diff_config(const Args& args) { return poses_config<JacobianDiffConfig>(args); }

nlohmann::json run_jacobian_diff_json(const Args& args) { return to_json(run_jacobian_diff(jacobian_diff_config(args))); }

const ExperimentParams& eps_sweep_params() {
  static const ExperimentParams d{
      "eps-sweep",
      "finite-difference step sweep against mj_jacSite",
      {{"eps", ArgKind::kNumbers, "", "m or rad", 0, 0, {}, "comma-separated steps (default: 1e-2,1e-4,...,1e-12)", "",
        true},
       {"fine", ArgKind::kFlag, "", "", 0, 0, {}, "1e-1 to 1e-14, four steps a decade"},
       poses_param(200, kMaxSweepPoses),
       kSeedParam}};
  return d;
}

EpsSweepConfig eps_sweep_config(const Args& args) {
  EpsSweepConfig c = poses_config<EpsSweepConfig>(args);
  if (args.given("eps")) c.eps = args.numbers("eps");  // "" is an empty list, not the default
  c.fine = args.flag("fine");
  return c;
}

nlohmann::json run_eps_sweep_json(const Args& args) { return to_json(run_eps_sweep(eps_sweep_config(args))); }

const ExperimentParams& rank_params() {
  static const ExperimentParams d{"rank", "rank and smallest singular value of the Jacobian",
                                  {poses_param(2000, kMaxPoses), kSeedParam}};
  return d;
}

RankConfig rank_config(const Args& args) { return poses_config<RankConfig>(args); }

nlohmann::json run_rank_json(const Args& args) { return to_json(run_rank(rank_config(args))); }

}  // namespace armkin::experiments
