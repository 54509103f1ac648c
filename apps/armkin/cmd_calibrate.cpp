// calibrate: fit the model to measurements of the arm that was built, and say what the data can
// and cannot tell.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "armkin/error.hpp"
#include "armkin/experiments/calibrate.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/text.hpp"
#include "cmd_calibrate.hpp"
#include "declared.hpp"
#include "parse.hpp"

namespace armkin::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// A parameter value in readable units: mm or degrees.
std::string readable(double v, const std::string& unit) {
  if (std::isnan(v)) return "-";
  return unit == "m" ? format_fixed(v * 1e3, 4) + " mm" : format_fixed(v * kDeg, 4) + " deg";
}

}  // namespace

void print_table(const experiments::CalibrateResult& r, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "calibrate: fit the model to measured tool {}\n", r.poses ? "poses" : "points");
  fmt::format_to(std::back_inserter(out), "  model   {}\n", r.model);
  if (r.simulated)
    fmt::format_to(std::back_inserter(out), "  data    simulated: errors at --params {}, noise {} per axis (seed {})\n", experiments::to_string(r.simulate_params),
               format_mm(r.noise_m, 3), r.seed);
  else
    fmt::format_to(std::back_inserter(out), "  data    {}\n", r.data);
  fmt::format_to(std::back_inserter(out), "  rows    {} fitted, {} held out (seed {})\n", r.rows, r.holdout_rows, r.seed);
  fmt::format_to(std::back_inserter(out), "  params  {}: {} parameters, rank {}, condition {:.3g}\n\n", experiments::to_string(r.params), r.parameter_count, r.rank,
             r.condition);
  if (!r.rank_note.empty()) fmt::format_to(std::back_inserter(out), "  not a finding: {}\n\n", r.rank_note);
  if (r.simulated)
    fmt::format_to(std::back_inserter(out), "  {:<22} {:>14} {:>13} {:>14}\n", "parameter", "fitted", "std error", "true");
  else
    fmt::format_to(std::back_inserter(out), "  {:<22} {:>14} {:>13}\n", "parameter", "fitted", "std error");
  for (const auto& p : r.parameters) {
    const std::string note = p.held                 ? "  held (unidentifiable)"
                             : !r.rank_note.empty() ? "  not a finding (rank)"
                             : p.identifiable       ? ""
                                                    : "  carries a combination";
    if (r.simulated)
      fmt::format_to(std::back_inserter(out), "  {:<22} {:>14} {:>13} {:>14}{}\n", p.name, readable(p.value, p.unit), readable(p.stderr_, p.unit),
                 readable(p.true_value, p.unit), note);
    else
      fmt::format_to(std::back_inserter(out), "  {:<22} {:>14} {:>13}{}\n", p.name, readable(p.value, p.unit), readable(p.stderr_, p.unit), note);
  }
  if (!r.unidentifiable.empty()) {
    fmt::format_to(std::back_inserter(out), "\n  unidentifiable from this data ({}): one of each held at its model value\n", r.unidentifiable.size());
    for (const auto& u : r.unidentifiable) fmt::format_to(std::back_inserter(out), "    {}\n", u.text);
  }
  fmt::format_to(std::back_inserter(out), "\n  tool-point error          median        worst\n");
  auto row = [&out](const char* name, const experiments::GapStats& g) {
    if (g.rows == 0)
      fmt::format_to(std::back_inserter(out), "  {:<22} {:>12} {:>12}\n", name, "-", "-");
    else
      fmt::format_to(std::back_inserter(out), "  {:<22} {:>12} {:>12}\n", name, format_mm(g.median_m, 4), format_mm(g.worst_m, 4));
  };
  row("before, fitted rows", r.before);
  row("after, fitted rows", r.after);
  row("after, held out", r.holdout);
  if (r.has_holdout_truth) {
    row("held out vs truth", r.holdout_truth);
    row("  (before the fit)", r.holdout_truth_before);
  }
  fmt::format_to(std::back_inserter(out), "\n  goodness of fit: {}\n", experiments::render_marked(r.goodness.message, flag_spelling));
  if (!r.sweep.empty()) {
    fmt::format_to(std::back_inserter(out), "\n  poses needed (fresh poses, {} test poses against the truth)\n", experiments::kSweepTestPoses);
    for (const auto& s : r.sweep) {
      if (s.fitted)
        fmt::format_to(std::back_inserter(out), "    N = {:<3}  median {}  worst {}\n", s.poses, format_mm(s.median_m, 4), format_mm(s.worst_m, 4));
      else
        fmt::format_to(std::back_inserter(out), "    N = {:<3}  fewer poses than identifiable parameters\n", s.poses);
    }
    if (r.poses_needed > 0)
      fmt::format_to(std::back_inserter(out), "    {} poses give a held-out error under {} against the truth\n", r.poses_needed, format_mm(experiments::kSweepTargetM, 1));
    else
      fmt::format_to(std::back_inserter(out), "    no size up to {} gives a held-out error under {}\n", experiments::kSweepSizes[3], format_mm(experiments::kSweepTargetM, 1));
  }
  if (!r.written_model.empty())
    fmt::format_to(std::back_inserter(out), "\n  calibrated model written to {}\n", r.written_model);
}

void add_calibrate_command(Registry& reg) {
  add_spec_command(reg, experiments::calibrate_spec(), [](const experiments::CalibrateConfig& c,
                                                          const CommandOptions& opts, const experiments::Args&) {
    // Every check before the fit: --write-model's target among them.
    const auto r = experiments::run_calibrate(c);
    if (r.out_of_range_rows > 0)
      std::cerr << "armkin: warning: " << r.out_of_range_rows
                << " rows have angles outside the joint limits (kept with --allow-out-of-range)\n";
    return emit_json_or_table(opts.json, to_json(r, flag_spelling), [&](fmt::memory_buffer& out) { print_table(r, out); });
  });
}

}  // namespace armkin::cli
