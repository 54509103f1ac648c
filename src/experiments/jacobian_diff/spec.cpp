// jacobian-diff's spec: its fields (bound to JacobianDiffConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"

namespace armkin::experiments {

nlohmann::json to_json(const experiments::JacobianDiffResult& r) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "jacobian-diff"},
            {"worst_position_jacobian", r.worst_position_jacobian},
            {"worst_position_pose", r.worst_position_pose},
            {"worst_rotation_jacobian", r.worst_rotation_jacobian},
            {"worst_rotation_pose", r.worst_rotation_pose},
            {"worst_complex_step", r.worst_complex_step},
            {"worst_complex_step_pose", r.worst_complex_step_pose},
            {"complex_step_h", r.complex_step_h},
            {"mujoco_kernel",
             {{"worst_position_jacobian", r.mujoco_kernel_worst_position_jacobian},
              {"worst_rotation_jacobian", r.mujoco_kernel_worst_rotation_jacobian}}},
            {"mujoco_version", r.mujoco_version}});
  return j;
}


const Spec<JacobianDiffConfig, JacobianDiffResult>& jacobian_diff_spec() {
  static const Spec<JacobianDiffConfig, JacobianDiffResult> spec(
      {"jacobian-diff", "analytic and complex-step Jacobians against mj_jacSite",
       poses_and_seed<JacobianDiffConfig>(kMaxPoses), run_jacobian_diff});
  return spec;
}

}  // namespace armkin::experiments
