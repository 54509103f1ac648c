// The lesson's published figures ("Your kinematics meets theirs", ../shared/lesson), in one
// table, and the rules by which a figure of ours is compared with one of the lesson's. Any
// experiment may include this (eps-sweep's default steps, the ladder's figures); the lesson's run
// is armkin/experiments/lesson.hpp, which only the registry and apps/ include.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace armkin::experiments {

enum class LessonFigureId {
  kFkWorstPosition,    // fk-diff
  kFkPoses,
  kBreakMedian,        // break
  kBreakWorst,
  kForward1e2,         // eps-sweep: the forward-difference column, eps 1e-2 ... 1e-12
  kForward1e4,
  kForward1e6,
  kForward1e8,
  kForward1e10,
  kForward1e12,
  kForwardValleyEps,   // where that column bottoms out
  kRank,               // rank of the 6 x 5 Jacobian
  kIkTargets,          // ik (the lesson's damped least squares)
  kIkSolved,
  kIkMedianIterations,
  kIkMedianResidual,
  kIkBelowFloor,
  kSettleTrials,       // settle: the IK solutions commanded
  kFreePoses,
  kFreeMedian,
  kFreeWorst,
  kFloorPoses,
  kFloorMedian,
  kFloorWorst,
  kKpModel,            // kp-sweep: the model's servo gain, and the stiffer one the lesson tries
  kKpStiff,
  kKpFreeChange,       // the change of the free-space median from kKpModel to kKpStiff: at most
  kKpContactChange,    // ... of the contact median: within tolerance of no change
  kRoundingLevel,      // two rounding-level gaps (FK against MuJoCo) agree when both are under it
};

struct LessonFigure {
  LessonFigureId id;
  double value;         // in unit
  const char* unit;     // "m", "m/rad", "rad" (a step), or what is counted ("poses", "targets"...)
  const char* source;   // where the lesson gives it, in its own words where short
  // When ours agrees: a figure within this factor either way (ratio > 1), or a count within this
  // fraction of what the lesson's share predicts for our sample (at least min_count off).
  double tolerance;
  int min_count = 0;
  double at = 0;        // the forward-difference column: the step eps it was measured at, rad
};

const LessonFigure& lesson_figure(LessonFigureId id);

// The forward-difference column of the eps table, in the lesson's order (eps 1e-2 down to 1e-12).
std::vector<LessonFigure> lesson_forward_column();
// Its steps, the default step list of eps-sweep.
std::vector<double> lesson_eps();

// How a row's verdict is reached.
enum class LessonRule {
  kNone,      // ours only, nothing compared
  kFactor,    // both positive, within `tolerance` (a factor) of each other
  kRounding,  // ours under `tolerance` (the rounding level): rounding against rounding
  kCount,     // |ours - figure| <= tolerance
  kShare,     // a count against the lesson's share: within `tolerance` of the count it predicts
  kDecade,    // |log10(ours / figure)| <= log10(tolerance)
  kAtMost,    // ours <= figure
  kWithin,    // |ours - figure| < tolerance
};
const char* to_string(LessonRule rule);

// One row of a "lesson against ours" table.
struct LessonRow {
  std::string quantity;
  std::string lesson;  // the lesson's figure as printed; "-" where it gives none
  std::string ours;    // ours as printed
  bool compared = false;  // a like-for-like comparison was made
  bool agree = true;      // only meaningful when compared
  LessonRule rule = LessonRule::kNone;
  double figure = NAN;     // the lesson's figure, in the unit of `value` (for kShare: the expected count)
  double value = NAN;      // ours
  double tolerance = NAN;  // as the rule reads it
};

// ---- the comparison rules (src/experiments/lesson/figures.cpp) ---------------------------------

// A length as the lesson's tables print it: "0 m (bit-identical)", "0.123 m", "1.5 mm", "3.5e-16 m".
std::string metres(double v);
// Agreement of two positive figures within a factor (kFactor).
LessonRow compare(std::string quantity, double lesson, double ours, double factor, std::string lesson_text = "",
                  std::string ours_text = "");
// Ours only: nothing compared.
LessonRow ours_only(std::string quantity, std::string ours, std::string lesson = "-");
// Two counts within `tolerance` of each other (kCount).
LessonRow count_row(std::string quantity, int lesson, int ours, int tolerance);
// A figure of ours against the table's, within the table's factor.
LessonRow compare_to(std::string quantity, LessonFigureId id, double ours, std::string lesson_text = "",
                     std::string ours_text = "");
// A count against the lesson's share ("145 of 198"), within the table's fraction of the count the
// share predicts for our sample, and at least its min_count (kShare).
LessonRow share_of(std::string quantity, LessonFigureId id, LessonFigureId of, int ours, int ours_of);
// Two rounding-level gaps: ours under the rounding level agrees with the lesson's (kRounding).
LessonRow rounding_to(std::string quantity, LessonFigureId id, double ours, std::string lesson_text = "",
                      std::string ours_text = "");

}  // namespace armkin::experiments
