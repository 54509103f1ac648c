// model-diff's spec: its fields (bound to ModelDiffConfig, two model files and no chain options)
// and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/model_diff.hpp"

namespace armkin::experiments {

FitKind parse_fit_kind(const std::string& name) { return parse_param_name(kFitKindNames, name, "{fit}"_marks, "choices"); }
const char* to_string(FitKind kind) { return name_of(kFitKindNames, kind); }

namespace {
nlohmann::json vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

nlohmann::json gap_json(const GapSummary& g, bool rotation) {
  nlohmann::json j{{"median_m", g.median_m}, {"worst_m", g.worst_m}};
  if (rotation) j["worst_rotation_deg"] = g.worst_rotation_deg;
  j["worst_pose"] = g.worst_pose;
  j["worst_q"] = g.worst_q;
  return j;
}
}  // namespace

nlohmann::json to_json(const ModelDiffResult& r, const ParamSpelling& spell) {
  nlohmann::json map = nlohmann::json::array();
  for (const auto& [a, b] : r.joint_map) map.push_back({a, b});
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& row : r.joints)
    joints.push_back({{"a", row.a},
                      {"b", row.b},
                      {"anchor_gap_m", row.anchor_gap_m},
                      {"axis_gap_deg", row.axis_gap_deg},
                      {"range_a", {row.range_a[0], row.range_a[1]}},
                      {"range_b", {row.range_b[0], row.range_b[1]}},
                      {"diverges", row.diverges}});
  nlohmann::json unid = nlohmann::json::array();
  for (const auto& u : r.fit.unidentifiable) {
    nlohmann::json j{{"params", u.params}, {"meaning", u.meaning}};
    if (u.has_combined) {
      j["combined_rad"] = u.combined;
      j["combined_in"] = u.combined_in;
    }
    unid.push_back(j);
  }
  nlohmann::json j{
      {"command", "model-diff"},
      {"model_a", r.model_a},
      {"model_b", r.model_b},
      {"frame_a", r.frame_a},
      {"frame_b", r.frame_b},
      {"joint_map", map},
      {"poses", r.poses},
      {"seed", r.seed},
      {"raw", gap_json(r.raw, true)},
      {"joints", joints},
      {"tool", {{"position_gap_m", r.tool_gap_m}, {"rotation_gap_deg", r.tool_rotation_gap_deg}, {"diverges", r.tool_diverges}}},
      {"first_divergence", r.first_divergence.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.first_divergence)},
      {"fit",
       {{"kind", to_string(r.fit.kind)},
        {"joint_offsets_rad", r.fit.joint_offsets_rad},
        {"joint_signs", r.fit.joint_signs},
        {"base", {{"xyz_m", vec(r.fit.base_xyz_m)}, {"rotvec_rad", vec(r.fit.base_rotvec_rad)}}},
        {"tool", {{"xyz_m", vec(r.fit.tool_xyz_m)}, {"rotvec_rad", vec(r.fit.tool_rotvec_rad)}, {"axes_of", r.fit.tool_body}}},
        {"rank", r.fit.rank},
        {"identifiable", r.fit.identifiable},
        {"poses_needed", r.fit.poses_needed},
        {"params", r.fit.params},
        {"starts", r.fit.starts},
        {"unidentifiable", unid}}},
      {"after_fit", gap_json(r.after_fit, true)},
      {"verdict", render_marked(r.verdict, spell)}};
  if (r.link.present)
    j["link"] = {{"joint", r.link.joint},
                 {"body", r.link.body},
                 {"shift_m", vec(r.link.shift_m)},
                 {"length_change_m", r.link.length_change_m},
                 {"after_median_m", r.link.after_median_m},
                 {"after_worst_m", r.link.after_worst_m}};
  if (!r.render.empty()) j["render"] = r.render;  // only when drawn: a run without keeps its JSON
  return j;
}

const Spec<ModelDiffConfig, ModelDiffResult>& model_diff_spec() {
  using C = ModelDiffConfig;
  const Param joint_map{"joint_map", ArgKind::kText, "", "", 0, 0, {},
                        "joint pairs a1:b1,a2:b2,... (default: the joints on both paths, by name)", "", true};
  static const Spec<C, ModelDiffResult> spec({
      .command = "model-diff",
      .summary = "where two model files of one arm disagree, and what explains it",
      .fields = {Field(&C::model_a, "a", "model file A (MJCF or URDF)").positional("A"),
                 Field(&C::model_b, "b", "model file B (MJCF or URDF)").positional("B"),
                 Field(&C::frame_a, "frame_a", "tool frame of A: a site or a body"),
                 Field(&C::frame_b, "frame_b", "tool frame of B: a site or a body"),
                 custom_field<C>(joint_map,
                                 [](const Args& args, C& c) {
                                   if (args.given("joint_map")) c.joint_map = parse_joint_map(args.text("joint_map"));
                                 }),
                 poses_field<C>(kMaxModelDiffPoses), seed_field<C>(),
                 Field(&C::fit, "fit", "what to fit: none, zeros (joint zeros and signs), frames (base and tool), all")
                     .names(kFitKindNames, "choices"),
                 Field(&C::render, "render",
                       "also draw model A at the worst pose with both tool frames and the gap between them (a PNG file)")},
      .run = run_model_diff,
      .validate =
          [](const C& c, const Given&) {
            check_model_diff_config(c);
            check_model_diff_picture(c);
          },
      .chain = false,
  });
  return spec;
}

}  // namespace armkin::experiments
