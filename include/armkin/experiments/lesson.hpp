// The lesson's published figures ("Your kinematics meets theirs", /work/shared/lesson), in one
// table. `armkin lesson` (its comparison rows and the report), the error ladder (`armkin ladder`
// and the report's ladder) and `armkin eps-sweep` all read them here, by name.
#pragma once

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

}  // namespace armkin::experiments
