// The lesson's published figures ("Your kinematics meets theirs", ../shared/lesson), in one
// table, and `run_lesson`: every experiment of the lesson with the lesson's figure beside ours.
// `armkin lesson` (its comparison rows and the report), the error ladder (`armkin ladder` and the
// report's ladder) and `armkin eps-sweep` all read the figures here, by name.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/experiments/workspace.hpp"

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

// ---- the lesson, run ------------------------------------------------------------------------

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

// One experiment of the lesson.
struct LessonSection {
  std::string command;      // e.g. "ik --usable": the key in results.json
  std::string title;
  std::string explanation;  // two or three sentences
  std::vector<LessonRow> rows;
  std::string why;          // one line: why we differ, shown when a compared row disagrees
  bool show_why = false;    // show it even when every row agrees (it says what was compared)
  double seconds = 0;       // wall time of the run
  bool available = true;    // false: this build has no such experiment
  bool differs() const {
    for (const auto& r : rows)
      if (r.compared && !r.agree) return true;
    return false;
  }
  bool why_shown() const { return !why.empty() && (show_why || differs()); }
};

struct LessonConfig {
  std::string model;
  uint64_t seed = 1;
  bool quick = false;  // small counts: a few seconds in all
  // Called before each experiment (k from 1 to total), e.g. to show progress; may be empty.
  std::function<void(int k, int total, const std::string& command)> on_step;
};

struct LessonResult {
  std::string model;  // the model's path
  std::string mujoco_version;
  uint64_t seed = 1;
  bool quick = false;
  double seconds = 0;  // wall time of all the experiments
  std::vector<LessonSection> sections;  // in the lesson's order
  std::vector<LessonRow> ladder;        // the error ladder: ladder_rows' rungs, then the broken chain's

  // The experiments' own results (their tables, JSON and figures), in the order run.
  FkDiffResult fk;
  std::optional<FkDiffResult> fk_typed;  // offsets typed from the XML, unless the model refuses
  std::string fk_typed_error;            // why it refused
  BreakResult broken;
  EpsSweepResult eps;
  JacobianDiffResult jacobian;
  RankResult rank;
  IkBatchResult ik, ik_dls, ik_usable;
  WorkspaceResult workspace;
  SettleResult settle, settle_gravity_comp;
  KpSweepResult kp_sweep;
};

// The error ladder's rungs, one definition for `armkin ladder` (run_ladder) and the lesson's
// ladder: geometry, finite differences, servo, contact, each with its figure in the table; then
// the gravity torques, ours against MuJoCo's, which the lesson has no figure for (nullopt; the
// row's lesson is NaN).
struct LadderRung {
  std::optional<LessonFigureId> figure;
  LadderRow row;
};
std::vector<LadderRung> ladder_rungs(const FkDiffResult& fk, const EpsSweepResult& eps, const SettleResult& settle);

// Runs every experiment of the lesson with its defaults (or --quick counts), in the lesson's
// order. Throws what the experiments throw.
LessonResult run_lesson(const LessonConfig& config);

// results.json without the report's parts: command, seed, model, version, quick, the ladder (rung,
// lesson, ours), the experiments this build lacks, and under "experiments" each experiment's own
// JSON by command (timing: with their wall-clock figures). The pictures and the lesson's wall
// times are the report's to add (`armkin lesson`); Python's lesson() returns this.
nlohmann::json to_json(const LessonResult& r, bool timing = false);
// The pictures' note in results.json when they are not drawn (`lesson --no-render`, Python).
inline constexpr const char* kPicturesLeftOut = "left out (--no-render)";

// The lesson's parameters shared by every face (the model, seed and quick; where the report goes,
// its pictures and its wall times are the CLI's options), its config from their values, and one
// run as JSON: results.json without the pictures (what `armkin lesson --no-render --json` prints).
const ExperimentParams& lesson_params();
LessonConfig lesson_config(const Args& args);
nlohmann::json run_lesson_json(const Args& args);

}  // namespace armkin::experiments
