// What the IK batch and --compare-kdl start from (src/experiments/ik only): the arm, the run's
// header and the targets, made the same way for both.
#pragma once

#include <vector>

#include "armkin/experiments/ik.hpp"
#include "armkin/mujoco/model.hpp"

namespace armkin::experiments {

struct TargetsRun {
  mj::Arm arm;
  RunInfo run;                   // model, end frame, joints, targets, seed
  std::vector<Vec3> targets;     // make_ik_targets(chain, config.targets, config.seed)
  std::vector<double> q_source;  // (targets x dof) the angles each target was made from
};

// Checks the count first (ParamError), then loads the arm (InputError).
TargetsRun load_targets(const IkTargetsConfig& config);

}  // namespace armkin::experiments
