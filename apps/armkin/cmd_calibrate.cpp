// calibrate: fit the model to measurements of the arm that was built, and say what the data can
// and cannot tell.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>

#include "armkin/error.hpp"
#include "armkin/experiments/calibrate.hpp"
#include "armkin/mjcf_write.hpp"
#include "cmd_calibrate.hpp"
#include "file_io.hpp"

namespace armkin::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

nlohmann::json gap_json(const experiments::GapStats& g) { return {{"median_m", g.median_m}, {"worst_m", g.worst_m}}; }

// A parameter value in readable units: mm or degrees.
std::string readable(double v, const std::string& unit) {
  if (std::isnan(v)) return "-";
  return unit == "m" ? fmt::format("{:.4f} mm", v * 1e3) : fmt::format("{:.4f} deg", v * kDeg);
}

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

void print_table(const experiments::CalibrateResult& r, const std::string& written, fmt::memory_buffer& out) {
  fmt::format_to(std::back_inserter(out), "calibrate: fit the model to measured tool {}\n", r.poses ? "poses" : "points");
  fmt::format_to(std::back_inserter(out), "  model   {}\n", r.model);
  if (r.simulated)
    fmt::format_to(std::back_inserter(out), "  data    simulated: errors at --params {}, noise {} per axis (seed {})\n", experiments::to_string(r.simulate_params),
               mm(r.noise_m, 3), r.seed);
  else
    fmt::format_to(std::back_inserter(out), "  data    {}\n", r.data);
  fmt::format_to(std::back_inserter(out), "  rows    {} fitted, {} held out (seed {})\n", r.rows, r.holdout_rows, r.seed);
  fmt::format_to(std::back_inserter(out), "  params  {}: {} parameters, rank {}, condition {:.3g}\n\n", experiments::to_string(r.params), r.parameter_count, r.rank,
             r.condition);
  if (r.simulated)
    fmt::format_to(std::back_inserter(out), "  {:<22} {:>14} {:>13} {:>14}\n", "parameter", "fitted", "std error", "true");
  else
    fmt::format_to(std::back_inserter(out), "  {:<22} {:>14} {:>13}\n", "parameter", "fitted", "std error");
  for (const auto& p : r.parameters) {
    const std::string note = p.held ? "  held (unidentifiable)" : (p.identifiable ? "" : "  carries a combination");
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
      fmt::format_to(std::back_inserter(out), "  {:<22} {:>12} {:>12}\n", name, mm(g.median_m, 4), mm(g.worst_m, 4));
  };
  row("before, fitted rows", r.before);
  row("after, fitted rows", r.after);
  row("after, held out", r.holdout);
  if (r.has_holdout_truth) {
    row("held out vs truth", r.holdout_truth);
    row("  (before the fit)", r.holdout_truth_before);
  }
  fmt::format_to(std::back_inserter(out), "\n  goodness of fit: {}\n", r.goodness.message);
  if (!r.sweep.empty()) {
    fmt::format_to(std::back_inserter(out), "\n  poses needed (fresh poses, {} test poses against the truth)\n", experiments::kSweepTestPoses);
    for (const auto& s : r.sweep) {
      if (s.fitted)
        fmt::format_to(std::back_inserter(out), "    N = {:<3}  median {}  worst {}\n", s.poses, mm(s.median_m, 4), mm(s.worst_m, 4));
      else
        fmt::format_to(std::back_inserter(out), "    N = {:<3}  fewer poses than identifiable parameters\n", s.poses);
    }
    if (r.poses_needed > 0)
      fmt::format_to(std::back_inserter(out), "    {} poses give a held-out error under {} against the truth\n", r.poses_needed, mm(experiments::kSweepTargetM, 1));
    else
      fmt::format_to(std::back_inserter(out), "    no size up to {} gives a held-out error under {}\n", experiments::kSweepSizes[3], mm(experiments::kSweepTargetM, 1));
  }
  if (!written.empty()) fmt::format_to(std::back_inserter(out), "\n  calibrated model written to {}\n", written);
}

// --write-model's path: not empty, not a directory, a device or a FIFO (which would block the
// write), in a directory that exists. Checked before anything is loaded.
static void check_write_target(const std::string& path) {
  if (path.empty()) throw InputError("--write-model: needs a file, got an empty value");
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw InputError("--write-model '" + path + "' exists and is not a regular file (a directory, a device or a FIFO)");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
    throw InputError("--write-model '" + path + "': the directory '" + dir.string() + "' does not exist");
}

void add_calibrate_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("calibrate", "fit the model to measurements of the arm that was built");
  auto opts = add_command_options(sub);
  auto cfg = std::make_shared<experiments::CalibrateConfig>();
  auto level = std::make_shared<std::string>("zeros+frames");
  auto sim_level = std::make_shared<std::string>();
  auto write = std::make_shared<std::string>();
  auto no_sweep = std::make_shared<bool>(false);
  sub->add_option("--data", cfg->data, "CSV of joint readings and measured tool points (or poses)");
  sub->add_flag("--degrees", cfg->degrees, "the CSV's joint angles are in degrees");
  sub->add_flag("--allow-out-of-range", cfg->allow_out_of_range, "keep rows whose angles are outside the joint limits");
  sub->add_option("--params", *level, "what to fit: zeros, zeros+frames, links")->capture_default_str();
  sub->add_option("--holdout", cfg->holdout, "fraction of the rows held out of the fit")->capture_default_str();
  add_seed_option(sub, cfg->seed);
  auto expected = std::make_shared<double>(-1);
  auto* expected_opt = sub->add_option("--expected-noise", *expected, "per-axis noise of the measured points, m (real data)");
  sub->add_flag("--simulate", cfg->simulate, "make the data from a perturbed copy of the model");
  sub->add_option("--simulate-params", *sim_level, "with --simulate: perturb this level (default: --params)");
  sub->add_option("--poses", cfg->poses, "with --simulate: rows to make")->capture_default_str();
  sub->add_option("--noise", cfg->noise_m, "with --simulate: Gaussian noise per axis, m")->capture_default_str();
  sub->add_flag("--no-sweep", *no_sweep, "with --simulate: skip the N = 10, 20, 40, 80 sweep");
  sub->add_option("--write-model", *write, "write the calibrated chain as an MJCF file");
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=] {
    // Flags of the other mode would be silently ignored: refused, naming the mode.
    if (!cfg->simulate) {
      for (const char* flag : {"--poses", "--noise", "--no-sweep"})  // --simulate-params: below
        if (sub->count(flag) > 0) throw InputError(std::string(flag) + " applies to --simulate only, not to --data");
    } else {
      for (const char* flag : {"--degrees", "--expected-noise", "--allow-out-of-range"})
        if (sub->count(flag) > 0)
          throw InputError(std::string(flag) + " applies to --data only, not to --simulate" +
                           (std::string(flag) == "--expected-noise" ? " (its noise is --noise)" : ""));
    }
    if (sub->count("--write-model") > 0) check_write_target(*write);
    cfg->params = experiments::parse_calib_level(*level);
    if (!sim_level->empty()) {
      if (!cfg->simulate) throw InputError("--simulate-params needs --simulate");
      cfg->simulate_params = experiments::parse_calib_level(*sim_level, "--simulate-params");
      cfg->has_simulate_params = true;
    }
    cfg->sweep = !*no_sweep;
    if (expected_opt->count() > 0) {
      if (!(*expected > 0 && *expected <= 0.1))
        throw InputError("--expected-noise must be within (0, 0.1] m, got " + number_text(*expected));
      cfg->expected_noise_m = *expected;
    }
    opts->apply(*cfg);
    const auto r = experiments::run_calibrate(*cfg);
    if (!write->empty()) {
      // Written under a temporary name beside the target, loaded back (MuJoCo compiles it and
      // armkin finds the same chain in it), and only then renamed into place: a file that does
      // not load never replaces an existing one.
      ChainSpec spec;
      spec.joints = r.chain.coord_names();
      if (r.chain.end().kind == EndKind::kSite) spec.site = r.chain.end().name; else spec.site = kCalibratedToolSite;
      write_file_atomic(*write, write_calibrated_mjcf(r.chain, r.fitted, r.model_name), "--write-model",
                        [&](const std::filesystem::path& tmp) {
                          try {
                            mj::load_arm(tmp.string(), spec, mj::ModelFileOptions{});
                          } catch (const InputError& e) {
                            throw InputError("--write-model: the calibrated model does not load back, so '" + *write +
                                             "' was not written: " + e.what());
                          }
                        });
    }
    if (r.out_of_range_rows > 0)
      std::cerr << "armkin: warning: " << r.out_of_range_rows
                << " rows have angles outside the joint limits (kept with --allow-out-of-range)\n";
    if (opts->json)
      print_json(to_json(r, *write));
    else
      print_text([&](fmt::memory_buffer& out) { print_table(r, *write, out); });
    return 0;
  });
}

}  // namespace armkin::cli
