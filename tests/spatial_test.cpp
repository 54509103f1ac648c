// armkin's own quaternion and matrix arithmetic, against closed forms (no MuJoCo here).
#include "armkin/spatial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace armkin {
namespace {

constexpr double kTol = 1e-15;

TEST(Spatial, NullQuaternionGivesExactIdentity) {
  const Mat3 r = quat_to_matrix(kIdentityQuat);
  const Mat3 eye{1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_EQ(r, eye);
}

TEST(Spatial, QuarterTurnAboutZ) {
  const double h = std::sqrt(0.5);
  const Mat3 r = quat_to_matrix(Quat{h, 0, 0, h});
  const Mat3 want{0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(r[i], want[i], kTol) << i;
  const Vec3 v = quat_rotate(Quat{h, 0, 0, h}, Vec3{1, 0, 0});
  EXPECT_NEAR(v[0], 0, kTol);
  EXPECT_NEAR(v[1], 1, kTol);
}

TEST(Spatial, ProductComposesRotations) {
  // Rotating by a then by b (in a's frame) is the matrix product R(a) R(b).
  const Quat a = axis_angle_quat(Vec3{0, 0, 1}, 0.7);
  const Quat b = axis_angle_quat(Vec3{1, 0, 0}, -1.3);
  const Mat3 ab = quat_to_matrix(quat_multiply(a, b));
  const Mat3 ra = quat_to_matrix(a), rb = quat_to_matrix(b);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += ra[3 * i + k] * rb[3 * k + j];
      EXPECT_NEAR(ab[3 * i + j], s, kTol);
    }
}

TEST(Spatial, AxisAngleMatchesRodrigues) {
  const Vec3 axis{2.0 / 3, -1.0 / 3, 2.0 / 3};
  const double t = 1.1;
  const Mat3 r = quat_to_matrix(axis_angle_quat(axis, t));
  const double c = std::cos(t), s = std::sin(t), C = 1 - c;
  const auto [x, y, z] = axis;
  const Mat3 want{c + x * x * C,     x * y * C - z * s, x * z * C + y * s,  //
                  y * x * C + z * s, c + y * y * C,     y * z * C - x * s,  //
                  z * x * C - y * s, z * y * C + x * s, c + z * z * C};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(r[i], want[i], 4 * kTol) << i;
}

TEST(Spatial, ZeroAngleIsExactlyNull) {
  EXPECT_EQ(axis_angle_quat(Vec3{0, 1, 0}, 0.0), kIdentityQuat);
  // A complex angle 0 + i h is not zero: the derivative must survive.
  const auto q = axis_angle_quat(Vec3{0, 1, 0}, std::complex<double>(0, 1e-20));
  EXPECT_NEAR(q[2].imag(), 0.5e-20, 1e-36);
}

TEST(Spatial, NormalizeFollowsMujocoThresholds) {
  Quat q{2, 0, 0, 0};
  quat_normalize(q);
  EXPECT_EQ(q, kIdentityQuat);
  Quat tiny{1e-16, 0, 0, 0};
  quat_normalize(tiny);
  EXPECT_EQ(tiny, kIdentityQuat);
  Quat near{0, -0.37980131721282989, -0.92506808368000637, 0};  // |q| = 1 - 1.1e-16
  quat_normalize(near);  // still scaled, as MuJoCo 2.2 does
  EXPECT_EQ(near[2], -0.92506808368000659);
}

TEST(Spatial, RotateAgreesWithTranspose) {
  const Mat3 r = quat_to_matrix(axis_angle_quat(Vec3{0.6, 0, 0.8}, 2.0));
  const Vec3 v{0.3, -0.2, 0.9};
  const Vec3 back = rotate_transposed(r, rotate(r, v));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], v[i], kTol);
}

}  // namespace
}  // namespace armkin

namespace armkin {
namespace {

TEST(Spatial, NormalizedScalesBeforeSquaring) {
  Vec3 u{9, 9, 9};
  ASSERT_TRUE(normalized({1e300, 1e300, 0}, u));  // the squares would overflow to inf
  EXPECT_NEAR(u[0], std::sqrt(0.5), 2.3e-16);
  EXPECT_NEAR(u[1], std::sqrt(0.5), 2.3e-16);
  EXPECT_EQ(u[2], 0);
  ASSERT_TRUE(normalized({0, -1e-300, 0}, u));  // ...or underflow to 0
  EXPECT_EQ(u[1], -1);
  ASSERT_TRUE(normalized({3, 4, 0}, u));
  EXPECT_NEAR(u[0], 0.6, 2.3e-16);
  const Vec3 before = u;
  EXPECT_FALSE(normalized({0, 0, 0}, u));
  EXPECT_FALSE(normalized({1, NAN, 0}, u));
  EXPECT_FALSE(normalized({1, INFINITY, 0}, u));
  EXPECT_EQ(u, before);
}

TEST(Spatial, TransformComposeInverseApply) {
  // X_AB then X_BC carries a point of C into A as the two applied one after the other; X_AB
  // composed with its inverse is the identity.
  const Transform X_AB{quat_to_matrix(axis_angle_quat(Vec3{0, 0, 1}, 0.7)), Vec3{0.1, -0.2, 0.3}};
  const Transform X_BC{quat_to_matrix(axis_angle_quat(Vec3{1, 0, 0}, -1.3)), Vec3{-0.4, 0.5, 0.25}};
  const Vec3 p_C{0.3, 0.7, -1.1};
  const Vec3 want = X_AB.apply(X_BC.apply(p_C));
  const Vec3 got = compose(X_AB, X_BC).apply(p_C);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], kTol) << i;
  EXPECT_NE(want, p_C);
  const Transform I = compose(X_AB, inverse(X_AB));
  const Mat3 eye{1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(I.R[i], eye[i], kTol) << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(I.p[i], 0, kTol) << i;
  const Vec3 back = inverse(X_AB).apply(X_AB.apply(p_C));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], p_C[i], kTol) << i;
}

TEST(RotationVector, RoundTripsNearZeroAndNearPi) {
  for (const Vec3 w : {Vec3{1e-9, -2e-9, 3e-9}, Vec3{0.3, -0.2, 0.1}, Vec3{0, std::numbers::pi - 1e-7, 0}, Vec3{0, 0, std::numbers::pi}}) {
    const Vec3 back = rotvec_from_matrix(matrix_from_rotvec(w));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], w[i], 1e-12) << i;
  }
  EXPECT_NEAR(rotation_angle(matrix_from_rotvec({0, 0.5, 0}), matrix_from_rotvec({0, -0.25, 0})), 0.75, 1e-15);
}

TEST(RotationVector, ExpIsRodrigues) {
  // R = I + sin(a) K + (1 - cos(a)) K^2, K the cross-product matrix of the unit axis.
  const Vec3 u{0.48, -0.6, 0.64};
  const Mat3 K{0, -u[2], u[1], u[2], 0, -u[0], -u[1], u[0], 0};
  const Mat3 K2 = mat_multiply(K, K);
  for (double angle : {1e-8, 0.4, 2.9}) {
    const Mat3 R = matrix_from_rotvec({u[0] * angle, u[1] * angle, u[2] * angle});
    for (int i = 0; i < 9; ++i) {
      const double want = (i % 4 == 0 ? 1.0 : 0.0) + std::sin(angle) * K[i] + (1 - std::cos(angle)) * K2[i];
      EXPECT_NEAR(R[i], want, 1e-15) << angle << " " << i;
    }
  }
  EXPECT_EQ(matrix_from_rotvec({0, 0, 0}), (Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  EXPECT_EQ(rotvec_from_matrix(Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1}), (Vec3{0, 0, 0}));
}

}  // namespace
}  // namespace armkin
