#include "armkin/fk.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "armkin/error.hpp"
#include "armkin/text.hpp"
#include "motions.hpp"
#include "trig.hpp"

namespace armkin {

namespace {

template <class T, size_t N>
std::array<T, N> nan_array() {
  std::array<T, N> a;
  a.fill(T(std::numeric_limits<double>::quiet_NaN()));
  return a;
}

template <class T>
void fill_end_nan(FkWorkspaceT<T>& ws) {
  ws.p_WE = nan_array<T, 3>();
  ws.R_WE = nan_array<T, 9>();
}

}  // namespace

template <class T>
FkWorkspaceT<T>::FkWorkspaceT(const Chain& chain)
    : p_WB(chain.bodies().size(), nan_array<T, 3>()),
      q_WB(chain.bodies().size(), nan_array<T, 4>()),
      R_WB(chain.bodies().size(), nan_array<T, 9>()),
      axis_W(chain.joints().size(), nan_array<T, 3>()),
      anchor_W(chain.joints().size(), nan_array<T, 3>()),
      p_WE(nan_array<T, 3>()),
      R_WE(nan_array<T, 9>()),
      chain_shape_(chain.shape()) {}

namespace {

// Joints whose half-angle sine and cosine are computed before the pass (the rest inline).
constexpr int kHoistedJoints = 16;

// axis_angle_quat (mju_axisAngle2Quat) with sin(angle / 2) and cos(angle / 2) given.
template <class T>
inline QuatT<T> axis_angle_quat_given(const Vec3& axis, const T& angle, const T& s, const T& c) {
  if (is_exactly(angle, 0.0)) {
    return {T(1), T(0), T(0), T(0)};
  }
  return {c, axis[0] * s, axis[1] * s, axis[2] * s};
}

// --- FkKernel::kMujoco ---------------------------------------------------------------------------
// mj_kinematics' operations in mj_kinematics' order. kAllFrames stores every body frame, joint
// axis and anchor in ws (what the Jacobian needs); without it only the end frame is written and
// the running frame stays in registers. Both perform the same operations in the same order, so
// their end frames are bit-identical.
// kA is the extracting MuJoCo's quaternion arithmetic (Chain::mujoco_arithmetic).
template <class T, bool kAllFrames, MujocoArithmetic kA>
inline void mujoco_kernel(const Chain& chain, const T* q, FkWorkspaceT<T>* ws, Vec3T<T>& p_WE,
                      Mat3T<T>& R_WE) {
  if constexpr (kAllFrames)
    assert(ws->p_WB.size() == chain.bodies().size() && ws->axis_W.size() == chain.joints().size());
  const int nbody = static_cast<int>(chain.bodies().size());
  const ChainBody* bodies = chain.bodies().data();
  const ChainJoint* joints = chain.joints().data();
  // The parent's frame, carried from one body to the next.
  Vec3T<T> p_WP{};
  QuatT<T> q_WP{};
  Mat3T<T> R_WP{};
  // The sines and cosines depend on q alone: computing them first takes the libm calls off the
  // dependent chain of products that links each body to its parent.
  const int nhoist = std::min(static_cast<int>(chain.joints().size()), kHoistedJoints);
  T half_sin[kHoistedJoints], half_cos[kHoistedJoints];
  for (int j = 0; j < nhoist; ++j) {
    const ChainJoint& jnt = joints[j];
    const T angle = jnt.coord >= 0 ? q[jnt.coord] - jnt.qpos0 : T(0);
    using std::cos;
    using std::sin;
    half_sin[j] = sin(angle * 0.5);
    half_cos[j] = cos(angle * 0.5);
  }
  for (int b = 0; b < nbody; ++b) {
    const ChainBody& body = bodies[b];
    Vec3T<T> p;
    QuatT<T> quat;
    // mj_kinematics: the fixed offset, rotated by the parent's xmat; composed with body_quat.
    if (b > 0) {
      p = add(rotate(R_WP, body.pos), p_WP);
      quat = quat_multiply<kA>(q_WP, body.quat);
    } else {  // the parent is the world
      p = to_scalar<T>(body.pos);
      quat = to_scalar<T>(body.quat);
    }
    for (int j = body.joint_begin; j < body.joint_end; ++j) {
      const ChainJoint& jnt = joints[j];
      // mj_kinematics: xaxis and xanchor from the orientation accumulated so far. A hinge's
      // axis does not enter the pose, so the end-frame pass skips it.
      const bool slide = jnt.type == JointType::kSlide;
      Vec3T<T> axis_W{};
      if (kAllFrames || slide) axis_W = quat_rotate(quat, jnt.axis);
      const Vec3T<T> anchor_W = add(quat_rotate(quat, jnt.pos), p);
      if constexpr (kAllFrames) {
        ws->axis_W[j] = axis_W;
        ws->anchor_W[j] = anchor_W;
      }
      // A held joint sits at qpos0, where MuJoCo's (qpos - qpos0) is exactly zero.
      const T angle = jnt.coord >= 0 ? q[jnt.coord] - jnt.qpos0 : T(0);
      if (slide) {
        for (int k = 0; k < 3; ++k) p[k] += axis_W[k] * angle;  // mju_addToScl3
      } else {
        quat = quat_multiply<kA>(quat, j < nhoist ? axis_angle_quat_given(jnt.axis, angle, half_sin[j], half_cos[j])
                                              : axis_angle_quat(jnt.axis, angle));
        // The rotation is about the anchor, not the body origin: move the origin back.
        p = sub(anchor_W, quat_rotate(quat, jnt.pos));
      }
    }
    quat_normalize<kA>(quat);  // once per body, as mj_kinematics does
    q_WP = quat;
    p_WP = p;
    R_WP = quat_to_matrix<kA>(quat);
    if constexpr (kAllFrames) {
      ws->q_WB[b] = q_WP;
      ws->p_WB[b] = p_WP;
      ws->R_WB[b] = R_WP;
    }
  }
  // The end frame is placed from its body's frame (mj_local2Global).
  if (chain.end().kind == EndKind::kSite) {
    p_WE = add(rotate(R_WP, chain.end().pos), p_WP);
    R_WE = quat_to_matrix<kA>(quat_multiply<kA>(q_WP, chain.end().quat));
  } else {
    p_WE = p_WP;
    R_WE = R_WP;
  }
}

// --- FkKernel::kFast -----------------------------------------------------------------------------
// The joint-frame form (Chain::frames): T_WE = F_0 M_0 F_1 M_1 ... M_{n-1} F_tip. The running
// frame is held as its three rotation columns and its origin, each a column vector over the rows
// x, y, z: a joint's turn about its frame's z axis mixes columns x and y, a fixed rotation about x
// mixes y and z, and nothing is normalised. For double a column is one 4-lane vector (the fourth
// lane is padding), so that each line below is a few SIMD instructions.

// Forced inlining: the AVX2 entry points below compile the kernel for AVX2 only if it is inlined
// into them.
#if defined(__GNUC__)
#define ARMKIN_INLINE inline __attribute__((always_inline))
#else
#define ARMKIN_INLINE inline
#endif

// A column of three values, lane by lane (for double, complex and any scalar).
template <class T>
struct Col {
  using Scalar = T;
  // The sines and cosines, two at a time (SSE2).
  using TrigV = Lanes2;
  using TrigU = Lanes2U;
  static constexpr int kTrigLanes = 2;
  std::array<T, 3> v;
  static ARMKIN_INLINE Col make(const T& x, const T& y, const T& z) { return {{x, y, z}}; }
  ARMKIN_INLINE T operator[](int i) const { return v[i]; }
  friend ARMKIN_INLINE Col operator+(const Col& a, const Col& b) { return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2]}}; }
  friend ARMKIN_INLINE Col operator-(const Col& a, const Col& b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]}}; }
  friend ARMKIN_INLINE Col operator-(const Col& a) { return {{-a.v[0], -a.v[1], -a.v[2]}}; }
  template <class S>
  friend ARMKIN_INLINE Col operator*(const Col& a, const S& s) { return {{a.v[0] * s, a.v[1] * s, a.v[2] * s}}; }
};

// A column of doubles as one 4-lane vector (the fourth lane is padding), for the AVX2 build of
// the kernel: each line of it becomes one or two instructions. Its lane-wise + - * are the IEEE
// operations, rounding exactly as the scalar ones do, so it gives Col<double>'s results bit for
// bit. (On baseline x86-64 the compiler splits 4-lane vectors badly, so that build uses Col.)
struct Col4 {
  using Scalar = double;
  using TrigV = Lanes4;
  using TrigU = Lanes4U;
  static constexpr int kTrigLanes = 4;
  using V = double __attribute__((vector_size(32)));
  V v;
  static ARMKIN_INLINE Col4 make(double x, double y, double z) { return {V{x, y, z, 0.0}}; }
  ARMKIN_INLINE double operator[](int i) const { return v[i]; }
  friend ARMKIN_INLINE Col4 operator+(const Col4& a, const Col4& b) { return {a.v + b.v}; }
  friend ARMKIN_INLINE Col4 operator-(const Col4& a, const Col4& b) { return {a.v - b.v}; }
  friend ARMKIN_INLINE Col4 operator-(const Col4& a) { return {-a.v}; }
  friend ARMKIN_INLINE Col4 operator*(const Col4& a, double s) { return {a.v * s}; }
};

// A column for the batch kernel, across poses: each of x, y, z is a vector V holding that
// coordinate for kLanes poses (structure of arrays), so every line of the kernel runs kLanes poses
// at once. Lane l performs the operations that Col<double> performs for pose l. With kRelaxed
// false its results are the single-pose kernel's bit for bit (the baseline build); with kRelaxed
// (the AVX2 + FMA and AVX-512F builds) the sines and cosines are sin_cos_lanes_minimax and the
// builds fuse multiplies and adds, so the results differ from the single-pose kernel's by
// rounding (tests/fk_test.cpp bounds it: within 5e-16 m).
template <class V, class U, bool kRelaxedArithmetic = false>
struct ColSoa {
  using Scalar = V;
  using Bits = U;
  static constexpr bool kRelaxed = kRelaxedArithmetic;
  static constexpr int kLanes = sizeof(V) / sizeof(double);
  std::array<V, 3> v;
  static ARMKIN_INLINE ColSoa make(double x, double y, double z) {
    ColSoa c;
    for (int l = 0; l < kLanes; ++l) {
      c.v[0][l] = x;
      c.v[1][l] = y;
      c.v[2][l] = z;
    }
    return c;
  }
  ARMKIN_INLINE const V& operator[](int i) const { return v[i]; }
  friend ARMKIN_INLINE ColSoa operator+(const ColSoa& a, const ColSoa& b) { return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2]}}; }
  friend ARMKIN_INLINE ColSoa operator-(const ColSoa& a, const ColSoa& b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]}}; }
  friend ARMKIN_INLINE ColSoa operator-(const ColSoa& a) { return {{-a.v[0], -a.v[1], -a.v[2]}}; }
  template <class S>
  friend ARMKIN_INLINE ColSoa operator*(const ColSoa& a, const S& s) { return {{a.v[0] * s, a.v[1] * s, a.v[2] * s}}; }
};

template <class T>
struct IsSoa : std::false_type {};
template <class V, class U, bool kR>
struct IsSoa<ColSoa<V, U, kR>> : std::true_type {};

template <class C>
struct Frame {
  C x, y, z;  // rotation columns (R_WJ's columns)
  C p;        // origin, m
};

// frame <- frame * Rz(angle), given the angle's sine and cosine.
template <class C>
ARMKIN_INLINE void turn_about_z(Frame<C>& f, typename C::Scalar s, typename C::Scalar c) {
  const C x = f.x * c + f.y * s;
  f.y = f.y * c - f.x * s;
  f.x = x;
}

// frame <- frame * (identity, p).
template <class C>
ARMKIN_INLINE void translate(Frame<C>& f, const Vec3& p) {
  f.p = f.p + (f.x * p[0] + f.y * p[1] + f.z * p[2]);
}

// frame <- frame * F.
template <class C>
ARMKIN_INLINE void apply_fixed(Frame<C>& f, const FixedTransform& F) {
  translate(f, F.p);
  switch (F.kind) {
    case FixedTransform::Kind::kIdentity:
      break;
    case FixedTransform::Kind::kAboutX: {
      const C y = f.y * F.cos_x + f.z * F.sin_x;
      f.z = f.z * F.cos_x - f.y * F.sin_x;
      f.y = y;
      break;
    }
    case FixedTransform::Kind::kPermutation:  // the snapped entries: exact products
    case FixedTransform::Kind::kGeneral: {
      const C x = f.x * F.R[0] + f.y * F.R[3] + f.z * F.R[6];
      const C y = f.x * F.R[1] + f.y * F.R[4] + f.z * F.R[7];
      f.z = f.x * F.R[2] + f.y * F.R[5] + f.z * F.R[8];
      f.x = x;
      f.y = y;
      break;
    }
  }
}

template <class C>
ARMKIN_INLINE Vec3T<typename C::Scalar> to_vec3(const C& c) {
  return {c[0], c[1], c[2]};
}

// Motion values x_k = q[coord] + motion_offset, with their sines and cosines, for the first kHoisted
// frames: computed before the pass over the chain, C::kTrigLanes at a time.
constexpr int kHoisted = 8;  // a multiple of every kTrigLanes

template <class T>
ARMKIN_INLINE T motion_value(const JointFrame& f, const T* q) {
  return f.coord >= 0 ? q[f.coord] + f.motion_offset : T(0);
}

// sin and cos of x + q pi/2 from those of x (q in 0..3): swaps and negations, exact.
template <class T>
ARMKIN_INLINE void add_quarter_turns(int q, T& s, T& c) {
  const T s0 = s, c0 = c;
  switch (q & 3) {
    case 1: s = c0; c = -s0; break;
    case 2: s = -s0; c = -c0; break;
    case 3: s = -c0; c = s0; break;
    default: break;
  }
}

// libm's sine and cosine in the lanes of x outside the fast sine's range (the rare slow path).
template <int kW, class V>
ARMKIN_INLINE void libm_outside_lanes(int quarter_turns, const V& x, V& s, V& c) {
  for (int l = 0; l < kW; ++l) {
    if (std::fabs(x[l]) <= kSinCosReducedRange) continue;
    double sl = std::sin(x[l]), cl = std::cos(x[l]);
    add_quarter_turns(quarter_turns, sl, cl);
    s[l] = sl;
    c[l] = cl;
  }
}

template <class C, class T>
ARMKIN_INLINE void motions(const Chain& chain, const T* q, int n, T* x, T* s, T* c) {
  const JointFrame* frames = chain.frames().data();
  if constexpr (IsSoa<C>::value) {
    // Across poses: one frame's values for every lane at once, the same per-lane operations as
    // below (sin_cos_lanes gives each lane the scalar result whatever the vector's width).
    using U = typename C::Bits;
    constexpr int kW = C::kLanes;
    bool outside = false;
    U outside_lanes{};  // the relaxed builds': gathered by sin_cos_lanes_minimax, read once
    for (int k = 0; k < n; ++k) {
      // (motion_value's expression, written out: a vector returned by value would change the
      // ABI of a function compiled for the baseline.)
      const T xv = frames[k].coord >= 0 ? q[frames[k].coord] + frames[k].motion_offset : T{};
      U turns;
      for (int l = 0; l < kW; ++l) turns[l] = static_cast<uint64_t>(frames[k].quarter_turns);
      if constexpr (C::kRelaxed) {
        sin_cos_lanes_minimax<T, U>(xv, s[k], c[k], turns, outside_lanes);
      } else {
        sin_cos_lanes<T, U>(xv, s[k], c[k], turns);
        outside |= any_lane_outside<T, U, kW>(xv);
      }
      x[k] = xv;
    }
    if constexpr (C::kRelaxed) outside = any_lane_set<U, kW>(outside_lanes);
    if (outside)
      for (int k = 0; k < n; ++k) libm_outside_lanes<kW>(frames[k].quarter_turns, x[k], s[k], c[k]);
  } else if constexpr (std::is_same_v<T, double>) {
    // Each block of lanes is assembled in registers: storing the values one by one and loading
    // them as a vector would stall on the failed store-to-load forwarding.
    using V = typename C::TrigV;
    using U = typename C::TrigU;
    constexpr int kW = C::kTrigLanes;
    bool outside = false;
    // Unrolled: with one or two blocks, hoisting the polynomial's constants out of a loop
    // (broadcast, spill, reload) would cost more than the loop saves.
#pragma GCC unroll 2
    for (int i = 0; i < n; i += kW) {
      V xv{}, sv, cv;
      U turns;
      std::memcpy(&turns, chain.quarter_turns().data() + i, sizeof(U));
      if (chain.coords_in_order() && i + kW <= n) {  // x = q + motion_offset, a whole vector at once
        V offsets;
        std::memcpy(&xv, q + i, sizeof(V));
        std::memcpy(&offsets, chain.motion_offsets().data() + i, sizeof(V));
        xv = xv + offsets;
      } else {
        for (int l = 0; l < kW; ++l)
          if (i + l < n) xv[l] = motion_value(frames[i + l], q);
      }
      sin_cos_lanes<V, U>(xv, sv, cv, turns);
      std::memcpy(x + i, &xv, sizeof(V));
      std::memcpy(s + i, &sv, sizeof(V));
      std::memcpy(c + i, &cv, sizeof(V));
      outside |= any_lane_outside<V, U, kW>(xv);
    }
    if (outside) {  // libm's values for the rare angles outside the reduced range
      sin_cos_outside(x, n, s, c);
      for (int k = 0; k < n; ++k)
        if (!(std::fabs(x[k]) <= kSinCosReducedRange)) add_quarter_turns(frames[k].quarter_turns, s[k], c[k]);
    }
  } else {
    using std::cos;
    using std::sin;
    for (int k = 0; k < n; ++k) {
      x[k] = motion_value(frames[k], q);
      s[k] = sin(x[k]);
      c[k] = cos(x[k]);
      add_quarter_turns(frames[k].quarter_turns, s[k], c[k]);
    }
  }
}

// What the kernel does with each joint frame after its motion, besides the pass itself: nothing,
// by default.
struct NoFrameHook {
  template <class C>
  ARMKIN_INLINE void operator()(int, const Frame<C>&) {}
};

template <class C, bool kAllFrames, class T = typename C::Scalar, class Hook = NoFrameHook>
ARMKIN_INLINE void fast_kernel(const Chain& chain, const T* q, FkWorkspaceT<T>* ws, Vec3T<T>& p_WE,
                               Mat3T<T>& R_WE, Hook&& hook = Hook{}) {
  using Step = JointFrame::Step;
  if constexpr (kAllFrames) assert(ws->axis_W.size() == chain.joints().size());
  const int n = static_cast<int>(chain.frames().size());
  const JointFrame* frames = chain.frames().data();
  alignas(alignof(T) > 32 ? alignof(T) : 32) T x[kHoisted], s[kHoisted], c[kHoisted];
  motions<C>(chain, q, std::min(n, kHoisted), x, s, c);

  // Frame 0: the world is the identity, so the running frame starts as F_0 itself.
  Frame<C> f;
  {
    const Mat3& R = frames[0].F.R;
    const Vec3& p = frames[0].F.p;
    f.x = C::make(R[0], R[3], R[6]);
    f.y = C::make(R[1], R[4], R[7]);
    f.z = C::make(R[2], R[5], R[8]);
    f.p = C::make(p[0], p[1], p[2]);
  }
  for (int k = 0; k < n; ++k) {
    const JointFrame& jf = frames[k];
    T xk, sk, ck;
    if (k < kHoisted) {
      xk = x[k];
      sk = s[k];
      ck = c[k];
    } else if constexpr (IsSoa<C>::value) {  // as below, lane by lane
      xk = jf.coord >= 0 ? q[jf.coord] + jf.motion_offset : T{};
      for (int l = 0; l < C::kLanes; ++l) {
        double sl = std::sin(xk[l]), cl = std::cos(xk[l]);
        add_quarter_turns(jf.quarter_turns, sl, cl);
        sk[l] = sl;
        ck[l] = cl;
      }
    } else {  // chains of more than kHoisted joints: the rest one by one
      using std::cos;
      using std::sin;
      xk = motion_value(jf, q);
      sk = sin(xk);
      ck = cos(xk);
      add_quarter_turns(jf.quarter_turns, sk, ck);
    }
    // The fixed transform F_k (F_0 is already in f), then the joint's motion. A turn about z
    // leaves the z axis and the origin alone, so the joint's axis and anchor can be read after it.
    const Step step = k > 0 ? jf.step : (jf.step == Step::kSlide || jf.step == Step::kHeld ? jf.step : Step::kTurn);
    switch (step) {
      case Step::kTurn:
        if (k > 0) translate(f, jf.F.p);
        turn_about_z(f, sk, ck);
        break;
      case Step::kTurnAboutX: {
        // Rx(alpha) Rz(x_k) as one matrix: a shorter chain of dependent products than two turns.
        translate(f, jf.F.p);
        const double ca = jf.F.cos_x, sa = jf.F.sin_x;
        const T cs = sk * ca, cc = ck * ca, ss = sk * sa, sc = ck * sa;
        const C x_new = f.x * ck + f.y * cs + f.z * ss;
        const C y_new = f.y * cc + f.z * sc - f.x * sk;
        f.z = f.z * ca - f.y * sa;
        f.x = x_new;
        f.y = y_new;
        break;
      }
      case Step::kTurnQuarterX: {
        // Rx(90), Rx(180) or Rx(-90): columns y and z trade places and signs, exactly.
        translate(f, jf.F.p);
        const C y = f.y, z = f.z;
        if (jf.F.cos_x == 0) {
          f.y = jf.F.sin_x > 0 ? z : -z;
          f.z = jf.F.sin_x > 0 ? -y : y;
        } else {
          f.y = -y;
          f.z = -z;
        }
        turn_about_z(f, sk, ck);
        break;
      }
      case Step::kTurnGeneral:
        apply_fixed(f, jf.F);
        turn_about_z(f, sk, ck);
        break;
      case Step::kSlide:
      case Step::kHeld:
        if (k > 0) apply_fixed(f, jf.F);
        if constexpr (kAllFrames) {
          ws->axis_W[jf.joint] = to_vec3(f.z);
          ws->anchor_W[jf.joint] = to_vec3(f.p);
        }
        if (step == Step::kSlide) f.p = f.p + f.z * xk;
        hook(k, f);
        continue;
    }
    if constexpr (kAllFrames) {
      ws->axis_W[jf.joint] = to_vec3(f.z);    // the frame's z axis is the joint axis
      ws->anchor_W[jf.joint] = to_vec3(f.p);  // and its origin the anchor
    }
    hook(k, f);
  }
  // The end frame in the last joint frame. A signed permutation (the usual tool frame) only
  // chooses which column goes where, at the stores.
  if (chain.tip().kind == FixedTransform::Kind::kPermutation) {
    translate(f, chain.tip().p);
    p_WE = to_vec3(f.p);
    const C cols[3] = {f.x, f.y, f.z};
    for (int j = 0; j < 3; ++j) {
      const C col = chain.tip().sign[j] > 0 ? cols[chain.tip().column[j]] : -cols[chain.tip().column[j]];
      for (int i = 0; i < 3; ++i) R_WE[3 * i + j] = col[i];
    }
    return;
  }
  apply_fixed(f, chain.tip());
  p_WE = to_vec3(f.p);
  R_WE = {f.x[0], f.y[0], f.z[0], f.x[1], f.y[1], f.z[1], f.x[2], f.y[2], f.z[2]};
}

// The double entry points of the fast kernel: baseline x86-64 (SSE2), and an AVX2 build chosen at
// run time when the CPU has it. Both perform the same IEEE operations (no FMA: ISO C++ mode does
// not contract, and AVX2 alone has no FMA), so they give the same bits.
void fast_double(const Chain& chain, const double* q, FkWorkspace* ws, bool all, Vec3& p, Mat3& R) {
  if (all)
    fast_kernel<Col<double>, true>(chain, q, ws, p, R);
  else
    fast_kernel<Col<double>, false>(chain, q, ws, p, R);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define ARMKIN_FK_AVX2 1
__attribute__((target("avx2"))) void fast_double_avx2(const Chain& chain, const double* q, FkWorkspace* ws,
                                                      bool all, Vec3& p, Mat3& R) {
  if (all)
    fast_kernel<Col4, true>(chain, q, ws, p, R);
  else
    fast_kernel<Col4, false>(chain, q, ws, p, R);
}
const bool kHaveAvx2 = __builtin_cpu_supports("avx2");
#else
#define ARMKIN_FK_AVX2 0
constexpr bool kHaveAvx2 = false;
#endif

inline void fast_dispatch(const Chain& chain, const double* q, FkWorkspace* ws, bool all, Vec3& p, Mat3& R) {
#if ARMKIN_FK_AVX2
  if (kHaveAvx2) return fast_double_avx2(chain, q, ws, all, p, R);
#endif
  fast_double(chain, q, ws, all, p, R);
}

template <class T, bool kAllFrames>
inline void fast(const Chain& chain, const T* q, FkWorkspaceT<T>* ws, Vec3T<T>& p, Mat3T<T>& R) {
  if constexpr (std::is_same_v<T, double>)
    fast_dispatch(chain, q, ws, kAllFrames, p, R);
  else
    fast_kernel<Col<T>, kAllFrames>(chain, q, ws, p, R);
}

// The lowest point (world z) of the arm's geoms, lane by lane: after joint frame k, each geom
// placed in that frame adds the height of its centre minus its half-extent along world z.
template <class C>
struct LowestHook {
  using V = typename C::Scalar;
  using U = typename C::Bits;
  const ChainGeom* geom;  // sorted by frame; the world-fixed ones (frame -1) skipped
  const ChainGeom* end;
  V lowest;
  ARMKIN_INLINE void operator()(int k, const Frame<C>& f) {
    constexpr uint64_t kAbs = ~(uint64_t{1} << 63);
    for (; geom != end && geom->frame == k; ++geom) {
      const ChainGeom& g = *geom;
      const V centre = f.p[2] + (f.x[2] * g.p_JG[0] + f.y[2] * g.p_JG[1] + f.z[2] * g.p_JG[2]);
      V a[3];  // world z components of the geom's axes
      V abs_a[3];
      for (int j = 0; j < 3; ++j) {
        a[j] = f.x[2] * g.R_JG[j] + f.y[2] * g.R_JG[3 + j] + f.z[2] * g.R_JG[6 + j];
        abs_a[j] = ARMKIN_BIT_CAST(V, ARMKIN_BIT_CAST(U, a[j]) & kAbs);
      }
      V extent{};
      switch (g.type) {
        case GeomType::kSphere: extent = a[0] * 0.0 + g.size[0]; break;
        case GeomType::kCapsule: extent = abs_a[2] * g.size[1] + g.size[0]; break;
        case GeomType::kBox: extent = abs_a[0] * g.size[0] + abs_a[1] * g.size[1] + abs_a[2] * g.size[2]; break;
        case GeomType::kCylinder:
          for (int l = 0; l < C::kLanes; ++l)
            extent[l] = std::fabs(a[2][l]) * g.size[1] + g.size[0] * std::sqrt(std::max(0.0, 1 - a[2][l] * a[2][l]));
          break;
        case GeomType::kEllipsoid:
          for (int l = 0; l < C::kLanes; ++l)
            extent[l] = std::hypot(a[0][l] * g.size[0], a[1][l] * g.size[1], a[2][l] * g.size[2]);
          break;
        default: extent = a[0] * 0.0 + g.rbound; break;  // a mesh or height field: its bounding sphere
      }
      const V low = centre - extent;
      lowest = low < lowest ? low : lowest;
    }
  }
};

constexpr int kBatchMaxDof = 32;  // q of one group on the stack; longer chains go pose by pose

// The end frames' positions alone, for the relaxed builds (AVX2 + FMA, AVX-512F): the product
// F_0 M_0 ... F_{n-1} M_{n-1} F_tip applied to the end frame's origin from the right, one point
// through each transform (about 13 operations a joint frame), instead of the running frame's
// rotation from the left (about 40). The poses go in blocks of kBlockGroups groups of lanes, each
// step across the whole block before the next, so that the groups' independent chains of
// multiplies overlap and each frame's constants are read once a block. The same transforms as
// fast_kernel, so the same positions to rounding (tests/fk_test.cpp bounds them).
constexpr int kBlockGroups = 4;
// Each group's point must stay in registers through the pass over the frames, so the loops over
// the groups are unrolled whatever the compiler's size limits (a loop left rolled indexes px[g]
// at run time, which puts the points in memory).
#if defined(__clang__)
#define ARMKIN_UNROLL_GROUPS _Pragma("unroll")
#elif defined(__GNUC__)
#define ARMKIN_UNROLL_GROUPS _Pragma("GCC unroll 16")
#else
#define ARMKIN_UNROLL_GROUPS
#endif

// (Written through a reference: a vector returned by value would change the ABI of a function
// compiled for the baseline.)
template <class V, size_t... L>
ARMKIN_INLINE void lanes_of(V& out, const double* const* rows, size_t k, std::index_sequence<L...>) {
  V v{rows[L][k]...};
  // The empty asm keeps v whole in a register: without it GCC vectorises the loop over the
  // coordinates into element stores, and the kernel's vector loads of them then wait for those
  // stores to reach the cache (a vector load cannot be forwarded from several smaller stores).
  // GCC's "x" takes any vector width; Clang's stops at 256 bits, and Clang (the fuzzers' build)
  // does not split the vectors that way.
#if defined(__GNUC__) && !defined(__clang__)
  asm("" : "+x"(v));
#endif
  out = v;
}
// The same for lane L at at[L * step] (the rows of a whole group, one after another).
template <class V, size_t... L>
ARMKIN_INLINE void lanes_of_rows(V& out, const double* at, size_t step, std::index_sequence<L...>) {
  V v{at[L * step]...};
#if defined(__GNUC__) && !defined(__clang__)
  asm("" : "+x"(v));
#endif
  out = v;
}
// Where the batch kernels read the angles and write the end points. AosIo: the poses in rows, the
// batch API's layout (q: count x dof, p: count x 3), transposed into lanes and back. SoaIo: the
// poses in columns (q[c * stride + i], and x, y, z arrays), the workspace's layout, read and
// written a whole vector at a time. The same arithmetic either way: the same bits.
struct AosIo {
  const double* q;
  size_t dof;
  double* p;
  // out[k * out_stride] = coordinate k of poses [first, first + lanes); a partial group repeats
  // its last pose. Each vector is made in a register (a vector loaded after eight scalar stores
  // would wait for them).
  template <int kW, class V>
  ARMKIN_INLINE void load(V* out, size_t out_stride, int first, int lanes) const {
    if (lanes == kW) {  // a whole group (nearly every one): its rows at fixed offsets from the first
      const double* row0 = q + dof * static_cast<size_t>(first);
      for (size_t k = 0; k < dof; ++k) lanes_of_rows(out[k * out_stride], row0 + k, dof, std::make_index_sequence<kW>{});
      return;
    }
    const double* rows[kW];
    for (int l = 0; l < kW; ++l) rows[l] = q + dof * static_cast<size_t>(first + std::min(l, lanes - 1));
    for (size_t k = 0; k < dof; ++k) lanes_of(out[k * out_stride], rows, k, std::make_index_sequence<kW>{});
  }
  // One pose's angles (its row; `buffer` unused) and end point, for chains too long for lanes.
  const double* row(int i, double*) const { return q + dof * static_cast<size_t>(i); }
  void store_one(int i, const Vec3& p_WE) const { std::copy(p_WE.begin(), p_WE.end(), p + 3 * static_cast<size_t>(i)); }
  template <int kW, class V>
  ARMKIN_INLINE void store(int first, int lanes, const V& x, const V& y, const V& z) const {
    for (int l = 0; l < lanes; ++l) {
      double* pl = p + 3 * static_cast<size_t>(first + l);
      pl[0] = x[l];
      pl[1] = y[l];
      pl[2] = z[l];
    }
  }
};

struct SoaIo {
  const double* q;
  size_t dof, stride;
  double *x, *y, *z;
  template <int kW, class V>
  ARMKIN_INLINE void load(V* out, size_t out_stride, int first, int lanes) const {
    if (lanes == kW) {  // a whole group: one vector load a coordinate (a memcpy went by 16-byte halves)
      using Unaligned __attribute__((aligned(8))) = V;
      for (size_t k = 0; k < dof; ++k) out[k * out_stride] = *reinterpret_cast<const Unaligned*>(q + k * stride + first);
      return;
    }
    for (size_t k = 0; k < dof; ++k) {
      const double* row = q + k * stride + first;
      V& v = out[k * out_stride];
      for (int l = 0; l < kW; ++l) v[l] = row[std::min(l, lanes - 1)];
    }
  }
  const double* row(int i, double* buffer) const {
    for (size_t k = 0; k < dof; ++k) buffer[k] = q[k * stride + i];
    return buffer;
  }
  void store_one(int i, const Vec3& p_WE) const {
    x[i] = p_WE[0];
    y[i] = p_WE[1];
    z[i] = p_WE[2];
  }
  template <int kW, class V>
  ARMKIN_INLINE void store(int first, int lanes, const V& vx, const V& vy, const V& vz) const {
    if (lanes == kW) {
      std::memcpy(x + first, &vx, sizeof(V));
      std::memcpy(y + first, &vy, sizeof(V));
      std::memcpy(z + first, &vz, sizeof(V));
      return;
    }
    for (int l = 0; l < lanes; ++l) {
      x[first + l] = vx[l];
      y[first + l] = vy[l];
      z[first + l] = vz[l];
    }
  }
};

// Longer chains take batch_kernel's path: the two orders' roundings drift apart with the chain's
// length (1.3e-15 m on a 10-frame trap chain, beyond the 1e-15 bound).
constexpr int kBlockFrames = 8;

template <class C, class Io>
ARMKIN_INLINE void batch_end_positions(const Chain& chain, const Io& io, int count) {
  using V = typename C::Scalar;
  using U = typename C::Bits;
  using Step = JointFrame::Step;
  constexpr int kW = C::kLanes;
  constexpr int kG = kBlockGroups;
  const int n = static_cast<int>(chain.frames().size());
  const JointFrame* frames = chain.frames().data();
  const Vec3& tip = chain.tip().p;
  const C start = C::make(tip[0], tip[1], tip[2]);
  V qv[kBatchMaxDof][kG];
  V x[kBlockFrames][kG], s[kBlockFrames][kG], c[kBlockFrames][kG];
  V px[kG], py[kG], pz[kG];
  for (int i = 0; i < count; i += kW * kG) {
    const int poses = std::min(kW * kG, count - i);
    // Every block runs all kG groups (loops of a fixed count, unrolled, with no exits): in the
    // last block a partial group repeats its last pose, and a group past the end the block's.
    for (int g = 0; g < kG; ++g) {
      const int lanes = poses - g * kW;
      if (lanes > 0)
        io.template load<kW>(&qv[0][g], kG, i + g * kW, std::min(kW, lanes));
      else
        io.template load<kW>(&qv[0][g], kG, i + poses - 1, 1);
    }
    // The motions, frame by frame across the block, as motions() computes them. Whether any angle
    // is outside the fast sine's range (or not finite) is gathered lane by lane, and read once.
    U outside_lanes{};
    for (int k = 0; k < n; ++k) {
      const JointFrame& jf = frames[k];
      U turns;
      for (int l = 0; l < kW; ++l) turns[l] = static_cast<uint64_t>(jf.quarter_turns);
      for (int g = 0; g < kG; ++g) {
        const V xv = jf.coord >= 0 ? qv[jf.coord][g] + jf.motion_offset : V{};
        sin_cos_lanes_minimax<V, U>(xv, s[k][g], c[k][g], turns, outside_lanes);
        x[k][g] = xv;
      }
    }
    if (any_lane_set<U, kW>(outside_lanes)) {  // libm's values for the rare angles outside the reduced range
      for (int k = 0; k < n; ++k)
        for (int g = 0; g < kG; ++g) libm_outside_lanes<kW>(frames[k].quarter_turns, x[k][g], s[k][g], c[k][g]);
    }
    ARMKIN_UNROLL_GROUPS
    for (int g = 0; g < kG; ++g) {
      px[g] = start[0];
      py[g] = start[1];
      pz[g] = start[2];
    }
    for (int k = n - 1; k >= 0; --k) {
      const JointFrame& jf = frames[k];
      switch (jf.step) {
        case Step::kSlide:
          ARMKIN_UNROLL_GROUPS
          for (int g = 0; g < kG; ++g) pz[g] = pz[g] + x[k][g];
          break;
        case Step::kHeld:
          break;
        default:  // a turn about z
          ARMKIN_UNROLL_GROUPS
          for (int g = 0; g < kG; ++g) {
            const V x_new = px[g] * c[k][g] - py[g] * s[k][g];
            py[g] = px[g] * s[k][g] + py[g] * c[k][g];
            px[g] = x_new;
          }
          break;
      }
      const FixedTransform& F = jf.F;
      const Vec3& p = F.p;
      switch (F.kind) {
        case FixedTransform::Kind::kIdentity:
          ARMKIN_UNROLL_GROUPS
          for (int g = 0; g < kG; ++g) {
            px[g] = p[0] + px[g];
            py[g] = p[1] + py[g];
            pz[g] = p[2] + pz[g];
          }
          break;
        case FixedTransform::Kind::kAboutX:  // Rx(alpha) = [1 0 0; 0 c -s; 0 s c]
          ARMKIN_UNROLL_GROUPS
          for (int g = 0; g < kG; ++g) {
            const V y_new = p[1] + py[g] * F.cos_x - pz[g] * F.sin_x;
            pz[g] = p[2] + py[g] * F.sin_x + pz[g] * F.cos_x;
            py[g] = y_new;
            px[g] = p[0] + px[g];
          }
          break;
        case FixedTransform::Kind::kPermutation: {  // R e_j = sign[j] e_column[j]: exact
          // Output i is sign * input from[i], picked by value: an array indexed at run time would
          // keep every group's point in memory, not in registers, through the whole pass.
          int from[3];
          double sign[3];
          for (int j = 0; j < 3; ++j) {
            from[F.column[j]] = j;
            sign[F.column[j]] = F.sign[j];
          }
          ARMKIN_UNROLL_GROUPS
          for (int g = 0; g < kG; ++g) {
            const V in_x = px[g], in_y = py[g], in_z = pz[g];
            px[g] = p[0] + sign[0] * (from[0] == 0 ? in_x : from[0] == 1 ? in_y : in_z);
            py[g] = p[1] + sign[1] * (from[1] == 0 ? in_x : from[1] == 1 ? in_y : in_z);
            pz[g] = p[2] + sign[2] * (from[2] == 0 ? in_x : from[2] == 1 ? in_y : in_z);
          }
          break;
        }
        case FixedTransform::Kind::kGeneral: {
          const Mat3& R = F.R;  // row-major
          ARMKIN_UNROLL_GROUPS
          for (int g = 0; g < kG; ++g) {
            const V x_new = p[0] + px[g] * R[0] + py[g] * R[1] + pz[g] * R[2];
            const V y_new = p[1] + px[g] * R[3] + py[g] * R[4] + pz[g] * R[5];
            pz[g] = p[2] + px[g] * R[6] + py[g] * R[7] + pz[g] * R[8];
            px[g] = x_new;
            py[g] = y_new;
          }
          break;
        }
      }
    }
    ARMKIN_UNROLL_GROUPS
    for (int g = 0; g < kG; ++g) {
      // A turn leaves z alone, so a NaN or infinite angle would not reach every coordinate as it
      // does in the running frame: 0 * x is NaN exactly in those lanes, and is added to each.
      V poison = x[0][g] * 0.0;
      for (int k = 1; k < n; ++k) poison = poison + x[k][g] * 0.0;
      if (poses > g * kW)
        io.template store<kW>(i + g * kW, std::min(kW, poses - g * kW), px[g] + poison, py[g] + poison, pz[g] + poison);
    }
  }
}

// The batch kernel: poses in groups of C::kLanes, transposed into one vector per coordinate
// (structure of arrays), run through fast_kernel across poses, and transposed back. A last
// partial group repeats its last pose in the spare lanes, whose results are dropped.

template <class C, bool kRotations, bool kLowest, class Io>
ARMKIN_INLINE void batch_kernel(const Chain& chain, const Io& io, int count, double* R_WE, double* lowest_z) {
  using V = typename C::Scalar;
  constexpr int kW = C::kLanes;
  for (int i = 0; i < count; i += kW) {
    const int lanes = std::min(kW, count - i);
    V qv[kBatchMaxDof];
    io.template load<kW>(qv, 1, i, lanes);
    Vec3T<V> p;
    Mat3T<V> R;
    if constexpr (kLowest) {
      const ChainGeom* g = chain.geoms().data();
      const ChainGeom* g_end = g + chain.geoms().size();
      while (g != g_end && g->frame < 0) ++g;
      LowestHook<C> hook{g, g_end, {}};
      for (int l = 0; l < kW; ++l) hook.lowest[l] = std::numeric_limits<double>::infinity();
      fast_kernel<C, false>(chain, qv, static_cast<FkWorkspaceT<V>*>(nullptr), p, R, hook);
      for (int l = 0; l < lanes; ++l) lowest_z[i + l] = hook.lowest[l];
    } else {
      fast_kernel<C, false>(chain, qv, static_cast<FkWorkspaceT<V>*>(nullptr), p, R);
    }
    io.template store<kW>(i, lanes, p[0], p[1], p[2]);
    if constexpr (kRotations) {
      for (int l = 0; l < lanes; ++l) {
        double* Rl = R_WE + 9 * static_cast<size_t>(i + l);
        for (int r = 0; r < 9; ++r) Rl[r] = R[r][l];
      }
    }
  }
}

// The outputs asked for, chosen once per call; inlined into each build below, so that it is
// compiled for that build's instruction set.
template <class C, class Io>
ARMKIN_INLINE void batch_outputs(const Chain& chain, const Io& io, int count, double* R, double* low) {
  if (low && R)
    batch_kernel<C, true, true>(chain, io, count, R, low);
  else if (low)
    batch_kernel<C, false, true>(chain, io, count, R, low);
  else if (R)
    batch_kernel<C, true, false>(chain, io, count, R, low);
  else if constexpr (C::kRelaxed) {
    if (chain.frames().size() <= static_cast<size_t>(kBlockFrames))
      batch_end_positions<C>(chain, io, count);
    else
      batch_kernel<C, false, false>(chain, io, count, R, low);
  } else {
    batch_kernel<C, false, false>(chain, io, count, R, low);
  }
}

template <class Io>
void batch_baseline(const Chain& chain, const Io& io, int count, double* R, double* low) {
  batch_outputs<ColSoa<Lanes2, Lanes2U>>(chain, io, count, R, low);
}

#if ARMKIN_FK_AVX2
// The AVX2 and AVX-512F batch builds give up the single-pose kernel's bits for speed: the
// library is compiled with -ffp-contract=off (the single-pose builds must agree bit for bit), and
// these two functions alone turn contraction back on, so that multiplies and adds fuse (FMA), and
// use the minimax sine (ColSoa's kRelaxed). GCC's optimize attribute reaches the always_inline
// kernel inlined into them; Clang's pragma reaches only the body's own lines, so a Clang build
// (the fuzzers) fuses little, which the bounds allow as well.
#if defined(__clang__)
#define ARMKIN_FUSED_TARGET(isa) __attribute__((target(isa)))
#define ARMKIN_FUSED_BODY _Pragma("clang fp contract(fast)")
#else
#define ARMKIN_FUSED_TARGET(isa) __attribute__((target(isa), optimize("fp-contract=fast")))
#define ARMKIN_FUSED_BODY
#endif
template <class Io>
ARMKIN_FUSED_TARGET("avx2,fma") void batch_avx2(const Chain& chain, const Io& io, int count, double* R, double* low) {
  ARMKIN_FUSED_BODY
  batch_outputs<ColSoa<Lanes4, Lanes4U, true>>(chain, io, count, R, low);
}

// Eight poses per register where the CPU has AVX-512F (which includes FMA).
using Lanes8 = double __attribute__((vector_size(64)));
using Lanes8U = uint64_t __attribute__((vector_size(64)));
template <class Io>
ARMKIN_FUSED_TARGET("avx512f") void batch_avx512(const Chain& chain, const Io& io, int count, double* R, double* low) {
  ARMKIN_FUSED_BODY
  batch_outputs<ColSoa<Lanes8, Lanes8U, true>>(chain, io, count, R, low);
}
const bool kHaveAvx512 = __builtin_cpu_supports("avx512f");
const bool kHaveAvx2Fma = kHaveAvx2 && __builtin_cpu_supports("fma");
#else
constexpr bool kHaveAvx2Fma = false;
constexpr bool kHaveAvx512 = false;
#endif

template <class Io>
void batch_dispatch(const Chain& chain, const Io& io, int count, double* R_WE, double* lowest_z,
                    detail::FkSimd simd) {
  const bool avx2 = simd != detail::FkSimd::kBaseline;
  if (chain.dof() > kBatchMaxDof) {
    if (lowest_z)
      throw InputError("the geoms' lowest points need a chain of at most " + std::to_string(kBatchMaxDof) +
                       " coordinates, not " + std::to_string(chain.dof()));
    // Pose by pose through the single-pose kernel, each pose's angles gathered into one row
    // (allocated once a call, on this rare path only).
    std::vector<double> row(chain.dof());
    Vec3 p;
    Mat3 R;
    for (int i = 0; i < count; ++i) {
      const size_t at = static_cast<size_t>(i);
      const double* q = io.row(i, row.data());
      if (avx2)
        fast_dispatch(chain, q, nullptr, false, p, R);
      else
        fast_double(chain, q, nullptr, false, p, R);
      io.store_one(i, p);
      if (R_WE) std::copy(R.begin(), R.end(), R_WE + 9 * at);
    }
    return;
  }
#if ARMKIN_FK_AVX2
  if (simd == detail::FkSimd::kAvx512) return batch_avx512(chain, io, count, R_WE, lowest_z);
  if (simd == detail::FkSimd::kAvx2 && kHaveAvx2Fma) return batch_avx2(chain, io, count, R_WE, lowest_z);
#endif
  batch_baseline(chain, io, count, R_WE, lowest_z);
}

}  // namespace

void forward_kinematics_end_many(const Chain& chain, const double* q, int count, double* p_WE, double* R_WE,
                                 double* lowest_z) {
  batch_dispatch(chain, AosIo{q, static_cast<size_t>(chain.dof()), p_WE}, count, R_WE, lowest_z, detail::fk_many_simd());
}

void forward_kinematics_end_columns(const Chain& chain, const double* q, size_t stride, int count, double* x_WE,
                                    double* y_WE, double* z_WE, double* R_WE, double* lowest_z) {
  batch_dispatch(chain, SoaIo{q, static_cast<size_t>(chain.dof()), stride, x_WE, y_WE, z_WE}, count, R_WE, lowest_z,
                 detail::fk_many_simd());
}

namespace detail {
#if ARMKIN_FK_AVX2
// The same lanes' values four at a time (sin_cos_lanes gives each lane the scalar result).
__attribute__((target("avx2"))) void joint_motions_avx2(const Chain& chain, const double* q, double* x, double* s,
                                                        double* c) {
  motions<Col4>(chain, q, static_cast<int>(chain.frames().size()), x, s, c);
}
#endif
void joint_motions(const Chain& chain, const double* q, double* x, double* s, double* c) {
#if ARMKIN_FK_AVX2
  if (kHaveAvx2) return joint_motions_avx2(chain, q, x, s, c);
#endif
  motions<Col<double>>(chain, q, static_cast<int>(chain.frames().size()), x, s, c);
}
void forward_kinematics_end_many_simd(const Chain& chain, const double* q, int count, double* p_WE,
                                      double* R_WE, FkSimd simd, double* lowest_z) {
  if (!fk_simd_available(simd)) throw InputError(std::string("this CPU has no ") + to_string(simd));
  batch_dispatch(chain, AosIo{q, static_cast<size_t>(chain.dof()), p_WE}, count, R_WE, lowest_z, simd);
}
void forward_kinematics_end_columns_simd(const Chain& chain, const double* q, size_t stride, int count,
                                         double* x_WE, double* y_WE, double* z_WE, double* R_WE, FkSimd simd,
                                         double* lowest_z) {
  if (!fk_simd_available(simd)) throw InputError(std::string("this CPU has no ") + to_string(simd));
  batch_dispatch(chain, SoaIo{q, static_cast<size_t>(chain.dof()), stride, x_WE, y_WE, z_WE}, count, R_WE, lowest_z, simd);
}
FkSimd fk_many_simd() { return kHaveAvx512 ? FkSimd::kAvx512 : kHaveAvx2Fma ? FkSimd::kAvx2 : FkSimd::kBaseline; }
constexpr EnumName<FkSimd> kFkSimdNames[] = {
    {FkSimd::kBaseline, "baseline"}, {FkSimd::kAvx2, "avx2"}, {FkSimd::kAvx512, "avx512"}};
const char* to_string(FkSimd simd) { return name_of(kFkSimdNames, simd); }

bool fk_simd_available(FkSimd simd) {
  return simd == FkSimd::kBaseline || (simd == FkSimd::kAvx2 && kHaveAvx2) || (simd == FkSimd::kAvx512 && kHaveAvx512);
}
std::vector<FkSimd> fk_many_simd_builds() {
  std::vector<FkSimd> builds{FkSimd::kBaseline};
  if (kHaveAvx2Fma) builds.push_back(FkSimd::kAvx2);
  if (kHaveAvx512) builds.push_back(FkSimd::kAvx512);
  return builds;
}
void forward_kinematics_simd(const Chain& chain, const double* q, FkWorkspace& ws, FkSimd simd) {
  if (simd == FkSimd::kAvx512) throw InputError("the single-pose kernel has no avx512 build; builds: baseline, avx2");
  if (!fk_simd_available(simd)) throw InputError("this CPU has no AVX2");
  if (!ws.fits(chain)) throw InputError("the FK workspace was made for another chain");
#if ARMKIN_FK_AVX2
  if (simd == FkSimd::kAvx2) return fast_double_avx2(chain, q, &ws, true, ws.p_WE, ws.R_WE);
#endif
  fast_double(chain, q, &ws, true, ws.p_WE, ws.R_WE);
}
}  // namespace detail

namespace {
constexpr EnumName<FkKernel> kFkKernelNames[] = {{FkKernel::kFast, "fast"}, {FkKernel::kMujoco, "mujoco"}};
}  // namespace

const char* to_string(FkKernel k) { return name_of(kFkKernelNames, k); }
FkKernel parse_fk_kernel(const std::string& name) { return parse_name(kFkKernelNames, name, "FK kernel", "kernels"); }

namespace {
template <class T>
[[gnu::cold, gnu::noinline]] FkStatus wrong_workspace(FkWorkspaceT<T>& ws) {
  fill_end_nan(ws);
  return FkStatus::kWrongWorkspace;
}

// The fast kernel after the MuJoCo-order one: the body frames it wrote are no longer current.
template <class T>
[[gnu::cold, gnu::noinline]] void clear_body_frames(FkWorkspaceT<T>& ws) {
  std::fill(ws.p_WB.begin(), ws.p_WB.end(), nan_array<T, 3>());
  std::fill(ws.q_WB.begin(), ws.q_WB.end(), nan_array<T, 4>());
  std::fill(ws.R_WB.begin(), ws.R_WB.end(), nan_array<T, 9>());
  ws.body_frames_written = false;
}

// The MuJoCo-order kernel reads and writes every array: the whole size check.
template <class T, bool kAllFrames>
[[gnu::noinline]] FkStatus mujoco_entry(const Chain& chain, const T* q, FkWorkspaceT<T>& ws) {
  if (!ws.fits(chain)) return wrong_workspace(ws);
  FkWorkspaceT<T>* frames = kAllFrames ? &ws : nullptr;
  switch (chain.mujoco_arithmetic()) {
    case MujocoArithmetic::kV2: mujoco_kernel<T, kAllFrames, MujocoArithmetic::kV2>(chain, q, frames, ws.p_WE, ws.R_WE); break;
    case MujocoArithmetic::kV3: mujoco_kernel<T, kAllFrames, MujocoArithmetic::kV3>(chain, q, frames, ws.p_WE, ws.R_WE); break;
    case MujocoArithmetic::kV4: mujoco_kernel<T, kAllFrames, MujocoArithmetic::kV4>(chain, q, frames, ws.p_WE, ws.R_WE); break;
  }
  if constexpr (kAllFrames) ws.body_frames_written = true;
  return FkStatus::kOk;
}
}  // namespace

// The per-call checks are what each call needs, so that they cost next to nothing beside the
// kernel (the FK and Jacobian benchmark ratios include them): the shape of the chain the
// workspace was made for always; the arrays a kernel writes, when it writes them. The rare paths
// are out of line.
template <class T>
FkStatus forward_kinematics(const Chain& chain, const T* q, FkWorkspaceT<T>& ws, FkKernel kernel) {
  const size_t nj = chain.joints().size();
  if (!ws.made_for(chain) || ws.axis_W.size() != nj || ws.anchor_W.size() != nj) [[unlikely]]
    return wrong_workspace(ws);
  if (kernel != FkKernel::kFast) [[unlikely]]
    return mujoco_entry<T, true>(chain, q, ws);
  if (ws.body_frames_written) [[unlikely]]
    clear_body_frames(ws);
  fast<T, true>(chain, q, &ws, ws.p_WE, ws.R_WE);
  return FkStatus::kOk;
}

template <class T>
FkStatus forward_kinematics_end(const Chain& chain, const T* q, FkWorkspaceT<T>& ws, FkKernel kernel) {
  if (!ws.made_for(chain)) [[unlikely]]  // the fast kernel writes only p_WE and R_WE
    return wrong_workspace(ws);
  if (kernel != FkKernel::kFast) [[unlikely]]
    return mujoco_entry<T, false>(chain, q, ws);
  fast<T, false>(chain, q, nullptr, ws.p_WE, ws.R_WE);
  return FkStatus::kOk;
}

template struct FkWorkspaceT<double>;
template struct FkWorkspaceT<std::complex<double>>;
template FkStatus forward_kinematics<double>(const Chain&, const double*, FkWorkspace&, FkKernel);
template FkStatus forward_kinematics<std::complex<double>>(const Chain&, const std::complex<double>*,
                                                       FkWorkspaceC&, FkKernel);
template FkStatus forward_kinematics_end<double>(const Chain&, const double*, FkWorkspace&, FkKernel);
template FkStatus forward_kinematics_end<std::complex<double>>(const Chain&,
                                                           const std::complex<double>*,
                                                           FkWorkspaceC&, FkKernel);

}  // namespace armkin
