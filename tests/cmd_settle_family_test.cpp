// settle, kp-sweep and ladder as a user runs them: JSON keys, tables, exit codes.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::test {
namespace {

TEST(CmdSettle, JsonHasTheIssueKeys) {
  const auto j = json_of("settle --targets 6 --seconds 1 --json");
  expect_keys(j, {"command", "kp", "seconds", "free", "contact", "unsettled", "predicted_over_measured"});
  EXPECT_EQ(j["command"], "settle");
  EXPECT_EQ(j["kp"], 998.22);
  EXPECT_EQ(j["seconds"], 1.0);
  EXPECT_EQ(j["targets"], 6);
  for (const char* group : {"free", "contact"})
    for (const char* key : {"poses", "median_gap_m", "worst_gap_m"}) EXPECT_TRUE(j[group].contains(key)) << group << key;
  EXPECT_EQ(j["free"]["poses"].get<int>() + j["contact"]["poses"].get<int>() +
                j["self_contact"]["poses"].get<int>() + j["unsettled"].get<int>(),
            j["solved"].get<int>());
  EXPECT_FALSE(j.contains("poses"));
  EXPECT_EQ(j["start"], "home");
  EXPECT_EQ(j["method"], "default");
}

TEST(CmdSettle, StartAndMethodReachEveryCommand) {
  const RunResult r = run_armkin("settle --targets 3 --seconds 0.5 --start solution --method dls --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["start"], "solution");
  EXPECT_EQ(r.json()["method"], "dls");
  const RunResult t = run_armkin("settle --targets 2 --seconds 0.5 --start solution --method dls");
  EXPECT_NE(t.out.find("solved by the dls IK solver"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("at rest at the IK solution"), std::string::npos) << t.out;
  const RunResult k = run_armkin("kp-sweep --kp-list 500 --targets 2 --seconds 0.5 --start solution --method dls --json");
  ASSERT_EQ(k.code, 0) << k.err;
  EXPECT_EQ(k.json()["start"], "solution");
  EXPECT_EQ(k.json()["method"], "dls");
  const RunResult l = run_armkin("ladder --targets 2 --seconds 0.5 --start solution --method dls --json");
  ASSERT_EQ(l.code, 0) << l.err;
  EXPECT_EQ(l.json()["start"], "solution");
  EXPECT_EQ(l.json()["method"], "dls");
  expect_bad_input("settle --start zero", "unknown start 'zero'; starts: home");
  expect_bad_input("kp-sweep --start zero", "unknown start 'zero'");
  expect_bad_input("ladder --method lm", "--method: unknown IK method 'lm'; methods: default, dls");
}

TEST(CmdSettle, KpAndGravityCompAndPerPose) {
  const auto j = json_of("settle --targets 3 --seconds 1 --kp 2500 --gravity-comp --per-pose --json");
  EXPECT_EQ(j["kp"], 2500.0);
  EXPECT_EQ(j["gravity_comp"], true);
  ASSERT_EQ(j["poses"].size(), 3u);
  EXPECT_TRUE(j["poses"][0].contains("gap_m"));
  EXPECT_TRUE(j["poses"][0].contains("group"));
}

TEST(CmdSettle, TablePrintsGroupsAndPrediction) {
  const RunResult r = run_armkin("settle --targets 4 --seconds 1");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* text : {"free space", "touching the floor", "unsettled (> 10 mm/s)", "predicted/measured",
                           "friction-loss band", "lesson: free space"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

TEST(CmdSettle, KpSweepRows) {
  const auto j = json_of("kp-sweep --kp-list 500,4000 --targets 4 --seconds 1 --json");
  EXPECT_EQ(j["command"], "kp-sweep");
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][1]["kp"], 4000.0);
  EXPECT_TRUE(j["rows"][0]["free"].contains("median_gap_m"));
  EXPECT_TRUE(j["rows"][0]["contact"].contains("worst_gap_m"));
  const RunResult t = run_armkin("kp-sweep --kp-list 998.22 --targets 2 --seconds 0.5");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("998.22"), std::string::npos) << t.out;
}

TEST(CmdSettle, Ladder) {
  const auto j = json_of("ladder --targets 4 --seconds 1 --json");
  EXPECT_EQ(j["command"], "ladder");
  ASSERT_EQ(j["rows"].size(), 5u);
  EXPECT_EQ(j["rows"][0]["unit"], "m");
  EXPECT_EQ(j["rows"][1]["unit"], "m/rad");
  EXPECT_EQ(j["rows"][4]["name"], "gravity torques: ours vs MuJoCo");
  EXPECT_EQ(j["rows"][4]["unit"], "N m");
  EXPECT_LE(j["rows"][4]["value"].get<double>(), 1e-13);
  EXPECT_TRUE(j["rows"][4]["lesson"].is_null());
  // The table gives the rung no lesson figure: a dash.
  const RunResult t = run_armkin("ladder --targets 4 --seconds 1");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("gravity torques: ours vs MuJoCo"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find(" - N m"), std::string::npos) << t.out;
}

TEST(CmdSettle, RefusesAModelWhoseMeshesAreMissing) {
  const std::string makers = ARMKIN_SOURCE_DIR "/../shared/models/so-arm100/";
  if (!std::filesystem::exists(makers + "so101_new_calib.urdf")) ARMKIN_MISSING("so-arm100 not present");
  for (const char* file : {"so101_new_calib.urdf", "so101_new_calib.xml"}) {
    for (const char* cmd : {"settle", "kp-sweep", "ladder", "lesson --quick --out /nonexistent/never"})
      expect_bad_input(std::string(cmd) + " --model " + makers + file, "mesh files are missing");
  }
}

TEST(CmdSettle, BadInput) {
  expect_bad_input("settle --kp 0", "--kp");
  expect_bad_input("settle --kp -3", "--kp");
  expect_bad_input("settle --kp nan", "--kp");
  expect_bad_input("settle --kp inf", "--kp");
  expect_bad_input("settle --seconds 0", "--seconds");
  expect_bad_input("settle --seconds -2", "--seconds");
  expect_bad_input("settle --seconds 4000", "--seconds");
  expect_bad_input("settle --targets 0", "--targets");
  expect_bad_input("settle --unsettled-speed 0", "--unsettled-speed");
  expect_bad_input("kp-sweep --kp-list 500,0", "--kp");
  expect_bad_input("kp-sweep --kp-list 500,x", "--kp-list");
  // A floor and a two-joint arm, with a servo on `lift` only.
  const std::string model = write_temp_xml(R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body pos="0 0 0.3"><joint name="pan" axis="0 0 1"/><geom size="0.03" mass="1"/>
      <body pos="0.1 0 0"><joint name="lift" axis="0 1 0"/><geom size="0.03" mass="1"/><site name="gripperframe"/></body>
    </body>
  </worldbody>
  <actuator><general joint="lift" gainprm="50" biasprm="0 -50 -1" biastype="affine"/></actuator>
</mujoco>)");
  expect_bad_input("settle --model " + model, "joint pan;");
  expect_bad_input("kp-sweep --model " + model, "joint pan;");
}

}  // namespace
}  // namespace armkin::test
