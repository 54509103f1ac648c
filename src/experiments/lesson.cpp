#include "armkin/experiments/lesson.hpp"

#include <stdexcept>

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

}  // namespace armkin::experiments
