// jacobian-diff's run: analytic and complex-step Jacobians against mj_jacSite.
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
  check_count("{poses}"_marks, config.poses, kMaxPoses);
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
  const MemoryRequest memory = count_memory("{poses}"_marks, config.poses, 8.0 * n, "for their joint coordinates");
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

}  // namespace armkin::experiments
