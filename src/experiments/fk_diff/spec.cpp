// fk-diff's spec: its fields (bound to FkDiffConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"

namespace armkin::experiments {

OffsetsFrom parse_offsets_from(const std::string& name) {
  return parse_param_name(kOffsetsFromNames, name, "{offsets_from}"_marks, "sources");
}
const char* to_string(OffsetsFrom o) { return name_of(kOffsetsFromNames, o); }
Reader parse_reader(const std::string& name) { return parse_name(kReaderNames, name, "reader", "readers"); }
std::string reader_name(Reader reader) { return name_of(kReaderNames, reader); }

nlohmann::json to_json(const FkDiffResult& r, bool per_body) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "fk-diff"},
            {"worst_position_m", r.worst_position_m},
            {"worst_position_pose", r.worst_position_pose},
            {"worst_rotation", r.worst_rotation},
            {"worst_rotation_pose", r.worst_rotation_pose},
            {"worst_axis", r.worst_axis},
            {"worst_anchor_m", r.worst_anchor_m},
            {"kernel", "fast"},
            {"mujoco_kernel", {{"worst_position_m", r.mujoco_kernel_worst_position_m},
                               {"worst_rotation", r.mujoco_kernel_worst_rotation}}},
            {"mujoco_version", r.mujoco_version},
            {"offsets_from", experiments::to_string(r.offsets_from)}});
  if (r.offsets_from == experiments::OffsetsFrom::kText) j["text_vs_compiled"] = r.text_vs_compiled;
  j["reader"] = r.reader;
  if (per_body)
    for (const auto& f : r.per_body)
      j["per_body"].push_back({{"frame", f.body}, {"position_m", f.position_m}, {"rotation", f.rotation}});
  return j;
}

const Spec<FkDiffConfig, FkDiffResult>& fk_diff_spec() {
  using C = FkDiffConfig;
  static const Spec<C, FkDiffResult> spec({
      .command = "fk-diff",
      .summary = "armkin's FK against mj_kinematics over random poses",
      .fields = {poses_field<C>(kMaxPoses), seed_field<C>(),
                 Field(&C::offsets_from, "offsets_from",
                       "where armkin's chain gets its numbers: compiled (MuJoCo's compiled model) or text (the model "
                       "file as written, read with tinyxml2)")
                     .names(kOffsetsFromNames, "sources"),
                 Field(&C::reader, "reader",
                       "who reads the file for armkin's chain: mujoco (the compiled model) or urdfdom (a URDF, "
                       "without MuJoCo)")
                     .names(kReaderNames, "readers"),
                 Field(&C::per_body, "per_body", "frame-by-frame table for the worst pose")},
      .run = run_fk_diff,
      .json = [](const FkDiffResult& r, const C& c) { return to_json(r, c.per_body); },
  });
  return spec;
}

}  // namespace armkin::experiments
