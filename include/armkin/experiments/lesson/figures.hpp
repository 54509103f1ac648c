// The lesson's published figures ("Your kinematics meets theirs", ../shared/lesson), in one
// table, and the rules by which a figure of ours is compared with one of the lesson's. Any
// experiment may include this (eps-sweep's default steps, the ladder's figures); the lesson's run
// is armkin/experiments/lesson/lesson.hpp, which only the registry and apps/ include.
#pragma once

#include <cmath>
#include <optional>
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
  kSpread,    // the lesson's figure (or range) against our spread over seeds (spread_verdict)
};
const char* to_string(LessonRule rule);

// Our figure over several seeds (seeds = seed, seed + 1, ...): its median and its 10th and 90th
// percentiles (linear between order statistics, numpy's default), in `unit`.
struct Spread {
  int seeds = 0;
  double median = NAN, p10 = NAN, p90 = NAN;
  std::string unit;  // "m", "share" (of the commanded poses or the targets), "iterations", "fraction"
};
// The spread of the finite values (NaN ones, e.g. an empty group's median, are left out; seeds
// counts the values kept). Throws std::invalid_argument when none is finite.
Spread spread_of(std::vector<double> values, std::string unit);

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
  // Over seeds (kSpread): ours for --seed in `ours`, the spread over every seed here, and the
  // lesson's figure in the spread's unit as [lesson_low, lesson_high] (a point: both the same;
  // a direction such as "shrinks by 30 % at least": a half-line).
  std::optional<Spread> spread{};
  double lesson_low = NAN, lesson_high = NAN;
  // The setting differs from the lesson's on purpose (e.g. armkin's default solver): no verdict
  // of agreement, and `why` says what differs.
  bool by_design = false;
  std::string why{};
  // A kp-sweep row: its gain, N m/rad, the share of the commanded poses that did not settle
  // (over every seed of the sweep) and whether the gain counts as stable (stable_gain).
  double kp = NAN;
  double unsettled_share = NAN;
  std::optional<bool> stable{};
};

// A gain at which more than a quarter of the commanded poses do not settle is unstable: the servo
// oscillates at the timestep, and its gap is no gap.
inline constexpr double kUnstableShare = 0.25;
inline bool stable_gain(double unsettled_share) { return unsettled_share <= kUnstableShare; }

// The verdict words of a row, the one rule every face prints:
//   - "differs by design" when the setting differs on purpose (by_design, with its why);
//   - with a spread: "within our spread" when the lesson's figure lies in [p10, p90] of ours
//     (a range: when it meets [p10, p90]), else "outside our spread";
//   - a figure that does not depend on the draw (no spread): "agrees" or "differs", by its rule;
//   - nothing compared: "" (JSON null).
std::string verdict_of(const LessonRow& r);
inline constexpr const char* kWithinSpread = "within our spread";
inline constexpr const char* kOutsideSpread = "outside our spread";
inline constexpr const char* kByDesign = "differs by design";
// The rule itself: [low, high] meets [p10, p90].
bool within_spread(const Spread& s, double low, double high);
// row (its quantity, lesson and ours texts) compared by the spread of per_seed (ours for each
// seed, --seed first) against the lesson's [low, high], in unit.
LessonRow with_spread(LessonRow row, double low, double high, const std::vector<double>& per_seed, std::string unit);
// The same row marked "differs by design", with why (the spread kept when given).
LessonRow by_design(LessonRow row, std::string why);
// The spread as the tables print it: "0.19 to 0.26 mm (median 0.22 mm, 20 seeds)".
std::string spread_text(const Spread& s);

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
