// The calibrate subcommand as a user runs it: the JSON keys, byte-identical output for a seed,
// real CSV data (points, degrees, poses), --write-model, and one line with exit 2 for each bad
// input.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "armkin/fk.hpp"
#include "armkin/kinematic_fit.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"
#include "temp_dir.hpp"

namespace armkin::test {
namespace {

const std::string kJoints = "shoulder_pan,shoulder_lift,elbow_flex,wrist_flex,wrist_roll";

std::string write_csv(const std::string& text) {
  const auto dir = test_temp_dir() / "calib";
  std::filesystem::create_directories(dir);
  static int counter = 0;
  const auto path = dir / ("obs" + std::to_string(counter++) + ".csv");
  std::ofstream(path) << text;
  return path.string();
}

// A CSV of the SO-101 under `truth` at seeded poses: points, or poses with quaternions.
std::string truth_csv(const KinematicParams& truth, int rows, bool poses, bool degrees) {
  const Chain chain = mj::load_arm(embedded_so101(), ChainSpec{}).chain;
  std::string text = kJoints + ",x,y,z" + (poses ? ",qw,qx,qy,qz" : "") + "\n";
  Rng rng(11);
  std::vector<double> q(chain.dof());
  char buf[160];
  for (int k = 0; k < rows; ++k) {
    sample_q(chain, rng, q.data());
    Vec3 p;
    Mat3 R;
    predict_pose(chain, truth, q.data(), p, R);
    for (double x : q) {
      std::snprintf(buf, sizeof buf, "%.17g,", degrees ? x * 180 / std::numbers::pi : x);
      text += buf;
    }
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g", p[0], p[1], p[2]);
    text += buf;
    if (poses) {
      const Vec3 w = rotvec_from_matrix(R);
      const double a = norm(w);
      const Quat qt = axis_angle_quat(Vec3{w[0] / a, w[1] / a, w[2] / a}, a);
      std::snprintf(buf, sizeof buf, ",%.17g,%.17g,%.17g,%.17g", qt[0], qt[1], qt[2], qt[3]);
      text += buf;
    }
    text += "\n";
  }
  return text;
}

KinematicParams so101_truth() {
  const Chain chain = mj::load_arm(embedded_so101(), ChainSpec{}).chain;
  KinematicParams t = KinematicParams::identity(chain);
  t.offset = {0.01, -0.02, 0.015, 0.03, 0};
  return t;
}

TEST(CalibrateCommand, JsonCarriesTheIssueKeys) {
  const auto j = json_of("calibrate --simulate --seed 1 --json");
  expect_keys(j, {"command", "model", "params", "rows", "holdout_rows", "seed", "rank", "parameters", "unidentifiable",
                          "condition", "before", "after", "holdout", "holdout_truth", "goodness_of_fit", "written_model"});
  for (const char* gap : {"before", "after", "holdout", "holdout_truth"})
    for (const char* key : {"median_m", "worst_m"}) EXPECT_TRUE(j[gap].contains(key)) << gap << "." << key;
  for (const auto& p : j["parameters"])
    for (const char* key : {"name", "unit", "value", "stderr", "identifiable", "true_value"}) EXPECT_TRUE(p.contains(key)) << key;
  for (const auto& u : j["unidentifiable"]) EXPECT_TRUE(u.contains("combination"));
  EXPECT_EQ(j["command"], "calibrate");
  EXPECT_EQ(j["params"], "zeros+frames");
  EXPECT_EQ(j["rows"], 48);
  EXPECT_EQ(j["holdout_rows"], 12);
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["rank"], 12);
  EXPECT_TRUE(j["written_model"].is_null());
  EXPECT_EQ(j["unidentifiable"][0]["combination"], "base rz = -shoulder_pan zero");
  EXPECT_LE(j["holdout_truth"]["median_m"].get<double>(), 0.15e-3);
  EXPECT_FALSE(j["goodness_of_fit"]["fired"].get<bool>());
  EXPECT_EQ(j["simulation"]["sweep"].size(), 4u);
  EXPECT_GT(j["simulation"]["poses_needed"].get<int>(), 0);
}

TEST(CalibrateCommand, SameSeedSameBytes) {
  const std::string args = "calibrate --simulate --params links --seed 4";
  const RunResult a = run_armkin(args + " --json");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, run_armkin(args + " --json").out);
  const RunResult t = run_armkin(args);
  EXPECT_EQ(t.out, run_armkin(args).out);
  EXPECT_NE(t.out.find("unidentifiable from this data"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("goodness of fit: residual"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("poses give a held-out error under 0.5 mm against the truth"), std::string::npos) << t.out;
  EXPECT_NE(a.out, run_armkin("calibrate --simulate --params links --seed 5 --json").out);
}

TEST(CalibrateCommand, IncompleteModelSaysSo) {
  const RunResult r = run_armkin("calibrate --simulate --simulate-params links --params zeros+frames --no-sweep");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("x the expected noise: the model lacks parameters; try --params links"), std::string::npos) << r.out;
  const RunResult j = run_armkin("calibrate --simulate --simulate-params links --params zeros+frames --no-sweep --json");
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_NE(j.json()["goodness_of_fit"]["message"].get<std::string>().find("; try --params links"), std::string::npos) << j.out;
}

TEST(CalibrateCommand, RealDataPointsDegreesAndPoses) {
  const KinematicParams truth = so101_truth();
  {
    const RunResult r = run_armkin("calibrate --data " + write_csv(truth_csv(truth, 40, false, false)) + " --params zeros --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = r.json();
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(j["parameters"][c]["value"].get<double>(), truth.offset[c], 1e-9) << c;
    EXPECT_FALSE(j["parameters"][0].contains("true_value"));
    EXPECT_FALSE(j["goodness_of_fit"]["checked"].get<bool>());  // no --expected-noise
    // The message names the parameter in the CLI's spelling (Python's: test_experiments.py).
    EXPECT_EQ(j["goodness_of_fit"]["message"],
              "not checked: give --expected-noise (m per axis) to compare the residual with the measurement noise");
    EXPECT_EQ(j["holdout_rows"], 8);
    const RunResult all = run_armkin("calibrate --data " + write_csv(truth_csv(truth, 40, false, false)) + " --params zeros --holdout 0 --json");
    ASSERT_EQ(all.code, 0) << all.err;
    EXPECT_EQ(all.json()["holdout_rows"], 0);
    EXPECT_TRUE(all.json()["holdout"]["median_m"].is_null());
    EXPECT_LE(j["holdout"]["worst_m"].get<double>(), 1e-9);
  }
  {
    const RunResult r =
        run_armkin("calibrate --data " + write_csv(truth_csv(truth, 40, false, true)) + " --degrees --params zeros --expected-noise 1e-4 --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = r.json();
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(j["parameters"][c]["value"].get<double>(), truth.offset[c], 1e-9) << c;
    EXPECT_TRUE(j["goodness_of_fit"]["checked"].get<bool>());
    EXPECT_FALSE(j["goodness_of_fit"]["fired"].get<bool>());
  }
  {
    // Poses: the tool's rotation is fitted too, and a tool turn is recovered.
    KinematicParams t = truth;
    t.tool_euler = {0.01, -0.02, 0.005};
    t.tool.p = {0.002, 0, -0.001};
    const RunResult r = run_armkin("calibrate --data " + write_csv(truth_csv(t, 40, true, false)) + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = r.json();
    EXPECT_EQ(j["rows_kind"], "poses");
    EXPECT_EQ(j["parameters"].size(), 17u);
    EXPECT_LE(j["after"]["worst_m"].get<double>(), 1e-9);
    int found = 0;
    for (const auto& p : j["parameters"]) {
      if (p["name"] != "tool ry") continue;
      ++found;
      EXPECT_NEAR(p["value"].get<double>(), -0.02, 1e-9);
    }
    EXPECT_EQ(found, 1);
  }
}

// Rows too alike for their parameters (one pose measured again and again; only the pan
// turning): the fit's rank is below the rank the parameters reach on spread poses, so no fitted
// value is called identifiable, and the note says what is needed. Spread rows get no note.
TEST(CalibrateCommand, ARankDeficientFitNamesNoFinding) {
  const KinematicParams truth = so101_truth();
  const std::string spread = truth_csv(truth, 40, false, false);
  const std::string header = spread.substr(0, spread.find('\n') + 1);
  const std::string first = spread.substr(header.size(), spread.find('\n', header.size()) + 1 - header.size());
  // Only the pan turning: each zero's column is the pan's rotation of one fixed vector, so the
  // five zeros span at most three directions.
  std::string same = header, pan = header;
  for (int k = 0; k < 40; ++k) same += first;
  for (int k = 0; k < 40; ++k) pan += std::to_string(-1.5 + 0.075 * k) + ",0.2,-0.3,0.4,0.1,0.1,0.05,0.2\n";
  for (const std::string& data : {same, pan}) {
    const RunResult r = run_armkin("calibrate --data " + write_csv(data) + " --params zeros --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = r.json();
    EXPECT_LT(j["rank"].get<int>(), j["structural_rank"].get<int>());
    EXPECT_NE(j["rank_note"].get<std::string>().find("no fitted value is a finding"), std::string::npos) << j["rank_note"];
    for (const auto& p : j["parameters"]) EXPECT_FALSE(p["identifiable"].get<bool>()) << p["name"];
    const RunResult t = run_armkin("calibrate --data " + write_csv(data) + " --params zeros");
    EXPECT_NE(t.out.find("not a finding: the fit's rank"), std::string::npos) << t.out;
  }
  const RunResult ok = run_armkin("calibrate --data " + write_csv(spread) + " --params zeros --json");
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(ok.json()["rank"], ok.json()["structural_rank"]);
  EXPECT_TRUE(ok.json()["rank_note"].is_null());
}

TEST(CalibrateCommand, WriteModelLoadsAndMatches) {
  const auto dir = test_temp_dir() / "calib";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "calibrated.xml").string();
  const RunResult r = run_armkin("calibrate --simulate --params links --noise 0 --no-sweep --write-model " + out + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["written_model"], out);
  const RunResult fk = run_armkin("fk-diff --model " + out + " --poses 300 --json");
  ASSERT_EQ(fk.code, 0) << fk.err;
  EXPECT_LE(fk.json()["worst_position_m"].get<double>(), 1e-15) << fk.out;
  const RunResult t = run_armkin("calibrate --simulate --no-sweep --write-model " + out);
  EXPECT_NE(t.out.find("calibrated model written to " + out), std::string::npos) << t.out;
  expect_bad_input("calibrate --simulate --no-sweep --write-model /no/such/dir/out.xml", "--write-model '/no/such/dir/out.xml': the folder /no/such/dir does not exist");
}

TEST(CalibrateCommand, BadInput) {
  const std::string h = kJoints + ",x,y,z\n";
  std::string good_rows;
  for (int k = 0; k < 20; ++k) good_rows += "0,0,0,0,0,0.1,0.2,0.3\n";
  expect_bad_input("calibrate --data " + write_csv("shoulder_pan,shoulder_lift,elbow_flex,wrist_flex,x,y,z\n0,0,0,0,0,0,0\n"),
                   "missing column 'wrist_roll'");
  expect_bad_input("calibrate --data " + write_csv(kJoints + ",x,y\n0,0,0,0,0,0,0\n"), "missing column 'z'");
  expect_bad_input("calibrate --data " + write_csv(kJoints + ",gripper,x,y,z\n0,0,0,0,0,0,0,0,0\n"),
                   "column 'gripper' is not a joint of the chain");
  expect_bad_input("calibrate --data " + write_csv(h + "0,0,zero,0,0,0,0,0\n" + good_rows), "'zero' is not a number");
  expect_bad_input("calibrate --data " + write_csv(h + "0,0,0,0,0,NaN,0,0\n" + good_rows), "'NaN' is not a finite number");
  expect_bad_input("calibrate --data " + write_csv(h + "0,0,0,0,0,0,-inf,0\n" + good_rows), "'-inf' is not a finite number");
  expect_bad_input("calibrate --data " + write_csv(h + "0,0,0,0,0,0.1,0.2,0.3\n0,0,0,0,0,0.1,0.2,0.3\n"),
                   "identifiable parameters; give at least");
  expect_bad_input("calibrate --params links --data " + write_csv(h + good_rows), "but --params links has");
  const std::string outside = write_csv(h + "0,0,1.8,0,0,0,0,0\n" + good_rows);
  expect_bad_input("calibrate --params zeros --data " + outside, "is outside the joint's range");
  {
    const RunResult r = run_armkin("calibrate --params zeros --allow-out-of-range --data " + outside + " --json");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find("armkin: warning: 1 rows have angles outside the joint limits"), std::string::npos) << r.err;
    EXPECT_EQ(r.json()["out_of_range_rows"], 1);
  }
  expect_bad_input("calibrate --data " + write_csv(kJoints + ",x,y,z,qw,qx,qy,qz\n0,0,0,0,0,0,0,0,0.9,0,0,0\n"),
                   "the quaternion (qw, qx, qy, qz) has norm 0.9, not 1");
  expect_bad_input("calibrate --data /no/such/obs.csv", "data file '/no/such/obs.csv' not found");
  expect_bad_input("calibrate", "calibrate needs --data obs.csv (or --simulate)");
  expect_bad_input("calibrate --simulate --params frames", "unknown --params 'frames'; choices: zeros, zeros+frames, links");
  expect_bad_input("calibrate --simulate --simulate-params all", "unknown --simulate-params 'all'");
  expect_bad_input("calibrate --simulate-params links --data x.csv", "--simulate-params needs --simulate");
  expect_bad_input("calibrate --simulate --holdout 1.5", "--holdout must be from 0 to 0.9, got 1.5");
  expect_bad_input("calibrate --simulate --noise -1", "--noise must be from 0 to 0.1, got -1");
  expect_bad_input("calibrate --simulate --poses 1", "--poses must be from 2 to 100000, got 1");
  // --expected-noise is real data's (issue 27: refused with --simulate, whose noise is --noise).
  expect_bad_input("calibrate --data x.csv --expected-noise -0.001", "--expected-noise must be within [1e-09, 0.1] m");
  expect_bad_input("calibrate --data x.csv --expected-noise 0", "--expected-noise must be within [1e-09, 0.1] m, got 0");
  expect_bad_input("calibrate --data x.csv --expected-noise 5e-10", "got 5e-10 (below the floor");
  expect_bad_input("calibrate --data x.csv --expected-noise nan", "--expected-noise");
  expect_bad_input("calibrate --simulate --expected-noise 0.001", "--expected-noise applies to --data only");
  expect_bad_input("calibrate --simulate --model /no/such/model.xml", "model file '/no/such/model.xml' not found");
}

}  // namespace
}  // namespace armkin::test
