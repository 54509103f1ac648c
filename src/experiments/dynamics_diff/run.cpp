// dynamics-diff's run: armkin's inverse dynamics against mj_rne over random poses.
#include "armkin/experiments/dynamics_diff.hpp"

#include <algorithm>
#include <cmath>

#include "armkin/dynamics.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/reference.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"

namespace armkin::experiments {

namespace {
// The largest |a - b| and that over max(1 N m, the largest |b|).
std::pair<double, double> torque_gap(const std::vector<double>& a, const std::vector<double>& b) {
  double gap = 0, scale = kTorqueScaleFloor;
  for (size_t i = 0; i < a.size(); ++i) {
    gap = std::max(gap, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return {gap, gap / scale};
}

void keep_worst(const std::pair<double, double>& g, int pose, double& abs, int& abs_pose, double& rel, int& rel_pose) {
  if (g.first > abs || abs_pose < 0) {
    abs = g.first;
    abs_pose = pose;
  }
  if (g.second > rel || rel_pose < 0) {
    rel = g.second;
    rel_pose = pose;
  }
}
}  // namespace

DynamicsDiffResult run_dynamics_diff(const DynamicsDiffConfig& config) {
  check_count("{poses}"_marks, config.poses, kMaxPoses);
  ReferenceArm arm = load_reference_arm(config.model, config.chain);
  const Chain& chain = arm.chain;
  DynamicsDiffResult r;
  r.run = run_info(arm.model_path, chain, RunInfo::Items::kPoses, config.poses, config.seed);
  r.mujoco_version = arm.mujoco_version;
  r.notes = arm.notes;

  // Every pose and motion first, then both answers pose by pose.
  const int n = chain.dof();
  Rng rng(config.seed);
  const size_t total = static_cast<size_t>(config.poses) * n;
  std::vector<double> qs(total), qds(total), qdds(total);
  for (int k = 0; k < config.poses; ++k) {
    const size_t at = static_cast<size_t>(k) * n;
    sample_q(chain, rng, qs.data() + at);
    for (int c = 0; c < n; ++c) {
      const bool slide = chain.joints()[chain.coord_joint()[c]].type == JointType::kSlide;
      const double speed = slide ? kSlideSpeed : kHingeSpeed, accel = slide ? kSlideAccel : kHingeAccel;
      qds[at + c] = rng.uniform(-speed, speed);
      qdds[at + c] = rng.uniform(-accel, accel);
    }
  }
  DynamicsWorkspace ws(chain);
  std::vector<double> ours(n), theirs(n);
  for (int k = 0; k < config.poses; ++k) {
    const size_t at = static_cast<size_t>(k) * n;
    gravity_torques(chain, ws, qs.data() + at, ours.data());
    mj::reference_rne(arm.model.get(), arm.data.get(), chain, qs.data() + at, nullptr, nullptr, theirs.data());
    keep_worst(torque_gap(ours, theirs), k, r.worst_gravity_nm, r.worst_gravity_pose, r.worst_gravity_relative,
               r.worst_gravity_relative_pose);
    inverse_dynamics(chain, ws, qs.data() + at, qds.data() + at, qdds.data() + at, ours.data());
    mj::reference_rne(arm.model.get(), arm.data.get(), chain, qs.data() + at, qds.data() + at, qdds.data() + at,
                      theirs.data());
    keep_worst(torque_gap(ours, theirs), k, r.worst_rne_nm, r.worst_rne_pose, r.worst_rne_relative,
               r.worst_rne_relative_pose);
  }

  // Joint by joint at the worst relative pose.
  const size_t at = static_cast<size_t>(r.worst_rne_relative_pose) * n;
  inverse_dynamics(chain, ws, qs.data() + at, qds.data() + at, qdds.data() + at, ours.data());
  mj::reference_rne(arm.model.get(), arm.data.get(), chain, qs.data() + at, qds.data() + at, qdds.data() + at,
                    theirs.data());
  double scale = kTorqueScaleFloor;
  for (double t : theirs) scale = std::max(scale, std::abs(t));
  for (int c = 0; c < n; ++c) {
    const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
    std::string body;
    for (const ChainBody& b : chain.bodies())
      if (chain.coord_joint()[c] >= b.joint_begin && chain.coord_joint()[c] < b.joint_end) body = b.name;
    r.per_body.push_back({body, j.name, ours[c], theirs[c], std::abs(ours[c] - theirs[c])});
  }
  for (auto it = r.per_body.rbegin(); it != r.per_body.rend() && r.first_divergence.empty(); ++it)
    if (!(it->gap <= kDivergenceRelative * scale)) r.first_divergence = it->body;
  return r;
}

}  // namespace armkin::experiments
