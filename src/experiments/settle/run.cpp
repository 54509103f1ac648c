// The settle and kp-sweep runs: IK solutions commanded to MuJoCo's servos, the gap measured (one
// session of solutions, run at each gain).
#include "armkin/experiments/settle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "armkin/dynamics.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/ik.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/physics.hpp"
#include "armkin/stats.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {
constexpr EnumName<PoseGroup> kPoseGroupNames[] = {{PoseGroup::kFree, "free"}, {PoseGroup::kFloor, "floor"},
                                                   {PoseGroup::kSelf, "self"}, {PoseGroup::kUnsettled, "unsettled"},
                                                   {PoseGroup::kUnsolved, "unsolved"}};
}  // namespace

const char* to_string(PoseGroup g) { return name_of(kPoseGroupNames, g); }
const char* to_string(SettleStart s) { return name_of(kSettleStartNames, s); }
SettleStart parse_settle_start(const std::string& name) {
  return parse_name(kSettleStartNames, name, "start", "starts");
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxSeconds = 3600;  // beyond an hour of simulated time a typo is likelier than intent

void check_common(int targets, double seconds) {
  check_count("{targets}"_marks, targets, kMaxSettleTargets);
  if (!std::isfinite(seconds) || seconds <= 0 || seconds > kMaxSeconds)
    throw ParamError("{seconds} must be a finite number in (0, 3600], got "_marks + number_text(seconds));
}

void check_kp(double kp, const std::string& flag) {
  if (!std::isfinite(kp) || kp <= 0)
    throw ParamError(flag + ": every gain must be a finite number > 0, got " + number_text(kp));
}

void check_speed(double v) {
  if (!std::isfinite(v) || v <= 0)
    throw ParamError("{unsettled_speed} must be a finite number > 0 (m/s), got "_marks + number_text(v));
}

GroupStats stats_of(const std::vector<double>& gaps, const std::vector<double>& sags) {
  return {static_cast<int>(gaps.size()), gaps.empty() ? kNaN : median(gaps), gaps.empty() ? kNaN : max_of(gaps),
          sags.empty() ? kNaN : median(sags)};
}

// The model, its servos, one reusable mjData, and the IK solutions of the targets: everything
// that does not change from one kp to the next.
struct Session {
  mj::Arm arm;
  mj::Servos servos;
  std::unique_ptr<mj::SettleWorkspace> ws;
  std::vector<PoseRecord> poses;  // target, q_cmd, solved
  int solved = 0;
};

void make_targets(Session& s, int n, uint64_t seed, IkMethod method) {
  s.poses = settle_targets(s.arm.chain, n, seed, method);
  s.solved = 0;
  for (const PoseRecord& p : s.poses) s.solved += p.solved;
}

Session open_session(const std::string& model, const ChainSpec& spec, const std::string& floor, int targets,
                     uint64_t seed, IkMethod method) {
  Session s;
  s.arm = mj::load_arm(model, spec, {mj::ModelUse::kPhysics});
  s.servos = mj::find_servos(s.arm.model.get(), s.arm.chain);
  s.ws = std::make_unique<mj::SettleWorkspace>(s.arm.model.get(), s.arm.chain, floor);
  if (s.ws->floor_id < 0) throw InputError("the model has no geom named '" + floor + "' (the floor of the contact test)");
  make_targets(s, targets, seed, method);
  return s;
}

// How a run is set up, besides the session's kp.
struct RunSetup {
  double seconds = 2;
  bool gravity_comp = false;
  bool compensate = false;
  double unsettled_speed = kUnsettledSpeed;
  uint64_t seed = 1;
  SettleStart start = SettleStart::kHome;
  IkMethod method = IkMethod::kDefault;
};

// Runs every solved pose through the native MuJoCo at the session's current kp.
SettleResult run_physics(Session& s, const RunSetup& setup) {
  const double seconds = setup.seconds;
  const bool gravity_comp = setup.gravity_comp;
  const mjModel_* m = s.arm.model.get();
  const Chain& chain = s.arm.chain;
  SettleResult r;
  r.run = run_info(s.arm.model_path, chain, RunInfo::Items::kTargets, static_cast<int>(s.poses.size()),
                   setup.seed);
  r.engine = "mujoco " + mj::version();
  r.kp = s.servos.kp.front();
  r.seconds = seconds;
  r.gravity_comp = gravity_comp;
  r.compensate = setup.compensate;
  r.start = setup.start;
  r.method = setup.method;
  r.unsettled_speed = setup.unsettled_speed;
  r.solved = s.solved;
  r.poses = s.poses;

  mj::SettleOptions options;
  options.seconds = seconds;
  options.gravity_comp = gravity_comp;
  options.start_at_command = setup.start == SettleStart::kSolution;
  mj::SettleOutcome out;
  mj::StandingError se, ours;
  DynamicsWorkspace dyn(chain);
  FkWorkspace fk(chain);
  std::vector<double> tau(chain.dof()), ctrl(chain.dof());
  std::vector<unsigned char> clipped;
  for (PoseRecord& p : r.poses) {
    if (!p.solved) continue;
    gravity_torques(chain, dyn, p.q_cmd.data(), tau.data());
    if (setup.compensate) {
      if (mj::compensate_servos(m, chain, s.servos, p.q_cmd.data(), tau.data(), ctrl.data(), clipped)) {
        r.clipped_poses.push_back(p.index);
        for (int c = 0; c < chain.dof(); ++c)
          if (clipped[c]) p.clipped.push_back(chain.coord_names()[c]);
      }
      options.ctrl = ctrl.data();
    }
    mj::settle(m, chain, s.servos, p.q_cmd.data(), options, *s.ws, out);
    forward_kinematics_end(chain, p.q_cmd.data(), fk);
    p.sag_m = norm(sub(out.p_WE, fk.p_WE));
    p.p_WE = out.p_WE;
    p.q_end = out.q;
    p.speed = out.speed;
    p.floor_contact = out.floor_contact;
    p.self_contact = out.self_contacts > 0;
    p.deepest_m = out.deepest_m;
    r.steps = out.steps;
    if (out.warnings > 0 && r.first_warning.empty()) r.first_warning = out.first_warning;
    r.warnings += out.warnings;
    mj::predict_standing_error(m, chain, s.servos, p.q_cmd.data(), *s.ws, se);
    mj::predict_standing_error(chain, s.servos, p.q_cmd.data(), tau.data(), *s.ws, ours);
    // The prediction is the gravity sag; with the feed-forward or the compensated command there
    // is none to predict.
    const bool cancelled = gravity_comp || setup.compensate;
    p.predicted_m = cancelled ? -1.0 : se.gap_m;
    p.predicted_ours_m = cancelled ? -1.0 : ours.gap_m;
    p.friction_band_m = se.friction_band_m;
    p.gravity_gap_nm = 0;
    for (int c = 0; c < chain.dof(); ++c) p.gravity_gap_nm = std::max(p.gravity_gap_nm, std::abs(tau[c] - se.gravity[c]));
    r.gravity_ours_vs_mujoco_nm = std::max(r.gravity_ours_vs_mujoco_nm, p.gravity_gap_nm);
  }
  summarize_settle(r);
  return r;
}

}  // namespace

// The IK experiment's targets (make_ik_targets: FK of random q within the limits, seeded), each
// solved by method's preset with the IK experiment's per-target seed, so that `armkin ik
// --targets N --seed S --method M` and `armkin settle --method M` command the same solutions. The
// solution commanded is the solver's, not the sample the target came from.
std::vector<PoseRecord> settle_targets(const Chain& chain, int n, uint64_t seed, IkMethod method) {
  const std::vector<Vec3> targets = make_ik_targets(chain, n, seed);
  IkWorkspace ik_ws(chain);
  IkResult ik;
  std::vector<PoseRecord> poses(n);
  for (int k = 0; k < n; ++k) {
    PoseRecord& p = poses[k];
    p.index = k;
    p.target = targets[k];
    IkTarget target;
    target.p_WE = targets[k];
    IkOptions options = IkOptions::preset(method);
    options.seed = target_seed(seed, k);
    solve_ik(chain, target, nullptr, options, ik_ws, ik);
    p.solved = ik.status == IkStatus::kSolved;
    p.q_cmd = ik.q;
  }
  return poses;
}

void summarize_settle(SettleResult& r) {
  std::vector<double> free, floor, self, ratio, predicted, band, ratio_ours, predicted_ours;
  std::vector<double> free_sag, floor_sag, self_sag;
  r.unsettled = 0;
  r.solved = 0;
  for (PoseRecord& p : r.poses) {
    if (!p.solved) {
      p.group = PoseGroup::kUnsolved;
      p.gap_m = kNaN;
      continue;
    }
    ++r.solved;
    p.gap_m = norm(sub(p.target, p.p_WE));
    if (!(p.speed <= r.unsettled_speed)) {
      p.group = PoseGroup::kUnsettled;
      ++r.unsettled;
    } else if (p.floor_contact) {
      p.group = PoseGroup::kFloor;
      floor.push_back(p.gap_m);
      floor_sag.push_back(p.sag_m);
    } else if (p.self_contact) {
      p.group = PoseGroup::kSelf;
      self.push_back(p.gap_m);
      self_sag.push_back(p.sag_m);
    } else {
      p.group = PoseGroup::kFree;
      free.push_back(p.gap_m);
      free_sag.push_back(p.sag_m);
      if (p.predicted_m >= 0 && p.gap_m > 0) {
        ratio.push_back(p.predicted_m / p.gap_m);
        predicted.push_back(p.predicted_m);
      }
      if (p.predicted_ours_m >= 0 && p.gap_m > 0) {
        ratio_ours.push_back(p.predicted_ours_m / p.gap_m);
        predicted_ours.push_back(p.predicted_ours_m);
      }
      if (p.friction_band_m >= 0) band.push_back(p.friction_band_m);
    }
  }
  r.free = stats_of(free, free_sag);
  r.contact = stats_of(floor, floor_sag);
  r.self_contact = stats_of(self, self_sag);
  r.predicted_over_measured = ratio.empty() ? kNaN : median(ratio);
  r.predicted_median_m = predicted.empty() ? kNaN : median(predicted);
  r.predicted_ours_over_measured = ratio_ours.empty() ? kNaN : median(ratio_ours);
  r.predicted_ours_median_m = predicted_ours.empty() ? kNaN : median(predicted_ours);
  r.friction_band_median_m = band.empty() ? kNaN : median(band);
}

SettleResult run_settle(const SettleConfig& config) {
  check_common(config.targets, config.seconds);
  if (config.kp) check_kp(*config.kp, "{kp}"_marks);
  check_speed(config.unsettled_speed);
  Session s = open_session(config.model, config.chain, config.floor, config.targets, config.seed, config.method);
  // The run owns its model, so the gain is set in place; the file on disk is untouched.
  if (config.kp) mj::set_servo_kp(s.arm.model.get(), s.servos, *config.kp);
  if (config.compensate && config.gravity_comp)
    throw ParamError("{compensate} and {gravity_comp} both cancel gravity (a servo command, an ideal force); pick one"_marks);
  return run_physics(s, {config.seconds, config.gravity_comp, config.compensate, config.unsettled_speed, config.seed,
                         config.start, config.method});
}

KpSweepResult run_kp_sweep(const KpSweepConfig& config) {
  check_common(config.targets, config.seconds);
  if (config.kp_list.empty()) throw ParamError("{kp_list} needs at least one kp"_marks);
  check_count("{kp_list} (the number of gains)"_marks, static_cast<long long>(config.kp_list.size()), kMaxKpList);
  for (double kp : config.kp_list) check_kp(kp, "{kp_list}"_marks);
  check_speed(config.unsettled_speed);
  Session s = open_session(config.model, config.chain, "floor", config.targets, config.seed, config.method);
  KpSweepResult out;
  out.run = run_info(s.arm.model_path, s.arm.chain, RunInfo::Items::kTargets, config.targets, config.seed);
  out.engine = "mujoco " + mj::version();
  out.seconds = config.seconds;
  out.gravity_comp = config.gravity_comp;
  out.start = config.start;
  out.method = config.method;
  const RunSetup setup{config.seconds, config.gravity_comp, false, config.unsettled_speed, config.seed, config.start,
                       config.method};
  for (double kp : config.kp_list) {
    mj::set_servo_kp(s.arm.model.get(), s.servos, kp);
    const SettleResult r = run_physics(s, setup);
    out.rows.push_back({kp, r.free, r.contact, r.self_contact.poses, r.unsettled, r.predicted_over_measured});
  }
  return out;
}

}  // namespace armkin::experiments
