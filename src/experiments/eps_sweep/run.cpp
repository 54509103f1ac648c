// eps-sweep's run: the finite-difference step sweep against mj_jacSite.
#include "armkin/experiments/jacobian.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/reference.hpp"
#include "armkin/fk.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "armkin/experiments/lesson/figures.hpp"

namespace armkin::experiments {
std::vector<double> fine_eps_grid() {
  std::vector<double> grid;
  for (int k = 4; k <= 56; ++k) grid.push_back(std::pow(10.0, -k / 4.0));
  return grid;
}

namespace {

std::vector<double> sweep_steps(const EpsSweepConfig& config) {
  if (config.fine && !config.eps.empty())
    throw ParamError("{fine} chooses its own steps; give either {fine} or {eps}, not both"_marks);
  std::vector<double> steps = config.fine ? fine_eps_grid() : config.eps;
  if (steps.empty()) steps = lesson_eps();
  check_count("{eps} (the number of steps)"_marks, static_cast<long long>(steps.size()), kMaxEpsSteps);
  for (double e : steps) {
    if (!std::isfinite(e)) throw ParamError("{eps}: every step must be a finite number > 0, got a non-finite one"_marks);
    if (!(e >= kMinEps && e <= kMaxEps))
      throw ParamError("{eps}: every step must be from 1e-300 to 1 (rad or m), got "_marks + number_text(e));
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
  check_count("{poses}"_marks, config.poses, kMaxSweepPoses);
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
      count_memory("{poses}"_marks, config.poses, 8.0 * 4 * dof, "for their joint coordinates and reference Jacobians");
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

}  // namespace armkin::experiments
