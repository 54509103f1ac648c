// model-diff's picture (its `render` field): model A at the worst raw pose with both tool frames
// and the gap between them, written through the one writer.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "armkin/error.hpp"
#include "armkin/experiments/model_diff.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/render.hpp"
#include "armkin/files.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"

namespace armkin::experiments {

namespace {

// The files the picture may replace none of: both models and the files they include.
std::vector<InputFile> picture_inputs(const ModelDiffConfig& c) {
  std::vector<InputFile> inputs = model_input_files("model A", c.model_a);
  for (auto& f : model_input_files("model B", c.model_b)) inputs.push_back(std::move(f));
  return inputs;
}

// One side's arm with its tool frame (a site, else a body), every joint of its path a coordinate
// in path order (the pairs cover every path joint, and an unnamed joint has no name to list).
mj::Arm load_side_arm(const std::string& model, const std::string& frame) {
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

// The map's readings q (in the map's order, joints by joint_label) as the chain's coordinates.
std::vector<double> in_path_order(const Chain& chain, const std::vector<std::string>& labels, const std::vector<double>& q) {
  std::vector<double> out(chain.dof(), 0.0);
  for (int c = 0; c < chain.dof(); ++c) {
    const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
    const auto it = std::find(labels.begin(), labels.end(), joint_label(j.name, j.mj_id));
    if (it == labels.end()) throw ParamError("{render}: joint "_marks + joint_label(j.name, j.mj_id) + " is not paired");
    out[c] = q[it - labels.begin()];
  }
  return out;
}

std::string gap_text(double m) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "gap %.2f mm", m * 1e3);
  return buf;
}

}  // namespace

void check_model_diff_picture(const ModelDiffConfig& c) {
  if (!c.render) return;
  as_param([&] { check_output_target(*c.render, "{render}"_marks, picture_inputs(c)); });
  if (!mj::renderer_available()) throw ParamError("{render}: "_marks + mj::renderer_missing());
}

void draw_model_diff(const ModelDiffConfig& cfg, const ModelDiffResult& r) {
  if (!cfg.render) return;
  std::vector<std::string> ja, jb;
  for (const auto& [a, b] : r.joint_map) ja.push_back(a), jb.push_back(b);
  const mj::Arm A = load_side_arm(cfg.model_a, r.frame_a);
  const mj::Arm B = load_side_arm(cfg.model_b, r.frame_b);
  const std::vector<double> q = in_path_order(A.chain, ja, r.raw.worst_q);
  const std::vector<double> qb = in_path_order(B.chain, jb, r.raw.worst_q);
  FkWorkspace wa(A.chain), wb(B.chain);
  forward_kinematics(A.chain, q.data(), wa);
  forward_kinematics(B.chain, qb.data(), wb);
  const Vec3 pa = wa.p_WE, pb = wb.p_WE;
  const double gap = norm(sub(pb, pa));
  const Vec3 mid{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])};

  mj::RenderConfig c;
  c.q = q;
  c.triads = {mj::Triad{pa, wa.R_WE, 0.06}, mj::Triad{pb, wb.R_WE, 0.04}};
  c.segments = {mj::Segment{pa, pb, 0.0015, {1.0f, 0.85f, 0.1f, 1}}};
  // One label, a little above the rod, so that it stays readable when the two points coincide.
  c.labels = {mj::Label{Vec3{mid[0], mid[1], mid[2] + 0.03}, gap_text(gap)}};
  c.caption = "A at pose " + std::to_string(r.raw.worst_pose) + ", tool frames A (long), B (short)";
  c.floor_alpha = 0.5f;  // random poses often put the tool below the floor
  c.camera = mj::fit_camera(A.model.get(), A.chain, {q}, {pb});
  mj::Camera close = *c.camera;
  close.lookat_W = mid;
  close.distance_m = std::max(0.12, 12 * gap);
  c.inset = mj::Inset{close, 260, 195};
  const mj::Image img = of_param("render", [&] { return render_picture(A, c); });
  as_param([&] { write_output_file(*cfg.render, mj::encode_png(img), "{render}"_marks, picture_inputs(cfg)); });
}

}  // namespace armkin::experiments
