// Experiment 4: where the agreement stops. Command IK solutions to MuJoCo's position servos, run
// the physics, and measure the gap between the target and where the end frame settles; the kp
// sweep; and the error ladder from the geometry to contact.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/run_info.hpp"
#include "armkin/ik.hpp"
#include "armkin/spatial.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

// A pose whose end frame still moves faster than this at the end of the run has not settled,
// m/s. Free-space poses stop dead (about 1e-14 m/s after 2 s); poses pressed into the floor
// creep at 1 to 2 mm/s (MuJoCo's contacts are soft, so a steady push slips slowly), and a few
// slide at 1 to 2 cm/s. 1 cm/s counts the creeping ones as settled on the floor.
inline constexpr double kUnsettledSpeed = 1e-2;

// Where each run's physics starts. The lesson says only "command each IK solution, then run 2 s
// of physics".
enum class SettleStart {
  kHome,      // mj_resetData: the model's qpos0 at rest; the servos then pull the arm to the command
  kSolution,  // qpos = the commanded solution (other joints at qpos0), qvel = 0, mj_forward
};
const char* to_string(SettleStart s);
inline constexpr EnumName<SettleStart> kSettleStartNames[] = {{SettleStart::kHome, "home", "the model's qpos0"},
                                                              {SettleStart::kSolution, "solution", "at rest at the command"}};
// "home" or "solution"; throws InputError naming both.
SettleStart parse_settle_start(const std::string& name);

struct SettleConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  int targets = 200;  // the IK experiment's targets: FK of random q within the limits
  uint64_t seed = 1;
  double seconds = 2.0;       // simulated time per pose, s (0 < seconds <= 3600)
  std::optional<double> kp;   // the servos' position gain, N m/rad; none: as compiled
  bool gravity_comp = false;  // ideal gravity feed-forward on every step
  // Command the servo targets that make each solution the equilibrium under armkin's own gravity
  // torques (mj::compensate_servos) instead of the solution itself: only ctrl changes.
  bool compensate = false;
  double unsettled_speed = kUnsettledSpeed;  // m/s
  std::string floor = "floor";               // the floor geom's name
  SettleStart start = SettleStart::kHome;
  IkMethod method = IkMethod::kDefault;  // the solver whose solutions are commanded (its preset)
  bool per_pose = false;  // the JSON's arrays of every pose (the table: every free-space pose)
};

// Free space: no active contact of any arm geom. Floor: an arm geom touches the floor. Self: the
// arm touches only itself (a link pressed against another link). Unsettled: still moving at the
// end (whatever it touches). Unsolved: the IK solver found no solution; not commanded.
enum class PoseGroup { kFree, kFloor, kSelf, kUnsettled, kUnsolved };
const char* to_string(PoseGroup g);

// One pose. A physics backend fills target, q_cmd, p_WE, speed, the contact flags and (when it
// can) predicted_m and friction_band_m; summarize_settle does the rest.
struct PoseRecord {
  int index = 0;
  Vec3 target{};              // the IK target, m
  std::vector<double> q_cmd;  // (dof) the commanded solution, rad or m
  bool solved = true;
  Vec3 p_WE{};                // end-frame position after the run, m
  std::vector<double> q_end;  // (dof) the chain coordinates after the run; empty when the backend
                              // does not report them
  double speed = 0;           // end-frame linear speed at the end, m/s
  bool floor_contact = false;
  bool self_contact = false;
  double deepest_m = 0;       // deepest arm-floor penetration (<= 0), m
  double predicted_m = -1;    // predicted standing error |jacp g / kp|, m; < 0: not available
  double friction_band_m = -1;  // sum_c |jacp_c| frictionloss_c / kp_c, m; < 0: not available
  double predicted_ours_m = -1;  // the same prediction from armkin's gravity torques, m; < 0: none
  double gravity_gap_nm = 0;     // max_c |armkin's gravity torque - MuJoCo's bias|, N m
  double sag_m = 0;              // |p_WE - FK(q_cmd)|: the settled tool against the commanded one, m
  std::vector<std::string> clipped;  // with compensate: joints whose command ctrlrange or forcerange clipped
  // Filled by summarize_settle:
  double gap_m = 0;  // |target - p_WE|, m
  PoseGroup group = PoseGroup::kFree;
};

struct GroupStats {
  int poses = 0;
  double median_gap_m = 0;  // NaN when the group is empty
  double worst_gap_m = 0;
  double median_sag_m = 0;  // median of PoseRecord::sag_m (NaN when empty)
};

struct SettleResult {
  RunInfo run;  // model, end frame, joints, targets, seed
  std::string engine;  // "mujoco 2.2.2"
  double kp = 0;       // the servos' gain in the run (the first chain servo's), N m/rad
  double seconds = 0;
  int steps = 0;       // mj_step calls per pose
  bool gravity_comp = false;
  SettleStart start = SettleStart::kHome;
  IkMethod method = IkMethod::kDefault;
  double unsettled_speed = 0;
  int solved = 0;      // targets the IK solver solved (and so commanded)
  GroupStats free, contact, self_contact;
  int unsettled = 0;
  // Over the free-space poses: median of predicted / measured, and the medians of each (NaN
  // with gravity compensation, which cancels what the prediction predicts).
  double predicted_over_measured = 0;
  double predicted_median_m = 0;
  double friction_band_median_m = 0;
  // The same from armkin's own gravity torques (armkin/dynamics.hpp), and the worst gap between
  // those torques and MuJoCo's bias over every solved pose, N m.
  double predicted_ours_over_measured = 0;
  double predicted_ours_median_m = 0;
  double gravity_ours_vs_mujoco_nm = 0;
  bool compensate = false;
  std::vector<int> clipped_poses;  // with compensate: the poses whose command was clipped
  int warnings = 0;  // MuJoCo warnings over all runs
  std::string first_warning;
  std::vector<PoseRecord> poses;  // every target, in order
};

// Fills gap_m and group of every record and the group statistics of r (r.poses and
// r.unsettled_speed must be set). The common tail of every physics backend.
void summarize_settle(SettleResult& r);

// The IK experiment's targets and the solutions of method's preset for them (PoseRecord index,
// target, q_cmd, solved): what every physics backend commands. The same solutions as `armkin ik
// --targets N --seed S --method M`.
std::vector<PoseRecord> settle_targets(const Chain& chain, int targets, uint64_t seed,
                                       IkMethod method = IkMethod::kDefault);

// Throws InputError for targets < 1, kp not finite and > 0, seconds not finite and > 0 or above
// 3600, a model without a position servo on every chain joint (naming those that lack one), or
// a model without the floor geom.
SettleResult run_settle(const SettleConfig& config);

// ---- kp sweep -----------------------------------------------------------------------------

inline const std::vector<double> kDefaultKpList{250, 500, 998.22, 2000, 4000, 8000};

struct KpSweepConfig {
  std::string model;
  ChainSpec chain;
  int targets = 200;
  uint64_t seed = 1;
  double seconds = 2.0;
  bool gravity_comp = false;
  std::vector<double> kp_list = kDefaultKpList;  // N m/rad
  double unsettled_speed = kUnsettledSpeed;       // m/s
  SettleStart start = SettleStart::kHome;
  IkMethod method = IkMethod::kDefault;
};

struct KpRow {
  double kp = 0;
  GroupStats free, contact;
  int self_contact = 0;
  int unsettled = 0;
  double predicted_over_measured = 0;
};

struct KpSweepResult {
  RunInfo run;  // model, end frame, joints, targets, seed
  std::string engine;
  double seconds = 0;
  bool gravity_comp = false;
  SettleStart start = SettleStart::kHome;
  IkMethod method = IkMethod::kDefault;
  std::vector<KpRow> rows;  // in kp_list order
};

// The IK targets are solved once; each kp runs the same solutions. Throws as run_settle, and for
// an empty kp list.
KpSweepResult run_kp_sweep(const KpSweepConfig& config);

// ---- the error ladder ---------------------------------------------------------------------

struct LadderConfig {
  std::string model;
  ChainSpec chain;
  int fk_poses = 2000;  // fk-diff
  int fd_poses = 200;   // eps-sweep
  int targets = 200;    // settle
  uint64_t seed = 1;
  double seconds = 2.0;
  SettleStart start = SettleStart::kHome;  // of the settle rungs
  IkMethod method = IkMethod::kDefault;
};

struct LadderRow {
  std::string name;    // what is measured
  double value = 0;    // ours
  std::string unit;    // "m", "m/rad" or "N m"
  std::string source;  // which experiment, and which statistic
  double lesson = 0;   // the lesson's figure, same unit; NaN where it has none (JSON null)
};

struct LadderResult {
  RunInfo run;  // model, end frame, joints, the settle targets, seed
  std::string engine;
  SettleStart start = SettleStart::kHome;
  IkMethod method = IkMethod::kDefault;
  std::vector<LadderRow> rows;  // smallest first: geometry, finite differences, servo, contact
};

LadderResult run_ladder(const LadderConfig& config);

// The settle family's specs (src/experiments/settle/, kp_sweep/, ladder/): their fields, their
// config from a face's values, their run and their result's JSON.
// The results' JSON (src/experiments/settle/json.cpp).
nlohmann::json to_json(const SettleResult& r, bool per_pose = false);
nlohmann::json to_json(const KpSweepResult& r);
nlohmann::json to_json(const LadderResult& r);
template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp
const Spec<SettleConfig, SettleResult>& settle_spec();
const Spec<KpSweepConfig, KpSweepResult>& kp_sweep_spec();
const Spec<LadderConfig, LadderResult>& ladder_spec();

}  // namespace armkin::experiments
