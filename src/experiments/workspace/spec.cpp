// workspace's spec: its fields (bound to WorkspaceConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/workspace.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {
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
    throw ParamError("{samples} takes a count such as 100000000 or 1e8, got "_marks + quoted(text));
  if (v != std::floor(v)) throw ParamError("{samples} "_marks + printable(text) + " is not a whole number");
  if (!(std::fabs(v) < 1e18))  // beyond what check_count can print as a whole number
    throw ParamError("{samples} must be from 1 to "_marks + std::to_string(kMaxWorkspaceSamples) + ", got " + printable(text));
  check_count("{samples}"_marks, static_cast<long long>(v), kMaxWorkspaceSamples);
  return static_cast<int64_t>(v);
}
}  // namespace


namespace {
const char* kAxisNames[] = {"x", "y", "z"};
}  // namespace

namespace {
nlohmann::json volumes_json(const WorkspaceVolumes& v) {
  return {{"quarter_l", v.quarter}, {"half_l", v.half}, {"all_l", v.all}, {"change", v.change()},
          {"converged_2pct", v.converged()}};
}
}  // namespace

nlohmann::json to_json(const WorkspaceResult& r, bool timing) {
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

const Spec<WorkspaceConfig, WorkspaceResult>& workspace_spec() {
  using C = WorkspaceConfig;
  const C defaults{};
  Param samples{"samples", ArgKind::kInt, default_text(defaults.samples), "", 1, static_cast<double>(kMaxWorkspaceSamples),
                {}, "joint-space samples, 1 to 1e10 (100000000 or 1e8)"};
  Param voxel{"voxel", ArgKind::kReal, default_text(defaults.voxel), "m", 0, 0, {}, "voxel edge, m"};
  Param direction{"direction", ArgKind::kDirection, "", "", 0, 0, {},
                  "also the dexterous volume: end-frame AXIS:DX,DY,DZ (axis x, y or z)", "", true};
  Param cone{"cone", ArgKind::kReal, default_text(defaults.cone_deg), "deg", 0, 0, {},
             "half-angle of the {direction} cone, degrees, in (0, 180]"};
  static const Spec<C, WorkspaceResult> spec({
      .command = "workspace",
      .summary = "reachable, usable and dexterous volumes from sampled joint space",
      .fields = {custom_field<C>(samples, [](const Args& args, C& c) { c.samples = parse_samples(args.text("samples")); }),
                 // NaN reaches the experiment's own check and words.
                 custom_field<C>(voxel, [](const Args& args, C& c) { c.voxel = args.number("voxel"); }),
                 Field(&C::usable, "usable", "also the usable volume: tool above the floor, no arm geom below it"),
                 custom_field<C>(direction,
                                 [](const Args& args, C& c) {
                                   if (!args.given("direction")) return;
                                   const IkDirection d = args.direction("direction");
                                   c.direction = true;
                                   c.axis = d.axis;
                                   c.direction_W = d.direction_W;
                                 }),
                 custom_field<C>(cone,
                                 [](const Args& args, C& c) {
                                   const double v = args.number("cone");
                                   if (!std::isfinite(v) || !(v > 0 && v <= 180))
                                     throw ParamError("{cone} "_marks + number_text(v) +
                                                      " is out of range; use a half-angle in (0, 180] degrees");
                                   if (args.given("direction"))
                                     c.cone_deg = v;
                                   else if (args.given("cone"))
                                     throw ParamError("{cone} needs {direction} AXIS:DX,DY,DZ"_marks);
                                 }),
                 threads_field<C>(),
                 Field(&C::timing, "timing", "add the wall-clock seconds to the result and the table (not deterministic)"),
                 seed_field<C>(),
                 Field(&C::out, "out", "write workspace_top.svg and workspace_side.svg into this directory")},
      .run = run_workspace,
      .json = [](const WorkspaceResult& r, const C& c) { return to_json(r, c.timing); },
  });
  return spec;
}

}  // namespace armkin::experiments
