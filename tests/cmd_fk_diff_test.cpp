// The fk-diff subcommand as a user runs it: output, JSON and bad input.
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::test {
namespace {

TEST(FkDiffCommand, JsonCarriesTheDocumentedKeys) {
  const RunResult r = run_armkin("fk-diff --poses 200 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = r.json();
  for (const char* key : {"command", "model", "end_frame", "joints", "poses", "seed", "worst_position_m",
                          "worst_rotation", "mujoco_version"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["command"], "fk-diff");
  EXPECT_EQ(j["poses"], 200);
  EXPECT_EQ(j["end_frame"], "gripperframe");
  EXPECT_LE(j["worst_position_m"].get<double>(), 1e-15);
}

TEST(FkDiffCommand, TablePerBodyAndDeterminism) {
  const RunResult a = run_armkin("fk-diff --poses 100 --seed 5 --per-body");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("worst position gap"), std::string::npos);
  EXPECT_NE(a.out.find("lower_arm"), std::string::npos);
  EXPECT_EQ(a.out, run_armkin("fk-diff --poses 100 --seed 5 --per-body").out);
}

TEST(FkDiffCommand, ReferenceModelWithMeshes) {
  if (reference_so101().empty()) GTEST_SKIP() << "reference model not present";
  const RunResult r = run_armkin("fk-diff --json --model " + reference_so101());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_LE(r.json()["worst_position_m"].get<double>(), 1e-15);
  EXPECT_LE(r.json()["worst_rotation"].get<double>(), 2e-15);
  EXPECT_EQ(r.json()["kernel"], "fast");
  EXPECT_EQ(r.json()["mujoco_kernel"]["worst_position_m"].get<double>(), 0.0);
  EXPECT_EQ(r.json()["mujoco_kernel"]["worst_rotation"].get<double>(), 0.0);
}

TEST(FkDiffCommand, OffsetsFromText) {
  const RunResult r = run_armkin("fk-diff --poses 200 --offsets-from text --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["offsets_from"], "text");
  EXPECT_EQ(j["text_vs_compiled"].get<double>(), 0.0);
  EXPECT_LE(j["worst_position_m"].get<double>(), 1e-15);
  EXPECT_EQ(run_armkin("fk-diff --poses 5 --json").json()["offsets_from"], "compiled");
  const RunResult t = run_armkin("fk-diff --poses 20 --offsets-from text");
  EXPECT_NE(t.out.find("typed from the model file's text"), std::string::npos) << t.out;
  // A trap chain whose first body sets its frame with euler: refused, exit 2, one line.
  const std::string trap = trap_model_xml(5);
  const size_t q = trap.find("quat=\"");
  ASSERT_NE(q, std::string::npos);
  const std::string euler = trap.substr(0, q) + "euler=\"0.3 0.2 0.1\"" + trap.substr(trap.find('"', q + 6) + 1);
  const std::string path = write_temp_xml(euler, "trap_euler");
  expect_bad_input("fk-diff --site tip --offsets-from text --model " + path, "sets its frame with 'euler'");
  EXPECT_TRUE(run_armkin("fk-diff --site tip --offsets-from text --model " + path).out.empty());
  EXPECT_EQ(run_armkin("fk-diff --site tip --poses 10 --model " + path).code, 0);  // MuJoCo reads it
  expect_bad_input("fk-diff --offsets-from xml", "unknown --offsets-from 'xml'; sources: compiled");
}

TEST(FkDiffCommand, BadInput) {
  expect_bad_input("fk-diff --model /no/such/file.xml", "model file '/no/such/file.xml' not found");
  const std::string bad = write_temp_xml("<mujoco><worldbody><body><geom size='0.1'/></body></worldbod></mujoco>");
  expect_bad_input("fk-diff --model " + bad, "MuJoCo rejected model");
  expect_bad_input("fk-diff --site nope", "unknown site 'nope'; sites: baseframe, gripperframe");
  expect_bad_input("fk-diff --body nope", "unknown body 'nope'; bodies: world, base, shoulder");
  expect_bad_input("fk-diff --joints shoulder_pan,elbow", "joint 'elbow' is unknown");
  const std::string ball = write_temp_xml(
      "<mujoco><worldbody><body name='b'><joint name='ball' type='ball'/><geom size='0.1'/>"
      "<site name='gripperframe' pos='0.2 0 0'/></body></worldbody></mujoco>");
  expect_bad_input("fk-diff --model " + ball, "joint 'ball' on the path to site 'gripperframe' is a ball joint");
  expect_bad_input("fk-diff --poses 0", "--poses must be from 1 to ");
  expect_bad_input("fk-diff --poses -5", "--poses");
  expect_bad_input("fk-diff --poses abc", "--poses");
  expect_bad_input("fk-diff --seed x", "--seed");
  expect_bad_input("fk-dif", "unknown command 'fk-dif'; commands: fk-diff, break");
}

}  // namespace
}  // namespace armkin::test
