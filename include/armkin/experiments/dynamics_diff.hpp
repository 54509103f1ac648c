// dynamics-diff: armkin's inverse dynamics (armkin/dynamics.hpp) against MuJoCo's mj_rne.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/run_info.hpp"

namespace armkin::experiments {

// The random motions drawn with each pose, per coordinate: a hinge's velocity within
// +-kHingeSpeed rad/s and acceleration within +-kHingeAccel rad/s^2, a slide's within
// +-kSlideSpeed m/s and +-kSlideAccel m/s^2.
constexpr double kHingeSpeed = 3.0, kHingeAccel = 10.0, kSlideSpeed = 0.5, kSlideAccel = 2.0;
// A torque gap is relative to max(1 N m, the pose's largest |torque| by MuJoCo), and a joint's
// torque "diverges" in the per-body table above kDivergenceRelative of that.
constexpr double kTorqueScaleFloor = 1.0;
constexpr double kDivergenceRelative = 1e-11;

struct DynamicsDiffConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  int poses = 2000;
  uint64_t seed = 1;
  bool per_body = false;  // the joint-by-joint forces at the worst pose (table and JSON)
};

// One coordinate's generalized force at the worst pose, ours beside MuJoCo's.
struct JointForceGap {
  std::string body, joint;
  double ours = 0, mujoco = 0;  // N m (N for a slide)
  double gap = 0;               // |ours - mujoco|
};

struct DynamicsDiffResult {
  RunInfo run;  // model, end frame, joints, poses, seed
  std::string mujoco_version;
  std::vector<std::string> notes;  // what loading dropped (mesh files: their geoms' mass goes too)
  // Against mj_rne with qvel = qacc = 0 (the gravity torques), and with random qvel and qacc:
  // the worst absolute gap (N m) and the worst relative one, with the poses that gave them.
  double worst_gravity_nm = 0, worst_gravity_relative = 0;
  int worst_gravity_pose = -1, worst_gravity_relative_pose = -1;
  double worst_rne_nm = 0, worst_rne_relative = 0;
  int worst_rne_pose = -1, worst_rne_relative_pose = -1;
  // Joint by joint at the worst relative rne pose (chain order), and the first body where the
  // forces diverge, scanning from the end frame back as the forces are summed ("" none).
  std::vector<JointForceGap> per_body;
  std::string first_divergence;
};

DynamicsDiffResult run_dynamics_diff(const DynamicsDiffConfig& config);

// The result as the JSON object --json prints (per_body: the joint-by-joint forces at the worst
// pose), and the spec (src/experiments/dynamics_diff/spec.cpp).
nlohmann::json to_json(const DynamicsDiffResult& r, bool per_body = false);
template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp
const Spec<DynamicsDiffConfig, DynamicsDiffResult>& dynamics_diff_spec();

}  // namespace armkin::experiments
