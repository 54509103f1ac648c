// armkin's sin/cos against libm: within one unit in the last place on the reduced range, libm's
// own values outside it, and the vector lanes equal to the scalar function bit for bit.
#include "core/trig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "armkin/random.hpp"

namespace armkin {
namespace {

// |a - b| in units of the last place of b (libm's value).
double ulps(double a, double b) {
  if (a == b) return 0;
  const double ulp = std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SinCos, WithinOneUlpOfLibmOnJointAngles) {
  Rng rng(1);
  double worst_sin = 0, worst_cos = 0;
  int equal = 0;
  constexpr int kSamples = 1000000;
  for (int i = 0; i < kSamples; ++i) {
    const double x = rng.uniform(-10, 10);
    double s, c;
    sin_cos(x, s, c);
    worst_sin = std::max(worst_sin, ulps(s, std::sin(x)));
    worst_cos = std::max(worst_cos, ulps(c, std::cos(x)));
    equal += s == std::sin(x) && c == std::cos(x);
  }
  EXPECT_LE(worst_sin, 1.0);
  EXPECT_LE(worst_cos, 1.0);
  EXPECT_GT(equal, kSamples / 2);  // most values are libm's to the last bit
}

TEST(SinCos, WithinOneUlpAcrossTheReducedRange) {
  Rng rng(2);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = rng.uniform(-kSinCosReducedRange, kSinCosReducedRange);
    double s, c;
    sin_cos(x, s, c);
    worst = std::max({worst, ulps(s, std::sin(x)), ulps(c, std::cos(x))});
  }
  EXPECT_LE(worst, 1.0);
}

// The batch kernel's sine and cosine (sin_cos_lanes_minimax), built as the batch kernel builds it:
// AVX2 with multiplies and adds fused. Not libm's bits, but within a unit or two in the last place.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
// Returns the lanes flagged outside the reduced range (bit l for lane l).
__attribute__((target("avx2,fma"), optimize("fp-contract=fast"), noinline)) int minimax4(const double* x, double* s,
                                                                                           double* c, int turns = 0) {
  Lanes4 xv, sv, cv;
  std::memcpy(&xv, x, sizeof xv);
  const Lanes4U quarter_turns = Lanes4U{} + static_cast<uint64_t>(turns);
  Lanes4U outside{};
  sin_cos_lanes_minimax<Lanes4, Lanes4U>(xv, sv, cv, quarter_turns, outside);
  std::memcpy(s, &sv, sizeof sv);
  std::memcpy(c, &cv, sizeof cv);
  int flagged = 0;
  for (int l = 0; l < 4; ++l) {
    EXPECT_TRUE(outside[l] == 0 || outside[l] == ~uint64_t{0}) << "lane " << l;
    if (outside[l] != 0) flagged |= 1 << l;
  }
  return flagged;
}

TEST(SinCos, BatchMinimaxWithinTwoUlpsOfLibm) {
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) GTEST_SKIP() << "no AVX2 + FMA";
  Rng rng(3);
  double worst = 0, worst_abs = 0;
  for (int i = 0; i < 250000; ++i) {
    double x[4], s[4], c[4];
    for (double& v : x) v = i < 125000 ? rng.uniform(-10, 10) : rng.uniform(-kSinCosReducedRange, kSinCosReducedRange);
    ASSERT_EQ(minimax4(x, s, c), 0);
    for (int l = 0; l < 4; ++l) {
      worst = std::max({worst, ulps(s[l], std::sin(x[l])), ulps(c[l], std::cos(x[l]))});
      worst_abs = std::max({worst_abs, std::fabs(s[l] - std::sin(x[l])), std::fabs(c[l] - std::cos(x[l]))});
    }
  }
  std::printf("minimax sin/cos: worst %.3g ulp, %.3g absolute\n", worst, worst_abs);
  EXPECT_LE(worst, 2.0);
  EXPECT_LE(worst_abs, 2.3e-16);
}

// Signed zeros, the quarter turns, and the lanes flagged for libm: beyond the range, infinite, NaN.
TEST(SinCos, BatchMinimaxZerosTurnsAndFlags) {
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) GTEST_SKIP() << "no AVX2 + FMA";
  double s[4], c[4];
  const double zeros[4] = {0.0, -0.0, 0.0, -0.0};
  EXPECT_EQ(minimax4(zeros, s, c), 0);
  EXPECT_TRUE(same_bits(s[0], 0.0));
  EXPECT_TRUE(same_bits(s[1], -0.0));  // sin(-0) is -0
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 1.0);
  const double x[4] = {0.3, -1.2, 2.9, -3.1};
  for (int turns = 0; turns < 4; ++turns) {
    EXPECT_EQ(minimax4(x, s, c, turns), 0);
    for (int l = 0; l < 4; ++l) {
      const double shifted = x[l] + turns * (std::numbers::pi / 2);
      EXPECT_NEAR(s[l], std::sin(shifted), 4e-16) << "turns " << turns << ", x " << x[l];
      EXPECT_NEAR(c[l], std::cos(shifted), 4e-16) << "turns " << turns << ", x " << x[l];
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  const double edge[4] = {kSinCosReducedRange, -kSinCosReducedRange, std::nextafter(kSinCosReducedRange, inf), -1e300};
  EXPECT_EQ(minimax4(edge, s, c), 0b1100);
  const double odd[4] = {inf, 1.0, std::numeric_limits<double>::quiet_NaN(), -inf};
  EXPECT_EQ(minimax4(odd, s, c), 0b1101);
}
#endif

TEST(SinCos, SpecialValues) {
  double s, c;
  sin_cos(0.0, s, c);
  EXPECT_TRUE(same_bits(s, 0.0));
  EXPECT_EQ(c, 1.0);
  sin_cos(-0.0, s, c);
  EXPECT_TRUE(same_bits(s, -0.0));  // sin(-0) is -0
  EXPECT_EQ(c, 1.0);
  for (double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()}) {
    sin_cos(x, s, c);
    EXPECT_TRUE(std::isnan(s)) << x;
    EXPECT_TRUE(std::isnan(c)) << x;
  }
  // Beyond the reduced range, libm's values exactly.
  for (double x : {1e300, -3.5e7, std::nextafter(kSinCosReducedRange, 1e6)}) {
    sin_cos(x, s, c);
    EXPECT_TRUE(same_bits(s, std::sin(x))) << x;
    EXPECT_TRUE(same_bits(c, std::cos(x))) << x;
  }
  // At the zeros of sin and cos (multiples of pi/2) the result is tiny: absolute error 1e-24.
  for (int k = -8; k <= 8; ++k) {
    for (double x : {k * (M_PI / 2), std::nextafter(k * (M_PI / 2), 100.0)}) {
      sin_cos(x, s, c);
      EXPECT_LE(std::fabs(s - std::sin(x)), 1e-24) << k;
      EXPECT_LE(std::fabs(c - std::cos(x)), 1e-24) << k;
    }
  }
  // sin(-0) with a quarter turn: cos(-0) = 1, and cos(-0 + pi/2) = +0.
  sin_cos_lanes<double, uint64_t>(-0.0, s, c, 1);
  EXPECT_EQ(s, 1.0);
  EXPECT_EQ(c, 0.0);
}

TEST(SinCos, QuarterTurnsAreExact) {
  // sin_cos_lanes with a quadrant shift q gives sin and cos of x + q pi/2 by swapping and
  // negating sin x and cos x: exactly, with no rounding of the sum.
  Rng rng(4);
  for (int i = 0; i < 1000; ++i) {
    const double x = rng.uniform(-4, 4);
    double s0, c0;
    sin_cos_lanes<double, uint64_t>(x, s0, c0);
    const double expect_s[4] = {s0, c0, -s0, -c0}, expect_c[4] = {c0, -s0, -c0, s0};
    for (uint64_t q = 0; q < 8; ++q) {
      double s, c;
      sin_cos_lanes<double, uint64_t>(x, s, c, q);
      EXPECT_TRUE(same_bits(s, expect_s[q % 4])) << x << " " << q;
      EXPECT_TRUE(same_bits(c, expect_c[q % 4])) << x << " " << q;
      // libm's side rounds x + q pi/2 (up to 15 in size): an error of up to 2e-15 there.
      EXPECT_LE(std::fabs(s - std::sin(x + q * (M_PI / 2))), 2e-15);
    }
  }
}

TEST(SinCos, VectorLanesEqualTheScalarFunction) {
  Rng rng(3);
  std::vector<double> x(4096);
  for (size_t i = 0; i < x.size(); ++i) x[i] = rng.uniform(-20, 20);
  x[5] = -0.0;
  x[6] = 0.0;
  for (size_t i = 0; i + 4 <= x.size(); i += 4) {
    Lanes2 x2a{x[i], x[i + 1]}, x2b{x[i + 2], x[i + 3]}, s2a, c2a, s2b, c2b;
    Lanes4 x4{x[i], x[i + 1], x[i + 2], x[i + 3]}, s4, c4;
    sin_cos_lanes<Lanes2, Lanes2U>(x2a, s2a, c2a);
    sin_cos_lanes<Lanes2, Lanes2U>(x2b, s2b, c2b);
    sin_cos_lanes<Lanes4, Lanes4U>(x4, s4, c4);
    for (int l = 0; l < 4; ++l) {
      double s, c;
      sin_cos_reduced(x[i + l], s, c);
      const double s2 = l < 2 ? s2a[l] : s2b[l - 2], c2 = l < 2 ? c2a[l] : c2b[l - 2];
      EXPECT_TRUE(same_bits(s2, s) && same_bits(c2, c)) << x[i + l];
      EXPECT_TRUE(same_bits(s4[l], s) && same_bits(c4[l], c)) << x[i + l];
    }
  }
}

TEST(SinCos, ArrayFormHandsOutOfRangeAnglesToLibm) {
  const std::vector<double> x{0.5, 2e6, -1.25, std::numeric_limits<double>::infinity(), 3.0};
  std::vector<double> s(x.size()), c(x.size());
  sin_cos(x.data(), static_cast<int>(x.size()), s.data(), c.data());
  for (size_t i = 0; i < x.size(); ++i) {
    if (std::isfinite(x[i])) {
      EXPECT_LE(ulps(s[i], std::sin(x[i])), 1.0) << x[i];
      EXPECT_LE(ulps(c[i], std::cos(x[i])), 1.0) << x[i];
    } else {
      EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i]));
    }
  }
  EXPECT_TRUE(same_bits(s[1], std::sin(2e6)));
}

}  // namespace
}  // namespace armkin
