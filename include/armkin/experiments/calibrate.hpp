// calibrate: fit a model to measurements of the arm that was actually built, and say what the
// data can and cannot tell (docs/calibration.md).
//
// The measurements are joint readings with a measured tool point (or tool pose) per row
// (experiments/calibration_csv.hpp), or, with `simulate`, made here from a perturbed copy of the
// model. The fit is the kinematic fit of armkin/kinematic_fit.hpp with point (or pose) rows,
// restricted to the identifiable subspace: one parameter of each unidentifiable combination is
// held at its model value and the others carry the combination. Standard errors come from the
// residual.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/kinematic_fit.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

enum class CalibLevel {
  kZeros,        // the joint zero offsets
  kZerosFrames,  // also the base transform and the tool point (tool frame with pose rows)
  kLinks,        // also every fixed body offset's translation and rotation
};
inline constexpr EnumName<CalibLevel> kCalibLevelNames[] = {
    {CalibLevel::kZeros, "zeros"}, {CalibLevel::kZerosFrames, "zeros+frames"}, {CalibLevel::kLinks, "links"}};
// "zeros", "zeros+frames" or "links"; throws ParamError naming them (flag: the parameter, marked "{params}").
CalibLevel parse_calib_level(const std::string& name, const std::string& flag = "{params}"_marks);
const char* to_string(CalibLevel level);

// The parameters of a level, named for people: "shoulder_pan zero", "base x", "base rz",
// "tool x", "lower_arm y", "lower_arm rx". With pose rows the tool's rotation is fitted too.
std::vector<KinematicParam> calibration_params(const Chain& chain, CalibLevel level, bool poses);

// The options of calibrate's fit: point (or pose) rows, held to the identifiable subspace, from
// the model without a start search.
FitOptions calibration_fit_options(bool poses);

// The perturbations of --simulate, each drawn uniformly within +- the figure.
inline constexpr double kSimZeroRad = 2.0 * 3.14159265358979323846 / 180;   // hinge zeros
inline constexpr double kSimSlideZeroM = 2e-3;                             // slide zeros, m
inline constexpr double kSimLinkM = 1e-3;                                  // body translations, per axis
inline constexpr double kSimRotationRad = 0.5 * 3.14159265358979323846 / 180;  // body and base rotations
inline constexpr double kSimBaseM = 2e-3;                                  // base translation, per axis
inline constexpr double kSimToolM = 5e-3;                                  // tool point, per axis
// Simulated poses keep the tool point at least this high above the floor (z = 0).
inline constexpr double kSimFloorClearanceM = 0.02;
// The goodness-of-fit line fires above this ratio of residual to expected noise.
inline constexpr double kGoodnessRatio = 1.5;
// --expected-noise, m per axis: at least the floor below which a residual is the doubles' own
// rounding, not measurement noise (the ratio is taken against it), at most 0.1 m.
inline constexpr double kMinExpectedNoiseM = 1e-9;
inline constexpr double kMaxExpectedNoiseM = 0.1;
// The sweep's fit sizes, and the held-out figure it looks for.
inline constexpr int kSweepSizes[] = {10, 20, 40, 80};
inline constexpr double kSweepTargetM = 0.5e-3;
inline constexpr int kSweepTestPoses = 200;

// The bounds of the fields: the held-out fraction, and --simulate's rows and noise.
inline constexpr double kMaxHoldout = 0.9;
inline constexpr int kMinSimulatedPoses = 2;
inline constexpr int kMaxSimulatedPoses = 100000;
inline constexpr double kMaxSimulatedNoiseM = 0.1;

// A measured coordinate (x, y, z of the CSV) beyond this is refused: no arm reaches a kilometre,
// and 1e308 made every residual overflow.
inline constexpr double kMaxMeasuredM = 1e3;

struct CalibrateConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  std::string data;   // the CSV file (not with simulate)
  bool degrees = false;
  bool allow_out_of_range = false;
  CalibLevel params = CalibLevel::kZerosFrames;
  double holdout = 0.2;  // fraction of the rows held out of the fit, chosen by seed
  uint64_t seed = 1;
  double expected_noise_m = -1;  // real data: per-axis noise of a measured point, m; -1: not given
  // --simulate
  bool simulate = false;
  std::optional<CalibLevel> simulate_params;  // none: params
  int poses = 60;
  double noise_m = 2e-4;  // per axis, Gaussian
  bool sweep = true;      // repeat the fit for N = kSweepSizes
  // The calibrated chain as an MJCF file (none: not written), through the one writer
  // (armkin/files.hpp), loaded back before it replaces anything.
  std::optional<std::string> write_model;
};

struct CalibParam {
  std::string name;
  std::string unit;      // "m" or "rad"
  double value = 0;      // fitted, SI; the model's is 0 for every parameter
  double stderr_ = 0;    // NaN when held or not estimable
  bool identifiable = true;  // false when held or carrying an unidentifiable combination
  bool held = false;         // held at its model value
  bool has_truth = false;    // simulation
  double true_value = 0;
};

struct CalibCombination {
  std::string held;                 // the parameter held at its model value
  std::vector<std::string> carried_by;
  std::vector<double> weights;      // moving held by d and carried_by[i] by weights[i] d changes nothing
  std::string text;                 // in words: "base rz = shoulder_pan zero"
};

struct GapStats {
  int rows = 0;
  double median_m = 0, worst_m = 0;  // tool point distance
};

struct GoodnessOfFit {
  bool checked = false;           // an expected noise was given (or simulated)
  double expected_noise_m = 0;
  double residual_rms_m = 0;      // per axis, with the fitted parameters' degrees of freedom removed
  double ratio = 0;               // residual / expected
  bool fired = false;             // ratio > kGoodnessRatio
  std::string message;            // one line, marked: "{params}" (to_json spells it for the face)
};

struct SweepRow {
  int poses = 0;
  bool fitted = false;  // false: fewer poses than identifiable parameters
  double median_m = 0, worst_m = 0;  // against the truth on kSweepTestPoses test poses
};

struct CalibrateResult {
  std::string model, data;
  CalibLevel params = CalibLevel::kZerosFrames;
  bool poses = false;  // pose rows (else points)
  int rows = 0, holdout_rows = 0;  // fitted rows, held-out rows
  uint64_t seed = 0;
  int out_of_range_rows = 0;
  int rank = 0, parameter_count = 0;
  // The rank these parameters reach on well-spread poses. A fit of lower rank (rows too few or too
  // alike) names no fitted value as a finding: every parameter is then not identifiable, and
  // rank_note says so and what is needed.
  int structural_rank = 0;
  std::string rank_note;
  double condition = 0;
  std::vector<CalibParam> parameters;
  std::vector<CalibCombination> unidentifiable;
  GapStats before, after, holdout;  // before / after: fitted rows; holdout: after, held-out rows
  bool has_holdout_truth = false;
  GapStats holdout_truth, holdout_truth_before;  // simulation: against the noise-free points
  GoodnessOfFit goodness;
  // Simulation.
  bool simulated = false;
  CalibLevel simulate_params = CalibLevel::kZerosFrames;
  double noise_m = 0;
  std::vector<SweepRow> sweep;
  int poses_needed = 0;  // smallest sweep size under kSweepTargetM, 0 when none
  // The values themselves, for writing and for tests.
  Chain chain;
  KinematicParams fitted, truth;
  std::string model_name;
  int iterations = 0;
  std::string written_model;  // config.write_model, once written; "" for none
};

// Throws ParamError for what needs no model: a value out of its bounds, data and simulate both
// or neither. run_calibrate calls it first.
void check_calibrate_config(const CalibrateConfig& config);
// With config.write_model, before the fit (the spec's check, and run_calibrate's first):
// ParamError naming {write_model} for a target the one writer refuses (check_output_target: the
// model, a file it includes and the data among the inputs).
void check_calibrate_output(const CalibrateConfig& config);
// Fits and judges; with config.write_model, writes the calibrated chain (write_calibrated_mjcf)
// under a temporary name, loads it back (MuJoCo compiles it and armkin finds the same chain in
// it) and only then renames it into place: a file that does not load never replaces one.
CalibrateResult run_calibrate(const CalibrateConfig& config);

// The --json object (written_model: null for none); spell: the face's spelling of the goodness
// message's parameters (none: Python's names).
nlohmann::json to_json(const CalibrateResult& r, const ParamSpelling& spell = nullptr);
template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp
const Spec<CalibrateConfig, CalibrateResult>& calibrate_spec();  // src/experiments/calibrate/spec.cpp

}  // namespace armkin::experiments
