// The error ladder's rungs: geometry, finite differences, servo, contact, then gravity.
#include "armkin/experiments/ladder/rungs.hpp"

#include <limits>
#include <string>

namespace armkin::experiments {

namespace {
using Id = LessonFigureId;
double fig(Id id) { return lesson_figure(id).value; }
}  // namespace

std::vector<LadderRung> ladder_rungs(const FkDiffResult& g, const EpsSweepResult& e, const SettleResult& s) {
  return {
      {Id::kFkWorstPosition,
       {"geometry: armkin FK vs mj_kinematics", g.worst_position_m, "m",
        "fk-diff, worst end-frame gap of " + std::to_string(g.run.count) + " poses", fig(Id::kFkWorstPosition)}},
      {Id::kForward1e8,
       {"finite-difference Jacobian (forward, best step)", e.forward.worst, "m/rad",
        "eps-sweep valley bottom, worst entry of " + std::to_string(e.run.count) + " poses", fig(Id::kForward1e8)}},
      {Id::kFreeMedian,
       {"position servo settling, free space", s.free.median_gap_m, "m",
        "settle, median of " + std::to_string(s.free.poses) + " free-space poses", fig(Id::kFreeMedian)}},
      {Id::kFloorMedian,
       {"arm pressed into the floor", s.contact.median_gap_m, "m",
        "settle, median of " + std::to_string(s.contact.poses) + " floor-contact poses", fig(Id::kFloorMedian)}},
      // The lesson stops at MuJoCo's physics; armkin's own gravity torques have no figure there.
      {std::nullopt,
       {"gravity torques: ours vs MuJoCo", s.gravity_ours_vs_mujoco_nm, "N m",
        "settle, worst |ours - mj_rne| torque over " + std::to_string(s.solved) + " solved poses",
        std::numeric_limits<double>::quiet_NaN()}},
  };
}

}  // namespace armkin::experiments
