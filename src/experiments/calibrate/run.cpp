// calibrate's run: the rows read (or simulated), split, fitted, judged, and the sweep.
#include "armkin/experiments/calibrate.hpp"
#include "armkin/experiments/framework/field.hpp"
#include "armkin/experiments/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

#include "armkin/error.hpp"
#include "armkin/experiments/calibration_csv.hpp"
#include "armkin/files.hpp"
#include "armkin/fk.hpp"
#include "armkin/mjcf_write.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

CalibLevel parse_calib_level(const std::string& name, const std::string& flag) {
  return parse_param_name(kCalibLevelNames, name, flag, "choices");
}
const char* to_string(CalibLevel level) { return name_of(kCalibLevelNames, level); }

std::vector<KinematicParam> calibration_params(const Chain& chain, CalibLevel level, bool poses) {
  std::vector<KinematicParam> out;
  const char* axes[3] = {"x", "y", "z"};
  for (int c = 0; c < chain.dof(); ++c)
    out.push_back({ParamKind::kJointOffset, c, 0, chain.joints()[chain.coord_joint()[c]].name + " zero"});
  if (level == CalibLevel::kZeros) return out;
  for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kBaseTranslation, 0, a, std::string("base ") + axes[a]});
  for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kBaseEuler, 0, a, std::string("base r") + axes[a]});
  for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kToolTranslation, 0, a, std::string("tool ") + axes[a]});
  if (poses)  // a point has no orientation: the tool's rotation shows only in pose rows
    for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kToolEuler, 0, a, std::string("tool r") + axes[a]});
  if (level == CalibLevel::kZerosFrames) return out;
  for (int i = 0; i + 1 < chain.num_link_offsets(); ++i) {
    const std::string body = chain.link_offset(i).name;
    for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kBodyShift, i, a, body + " " + axes[a]});
    for (int a = 0; a < 3; ++a) out.push_back({ParamKind::kBodyEuler, i, a, body + " r" + axes[a]});
  }
  return out;
}

FitOptions calibration_fit_options(bool poses) {
  FitOptions o;
  o.rows = poses ? ResidualRows::kPose : ResidualRows::kPoint;
  o.hold_unidentifiable = true;
  o.search_starts = false;
  o.max_iterations = 100;
  return o;
}

namespace {

constexpr double kPi = std::numbers::pi;

double value_of(KinematicParams v, const KinematicParam& p) { return param_value(v, p); }

// The perturbation bound of a parameter in --simulate (a slide's zero in m, a hinge's in rad).
double sim_bound(const Chain& chain, const KinematicParam& p) {
  switch (p.kind) {
    case ParamKind::kJointOffset: return is_length(chain, p) ? kSimSlideZeroM : kSimZeroRad;
    case ParamKind::kBaseTranslation: return kSimBaseM;
    case ParamKind::kToolTranslation: return kSimToolM;
    case ParamKind::kBodyShift: return kSimLinkM;
    default: return kSimRotationRad;
  }
}

// A standard normal draw (Box-Muller on armkin's own uniform numbers).
double gauss(Rng& rng) {
  double u1 = rng.uniform();
  if (u1 <= 0) u1 = 0x1p-53;
  const double u2 = rng.uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
}

// Observations restricted to some rows.
PoseObservations subset(const PoseObservations& obs, const std::vector<int>& rows) {
  PoseObservations out;
  out.dof = obs.dof;
  for (int k : rows) {
    out.q.insert(out.q.end(), obs.q.begin() + static_cast<long>(k) * obs.dof, obs.q.begin() + static_cast<long>(k + 1) * obs.dof);
    out.p_WE.push_back(obs.p_WE[k]);
    out.R_WE.push_back(obs.R_WE[k]);
  }
  return out;
}

// Tool-point distances of the model `values` from the points `targets` at the rows' q.
GapStats gaps(const Chain& chain, const KinematicParams& values, const PoseObservations& obs, const std::vector<Vec3>& targets) {
  GapStats g;
  g.rows = obs.size();
  if (g.rows == 0) {  // no held-out rows: no figure (null in the JSON)
    g.median_m = g.worst_m = std::numeric_limits<double>::quiet_NaN();
    return g;
  }
  std::vector<double> d(g.rows);
  for (int k = 0; k < g.rows; ++k) {
    Vec3 p;
    Mat3 R;
    predict_pose(chain, values, obs.q.data() + static_cast<size_t>(k) * obs.dof, p, R);
    d[k] = norm(sub(p, targets[k]));
  }
  g.median_m = median(d);
  g.worst_m = max_of(d);
  return g;
}

// N usable poses: uniform within the limits, the tool point kSimFloorClearanceM above the floor.
std::vector<double> usable_poses(const Chain& chain, Rng& rng, int count) {
  const int n = chain.dof();
  std::vector<double> out, q(n);
  FkWorkspace ws(chain);
  const long budget = 1000L * count + 1000;
  for (long tries = 0; static_cast<int>(out.size()) < count * n; ++tries) {
    if (tries > budget) throw ParamError("{simulate} found fewer than "_marks + std::to_string(count) + " poses with the tool above the floor");
    sample_q(chain, rng, q.data());
    forward_kinematics(chain, q.data(), ws);
    if (ws.p_WE[2] >= kSimFloorClearanceM) out.insert(out.end(), q.begin(), q.end());
  }
  return out;
}

// Noise-free tool points and poses of the truth at qs, then the noisy measurements.
struct Simulated {
  PoseObservations measured;
  std::vector<Vec3> truth_points;
};
Simulated observe(const Chain& chain, const KinematicParams& truth, const std::vector<double>& qs, double noise, Rng& rng) {
  Simulated s;
  const int n = chain.dof();
  s.measured.dof = n;
  s.measured.q = qs;
  for (size_t k = 0; k * n < qs.size(); ++k) {
    Vec3 p;
    Mat3 R;
    predict_pose(chain, truth, qs.data() + k * n, p, R);
    s.truth_points.push_back(p);
    Vec3 m = p;
    for (int i = 0; i < 3; ++i) m[i] += noise * gauss(rng);
    s.measured.p_WE.push_back(m);
    s.measured.R_WE.push_back(R);
  }
  return s;
}

// The rank of a level on kSweepTestPoses poses spread over the joint ranges: how many parameters
// good data identifies.
int structural_rank(const Chain& chain, const std::vector<KinematicParam>& params, bool poses, uint64_t seed) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 11);
  PoseObservations obs;
  obs.dof = chain.dof();
  std::vector<double> q(chain.dof());
  for (int k = 0; k < kSweepTestPoses; ++k) {
    sample_q(chain, rng, q.data());
    obs.q.insert(obs.q.end(), q.begin(), q.end());
    obs.p_WE.push_back({0, 0, 0});
    obs.R_WE.push_back({1, 0, 0, 0, 1, 0, 0, 0, 1});
  }
  return identifiability(chain, params, obs, KinematicParams::identity(chain), calibration_fit_options(poses)).rank;
}

// Real measurements have noise: 0 (a ratio to nothing) and values under the floor (which the
// ratio raised in silence) are refused, as are NaN and values above kMaxExpectedNoiseM.
void check_expected_noise(double e) {
  if (!(e >= kMinExpectedNoiseM && e <= kMaxExpectedNoiseM))
    throw ParamError("{expected_noise} must be within ["_marks + number_text(kMinExpectedNoiseM) + ", " +
                     number_text(kMaxExpectedNoiseM) + "] m, got " + number_text(e) +
                     (e >= 0 && e < kMinExpectedNoiseM ? " (below the floor: residuals under it are rounding, not noise)" : ""));
}

std::string coefficient_text(const Chain& chain, double c, const KinematicParam& carrier, const KinematicParam& held) {
  if (std::abs(c - 1) < 1e-6) return "";
  if (std::abs(c + 1) < 1e-6) return "-";
  const std::string u_c = is_length(chain, carrier) ? "m" : "rad";
  const std::string u_h = is_length(chain, held) ? "m" : "rad";
  return format_g(c, 4) + (u_c == u_h ? " " : " " + u_c + "/" + u_h + " ");
}


// The rows of the fit and those held out of it, chosen by the seed (Fisher-Yates).
struct Split {
  std::vector<int> fit, held;
};
Split split_rows(int total, double holdout, uint64_t seed) {
  std::vector<int> order(total);
  for (int i = 0; i < total; ++i) order[i] = i;
  Rng split_rng(seed ^ 0x5851F42D4C957F2Dull);
  for (int i = total - 1; i > 0; --i) std::swap(order[i], order[static_cast<int>(split_rng.uniform() * (i + 1))]);
  const int h = static_cast<int>(std::lround(holdout * total));
  Split s{std::vector<int>(order.begin() + h, order.end()), std::vector<int>(order.begin(), order.begin() + h)};
  std::sort(s.held.begin(), s.held.end());
  std::sort(s.fit.begin(), s.fit.end());
  return s;
}

// The fit needs at least as many rows as the level has identifiable parameters.
void check_fit_rows(const Split& split, const CalibrateConfig& config, int needed) {
  if (static_cast<int>(split.fit.size()) >= needed) return;
  const size_t total = split.fit.size() + split.held.size();
  throw ParamError("the fit has " + std::to_string(split.fit.size()) + " rows (" + std::to_string(split.held.size()) +
                   " of " + std::to_string(total) + " held out) but {params} "_marks + to_string(config.params) + " has " +
                   std::to_string(needed) + " identifiable parameters; give at least " + std::to_string(needed) +
                   " rows to the fit (more rows, or a smaller {holdout})"_marks);
}

// --simulate: a perturbed copy of the model (the truth) measured at usable poses with noise.
// Only what the fitted rows can show is perturbed: a change along an unidentifiable combination
// moves no measured point, so the held parameters keep their model values.
Simulated simulate_rows(const CalibrateConfig& config, const Chain& chain, const Split& split, int total,
                        CalibrateResult& r) {
  r.simulate_params = config.simulate_params.value_or(config.params);
  r.noise_m = config.noise_m;
  const std::vector<KinematicParam> sim_params = calibration_params(chain, r.simulate_params, false);
  Rng pose_rng(config.seed * 0x9E3779B97F4A7C15ull + 1);
  const std::vector<double> qs = usable_poses(chain, pose_rng, total);
  PoseObservations geometry;
  geometry.dof = chain.dof();
  geometry.q = qs;
  geometry.p_WE.assign(total, Vec3{0, 0, 0});
  geometry.R_WE.assign(total, Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1});
  const Identifiability id = identifiability(chain, sim_params, subset(geometry, split.fit), r.truth, calibration_fit_options(false));
  Rng perturb_rng(config.seed * 0x9E3779B97F4A7C15ull + 2);
  for (int i = 0; i < static_cast<int>(sim_params.size()); ++i) {
    const double x = perturb_rng.uniform(-1, 1) * sim_bound(chain, sim_params[i]);
    if (std::find(id.held.begin(), id.held.end(), i) == id.held.end()) param_value(r.truth, sim_params[i]) = x;
  }
  Rng noise_rng(config.seed * 0x9E3779B97F4A7C15ull + 3);
  return observe(chain, r.truth, qs, config.noise_m, noise_rng);
}

// The fit's parameters and its unidentifiable combinations, in words.
void describe_fit(const Chain& chain, const std::vector<KinematicParam>& params, const FitResult& fr, bool simulated,
                  CalibrateResult& r) {
  const bool rank_deficient = fr.rank < r.structural_rank;
  if (rank_deficient)
    r.rank_note = "the fit's rank " + std::to_string(fr.rank) + " is below the " + std::to_string(r.structural_rank) +
                  " these parameters reach on poses spread over the joint ranges: its rows are too few or too alike, so "
                  "no fitted value is a finding; measure at least " + std::to_string(r.structural_rank) +
                  " rows at poses spread over every joint's range";
  std::vector<bool> carrier(params.size(), false);
  for (const auto& g : fr.unidentifiable) {
    CalibCombination c;
    c.held = params[g.held].name;
    std::string rhs;
    for (size_t i = 1; i < g.params.size(); ++i) {
      carrier[g.params[i]] = true;
      c.carried_by.push_back(params[g.params[i]].name);
      c.weights.push_back(g.weights[i]);
      const double coef = -g.weights[i];  // held + d is the same as carrier + coef d
      std::string term = coefficient_text(chain, std::abs(coef), params[g.params[i]], params[g.held]) + params[g.params[i]].name;
      rhs += rhs.empty() ? (coef < 0 ? "-" + term : term) : (coef < 0 ? " - " : " + ") + term;
    }
    c.text = c.held + " = " + (rhs.empty() ? "nothing: it moves no measured point" : rhs);
    r.unidentifiable.push_back(c);
  }
  for (size_t i = 0; i < params.size(); ++i) {
    CalibParam p;
    p.name = params[i].name;
    p.unit = is_length(chain, params[i]) ? "m" : "rad";
    p.value = value_of(r.fitted, params[i]);
    p.stderr_ = fr.standard_error[i];
    p.held = std::find(fr.held.begin(), fr.held.end(), static_cast<int>(i)) != fr.held.end();
    p.identifiable = !rank_deficient && !p.held && !carrier[i];
    if (simulated) {
      p.has_truth = true;
      p.true_value = value_of(r.truth, params[i]);
    }
    r.parameters.push_back(p);
  }
}

// Goodness of fit: the position residual per axis, with the fitted parameters' share of the
// degrees of freedom removed, against the stated noise. The message is marked ("{params}").
GoodnessOfFit goodness_of_fit(const Chain& chain, const CalibrateConfig& config, const CalibrateResult& r,
                              const FitResult& fr, const PoseObservations& fit_obs) {
  GoodnessOfFit g;
  double sse = 0;
  for (int k = 0; k < fit_obs.size(); ++k) {
    Vec3 p;
    Mat3 R;
    predict_pose(chain, r.fitted, fit_obs.q.data() + static_cast<size_t>(k) * fit_obs.dof, p, R);
    const Vec3 d = sub(p, fit_obs.p_WE[k]);
    sse += d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  }
  const int fitted = r.parameter_count - static_cast<int>(fr.held.size());
  const double dof_share = fr.residual_rows > fitted ? double(fr.residual_rows - fitted) / fr.residual_rows : 0;
  g.residual_rms_m = dof_share > 0 ? std::sqrt(sse / (3.0 * fit_obs.size() * dof_share)) : std::numeric_limits<double>::quiet_NaN();
  const double expected = config.simulate ? config.noise_m : config.expected_noise_m;
  if (expected < 0) {
    g.message = "not checked: give {expected_noise} (m per axis) to compare the residual with the measurement noise"_marks;
    return g;
  }
  if (!(dof_share > 0)) {
    g.message = "not checked: no more residual rows than fitted parameters";
    return g;
  }
  g.checked = true;
  g.expected_noise_m = expected;
  // A noise-free simulation still leaves rounding: compare with the floor at least.
  g.ratio = g.residual_rms_m / std::max(expected, kMinExpectedNoiseM);
  g.fired = g.ratio > kGoodnessRatio;
  if (!g.fired) {
    g.message = "residual " + format_fixed(g.ratio, 2) + "x the expected noise: consistent with the model and the noise";
    return g;
  }
  const std::string residual = "residual " + format_fixed(g.ratio, 1) + "x the expected noise: the model lacks parameters";
  if (config.params == CalibLevel::kLinks)
    g.message = residual + " that even {params} links has, or the noise is larger than stated"_marks;
  else
    g.message = residual + "; try {params} "_marks + (config.params == CalibLevel::kZeros ? "zeros+frames" : "links");
  return g;
}

// A fit whose figures are not finite is no result (a huge measured value made every one inf).
void check_finite(const CalibrateResult& r, const FitResult& fr) {
  bool finite = std::isfinite(r.before.worst_m) && std::isfinite(r.after.worst_m) && std::isfinite(fr.cost);
  for (const auto& p : r.parameters) finite = finite && std::isfinite(p.value);
  if (!finite)
    throw InputError("the calibration fit did not give finite values (tool-point error before " + number_text(r.before.worst_m) +
                     " m, after " + number_text(r.after.worst_m) + " m); check the data for values out of scale");
}

// How many poses are needed: the fit repeated on fresh poses of the same truth, judged on
// kSweepTestPoses other poses against the noise-free points.
void sweep_sizes(const Chain& chain, const CalibrateConfig& config, const std::vector<KinematicParam>& params,
                 CalibrateResult& r) {
  const KinematicParams model = KinematicParams::identity(chain);
  Rng test_rng(config.seed * 0x9E3779B97F4A7C15ull + 4);
  const std::vector<double> test_q = usable_poses(chain, test_rng, kSweepTestPoses);
  Rng unused(0);
  const Simulated test = observe(chain, r.truth, test_q, 0, unused);
  for (int size : kSweepSizes) {
    SweepRow row;
    row.poses = size;
    if (size >= r.structural_rank) {
      Rng rng(config.seed * 0x9E3779B97F4A7C15ull + 100 + size);
      const std::vector<double> qs = usable_poses(chain, rng, size);
      const Simulated s = observe(chain, r.truth, qs, config.noise_m, rng);
      const FitResult sf = fit_kinematic_params(chain, params, s.measured, {model}, calibration_fit_options(false));
      const GapStats g = gaps(chain, sf.values, test.measured, test.truth_points);
      row.fitted = true;
      row.median_m = g.median_m;
      row.worst_m = g.worst_m;
      if (r.poses_needed == 0 && g.median_m < kSweepTargetM) r.poses_needed = size;
    }
    r.sweep.push_back(row);
  }
}

}  // namespace

void check_calibrate_config(const CalibrateConfig& config) {
  // The fields' bounds (the faces check them as they read), for a library caller.
  check_real_bounds("holdout", config.holdout, 0.0, kMaxHoldout);
  if (config.simulate && !config.data.empty()) throw ParamError("give {data} or {simulate}, not both"_marks);
  if (!config.simulate && config.data.empty()) throw ParamError("calibrate needs {data} obs.csv (or {simulate})"_marks);
  if (config.simulate) check_int_bounds("poses", config.poses, kMinSimulatedPoses, kMaxSimulatedPoses);
  if (!std::isfinite(config.noise_m)) throw ParamError("{noise}: "_marks + number_text(config.noise_m) + " is not a finite number");
  check_real_bounds("noise", config.noise_m, 0.0, kMaxSimulatedNoiseM);
  if (config.expected_noise_m != -1) check_expected_noise(config.expected_noise_m);  // -1: not given
}

namespace {

// The files the calibrated model may replace none of: the model it was fitted from, the files it
// includes, the measurements.
std::vector<InputFile> output_inputs(const CalibrateConfig& c) {
  std::vector<InputFile> inputs = model_input_files("{model}"_marks, c.model.empty() ? mj::default_model_path() : c.model);
  if (!c.data.empty()) inputs.push_back({"{data}"_marks, c.data});
  return inputs;
}

void write_model(const CalibrateConfig& config, const CalibrateResult& r) {
  const std::string& path = *config.write_model;
  ChainSpec spec;
  spec.joints = r.chain.coord_names();
  spec.site = r.chain.end().kind == EndKind::kSite ? r.chain.end().name : kCalibratedToolSite;
  as_param([&] {
    write_output_file(path, write_calibrated_mjcf(r.chain, r.fitted, r.model_name), "{write_model}"_marks, output_inputs(config),
                      [&](const std::filesystem::path& tmp) {
                        try {
                          mj::load_arm(tmp.string(), spec, mj::ModelFileOptions{});
                        } catch (const InputError& e) {
                          throw ParamError("{write_model}: the calibrated model does not load back, so '"_marks + path + "'" +
                                           " was not written: " + e.what());
                        }
                      });
  });
}

}  // namespace

void check_calibrate_output(const CalibrateConfig& config) {
  if (config.write_model) as_param([&] { check_output_target(*config.write_model, "{write_model}"_marks, output_inputs(config)); });
}

CalibrateResult run_calibrate(const CalibrateConfig& config) {
  check_calibrate_config(config);
  check_calibrate_output(config);
  const mj::Arm arm = mj::load_arm(config.model, config.chain);
  const Chain& chain = arm.chain;
  CalibrateResult r;
  r.model = arm.model_path;
  r.model_name = std::filesystem::path(arm.model_path).stem().string();
  r.chain = chain;
  r.params = config.params;
  r.seed = config.seed;
  r.simulated = config.simulate;

  // The rows: read, or simulated once the split is known.
  PoseObservations all;
  if (!config.simulate) {
    const CalibrationData d = read_calibration_csv(config.data, chain, {config.degrees, config.allow_out_of_range});
    all = d.obs;
    r.poses = d.poses;
    r.out_of_range_rows = d.out_of_range_rows;
    r.data = config.data;
  }
  const int total = config.simulate ? config.poses : all.size();
  const Split split = split_rows(total, config.holdout, config.seed);
  const std::vector<KinematicParam> params = calibration_params(chain, config.params, r.poses);
  r.structural_rank = structural_rank(chain, params, r.poses, config.seed);
  check_fit_rows(split, config, r.structural_rank);

  std::vector<Vec3> truth_points;
  r.truth = KinematicParams::identity(chain);
  if (config.simulate) {
    Simulated s = simulate_rows(config, chain, split, total, r);
    all = std::move(s.measured);
    truth_points = std::move(s.truth_points);
  }

  const PoseObservations fit_obs = subset(all, split.fit), held_obs = subset(all, split.held);
  const KinematicParams model = KinematicParams::identity(chain);
  const FitResult fr = fit_kinematic_params(chain, params, fit_obs, {model}, calibration_fit_options(r.poses));
  r.fitted = fr.values;
  r.rows = static_cast<int>(split.fit.size());
  r.holdout_rows = static_cast<int>(split.held.size());
  r.rank = fr.rank;
  r.parameter_count = static_cast<int>(params.size());
  r.condition = fr.condition;
  r.iterations = fr.iterations;
  describe_fit(chain, params, fr, config.simulate, r);

  // Tool-point errors.
  r.before = gaps(chain, model, fit_obs, fit_obs.p_WE);
  r.after = gaps(chain, r.fitted, fit_obs, fit_obs.p_WE);
  r.holdout = gaps(chain, r.fitted, held_obs, held_obs.p_WE);
  if (config.simulate) {
    std::vector<Vec3> held_truth;
    for (int k : split.held) held_truth.push_back(truth_points[k]);
    r.has_holdout_truth = true;
    r.holdout_truth = gaps(chain, r.fitted, held_obs, held_truth);
    r.holdout_truth_before = gaps(chain, model, held_obs, held_truth);
  }
  r.goodness = goodness_of_fit(chain, config, r, fr, fit_obs);
  check_finite(r, fr);
  if (config.simulate && config.sweep) sweep_sizes(chain, config, params, r);
  if (config.write_model) {
    write_model(config, r);
    r.written_model = *config.write_model;
  }
  return r;
}

}  // namespace armkin::experiments
