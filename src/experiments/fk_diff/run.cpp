// fk-diff's run: armkin's FK against mj_kinematics over random poses.
#include "armkin/experiments/fk_diff.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/reference.hpp"
#include "armkin/fk.hpp"
#include "armkin/mjcf_text.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "armkin/urdf.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {
template <class F>
auto with_prefix(const std::string& prefix, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw ParamError(prefix + e.what());
  }
}
}  // namespace

namespace {
double max_gap(const double* a, const double* b, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// The largest difference between the numbers of two chains of one model.
double chain_number_gap(const Chain& a, const Chain& b) {
  double m = 0;
  for (size_t i = 0; i < a.bodies().size(); ++i) {
    m = std::max(m, max_gap(a.bodies()[i].pos.data(), b.bodies()[i].pos.data(), 3));
    m = std::max(m, max_gap(a.bodies()[i].quat.data(), b.bodies()[i].quat.data(), 4));
  }
  for (size_t j = 0; j < a.joints().size(); ++j) {
    m = std::max(m, max_gap(a.joints()[j].axis.data(), b.joints()[j].axis.data(), 3));
    m = std::max(m, max_gap(a.joints()[j].pos.data(), b.joints()[j].pos.data(), 3));
    m = std::max(m, std::abs(a.joints()[j].qpos0 - b.joints()[j].qpos0));
  }
  m = std::max(m, max_gap(a.end().pos.data(), b.end().pos.data(), 3));
  return std::max(m, max_gap(a.end().quat.data(), b.end().quat.data(), 4));
}
}  // namespace



namespace {
// armkin's chain from urdfdom's reading of the file, checked to be the same path of the same
// bodies and joints as MuJoCo's (the reference is indexed through MuJoCo's chain).
Chain urdfdom_chain(const ModelFile& file, const ChainSpec& spec, const Chain& mujoco) {
  if (file.format() != ModelFormat::kUrdf)
    throw ParamError("{reader} urdfdom reads URDF files; '"_marks + file.path() + "' is MJCF");
  KinematicArrays arrays = urdf::read_urdf(file);
  arrays.mujoco_arithmetic = mujoco.mujoco_arithmetic();  // the MuJoCo that answers (version.hpp)
  Chain chain = extract_chain(arrays, spec);
  std::vector<std::string> a, b;
  for (const auto& body : chain.bodies()) a.push_back(body.name);
  for (const auto& body : mujoco.bodies()) b.push_back(body.name);
  if (a != b)
    throw InputError("urdfdom and MuJoCo read different bodies on the path to " + chain.end().name + ": " +
                     join_names(a) + " against " + join_names(b));
  if (chain.coord_names() != mujoco.coord_names())
    throw InputError("urdfdom and MuJoCo read different joints on the path to " + chain.end().name + ": " +
                     join_names(chain.coord_names()) + " against " + join_names(mujoco.coord_names()));
  return chain;
}
}  // namespace

FkDiffResult run_fk_diff(const FkDiffConfig& config) {
  check_count("{poses}"_marks, config.poses, kMaxPoses);
  ReferenceArm arm = load_reference_arm(config.model, config.chain);
  double text_gap = std::numeric_limits<double>::quiet_NaN();
  if (config.offsets_from == OffsetsFrom::kText) {
    // The chain from the numbers as typed; the compiled model stays only as the reference (its
    // ids and addresses, checked to be the text's, say where to read MuJoCo's answers).
    // The reader does not know the command line; its refusals get the option's name here.
    // The document the loader read and pre-edited: its edits place no frame (model_io.hpp).
    KinematicArrays text = with_prefix("{offsets_from} text: "_marks, [&] { return read_mjcf_text(*arm.file); });
    check_same_structure(text, arm.arrays);
    text.mujoco_arithmetic = arm.arrays.mujoco_arithmetic;  // the MuJoCo that answers (version.hpp)
    Chain typed = extract_chain(text, config.chain);
    text_gap = chain_number_gap(typed, arm.chain);
    arm.chain = std::move(typed);
  }
  // urdfdom's chain is armkin's side only: MuJoCo's answers are still read through arm.chain's
  // ids and addresses (urdfdom may order sibling links differently).
  Chain urdf_chain;
  if (config.reader == Reader::kUrdfdom) {
    if (config.offsets_from == OffsetsFrom::kText)
      throw ParamError("{reader} urdfdom and {offsets_from} text are two sources for armkin's chain; pick one"_marks);
    urdf_chain = urdfdom_chain(*arm.file, config.chain, arm.chain);
  }
  const Chain& chain = config.reader == Reader::kUrdfdom ? urdf_chain : arm.chain;

  FkDiffResult r;
  r.run = run_info(arm.model_path, chain, RunInfo::Items::kPoses, config.poses, config.seed);
  r.mujoco_version = arm.mujoco_version;
  r.reader = reader_name(config.reader);
  r.offsets_from = config.offsets_from;
  r.text_vs_compiled = text_gap;

  // Every pose first, then MuJoCo's answers pose by pose.
  const int n = chain.dof();
  Rng rng(config.seed);
  const MemoryRequest memory = count_memory("{poses}"_marks, config.poses, 8.0 * n, "for their joint coordinates");
  std::vector<double> qs(static_cast<size_t>(config.poses) * n);
  for (int k = 0; k < config.poses; ++k) sample_q(chain, rng, qs.data() + static_cast<size_t>(k) * n);

  FkWorkspace ws(chain), exact(chain);
  mj::ReferencePose worst_ref;
  visit_references(arm, qs, false, [&](int k, const mj::ReferencePose& ref) {
    const double* q = qs.data() + static_cast<size_t>(k) * n;
    forward_kinematics(chain, q, ws);  // the default kernel, kFast
    const double pos = norm(sub(ws.p_WE, ref.p_WE));
    const double rot = max_abs_diff(ws.R_WE.data(), ref.R_WE.data(), 9);
    if (pos > r.worst_position_m || r.worst_position_pose < 0) {
      r.worst_position_m = pos;
      r.worst_position_pose = k;
      r.worst_q.assign(q, q + n);
      worst_ref = ref;
    }
    if (rot > r.worst_rotation || r.worst_rotation_pose < 0) {
      r.worst_rotation = rot;
      r.worst_rotation_pose = k;
    }
    for (size_t j = 0; j < chain.joints().size(); ++j) {
      r.worst_axis = worst_of(r.worst_axis, max_abs_diff(ws.axis_W[j].data(), ref.axis_W[j].data(), 3));
      r.worst_anchor_m = worst_of(r.worst_anchor_m, norm(sub(ws.anchor_W[j], ref.anchor_W[j])));
    }
    forward_kinematics_end(chain, q, exact, FkKernel::kMujoco);
    r.mujoco_kernel_worst_position_m = worst_of(r.mujoco_kernel_worst_position_m, norm(sub(exact.p_WE, ref.p_WE)));
    r.mujoco_kernel_worst_rotation =
        worst_of(r.mujoco_kernel_worst_rotation, max_abs_diff(exact.R_WE.data(), ref.R_WE.data(), 9));
  });

  // Body by body at the worst pose: the first row that diverges names the broken edge.
  forward_kinematics(chain, r.worst_q.data(), exact, FkKernel::kMujoco);
  for (size_t b = 0; b < chain.bodies().size(); ++b) {
    r.per_body.push_back({chain.bodies()[b].name, norm(sub(exact.p_WB[b], worst_ref.p_WB[b])),
                          max_abs_diff(exact.R_WB[b].data(), worst_ref.R_WB[b].data(), 9)});
  }
  r.per_body.push_back({chain.end().name, norm(sub(exact.p_WE, worst_ref.p_WE)),
                        max_abs_diff(exact.R_WE.data(), worst_ref.R_WE.data(), 9)});
  return r;
}

}  // namespace armkin::experiments
