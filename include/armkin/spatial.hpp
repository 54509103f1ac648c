// armkin's own spatial arithmetic: vectors, quaternions (w, x, y, z), row-major 3x3 matrices.
//
// Every function is templated on the scalar so that the same code runs on double and on
// std::complex<double> (complex-step derivatives). The double versions reproduce MuJoCo's
// engine_util_spatial / engine_util_blas step for step, because bit-level agreement with
// mj_kinematics is the goal; the special cases (zero vector, null quaternion, zero angle) are
// kept for the same reason.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

namespace armkin {

template <class T> using Vec3T = std::array<T, 3>;
template <class T> using QuatT = std::array<T, 4>;  // (w, x, y, z), as in MuJoCo
template <class T> using Mat3T = std::array<T, 9>;  // row-major, as MuJoCo's xmat

using Vec3 = Vec3T<double>;
using Quat = QuatT<double>;
using Mat3 = Mat3T<double>;

// Real part of a scalar: branch decisions use it, so that a complex perturbation never changes
// which branch the double computation takes.
inline double real_part(double x) { return x; }
inline double real_part(const std::complex<double>& x) { return x.real(); }

// Exact comparison of the whole value: a complex angle (0 + i h) is not zero, so complex-step
// derivatives survive the "zero angle" shortcut.
inline bool is_exactly(double x, double v) { return x == v; }
inline bool is_exactly(const std::complex<double>& x, double v) {
  return x.real() == v && x.imag() == 0.0;
}

template <class T, class U>
inline Vec3T<T> to_scalar(const Vec3T<U>& v) {
  return {T(v[0]), T(v[1]), T(v[2])};
}
template <class T, class U>
inline QuatT<T> to_scalar(const QuatT<U>& q) {
  return {T(q[0]), T(q[1]), T(q[2]), T(q[3])};
}

inline constexpr Quat kIdentityQuat{1.0, 0.0, 0.0, 0.0};

template <class T>
inline bool is_null_quat(const QuatT<T>& q) {
  return is_exactly(q[0], 1.0) && is_exactly(q[1], 0.0) && is_exactly(q[2], 0.0) &&
         is_exactly(q[3], 0.0);
}

// res = mat * vec (mju_rotVecMat).
template <class T, class V>
inline Vec3T<T> rotate(const Mat3T<T>& m, const Vec3T<V>& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2],  //
          m[3] * v[0] + m[4] * v[1] + m[5] * v[2],  //
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

// res = mat' * vec (mju_rotVecMatT).
template <class T, class V>
inline Vec3T<T> rotate_transposed(const Mat3T<T>& m, const Vec3T<V>& v) {
  return {m[0] * v[0] + m[3] * v[1] + m[6] * v[2],  //
          m[1] * v[0] + m[4] * v[1] + m[7] * v[2],  //
          m[2] * v[0] + m[5] * v[1] + m[8] * v[2]};
}

// The arithmetic of MuJoCo's quaternion helpers (mju_mulQuat, mju_quat2Mat, mju_normalize4), which
// changed between versions. The bridge decides which one the linked MuJoCo has
// (src/mujoco/version.cpp) and records it in the chain; the MuJoCo-order kernel follows it, and the
// core never asks MuJoCo.
enum class MujocoArithmetic : int {
  kV2 = 2,  // MuJoCo 2.x: sums left to right; mju_normalize4 always multiplies by 1/|q|
  kV3 = 3,  // MuJoCo 3.x: as 2.x, but a quaternion already unit to 1e-15 (mjMINVAL) is left alone
  kV4 = 4,  // MuJoCo 4.x: as 3.x, with the four products of each sum added in pairs
};

// Rotation matrix of a unit quaternion (mju_quat2Mat); the null quaternion gives the exact
// identity.
template <MujocoArithmetic kA = MujocoArithmetic::kV2, class T>
inline Mat3T<T> quat_to_matrix(const QuatT<T>& q) {
  if (is_null_quat(q)) {
    return {T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)};
  }
  const T q00 = q[0] * q[0], q01 = q[0] * q[1], q02 = q[0] * q[2], q03 = q[0] * q[3];
  const T q11 = q[1] * q[1], q12 = q[1] * q[2], q13 = q[1] * q[3];
  const T q22 = q[2] * q[2], q23 = q[2] * q[3], q33 = q[3] * q[3];
  Mat3T<T> r;
  if constexpr (kA == MujocoArithmetic::kV4) {
    r[0] = (q00 - q22) + (q11 - q33);
    r[4] = (q00 + q22) - (q11 + q33);
    r[8] = (q00 - q22) + (q33 - q11);
  } else {
    r[0] = q00 + q11 - q22 - q33;
    r[4] = q00 - q11 + q22 - q33;
    r[8] = q00 - q11 - q22 + q33;
  }
  r[1] = T(2) * (q12 - q03);
  r[2] = T(2) * (q13 + q02);
  r[3] = T(2) * (q12 + q03);
  r[5] = T(2) * (q23 - q01);
  r[6] = T(2) * (q13 - q02);
  r[7] = T(2) * (q23 + q01);
  return r;
}

// Hamilton product a * b (mju_mulQuat): the rotation b applied in the frame of a.
template <MujocoArithmetic kA = MujocoArithmetic::kV2, class T, class U>
inline QuatT<T> quat_multiply(const QuatT<T>& a, const QuatT<U>& b) {
  if constexpr (kA == MujocoArithmetic::kV4) {
    return {(a[0] * b[0] - a[1] * b[1]) + (-a[2] * b[2] - a[3] * b[3]),
            (a[0] * b[1] + a[1] * b[0]) + (a[2] * b[3] - a[3] * b[2]),
            (a[0] * b[2] - a[1] * b[3]) + (a[2] * b[0] + a[3] * b[1]),
            (a[0] * b[3] + a[1] * b[2]) + (-a[2] * b[1] + a[3] * b[0])};
  } else {
    return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
  }
}

// Rotate a vector by a quaternion (mju_rotVecQuat): v + 2 w (u x v) + 2 u x (u x v), with u the
// vector part, evaluated in MuJoCo's order: t = w v + u x v, then v + 2 u x t.
template <class T, class V>
inline Vec3T<T> quat_rotate(const QuatT<T>& q, const Vec3T<V>& v) {
  if (is_exactly(v[0], 0.0) && is_exactly(v[1], 0.0) && is_exactly(v[2], 0.0)) {
    return {T(0), T(0), T(0)};
  }
  if (is_null_quat(q)) {
    return {T(v[0]), T(v[1]), T(v[2])};
  }
  const Vec3T<T> t{q[0] * v[0] + q[2] * v[2] - q[3] * v[1],  //
                   q[0] * v[1] + q[3] * v[0] - q[1] * v[2],  //
                   q[0] * v[2] + q[1] * v[1] - q[2] * v[0]};
  return {v[0] + T(2) * (q[2] * t[2] - q[3] * t[1]),  //
          v[1] + T(2) * (q[3] * t[0] - q[1] * t[2]),  //
          v[2] + T(2) * (q[1] * t[1] - q[2] * t[0])};
}

// Quaternion of a rotation by `angle` about the unit `axis` (mju_axisAngle2Quat); a zero angle
// gives the exact null quaternion.
template <class T>
inline QuatT<T> axis_angle_quat(const Vec3& axis, const T& angle) {
  if (is_exactly(angle, 0.0)) {
    return {T(1), T(0), T(0), T(0)};
  }
  using std::cos;
  using std::sin;
  const T s = sin(angle * 0.5);
  return {cos(angle * 0.5), axis[0] * s, axis[1] * s, axis[2] * s};
}

// Normalise in place as mju_normalize4 does; below 1e-15 (mjMINVAL) the quaternion is reset to null.
template <MujocoArithmetic kA = MujocoArithmetic::kV2, class T>
inline void quat_normalize(QuatT<T>& q) {
  using std::abs;
  using std::sqrt;
  const T norm = kA == MujocoArithmetic::kV4 ? sqrt((q[0] * q[0] + q[1] * q[1]) + (q[2] * q[2] + q[3] * q[3]))
                                             : sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  constexpr double kMinVal = 1e-15;
  if (real_part(norm) < kMinVal) {
    q = {T(1), T(0), T(0), T(0)};
  } else if (kA == MujocoArithmetic::kV2 || abs(real_part(norm) - 1.0) > kMinVal) {
    const T inv = T(1) / norm;
    q[0] *= inv;
    q[1] *= inv;
    q[2] *= inv;
    q[3] *= inv;
  }
}

// a * b for row-major 3x3 matrices.
template <class T>
inline Mat3T<T> mat_multiply(const Mat3T<T>& a, const Mat3T<T>& b) {
  Mat3T<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  return r;
}

template <class T>
inline Mat3T<T> transpose(const Mat3T<T>& a) {
  return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]};
}

template <class T>
inline Vec3T<T> add(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class T>
inline Vec3T<T> sub(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
inline Vec3T<T> cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
inline T dot(const Vec3T<T>& a, const Vec3T<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// A rigid transform X_AB: the pose of frame B in frame A. A point p_B of B is
// p_A = R_AB p_B + p_AB (X_AB.apply(p_B)); compose(X_AB, X_BC) is X_AC and inverse(X_AB) is X_BA.
// (apply is a member: a free apply(X, std::array) would lose to std::apply found by ADL.)
struct Transform {
  Mat3 R{1, 0, 0, 0, 1, 0, 0, 0, 1};  // R_AB, row-major
  Vec3 p{};                           // p_AB: B's origin in A, m
  Vec3 apply(const Vec3& p_B) const { return add(rotate(R, p_B), p); }
};
inline Transform compose(const Transform& X_AB, const Transform& X_BC) {
  return {mat_multiply(X_AB.R, X_BC.R), X_AB.apply(X_BC.p)};
}
inline Transform inverse(const Transform& X_AB) {
  const Mat3 R_BA = transpose(X_AB.R);
  const Vec3 p = rotate(R_BA, X_AB.p);
  return {R_BA, {-p[0], -p[1], -p[2]}};
}

// The rotation log (through Eigen's AngleAxis) and exp (through the quaternion above), in
// src/core/spatial.cpp: the rotation vector (axis times angle, rad) of a rotation matrix, and back.
// The angle is in [0, pi]; at exactly pi the axis sign is arbitrary. Not templated: derivatives
// never pass through them.
Vec3 rotvec_from_matrix(const Mat3& R);
Mat3 matrix_from_rotvec(const Vec3& w);
// The angle (rad) of R_a^T R_b: how far apart two orientations are.
double rotation_angle(const Mat3& R_a, const Mat3& R_b);

// v / |v| for a vector from outside (a user's direction): divided by its largest component first,
// so that the squares neither overflow ((1e300, 1e300, 0) gives (0.707, 0.707, 0), not (0, 0, 0))
// nor underflow (1e-200). Returns false, leaving out as it was, for a zero or non-finite v.
inline bool normalized(const Vec3& v, Vec3& out) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) return false;
  const double m = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
  if (!(m > 0)) return false;
  const Vec3 s{v[0] / m, v[1] / m, v[2] / m};
  const double n = norm(s);
  out = {s[0] / n, s[1] / n, s[2] / n};
  return true;
}

}  // namespace armkin
