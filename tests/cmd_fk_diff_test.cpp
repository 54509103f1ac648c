// The fk-diff subcommand as a user runs it: output, JSON and bad input.
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"

#include <filesystem>

namespace armkin::test {
namespace {

TEST(FkDiffCommand, JsonCarriesTheDocumentedKeys) {
  const auto j = json_of("fk-diff --poses 200 --json");
  expect_keys(j, {"command", "model", "end_frame", "joints", "poses", "seed", "worst_position_m",
                          "worst_rotation", "mujoco_version"});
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
  if (reference_so101().empty()) ARMKIN_MISSING("reference model not present");
  const RunResult r = run_armkin("fk-diff --json --model " + reference_so101());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_LE(r.json()["worst_position_m"].get<double>(), 1e-15);
  EXPECT_LE(r.json()["worst_rotation"].get<double>(), 2e-15);
  EXPECT_EQ(r.json()["kernel"], "fast");
  EXPECT_EQ(r.json()["mujoco_kernel"]["worst_position_m"].get<double>(), 0.0);
  EXPECT_EQ(r.json()["mujoco_kernel"]["worst_rotation"].get<double>(), 0.0);
}

TEST(FkDiffCommand, OffsetsFromText) {
  const auto j = json_of("fk-diff --poses 200 --offsets-from text --json");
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

bool mj_version_below_3() { return mj::version() < "3"; }  // the tool links the same MuJoCo
const std::string kMakers = ARMKIN_SOURCE_DIR "/../shared/models/so-arm100/";

TEST(FkDiffCommand, MakersUrdfWithoutMeshes) {
  if (!std::filesystem::exists(kMakers + "so101_new_calib.urdf")) ARMKIN_MISSING("so-arm100 not present");
  const std::string model = "--model " + kMakers + "so101_new_calib.urdf --body gripper_frame_link --json";
  const RunResult r = run_armkin("fk-diff " + model);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;  // the note: how many meshes were dropped
  EXPECT_NE(r.err.find("armkin: note: kinematics only: 13 mesh files are missing"), std::string::npos) << r.err;
  EXPECT_EQ(r.json()["poses"], 2000);
  EXPECT_EQ(r.json()["reader"], "mujoco");
  EXPECT_LE(r.json()["worst_position_m"].get<double>(), 1e-15);
  const RunResult u = run_armkin("fk-diff --reader urdfdom " + model);
  ASSERT_EQ(u.code, 0) << u.err;
  EXPECT_EQ(u.json()["reader"], "urdfdom");
  EXPECT_LE(u.json()["worst_position_m"].get<double>(), 1e-14);
  EXPECT_LE(u.json()["worst_anchor_m"].get<double>(), 1e-14);
}

TEST(FkDiffCommand, MakersMjcfLoadsForKinematics) {
  if (!std::filesystem::exists(kMakers + "so101_new_calib.xml")) ARMKIN_MISSING("so-arm100 not present");
  const RunResult r = run_armkin("fk-diff --poses 200 --json --model " + kMakers + "so101_new_calib.xml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err_lines(), mj_version_below_3() ? 2 : 1) << r.err;
  if (mj_version_below_3()) {
    EXPECT_NE(r.err.find("kv on position"), std::string::npos) << r.err;
  }
  EXPECT_LE(r.json()["worst_position_m"].get<double>(), 1e-15);
}

TEST(FkDiffCommand, BadInput) {
  expect_bad_input("fk-diff --model /no/such/file.xml", "model file '/no/such/file.xml' not found");
  const std::string bad = write_temp_xml("<mujoco><worldbody><body><geom size='0.1'/></body></worldbod></mujoco>");
  expect_bad_input("fk-diff --model " + bad, "looks like MJCF but is not well-formed XML");
  const std::string rejected = write_temp_xml("<mujoco><worldbody><body><geom size='-1' type='nope'/></body></worldbody></mujoco>");
  expect_bad_input("fk-diff --model " + rejected, "MuJoCo rejected model");
  const std::string sdf = write_temp_xml("<sdf version='1.6'><model name='m'/></sdf>");
  expect_bad_input("fk-diff --model " + sdf, "is neither MJCF nor URDF: its root element is <sdf>");
  expect_bad_input("jacobian-diff --model " + sdf, "is neither MJCF nor URDF");
  expect_bad_input("fk-diff --model " ARMKIN_SOURCE_DIR "/README.md", "is neither MJCF nor URDF: it is not XML");
  expect_bad_input("fk-diff --reader kdl", "unknown --reader 'kdl'; readers: mujoco, urdfdom");
  expect_bad_input("fk-diff --reader urdfdom", "--reader urdfdom reads URDF files");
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
