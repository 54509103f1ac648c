#include "armkin/chain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "armkin/error.hpp"

namespace armkin {

std::string join_names(const std::vector<std::string>& names) {
  if (names.empty()) return "(none)";
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  return out;
}

namespace {

const char* joint_type_name(int type) {
  switch (type) {
    case 0: return "free";
    case 1: return "ball";
    case 2: return "slide";
    case 3: return "hinge";
    default: return "unknown";
  }
}

std::vector<std::string> nonempty(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names)
    if (!n.empty()) out.push_back(n);
  return out;
}

int find_name(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

Vec3 vec3_at(const std::vector<double>& a, int i) { return {a[3 * i], a[3 * i + 1], a[3 * i + 2]}; }
Quat quat_at(const std::vector<double>& a, int i) {
  return {a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]};
}

Mat3 rot_z(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c, -s, 0, s, c, 0, 0, 0, 1};
}

// A rotation whose z column is the unit axis a, by Gram-Schmidt from x (from y when a is near x):
// an axis along +-z gives an exactly diagonal matrix, so z-axis joints keep their body's frame.
Mat3 frame_of_axis(const Vec3& a) {
  const Vec3 h = std::fabs(a[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const double d = dot(h, a);
  Vec3 x{h[0] - d * a[0], h[1] - d * a[1], h[2] - d * a[2]};
  const double n = norm(x);
  x = {x[0] / n, x[1] / n, x[2] / n};
  const Vec3 y = cross(a, x);
  return {x[0], y[0], a[0], x[1], y[1], a[1], x[2], y[2], a[2]};
}

// Writes R = Rz(phi1) Rx(alpha) Rz(phi2) (z-x-z angles, alpha in [0, pi]) and returns whether the
// fit reproduces every entry of R to within kFitTolerance. The fit fails only when R is not a
// rotation to rounding; near alpha = 0 or pi, phi1 and phi2 are ill-conditioned, and the check is
// what makes the result trustworthy there.
constexpr double kFitTolerance = 1e-15;
bool fit_zxz(const Mat3& R, double& phi1, double& cos_a, double& sin_a, double& phi2) {
  sin_a = std::hypot(R[2], R[5]);
  cos_a = R[8];
  if (sin_a > 1e-9) {
    phi1 = std::atan2(R[2], -R[5]);
    phi2 = std::atan2(R[6], R[7]);
  } else {  // z axes (anti)parallel: R = Rz(phi1) Rx(0 or pi)
    phi1 = std::atan2(R[3], R[0]);
    phi2 = 0;
  }
  const Mat3 Rx{1, 0, 0, 0, cos_a, -sin_a, 0, sin_a, cos_a};
  const Mat3 fit = mat_multiply(mat_multiply(rot_z(phi1), Rx), rot_z(phi2));
  for (int k = 0; k < 9; ++k)
    if (!(std::fabs(fit[k] - R[k]) <= kFitTolerance)) return false;
  return true;
}

// Every number the chain is built from is checked once, at extraction: MuJoCo's XML parser
// warns about 'nan' but accepts it, and says nothing about 'inf' or 1e300, and either would reach
// every FK result (or overflow in it) as a confident wrong answer. Quaternions and axes must be
// unit, as MuJoCo's compiler leaves them; lengths and angles at most kMaxModelValue in size, so
// that no sum or product of them in the FK can overflow.
constexpr double kMaxModelValue = 1e6;  // m or rad

std::string element(const char* kind, const std::vector<std::string>& names, int id) {
  const std::string& name = names[id];
  return name.empty() ? std::string(kind) + " #" + std::to_string(id) + " (unnamed)"
                      : std::string(kind) + " '" + name + "'";
}

void check_values(const std::string& what, const char* field, const double* v, int n, const char* unit) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) throw InputError(what + " " + field + " is not finite");
  for (int i = 0; i < n; ++i)
    if (std::fabs(v[i]) > kMaxModelValue)
      throw InputError(what + " " + field + " is too large (an entry above 1e6 " + unit + " in size)");
}

void check_unit(const std::string& what, const char* field, const double* v, int n) {
  check_values(what, field, v, n, "");
  double s = 0;
  for (int i = 0; i < n; ++i) s += v[i] * v[i];
  if (!(std::fabs(std::sqrt(s) - 1) <= 1e-9)) throw InputError(what + " " + field + " is not of unit length");
}

}  // namespace

// Snaps F's rotation to a signed permutation when every entry is within kFitTolerance of 0 or
// +-1 (turns that are multiples of 90 degrees: exact products, and often the identity), then sets
// its kind: the identity, a rotation about x when F was fitted as one, general otherwise.
void classify(FixedTransform& F, bool about_x) {
  Mat3 snapped{};
  std::array<int, 3> in_row{0, 0, 0}, in_column{0, 0, 0};
  bool permutation = true;
  for (int k = 0; k < 9 && permutation; ++k) {
    const double v = F.R[k];
    if (std::fabs(std::fabs(v) - 1) <= kFitTolerance) {
      snapped[k] = v > 0 ? 1.0 : -1.0;
      ++in_row[k / 3];
      ++in_column[k % 3];
    } else if (!(std::fabs(v) <= kFitTolerance)) {
      permutation = false;
    }
  }
  for (int i = 0; i < 3; ++i) permutation = permutation && in_row[i] == 1 && in_column[i] == 1;
  if (permutation) {
    F.R = snapped;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        if (F.R[3 * i + j] != 0) {
          F.column[j] = i;
          F.sign[j] = F.R[3 * i + j];
        }
  }
  const Mat3 identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (F.R == identity) {
    F.kind = FixedTransform::Kind::kIdentity;
  } else if (about_x) {
    F.kind = FixedTransform::Kind::kAboutX;
    F.cos_x = F.R[4];
    F.sin_x = F.R[7];
  } else {
    F.kind = permutation ? FixedTransform::Kind::kPermutation : FixedTransform::Kind::kGeneral;
  }
}

// FNV-1a over every number the kinematics depend on (defined below, with its hasher).
static uint64_t hash_chain(const Chain& chain);
// The arm's geoms in the joint frames of frames(). Every body is placed at the model's qpos0
// (where each joint's motion is the identity), each joint frame likewise, and a geom's pose in
// its joint frame is the difference of the two: rounding of order 1e-16 m, harmless for the
// floor test it serves.
// Every model body and joint frame placed at the model's qpos0, and where each body hangs on the
// chain: what the geoms and the mass properties are placed in their joint frames by.
struct Chain::Placement {
  std::vector<Transform> X_WB;     // (nbody) body frames at qpos0
  std::vector<Transform> X_WJ;     // (frames) joint frames after their motion at qpos0
  std::vector<int> chain_index;    // (nbody) index in bodies() of the body, -1 off the path
  std::vector<int> frame_of_body;  // (chain bodies) the last joint frame at or before it, -1: none
  // Index in bodies() of the nearest chain body at or above model body b.
  int chain_body(const KinematicArrays& m, int b) const {
    while (chain_index[b] < 0) b = m.body_parentid[b];
    return chain_index[b];
  }
};

Chain::Placement Chain::placement(const KinematicArrays& m) const {
  // MuJoCo numbers parents before children; other sources of arrays are held to that here, so
  // that the climbs end.
  for (int b = 1; b < m.nbody; ++b)
    if (m.body_parentid[b] < 0 || m.body_parentid[b] >= b)
      throw InputError("model arrays: " + element("body", m.body_names, b) + " has its parent after it");
  Placement pl;
  pl.X_WB.resize(m.nbody);
  for (int b = 1; b < m.nbody; ++b)  // parents come before children in MuJoCo's numbering
    pl.X_WB[b] = compose(pl.X_WB[m.body_parentid[b]], {quat_to_matrix(quat_at(m.body_quat, b)), vec3_at(m.body_pos, b)});
  // Joint frames at qpos0: F_k, then M_k at the motion value qpos0 + offset (+ quarter turns).
  const int nf = static_cast<int>(frames_.size());
  pl.X_WJ.resize(nf);
  Transform running;
  for (int k = 0; k < nf; ++k) {
    const JointFrame& f = frames_[k];
    running = compose(running, {f.F.R, f.F.p});
    if (f.coord >= 0) {
      const double x = joints_[f.joint].qpos0 + f.motion_offset;
      if (f.slide)
        running = compose(running, {Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1}, Vec3{0, 0, x}});
      else
        running = compose(running, {rot_z(x + f.quarter_turns * (M_PI / 2)), Vec3{}});
    }
    pl.X_WJ[k] = running;
  }
  // Each model body's nearest ancestor on the chain, and the last joint frame at or before it.
  pl.chain_index.assign(m.nbody, -1);
  for (size_t i = 0; i < bodies_.size(); ++i) pl.chain_index[bodies_[i].mj_id] = static_cast<int>(i);
  pl.frame_of_body.assign(bodies_.size(), -1);
  for (int k = 0; k < nf; ++k) {
    const int j = frames_[k].joint;
    for (size_t i = 0; i < bodies_.size(); ++i)
      if (j >= bodies_[i].joint_begin && j < bodies_[i].joint_end)
        for (size_t i2 = i; i2 < bodies_.size(); ++i2) pl.frame_of_body[i2] = k;
  }
  return pl;
}

void Chain::place_geoms(const KinematicArrays& m) {
  geoms_.clear();
  if (m.ngeom == 0) return;
  const Placement pl = placement(m);
  const std::vector<Transform>& X_WB = pl.X_WB;
  const std::vector<Transform>& X_WJ = pl.X_WJ;
  const std::vector<int>& chain_index = pl.chain_index;
  const std::vector<int>& frame_of_body = pl.frame_of_body;
  const int first = first_moving_body();
  for (int g = 0; g < m.ngeom; ++g)
    if (m.geom_type[g] != static_cast<int>(GeomType::kPlane) && (m.geom_bodyid[g] < 0 || m.geom_bodyid[g] >= m.nbody))
      throw InputError("model arrays: " + element("geom", m.geom_names, g) + " has no body");
  const std::vector<unsigned char> arm =
      arm_geom_mask(*this, m.nbody, m.body_parentid.data(), m.ngeom, m.geom_bodyid.data(), m.geom_type.data());
  for (int g = 0; g < m.ngeom; ++g) {
    if (!arm[g]) continue;  // not on the arm (the world, the floor, planes, other free bodies)
    const std::string what = element("geom", m.geom_names, g);
    int b = m.geom_bodyid[g];
    while (chain_index[b] < 0) b = m.body_parentid[b];  // the nearest chain body at or above it
    for (int o = m.geom_bodyid[g]; o != b; o = m.body_parentid[o]) {  // bodies off the path, under it
      check_values(element("body", m.body_names, o), "pos", m.body_pos.data() + 3 * o, 3, "m");
      check_unit(element("body", m.body_names, o), "quat", m.body_quat.data() + 4 * o, 4);
    }
    check_values(what, "pos", m.geom_pos.data() + 3 * g, 3, "m");
    check_unit(what, "quat", m.geom_quat.data() + 4 * g, 4);
    check_values(what, "size", m.geom_size.data() + 3 * g, 3, "m");
    check_values(what, "rbound", m.geom_rbound.data() + g, 1, "m");
    const int i = chain_index[b];
    ChainGeom cg;
    cg.name = g < static_cast<int>(m.geom_names.size()) ? m.geom_names[g] : "";
    cg.mj_id = g;
    cg.frame = i < first ? -1 : frame_of_body[i];
    const Transform X_WG = compose(X_WB[m.geom_bodyid[g]], {quat_to_matrix(quat_at(m.geom_quat, g)), vec3_at(m.geom_pos, g)});
    const Transform X_JG = cg.frame < 0 ? X_WG : compose(inverse(X_WJ[cg.frame]), X_WG);
    cg.R_JG = X_JG.R;
    cg.p_JG = X_JG.p;
    cg.type = static_cast<GeomType>(m.geom_type[g]);
    cg.size = vec3_at(m.geom_size, g);
    cg.rbound = m.geom_rbound[g];
    cg.contype = m.geom_contype[g];
    cg.conaffinity = m.geom_conaffinity[g];
    geoms_.push_back(cg);
  }
  std::stable_sort(geoms_.begin(), geoms_.end(),
                   [](const ChainGeom& a, const ChainGeom& b) { return a.frame < b.frame; });
}

// The mass of every body the chain moves (from the first moving body down, the bodies hanging off
// it included), placed in its joint frame at qpos0 and summed per frame: a body's principal
// inertia turned to the frame's axes (R D R^T) and moved to the frame's centre of mass by the
// parallel-axis theorem. Bodies above the first joint move with nothing and are left out.
void Chain::place_inertias(const KinematicArrays& m) {
  has_inertia_ = m.has_inertia();
  inertias_.assign(frames_.size(), LinkInertia{});
  armature_.assign(coord_joint_.size(), 0.0);
  gravity_ = m.gravity;
  if (!has_inertia_) return;
  check_values("model", "gravity", gravity_.data(), 3, "m/s^2");
  for (int c = 0; c < dof(); ++c) {
    const ChainJoint& j = joints_[coord_joint_[c]];
    const double a = m.dof_armature[j.dofadr];
    if (!std::isfinite(a) || a < 0) throw InputError(element("joint", m.jnt_names, j.mj_id) + " armature is negative or not finite");
    armature_[c] = a;
  }
  const Placement pl = placement(m);
  // Each body's mass, centre and inertia in its joint frame; then the frames' sums.
  struct Part {
    int frame;
    double mass;
    Vec3 com;
    Mat3 inertia;  // about the body's own centre of mass, axes of the joint frame
  };
  std::vector<Part> parts;
  for (int b = 1; b < m.nbody; ++b) {
    int a = b;
    while (a != 0 && pl.chain_index[a] < 0) a = m.body_parentid[a];
    if (a == 0) continue;  // not under the chain (another free body, the world's own)
    const int frame = pl.frame_of_body[pl.chain_index[a]];
    if (frame < 0) continue;  // fixed in the world
    const std::string what = element("body", m.body_names, b);
    const double mass = m.body_mass[b];
    const Vec3 d = vec3_at(m.body_inertia, b);
    if (!std::isfinite(mass) || mass < 0) throw InputError(what + " mass is negative or not finite");
    if (!std::isfinite(d[0]) || !std::isfinite(d[1]) || !std::isfinite(d[2]) || d[0] < 0 || d[1] < 0 || d[2] < 0)
      throw InputError(what + " inertia is negative or not finite");
    // Principal moments of a real body: each at most the sum of the other two (rounding allowed).
    const double slack = 1e-12 * (d[0] + d[1] + d[2]);
    for (int i = 0; i < 3; ++i)
      if (d[(i + 1) % 3] + d[(i + 2) % 3] + slack < d[i])
        throw InputError(what + " inertia breaks the triangle inequality (each principal moment at most the sum of the other two)");
    if (mass > kMaxModelValue || d[0] + d[1] + d[2] > kMaxModelValue)
      throw InputError(what + " mass or inertia is too large (above 1e6 kg or kg m^2)");
    if (pl.chain_index[b] < 0) {  // the path's own offsets were checked on the way down
      check_values(what, "pos", m.body_pos.data() + 3 * b, 3, "m");
      check_unit(what, "quat", m.body_quat.data() + 4 * b, 4);
    }
    check_values(what, "ipos", m.body_ipos.data() + 3 * b, 3, "m");
    check_unit(what, "iquat", m.body_iquat.data() + 4 * b, 4);
    const Transform X_WI = compose(pl.X_WB[b], {quat_to_matrix(quat_at(m.body_iquat, b)), vec3_at(m.body_ipos, b)});
    const Transform X_JI = compose(inverse(pl.X_WJ[frame]), X_WI);
    const Mat3 D{d[0], 0, 0, 0, d[1], 0, 0, 0, d[2]};
    parts.push_back({frame, mass, X_JI.p, mat_multiply(mat_multiply(X_JI.R, D), transpose(X_JI.R))});
  }
  for (const Part& p : parts) {
    LinkInertia& L = inertias_[p.frame];
    L.mass += p.mass;
    for (int i = 0; i < 3; ++i) L.com[i] += p.mass * p.com[i];
  }
  for (LinkInertia& L : inertias_)
    if (L.mass > 0)
      for (double& c : L.com) c /= L.mass;
  for (const Part& p : parts) {
    LinkInertia& L = inertias_[p.frame];
    const Vec3 r = sub(p.com, L.com);
    const double rr = dot(r, r);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        L.inertia[3 * i + j] += p.inertia[3 * i + j] + p.mass * ((i == j ? rr : 0.0) - r[i] * r[j]);
  }
  sum_loads();
}

void Chain::sum_loads() {
  double later = 0;  // the mass of the loads after frame k
  for (int k = static_cast<int>(inertias_.size()) - 1; k >= 0; --k) {
    LinkInertia& L = inertias_[k];
    const Vec3 next_origin = k + 1 < static_cast<int>(frames_.size()) ? frames_[k + 1].F.p : Vec3{};
    for (int i = 0; i < 3; ++i) L.first_moment[i] = L.mass * L.com[i] + later * next_origin[i];
    later += L.mass;
    L.subtree_mass = later;
  }
  const size_t stride = (inertias_.size() + 7) / 8 * 8;
  load_columns_.assign(kLoadColumns * stride, 0.0);
  for (size_t k = 0; k < inertias_.size(); ++k) {
    const LinkInertia& L = inertias_[k];
    load_columns_[kLoadMass * stride + k] = L.mass;
    for (int i = 0; i < 3; ++i) load_columns_[(kLoadCom + i) * stride + k] = L.com[i];
    for (int i = 0; i < 9; ++i) load_columns_[(kLoadInertia + i) * stride + k] = L.inertia[i];
  }
}

void Chain::build_joint_frames() {
  // The raw form: F_k = (everything since the previous joint frame) * G_k, with G_k = (frame of
  // the axis, anchor) in the body; after the joint, G_k^-1 leads back to the body frame. The
  // bodies before the first joint, and the offsets of the bodies between joints, fold into F.
  frames_.clear();
  Transform since;  // from the previous joint frame (or the world) to the current body point
  for (const ChainBody& body : bodies_) {
    since = compose(since, {quat_to_matrix(body.quat), body.pos});
    for (int j = body.joint_begin; j < body.joint_end; ++j) {
      const ChainJoint& jnt = joints_[j];
      const Transform G{frame_of_axis(jnt.axis), jnt.pos};
      const Transform F = compose(since, G);
      JointFrame f;
      f.F.R = F.R;
      f.F.p = F.p;
      f.motion_offset = -jnt.qpos0;  // mj_kinematics turns a hinge by qpos - qpos0
      f.coord = jnt.coord;
      f.joint = j;
      f.slide = jnt.type == JointType::kSlide;
      frames_.push_back(f);
      since = inverse(G);
    }
  }
  const Transform tip = compose(since, {quat_to_matrix(end_.quat), end_.pos});
  tip_ = FixedTransform{};
  tip_.R = tip.R;
  tip_.p = tip.p;

  // Twists. When joint k-1 is a moving hinge, write F_k's rotation as Rz(phi1) Rx(alpha) Rz(phi2):
  // Rz(phi1) commutes with joint k-1's turn, so it becomes part of that hinge's angle offset (the
  // translation is rotated back by it), and Rz(phi2) commutes with joint k's motion, so it moves
  // on into F_{k+1} (a twist of frame k about its own axis). F_k is left a rotation about x.
  for (size_t k = 0; k < frames_.size(); ++k) {
    JointFrame& f = frames_[k];
    double phi1, cos_a, sin_a, phi2;
    const bool absorb = k > 0 && !frames_[k - 1].slide && frames_[k - 1].coord >= 0 &&
                        fit_zxz(f.F.R, phi1, cos_a, sin_a, phi2);
    if (absorb) {
      // A multiple of 90 degrees (to within the fit's tolerance) goes to the exact quarter turns.
      JointFrame& prev = frames_[k - 1];
      const double turns = std::nearbyint(phi1 / (M_PI / 2));
      Mat3 Rz1 = rot_z(phi1);
      if (std::fabs(phi1 - turns * (M_PI / 2)) <= kFitTolerance) {
        const int q = static_cast<int>(((static_cast<long>(turns) % 4) + 4) % 4);
        prev.quarter_turns = (prev.quarter_turns + q) % 4;
        constexpr double kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};
        Rz1 = {kCos[q], -kSin[q], 0, kSin[q], kCos[q], 0, 0, 0, 1};
      } else {
        prev.motion_offset += phi1;
      }
      f.F.p = rotate_transposed(Rz1, f.F.p);
      f.F.R = {1, 0, 0, 0, cos_a, -sin_a, 0, sin_a, cos_a};
      if (phi2 != 0) {
        const Mat3 Rz2 = rot_z(phi2);
        FixedTransform& next = k + 1 < frames_.size() ? frames_[k + 1].F : tip_;
        next.R = mat_multiply(Rz2, next.R);
        next.p = rotate(Rz2, next.p);
      }
    }
    classify(f.F, absorb);
  }
  classify(tip_, false);
  for (JointFrame& f : frames_) {
    using Step = JointFrame::Step;
    using Kind = FixedTransform::Kind;
    if (f.coord < 0) {
      f.step = Step::kHeld;
    } else if (f.slide) {
      f.step = Step::kSlide;
    } else {
      const bool quarter = f.F.kind == Kind::kAboutX && f.F.sin_x * f.F.sin_x + f.F.cos_x * f.F.cos_x == 1 &&
                           (f.F.sin_x == 0 || f.F.cos_x == 0);
      f.step = f.F.kind == Kind::kIdentity ? Step::kTurn
               : quarter                   ? Step::kTurnQuarterX
               : f.F.kind == Kind::kAboutX ? Step::kTurnAboutX
                                           : Step::kTurnGeneral;
    }
  }
  quarter_turns_.assign((frames_.size() + 7) / 8 * 8, 0);
  motion_offsets_.assign(quarter_turns_.size(), 0.0);
  coords_in_order_ = true;
  for (size_t k = 0; k < frames_.size(); ++k) {
    quarter_turns_[k] = frames_[k].quarter_turns;
    motion_offsets_[k] = frames_[k].motion_offset;
    coords_in_order_ = coords_in_order_ && frames_[k].coord == static_cast<int>(k);
  }
  fingerprint_ = hash_chain(*this);
  shape_ = (static_cast<uint64_t>(bodies_.size()) << 32) | joints_.size();
}

std::vector<std::string> Chain::coord_names() const {
  std::vector<std::string> out;
  for (int j : coord_joint_) out.push_back(joints_[j].name);
  return out;
}

int Chain::first_moving_body() const {
  for (int b = 0; b < static_cast<int>(bodies_.size()); ++b)
    if (bodies_[b].joint_end > bodies_[b].joint_begin) return b;
  return static_cast<int>(bodies_.size());
}

LinkOffset Chain::link_offset(int i) const {
  i += first_moving_body();
  if (i < static_cast<int>(bodies_.size())) return {bodies_[i].name, bodies_[i].pos, bodies_[i].quat};
  return {end_.name, end_.pos, end_.quat};
}

void Chain::set_link_offset(int i, const LinkOffset& o) {
  i += first_moving_body();
  if (i < static_cast<int>(bodies_.size())) {
    bodies_[i].pos = o.pos;
    bodies_[i].quat = o.quat;
  } else {
    end_.pos = o.pos;
    end_.quat = o.quat;
  }
}

void check_sizes(const KinematicArrays& k, const std::string& source) {
  const auto need = [&](size_t got, long long want, const char* name) {
    if (static_cast<long long>(got) != want)
      throw InputError(source + ": model field " + name + " has " + std::to_string(got) + " entries, expected " +
                       std::to_string(want));
  };
  for (int count : {k.nq, k.nv, k.nbody, k.njnt, k.nsite, k.ngeom})
    if (count < 0) throw InputError(source + ": a model size is negative");
#define ARMKIN_CHECK_NAMES(name, count, adr) need(k.name.size(), k.count, #name);
  ARMKIN_KINEMATIC_NAMES(ARMKIN_CHECK_NAMES)
#undef ARMKIN_CHECK_NAMES
#define ARMKIN_CHECK_FIELD(type, name, count, per_row) need(k.name.size(), 1LL * per_row * k.count, #name);
  ARMKIN_KINEMATIC_FIELDS(ARMKIN_CHECK_FIELD)
  // The mass properties come all together or not at all.
  if (k.has_inertia()) {
    ARMKIN_INERTIAL_FIELDS(ARMKIN_CHECK_FIELD)
  }
#undef ARMKIN_CHECK_FIELD
#define ARMKIN_CHECK_EMPTY(type, name, count, per_row) need(k.name.size(), 0, #name);
  if (!k.has_inertia()) {
    ARMKIN_INERTIAL_FIELDS(ARMKIN_CHECK_EMPTY)
  }
#undef ARMKIN_CHECK_EMPTY
}

void resolve_sameframe(KinematicArrays& k, const SameFrameArrays& s, const std::string& source) {
  const auto need = [&](size_t got, long long want, const char* name) {
    if (static_cast<long long>(got) != want)
      throw InputError(source + ": model field " + name + " has " + std::to_string(got) + " entries, expected " +
                       std::to_string(want));
  };
  need(s.body_sameframe.size(), k.nbody, "body_sameframe");
  need(s.site_sameframe.size(), k.nsite, "site_sameframe");
  need(s.geom_sameframe.size(), k.ngeom, "geom_sameframe");
  need(s.body_ipos.size(), 3LL * k.nbody, "body_ipos");
  need(s.body_iquat.size(), 4LL * k.nbody, "body_iquat");
  need(k.site_bodyid.size(), k.nsite, "site_bodyid");
  need(k.geom_bodyid.size(), k.ngeom, "geom_bodyid");
  need(k.site_pos.size(), 3LL * k.nsite, "site_pos");
  need(k.site_quat.size(), 4LL * k.nsite, "site_quat");
  need(k.geom_pos.size(), 3LL * k.ngeom, "geom_pos");
  need(k.geom_quat.size(), 4LL * k.ngeom, "geom_quat");
  // mjtSameFrame: 0 none, 1 body, 2 inertia, 3 body rotation, 4 inertia rotation.
  const auto code = [&](const std::vector<int>& v, int i, const char* name) {
    if (v[i] < 0 || v[i] > 4)
      throw InputError(source + ": " + name + "[" + std::to_string(i) + "] is " + std::to_string(v[i]) +
                       ", not a frame code (0 to 4)");
    return v[i];
  };
  const auto body_of = [&](int b, const char* what) {
    if (b < 0 || b >= k.nbody) throw InputError(source + ": a " + what + "'s body is outside the model");
    return b;
  };
  // The inertial frame of body b as mj_kinematics places it (its own mark says body or not).
  const auto inertial = [&](int b, double* pos, double* quat) {
    const int c = code(s.body_sameframe, b, "body_sameframe");
    for (int i = 0; i < 3; ++i) pos[i] = c == 1 ? 0.0 : s.body_ipos[3 * b + i];
    for (int i = 0; i < 4; ++i) quat[i] = c == 1 || c == 3 ? (i == 0 ? 1.0 : 0.0) : s.body_iquat[4 * b + i];
  };
  const auto resolve = [&](int c, int b, double* pos, double* quat) {
    if (c == 0) return;
    double ipos[3], iquat[4];
    inertial(b, ipos, iquat);
    if (c == 1 || c == 2)
      for (int i = 0; i < 3; ++i) pos[i] = c == 1 ? 0.0 : ipos[i];
    for (int i = 0; i < 4; ++i) quat[i] = c == 1 || c == 3 ? (i == 0 ? 1.0 : 0.0) : iquat[i];
  };
  for (int i = 0; i < k.nsite; ++i)
    resolve(code(s.site_sameframe, i, "site_sameframe"), body_of(k.site_bodyid[i], "site"), &k.site_pos[3 * i],
            &k.site_quat[4 * i]);
  if (k.has_inertia()) {
    need(k.body_ipos.size(), 3LL * k.nbody, "body_ipos");
    need(k.body_iquat.size(), 4LL * k.nbody, "body_iquat");
    for (int b = 0; b < k.nbody; ++b) inertial(b, &k.body_ipos[3 * b], &k.body_iquat[4 * b]);
  }
  for (int i = 0; i < k.ngeom; ++i)
    resolve(code(s.geom_sameframe, i, "geom_sameframe"), body_of(k.geom_bodyid[i], "geom"), &k.geom_pos[3 * i],
            &k.geom_quat[4 * i]);
}

Chain extract_chain(const KinematicArrays& m, const ChainSpec& spec) {
  check_sizes(m, "model arrays");
  Chain chain;
  chain.mujoco_arithmetic_ = m.mujoco_arithmetic;
  int end_body = -1;
  if (!spec.body.empty()) {
    end_body = find_name(m.body_names, spec.body);
    if (end_body < 0)
      throw InputError("unknown body '" + spec.body + "'; bodies: " + join_names(nonempty(m.body_names)));
    if (end_body == 0) throw InputError("body 'world' has no joints above it; pick a body of the arm");
    chain.end_ = {EndKind::kBody, spec.body, end_body, Vec3{0, 0, 0}, Quat{1, 0, 0, 0}};
  } else {
    const int site = find_name(m.site_names, spec.site);
    if (site < 0)
      throw InputError("unknown site '" + spec.site + "'; sites: " + join_names(nonempty(m.site_names)));
    end_body = m.site_bodyid[site];
    chain.end_ = {EndKind::kSite, spec.site, site, vec3_at(m.site_pos, site), quat_at(m.site_quat, site)};
    const std::string what = element("site", m.site_names, site);
    check_values(what, "pos", chain.end_.pos.data(), 3, "m");
    check_unit(what, "quat", chain.end_.quat.data(), 4);
  }
  const std::string end_desc =
      std::string(chain.end_.kind == EndKind::kSite ? "site '" : "body '") + chain.end_.name + "'";

  // Walk from the end body up to the world, then lay the path out parents first.
  std::vector<int> path;
  for (int b = end_body; b != 0; b = m.body_parentid[b]) path.push_back(b);
  std::reverse(path.begin(), path.end());

  for (int b : path) {
    ChainBody body;
    body.name = m.body_names[b];
    body.mj_id = b;
    body.pos = vec3_at(m.body_pos, b);
    body.quat = quat_at(m.body_quat, b);
    const std::string what = element("body", m.body_names, b);
    check_values(what, "pos", body.pos.data(), 3, "m");
    check_unit(what, "quat", body.quat.data(), 4);
    body.joint_begin = static_cast<int>(chain.joints_.size());
    for (int k = 0; k < m.body_jntnum[b]; ++k) {
      const int j = m.body_jntadr[b] + k;
      const int type = m.jnt_type[j];
      if (type != static_cast<int>(JointType::kHinge) && type != static_cast<int>(JointType::kSlide)) {
        throw InputError(std::string("joint '") + m.jnt_names[j] + "' on the path to " + end_desc + " is a " +
                         joint_type_name(type) + " joint; armkin supports hinge and slide joints");
      }
      ChainJoint jnt;
      jnt.name = m.jnt_names[j];
      jnt.type = static_cast<JointType>(type);
      jnt.axis = vec3_at(m.jnt_axis, j);
      jnt.pos = vec3_at(m.jnt_pos, j);
      jnt.qpos0 = m.qpos0[m.jnt_qposadr[j]];
      jnt.limited = m.jnt_limited[j] != 0;
      jnt.lower = m.jnt_range[2 * j];
      jnt.upper = m.jnt_range[2 * j + 1];
      jnt.mj_id = j;
      jnt.qposadr = m.jnt_qposadr[j];
      jnt.dofadr = m.jnt_dofadr[j];
      const std::string jwhat = element("joint", m.jnt_names, j);
      const char* unit = jnt.type == JointType::kHinge ? "rad" : "m";
      check_unit(jwhat, "axis", jnt.axis.data(), 3);
      check_values(jwhat, "pos", jnt.pos.data(), 3, "m");
      check_values(jwhat, "range", &m.jnt_range[2 * j], 2, unit);
      check_values(jwhat, "ref", &jnt.qpos0, 1, unit);
      // Unlimited too: MuJoCo leaves a joint with a reversed range unlimited under autolimits,
      // a typo that moved the joint anywhere (the text check refuses it first; this is for
      // models that come compiled, such as from_mujoco's).
      if (!(jnt.lower <= jnt.upper))
        throw InputError(jwhat + " range is empty (lower limit above the upper)" +
                         (jnt.limited ? "" : "; MuJoCo left the joint unlimited"));
      chain.joints_.push_back(jnt);
    }
    body.joint_end = static_cast<int>(chain.joints_.size());
    chain.bodies_.push_back(body);
  }

  std::vector<std::string> path_joints;
  for (const auto& j : chain.joints_) path_joints.push_back(j.name);
  if (chain.joints_.empty()) throw InputError("no joint on the path from the world to " + end_desc);

  if (!spec.joints.empty()) {
    for (const auto& name : spec.joints) {
      const int j = find_name(path_joints, name);
      if (j < 0) {
        const bool elsewhere = find_name(m.jnt_names, name) >= 0;
        throw InputError("joint '" + name + "' is " + (elsewhere ? "not on the path to " : "unknown; joints on the path to ") +
                         (elsewhere ? end_desc + "; joints on the path: " : end_desc + ": ") + join_names(path_joints));
      }
      if (chain.joints_[j].coord >= 0) throw InputError("joint '" + name + "' is named twice in the chain's joint list");
      chain.joints_[j].coord = static_cast<int>(chain.coord_joint_.size());
      chain.coord_joint_.push_back(j);
    }
  } else {
    for (int j = 0; j < static_cast<int>(chain.joints_.size()); ++j) chain.coord_joint_.push_back(j);
    for (int c = 0; c < chain.dof(); ++c) chain.joints_[chain.coord_joint_[c]].coord = c;
  }
  chain.build_joint_frames();
  chain.place_geoms(m);
  chain.place_inertias(m);
  return chain;
}

namespace {
// FNV-1a over the bytes of each value.
struct Hasher {
  uint64_t h = 1469598103934665603ULL;
  template <class T>
  void add_one(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    for (size_t i = 0; i < sizeof(T); ++i) h = (h ^ p[i]) * 1099511628211ULL;
  }
  template <class... T>
  void add(const T&... v) {
    (add_one(v), ...);
  }
};
}  // namespace

static uint64_t hash_chain(const Chain& chain) {
  Hasher hs;
  hs.add(chain.bodies().size());
  for (const ChainBody& b : chain.bodies()) hs.add(b.pos, b.quat, b.joint_begin, b.joint_end);
  hs.add(chain.joints().size());
  for (const ChainJoint& j : chain.joints()) hs.add(j.type, j.axis, j.pos, j.qpos0, j.limited, j.lower, j.upper, j.coord);
  hs.add(chain.end().kind, chain.end().pos, chain.end().quat);
  return hs.h;
}

Chain with_link_offsets(const Chain& chain, const std::vector<LinkOffset>& offsets) {
  const int n = chain.num_link_offsets();
  if (static_cast<int>(offsets.size()) != n)
    throw InputError("a chain with " + std::to_string(n) + " link offsets cannot take " +
                     std::to_string(offsets.size()));
  Chain out = chain;
  for (int k = 0; k < n; ++k) out.set_link_offset(k, {chain.link_offset(k).name, offsets[k].pos, offsets[k].quat});
  out.build_joint_frames();
  out.sum_loads();  // the frames' fixed origins moved
  return out;
}

Chain with_geoms(const Chain& chain, std::vector<ChainGeom> geoms) {
  const int nf = static_cast<int>(chain.frames_.size());
  for (const ChainGeom& g : geoms)
    if (g.frame < -1 || g.frame >= nf) throw InputError("geom '" + g.name + "' is on no joint frame of the chain");
  std::stable_sort(geoms.begin(), geoms.end(), [](const ChainGeom& a, const ChainGeom& b) { return a.frame < b.frame; });
  Chain out = chain;
  out.geoms_ = std::move(geoms);
  return out;
}

Chain swap_link_offsets(const Chain& chain, int i, int j) {
  const int n = chain.num_link_offsets();
  if (i < 0 || j < 0 || i >= n || j >= n || i == j) {
    std::vector<std::string> names;
    for (int k = 0; k < n; ++k) names.push_back(std::to_string(k) + " " + chain.link_offset(k).name);
    throw InputError("the link offsets to swap must be two different ones from 0 to " + std::to_string(n - 1) + " (" + join_names(names) +
                     "), got " + std::to_string(i) + "," + std::to_string(j));
  }
  std::vector<LinkOffset> offsets;
  for (int k = 0; k < n; ++k) offsets.push_back(chain.link_offset(k));
  std::swap(offsets[i], offsets[j]);
  return with_link_offsets(chain, offsets);
}

void chain_to_qpos(const Chain& chain, const double* qpos0, int nq, const double* q, double* qpos) {
  std::copy(qpos0, qpos0 + nq, qpos);
  for (int c = 0; c < chain.dof(); ++c) qpos[chain.joints()[chain.coord_joint()[c]].qposadr] = q[c];
}

}  // namespace armkin
