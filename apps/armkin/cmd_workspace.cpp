// workspace: joint space sampled within the limits, the tool point binned into voxels; reachable,
// usable and dexterous volumes with their convergence, the reach envelope, and two SVG heat maps.
#include "cmd_workspace.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "cli.hpp"
#include "emit.hpp"
#include "file_io.hpp"
#include "svg.hpp"

namespace armkin::cli {

namespace {

const char* kAxisNames[] = {"x", "y", "z"};

// 100000000 or 1e8: a whole number of samples in [1, 1e10].
int64_t parse_samples(const std::string& text) {
  size_t used = 0;
  double v = std::nan("");
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v))
    throw InputError("--samples takes a count such as 100000000 or 1e8, got '" + text + "'");
  if (v != std::floor(v)) throw InputError("--samples " + text + " is not a whole number");
  if (!(std::fabs(v) < 1e18))  // beyond what check_count can print as a whole number
    throw InputError("--samples must be from 1 to " + std::to_string(experiments::kMaxWorkspaceSamples) + ", got " + text);
  experiments::check_count("--samples", static_cast<long long>(v), experiments::kMaxWorkspaceSamples);
  return static_cast<int64_t>(v);
}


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

void print_table(const experiments::WorkspaceResult& r, fmt::memory_buffer& out, bool timing) {
  fmt::format_to(std::back_inserter(out), "workspace: tool point of {} over {} samples within the joint limits (seed {})\n", r.run.end_frame,
             r.samples, r.seed);
  fmt::format_to(std::back_inserter(out), "  model      {}\n", r.run.model);
  fmt::format_to(std::back_inserter(out), "  voxels     {:.1f} mm, grid {} x {} x {} ({:.0f} MB)\n", r.voxel * 1000, r.nx, r.ny, r.nz,
             r.memory_bytes / 1e6);
  fmt::format_to(std::back_inserter(out), "\n  {:<34} {:>10} {:>10} {:>10} {:>14}\n", "volume, litres", "1/4", "1/2", "all", "1/2 -> all");
  const auto row = [&](const std::string& name, const experiments::WorkspaceVolumes& v) {
    fmt::format_to(std::back_inserter(out), "  {:<34} {:>10.3f} {:>10.3f} {:>10.3f} {:>13.2f}%\n", name, v.quarter, v.half, v.all, 100 * v.change());
  };
  row("reachable", r.reachable);
  if (r.usable_checked) row("usable (above the floor)", r.usable);
  if (r.direction_checked)
    row(fmt::format("dexterous ({} within {:g} deg of {:g},{:g},{:g})", kAxisNames[r.axis], r.cone_deg,
                    r.direction_W[0], r.direction_W[1], r.direction_W[2]),
        r.dexterous);
  if (r.usable_checked)
    fmt::format_to(std::back_inserter(out), "\n  usable fraction  {:.1f}% of the reachable volume ({:.1f}% of the samples; {} arm geoms checked "
               "against the floor at z = {:g} m)\n",
               100 * r.usable_fraction(), 100.0 * r.usable_samples / r.samples, r.arm_geoms, r.floor_z);
  const auto note = [&](const std::string& name, const experiments::WorkspaceVolumes& v) {
    if (!v.converged())
      fmt::format_to(std::back_inserter(out), "  NOTE: the {} volume has not converged to 2 % (it changed {:.2f}% from 1/2 to all the samples)\n",
                 name, 100 * v.change());
  };
  fmt::format_to(std::back_inserter(out), "\n");
  note("reachable", r.reachable);
  if (r.usable_checked) note("usable", r.usable);
  if (r.direction_checked) note("dexterous", r.dexterous);
  fmt::format_to(std::back_inserter(out), "  reach envelope: farthest tool point from the base's vertical axis, per height (every 5 cm)\n");
  fmt::format_to(std::back_inserter(out), "  {:>10} {:>10}\n", "z, m", "r, m");
  double next = -1e9;
  for (size_t k = 0; k < r.envelope_z.size(); ++k) {
    if (!std::isfinite(r.envelope_r[k]) || r.envelope_z[k] < next) continue;
    fmt::format_to(std::back_inserter(out), "  {:>10.3f} {:>10.3f}\n", r.envelope_z[k], r.envelope_r[k]);
    next = r.envelope_z[k] + 0.05 - 1e-9;
  }
  int below = 0;
  for (unsigned char b : r.target_below_floor) below += b;
  fmt::format_to(std::back_inserter(out), "  the lesson's {} IK targets: {} below the floor\n", r.targets.size(), below);
  if (timing)  // wall clock: not deterministic, so only when asked for
    fmt::format_to(std::back_inserter(out), "  time       {:.2f} s, {:.1f} M samples/s on {} threads\n", r.seconds,
                   1e-6 * r.samples / r.seconds, r.threads);
}

void add_workspace_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("workspace", "reachable, usable and dexterous volumes from sampled joint space");
  auto samples = std::make_shared<std::string>("1e8");
  auto voxel = std::make_shared<double>(0.005);
  auto usable = std::make_shared<bool>(false);
  auto direction = std::make_shared<std::string>();
  auto cone = std::make_shared<double>(10);
  auto out = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(2);
  auto seed = std::make_shared<uint64_t>(1);
  auto opts = add_command_options(sub);
  sub->add_option("--samples", *samples, "joint-space samples, 1 to 1e10 (100000000 or 1e8)")->capture_default_str();
  sub->add_option("--voxel", *voxel, "voxel edge, m")->capture_default_str();
  sub->add_flag("--usable", *usable, "also the usable volume: tool above the floor, no arm geom below it");
  sub->add_option("--direction", *direction, "also the dexterous volume: end-frame AXIS:DX,DY,DZ (axis x, y or z)");
  sub->add_option("--cone", *cone, "half-angle of the --direction cone, degrees, in (0, 180]")->capture_default_str();
  sub->add_option("--out", *out, "write workspace_top.svg and workspace_side.svg into this directory");
  sub->add_option("--threads", *threads, "threads")->capture_default_str();
  auto timing = std::make_shared<bool>(false);
  sub->add_flag("--timing", *timing, "add the wall-clock seconds to --json and the table (not deterministic)");
  add_seed_option(sub, *seed);
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=] {
    experiments::WorkspaceConfig cfg;
    opts->apply(cfg);
    cfg.samples = parse_samples(*samples);
    cfg.voxel = *voxel;
    cfg.usable = *usable;
    cfg.seed = *seed;
    experiments::check_count("--threads", *threads, experiments::kMaxThreads);
    cfg.threads = *threads;
    if (!std::isfinite(*cone) || !(*cone > 0 && *cone <= 180))
      throw InputError(fmt::format("--cone {} is out of range; use a half-angle in (0, 180] degrees", *cone));
    if (!direction->empty()) {
      const auto colon = direction->find(':');
      if (colon == std::string::npos)
        throw InputError("--direction takes AXIS:DX,DY,DZ (axis x, y or z), got '" + *direction + "'");
      const std::string axis = direction->substr(0, colon);
      cfg.axis = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
      if (cfg.axis < 0) throw InputError("unknown axis '" + axis + "' in --direction; axes: x, y, z");
      const auto v = parse_numbers(direction->substr(colon + 1), "--direction", 3);
      cfg.direction = true;
      cfg.direction_W = {v[0], v[1], v[2]};
      cfg.cone_deg = *cone;
    } else if (sub->count("--cone") > 0) {
      throw InputError("--cone needs --direction AXIS:DX,DY,DZ");
    }
    const std::filesystem::path out_dir = out->empty() ? std::filesystem::path() : prepare_out_dir("--out", *out);
    if (isatty(2)) {
      auto t0 = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
      cfg.progress = [t0](int64_t done, int64_t total) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - *t0).count();
        std::cerr << fmt::format("\r  workspace {:5.1f}%  {:.3g} of {:.3g} samples, {:.1f} M samples/s   ",
                                 100.0 * done / total, static_cast<double>(done), static_cast<double>(total),
                                 s > 0 ? 1e-6 * done / s : 0.0)
                  << (done >= total ? "\n" : "") << std::flush;
      };
    }
    const auto r = experiments::run_workspace(cfg);
    if (!out->empty()) {
      write_file_atomic(out_dir / "workspace_top.svg", svg::as_file(svg::workspace_top(r)), "--out");
      write_file_atomic(out_dir / "workspace_side.svg", svg::as_file(svg::workspace_side(r)), "--out");
    }
    if (opts->json)
      print_json(to_json(r, *timing));
    else
      print_text([&](fmt::memory_buffer& o) { print_table(r, o, *timing); });
    return 0;
  });
}

}  // namespace armkin::cli
