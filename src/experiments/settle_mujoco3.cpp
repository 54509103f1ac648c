// The settle experiment with MuJoCo 3.3.8 as the physics: the same IK targets and solutions,
// commanded to the same servos, but stepped by the Node oracle (armkin/mujoco/oracle3.hpp).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "armkin/error.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/mujoco/oracle3.hpp"

namespace armkin::experiments {

namespace {

// The position servo of each chain coordinate, from the actuator arrays MuJoCo 3 compiled: a
// joint transmission on the joint, gain kp > 0, bias (0, -kp, -kv). (The oracle does not report
// dyntype, gaintype or gear; the bias pattern is what tells a position servo apart here.)
struct Servos3 {
  std::vector<int> actuator;  // (dof)
  std::vector<double> kp;     // (dof) N m/rad
};

Servos3 find_servos3(const oracle3::ActuatorArrays& a, const Chain& chain) {
  Servos3 s;
  std::vector<std::string> missing;
  for (int c = 0; c < chain.dof(); ++c) {
    const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
    int found = -1;
    for (int u = 0; u < a.nu && found < 0; ++u) {
      const double kp = a.gainprm[3 * u];
      const bool servo = a.trntype[u] == 0 && a.trnid[2 * u] == j.mj_id && kp > 0 && a.biasprm[3 * u] == 0 &&
                         std::abs(a.biasprm[3 * u + 1] + kp) <= 1e-12 * kp;
      if (servo) found = u;
    }
    if (found < 0) {
      missing.push_back(j.name);
      continue;
    }
    s.actuator.push_back(found);
    s.kp.push_back(a.gainprm[3 * found]);
  }
  if (!missing.empty())
    throw InputError("no position actuator (joint transmission, gain kp > 0, bias 0,-kp,-kv) on joint" +
                     std::string(missing.size() > 1 ? "s " : " ") + join_names(missing) +
                     "; settle needs one on every chain joint");
  return s;
}

}  // namespace

SettleResult run_settle_mujoco3(const SettleConfig& config) {
  // Two Node calls: the arrays (for the chain, the servos and the IK targets), then every run.
  const std::string path = config.model.empty() ? mj::default_model_path() : config.model;
  const oracle3::Model model = oracle3::load(path);
  const Chain chain = extract_chain(model.arrays, config.chain);
  const Servos3 servos = find_servos3(model.actuators, chain);

  SettleResult r;
  r.run = run_info(path, chain, RunInfo::Items::kTargets, config.targets, config.seed);
  r.engine = "mujoco " + model.mujoco_version;
  r.kp = config.kp ? *config.kp : servos.kp.front();
  r.seconds = config.seconds;
  r.gravity_comp = config.gravity_comp;
  r.start = config.start;
  r.method = config.method;
  r.unsettled_speed = config.unsettled_speed;
  r.poses = settle_targets(chain, config.targets, config.seed, config.method);

  // As the native run: round(seconds / timestep) steps, at least one.
  const double steps_d = std::round(config.seconds / model.timestep);
  if (steps_d > 1e7)
    throw InputError("--seconds " + std::to_string(config.seconds) + " would take more than 1e7 steps of " +
                     std::to_string(model.timestep) + " s");
  r.steps = std::max(1, static_cast<int>(steps_d));

  // Actuators off the chain hold their joint's qpos0 (MuJoCo clamps ctrl to ctrlrange itself).
  const oracle3::ActuatorArrays& act = model.actuators;
  std::vector<double> hold(act.nu, 0.0);
  for (int u = 0; u < act.nu; ++u) {
    const int j = act.trnid[2 * u];
    const bool joint = act.trntype[u] == 0 && j >= 0 && j < model.arrays.njnt;
    if (joint && (model.arrays.jnt_type[j] == 2 || model.arrays.jnt_type[j] == 3))
      hold[u] = model.arrays.qpos0[model.arrays.jnt_qposadr[j]];
  }

  oracle3::SettleRequest request;
  std::vector<int> run_of(r.poses.size(), -1);
  for (size_t k = 0; k < r.poses.size(); ++k) {
    const PoseRecord& p = r.poses[k];
    if (!p.solved) continue;
    oracle3::SettleRun run;
    run.ctrl = hold;
    for (int c = 0; c < chain.dof(); ++c) run.ctrl[servos.actuator[c]] = p.q_cmd[c];
    run.steps = r.steps;
    if (config.start == SettleStart::kSolution) {
      // The oracle starts from this qpos at rest and runs mj_forward, as the native run does.
      run.qpos.resize(model.arrays.nq);
      chain_to_qpos(chain, model.arrays, p.q_cmd.data(), run.qpos.data());
    }
    run_of[k] = static_cast<int>(request.runs.size());
    request.runs.push_back(std::move(run));
  }
  if (config.kp) request.gain_override = oracle3::GainOverride{servos.actuator, *config.kp};
  request.gravity_comp = config.gravity_comp;
  request.floor_geom = config.floor;
  const oracle3::SettleReply reply = oracle3::settle(path, config.chain, request);

  for (size_t k = 0; k < r.poses.size(); ++k) {
    if (run_of[k] < 0) continue;
    const oracle3::SettleOutcome& out = reply.runs[run_of[k]];
    PoseRecord& p = r.poses[k];
    p.p_WE = out.p_WE;
    p.q_end = out.q;
    if (p.q_end.empty() && !out.qpos.empty())
      for (int c = 0; c < chain.dof(); ++c) p.q_end.push_back(out.qpos[chain.joints()[chain.coord_joint()[c]].qposadr]);
    p.speed = out.speed;
    p.floor_contact = out.floor_checked && out.floor_contact;
    p.self_contact = out.self_contacts > 0;
    p.deepest_m = out.deepest_m;
    p.predicted_m = -1;  // the prediction needs MuJoCo's gravity bias, not reported by the oracle
    p.friction_band_m = -1;
  }
  for (const auto& w : reply.model.warnings) {
    if (w.rfind("settle", 0) != 0) continue;
    if (r.first_warning.empty()) r.first_warning = w;
    ++r.warnings;
  }
  summarize_settle(r);
  return r;
}

}  // namespace armkin::experiments
