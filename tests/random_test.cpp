#include "armkin/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace armkin {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

// The first outputs against an independent implementation of xoshiro256** seeded by splitmix64
// (written from the published algorithm, in Python): a changed constant, shift or seeding shows.
TEST(Rng, GoldenValues) {
  Rng one(1);
  EXPECT_EQ(one.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(one.next(), 0x853b559647364ceaULL);
  EXPECT_EQ(one.next(), 0x92f89756082a4514ULL);
  EXPECT_EQ(one.next(), 0x642e1c7bc266a3a7ULL);
  Rng seven(7);
  EXPECT_EQ(seven.next(), 0xb358faf74ef9765aULL);
  EXPECT_EQ(seven.next(), 0x475c3d964f482cd2ULL);
  Rng u(1);  // uniform() keeps the top 53 bits
  EXPECT_EQ(u.uniform(), 0.7029218331588505);
  EXPECT_EQ(u.uniform(), 0.5204366199388569);
  EXPECT_EQ(u.uniform(), 0.5741057000197225);
}

TEST(Rng, UniformStaysInRangeAndCoversIt) {
  Rng rng(1);
  double lo = 1, hi = 0, sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
  EXPECT_NEAR(sum / n, 0.5, 0.01);
}

// Two hinges on one body, the first limited to [-0.5, 0.25], the second unlimited; a chain is
// only ever made by extract_chain, here from arrays written by hand.
Chain two_joint_chain() {
  KinematicArrays m;
  m.nq = m.nv = 2;
  m.nbody = 2;
  m.njnt = 2;
  m.nsite = 1;
  m.body_names = {"world", "a"};
  m.jnt_names = {"limited", "unlimited"};
  m.site_names = {"tip"};
  m.body_parentid = {0, 0};
  m.body_jntadr = {-1, 0};
  m.body_jntnum = {0, 2};
  m.body_pos = {0, 0, 0, 0, 0, 0};
  m.body_quat = {1, 0, 0, 0, 1, 0, 0, 0};
  m.jnt_type = {3, 3};
  m.jnt_bodyid = {1, 1};
  m.jnt_qposadr = {0, 1};
  m.jnt_dofadr = {0, 1};
  m.jnt_limited = {1, 0};
  m.jnt_axis = {0, 0, 1, 0, 1, 0};
  m.jnt_pos = {0, 0, 0, 0, 0, 0};
  m.jnt_range = {-0.5, 0.25, 0, 0};
  m.qpos0 = {0, 0};
  m.site_bodyid = {1};
  m.site_pos = {0.1, 0, 0};
  m.site_quat = {1, 0, 0, 0};
  ChainSpec spec;
  spec.site = "tip";
  return extract_chain(m, spec);
}

TEST(SampleQ, LimitedWithinRangeUnlimitedWithinPi) {
  const Chain c = two_joint_chain();
  Rng rng(7);
  double q[2];
  double seen_hi = -10;
  for (int i = 0; i < 10000; ++i) {
    sample_q(c, rng, q);
    ASSERT_GE(q[0], -0.5);
    ASSERT_LT(q[0], 0.25);
    ASSERT_GE(q[1], -3.1415926535897932);
    ASSERT_LT(q[1], 3.1415926535897932);
    seen_hi = std::max(seen_hi, q[1]);
  }
  EXPECT_GT(seen_hi, 3.1);
  EXPECT_TRUE(std::isinf(limit_range(c, 1).upper));
}

}  // namespace
}  // namespace armkin

namespace armkin {
namespace {

// RngLanes: the same seed the same numbers, each within its column's range, covering it, with
// 32 random bits, the lanes' streams different from one another, and a draw in two parts the same
// as in one.
TEST(RngLanes, SameSeedSameNumbersWithinRanges) {
  const int columns = 3;
  const double lo[columns] = {-1.0, 0.0, 1.0}, span[columns] = {0.5, 1.0, 1.5};
  const size_t n = 16 * 1000, stride = n + 5;  // a stride longer than the samples
  std::vector<double> a(columns * stride, -7), b(a), c(a);
  RngLanes(7).uniform_columns(lo, span, columns, a.data(), stride, n);
  RngLanes(7).uniform_columns(lo, span, columns, b.data(), stride, n);
  RngLanes(8).uniform_columns(lo, span, columns, c.data(), stride, n);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (int k = 0; k < columns; ++k) {
    double lowest = 1e9, highest = -1e9;
    for (size_t i = 0; i < n; ++i) {
      const double v = a[k * stride + i];
      ASSERT_GE(v, lo[k]);
      ASSERT_LT(v, lo[k] + span[k]);
      lowest = std::min(lowest, v);
      highest = std::max(highest, v);
    }
    for (size_t i = n; i < stride; ++i) EXPECT_EQ(a[k * stride + i], -7) << "past the samples";
    EXPECT_LT(lowest - lo[k], 0.001 * span[k]);
    EXPECT_GT(highest - lo[k], 0.999 * span[k]);
  }
  // The unit column's numbers carry 32 bits: u * 2^32 is whole, and not always even.
  bool odd = false;
  for (size_t i = 0; i < n; ++i) {
    const double u = a[stride + i] * 0x1p32;
    ASSERT_EQ(u, std::floor(u));
    odd |= std::fmod(u, 2) == 1;
  }
  EXPECT_TRUE(odd);
  for (int l = 1; l < 16; ++l) EXPECT_NE(a[0], a[l]);
  // Two half-length draws continue the stream: the same numbers as one draw.
  std::vector<double> d(columns * stride, -7);
  RngLanes r(7);
  r.uniform_columns(lo, span, columns, d.data(), stride, n / 2);
  r.uniform_columns(lo, span, columns, d.data() + n / 2, stride, n / 2);
  EXPECT_EQ(a, d);
}

}  // namespace
}  // namespace armkin
