// The settle family's results as JSON (settle, kp-sweep, ladder: one group figure shared).
#include <nlohmann/json.hpp>

#include "armkin/experiments/json.hpp"
#include "armkin/experiments/settle.hpp"

namespace armkin::experiments {

namespace {
nlohmann::json group_json(const GroupStats& g, bool sag = false) {
  nlohmann::json j{{"poses", g.poses}, {"median_gap_m", g.median_gap_m}, {"worst_gap_m", g.worst_gap_m}};
  if (sag) j["median_sag_m"] = g.median_sag_m;
  return j;
}
}  // namespace

nlohmann::json to_json(const SettleResult& r, bool per_pose) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "settle"},
            {"engine", r.engine},
            {"solved", r.solved},
            {"kp", r.kp},
            {"seconds", r.seconds},
            {"steps", r.steps},
            {"gravity_comp", r.gravity_comp},
            {"start", to_string(r.start)},
            {"method", to_string(r.method)},
            {"compensate", r.compensate},
            {"free", group_json(r.free, r.compensate)},
            {"contact", group_json(r.contact, r.compensate)},
            {"self_contact", group_json(r.self_contact, r.compensate)},
            {"unsettled", r.unsettled},
            {"unsettled_speed_mps", r.unsettled_speed},
            {"predicted_over_measured", r.predicted_over_measured},
            {"predicted_median_m", r.predicted_median_m},
            {"predicted_ours_over_measured", r.predicted_ours_over_measured},
            {"predicted_ours_median_m", r.predicted_ours_median_m},
            {"gravity_ours_vs_mujoco_nm", r.gravity_ours_vs_mujoco_nm},
            {"friction_band_median_m", r.friction_band_median_m},
            {"warnings", r.warnings}});
  if (!r.first_warning.empty()) j["first_warning"] = r.first_warning;
  if (r.compensate) {
    nlohmann::json clipped = nlohmann::json::array();
    for (int k : r.clipped_poses) clipped.push_back({{"index", k}, {"joints", r.poses[k].clipped}});
    j["clipped_poses"] = clipped;
  }
  if (per_pose) {
    nlohmann::json poses = nlohmann::json::array();
    for (const auto& p : r.poses) {
      nlohmann::json pj{{"index", p.index},
                        {"group", to_string(p.group)},
                        {"target_m", p.target},
                        {"q_cmd", p.q_cmd},
                        {"p_WE_m", p.p_WE},
                        {"gap_m", p.gap_m},
                        {"speed_mps", p.speed},
                        {"deepest_m", p.deepest_m}};
      if (p.predicted_m >= 0) pj["predicted_m"] = p.predicted_m;
      if (p.predicted_ours_m >= 0) pj["predicted_ours_m"] = p.predicted_ours_m;
      if (r.compensate) pj["sag_m"] = p.sag_m;
      if (p.friction_band_m >= 0) pj["friction_band_m"] = p.friction_band_m;
      poses.push_back(pj);
    }
    j["poses"] = poses;
  }
  return j;
}

nlohmann::json to_json(const KpSweepResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"kp", row.kp},
                    {"free", group_json(row.free)},
                    {"contact", group_json(row.contact)},
                    {"self_contact", row.self_contact},
                    {"unsettled", row.unsettled},
                    {"predicted_over_measured", row.predicted_over_measured}});
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "kp-sweep"}, {"engine", r.engine},
            {"seconds", r.seconds},
            {"gravity_comp", r.gravity_comp}, {"start", to_string(r.start)},
            {"method", to_string(r.method)}, {"rows", rows}});
  return j;
}

nlohmann::json to_json(const LadderResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"name", row.name}, {"value", row.value}, {"unit", row.unit}, {"source", row.source},
                    {"lesson", row.lesson}});
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ladder"}, {"engine", r.engine}, {"start", to_string(r.start)},
            {"method", to_string(r.method)}, {"rows", rows}});
  return j;
}

}  // namespace armkin::experiments
