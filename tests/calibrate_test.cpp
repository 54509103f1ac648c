// The calibrate experiment on the embedded SO-101 with --simulate --seed 1 (60 poses, 0.2 mm):
// the acceptance figures, against the known perturbations.
#include "armkin/experiments/calibrate.hpp"

#include <gtest/gtest.h>


#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "armkin/error.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/model_diff.hpp"
#include "armkin/mjcf_write.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/random.hpp"
#include "cli_helpers.hpp"
#include "error_of.hpp"
#include "mujoco_fixture.hpp"
#include "reference_poses.hpp"
#include "temp_dir.hpp"

namespace armkin::experiments {
namespace {

CalibrateConfig simulated(CalibLevel level, double noise = 2e-4) {
  CalibrateConfig c;
  c.simulate = true;
  c.params = level;
  c.noise_m = noise;
  c.seed = 1;
  c.sweep = false;
  return c;
}

// The fitted parameters (all but the held ones: the identifiable ones and those that carry a
// combination, whose truth is the combined value since the held ones are not perturbed) against
// the truth, in reported standard errors.
void expect_within_standard_errors(const CalibrateResult& r) {
  int fitted = 0, within3 = 0;
  for (const auto& p : r.parameters) {
    ASSERT_TRUE(p.has_truth);
    if (p.held) {
      EXPECT_EQ(p.value, 0) << p.name;
      EXPECT_EQ(p.true_value, 0) << p.name;
      EXPECT_TRUE(std::isnan(p.stderr_)) << p.name;
      continue;
    }
    ASSERT_TRUE(std::isfinite(p.stderr_) && p.stderr_ > 0) << p.name;
    const double z = std::abs(p.value - p.true_value) / p.stderr_;
    EXPECT_LE(z, 4) << p.name << " fitted " << p.value << " true " << p.true_value << " stderr " << p.stderr_;
    ++fitted;
    within3 += z <= 3;
  }
  EXPECT_EQ(fitted, r.rank);
  EXPECT_GE(within3, 0.95 * fitted) << within3 << " of " << fitted;
}

bool has_combination(const CalibrateResult& r, const std::string& text) {
  for (const auto& u : r.unidentifiable)
    if (u.text == text) return true;
  return false;
}

TEST(Calibrate, ZerosRecoverTheJointZeros) {
  const CalibrateResult r = run_calibrate(simulated(CalibLevel::kZeros));
  EXPECT_EQ(r.rows, 48);
  EXPECT_EQ(r.holdout_rows, 12);
  EXPECT_EQ(r.parameter_count, 5);
  EXPECT_EQ(r.rank, 5);
  EXPECT_TRUE(r.unidentifiable.empty());
  expect_within_standard_errors(r);
  EXPECT_GE(r.holdout_truth_before.median_m, 5e-3);
  EXPECT_LE(r.holdout_truth.median_m, 0.15e-3);
  EXPECT_FALSE(r.goodness.fired) << r.goodness.message;
}

TEST(Calibrate, ZerosAndFramesNameWhatPointsCannotTell) {
  const CalibrateResult r = run_calibrate(simulated(CalibLevel::kZerosFrames));
  EXPECT_EQ(r.parameter_count, 14);  // 5 zeros, base x y z rx ry rz, tool x y z (points: no tool rotation)
  EXPECT_EQ(r.rank, 12);
  ASSERT_EQ(r.unidentifiable.size(), 2u);
  // A turn of the base about the pan axis is the pan zero (the pan axis is the base's -z).
  EXPECT_TRUE(has_combination(r, "base rz = -shoulder_pan zero"));
  // With points only, where the tool point sits around the roll axis is the roll zero.
  bool roll = false;
  for (const auto& u : r.unidentifiable)
    roll |= u.held == "tool y" && u.text.find("wrist_roll zero") != std::string::npos;
  EXPECT_TRUE(roll);
  expect_within_standard_errors(r);
  EXPECT_GE(r.holdout_truth_before.median_m, 5e-3);
  EXPECT_GE(r.before.median_m, 5e-3);
  EXPECT_LE(r.holdout_truth.median_m, 0.15e-3);
  EXPECT_GT(r.condition, 1);
  EXPECT_FALSE(r.goodness.fired) << r.goodness.message;
  // A perfect model still shows the noise: about 1.5 sigma at the median of |noise| in 3D.
  EXPECT_GT(r.holdout.median_m, 1.0 * 2e-4);
}

TEST(Calibrate, LinksRecoverWhatIsIdentifiable) {
  const CalibrateResult r = run_calibrate(simulated(CalibLevel::kLinks));
  EXPECT_EQ(r.parameter_count, 44);  // + 5 bodies x (x y z rx ry rz)
  EXPECT_EQ(r.rank, 23);
  EXPECT_EQ(static_cast<int>(r.unidentifiable.size()), 44 - 23);
  // Exact symmetries of the SO-101: a body's turn about its own joint axis is that joint's zero;
  // the shoulder's offset from the base is the base's.
  for (const char* text : {"shoulder rz = shoulder_pan zero", "upper_arm rz = shoulder_lift zero", "lower_arm rz = elbow_flex zero",
                           "wrist rz = wrist_flex zero", "gripper rz = wrist_roll zero", "shoulder x = base x",
                           "shoulder rx = -base rx", "base rz = -shoulder_pan zero"})
    EXPECT_TRUE(has_combination(r, text)) << text;
  expect_within_standard_errors(r);
  EXPECT_GE(r.holdout_truth_before.median_m, 5e-3);
  EXPECT_LE(r.holdout_truth.median_m, 0.25e-3);
  EXPECT_FALSE(r.goodness.fired) << r.goodness.message;
}

TEST(Calibrate, NoiseFreeRecoversTheErrorsExactly) {
  for (CalibLevel level : {CalibLevel::kZeros, CalibLevel::kZerosFrames, CalibLevel::kLinks}) {
    SCOPED_TRACE(to_string(level));
    const CalibrateResult r = run_calibrate(simulated(level, 0));
    for (const auto& p : r.parameters) EXPECT_NEAR(p.value, p.true_value, 1e-9) << p.name;
    EXPECT_LE(r.holdout_truth.worst_m, 1e-9);
    EXPECT_LE(r.after.worst_m, 1e-9);
  }
}

TEST(Calibrate, AnIncompleteModelFailsTheGoodnessCheck) {
  CalibrateConfig c = simulated(CalibLevel::kZerosFrames);
  c.simulate_params = CalibLevel::kLinks;
  const CalibrateResult r = run_calibrate(c);
  EXPECT_TRUE(r.goodness.checked);
  EXPECT_TRUE(r.goodness.fired);
  EXPECT_GT(r.goodness.ratio, kGoodnessRatio);
  EXPECT_NE(r.goodness.message.find(marks_of("x the expected noise: the model lacks parameters; try {params} links")), std::string::npos)
      << r.goodness.message;
}

TEST(Calibrate, SweepSaysHowManyPosesAreNeeded) {
  CalibrateConfig c = simulated(CalibLevel::kZerosFrames);
  c.sweep = true;
  const CalibrateResult r = run_calibrate(c);
  ASSERT_EQ(r.sweep.size(), 4u);
  EXPECT_FALSE(r.sweep[0].fitted);  // 10 poses < 12 identifiable parameters
  for (size_t i = 1; i < 4; ++i) EXPECT_TRUE(r.sweep[i].fitted);
  EXPECT_LT(r.sweep[3].median_m, r.sweep[1].median_m);  // more poses, closer to the truth
  EXPECT_GT(r.poses_needed, 0);
  EXPECT_LT(r.sweep[3].median_m, kSweepTargetM);
}

TEST(Calibrate, SameSeedSameNumbers) {
  const CalibrateResult a = run_calibrate(simulated(CalibLevel::kZerosFrames));
  const CalibrateResult b = run_calibrate(simulated(CalibLevel::kZerosFrames));
  for (size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_EQ(a.parameters[i].value, b.parameters[i].value);
    EXPECT_EQ(a.parameters[i].true_value, b.parameters[i].true_value);
  }
  EXPECT_EQ(a.holdout.median_m, b.holdout.median_m);
  CalibrateConfig c = simulated(CalibLevel::kZerosFrames);
  c.seed = 2;
  EXPECT_NE(run_calibrate(c).parameters[0].true_value, a.parameters[0].true_value);
}

// The worst gap between the fitted chain's prediction and mj_kinematics on the written file `path`
// over `poses` reference poses, m; each rotation entry checked to the FK tests' 2e-15.
double worst_gap_to_file(const std::string& path, const CalibrateResult& r, int poses) {
  const mj::Arm arm = mj::load_arm(path, ChainSpec{});
  EXPECT_EQ(arm.chain.coord_names(), r.chain.coord_names());
  double worst = 0;
  test::for_reference_poses(arm, r.chain, 5, poses, [&](const double* q, const mj::ReferencePose& ref) {
    Vec3 p;
    Mat3 R;
    predict_pose(r.chain, r.fitted, q, p, R);
    worst = std::max(worst, norm(sub(p, ref.p_WE)));
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(R[i], ref.R_WE[i], 2e-15);
  });
  return worst;
}

// The calibrated chain written as MJCF: MuJoCo loads it, mj_kinematics on it is the fitted chain,
// armkin's fk-diff on it is at rounding, and (noise-free) model-diff against the truth written
// the same way is at the fit's precision.
TEST(Calibrate, WrittenModelIsTheFittedChain) {
  const CalibrateResult r = run_calibrate(simulated(CalibLevel::kLinks, 0));
  const std::string fitted = test::write_temp_xml(write_calibrated_mjcf(r.chain, r.fitted, r.model_name), "calibrated");
  const std::string truth = test::write_temp_xml(write_calibrated_mjcf(r.chain, r.truth, r.model_name), "truth");
  EXPECT_LE(worst_gap_to_file(fitted, r, 500), 1e-15);

  FkDiffConfig fc;
  fc.model = fitted;
  fc.poses = 500;
  const FkDiffResult fd = run_fk_diff(fc);
  EXPECT_LE(fd.worst_position_m, 1e-15);

  ModelDiffConfig mc;
  mc.model_a = truth;
  mc.model_b = fitted;
  mc.poses = 500;
  mc.fit = FitKind::kNone;
  const ModelDiffResult md = run_model_diff(mc);
  EXPECT_LE(md.raw.worst_m, 1e-9);
  EXPECT_GT(md.raw.worst_m, 0);  // two fits' worth of rounding, not the same file
}

TEST(Calibrate, BadConfigurationIsNamed) {
  CalibrateConfig c = simulated(CalibLevel::kLinks);
  c.poses = 20;  // 16 fitted rows for 23 identifiable parameters
  try {
    run_calibrate(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has 23 identifiable parameters; give at least 23 rows"), std::string::npos) << e.what();
  }
  c = simulated(CalibLevel::kZeros);
  c.holdout = 0.95;
  EXPECT_THROW(run_calibrate(c), InputError);
  c = simulated(CalibLevel::kZeros);
  c.data = "x.csv";
  EXPECT_THROW(run_calibrate(c), InputError);
  c.simulate = false;
  c.data.clear();
  EXPECT_THROW(run_calibrate(c), InputError);
  EXPECT_THROW(parse_calib_level("frames"), InputError);
  EXPECT_EQ(parse_calib_level("zeros+frames"), CalibLevel::kZerosFrames);
}

// write_model: the run writes the calibrated chain through the one writer, and what it wrote
// loads back as the fitted chain (MuJoCo's mj_kinematics on it at rounding); the JSON says where.
TEST(Calibrate, WriteModelWritesTheFittedChain) {
  const std::filesystem::path dir = test::test_temp_dir() / "calibrate-write-model";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  CalibrateConfig c = simulated(CalibLevel::kLinks, 0);
  c.write_model = (dir / "calibrated.xml").string();
  const CalibrateResult r = run_calibrate(c);
  EXPECT_EQ(r.written_model, *c.write_model);
  EXPECT_EQ(to_json(r)["written_model"], *c.write_model);
  EXPECT_LE(worst_gap_to_file(*c.write_model, r, 200), 1e-15);
  EXPECT_TRUE(to_json(run_calibrate(simulated(CalibLevel::kZeros)))["written_model"].is_null());
  std::filesystem::remove_all(dir);
}

// A target the one writer refuses is refused before the fit (here a fit that would itself be
// refused: 16 rows for 23 parameters), naming write_model (a ParamError, which each face spells),
// and nothing is written: the model itself, a FIFO, a folder, a missing folder, /dev/null.
TEST(Calibrate, WriteModelRefusesBadTargetsBeforeTheFit) {
  const test::RefusedTargets bad = test::refused_targets("calibrate-write-refused", ".xml");
  const std::string model = (bad.dir / "arm.xml").string();
  std::ofstream(model) << test::slurp(std::string(ARMKIN_SOURCE_DIR) + "/models/so101/so101.xml");
  const std::string text = test::slurp(model);
  auto refused = [&](const std::string& target, const std::string& words) {
    SCOPED_TRACE(target);
    CalibrateConfig c = simulated(CalibLevel::kLinks);
    c.model = model;
    c.poses = 20;
    c.write_model = target;
    try {
      run_calibrate(c);
      ADD_FAILURE() << "no error";
    } catch (const ParamError& e) {
      EXPECT_EQ(std::string(e.what()), "write_model '" + target + "'" + words);
    }
  };
  refused(model, " is the same file as model '" + model + "', which armkin reads; give another file name");
  for (const auto& [target, words] : bad.targets) refused(target, words);
  EXPECT_EQ(test::slurp(model), text);
  EXPECT_FALSE(std::filesystem::exists(bad.dir / "no"));
  std::filesystem::remove_all(bad.dir);
}

}  // namespace
}  // namespace armkin::experiments
