// The IK experiments: one target, the lesson's batch of targets made by FK of random angles,
// and the same batch solved by Orocos KDL beside armkin.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include <nlohmann/json_fwd.hpp>

#include "armkin/experiments/run_info.hpp"
#include "armkin/ik.hpp"
#include "armkin/spatial.hpp"

namespace armkin::experiments {

// The lesson's targets: FK of n random angles within the limits, drawn from Rng(seed). q_source
// (n x dof), when given, receives the angles each target was made from.
std::vector<Vec3> make_ik_targets(const Chain& chain, int n, uint64_t seed,
                                  std::vector<double>* q_source = nullptr);

// The solver seed of target k of a batch: deterministic, different for every target.
uint64_t target_seed(uint64_t seed, int k);

struct IkDirection {
  int axis = 2;       // end-frame axis: 0 = x, 1 = y, 2 = z
  Vec3 direction_W{};  // nonzero; normalised by the solver
};

// The largest |coordinate| of an --target, m: beyond it the residual's square would overflow
// long before a reachable target comes into question.
inline constexpr double kMaxTargetM = 1e6;

struct IkSingleConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  Vec3 target{};                         // p_WE, m
  std::optional<IkDirection> direction;  // 5 rows instead of 3
  std::vector<double> from;              // empty: the solver's seeds; else dof values in limits
  IkMethod method = IkMethod::kDefault;
  bool usable = false;                   // reject solutions that penetrate the floor
  std::string floor = "floor";
  uint64_t seed = 1;
};

struct IkSingleResult {
  RunInfo run;  // model, end frame, joints, one target, the solver's seed
  IkMethod method = IkMethod::kDefault;
  IkOptions options;
  IkTarget target;
  IkResult ik;
  Vec3 p_WE{};               // FK of the returned q
  Vec3 axis_W{};             // with a direction: the end-frame axis at the returned q
  bool usable_checked = false;
  bool below_floor = false;  // target z below the floor plane: no usable solution exists
  int floor_contacts = 0;    // penetrating arm-floor contacts at the returned q (with --usable)
  double deepest_m = 0;
};

// Throws InputError for a non-finite target or direction, a zero direction, an axis outside
// 0..2, a --from of the wrong length or outside the limits (naming the joint and its range).
IkSingleResult run_ik_single(const IkSingleConfig& config);

// A batch of targets (make_ik_targets): what the lesson's batch and --compare-kdl share.
struct IkTargetsConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  int targets = 200;
  uint64_t seed = 1;
};

struct IkBatchConfig : IkTargetsConfig {
  IkMethod method = IkMethod::kDefault;
  bool usable = false;
  std::string floor = "floor";
  std::optional<double> lambda;  // dls: the damping instead of the preset's (the lesson's lambda row)
};

struct IkBatchResult {
  RunInfo run;  // model, end frame, joints, targets, seed
  IkMethod method = IkMethod::kDefault;
  double tolerance_m = 0;
  int solved = 0;                 // reachable: solved within tolerance, within limits
  double median_iterations = 0;   // over solved targets
  double median_residual_m = 0;   // over solved targets
  double worst_residual_m = 0;    // over solved targets; NaN when none was solved
  int below_floor = 0;            // targets with end-frame z below the floor plane (z < 0)
  bool usable_checked = false;
  int usable = 0;                 // targets with a solution that penetrates nothing
  int rejected = 0;               // solutions the floor check turned down
  double median_time_us = 0;      // wall time per target (not deterministic; JSON only with --timing)
  // Per target, in order (for histograms and for the settle experiment).
  std::vector<Vec3> target;
  std::vector<IkStatus> status;
  std::vector<int> iterations;
  std::vector<double> residual_m;
  std::vector<std::vector<double>> q;       // the solution (or closest point) of each target
  std::vector<unsigned char> is_below_floor;
  std::vector<unsigned char> is_usable;     // with usable_checked
};

IkBatchResult run_ik_batch(const IkBatchConfig& config);

// --compare-kdl: armkin and Orocos KDL on the same targets.
using IkCompareConfig = IkTargetsConfig;

struct IkSolverRow {
  std::string solver;     // e.g. "armkin default", "KDL LMA (position weights)"
  std::string task;       // "position" or "pose"
  std::string seed;       // how the solver was seeded
  double tolerance = 0;   // m (and rad for a pose)
  int targets = 0;
  int solved = 0;         // within tolerance and within the joint limits, re-measured by armkin FK
  double median_time_us = 0;
  double median_residual_m = 0;  // over solved targets
};

struct IkCompareResult {
  RunInfo run;  // model, end frame, joints, targets, seed
  std::vector<IkSolverRow> rows;
};

// Throws InputError when armkin was built without KDL.
IkCompareResult run_ik_compare_kdl(const IkCompareConfig& config);

// ik as one experiment: its three modes in one Config. With target, one target; else with
// compare_kdl, the batch beside KDL; else the lesson's batch.
struct IkConfig {
  std::string model;
  ChainSpec chain;
  std::optional<Vec3> target;  // one target p_WE, m
  std::optional<IkDirection> direction;
  std::optional<std::vector<double>> from;  // the one target's first seed
  IkMethod method = IkMethod::kDefault;
  bool usable = false;
  int targets = 200;  // the batch's
  uint64_t seed = 1;
  bool compare_kdl = false;
  bool timing = false;  // the batch's wall-clock median in the JSON (not deterministic)
};
enum class IkMode { kSingle, kBatch, kCompareKdl };
IkMode ik_mode(const IkConfig& c);  // ParamError for options of another mode
IkSingleConfig ik_single_config(const IkConfig& c);
IkBatchConfig ik_batch_config(const IkConfig& c);
IkCompareConfig ik_compare_config(const IkConfig& c);

// The result of the mode the config chose (the others left empty).
struct IkRunResult {
  IkMode mode = IkMode::kBatch;
  IkSingleResult single;
  IkBatchResult batch;
  IkCompareResult compare;
};
IkRunResult run_ik(const IkConfig& c);

// The JSON --json prints: the mode's result (timing: the batch's median time).
nlohmann::json to_json(const IkSingleResult& r);
// per_target: the per-target arrays; timing: the median time (not deterministic).
nlohmann::json to_json(const IkBatchResult& r, bool per_target = true, bool timing = false);
nlohmann::json to_json(const IkCompareResult& r, bool timing = false);
template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp
const Spec<IkConfig, IkRunResult>& ik_spec();  // src/experiments/ik/spec.cpp

}  // namespace armkin::experiments
