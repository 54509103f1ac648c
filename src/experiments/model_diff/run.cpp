// model-diff's run: the two models compared pose by pose, the fit, the link and the verdict.
#include "armkin/experiments/model_diff.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>

#include "armkin/chain.hpp"
#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {


std::vector<std::pair<std::string, std::string>> parse_joint_map(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string entry = text.substr(start, comma - start);
    const size_t colon = entry.find(':');
    if (colon == std::string::npos || entry.find(':', colon + 1) != std::string::npos || colon == 0 ||
        colon + 1 == entry.size())
      throw ParamError("{joint_map} entry '"_marks + entry + "' is not of the form joint_a:joint_b");
    out.emplace_back(entry.substr(0, colon), entry.substr(colon + 1));
    start = comma + 1;
  }
  return out;
}

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

struct Side {
  std::string path, label;  // label: "model A" or "model B"
  KinematicArrays arrays;
  Chain chain;
  Transform X_W_base;  // the body that carries the first moving body, in the world
};

// A length in the unit that reads best: "19.9 mm", "2.6 µm", "3.1e-10 m".
std::string length_text(double m) {
  const double a = std::abs(m);
  if (a == 0) return "0 m";
  if (a >= 1e-3) return format_number("%.1f mm", m * 1e3);
  if (a >= 1e-7) return format_number("%.1f µm", m * 1e6);
  return format_number("%.1e m", m);
}

std::string angle_text(double rad) {
  const double d = std::abs(rad * kDeg);
  return d >= 0.1 ? format_number("%.1f°", rad * kDeg) : format_number("%.3g°", rad * kDeg);
}

ChainSpec frame_spec(const KinematicArrays& m, const std::string& frame, const std::string& label,
                     const std::string& path) {
  ChainSpec spec;
  if (std::find(m.site_names.begin(), m.site_names.end(), frame) != m.site_names.end()) {
    spec.site = frame;
  } else if (std::find(m.body_names.begin(), m.body_names.end(), frame) != m.body_names.end() && frame != "world") {
    spec.body = frame;
  } else {
    std::vector<std::string> sites, bodies;
    for (const auto& s : m.site_names)
      if (!s.empty()) sites.push_back(s);
    for (size_t b = 1; b < m.body_names.size(); ++b)
      if (!m.body_names[b].empty()) bodies.push_back(m.body_names[b]);
    throw InputError("frame '" + frame + "' is neither a site nor a body of " + label + " (" + path +
                     "); sites: " + join_names(sites) + "; bodies: " + join_names(bodies));
  }
  return spec;
}

Side load_side(const std::string& path, const std::string& frame, const std::string& label) {
  Side s;
  s.path = path.empty() ? mj::default_model_path() : path;
  s.label = label;
  // The loader of every --model: MJCF or URDF, missing meshes dropped (kinematics only).
  s.arrays = mj::kinematic_arrays(mj::load_model_file(s.path).model.get());
  for (int j = 0; j < static_cast<int>(s.arrays.jnt_names.size()); ++j)
    s.arrays.jnt_names[j] = joint_label(s.arrays.jnt_names[j], j);
  s.chain = extract_chain(s.arrays, frame_spec(s.arrays, frame, label, s.path));
  return s;
}

// The frame of the body that carries the first moving body: the arm's base.
Transform base_frame(const Chain& chain) {
  Transform X;
  for (int b = 0; b < chain.first_moving_body(); ++b)
    X = compose(X, Transform{quat_to_matrix(chain.bodies()[b].quat), chain.bodies()[b].pos});
  return X;
}

// The chain again, with the given joints (in that order) as coordinates.
Chain with_joints(const Side& s, const std::vector<std::string>& joints) {
  ChainSpec spec;
  if (s.chain.end().kind == EndKind::kSite)
    spec.site = s.chain.end().name;
  else
    spec.body = s.chain.end().name;
  spec.joints = joints;
  return extract_chain(s.arrays, spec);
}

std::vector<std::string> path_joints(const Chain& chain) {
  std::vector<std::string> out;
  for (const auto& j : chain.joints()) out.push_back(j.name);
  return out;
}

constexpr std::string_view kUnnamed = " (unnamed)";  // joint_label's suffix

// "joint 'elbow'", or "joint #3 (unnamed)".
std::string joint_ref(const std::string& label) {
  return label.starts_with('#') && label.ends_with(kUnnamed) ? "joint " + label : "joint '" + label + "'";
}

int index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Matches the joints (by name, or by the map), checks them and orders the pairs as A's path.
std::vector<std::pair<std::string, std::string>> match_joints(const Side& a, const Side& b,
                                                              std::vector<std::pair<std::string, std::string>> map) {
  const auto ja = path_joints(a.chain), jb = path_joints(b.chain);
  const std::string end_a = "'" + a.chain.end().name + "'", end_b = "'" + b.chain.end().name + "'";
  const bool given = !map.empty();  // messages name --joint-map only when it was given
  const std::string names = given ? "{joint_map} names "_marks : "";
  if (map.empty()) {
    if (ja.size() != jb.size())
      throw ParamError("model A has " + std::to_string(ja.size()) + " joints on the path to " + end_a + " and model B has " +
                       std::to_string(jb.size()) + " on the path to " + end_b + "; give {joint_map} a1:b1,..."_marks);
    for (const auto& n : ja) {
      if (index_of(jb, n) < 0)
        throw ParamError(joint_ref(n) + " of model A is not on model B's path to " + end_b + " (" + join_names(jb) +
                         "); give {joint_map} a1:b1,..."_marks);
      map.emplace_back(n, n);
    }
  }
  std::vector<std::string> used_a, used_b;
  for (const auto& [na, nb] : map) {
    if (index_of(ja, na) < 0)
      throw ParamError::exact(names + joint_ref(na) + ", which is not on model A's path to " + end_a +
                              "; joints: " + join_names(ja));
    if (index_of(jb, nb) < 0)
      throw ParamError::exact(names + joint_ref(nb) + ", which is not on model B's path to " + end_b +
                              "; joints: " + join_names(jb));
    if (index_of(used_a, na) >= 0 || index_of(used_b, nb) >= 0)
      throw ParamError::exact(names + joint_ref(index_of(used_a, na) >= 0 ? na : nb) + " twice");
    used_a.push_back(na);
    used_b.push_back(nb);
  }
  // A partial map held the unmapped joints at zero while the verdict said "same arm": every
  // joint on either path is paired, or the pair is refused.
  for (const auto& n : ja)
    if (index_of(used_a, n) < 0)
      throw ParamError("{joint_map} leaves "_marks + joint_ref(n) + " of model A's path to " + end_a +
                       " unpaired; pair every joint of both paths (" + join_names(ja) + ")");
  for (const auto& n : jb)
    if (index_of(used_b, n) < 0)
      throw ParamError("{joint_map} leaves "_marks + joint_ref(n) + " of model B's path to " + end_b +
                       " unpaired; pair every joint of both paths (" + join_names(jb) + ")");
  std::stable_sort(map.begin(), map.end(),
                   [&](const auto& x, const auto& y) { return index_of(ja, x.first) < index_of(ja, y.first); });
  return map;
}

double axis_angle_deg(const Vec3& u, const Vec3& v) {
  return std::atan2(norm(cross(u, v)), dot(u, v)) * kDeg;
}

Vec3 in_frame(const Transform& X, const Vec3& p_W) { return rotate_transposed(X.R, sub(p_W, X.p)); }

GapSummary summarize(const std::vector<double>& gaps, const std::vector<double>& rot_deg, const std::vector<double>& qs,
                     int dof) {
  GapSummary g;
  g.median_m = median(gaps);
  for (size_t k = 0; k < gaps.size(); ++k) {
    if (g.worst_pose < 0 || gaps[k] > g.worst_m) {
      g.worst_m = gaps[k];
      g.worst_pose = static_cast<int>(k);
    }
    g.worst_rotation_deg = std::max(g.worst_rotation_deg, rot_deg[k]);
  }
  g.worst_q.assign(qs.begin() + static_cast<long>(g.worst_pose) * dof, qs.begin() + static_cast<long>(g.worst_pose + 1) * dof);
  return g;
}

// "along -x", "about y", or the components when no single axis carries it.
std::string direction_text(const Vec3& v, double magnitude, bool rotation) {
  const char* axes[3] = {"x", "y", "z"};
  int top = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[top])) top = i;
  bool single = true;
  for (int i = 0; i < 3; ++i)
    if (i != top && std::abs(v[i]) > 1e-3 * magnitude) single = false;
  if (rotation) {
    const double angle = norm(v);
    if (single) return angle_text(v[top] < 0 ? -angle : angle) + " about " + axes[top];
    return angle_text(angle) + " about (" + format_fixed(v[0] / angle, 3) + ", " + format_fixed(v[1] / angle, 3) + ", " +
           format_fixed(v[2] / angle, 3) + ")";
  }
  const double len = norm(v);
  if (single) return length_text(len) + " along " + (v[top] < 0 ? "-" : "") + axes[top];
  return length_text(len) + " (" + format_fixed(v[0] * 1e3, 2) + ", " + format_fixed(v[1] * 1e3, 2) + ", " +
         format_fixed(v[2] * 1e3, 2) + " mm)";
}

std::string frame_difference(const Vec3& xyz, const Vec3& rotvec) {
  std::vector<std::string> parts;
  if (norm(xyz) > kRoundingM) parts.push_back(direction_text(xyz, norm(xyz), false));
  if (norm(rotvec) * kDeg > kRoundingDeg) parts.push_back(direction_text(rotvec, norm(rotvec), true));
  if (parts.empty()) return "";
  return parts.size() == 1 ? parts[0] : parts[0] + " and " + parts[1];
}

std::vector<KinematicParam> params_for(FitKind kind, const Chain& chain) {
  std::vector<KinematicParam> out;
  if (kind == FitKind::kZeros || kind == FitKind::kAll) out = joint_offset_params(chain);
  if (kind == FitKind::kFrames || kind == FitKind::kAll) {
    const auto f = frame_params();
    out.insert(out.end(), f.begin(), f.end());
  }
  return out;
}

// Anchor and axis gaps of the fitted model A (in B's world) against B, per coordinate, worst over
// the poses; the index of the first beyond rounding, or -1.
struct FittedTable {
  std::vector<double> anchor_m, axis_deg;
  int first = -1;
};
FittedTable fitted_table(const Chain& a, const Chain& b, const KinematicParams& v, const std::vector<double>& qs, int poses) {
  const int n = a.dof();
  FittedTable t;
  t.anchor_m.assign(n, 0);
  t.axis_deg.assign(n, 0);
  FkWorkspace wa(a), wb(b);
  std::vector<double> qa(n);
  for (int k = 0; k < poses; ++k) {
    const double* q = qs.data() + static_cast<size_t>(k) * n;
    for (int c = 0; c < n; ++c) qa[c] = v.sign[c] * q[c] + v.offset[c];
    forward_kinematics(a, qa.data(), wa);
    forward_kinematics(b, q, wb);
    for (int c = 0; c < n; ++c) {
      const int ja = a.coord_joint()[c], jb = b.coord_joint()[c];
      const Vec3 anchor = v.base.apply(wa.anchor_W[ja]);
      Vec3 axis = rotate(v.base.R, wa.axis_W[ja]);
      if (v.sign[c] < 0) axis = {-axis[0], -axis[1], -axis[2]};
      t.anchor_m[c] = std::max(t.anchor_m[c], norm(sub(anchor, wb.anchor_W[jb])));
      t.axis_deg[c] = std::max(t.axis_deg[c], axis_angle_deg(axis, wb.axis_W[jb]));
    }
  }
  for (int c = 0; c < n && t.first < 0; ++c)
    if (t.anchor_m[c] > kRoundingM || t.axis_deg[c] > kRoundingDeg) t.first = c;
  return t;
}

// The rank of params on kIdentifiablePoses poses spread over the sampling ranges.
int identifiable_count(const Chain& chain, const std::vector<KinematicParam>& params, const std::vector<Range>& ranges,
                       uint64_t seed) {
  constexpr int kIdentifiablePoses = 100;
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 11);
  PoseObservations obs;
  obs.dof = chain.dof();
  for (int k = 0; k < kIdentifiablePoses; ++k) {
    for (int c = 0; c < chain.dof(); ++c) obs.q.push_back(rng.uniform(ranges[c].lower, ranges[c].upper));
    obs.p_WE.push_back({0, 0, 0});
    obs.R_WE.push_back({1, 0, 0, 0, 1, 0, 0, 0, 1});
  }
  return identifiability(chain, params, obs, KinematicParams::identity(chain)).rank;
}

// The least pose count whose poses (poses_of(k): this seed's first k) give the parameters the
// rank `identifiable`: more than `tried` (the count that fell short) and at least the least count
// the fit accepts (residual rows at least the parameters); 0 beyond kMaxPosesNeeded. More poses
// never lower the rank: doubling, then bisection.
template <class PosesOf>
int poses_needed(const Chain& chain, const std::vector<KinematicParam>& params, int identifiable, int tried,
                 const PosesOf& poses_of) {
  const std::vector<double> all = poses_of(kMaxPosesNeeded);
  auto full_rank = [&](int k) {
    PoseObservations obs;
    obs.dof = chain.dof();
    obs.q.assign(all.begin(), all.begin() + static_cast<long>(k) * obs.dof);
    obs.p_WE.assign(k, Vec3{0, 0, 0});
    obs.R_WE.assign(k, Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1});
    return identifiability(chain, params, obs, KinematicParams::identity(chain)).rank >= identifiable;
  };
  const int rows = rows_per_pose(FitOptions{}.rows);
  int lo = std::max((static_cast<int>(params.size()) + rows - 1) / rows - 1, tried);  // lo fails, hi passes
  if (lo >= kMaxPosesNeeded) return 0;
  int hi = lo + 1;
  while (!full_rank(hi)) {
    if (hi >= kMaxPosesNeeded) return 0;
    lo = hi;
    hi = std::min(2 * hi, kMaxPosesNeeded);
  }
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    (full_rank(mid) ? hi : lo) = mid;
  }
  return hi;
}

// Joints of different types are not two readings of one joint: a slide's metres against a
// hinge's radians fit to nonsense. Names both.
void check_pair_types(const Chain& ca, const Chain& cb) {
  for (int c = 0; c < ca.dof(); ++c) {
    const ChainJoint& ja = ca.joints()[ca.coord_joint()[c]];
    const ChainJoint& jb = cb.joints()[cb.coord_joint()[c]];
    if (ja.type != jb.type)
      throw ParamError(joint_ref(ja.name) + " of model A is a " + joint_type_text(ja.type) + " and " + joint_ref(jb.name) +
                       " of model B is a " + joint_type_text(jb.type) + "; a pair must be of one type (pair joints with {joint_map})"_marks);
  }
}

}  // namespace

std::string joint_label(const std::string& name, int joint_id) {
  return name.empty() ? "#" + std::to_string(joint_id) + std::string(kUnnamed) : name;
}

const char* joint_type_text(JointType type) {
  switch (type) {
    case JointType::kSlide: return "slide";
    case JointType::kHinge: return "hinge";
    case JointType::kBall: return "ball";
    case JointType::kFree: return "free";
  }
  return "joint";
}

void check_model_diff_config(const ModelDiffConfig& config) {
  check_count("{poses}"_marks, config.poses, kMaxModelDiffPoses);  // the field's bounds, for a library caller
  // An empty path is a mistake, not "the embedded model": model-diff '' B compared SO-101 with itself.
  if (config.model_a.empty()) throw InputError("model A: the path is empty; give a model file");
  if (config.model_b.empty()) throw InputError("model B: the path is empty; give a model file");
  if (config.frame_a.empty()) throw ParamError("{frame_a} is empty; give a site or a body of model A"_marks);
  if (config.frame_b.empty()) throw ParamError("{frame_b} is empty; give a site or a body of model B"_marks);
}

namespace {

// The two sides with their matched joints as coordinates, in A's path order (checked: every joint
// paired, each pair of one type).
struct Pair {
  Side A, B;
  std::vector<std::string> names_a, names_b;
  std::vector<std::pair<std::string, std::string>> map;
};
Pair load_pair(const ModelDiffConfig& config) {
  Pair p;
  p.A = load_side(config.model_a, config.frame_a, "model A");
  p.B = load_side(config.model_b, config.frame_b, "model B");
  p.map = match_joints(p.A, p.B, config.joint_map);
  for (const auto& [na, nb] : p.map) {
    p.names_a.push_back(na);
    p.names_b.push_back(nb);
  }
  p.A.chain = with_joints(p.A, p.names_a);
  p.B.chain = with_joints(p.B, p.names_b);
  check_pair_types(p.A.chain, p.B.chain);
  p.A.X_W_base = base_frame(p.A.chain);
  p.B.X_W_base = base_frame(p.B.chain);
  return p;
}

// The sampling range of each pair: within the limits of both. Ranges that do not overlap leave
// no pose within the limits of both: refused, naming them.
std::vector<Range> common_ranges(const Pair& p) {
  const Chain &ca = p.A.chain, &cb = p.B.chain;
  std::vector<Range> ranges(ca.dof());
  for (int c = 0; c < ca.dof(); ++c) {
    const Range ra = sample_range(ca, c), rb = sample_range(cb, c);
    ranges[c] = {std::max(ra.lower, rb.lower), std::min(ra.upper, rb.upper)};
    if (!(ranges[c].lower < ranges[c].upper)) {
      const char* unit = ca.joints()[ca.coord_joint()[c]].type == JointType::kSlide ? " m" : " rad";
      throw InputError("the ranges of " + joint_ref(p.names_a[c]) + " of model A [" + number_text(ra.lower) + ", " +
                       number_text(ra.upper) + "]" + unit + " and " + joint_ref(p.names_b[c]) + " of model B [" +
                       number_text(rb.lower) + ", " + number_text(rb.upper) + "]" + unit +
                       " do not overlap: no pose is within the limits of both");
    }
  }
  return ranges;
}

// The first `count` poses of a seed (the same for every count: --poses k uses the first k).
std::vector<double> seeded_poses(const std::vector<Range>& ranges, uint64_t seed, int count) {
  const int n = static_cast<int>(ranges.size());
  Rng rng(seed);
  std::vector<double> out(static_cast<size_t>(count) * n);
  for (int k = 0; k < count; ++k)
    for (int c = 0; c < n; ++c) out[static_cast<size_t>(k) * n + c] = rng.uniform(ranges[c].lower, ranges[c].upper);
  return out;
}

// The raw gap and the joint-by-joint table, both models at the same q (B's readings); B's tool
// poses are the fit's observations.
PoseObservations compare_raw(const Pair& p, const std::vector<double>& qs, int poses, ModelDiffResult& r) {
  const Chain &ca = p.A.chain, &cb = p.B.chain;
  const Transform &X_A = p.A.X_W_base, &X_B = p.B.X_W_base;
  const int n = ca.dof();
  FkWorkspace wa(ca), wb(cb);
  PoseObservations obs;
  obs.dof = n;
  obs.q = qs;
  std::vector<double> gaps(poses), rots(poses);
  r.joints.resize(n);
  for (int c = 0; c < n; ++c) {
    JointRow& row = r.joints[c];
    row.a = p.names_a[c];
    row.b = p.names_b[c];
    const Range ra = sample_range(ca, c), rb = sample_range(cb, c);
    row.range_a[0] = ra.lower, row.range_a[1] = ra.upper;
    row.range_b[0] = rb.lower, row.range_b[1] = rb.upper;
    row.limited_a = ca.joints()[ca.coord_joint()[c]].limited;
    row.limited_b = cb.joints()[cb.coord_joint()[c]].limited;
    row.slide = ca.joints()[ca.coord_joint()[c]].type == JointType::kSlide;
  }
  for (int k = 0; k < poses; ++k) {
    const double* q = qs.data() + static_cast<size_t>(k) * n;
    forward_kinematics(ca, q, wa);
    forward_kinematics(cb, q, wb);
    gaps[k] = norm(sub(wb.p_WE, wa.p_WE));
    rots[k] = rotation_angle(wa.R_WE, wb.R_WE) * kDeg;
    obs.p_WE.push_back(wb.p_WE);
    obs.R_WE.push_back(wb.R_WE);
    for (int c = 0; c < n; ++c) {
      const int ja = ca.coord_joint()[c], jb = cb.coord_joint()[c];
      JointRow& row = r.joints[c];
      row.anchor_gap_m = std::max(row.anchor_gap_m, norm(sub(in_frame(X_A, wa.anchor_W[ja]), in_frame(X_B, wb.anchor_W[jb]))));
      row.axis_gap_deg = std::max(row.axis_gap_deg, axis_angle_deg(rotate_transposed(X_A.R, wa.axis_W[ja]),
                                                                   rotate_transposed(X_B.R, wb.axis_W[jb])));
    }
    r.tool_gap_m = std::max(r.tool_gap_m, norm(sub(in_frame(X_A, wa.p_WE), in_frame(X_B, wb.p_WE))));
    r.tool_rotation_gap_deg = std::max(r.tool_rotation_gap_deg, rotation_angle(mat_multiply(transpose(X_A.R), wa.R_WE),
                                                                               mat_multiply(transpose(X_B.R), wb.R_WE)) * kDeg);
  }
  r.raw = summarize(gaps, rots, qs, n);
  for (auto& row : r.joints) {
    row.diverges = row.anchor_gap_m > kRoundingM || row.axis_gap_deg > kRoundingDeg;
    if (row.diverges && r.first_divergence.empty()) r.first_divergence = row.a;
  }
  r.tool_diverges = r.tool_gap_m > kRoundingM || r.tool_rotation_gap_deg > kRoundingDeg;
  if (r.first_divergence.empty() && r.tool_diverges) r.first_divergence = "tool";
  return obs;
}

// Fewer residuals than parameters cannot determine them: --poses 1 named a 265 mm tool gap.
void check_residuals(const ModelDiffConfig& config, int params) {
  const int rows = rows_per_pose(FitOptions{}.rows);
  const int residuals = config.poses * rows;
  if (params > 0 && residuals < params)
    throw ParamError("{poses} "_marks + std::to_string(config.poses) + " gives " + std::to_string(residuals) +
                     " residuals for the " + std::to_string(params) + " parameters of {fit} "_marks + to_string(config.fit) +
                     "; give {poses} "_marks + std::to_string((params + rows - 1) / rows) + " or more");
}

// The fit's starts: the model's values, then the difference of the range midpoints (two
// calibrations of one arm) and the signs the table suggests (an axis turned by more than 90°).
std::vector<KinematicParams> fit_starts(const ModelDiffResult& r, const KinematicParams& model, FitKind kind) {
  std::vector<KinematicParams> starts{model};
  if (kind == FitKind::kFrames) return starts;
  const int n = static_cast<int>(r.joints.size());
  KinematicParams mid = model;
  bool any = false;
  for (int c = 0; c < n; ++c) {
    if (!r.joints[c].limited_a || !r.joints[c].limited_b) continue;
    mid.offset[c] = 0.5 * (r.joints[c].range_a[0] + r.joints[c].range_a[1]) -
                    0.5 * (r.joints[c].range_b[0] + r.joints[c].range_b[1]);
    any |= mid.offset[c] != 0;
  }
  if (any) starts.push_back(mid);
  KinematicParams flipped = model;
  any = false;
  for (int c = 0; c < n; ++c)
    if (r.joints[c].axis_gap_deg > 90) flipped.sign[c] = -1, any = true;
  if (any) starts.push_back(flipped);
  return starts;
}

// One group the poses cannot tell apart, in words, with its combined value where armkin knows
// the symmetry (a base or tool turn about a joint's axis is that joint's zero).
Unidentifiable describe_group(const NullGroup& g, const std::vector<KinematicParam>& params,
                              const std::vector<std::string>& names_a, const KinematicParams& fitted, bool rank_deficient) {
  Unidentifiable u;
  int joint_param = -1;
  bool base_rot = false, tool_rot = false;
  for (int i : g.params) {
    u.params.push_back(params[i].name);
    if (params[i].kind == ParamKind::kJointOffset) joint_param = i;
    base_rot |= params[i].kind == ParamKind::kBaseRotation;
    tool_rot |= params[i].kind == ParamKind::kToolRotation;
  }
  // Too few poses: the combined value is no finding either.
  if (joint_param >= 0 && (base_rot || tool_rot) && !rank_deficient) {
    const std::string joint = names_a[params[joint_param].index];
    u.meaning = std::string("a turn of the ") + (base_rot ? "base" : "tool") + " about " + joint +
                "'s axis is the same motion as " + joint + "'s zero";
    u.has_combined = true;
    u.combined = fitted.offset[params[joint_param].index];
    u.combined_in = params[joint_param].name;
  } else {
    u.meaning = "these parameters move the tool together; how they split is arbitrary";
  }
  return u;
}

// The fit of what commonly differs (config.fit's parameters) to B's tool poses: r.fit, and the
// fitted values (the model's when nothing is fitted).
KinematicParams fit_models(const Pair& p, const ModelDiffConfig& config, const std::vector<KinematicParam>& params,
                           const std::vector<Range>& ranges, const PoseObservations& obs, ModelDiffResult& r) {
  const Chain& ca = p.A.chain;
  KinematicParams fitted = KinematicParams::identity(ca);
  r.fit.kind = config.fit;
  r.fit.tool_body = ca.bodies().back().name;
  r.fit.params = static_cast<int>(params.size());
  if (!params.empty()) {
    const FitResult fr = fit_kinematic_params(ca, params, obs, fit_starts(r, fitted, config.fit));
    fitted = fr.values;
    r.fit.rank = fr.rank;
    // How many the parameters' symmetry allows (the rank on well-spread poses): below it, the
    // poses do not determine what the fit names.
    r.fit.identifiable = identifiable_count(ca, params, ranges, config.seed);
    if (r.fit.rank_deficient())
      r.fit.poses_needed = poses_needed(ca, params, r.fit.identifiable, config.poses,
                                        [&](int count) { return seeded_poses(ranges, config.seed, count); });
    r.fit.singular_values = fr.singular_values;
    r.fit.starts = fr.starts;
    for (const auto& g : fr.unidentifiable)
      r.fit.unidentifiable.push_back(describe_group(g, params, p.names_a, fitted, r.fit.rank_deficient()));
  }
  r.fit.joint_offsets_rad = fitted.offset;
  r.fit.joint_signs = fitted.sign;
  const Transform base_B_in_A = inverse(fitted.base);
  r.fit.base_xyz_m = base_B_in_A.p;
  r.fit.base_rotvec_rad = rotvec_from_matrix(base_B_in_A.R);
  const Mat3 R_site = ca.end().kind == EndKind::kSite ? quat_to_matrix(ca.end().quat) : Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1};
  r.fit.tool_xyz_m = rotate(R_site, fitted.tool.p);
  r.fit.tool_rotvec_rad = rotate(R_site, rotvec_from_matrix(fitted.tool.R));
  return fitted;
}

// The tool-point gap the model `v` leaves against the observations.
GapSummary gap_after(const Chain& chain, const KinematicParams& v, const std::vector<double>& qs,
                     const PoseObservations& obs) {
  const int n = chain.dof(), poses = obs.size();
  std::vector<double> g(poses), rot(poses);
  for (int k = 0; k < poses; ++k) {
    Vec3 p;
    Mat3 R;
    predict_pose(chain, v, qs.data() + static_cast<size_t>(k) * n, p, R);
    g[k] = norm(sub(p, obs.p_WE[k]));
    rot[k] = rotation_angle(R, obs.R_WE[k]) * kDeg;
  }
  return summarize(g, rot, qs, n);
}

// A geometric difference: locate it on one link. Each body that carries a matched joint has its
// offset fitted in turn, with the fit's own parameters; the body that explains the most (the
// first in chain order among equals) is named.
void locate_link(const Pair& p, const std::vector<KinematicParam>& params, const KinematicParams& fitted,
                 const std::vector<double>& qs, const PoseObservations& obs, ModelDiffResult& r) {
  const Chain& ca = p.A.chain;
  double best_worst = r.after_fit.worst_m;
  for (int c = 0; c < ca.dof(); ++c) {
    const int j = ca.coord_joint()[c];
    int body = 0;
    while (!(ca.bodies()[body].joint_begin <= j && j < ca.bodies()[body].joint_end)) ++body;
    const int offset_index = body - ca.first_moving_body();
    auto link_params = params;
    const auto shift = body_shift_params(ca, offset_index);
    link_params.insert(link_params.end(), shift.begin(), shift.end());
    FitOptions opts;
    opts.search_starts = false;
    const FitResult lr = fit_kinematic_params(ca, link_params, obs, {fitted}, opts);
    const GapSummary with_link = gap_after(ca, lr.values, qs, obs);
    if (with_link.worst_m >= best_worst - std::max(kRoundingM, 1e-3 * best_worst)) continue;
    best_worst = with_link.worst_m;
    r.link.present = true;
    r.link.joint = p.names_a[c];
    r.link.body = ca.bodies()[body].name;
    r.link.shift_m = lr.values.body_shift[offset_index];
    const Vec3 pos = ca.bodies()[body].pos;
    r.link.length_change_m = norm(add(pos, r.link.shift_m)) - norm(pos);
    r.link.after_median_m = with_link.median_m;
    r.link.after_worst_m = with_link.worst_m;
    r.link.rank = lr.rank;
    r.link.params = static_cast<int>(link_params.size());
  }
}

// The findings of a fit that explains the gap: "the tool frames differ by ...", "joint x turns
// the other way", "joint y's zero differs by ...".
std::vector<std::string> fit_findings(const Chain& ca, const ModelDiffResult& r, const KinematicParams& fitted) {
  std::vector<std::string> findings;
  const std::string tool = frame_difference(r.fit.tool_xyz_m, r.fit.tool_rotvec_rad);
  if (!tool.empty()) findings.push_back("the tool frames differ by " + tool);
  const std::string base = frame_difference(r.fit.base_xyz_m, r.fit.base_rotvec_rad);
  if (!base.empty()) findings.push_back("the bases differ by " + base);
  for (int c = 0; c < ca.dof(); ++c) {
    const std::string& name = r.joints[c].a;
    if (fitted.sign[c] < 0) findings.push_back("joint " + name + " turns the other way");
    const bool slide = ca.joints()[ca.coord_joint()[c]].type == JointType::kSlide;
    if (slide ? std::abs(fitted.offset[c]) > kSlideZeroFloorM : std::abs(fitted.offset[c]) * kDeg > kRoundingDeg)
      findings.push_back("joint " + name + "'s zero differs by " +
                         (slide ? length_text(fitted.offset[c]) : angle_text(fitted.offset[c])));
  }
  return findings;
}

// The verdict, in one line (marked: "{fit}" and "{poses}" in the face's spelling).
std::string verdict(const Chain& ca, const ModelDiffConfig& config, const ModelDiffResult& r,
                    const KinematicParams& fitted, bool fitted_any, const FittedTable& table) {
  // A rank-deficient fit picks one of many equally good values: none of them is a finding.
  if (r.fit.rank_deficient())
    return "too few poses for the fit: its rank is " + std::to_string(r.fit.rank) + " on " + std::to_string(config.poses) +
           (config.poses == 1 ? " pose" : " poses") + ", below the " + std::to_string(r.fit.identifiable) +
           " its parameters have, so the poses do not determine the fitted values and none is named; " +
           (r.fit.poses_needed > 0 ? "{poses} "_marks + std::to_string(r.fit.poses_needed) + " or more reaches rank " +
                                         std::to_string(r.fit.identifiable)
                                   : "no {poses} up to "_marks + std::to_string(std::max(kMaxPosesNeeded, config.poses)) +
                                         " reaches it");
  auto agree = [](double m) { return m == 0 ? std::string("exactly") : "to " + length_text(m) + " (rounding)"; };
  if (!fitted_any) {
    if (!r.tool_diverges && r.first_divergence.empty() && r.raw.worst_m <= kRoundingM)
      return "same arm: the models agree " + agree(r.raw.worst_m);
    return "the models differ by " + length_text(r.raw.worst_m) + " at worst, first at " +
           (r.first_divergence == "tool" ? "the tool frame" : "joint " + r.first_divergence) +
           "; {fit} zeros, frames or all explains what it can"_marks;
  }
  const bool explained = r.after_fit.worst_m <= kRoundingM && r.after_fit.worst_rotation_deg <= kRoundingDeg;
  if (explained) {
    // How well the joints agree: the raw table when no joint diverges there (each model's own
    // base), else the fitted model's anchors.
    double joints_agree = 0;
    const bool raw_joints_agree =
        std::none_of(r.joints.begin(), r.joints.end(), [](const JointRow& row) { return row.diverges; });
    if (raw_joints_agree)
      for (const auto& row : r.joints) joints_agree = std::max(joints_agree, row.anchor_gap_m);
    else
      for (double g : table.anchor_m) joints_agree = std::max(joints_agree, g);
    const std::vector<std::string> findings = fit_findings(ca, r, fitted);
    if (findings.empty()) return "same arm: the models agree " + agree(r.after_fit.worst_m);
    std::string list;
    for (size_t i = 0; i < findings.size(); ++i) list += (i ? (i + 1 == findings.size() ? " and " : ", ") : "") + findings[i];
    return "same arm: " + list + "; the joints agree to " + length_text(joints_agree) +
           (joints_agree > 0 ? " (rounding in the files)" : "");
  }
  if (r.link.present) {
    const double len = r.link.length_change_m, shift = norm(r.link.shift_m);
    const std::string change = std::abs(len) >= 0.5 * shift
                                   ? format_number("%.3f mm ", std::abs(len) * 1e3) + (len >= 0 ? "longer" : "shorter")
                                   : "moved by " + direction_text(r.link.shift_m, shift, false);
    return "a geometric difference remains at joint " + r.link.joint + ": " + length_text(r.after_fit.worst_m) +
           " after the fit; the link to it (body " + r.link.body + "'s offset) is " + change + ", which leaves " +
           length_text(r.link.after_worst_m);
  }
  return "a difference remains at the tool frame: " + length_text(r.after_fit.worst_m) + ", " +
         angle_text(r.after_fit.worst_rotation_deg / kDeg) + " after the fit" +
         (config.fit == FitKind::kZeros ? "; {fit} frames or all measures it"_marks : "");
}

}  // namespace

ModelDiffResult run_model_diff(const ModelDiffConfig& config) {
  check_model_diff_config(config);
  check_model_diff_picture(config);
  const Pair pair = load_pair(config);
  const Chain &ca = pair.A.chain, &cb = pair.B.chain;
  ModelDiffResult r;
  r.model_a = pair.A.path;
  r.model_b = pair.B.path;
  r.frame_a = ca.end().name;
  r.frame_b = cb.end().name;
  r.joint_map = pair.map;
  r.poses = config.poses;
  r.seed = config.seed;

  const std::vector<Range> ranges = common_ranges(pair);
  const MemoryRequest memory = count_memory("{poses}"_marks, config.poses, 8.0 * (ca.dof() + 4), "for their joint coordinates and gaps");
  const std::vector<double> qs = seeded_poses(ranges, config.seed, config.poses);
  const PoseObservations obs = compare_raw(pair, qs, config.poses, r);

  const auto params = params_for(config.fit, ca);
  check_residuals(config, static_cast<int>(params.size()));
  const KinematicParams fitted = fit_models(pair, config, params, ranges, obs, r);
  r.after_fit = params.empty() ? r.raw : gap_after(ca, fitted, qs, obs);
  const bool explained = r.after_fit.worst_m <= kRoundingM && r.after_fit.worst_rotation_deg <= kRoundingDeg;
  const FittedTable table = fitted_table(ca, cb, fitted, qs, config.poses);
  if (!explained && !params.empty() && !r.fit.rank_deficient()) locate_link(pair, params, fitted, qs, obs, r);
  r.verdict = verdict(ca, config, r, fitted, !params.empty(), table);
  if (config.render) {
    draw_model_diff(config, r);
    r.render = *config.render;
  }
  return r;
}

}  // namespace armkin::experiments
