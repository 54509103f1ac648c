// dynamics-diff's spec: its fields (bound to DynamicsDiffConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/dynamics_diff.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"

namespace armkin::experiments {

nlohmann::json to_json(const DynamicsDiffResult& r, bool per_body) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "dynamics-diff"},
            {"worst_gravity_nm", r.worst_gravity_nm},
            {"worst_gravity_pose", r.worst_gravity_pose},
            {"worst_gravity_relative", r.worst_gravity_relative},
            {"worst_gravity_relative_pose", r.worst_gravity_relative_pose},
            {"worst_rne_nm", r.worst_rne_nm},
            {"worst_rne_pose", r.worst_rne_pose},
            {"worst_rne_relative", r.worst_rne_relative},
            {"worst_rne_relative_pose", r.worst_rne_relative_pose},
            {"mujoco_version", r.mujoco_version},
            {"notes", r.notes}});
  if (per_body) {
    j["per_body"] = nlohmann::json::array();
    for (const auto& f : r.per_body)
      j["per_body"].push_back({{"body", f.body}, {"joint", f.joint}, {"ours", f.ours}, {"mujoco", f.mujoco}, {"gap", f.gap}});
    j["first_divergence"] = r.first_divergence.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.first_divergence);
  }
  return j;
}

const Spec<DynamicsDiffConfig, DynamicsDiffResult>& dynamics_diff_spec() {
  using C = DynamicsDiffConfig;
  static const Spec<C, DynamicsDiffResult> spec({
      .command = "dynamics-diff",
      .summary = "armkin's inverse dynamics against mj_rne over random poses, velocities and accelerations",
      .fields = {poses_field<C>(kMaxPoses), seed_field<C>(),
                 Field(&C::per_body, "per_body", "joint-by-joint table for the worst pose")},
      .run = run_dynamics_diff,
      .json = [](const DynamicsDiffResult& r, const C& c) { return to_json(r, c.per_body); },
  });
  return spec;
}

}  // namespace armkin::experiments
