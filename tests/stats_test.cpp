// Summaries never turn a non-finite value into a number.
#include "armkin/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace armkin {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Stats, MedianAndMax) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 2, 3}), 2.5);
  EXPECT_EQ(max_of({3, 1, 2}), 3);
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(max_of({})));
}

TEST(Stats, ANonFiniteValueFailsTheSummary) {
  EXPECT_TRUE(std::isnan(median({1, kNaN, 2})));
  EXPECT_TRUE(std::isnan(median({kNaN, 1, 2})));
  EXPECT_TRUE(std::isnan(median({1, kInf, 2})));
  EXPECT_TRUE(std::isnan(max_of({1, 2, kNaN})));
  EXPECT_TRUE(std::isnan(max_of({kNaN, 1, 2})));  // std::max_element would return 2 here
  EXPECT_TRUE(std::isnan(max_of({-kInf, 1})));
}

TEST(Stats, MaxAbsDiffKeepsNan) {
  const double a[3] = {1, kNaN, 3}, b[3] = {1, kNaN, 3};
  EXPECT_TRUE(std::isnan(max_abs_diff(a, b, 3)));  // NaN - NaN was summarised as 0 before
  const double c[2] = {kInf, 0}, d[2] = {kInf, 0};
  EXPECT_TRUE(std::isnan(max_abs_diff(c, d, 2)));
  const double e[2] = {1, -2}, f[2] = {1.5, 2};
  EXPECT_EQ(max_abs_diff(e, f, 2), 4);
  EXPECT_EQ(max_abs_diff(e, f, 0), 0);
}

TEST(Stats, WorstOfIsStickyForNan) {
  EXPECT_EQ(worst_of(1, 2), 2);
  EXPECT_EQ(worst_of(2, 1), 2);
  EXPECT_TRUE(std::isnan(worst_of(0, kNaN)));
  EXPECT_TRUE(std::isnan(worst_of(kNaN, 5)));
  double w = 0;
  for (double v : {1.0, kNaN, 3.0}) w = worst_of(w, v);
  EXPECT_TRUE(std::isnan(w));
}

}  // namespace
}  // namespace armkin
