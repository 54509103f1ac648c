// The lesson's figures table and its comparison rules.
#include "armkin/experiments/lesson/figures.hpp"

#include <algorithm>
#include <stdexcept>

#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {

using Id = LessonFigureId;

// The lesson's tables, as published (n = 200 IK targets, n = 198 settle trials).
const LessonFigure kFigures[] = {
    {Id::kFkWorstPosition, 3.5e-16, "m", "the error ladder: your maths vs the engine's, worst of 2000 poses", 10},
    {Id::kFkPoses, 2000, "poses", "the error ladder: worst of 2000 poses", 0},
    {Id::kBreakMedian, 0.25, "m", "the measured median tip disagreement is about 0.25 m", 1.25},
    {Id::kBreakWorst, 0.59, "m", "and the worst case about 0.59 m", 1.25},
    {Id::kForward1e2, 2.2e-3, "m/rad", "finite-difference table, eps 1e-2", 3, 0, 1e-2},
    {Id::kForward1e4, 2.2e-5, "m/rad", "finite-difference table, eps 1e-4", 3, 0, 1e-4},
    {Id::kForward1e6, 2.2e-7, "m/rad", "finite-difference table, eps 1e-6", 3, 0, 1e-6},
    {Id::kForward1e8, 1.8e-8, "m/rad", "finite-difference table, eps 1e-8", 3, 0, 1e-8},
    {Id::kForward1e10, 1.6e-6, "m/rad", "finite-difference table, eps 1e-10", 3, 0, 1e-10},
    {Id::kForward1e12, 1.7e-4, "m/rad", "finite-difference table, eps 1e-12", 3, 0, 1e-12},
    {Id::kForwardValleyEps, 1e-8, "rad", "the bottom of the valley sits near eps = 1e-8", 10},
    {Id::kRank, 5, "rank", "five joints: the 6 x 5 Jacobian has rank five", 0},
    {Id::kIkTargets, 200, "targets", "IK table: n = 200 trials", 0},
    {Id::kIkSolved, 198, "targets", "IK table: targets solved 198", 0, 3},
    {Id::kIkMedianIterations, 16, "iterations", "IK table: median iterations 16", 1.3},
    {Id::kIkMedianResidual, 0.05e-3, "m", "IK table: median residual 0.05 mm", 1.5},
    {Id::kIkBelowFloor, 49, "targets", "IK table: targets that were below the floor 49", 0.25, 3},
    {Id::kSettleTrials, 198, "poses", "settle table: n = 198 trials", 0},
    {Id::kFreePoses, 145, "poses", "settle table: settled in free space, 145 poses", 0.1, 3},
    {Id::kFreeMedian, 0.22e-3, "m", "settle table: free space, median gap 0.22 mm", 1.3},
    {Id::kFreeWorst, 0.54e-3, "m", "settle table: free space, worst gap 0.54 mm", 1.3},
    {Id::kFloorPoses, 53, "poses", "settle table: settled touching the floor, 53 poses", 0.1, 3},
    {Id::kFloorMedian, 86.3e-3, "m", "settle table: touching the floor, median gap 86.3 mm", 1.3},
    {Id::kFloorWorst, 237.7e-3, "m", "settle table: touching the floor, worst gap 237.7 mm", 1.3},
    {Id::kKpModel, 998.22, "N m/rad", "the model's servo gain", 0},
    {Id::kKpStiff, 4000, "N m/rad", "raising kp to 4000", 0},
    // The lesson gives the direction only: we ask the free-space median to shrink by 30 % at least,
    // and the contact median to stay within 25 % of where it was.
    {Id::kKpFreeChange, -0.3, "fraction", "a stiffer servo shrinks the free-space gap", 0},
    {Id::kKpContactChange, 0, "fraction", "the contact gap does not shrink", 0.25},
    // Rounding against rounding (a few units of 1e-16 m on either side) counts as agreement.
    {Id::kRoundingLevel, 1e-15, "m", "the error ladder: geometry is rounding", 0},
};

}  // namespace

const LessonFigure& lesson_figure(LessonFigureId id) {
  for (const auto& f : kFigures)
    if (f.id == id) return f;
  throw std::logic_error("lesson figure missing from the table");
}

std::vector<LessonFigure> lesson_forward_column() {
  std::vector<LessonFigure> out;
  for (Id id : {Id::kForward1e2, Id::kForward1e4, Id::kForward1e6, Id::kForward1e8, Id::kForward1e10, Id::kForward1e12})
    out.push_back(lesson_figure(id));
  return out;
}

std::vector<double> lesson_eps() {
  std::vector<double> out;
  for (const auto& f : lesson_forward_column()) out.push_back(f.at);
  return out;
}

namespace {
using Id = LessonFigureId;
double fig(Id id) { return lesson_figure(id).value; }
std::string sci(double v, int digits = 2) { return format_sci(v, digits); }
std::string count_of(int a, int b) { return std::to_string(a) + " of " + std::to_string(b); }
}  // namespace

const char* to_string(LessonRule rule) {
  switch (rule) {
    case LessonRule::kNone: return "none";
    case LessonRule::kFactor: return "within a factor";
    case LessonRule::kRounding: return "under the rounding level";
    case LessonRule::kCount: return "count within";
    case LessonRule::kShare: return "share within";
    case LessonRule::kDecade: return "within a factor, log scale";
    case LessonRule::kAtMost: return "at most";
    case LessonRule::kWithin: return "within";
    case LessonRule::kSpread: return "within our spread";
  }
  return "?";
}

std::string metres(double v) {
  if (!std::isfinite(v)) return "-";
  if (v == 0) return "0 m (bit-identical)";
  const double a = std::abs(v);
  if (a >= 1) return format_number("%.3f m", v);
  if (a >= 1e-5) return format_number("%.3g mm", v * 1e3);
  return sci(v) + " m";
}

// Agreement of two positive figures within a factor.
LessonRow compare(std::string quantity, double lesson, double ours, double factor, std::string lesson_text,
                  std::string ours_text) {
  const bool agree = lesson > 0 && ours > 0 && std::max(lesson / ours, ours / lesson) <= factor;
  return {std::move(quantity), lesson_text.empty() ? metres(lesson) : lesson_text,
          ours_text.empty() ? metres(ours) : ours_text, true, agree, LessonRule::kFactor, lesson, ours, factor};
}
LessonRow ours_only(std::string quantity, std::string ours, std::string lesson) {
  return {std::move(quantity), std::move(lesson), std::move(ours), false, true};
}
LessonRow count_row(std::string quantity, int lesson, int ours, int tolerance) {
  return {std::move(quantity), std::to_string(lesson), std::to_string(ours), true, std::abs(lesson - ours) <= tolerance,
          LessonRule::kCount, static_cast<double>(lesson), static_cast<double>(ours), static_cast<double>(tolerance)};
}

// A figure of ours against the lesson's, agreeing within the table's factor.
LessonRow compare_to(std::string quantity, LessonFigureId id, double ours, std::string lesson_text,
                     std::string ours_text) {
  const auto& f = lesson_figure(id);
  return compare(std::move(quantity), f.value, ours, f.tolerance, std::move(lesson_text), std::move(ours_text));
}

// A count against the lesson's share ("145 of 198"), within the table's fraction of the count the
// share predicts for our sample, and at least its min_count.
LessonRow share_of(std::string quantity, LessonFigureId id, LessonFigureId of, int ours, int ours_of) {
  const auto& f = lesson_figure(id);
  const int lesson = static_cast<int>(f.value), lesson_of = static_cast<int>(fig(of));
  const int expected = static_cast<int>(std::lround(static_cast<double>(lesson) * ours_of / lesson_of));
  const int tolerance = std::max(f.min_count, static_cast<int>(expected * f.tolerance + 1e-9));
  return {std::move(quantity), count_of(lesson, lesson_of), count_of(ours, ours_of), true,
          std::abs(ours - expected) <= tolerance, LessonRule::kShare, static_cast<double>(expected),
          static_cast<double>(ours), static_cast<double>(tolerance)};
}

// Two rounding-level gaps: ours under the rounding level agrees with the lesson's.
LessonRow rounding_to(std::string quantity, LessonFigureId id, double ours, std::string lesson_text,
                      std::string ours_text) {
  LessonRow r = compare_to(std::move(quantity), id, ours, std::move(lesson_text), std::move(ours_text));
  r.rule = LessonRule::kRounding;
  r.tolerance = fig(Id::kRoundingLevel);
  r.agree = ours <= r.tolerance;
  return r;
}

// ---- our spread over seeds ----------------------------------------------------------------------

namespace {
// The p-quantile of sorted values, linear between order statistics (position p * (n - 1)).
double quantile(const std::vector<double>& sorted, double p) {
  const double at = p * static_cast<double>(sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(at));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}
}  // namespace

Spread spread_of(std::vector<double> values, std::string unit) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) throw std::invalid_argument("spread_of: no finite value");
  std::sort(values.begin(), values.end());
  return {static_cast<int>(values.size()), quantile(values, 0.5), quantile(values, 0.1), quantile(values, 0.9),
          std::move(unit)};
}

bool within_spread(const Spread& s, double low, double high) { return low <= s.p90 && high >= s.p10; }

std::string verdict_of(const LessonRow& r) {
  if (r.by_design) return kByDesign;
  if (r.spread && r.rule == LessonRule::kSpread) return within_spread(*r.spread, r.lesson_low, r.lesson_high) ? kWithinSpread : kOutsideSpread;
  if (!r.compared) return "";
  return r.agree ? "agrees" : "differs";
}

LessonRow with_spread(LessonRow row, double low, double high, const std::vector<double>& per_seed, std::string unit) {
  bool any = false;
  for (double v : per_seed) any = any || std::isfinite(v);
  if (!any) return row;  // no seed measured it (e.g. no floor contact at all): the row's own rule
  row.spread = spread_of(per_seed, std::move(unit));
  row.lesson_low = low;
  row.lesson_high = high;
  if (!std::isnan(low) && !std::isnan(high)) {  // NaN: the lesson gives no figure, ours alone
    row.compared = true;
    row.rule = LessonRule::kSpread;
    row.agree = within_spread(*row.spread, low, high);
  }
  return row;
}

LessonRow by_design(LessonRow row, std::string why) {
  row.by_design = true;
  row.compared = true;
  row.agree = false;
  row.why = std::move(why);
  return row;
}

std::string spread_text(const Spread& s) {
  auto one = [&](double v) {
    if (s.unit == "m") return metres(v);
    if (s.unit == "share") return format_number("%.0f %%", 100 * v);
    if (s.unit == "fraction") return format_number("%+.0f %%", 100 * v);
    return format_g(v);
  };
  return one(s.p10) + " to " + one(s.p90) + " (median " + one(s.median) + ", " + std::to_string(s.seeds) +
         (s.seeds == 1 ? " seed)" : " seeds)");
}

}  // namespace armkin::experiments
