// model-diff: where two model files of one arm disagree, and what explains it.
#include "cmd_model_diff.hpp"

#include <fmt/format.h>

#include <numbers>

#include "armkin/text.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/model_diff.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "parse.hpp"

namespace armkin::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

}  // namespace

void print_table(const experiments::ModelDiffResult& r) {
  fmt::print("model-diff: two models of one arm at the same joint readings\n");
  fmt::print("  A  {}  (frame {})\n  B  {}  (frame {})\n", r.model_a, r.frame_a, r.model_b, r.frame_b);
  fmt::print("  poses {} within the limits of both (seed {})\n", r.poses, r.seed);
  fmt::print("\n  raw gap of the tool frames\n");
  fmt::print("  tool point  median {}  worst {} (pose {})\n", format_mm(r.raw.median_m, 3), format_mm(r.raw.worst_m, 3), r.raw.worst_pose);
  fmt::print("  tool rotation worst {:.3f} deg\n", r.raw.worst_rotation_deg);
  fmt::print("\n  joint by joint, bases aligned (worst over the poses)\n");
  fmt::print("  {:<28} {:>12} {:>12}  {:>20}  {:>20}\n", "joint (A / B)", "anchor", "axis deg", "range A rad", "range B rad");
  for (const auto& row : r.joints) {
    const std::string name = row.a == row.b ? row.a : row.a + " / " + row.b;
    fmt::print("  {:<28} {:>12} {:>12.5f}  {:>20}  {:>20}{}\n", name, format_mm(row.anchor_gap_m, 4), row.axis_gap_deg,
               fmt::format("{:.4f} {:.4f}", row.range_a[0], row.range_a[1]),
               fmt::format("{:.4f} {:.4f}", row.range_b[0], row.range_b[1]), row.diverges ? "  <- diverges" : "");
  }
  fmt::print("  {:<28} {:>12} {:>12.5f}{}\n", "tool frame", format_mm(r.tool_gap_m, 4), r.tool_rotation_gap_deg,
             r.tool_diverges ? "  <- diverges" : "");
  fmt::print("  first divergence: {}\n",
             r.first_divergence.empty() ? "none (all within rounding)"
                                        : (r.first_divergence == "tool" ? "the tool frame" : "joint " + r.first_divergence));
  if (r.fit.kind != experiments::FitKind::kNone) {
    fmt::print("\n  fit ({}): {} parameters, rank {}, best of {} starts\n", experiments::to_string(r.fit.kind), r.fit.params,
               r.fit.rank, r.fit.starts);
    if (r.fit.rank_deficient())
      fmt::print("  the rank is below the {} these parameters have: the values below are one of many that fit these poses "
                 "equally, not findings\n", r.fit.identifiable);
    if (r.fit.kind != experiments::FitKind::kFrames) {
      fmt::print("  {:<28} {:>14} {:>6}\n", "joint", "zero offset", "sign");
      for (size_t c = 0; c < r.joints.size(); ++c)
        fmt::print("  {:<28} {:>10.5f} {} {:>6}\n", r.joints[c].a,
                   r.joints[c].slide ? r.fit.joint_offsets_rad[c] * 1e3 : r.fit.joint_offsets_rad[c] * kDeg,
                   r.joints[c].slide ? "mm " : "deg", r.fit.joint_signs[c]);
    }
    if (r.fit.kind != experiments::FitKind::kZeros) {
      auto frame = [](const char* name, const Vec3& p, const Vec3& w, const std::string& axes) {
        const double angle = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        const double s = angle > 0 ? 1 / angle : 0;
        fmt::print("  {:<5} xyz ({:.4f}, {:.4f}, {:.4f}) mm  turn {:.4f} deg about ({:.4f}, {:.4f}, {:.4f}){}\n", name, p[0] * 1e3,
                   p[1] * 1e3, p[2] * 1e3, angle * kDeg, w[0] * s, w[1] * s, w[2] * s,
                   axes.empty() ? "" : "  (axes of " + axes + ")");
      };
      frame("base", r.fit.base_xyz_m, r.fit.base_rotvec_rad, "");
      frame("tool", r.fit.tool_xyz_m, r.fit.tool_rotvec_rad, r.fit.tool_body);
    }
    for (const auto& u : r.fit.unidentifiable) {
      fmt::print("  not separable: {}\n", fmt::join(u.params, ", "));
      fmt::print("    {}{}\n", u.meaning,
                 u.has_combined ? fmt::format("; combined {:.5f} deg, reported in {}", u.combined * kDeg, u.combined_in) : "");
    }
    fmt::print("  after the fit: median {}  worst {}  rotation {:.2e} deg\n", format_mm(r.after_fit.median_m, 4),
               format_mm(r.after_fit.worst_m, 4), r.after_fit.worst_rotation_deg);
    if (r.link.present)
      fmt::print("  with body {}'s offset fitted too: shift ({:.4f}, {:.4f}, {:.4f}) mm, worst {}\n", r.link.body,
                 r.link.shift_m[0] * 1e3, r.link.shift_m[1] * 1e3, r.link.shift_m[2] * 1e3, format_mm(r.link.after_worst_m, 6));
  }
  fmt::print("\n  verdict: {}\n", experiments::render_marked(r.verdict, flag_spelling));
}

void add_model_diff_commands(Registry& reg) {
  const auto& spec = experiments::model_diff_spec();
  const auto& decl = spec.params();
  auto* sub = reg.app->add_subcommand(decl.command, decl.help);
  auto args = std::make_shared<experiments::Args>(decl);
  add_declared_options(sub, args);  // A and B are positional and required
  auto json = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "print one JSON object");
  reg.on_run(sub, [=, &spec] {
    // Every check that needs no model first (the picture's target and the renderer too), so that
    // an error is the only line on stderr.
    const experiments::ModelDiffConfig cfg = spec.config(*args);
    check_model(cfg.model_a, mj::ModelUse::kKinematics);
    check_model(cfg.model_b, mj::ModelUse::kKinematics);
    const auto r = experiments::run_model_diff(cfg);
    if (*json)
      print_json(to_json(r, flag_spelling));
    else
      print_table(r);
    return 0;
  });
}

}  // namespace armkin::cli
