// calibrate's spec: its fields (bound to CalibrateConfig), the checks across them (each mode's
// values refused in the other) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/calibrate.hpp"
#include "armkin/experiments/framework/spec.hpp"

namespace armkin::experiments {

namespace {
nlohmann::json gap_json(const GapStats& g) { return {{"median_m", g.median_m}, {"worst_m", g.worst_m}}; }
}  // namespace

nlohmann::json to_json(const CalibrateResult& r, const ParamSpelling& spell) {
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
                   {"params", to_string(r.params)},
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
                          {"message", render_marked(g.message, spell)}};
  j["written_model"] = r.written_model.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.written_model);
  if (r.simulated) {
    nlohmann::json sweep = nlohmann::json::array();
    for (const auto& s : r.sweep)
      sweep.push_back({{"poses", s.poses},
                       {"fitted", s.fitted},
                       {"median_m", s.fitted ? nlohmann::json(s.median_m) : nlohmann::json(nullptr)},
                       {"worst_m", s.fitted ? nlohmann::json(s.worst_m) : nlohmann::json(nullptr)}});
    j["simulation"] = {{"simulate_params", to_string(r.simulate_params)},
                       {"noise_m", r.noise_m},
                       {"holdout_truth_before", gap_json(r.holdout_truth_before)},
                       {"sweep", sweep},
                       {"sweep_target_m", kSweepTargetM},
                       {"poses_needed", r.poses_needed > 0 ? nlohmann::json(r.poses_needed) : nlohmann::json(nullptr)}};
  }
  return j;
}

namespace {
// Values of the other mode would be silently ignored: refused, naming the mode.
void check_mode(const CalibrateConfig& c, const Given& given) {
  if (!c.simulate) {
    for (const char* name : {"poses", "noise", "no_sweep"})
      if (given(name)) throw ParamError(param_mark(name) + " applies to {simulate} only, not to {data}"_marks);
    if (given("simulate_params")) throw ParamError("{simulate_params} needs {simulate}"_marks);
  } else {
    for (const char* name : {"degrees", "allow_out_of_range"})
      if (given(name)) throw ParamError(param_mark(name) + " applies to {data} only, not to {simulate}"_marks);
    if (given("expected_noise"))
      throw ParamError("{expected_noise} applies to {data} only, not to {simulate} (its noise is {noise})"_marks);
  }
  check_calibrate_config(c);
  check_calibrate_output(c);
}
}  // namespace

const Spec<CalibrateConfig, CalibrateResult>& calibrate_spec() {
  using C = CalibrateConfig;
  const Param expected_noise{"expected_noise", ArgKind::kReal, "", "m", 0, 0, {},
                             "per-axis noise of the measured points, m (real data)", "", true};
  const Param no_sweep{"no_sweep", ArgKind::kFlag, "", "", 0, 0, {}, "with {simulate}: skip the N = 10, 20, 40, 80 sweep"};
  static const Spec<C, CalibrateResult> spec({
      .command = "calibrate",
      .summary = "fit the model to measurements of the arm that was built",
      .fields = {Field(&C::data, "data", "CSV of joint readings and measured tool points (or poses)").optional(),
                 Field(&C::degrees, "degrees", "the CSV's joint angles are in degrees"),
                 Field(&C::allow_out_of_range, "allow_out_of_range", "keep rows whose angles are outside the joint limits"),
                 Field(&C::params, "params", "what to fit: zeros, zeros+frames, links").names(kCalibLevelNames, "choices"),
                 Field(&C::holdout, "holdout", "fraction of the rows held out of the fit").bounds(0.0, kMaxHoldout),
                 seed_field<C>(),
                 // Its own words: the floor below which a residual is rounding.
                 custom_field<C>(expected_noise,
                                 [](const Args& args, C& c) {
                                   if (args.given("expected_noise")) c.expected_noise_m = args.number("expected_noise");
                                 }),
                 Field(&C::simulate, "simulate", "make the data from a perturbed copy of the model"),
                 Field(&C::simulate_params, "simulate_params", "with {simulate}: perturb this level (default: {params})")
                     .names(kCalibLevelNames, "choices"),
                 Field(&C::poses, "poses", "with {simulate}: rows to make").bounds(kMinSimulatedPoses, kMaxSimulatedPoses),
                 Field(&C::noise_m, "noise", "with {simulate}: Gaussian noise per axis, m").unit("m").bounds(0.0, kMaxSimulatedNoiseM),
                 custom_field<C>(no_sweep, [](const Args& args, C& c) { c.sweep = !args.flag("no_sweep"); }),
                 Field(&C::write_model, "write_model", "write the calibrated chain as an MJCF file")},
      .run = run_calibrate,
      .validate = check_mode,
  });
  return spec;
}

}  // namespace armkin::experiments
