// The error ladder's rungs (src/experiments/ladder/rungs.cpp): `armkin ladder` and the lesson's
// ladder read one definition.
#pragma once

#include <optional>
#include <vector>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/lesson/figures.hpp"
#include "armkin/experiments/settle.hpp"

namespace armkin::experiments {

// The error ladder's rungs, one definition for `armkin ladder` (run_ladder) and the lesson's
// ladder: geometry, finite differences, servo, contact, each with its figure in the table; then
// the gravity torques, ours against MuJoCo's, which the lesson has no figure for (nullopt; the
// row's lesson is NaN).
struct LadderRung {
  std::optional<LessonFigureId> figure;
  LadderRow row;
};
std::vector<LadderRung> ladder_rungs(const FkDiffResult& fk, const EpsSweepResult& eps, const SettleResult& settle);

}  // namespace armkin::experiments
