// The lesson's figures table and its comparison rules (src/experiments/lesson/figures.cpp): each
// rule's verdict on either side of its tolerance, against the table's own numbers.
#include "armkin/experiments/lesson/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace armkin::experiments {
namespace {

using Id = LessonFigureId;

TEST(Figures, TheForwardColumnIsTheLessonsSteps) {
  const std::vector<double> steps{1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
  EXPECT_EQ(lesson_eps(), steps);
  EXPECT_EQ(lesson_forward_column().size(), steps.size());
  EXPECT_EQ(lesson_figure(Id::kFkWorstPosition).value, 3.5e-16);
}

TEST(Figures, CompareAgreesWithinItsFactorEitherWay) {
  const LessonRow in = compare("gap", 1e-3, 3e-3, 5);
  EXPECT_TRUE(in.compared);
  EXPECT_TRUE(in.agree);
  EXPECT_EQ(in.rule, LessonRule::kFactor);
  EXPECT_EQ(in.lesson, "1 mm");
  EXPECT_TRUE(compare("gap", 3e-3, 1e-3, 3).agree);  // exactly the factor
  EXPECT_FALSE(compare("gap", 1e-3, 3.01e-3, 3).agree);
  EXPECT_FALSE(compare("gap", 1e-3, 0, 10).agree);  // a zero never agrees within a factor
  EXPECT_EQ(compare("gap", 1, 2, 3, "one", "two").ours, "two");
}

TEST(Figures, ShareOfScalesTheLessonsCountToOurSample) {
  // kFreePoses of kSettleTrials: the count the lesson's share predicts for our sample.
  const auto& f = lesson_figure(Id::kFreePoses);
  const int lesson = static_cast<int>(f.value), of = static_cast<int>(lesson_figure(Id::kSettleTrials).value);
  const int ours_of = 2 * of;
  const LessonRow exact = share_of("free", Id::kFreePoses, Id::kSettleTrials, 2 * lesson, ours_of);
  EXPECT_EQ(exact.rule, LessonRule::kShare);
  EXPECT_EQ(exact.figure, 2 * lesson);
  EXPECT_TRUE(exact.agree);
  EXPECT_EQ(exact.lesson, std::to_string(lesson) + " of " + std::to_string(of));
  const int tol = static_cast<int>(exact.tolerance);
  EXPECT_GE(tol, f.min_count);
  EXPECT_TRUE(share_of("free", Id::kFreePoses, Id::kSettleTrials, 2 * lesson + tol, ours_of).agree);
  EXPECT_FALSE(share_of("free", Id::kFreePoses, Id::kSettleTrials, 2 * lesson + tol + 1, ours_of).agree);
}

TEST(Figures, RoundingToAgreesUnderTheRoundingLevel) {
  const double level = lesson_figure(Id::kRoundingLevel).value;
  const LessonRow under = rounding_to("fk", Id::kFkWorstPosition, level);
  EXPECT_EQ(under.rule, LessonRule::kRounding);
  EXPECT_EQ(under.tolerance, level);
  EXPECT_TRUE(under.agree);
  EXPECT_TRUE(rounding_to("fk", Id::kFkWorstPosition, 0).agree);  // bit-identical is rounding too
  EXPECT_FALSE(rounding_to("fk", Id::kFkWorstPosition, level * 1.01).agree);
}

TEST(Figures, CountsAndMetres) {
  EXPECT_TRUE(count_row("rank", 5, 6, 1).agree);
  EXPECT_FALSE(count_row("rank", 5, 7, 1).agree);
  EXPECT_FALSE(ours_only("x", "1").compared);
  EXPECT_EQ(metres(0), "0 m (bit-identical)");
  EXPECT_EQ(metres(1.5), "1.500 m");
  EXPECT_EQ(metres(2.5e-3), "2.5 mm");
  EXPECT_EQ(to_string(LessonRule::kShare), std::string("share within"));
}

TEST(Figures, SpreadIsTheMedianAndTheTenthAndNinetiethPercentiles) {
  // 11 values 0..10: the p-quantile sits at position p * 10, exactly on a value.
  std::vector<double> v;
  for (int i = 10; i >= 0; --i) v.push_back(i);
  v.push_back(NAN);  // an empty group's median: left out
  const Spread s = spread_of(v, "m");
  EXPECT_EQ(s.seeds, 11);
  EXPECT_EQ(s.median, 5);
  EXPECT_EQ(s.p10, 1);
  EXPECT_EQ(s.p90, 9);
  // Between order statistics, linearly (numpy's default): {1, 2, 4}, p90 at position 1.8.
  const Spread t = spread_of({4, 1, 2}, "m");
  EXPECT_DOUBLE_EQ(t.p90, 2 + 0.8 * 2);
  EXPECT_DOUBLE_EQ(t.p10, 1 + 0.2 * 1);
  EXPECT_EQ(spread_of({7}, "m").p10, 7);
  EXPECT_THROW(spread_of({NAN}, "m"), std::invalid_argument);
}

TEST(Figures, TheVerdictIsWithinOurSpreadWhenTheLessonsFigureLiesInP10ToP90) {
  const std::vector<double> per_seed{0.10, 0.20, 0.30, 0.40, 0.50, 0.60, 0.70, 0.80, 0.90, 1.00, 1.10};  // p10 0.2, p90 1.0
  auto row = [&](double lesson) { return with_spread(ours_only("gap", "0.1 m", "-"), lesson, lesson, per_seed, "m"); };
  EXPECT_EQ(verdict_of(row(0.5)), kWithinSpread);
  EXPECT_EQ(verdict_of(row(0.2)), kWithinSpread);   // the ends count
  EXPECT_EQ(verdict_of(row(1.0)), kWithinSpread);
  EXPECT_EQ(verdict_of(row(0.199)), kOutsideSpread);
  EXPECT_EQ(verdict_of(row(1.001)), kOutsideSpread);
  EXPECT_TRUE(row(0.5).compared);
  EXPECT_TRUE(row(0.5).agree);
  EXPECT_FALSE(row(1.5).agree);
  EXPECT_EQ(row(0.5).rule, LessonRule::kSpread);
  EXPECT_EQ(row(0.5).ours, "0.1 m");  // ours stays --seed's figure
  // A range (a direction: "shrinks by 30 % at least") is within when it meets [p10, p90].
  EXPECT_EQ(verdict_of(with_spread(ours_only("change", "-"), -INFINITY, 0.15, per_seed, "fraction")), kOutsideSpread);
  EXPECT_EQ(verdict_of(with_spread(ours_only("change", "-"), -INFINITY, 0.25, per_seed, "fraction")), kWithinSpread);
  EXPECT_TRUE(within_spread(spread_of(per_seed, "m"), 1.0, 2.0));
  EXPECT_FALSE(within_spread(spread_of(per_seed, "m"), 1.01, 2.0));
  // No lesson figure: a spread, no verdict.
  const LessonRow none = with_spread(ours_only("gap", "1 m"), NAN, NAN, per_seed, "m");
  ASSERT_TRUE(none.spread.has_value());
  EXPECT_EQ(verdict_of(none), "");
  // By design: whatever the spread says.
  const LessonRow design = by_design(row(0.5), "another solver");
  EXPECT_EQ(verdict_of(design), kByDesign);
  EXPECT_EQ(design.why, "another solver");
  // Without a spread the row's own rule: agrees or differs.
  EXPECT_EQ(verdict_of(compare("gap", 1e-3, 3e-3, 5)), "agrees");
  EXPECT_EQ(verdict_of(compare("gap", 1e-3, 3e-3, 2)), "differs");
  EXPECT_EQ(verdict_of(ours_only("x", "1")), "");
  // A figure no seed measured (an empty group every time): the row keeps its own rule.
  EXPECT_FALSE(with_spread(compare("gap", 1e-3, 3e-3, 5), 1e-3, 1e-3, {NAN, NAN}, "m").spread.has_value());
}

TEST(Figures, AGainIsUnstableWhenMoreThanAQuarterDoNotSettle) {
  EXPECT_TRUE(stable_gain(0));
  EXPECT_TRUE(stable_gain(0.25));
  EXPECT_FALSE(stable_gain(0.2501));
  EXPECT_FALSE(stable_gain(159.0 / 200));  // the kp 8000
}

TEST(Figures, SpreadTextSaysTheUnit) {
  EXPECT_EQ(spread_text(spread_of({0.5, 0.7, 0.6}, "share")), "52 % to 68 % (median 60 %, 3 seeds)");
  EXPECT_EQ(spread_text(spread_of({2e-3}, "m")), "2 mm to 2 mm (median 2 mm, 1 seed)");
  EXPECT_EQ(spread_text(spread_of({-0.5}, "fraction")), "-50 % to -50 % (median -50 %, 1 seed)");
}

}  // namespace
}  // namespace armkin::experiments
