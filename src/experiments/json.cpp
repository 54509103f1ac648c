// Every experiment result as the JSON object that `armkin <command> --json` prints and
// armkin.experiments returns: one to_json per result struct, beside the results.
#include "armkin/experiments/json.hpp"

#include <cmath>


namespace armkin::experiments {

namespace {
const char* kAxisNames[] = {"x", "y", "z"};
}  // namespace

// from cli
nlohmann::json to_json(const experiments::RunInfo& run) {
  return {{"model", run.model},
          {"end_frame", run.end_frame},
          {"joints", run.joints},
          {run.items == experiments::RunInfo::Items::kPoses     ? "poses"
           : run.items == experiments::RunInfo::Items::kTargets ? "targets"
                                                                 : "samples",
           run.count},
          {"seed", run.seed}};
}

// from bench
nlohmann::json to_json(const experiments::BenchResult& r) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "bench"},
            {"dof", r.dof},
            {"repetitions", r.repetitions},
            {"targets", r.targets},
            {"batch_poses", r.batch_poses},
            {"optimized_build", r.optimized},
            {"mujoco_version", r.mujoco_version},
            {"kdl_available", r.kdl_available},
            {"kdl_note", r.kdl_note},
            {"fk_ns", r.fk_ns},
            {"fk_all_frames_ns", r.fk_all_frames_ns},
            {"fk_jacobian_ns", r.fk_jacobian_ns},
            {"fk_mujoco_kernel_ns", r.fk_mujoco_kernel_ns},
            {"fk_simd", r.fk_simd},
            {"ik_us", r.ik_us},
            {"ik_solved_fraction", r.ik_solved_fraction},
            {"ik_dls_us", r.ik_dls_us},
            {"ik_dls_solved_fraction", r.ik_dls_solved_fraction},
            {"mj_kinematics_ns", r.mj_kinematics_ns},
            {"mj_jacobian_ns", r.mj_jacobian_ns},
            {"rne_ns", r.rne_ns},
            {"gravity_ns", r.gravity_ns},
            {"mj_rne_ns", r.mj_rne_ns},
            {"kdl_fk_ns", r.kdl_fk_ns},
            {"kdl_jacobian_ns", r.kdl_jacobian_ns},
            {"kdl_lma_us", r.kdl_lma_us},
            {"kdl_lma_solved_fraction", r.kdl_lma_solved_fraction},
            {"batch_fk_poses_per_s", {{"threads_1", r.batch_fk_poses_per_s_1}, {"threads_2", r.batch_fk_poses_per_s_2}}},
            {"batch_fk_simd", r.batch_fk_simd},
            {"ratios",
             {{"fk_vs_mj", r.fk_vs_mj()},
              {"fk_vs_kdl", r.fk_vs_kdl()},
              {"jacobian_vs_mj", r.jacobian_vs_mj()},
              {"rne_vs_mj", r.rne_vs_mj()},
              {"jacobian_vs_kdl", r.jacobian_vs_kdl()},
              {"ik_vs_kdl_lma", r.ik_vs_kdl_lma()}}}});
  // The batch's ratios (#29) and the figures behind the workspace's.
  j["batch_fk_rotations_poses_per_s_2"] = r.batch_fk_rotations_poses_per_s_2;
  j["batch_fk_avx2_poses_per_s_1"] = r.batch_fk_avx2_poses_per_s_1;
  j["batch_fk_compute_poses_per_s_2"] = r.batch_fk_compute_poses_per_s_2;
  j["workspace_samples"] = r.workspace_samples;
  j["workspace_map_s"] = r.workspace_map_s;
  j["workspace_bare_fk_s"] = r.workspace_bare_fk_s;
  j["ratios"]["batch_simd_speedup"] = r.batch_simd_speedup();
  j["ratios"]["batch_simd_speedup_avx2"] = r.batch_simd_speedup_avx2();
  j["ratios"]["batch_thread_scaling"] = r.batch_thread_scaling();
  j["ratios"]["batch_thread_scaling_compute"] = r.batch_thread_scaling_compute();
  j["ratios"]["workspace_overhead"] = r.workspace_overhead();
  // Per SIMD build (#43): the same ratios, and the figures behind them.
  nlohmann::json by_isa = nlohmann::json::object(), figures = nlohmann::json::object();
  for (const auto& f : r.by_isa) {
    by_isa[f.isa] = {{"batch_simd_speedup", r.batch_simd_speedup(f)},
                     {"workspace_overhead", r.workspace_overhead(f)},
                     {"batch_jacobian_speedup", r.batch_jacobian_speedup(f)}};
    figures[f.isa] = {{"batch_fk_poses_per_s_1", f.batch_fk_poses_per_s_1},
                      {"workspace_map_s", f.workspace_map_s},
                      {"workspace_bare_fk_s", f.workspace_bare_fk_s},
                      {"batch_jacobian_per_s_1", f.batch_jacobian_per_s_1}};
  }
  j["ratios_by_isa"] = by_isa;
  j["figures_by_isa"] = figures;
  return j;
}

// from calibrate
namespace {
nlohmann::json gap_json(const experiments::GapStats& g) { return {{"median_m", g.median_m}, {"worst_m", g.worst_m}}; }
}  // namespace

nlohmann::json to_json(const experiments::CalibrateResult& r, const std::string& written) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : r.parameters) {
    nlohmann::json j{{"name", p.name}, {"unit", p.unit}, {"value", p.value}, {"stderr", p.stderr_}, {"identifiable", p.identifiable},
                     {"held", p.held}};
    if (p.has_truth) j["true_value"] = p.true_value;
    params.push_back(j);
  }
  nlohmann::json unid = nlohmann::json::array();
  for (const auto& u : r.unidentifiable)
    unid.push_back({{"combination", u.text}, {"held", u.held}, {"carried_by", u.carried_by}, {"weights", u.weights}});
  nlohmann::json j{{"command", "calibrate"},
                   {"model", r.model},
                   {"data", r.simulated ? nlohmann::json(nullptr) : nlohmann::json(r.data)},
                   {"params", experiments::to_string(r.params)},
                   {"rows_kind", r.poses ? "poses" : "points"},
                   {"rows", r.rows},
                   {"holdout_rows", r.holdout_rows},
                   {"seed", r.seed},
                   {"out_of_range_rows", r.out_of_range_rows},
                   {"rank", r.rank},
                   {"structural_rank", r.structural_rank},
                   {"rank_note", r.rank_note.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.rank_note)},
                   {"parameter_count", r.parameter_count},
                   {"parameters", params},
                   {"unidentifiable", unid},
                   {"condition", r.condition},
                   {"before", gap_json(r.before)},
                   {"after", gap_json(r.after)},
                   {"holdout", gap_json(r.holdout)}};
  if (r.has_holdout_truth) j["holdout_truth"] = gap_json(r.holdout_truth);
  const auto& g = r.goodness;
  j["goodness_of_fit"] = {{"checked", g.checked},
                          {"expected_noise_m", g.checked ? nlohmann::json(g.expected_noise_m) : nlohmann::json(nullptr)},
                          {"residual_rms_m", g.residual_rms_m},
                          {"ratio", g.checked ? nlohmann::json(g.ratio) : nlohmann::json(nullptr)},
                          {"fired", g.fired},
                          {"message", g.message}};
  j["written_model"] = written.empty() ? nlohmann::json(nullptr) : nlohmann::json(written);
  if (r.simulated) {
    nlohmann::json sweep = nlohmann::json::array();
    for (const auto& s : r.sweep)
      sweep.push_back({{"poses", s.poses},
                       {"fitted", s.fitted},
                       {"median_m", s.fitted ? nlohmann::json(s.median_m) : nlohmann::json(nullptr)},
                       {"worst_m", s.fitted ? nlohmann::json(s.worst_m) : nlohmann::json(nullptr)}});
    j["simulation"] = {{"simulate_params", experiments::to_string(r.simulate_params)},
                       {"noise_m", r.noise_m},
                       {"holdout_truth_before", gap_json(r.holdout_truth_before)},
                       {"sweep", sweep},
                       {"sweep_target_m", experiments::kSweepTargetM},
                       {"poses_needed", r.poses_needed > 0 ? nlohmann::json(r.poses_needed) : nlohmann::json(nullptr)}};
  }
  return j;
}

// from settle_family
namespace {
nlohmann::json group_json(const experiments::GroupStats& g, bool sag = false) {
  nlohmann::json j{{"poses", g.poses}, {"median_gap_m", g.median_gap_m}, {"worst_gap_m", g.worst_gap_m}};
  if (sag) j["median_sag_m"] = g.median_sag_m;
  return j;
}
}  // namespace

nlohmann::json to_json(const experiments::SettleResult& r, bool per_pose) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "settle"},
            {"engine", r.engine},
            {"solved", r.solved},
            {"kp", r.kp},
            {"seconds", r.seconds},
            {"steps", r.steps},
            {"gravity_comp", r.gravity_comp},
            {"start", experiments::to_string(r.start)},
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
                        {"group", experiments::to_string(p.group)},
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

nlohmann::json to_json(const experiments::KpSweepResult& r) {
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
            {"gravity_comp", r.gravity_comp}, {"start", experiments::to_string(r.start)},
            {"method", to_string(r.method)}, {"rows", rows}});
  return j;
}

nlohmann::json to_json(const experiments::LadderResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"name", row.name}, {"value", row.value}, {"unit", row.unit}, {"source", row.source},
                    {"lesson", row.lesson}});
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "ladder"}, {"engine", r.engine}, {"start", experiments::to_string(r.start)},
            {"method", to_string(r.method)}, {"rows", rows}});
  return j;
}

// from workspace
namespace {
nlohmann::json volumes_json(const experiments::WorkspaceVolumes& v) {
  return {{"quarter_l", v.quarter}, {"half_l", v.half}, {"all_l", v.all}, {"change", v.change()},
          {"converged_2pct", v.converged()}};
}
}  // namespace

nlohmann::json to_json(const experiments::WorkspaceResult& r, bool timing) {
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "workspace"},
                   {"voxel_m", r.voxel},
                   {"threads", r.threads},
                   {"grid", {{"nx", r.nx}, {"ny", r.ny}, {"nz", r.nz}, {"origin", r.origin}}},
                   {"memory_bytes", r.memory_bytes},
                   {"floor_z", r.floor_z},
                   {"base", r.base_W},
                   {"reachable", volumes_json(r.reachable)}});
  if (timing) j["seconds"] = r.seconds;
  if (r.usable_checked) {
    j["usable"] = volumes_json(r.usable);
    j["usable_fraction"] = r.usable_fraction();
    j["usable_sample_fraction"] = static_cast<double>(r.usable_samples) / r.samples;
    j["arm_geoms"] = r.arm_geoms;
  }
  if (r.direction_checked) {
    j["dexterous"] = volumes_json(r.dexterous);
    j["direction"] = {{"axis", kAxisNames[r.axis]}, {"direction", r.direction_W}, {"cone_deg", r.cone_deg}};
  }
  nlohmann::json env = nlohmann::json::array();
  for (size_t k = 0; k < r.envelope_z.size(); ++k)
    if (std::isfinite(r.envelope_r[k])) env.push_back({{"z", r.envelope_z[k]}, {"r", r.envelope_r[k]}});
  j["envelope"] = env;
  int below = 0;
  for (unsigned char b : r.target_below_floor) below += b;
  j["ik_targets"] = {{"count", r.targets.size()}, {"below_floor", below}};
  return j;
}

// from model_diff
namespace {
nlohmann::json vec(const Vec3& v) { return {v[0], v[1], v[2]}; }
}  // namespace

namespace {
nlohmann::json gap_json(const experiments::GapSummary& g, bool rotation) {
  nlohmann::json j{{"median_m", g.median_m}, {"worst_m", g.worst_m}};
  if (rotation) j["worst_rotation_deg"] = g.worst_rotation_deg;
  j["worst_pose"] = g.worst_pose;
  j["worst_q"] = g.worst_q;
  return j;
}
}  // namespace

nlohmann::json to_json(const experiments::ModelDiffResult& r) {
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
       {{"kind", experiments::to_string(r.fit.kind)},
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
      {"verdict", r.verdict}};
  if (r.link.present)
    j["link"] = {{"joint", r.link.joint},
                 {"body", r.link.body},
                 {"shift_m", vec(r.link.shift_m)},
                 {"length_change_m", r.link.length_change_m},
                 {"after_median_m", r.link.after_median_m},
                 {"after_worst_m", r.link.after_worst_m}};
  return j;
}

}  // namespace armkin::experiments
