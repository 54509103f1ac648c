#include "armkin/fk.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace armkin {

template <class T>
FkWorkspaceT<T>::FkWorkspaceT(const Chain& chain)
    : p_WB(chain.bodies.size()),
      q_WB(chain.bodies.size()),
      R_WB(chain.bodies.size()),
      axis_W(chain.joints.size()),
      anchor_W(chain.joints.size()) {}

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

// --- Two poses at once -------------------------------------------------------------------------
// Pack2 holds the same quantity for two poses (lanes). Its + - * / and sqrt are the IEEE lane-wise
// operations (SSE2 mulpd, sqrtpd, ...), each rounding exactly as the scalar one does, and sin /
// cos call libm per lane; so as long as both lanes take the same branch, each lane performs the
// scalar kernel's operations exactly. The branches (zero angle, null quaternion, tiny norm) are
// tested on both lanes: when the lanes disagree, the step is redone lane by lane with the scalar
// function, so every lane's result is the scalar result, bit for bit.
using V2 = double __attribute__((vector_size(16)));

struct Pack2 {
  V2 v;
  Pack2() = default;
  Pack2(double x) : v{x, x} {}  // NOLINT: a constant broadcast, as T(0) or T(2) in the kernel
  explicit Pack2(V2 x) : v(x) {}
  Pack2(double a, double b) : v{a, b} {}
  double operator[](int i) const { return v[i]; }
  Pack2& operator+=(const Pack2& o) {
    v += o.v;
    return *this;
  }
  Pack2& operator*=(const Pack2& o) {
    v *= o.v;
    return *this;
  }
};
inline Pack2 operator+(const Pack2& a, const Pack2& b) { return Pack2(a.v + b.v); }
inline Pack2 operator-(const Pack2& a, const Pack2& b) { return Pack2(a.v - b.v); }
inline Pack2 operator*(const Pack2& a, const Pack2& b) { return Pack2(a.v * b.v); }
inline Pack2 operator/(const Pack2& a, const Pack2& b) { return Pack2(a.v / b.v); }
inline Pack2 operator+(const Pack2& a, double b) { return a + Pack2(b); }
inline Pack2 operator-(const Pack2& a, double b) { return a - Pack2(b); }
inline Pack2 operator*(const Pack2& a, double b) { return a * Pack2(b); }
inline Pack2 operator*(double a, const Pack2& b) { return Pack2(a) * b; }
inline Pack2 sqrt(const Pack2& x) {
#ifdef __SSE2__
  return Pack2(V2(_mm_sqrt_pd(__m128d(x.v))));
#else
  return Pack2(std::sqrt(x[0]), std::sqrt(x[1]));
#endif
}
inline Pack2 sin(const Pack2& x) { return Pack2(std::sin(x[0]), std::sin(x[1])); }
inline Pack2 cos(const Pack2& x) { return Pack2(std::cos(x[0]), std::cos(x[1])); }
// Whole-value test, true only when both lanes pass (the general templates' shortcuts).
inline bool is_exactly(const Pack2& x, double v) { return x[0] == v && x[1] == v; }

template <size_t N>
std::array<double, N> lane(const std::array<Pack2, N>& x, int i) {
  std::array<double, N> r;
  for (size_t k = 0; k < N; ++k) r[k] = x[k][i];
  return r;
}
template <size_t N>
std::array<Pack2, N> join(const std::array<double, N>& a, const std::array<double, N>& b) {
  std::array<Pack2, N> r;
  for (size_t k = 0; k < N; ++k) r[k] = Pack2(a[k], b[k]);
  return r;
}
inline bool null_lane(const QuatT<Pack2>& q, int i) { return is_null_quat(lane(q, i)); }

// The overloads the kernel picks for Pack2 (more specialised than the general templates, which
// the using-declarations keep visible beside them).
using armkin::axis_angle_quat;
using armkin::quat_normalize;
using armkin::quat_rotate;
using armkin::quat_to_matrix;
template <class V>
inline Vec3T<Pack2> quat_rotate(const QuatT<Pack2>& q, const Vec3T<V>& v) {
  if (null_lane(q, 0) != null_lane(q, 1))
    return join(armkin::quat_rotate(lane(q, 0), v), armkin::quat_rotate(lane(q, 1), v));
  return armkin::quat_rotate<Pack2, V>(q, v);
}
inline Mat3T<Pack2> quat_to_matrix(const QuatT<Pack2>& q) {
  if (null_lane(q, 0) != null_lane(q, 1))
    return join(armkin::quat_to_matrix(lane(q, 0)), armkin::quat_to_matrix(lane(q, 1)));
  return armkin::quat_to_matrix<Pack2>(q);
}
inline QuatT<Pack2> axis_angle_quat(const Vec3& axis, const Pack2& angle) {
  if ((angle[0] == 0.0) != (angle[1] == 0.0))
    return join(armkin::axis_angle_quat(axis, angle[0]), armkin::axis_angle_quat(axis, angle[1]));
  return armkin::axis_angle_quat<Pack2>(axis, angle);
}
inline QuatT<Pack2> axis_angle_quat_given(const Vec3& axis, const Pack2& angle, const Pack2& s,
                                          const Pack2& c) {
  if ((angle[0] == 0.0) != (angle[1] == 0.0))
    return join(axis_angle_quat_given(axis, angle[0], s[0], c[0]),
                axis_angle_quat_given(axis, angle[1], s[1], c[1]));
  return axis_angle_quat_given<Pack2>(axis, angle, s, c);
}
// quat_normalize's "tiny norm" branch, lane by lane when the lanes disagree.
inline void quat_normalize(QuatT<Pack2>& q) {
  constexpr double kMinVal = 1e-15;  // as in spatial.hpp's quat_normalize
  const Pack2 n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const Pack2 norm = sqrt(n2);
  if ((norm[0] < kMinVal) || (norm[1] < kMinVal)) {
    Quat a = lane(q, 0), b = lane(q, 1);
    armkin::quat_normalize(a);
    armkin::quat_normalize(b);
    q = join(a, b);
    return;
  }
  // Both lanes take the scalar's main branch: multiply by 1 / norm.
  const Pack2 inv = Pack2(1.0) / norm;
  q[0] *= inv;
  q[1] *= inv;
  q[2] *= inv;
  q[3] *= inv;
}

// The one FK kernel. kAllFrames stores every body frame, joint axis and anchor in ws (what the
// Jacobian needs); without it only the end frame is written and the running frame stays in
// registers. Both perform the same operations in the same order, so their end frames are
// bit-identical.
template <class T, bool kAllFrames>
inline void fk_kernel(const Chain& chain, const T* q, FkWorkspaceT<T>* ws, Vec3T<T>& p_WE,
                      Mat3T<T>& R_WE) {
  if constexpr (kAllFrames)
    assert(ws->p_WB.size() == chain.bodies.size() && ws->axis_W.size() == chain.joints.size());
  const int nbody = static_cast<int>(chain.bodies.size());
  const ChainBody* bodies = chain.bodies.data();
  const ChainJoint* joints = chain.joints.data();
  // The parent's frame, carried from one body to the next.
  Vec3T<T> p_WP{};
  QuatT<T> q_WP{};
  Mat3T<T> R_WP{};
  // The sines and cosines depend on q alone: computing them first takes the libm calls off the
  // dependent chain of products that links each body to its parent.
  const int nhoist = std::min(static_cast<int>(chain.joints.size()), kHoistedJoints);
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
      quat = quat_multiply(q_WP, body.quat);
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
        quat = quat_multiply(quat, j < nhoist ? axis_angle_quat_given(jnt.axis, angle, half_sin[j], half_cos[j])
                                              : axis_angle_quat(jnt.axis, angle));
        // The rotation is about the anchor, not the body origin: move the origin back.
        p = sub(anchor_W, quat_rotate(quat, jnt.pos));
      }
    }
    quat_normalize(quat);  // once per body, as mj_kinematics does
    q_WP = quat;
    p_WP = p;
    R_WP = quat_to_matrix(quat);
    if constexpr (kAllFrames) {
      ws->q_WB[b] = q_WP;
      ws->p_WB[b] = p_WP;
      ws->R_WB[b] = R_WP;
    }
  }
  // The end frame is placed from its body's frame (mj_local2Global).
  if (chain.end.kind == EndKind::kSite) {
    p_WE = add(rotate(R_WP, chain.end.pos), p_WP);
    R_WE = quat_to_matrix(quat_multiply(q_WP, chain.end.quat));
  } else {
    p_WE = p_WP;
    R_WE = R_WP;
  }
}

}  // namespace

template <class T>
void forward_kinematics(const Chain& chain, const T* q, FkWorkspaceT<T>& ws) {
  fk_kernel<T, true>(chain, q, &ws, ws.p_WE, ws.R_WE);
}

template <class T>
void forward_kinematics_end(const Chain& chain, const T* q, FkWorkspaceT<T>& ws) {
  fk_kernel<T, false>(chain, q, nullptr, ws.p_WE, ws.R_WE);
}

void forward_kinematics_end_x2(const Chain& chain, const double* q_a, const double* q_b,
                               FkWorkspace& ws, double* p_WE, double* R_WE) {
  constexpr int kMaxDof = 32;
  const int n = chain.dof();
  if (n > kMaxDof) {  // no stack room for the lanes: two scalar passes
    for (int i = 0; i < 2; ++i) {
      forward_kinematics_end(chain, i ? q_b : q_a, ws);
      std::copy(ws.p_WE.begin(), ws.p_WE.end(), p_WE + 3 * i);
      if (R_WE) std::copy(ws.R_WE.begin(), ws.R_WE.end(), R_WE + 9 * i);
    }
    return;
  }
  Pack2 q[kMaxDof];
  for (int c = 0; c < n; ++c) q[c] = Pack2(q_a[c], q_b[c]);
  Vec3T<Pack2> p;
  Mat3T<Pack2> R;
  fk_kernel<Pack2, false>(chain, q, nullptr, p, R);
  for (int k = 0; k < 3; ++k) {
    p_WE[k] = p[k][0];
    p_WE[3 + k] = p[k][1];
  }
  if (R_WE) {
    for (int k = 0; k < 9; ++k) {
      R_WE[k] = R[k][0];
      R_WE[9 + k] = R[k][1];
    }
  }
}

template struct FkWorkspaceT<double>;
template struct FkWorkspaceT<std::complex<double>>;
template void forward_kinematics<double>(const Chain&, const double*, FkWorkspace&);
template void forward_kinematics<std::complex<double>>(const Chain&, const std::complex<double>*,
                                                       FkWorkspaceC&);
template void forward_kinematics_end<double>(const Chain&, const double*, FkWorkspace&);
template void forward_kinematics_end<std::complex<double>>(const Chain&,
                                                           const std::complex<double>*,
                                                           FkWorkspaceC&);

}  // namespace armkin
