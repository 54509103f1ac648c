// The lesson's figures table and its comparison rules (src/experiments/lesson/figures.cpp): each
// rule's verdict on either side of its tolerance, against the table's own numbers.
#include "armkin/experiments/lesson/figures.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace armkin::experiments
