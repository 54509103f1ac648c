// model-diff: where two model files of one arm disagree, and what explains it.
#include "cmd_model_diff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "armkin/error.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/model_diff.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "cmd_render.hpp"
#include "file_io.hpp"
#include "parse.hpp"

namespace armkin::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// One side's arm with its tool frame (a site, else a body), every joint of its path a coordinate
// in path order (the pairs cover every path joint, and an unnamed joint has no name to list).
mj::Arm load_side(const std::string& model, const std::string& frame) {
  ChainSpec spec;
  spec.site = frame;
  try {
    return mj::load_arm(model, spec, {mj::ModelUse::kKinematics});
  } catch (const InputError&) {
    spec.site.clear();
    spec.body = frame;
    return mj::load_arm(model, spec, {mj::ModelUse::kKinematics});
  }
}

// The map's readings q (in the map's order, joints by experiments::joint_label) as the chain's
// coordinates.
std::vector<double> in_path_order(const Chain& chain, const std::vector<std::string>& labels, const std::vector<double>& q) {
  std::vector<double> out(chain.dof(), 0.0);
  for (int c = 0; c < chain.dof(); ++c) {
    const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
    const auto it = std::find(labels.begin(), labels.end(), experiments::joint_label(j.name, j.mj_id));
    if (it == labels.end()) throw InputError("--render: joint " + experiments::joint_label(j.name, j.mj_id) + " is not paired");
    out[c] = q[it - labels.begin()];
  }
  return out;
}

// --render: model A at the worst raw pose, both tool frames as triads (B's shorter), a rod between
// the two tool points labelled with the gap, and an inset close to the tool.
void render_model_diff(const experiments::ModelDiffConfig& cfg, const experiments::ModelDiffResult& r,
                       const std::string& out, const std::vector<InputFile>& inputs) {
  std::vector<std::string> ja, jb;
  for (const auto& [a, b] : r.joint_map) ja.push_back(a), jb.push_back(b);
  const mj::Arm A = load_side(cfg.model_a, r.frame_a);
  const mj::Arm B = load_side(cfg.model_b, r.frame_b);
  const std::vector<double> q = in_path_order(A.chain, ja, r.raw.worst_q);
  const std::vector<double> qb = in_path_order(B.chain, jb, r.raw.worst_q);
  FkWorkspace wa(A.chain), wb(B.chain);
  forward_kinematics(A.chain, q.data(), wa);
  forward_kinematics(B.chain, qb.data(), wb);
  const Vec3 pa = wa.p_WE, pb = wb.p_WE;
  const double gap = std::sqrt((pb[0] - pa[0]) * (pb[0] - pa[0]) + (pb[1] - pa[1]) * (pb[1] - pa[1]) +
                               (pb[2] - pa[2]) * (pb[2] - pa[2]));
  const Vec3 mid{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])};

  mj::RenderConfig c;
  c.q = q;
  c.triads = {mj::Triad{pa, wa.R_WE, 0.06}, mj::Triad{pb, wb.R_WE, 0.04}};
  c.segments = {mj::Segment{pa, pb, 0.0015, {1.0f, 0.85f, 0.1f, 1}}};
  // One label, a little above the rod, so that it stays readable when the two points coincide.
  c.labels = {mj::Label{Vec3{mid[0], mid[1], mid[2] + 0.03}, fmt::format("gap {:.2f} mm", gap * 1e3)}};
  c.caption = fmt::format("A at pose {}, tool frames A (long), B (short)", r.raw.worst_pose);
  c.floor_alpha = 0.5f;  // random poses often put the tool below the floor
  c.camera = mj::fit_camera(A.model.get(), A.chain, {q}, {pb});
  mj::Camera close = *c.camera;
  close.lookat_W = mid;
  close.distance_m = std::max(0.12, 12 * gap);
  c.inset = mj::Inset{close, 260, 195};
  mj::Image img;
  with_flag("--render", [&] { img = render_picture(A, c); });
  write_output_file(out, mj::encode_png(img), "--render", inputs);
}

}  // namespace

void print_table(const experiments::ModelDiffResult& r) {
  fmt::print("model-diff: two models of one arm at the same joint readings\n");
  fmt::print("  A  {}  (frame {})\n  B  {}  (frame {})\n", r.model_a, r.frame_a, r.model_b, r.frame_b);
  fmt::print("  poses {} within the limits of both (seed {})\n", r.poses, r.seed);
  fmt::print("\n  raw gap of the tool frames\n");
  fmt::print("  tool point  median {}  worst {} (pose {})\n", mm(r.raw.median_m, 3), mm(r.raw.worst_m, 3), r.raw.worst_pose);
  fmt::print("  tool rotation worst {:.3f} deg\n", r.raw.worst_rotation_deg);
  fmt::print("\n  joint by joint, bases aligned (worst over the poses)\n");
  fmt::print("  {:<28} {:>12} {:>12}  {:>20}  {:>20}\n", "joint (A / B)", "anchor", "axis deg", "range A rad", "range B rad");
  for (const auto& row : r.joints) {
    const std::string name = row.a == row.b ? row.a : row.a + " / " + row.b;
    fmt::print("  {:<28} {:>12} {:>12.5f}  {:>20}  {:>20}{}\n", name, mm(row.anchor_gap_m, 4), row.axis_gap_deg,
               fmt::format("{:.4f} {:.4f}", row.range_a[0], row.range_a[1]),
               fmt::format("{:.4f} {:.4f}", row.range_b[0], row.range_b[1]), row.diverges ? "  <- diverges" : "");
  }
  fmt::print("  {:<28} {:>12} {:>12.5f}{}\n", "tool frame", mm(r.tool_gap_m, 4), r.tool_rotation_gap_deg,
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
    fmt::print("  after the fit: median {}  worst {}  rotation {:.2e} deg\n", mm(r.after_fit.median_m, 4),
               mm(r.after_fit.worst_m, 4), r.after_fit.worst_rotation_deg);
    if (r.link.present)
      fmt::print("  with body {}'s offset fitted too: shift ({:.4f}, {:.4f}, {:.4f}) mm, worst {}\n", r.link.body,
                 r.link.shift_m[0] * 1e3, r.link.shift_m[1] * 1e3, r.link.shift_m[2] * 1e3, mm(r.link.after_worst_m, 6));
  }
  fmt::print("\n  verdict: {}\n", experiments::render_marked(r.verdict, flag_spelling));
}

void add_model_diff_commands(Registry& reg) {
  const auto& spec = experiments::model_diff_spec();
  const auto& decl = spec.params();
  auto* sub = reg.app->add_subcommand(decl.command, decl.help);
  auto args = std::make_shared<experiments::Args>(decl);
  add_declared_options(sub, args);  // A and B are positional and required
  // Not a parameter of the experiment: the CLI's picture.
  auto render = std::make_shared<std::string>();
  sub->add_option("--render", *render,
                  "also draw model A at the worst pose with both tool frames and the gap between them (a PNG file)");
  auto json = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "print one JSON object");
  reg.on_run(sub, [=, &spec] {
    // Every check that needs no model first, so that an error is the only line on stderr.
    const experiments::ModelDiffConfig cfg = spec.config(*args);
    std::vector<InputFile> inputs;
    if (sub->count("--render") > 0) {
      inputs = model_inputs("model A", cfg.model_a);
      for (auto& f : model_inputs("model B", cfg.model_b)) inputs.push_back(std::move(f));
      check_output_target(*render, "--render", inputs);
      if (!mj::renderer_available()) throw InputError("--render: " + mj::renderer_missing());
    }
    check_model(cfg.model_a, mj::ModelUse::kKinematics);
    check_model(cfg.model_b, mj::ModelUse::kKinematics);
    const auto r = experiments::run_model_diff(cfg);
    if (sub->count("--render") > 0) render_model_diff(cfg, r, *render, inputs);
    if (*json)
      print_json(to_json(r, flag_spelling));
    else
      print_table(r);
    return 0;
  });
}

}  // namespace armkin::cli
