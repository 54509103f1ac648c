// The bad-input catalogue: every hostile input of issue 12 and the older ones (missing or
// malformed model, unknown names, out-of-range flags), run through the armkin binary as a user
// would. Each must give exit code 2, exactly one line on stderr that names the problem, and
// nothing on stdout. docs/bad-input.md lists the same cases.
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>
#include <unistd.h>

#include "armkin/files.hpp"
#include "armkin/mujoco/version.hpp"
#include "armkin/version.hpp"
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"
#include "temp_dir.hpp"

namespace armkin::test {
namespace {

// A two-link arm whose second body, joint or site carries `attr` (an attribute with a bad
// number in it) in place of its ordinary one.
std::string arm_xml(const std::string& l2_body, const std::string& j2_joint, const std::string& tip_site) {
  return "<mujoco><worldbody>"
         "<body name='l1' pos='0 0 0.1'><joint name='j1' type='hinge' axis='0 0 1'/><geom size='0.02' mass='0.1'/>"
         "<body name='l2' " + l2_body + "><joint name='j2' type='hinge' " + j2_joint + "/>"
         "<geom size='0.02' mass='0.1'/><site name='tip' " + tip_site + "/></body></body>"
         "</worldbody></mujoco>";
}
std::string arm(const std::string& l2_body, const std::string& j2_joint = "axis='0 1 0'",
                const std::string& tip_site = "pos='0 0 0.1'") {
  return write_temp_xml(arm_xml(l2_body, j2_joint, tip_site), "arm");
}

// Exit 2, one line on stderr containing needle, empty stdout. timeout_s > 0 bounds a case that
// could hang (killed: exit 137).
void refused(const std::string& args, const std::string& needle, int timeout_s = 0) {
  SCOPED_TRACE("armkin " + args);
  const RunResult r = run_armkin(args, timeout_s > 0 ? "timeout -s KILL " + std::to_string(timeout_s) : "");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("armkin: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(r.out, "") << "stdout must stay empty";
}

// Case 1: non-finite numbers in a model, in every field the chain is built from.
TEST(BadInput, NonFiniteModelNumbers) {
  const std::string nan_pos = arm("pos='0 nan 0.1'");
  refused("fk-diff --model " + nan_pos + " --site tip --poses 5", "body 'l2' pos is not finite");
  refused("fk-diff --model " + nan_pos + " --site tip --poses 5 --json", "body 'l2' pos is not finite");
  refused("ik --model " + nan_pos + " --site tip --target 0.1,0,0.2", "body 'l2' pos is not finite");
  refused("ik --model " + nan_pos + " --site tip --targets 20 --json", "body 'l2' pos is not finite");
  const std::string inf_pos = arm("pos='0 inf 0.1'");  // MuJoCo says nothing about inf
  refused("fk-diff --model " + inf_pos + " --site tip --poses 5", "body 'l2' pos is not finite");
  refused("jacobian-diff --model " + inf_pos + " --site tip --poses 5", "body 'l2' pos is not finite");
  refused("fk-diff --model " + arm("pos='0 0 0.1' quat='1 0 inf 0'") + " --site tip", "body 'l2' quat is not finite");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 nan 1'") + " --site tip",
          "joint 'j2' axis is not finite");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 1 0' pos='inf 0 0'") + " --site tip",
          "joint 'j2' pos is not finite");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 1 0' limited='true' range='-1 inf'") + " --site tip",
          "joint 'j2' range is not finite");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 1 0' ref='nan'") + " --site tip",
          "joint 'j2' ref is not finite");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 1 0'", "pos='0 -inf 0'") + " --site tip",
          "site 'tip' pos is not finite");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 1 0'", "pos='0 0 0' quat='nan 0 0 1'") + " --site tip",
          "site 'tip' quat is not finite");
  // Finite but so large that the FK's sums could overflow.
  refused("fk-diff --model " + arm("pos='0 1e300 0.1'") + " --site tip", "body 'l2' pos is too large");
  refused("settle --model " + nan_pos + " --site tip --targets 2", "body 'l2' pos is not finite");
}

// Mass properties that no body has: MuJoCo's compiler refuses them (its one line, in either
// version's words), for dynamics-diff as for every command that loads the model; a NaN mass is
// the text check's. armkin's own check of the compiled numbers (a user's edited MjModel) is in
// dynamics_test and tests/python/test_dynamics.py.
TEST(BadInput, MassProperties) {
  const auto inertial = [](const std::string& attrs) { return arm("pos='0 0 0.1'><inertial pos='0 0 0.05' " + attrs + "/"); };
  // arm()'s l2 body gets the inertial as a child element: the attribute list closes the tag.
  const std::string negative_mass = inertial("mass='-1' diaginertia='1e-3 1e-3 1e-3'");
  refused("dynamics-diff --model " + negative_mass + " --site tip --poses 5", "mass and inertia");
  refused("dynamics-diff --model " + negative_mass + " --site tip --poses 5 --json", "mass and inertia");
  refused("fk-diff --model " + negative_mass + " --site tip --poses 5", "mass and inertia");
  refused("dynamics-diff --model " + inertial("mass='1' diaginertia='-1e-3 1e-3 1e-3'") + " --site tip", "mass and inertia");
  refused("dynamics-diff --model " + inertial("mass='1' diaginertia='1e-3 1e-3 5e-3'") + " --site tip", "A + B >= C");
  refused("dynamics-diff --model " + inertial("mass='1' diaginertia='5e-3 1e-3 1e-3'") + " --site tip", "A + B >= C");
  refused("dynamics-diff --model " + inertial("mass='1' fullinertia='1e-3 1e-3 5e-3 0 0 0'") + " --site tip", "A + B >= C");
  refused("dynamics-diff --model " + inertial("mass='1' fullinertia='1e-3 1e-3 1e-3 2e-3 0 0'") + " --site tip",
          "inertia must have positive eigenvalues");
  refused("dynamics-diff --model " + inertial("mass='nan' diaginertia='1e-3 1e-3 1e-3'") + " --site tip", "is not finite");
  refused("dynamics-diff --model " + inertial("mass='1' diaginertia='1e-3 inf 1e-3'") + " --site tip", "is not finite");
  refused("dynamics-diff --model " + arm("pos='0 0 0.1'><geom size='0.01' mass='-2'/") + " --site tip", "negative");
  refused("settle --model " + negative_mass + " --site tip --targets 2", "mass and inertia");
}

// Case 1, second half: a MuJoCo warning on a model that still loads goes to stderr, once, and
// stdout stays one JSON object. (A NaN in the text is refused now, issue 27.) The warning is one
// the linked MuJoCo gives: 2.x's full contact buffer (two arm spheres inside a post, one contact
// allowed); from 3.0 on the buffer grows, and 4.2 warns instead about the singular mass matrix of
// two coaxial hinges when it compiles the model.
TEST(BadInput, MujocoWarningGoesToStderrOnce) {
  const bool v2 = armkin::mj::rejects_mujoco3_attributes(armkin::mj::linked_version());
  const std::string joints = v2 ? "<joint name='j1' type='hinge' axis='0 0 1'/>"
                                : "<joint name='j1' type='hinge' axis='0 0 1'/><joint name='j2' type='hinge' axis='0 0 1'/>";
  const std::string xml =
      "<mujoco><size nconmax='1'/><worldbody><geom name='floor' type='plane' size='1 1 0.1'/>"
      "<geom name='post' type='cylinder' size='0.08 0.1' pos='0 0 0.1'/>"
      "<body name='l1' pos='0 0 0.1'>" + joints +
      "<geom type='sphere' size='0.02' pos='0.05 0 0' mass='0.1'/><geom type='sphere' size='0.02' pos='-0.05 0 0' mass='0.1'/>"
      "<site name='tip' pos='0.1 0 0.1'/></body></worldbody></mujoco>";
  const RunResult r = run_armkin("ik --model " + write_temp_xml(xml, "warn") + " --site tip --usable --target 0.1,0,0.2 --json");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;  // solved or not, the JSON is printed
  EXPECT_NO_THROW(r.json()) << r.out;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("armkin: MuJoCo warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(v2 ? "contact buffer is full" : "Inertia matrix is too close to singular"), std::string::npos)
      << r.err;
}

// Case 2: the direction is normalised without overflow; (1e300, 1e300, 0) is (1, 1, 0).
TEST(BadInput, HugeDirectionIsTheSameDirection) {
  const std::string base = "ik --target 0.2,0,0.15 --json --direction z:";
  const RunResult huge = run_armkin(base + "1e300,1e300,0");
  const RunResult unit = run_armkin(base + "1,1,0");
  ASSERT_EQ(unit.code, huge.code) << huge.err;
  const auto a = huge.json(), b = unit.json();
  EXPECT_EQ(a["status"], b["status"]);
  EXPECT_EQ(a["q"], b["q"]);
  EXPECT_EQ(a["residual_rad"], b["residual_rad"]);
  EXPECT_EQ(a["direction"]["reached"], b["direction"]["reached"]);
  const RunResult table = run_armkin("ik --target 0.2,0,0.15 --direction z:1e300,1e300,0");
  EXPECT_NE(table.out.find("along (0.7071, 0.7071, 0.0000)"), std::string::npos) << table.out;
  refused("ik --target 0.2,0,0.15 --direction z:0,0,0", "--direction must not be the zero vector");
  refused("ik --target 0.2,0,0.15 --direction z:1e-320,0,nan", "not a finite number");
}

// Case 3: eps beyond 1 (where the complex step overflows) is refused, not shown as 0.0.
TEST(BadInput, EpsSweepStepLimit) {
  refused("eps-sweep --eps 1e300,1e3,1,1e-6 --json", "--eps: every step must be from 1e-300 to 1 (rad or m), got 1e+300");
  refused("eps-sweep --eps 1e3", "got 1000");
  refused("eps-sweep --eps 1e-320", "got 9.99989e-321");
}

// Case 4: every count has a maximum, checked before any work.
TEST(BadInput, CountLimits) {
  refused("fk-diff --poses 1000000000", "--poses must be from 1 to 1000000, got 1000000000");
  refused("break --poses 1000001", "--poses must be from 1 to 1000000");
  refused("jacobian-diff --poses 1000001", "--poses must be from 1 to 1000000");
  refused("rank --poses 1000001", "--poses must be from 1 to 1000000");
  refused("eps-sweep --poses 100001", "--poses must be from 1 to 100000");
  refused("ik --targets 1000000000", "--targets must be from 1 to 100000, got 1000000000");
  refused("ik --compare-kdl --targets 1000000000", "--targets must be from 1 to 100000");
  refused("settle --targets 10001", "--targets must be from 1 to 10000");
  refused("kp-sweep --targets 10001", "--targets must be from 1 to 10000");
  refused("ladder --targets 10001", "--targets must be from 1 to 10000");
  std::string many = "1";
  for (int i = 0; i < 100; ++i) many += ",2";
  refused("kp-sweep --kp-list " + many, "--kp-list (the number of gains) must be from 1 to 100, got 101");
  std::string steps = "1e-3";
  for (int i = 0; i < 100; ++i) steps += ",1e-4";
  refused("eps-sweep --eps " + steps, "must be from 1 to 100, got 101");
  refused("bench --poses 0", "--poses must be from 1 to 1000000, got 0");
  refused("bench --targets 1000001", "--targets must be from 1 to 1000000");
  refused("fk-diff --poses 99999999999", "--poses");  // beyond int: CLI11's own one-line error
}

// Case 6: inputs that were silently ignored or read the wrong way.
TEST(BadInput, IgnoredOrMisreadFlags) {
  refused("ik --target ''", "--target needs at least one number, got an empty list");
  refused("ik --target 0.2,0,0.15 --from ''", "--from needs at least one number, got an empty list");
  refused("fk-diff --joints ''", "--joints");
  refused("fk-diff --model ''", "--model");
  refused("fk-diff --body ''", "--body");
  refused("ik --target 0.2,0,0.15 --targets 5", "--targets");
  refused("ik --target 0.2,0,0.15 --compare-kdl", "--compare-kdl");
  refused("ik --target 0.2,0,0.15 --timing", "--timing");
  refused("ik --direction z:0,0,1", "--direction");
  refused("ik --from 0,0,0,0,0", "--from");
  refused("ik --compare-kdl --method dls", "--method");
  refused("fk-diff --seed 99999999999999999999999", "--seed must be a whole number from 0 to 18446744073709551615");
  refused("fk-diff --seed -1", "--seed must be a whole number");
  refused("fk-diff --seed 1.5", "--seed must be a whole number");
  refused("kp-sweep --kp-list 0,100", "--kp-list: every gain must be a finite number > 0, got 0");
  refused("", "A subcommand is required; commands: fk-diff, break");
  refused("--bogus", "commands: fk-diff, break");
  refused("bench --poses 0", "--poses must be");
}

// The workspace map (#18): each refused up front, before any sampling.
TEST(BadInput, Workspace) {
  refused("workspace --voxel 0", "--voxel 0 must be above 0 m");
  refused("workspace --voxel -0.01", "--voxel -0.01 must be above 0 m");
  refused("workspace --voxel nan", "--voxel must be a finite number of metres");
  refused("workspace --voxel inf", "--voxel must be a finite number of metres");
  refused("workspace --voxel 1e-5 --samples 10", "is too small: its grids need");  // names the memory it would need
  refused("workspace --samples 0", "--samples must be from 1 to 10000000000, got 0");
  refused("workspace --samples 2e10", "--samples must be from 1 to 10000000000, got 20000000000");
  refused("workspace --samples 1e300", "--samples must be from 1 to 10000000000");
  refused("workspace --samples 1.5", "--samples 1.5 is not a whole number");
  refused("workspace --samples nan", "--samples takes a count such as 100000000 or 1e8");
  refused("workspace --samples ''", "--samples");
  refused("workspace --samples 10 --direction z:0,0,-1 --cone 0", "--cone 0 is out of range; use a half-angle in (0, 180]");
  refused("workspace --samples 10 --direction z:0,0,-1 --cone 180.5", "(0, 180]");
  refused("workspace --samples 10 --direction z:0,0,-1 --cone nan", "(0, 180]");
  refused("workspace --samples 10 --direction z:0,0,0", "zero vector");
  refused("workspace --samples 10 --direction z:0,inf,-1", "--direction");
  refused("workspace --samples 10 --cone 20", "--cone needs --direction");
  refused("workspace --samples 10 --threads 0", "--threads must be from 1 to 64, got 0");
  refused("workspace --samples 10 --out /no/such/dir",
          "--out '/no/such/dir': the folder /no/such does not exist (only the last folder is created)");
}

// One rule for every --out that names a folder (armkin/files.hpp, prepare_out_dir;
// docs/bad-input.md): the last folder is created, a missing parent or an existing file is
// refused, before any work, by each command.
TEST(BadInput, OutFolderRuleIsTheSameForEveryCommand) {
  namespace fs = std::filesystem;
  const fs::path base = armkin::test::test_temp_dir() / "out-rule";
  fs::remove_all(base);
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  for (const std::string command : {"workspace --samples 1000 --voxel 0.02", "lesson --quick"}) {
    SCOPED_TRACE(command);
    const std::string missing = (base / "missing" / "report").string();
    refused(command + " --out '" + missing + "'", "--out '" + missing + "': the folder " + (base / "missing").string() +
                                                      " does not exist (only the last folder is created)");
    EXPECT_FALSE(fs::exists(base / "missing"));
    refused(command + " --out '" + (base / "file").string() + "'",
            "--out '" + (base / "file").string() + "' is an existing file; give a folder (it is created if missing)");
    refused(command + " --out '" + (base / "file" / "x").string() + "'",
            "--out '" + (base / "file" / "x").string() + "' cannot be created: " + (base / "file").string() + " is a file");
  }
  // The last folder is created.
  const fs::path made = base / "ws";
  const auto r = armkin::test::run_armkin("workspace --samples 1000 --voxel 0.02 --json --out '" + made.string() + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(made / "workspace_top.svg"));
  for (const auto& e : fs::directory_iterator(made))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  fs::remove_all(base);
}

// Case 7: a huge target is refused with a readable line, not a 300-digit number and an inf.
TEST(BadInput, HugeTarget) {
  refused("ik --target 1e300,0,0.15", "--target is too far: each coordinate must be within 1e6 m of the origin");
  refused("ik --target 0.1,0,nan", "not a finite number");
  refused("ik --target 0.1,0", "--target needs 3 numbers, got 2");
}

// The older cases: missing or malformed model, unknown names, out-of-range flags.
TEST(BadInput, OlderCases) {
  refused("fk-diff --model /no/such/file.xml", "model file '/no/such/file.xml' not found");
  refused("fk-diff --model /tmp", "model file '/tmp' is not a regular file: it is a directory");
  refused("fk-diff --model " + write_temp_xml("<mujoco><worldbody></worldbod></mujoco>", "bad"), "is not well-formed XML");
  refused("fk-diff --model " + write_temp_xml("", "empty"), "is neither MJCF nor URDF");
  refused("fk-diff --site nope", "unknown site 'nope'; sites: baseframe, gripperframe");
  refused("fk-diff --body nope", "unknown body 'nope'; bodies: world, base");
  refused("fk-diff --joints shoulder_pan,elbow", "joint 'elbow' is unknown");
  refused("fk-diff --joints shoulder_pan,shoulder_pan", "named twice");
  refused("fk-diff --site gripperframe --body base", "--site");
  refused("fk-dif", "unknown command 'fk-dif'; commands: fk-diff");
  refused("fk-diff --poses 0", "--poses must be from 1 to 1000000, got 0");
  refused("fk-diff --offsets-from typed", "unknown --offsets-from 'typed'; sources: compiled (MuJoCo's compiled model), text");
  refused("ik --target 0.2,0,0.15 --method newton", "--method: unknown IK method 'newton'; methods: default, dls");
  refused("settle --seconds 0", "--seconds must be a finite number in (0, 3600], got 0");
  refused("settle --kp -3", "--kp: every gain must be a finite number > 0, got -3");
  refused("break --swap 0,0", "--swap: the link offsets to swap must be two different ones");
  refused("lesson --out ''", "--out: needs a value, got an empty value");
}

// `armkin render`: every flag is checked before anything is drawn, and a build without OSMesa
// says so in one line. Nothing of these writes a file.
TEST(BadInput, Render) {
  const std::string out = (armkin::test::test_temp_dir() / "bad.png").string();
  const std::string ok = " --out '" + out + "'";
  refused("render --pose 0,0,0,0" + ok, "--pose: needs 5 joint values (shoulder_pan, shoulder_lift, elbow_flex, wrist_flex, wrist_roll), got 4");
  refused("render --pose 0,0,2,0,0" + ok, "--pose: joint elbow_flex: 2 is outside its range [-1.69, 1.69] rad");
  refused("render --pose 0,0,nan,0,0" + ok, "--pose: joint elbow_flex: nan is not finite (its range is [-1.69, 1.69] rad)");
  refused("render --pose 0,0,inf,0,0" + ok, "--pose: joint elbow_flex: inf is not finite");
  refused("render --pose 0,x,0,0,0" + ok, "--pose: 'x' is not a number");
  refused("render --pose 0,0,0,0,0 --ghost 0,0,0,0,3" + ok, "--ghost: joint wrist_roll: 3 is outside its range");
  refused("render --pose 0,0,0,0,0 --frames gripperframe,tip" + ok,
          "--frames: no site or body 'tip'; sites: baseframe, gripperframe; bodies: world, base");
  refused("render --pose 0,0,0,0,0 --size 5000x300" + ok, "--size: each side must be from 16 to 4096 pixels, got '5000x300'");
  refused("render --pose 0,0,0,0,0 --size 8x300" + ok, "--size: each side must be from 16 to 4096 pixels");
  refused("render --pose 0,0,0,0,0 --size 800" + ok, "--size takes WxH in whole pixels (e.g. 800x600), got '800'");
  refused("render --pose 0,0,0,0,0 --target 0,0,nan" + ok, "--target: 'nan' is not a finite number");
  refused("render --pose 0,0,0,0,0 --target 0,0" + ok, "--target needs 3 numbers, got 2");
  refused("render --pose 0,0,0,0,0 --camera fitt" + ok, "--camera: 'fitt' is not a number");
  refused("render --pose 0,0,0,0,0 --size 80.5x60" + ok, "--size takes WxH");
  refused("render --pose 0,0,0,0,0 --camera 1,2,3" + ok, "--camera needs 6 numbers, got 3");
  refused("render --pose 0,0,0,0,0 --camera 0,-95,1,0,0,0" + ok, "--camera: the elevation (the second number) must be from -90 to 90");
  refused("render --pose 0,0,0,0,0 --camera 0,-20,0,0,0,0" + ok, "--camera: the distance (the third number) must be > 0 m");
  refused("render --pose 0,0,0,0,0 --camera 0,-20,nan,0,0,0" + ok, "--camera: 'nan' is not a finite number");
  refused("render --pose 0,0,0,0,0 --out /no/such/folder/a.png", "--out '/no/such/folder/a.png': the folder /no/such/folder does not exist");
  refused("render --pose 0,0,0,0,0 --out /tmp", "--out '/tmp' is not a regular file: it is a directory; give a file name");
  refused("render --pose 0,0,0,0,0 --out ''", "--out: needs a value, got an empty value");
  refused("render" + ok, "--pose is required");
  EXPECT_FALSE(std::filesystem::exists(out));
}

// ---------------------------------------------------------------------------- issue 27

// A two-link URDF arm (end body l2) with `joint1` as the first joint's attributes and `origin1`
// as its origin's.
std::string urdf_arm(const std::string& joint1, const std::string& origin1 = "xyz='0 0 0.1' rpy='0 0 0'",
                     const std::string& stem = "arm") {
  return write_temp_xml(
      "<robot name='r'>\n"
      "  <link name='base'/>\n"
      "  <link name='l1'><inertial><mass value='0.1'/><inertia ixx='1e-4' ixy='0' ixz='0' iyy='1e-4' iyz='0' izz='1e-4'/></inertial></link>\n"
      "  <link name='l2'><inertial><mass value='0.1'/><inertia ixx='1e-4' ixy='0' ixz='0' iyy='1e-4' iyz='0' izz='1e-4'/></inertial></link>\n"
      "  <joint name='j1' " + joint1 + "><parent link='base'/><child link='l1'/><origin " + origin1 + "/><axis xyz='0 0 1'/>\n"
      "    <limit lower='-1' upper='1' effort='1' velocity='1'/></joint>\n"
      "  <joint name='j2' type='revolute'><parent link='l1'/><child link='l2'/><origin xyz='0 0 0.1'/><axis xyz='0 1 0'/>\n"
      "    <limit lower='-1' upper='1' effort='1' velocity='1'/></joint>\n"
      "</robot>\n",
      stem);
}

// Item 1: a URDF joint type outside URDF's list crashed MuJoCo 2.2.2 (exit 139, no message) in
// every command, model-diff and --reader urdfdom included.
TEST(BadInput, UrdfJointTypes) {
  const std::string good = urdf_arm("type='revolute'", "xyz='0 0 0.1' rpy='0 0 0'", "good");
  const std::string valid = "use revolute, continuous, prismatic, fixed or planar";
  for (const std::string type : {"Revolute", "REVOLUTE", "Continuous", "banana", "ball", "spherical", "", " revolute",
                                 "revolute ", "hinge", "inf"}) {
    const std::string bad = urdf_arm("type='" + type + "'");
    const std::string needle = "joint 'j1' has type \"" + type + "\", which is not a URDF joint type; " + valid;
    refused("fk-diff --model " + bad + " --body l2 --poses 5", needle);
    refused("fk-diff --model " + bad + " --body l2 --poses 5 --json", needle);
    refused("fk-diff --model " + bad + " --body l2 --poses 5 --reader urdfdom", needle);
    refused("model-diff " + good + " " + bad + " --frame-a l2 --frame-b l2 --poses 5", needle);
    refused("model-diff " + bad + " " + good + " --frame-a l2 --frame-b l2 --poses 5 --json", needle);
    refused("ik --model " + bad + " --body l2 --target 0,0,0.2", needle);
    refused("jacobian-diff --model " + bad + " --body l2 --poses 5", needle);
    refused("settle --model " + bad + " --body l2 --targets 2", needle);
  }
  refused("fk-diff --model " + urdf_arm("type='Revolute'") + " --body l2", "(types are lower case)");
  refused("fk-diff --model " + urdf_arm("") + " --body l2", "joint 'j1' has no type; " + valid);
  refused("model-diff " + good + " " + urdf_arm("") + " --frame-a l2 --frame-b l2", "joint 'j1' has no type");
  refused("fk-diff --model " + urdf_arm("type='floating'") + " --body l2",
          " makes it a free joint, allowed only on a top-level body, and armkin keeps every link a body; " + valid);
  refused("fk-diff --model " + urdf_arm("type='floating'") + " --body l2", "joint 'j1' is floating: MuJoCo ");
  // The valid ones still load.
  for (const std::string type : {"revolute", "continuous", "prismatic", "fixed"}) {
    SCOPED_TRACE(type);
    const RunResult r = run_armkin("fk-diff --model " + urdf_arm("type='" + type + "'") + " --body l2 --poses 5 --json");
    EXPECT_EQ(r.code, 0) << r.err;
  }
}

// Item 2: a non-finite number in the text. MuJoCo 2.2.2 makes a whole vector zeros when its first
// entry is nan (and only warns), so the compiled numbers were finite and wrong: a link offset
// of (0, 0, 0) that fk-diff passed and model-diff called "same arm".
TEST(BadInput, NonFiniteNumbersInTheModelText) {
  const std::string every = "; every number in a model file must be finite";
  for (const std::string nan : {"nan", "NaN", "NAN", "-nan", "+nan", "nan(1)"}) {
    const std::string m = arm("pos='" + nan + " -0.028 0'");
    const std::string needle = "body 'l2' pos is not finite (\"" + nan + " -0.028 0\", entry 1 is " + nan + ")" + every;
    refused("fk-diff --model " + m + " --site tip --poses 5", needle);
    refused("fk-diff --model " + m + " --site tip --poses 5 --offsets-from text", needle);
    refused("break --model " + m + " --site tip --poses 5", needle);
    refused("rank --model " + m + " --site tip --poses 5", needle);
    refused("eps-sweep --model " + m + " --site tip --poses 5", needle);
    refused("workspace --model " + m + " --site tip --samples 10", needle);
    refused("model-diff " + m + " " + arm("pos='0 -0.028 0'") + " --frame-a tip --frame-b tip --poses 5", needle);
  }
  for (const std::string inf : {"inf", "-inf", "INF", "Infinity", "-infinity", "1e999", "-1e400", "1e+309"}) {
    refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 " + inf + " 0'") + " --site tip",
            "joint 'j2' axis is not finite (\"0 " + inf + " 0\", entry 2 is " + inf + ")");
  }
  // Other attributes of the chain's elements, and of the ones beside it.
  refused("fk-diff --model " + arm("pos='0 0 0.1' euler='0 0 nan'") + " --site tip", "body 'l2' euler is not finite");
  refused("fk-diff --model " + arm("pos='0 0 0.1' axisangle='nan 0 1 1'") + " --site tip", "body 'l2' axisangle");
  refused("fk-diff --model " + arm("pos='0 0 0.1' xyaxes='nan 0 0 0 1 0'") + " --site tip", "body 'l2' xyaxes");
  refused("fk-diff --model " + arm("pos='0 0 0.1' zaxis='NaN 0 1'") + " --site tip", "body 'l2' zaxis");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 1 0' range='nan 1' limited='true'") + " --site tip",
          "joint 'j2' range is not finite (\"nan 1\", entry 1 is nan)");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 1 0' armature='inf'") + " --site tip", "joint 'j2' armature");
  refused("fk-diff --model " + arm("pos='0 0 0.1'", "axis='0 1 0'", "pos='0 0 0.1' size='nan'") + " --site tip",
          "site 'tip' size");
  // Before this issue, geoms off the chain were "not armkin's concern": their NaN was a warning.
  refused("fk-diff --model " + write_temp_xml(
              "<mujoco><worldbody><geom type='sphere' size='0.1' rgba='nan 0 0 1' pos='1 1 0'/>"
              "<body name='l1' pos='0 0 0.1'><joint name='j1' type='hinge' axis='0 0 1'/><geom size='0.02' mass='0.1'/>"
              "<site name='tip' pos='0.1 0 0'/></body></worldbody></mujoco>", "offchain") + " --site tip --poses 5 --json",
          "worldbody geom rgba is not finite");
  refused("fk-diff --model " + write_temp_xml(
              "<mujoco><default><default class='arm'><joint range='-1 inf'/></default></default><worldbody>"
              "<body name='l1' pos='0 0 0.1' childclass='arm'><joint name='j1' axis='0 0 1'/><geom size='0.02' mass='0.1'/>"
              "<site name='tip' pos='0.1 0 0'/></body></worldbody></mujoco>", "default") + " --site tip",
          "default class 'arm' joint range is not finite");
  // In an included file: that file and its line are named.
  const std::string part = write_temp_xml(
      "<mujoco>\n<body name='l2' pos='0 0 0.1'>\n<joint name='j2' axis='0 1 0' ref='nan'/><geom size='0.02' mass='0.1'/>"
      "<site name='tip'/></body>\n</mujoco>", "part");
  const std::string main = write_temp_xml(
      "<mujoco><worldbody><body name='l1' pos='0 0 0.1'><joint name='j1' axis='0 0 1'/><geom size='0.02' mass='0.1'/>"
      "<include file='" + part + "'/></body></worldbody></mujoco>", "main");
  refused("fk-diff --model " + main + " --site tip", "included file '" + part + "' line 3: joint 'j2' ref is not finite");
  refused("fk-diff --model " + main + " --site tip --offsets-from text", "included file '" + part + "' line 3");
  refused("model-diff " + main + " " + main + " --frame-a tip --frame-b tip", "joint 'j2' ref is not finite");
  // URDF: the model-diff case (an origin rpy starting with nan), and its other numbers.
  const std::string good = urdf_arm("type='revolute'", "xyz='0 0 0.1' rpy='0 0 0'", "good");
  const std::string rpy = urdf_arm("type='revolute'", "xyz='0 0 0.1' rpy='nan 0.3 0'");
  refused("model-diff " + good + " " + rpy + " --frame-a l2 --frame-b l2 --poses 5",
          "joint 'j1' origin rpy is not finite (\"nan 0.3 0\", entry 1 is nan)" + every);
  refused("fk-diff --model " + rpy + " --body l2 --reader urdfdom", "joint 'j1' origin rpy is not finite");
  refused("fk-diff --model " + urdf_arm("type='revolute'", "xyz='NaN 0 0.1'") + " --body l2", "joint 'j1' origin xyz");
  refused("ik --model " + urdf_arm("type='revolute'", "xyz='0 0 0.1' rpy='0 -inf 0'") + " --body l2 --target 0,0,0.2",
          "joint 'j1' origin rpy");
}

// Strings that read like numbers are names, not numbers.
TEST(BadInput, NamesThatReadLikeNanAreNames) {
  const std::string m = write_temp_xml(
      "<mujoco><worldbody><body name='nan' pos='0 0 0.1'><joint name='inf' axis='0 0 1'/><geom size='0.02' mass='0.1'/>"
      "<site name='Infinity' pos='0.1 0 0'/></body></worldbody></mujoco>", "names");
  const RunResult r = run_armkin("fk-diff --model " + m + " --site Infinity --joints inf --poses 5 --json");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

// Item 3: thread counts. The CLI's --threads and the library share one limit (64).
TEST(BadInput, ThreadCounts) {
  refused("workspace --samples 10 --threads 0", "--threads must be from 1 to 64, got 0");
  refused("workspace --samples 10 --threads -1", "--threads must be from 1 to 64, got -1");
  refused("workspace --samples 10 --threads 65", "--threads must be from 1 to 64, got 65");
  refused("workspace --samples 10 --threads 1000000", "--threads must be from 1 to 64, got 1000000");
  refused("workspace --samples 10 --threads 99999999999", "--threads");  // beyond int: CLI11's own line
}


// Memory sized by the input, under an address-space limit (`ulimit -v`, KiB): refused before it
// is allocated, naming the flag, with exit 2; a run within the limit gives its result. ASan's
// shadow memory needs an unlimited address space: not in the sanitized build.
TEST(BadInput, MemoryUnderAnAddressSpaceLimit) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan needs an unlimited address space";
#endif
  const auto limited = [](const std::string& kib, const std::string& args) {
    const auto dir = test_temp_dir() / "limited";
    std::filesystem::create_directories(dir);
    const std::string cmd = "ulimit -v " + kib + "; exec " + armkin_binary() + " " + args + " >" + (dir / "out").string() +
                            " 2>" + (dir / "err").string() + " </dev/null";
    const int status = std::system(("sh -c '" + cmd + "'").c_str());
    RunResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(dir / "out");
    r.err = slurp(dir / "err");
    return r;
  };
  for (const std::string& args : {std::string("workspace --voxel 0.0008 --samples 1000"),
                                  std::string("workspace --voxel 0.001 --samples 1000 --threads 2"),
                                  std::string("workspace --voxel 0.0011 --samples 1000 --usable --json")}) {
    SCOPED_TRACE(args);
    const RunResult r = limited("1000000", args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_EQ(r.err.rfind("armkin: error: --voxel ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("allowed (the address-space limit (ulimit -v) less what is mapped); use a larger voxel"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");
  }
  const RunResult ok = limited("1000000", "workspace --voxel 0.01 --samples 1000 --json");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_GT(ok.json()["reachable"]["all_l"].get<double>(), 0);

  // The pose counts' arrays grow with the chain: 1e6 poses of a 201-joint chain need 1.6 GB.
  std::string xml = "<mujoco><worldbody>", close;
  for (int i = 0; i < 67; ++i) {
    xml += "<body name='b" + std::to_string(i) + "' pos='0 0 0.01'>";
    for (const char* axis : {"1 0 0", "0 1 0", "0 0 1"})
      xml += "<joint name='j" + std::to_string(i) + axis[0] + axis[2] + "' axis='" + axis + "' range='-1 1'/>";
    xml += "<geom size='0.005' mass='0.01'/>";
    close += "</body>";
  }
  const std::string model = write_temp_xml(xml + close + "</worldbody></mujoco>", "joints201");
  for (const std::string command : {"fk-diff", "jacobian-diff", "rank"}) {
    const std::string args = command + " --model " + model + " --body b66 --poses ";
    SCOPED_TRACE(args);
    const RunResult r = limited("1000000", args + "1000000");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_EQ(r.err.rfind("armkin: error: --poses 1000000 need 1.6", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("allowed (the address-space limit (ulimit -v) less what is mapped)"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(limited("1000000", args + "20 --json").code, 0);
  }
}

// ---------------------------------------------------------------------------- issue 27, items 4-11

// Item 4: a huge or tiny --direction is the unit direction, in workspace as in ik.
TEST(BadInput, WorkspaceDirectionOfAnyScale) {
  const std::string base = "workspace --samples 20000 --voxel 0.02 --json --direction ";
  const auto dexterous = [&](const std::string& d) {
    const RunResult r = run_armkin(base + d);
    EXPECT_EQ(r.code, 0) << d << ": " << r.err;
    return r.code == 0 ? r.json()["dexterous"] : nlohmann::json();
  };
  const auto down = dexterous("z:0,0,-1");
  EXPECT_GT(down["all_l"].get<double>(), 0);
  EXPECT_EQ(dexterous("z:0,0,-1e200"), down);
  EXPECT_EQ(dexterous("z:0,0,-1e-300"), down);
  EXPECT_EQ(dexterous("z:0,0,-4.9e-324"), down);  // subnormal: still a direction
  const auto x = dexterous("x:1,0,0");
  EXPECT_EQ(dexterous("x:1e-300,0,0"), x);
  EXPECT_EQ(dexterous("x:1e308,0,0"), x);
  EXPECT_EQ(dexterous("y:1e300,1e300,0"), dexterous("y:1,1,0"));
  refused("workspace --samples 10 --direction z:0,0,0", "zero vector");
  refused("workspace --samples 10 --direction z:-0,0,0", "zero vector");
}

// Items 9 and 10: workspace's empty values and a voxel that overflows the volumes.
TEST(BadInput, WorkspaceEmptyValuesAndHugeVoxel) {
  refused("workspace --samples 10 --direction ''", "--direction");
  refused("workspace --samples 10 --out ''", "--out");
  refused("workspace --samples 10 --voxel 1e300", "--voxel 1e+300 is too large; use at most 10 m");
  refused("workspace --samples 10 --voxel 11", "is too large");
}

// A voxel coarser than a tenth of the arm's reach measures no volume: --voxel 10 gave 1000 L
// "converged" and a 6.4 m envelope for a 0.44 m arm. Refused naming the reach and the largest.
TEST(BadInput, WorkspaceVoxelAboveATenthOfTheReach) {
  for (const std::string v : {"10", "0.2", "0.05"})
    refused("workspace --samples 10 --voxel " + v, "m is more than a tenth of the arm's reach (");
  refused("workspace --samples 10 --voxel 0.2 --json", "too coarse to measure a volume; use at most 0.0");
  // A tiny arm: one slide of 0.1 m, so at most 1 cm.
  const std::string tiny = write_temp_xml("<mujoco><worldbody><body name='b' pos='0 0 0.2'><joint name='s' type='slide' "
                                          "axis='1 0 0' range='0 0.1' limited='true'/><geom type='sphere' size='0.01'/>"
                                          "<site name='tip'/></body></worldbody></mujoco>", "tiny");
  refused("workspace --model " + tiny + " --site tip --samples 10 --voxel 0.02",
          "--voxel 0.02 m is more than a tenth of the arm's reach (0.1 m), too coarse to measure a volume; use at most 0.01 m");
  const RunResult ok = run_armkin("workspace --model " + tiny + " --site tip --samples 1000 --voxel 0.01 --json");
  EXPECT_EQ(ok.code, 0) << ok.err;
}

// Two-link arms for model-diff: j2's type and range vary.
std::string md_arm(const std::string& j2, const std::string& stem = "md") {
  return write_temp_xml("<mujoco><compiler angle='radian'/><worldbody><body name='l1' pos='0 0 0.1'>"
                        "<joint name='j1' type='hinge' axis='0 0 1' limited='true' range='-1 1'/><geom size='0.02' mass='0.1'/>"
                        "<body name='l2' pos='0 0 0.1'><joint name='j2' " + j2 + "/><geom size='0.02' mass='0.1'/>"
                        "<site name='tip' pos='0.1 0 0.05'/></body></body></worldbody></mujoco>",
                        stem);
}

// Item 4: model-diff's confident wrong answers.
TEST(BadInput, ModelDiffWrongAnswers) {
  const std::string so101 = embedded_so101();
  // Fewer residuals than parameters (12 rows per pose, 17 parameters for --fit all of SO-101).
  refused("model-diff " + so101 + " " + so101 + " --poses 1", "--poses 1 gives 12 residuals for the 17 parameters of --fit all; give --poses 2 or more");
  refused("model-diff " + so101 + " " + so101 + " --poses 1 --json", "residuals for the 17 parameters");
  // An empty path is not the embedded model.
  refused("model-diff '' " + so101, "got an empty value");
  refused("model-diff " + so101 + " ''", "got an empty value");
  // A slide paired with a hinge, by name or by the map.
  const std::string hinge = md_arm("type='hinge' axis='0 1 0' limited='true' range='-1 1'", "hinge");
  const std::string slide = md_arm("type='slide' axis='0 1 0' limited='true' range='-0.1 0.1'", "slide");
  const std::string type_needle = "joint 'j2' of model A is a hinge and joint 'j2' of model B is a slide; a pair must be of one type";
  refused("model-diff " + hinge + " " + slide + " --frame-a tip --frame-b tip --poses 20", type_needle);
  refused("model-diff " + hinge + " " + slide + " --frame-a tip --frame-b tip --poses 20 --joint-map j1:j1,j2:j2", type_needle);
  refused("model-diff " + slide + " " + hinge + " --frame-a tip --frame-b tip --poses 20 --fit none",
          "joint 'j2' of model A is a slide and joint 'j2' of model B is a hinge");
  // Disjoint ranges: no pose lies within both.
  const std::string low = md_arm("type='hinge' axis='0 1 0' limited='true' range='-1 -0.5'", "low");
  const std::string high = md_arm("type='hinge' axis='0 1 0' limited='true' range='0.5 1'", "high");
  refused("model-diff " + low + " " + high + " --frame-a tip --frame-b tip --poses 20",
          "the ranges of joint 'j2' of model A [-1, -0.5] rad and joint 'j2' of model B [0.5, 1] rad do not overlap");
  const std::string touch = md_arm("type='hinge' axis='0 1 0' limited='true' range='-0.5 0.5'", "touch");
  refused("model-diff " + low + " " + touch + " --frame-a tip --frame-b tip --poses 20", "do not overlap");  // one point only
  // A partial --joint-map held the others at zero while saying "same arm".
  refused("model-diff " + so101 + " " + so101 + " --joint-map shoulder_pan:shoulder_pan",
          "--joint-map leaves joint 'shoulder_lift' of model A's path to 'gripperframe' unpaired");
  refused("model-diff " + so101 + " " + so101 + " --joint-map ''", "--joint-map");
  // The message names --joint-map only when one was given.
  const std::string other = md_arm("type='hinge' axis='0 1 0' limited='true' range='-1 1'", "other");
  const RunResult mismatch = run_armkin("model-diff " + so101 + " " + other + " --frame-b tip");
  EXPECT_EQ(mismatch.code, 2);
  EXPECT_EQ(mismatch.err.find("--joint-map names"), std::string::npos) << mismatch.err;
}

// Item 4: a slide's offset is in metres, a hinge's in degrees (model-diff's verdict and table).
TEST(BadInput, ModelDiffSlideOffsetInMetres) {
  const std::string a = md_arm("type='slide' axis='0 1 0' limited='true' range='-0.1 0.1'", "sa");
  const std::string b = md_arm("type='slide' axis='0 1 0' limited='true' range='-0.1 0.1' ref='0.003'", "sb");
  const RunResult r = run_armkin("model-diff " + a + " " + b + " --frame-a tip --frame-b tip --poses 200 --fit zeros");
  ASSERT_EQ(r.code, 0) << r.err;
  // The fitted zeros' table: j2's in mm, and so is the verdict.
  EXPECT_NE(r.out.find("j2                             -3.00000 mm "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("joint j2's zero differs by -3.0 mm"), std::string::npos) << r.out;
}

// Item 4: the rank warning when the poses do not determine the fit.
TEST(BadInput, ModelDiffRankWarning) {
  const std::string so101 = embedded_so101();
  const RunResult few = run_armkin("model-diff " + so101 + " " + so101 + " --poses 2 --json");
  ASSERT_EQ(few.code, 0) << few.err;
  const RunResult many = run_armkin("model-diff " + so101 + " " + so101 + " --poses 200 --json");
  ASSERT_EQ(many.code, 0) << many.err;
  const int rank_few = few.json()["fit"]["rank"], rank_many = many.json()["fit"]["rank"];
  const std::string verdict_few = few.json()["verdict"], verdict_many = many.json()["verdict"];
  EXPECT_EQ(verdict_many.find("warning"), std::string::npos) << verdict_many;
  if (rank_few < rank_many) {
    // A rank-deficient fit names no fitted value; it says how many poses reach the full rank.
    const int needed = few.json()["fit"]["poses_needed"];
    EXPECT_GT(needed, 2);
    EXPECT_NE(verdict_few.find("too few poses for the fit: its rank is " + std::to_string(rank_few) + " on 2 poses"),
              std::string::npos) << verdict_few;
    EXPECT_NE(verdict_few.find("--poses " + std::to_string(needed) + " or more reaches rank " + std::to_string(rank_many)),
              std::string::npos) << verdict_few;
    EXPECT_EQ(verdict_few.find("same arm"), std::string::npos) << verdict_few;
  }
  EXPECT_EQ(many.json()["fit"]["poses_needed"], 0);
  // Other counts and fits: one pose of --fit frames (12 parameters), three of --fit all.
  for (const std::string args : {" --poses 1 --fit frames --json", " --poses 3 --fit all --json", " --poses 1 --fit zeros --json"}) {
    SCOPED_TRACE(args);
    const RunResult r = run_armkin("model-diff " + so101 + " " + so101 + args);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto fit = r.json()["fit"];
    const std::string verdict = r.json()["verdict"];
    if (fit["rank"].get<int>() < fit["identifiable"].get<int>()) {
      EXPECT_NE(verdict.find("too few poses for the fit"), std::string::npos) << verdict;
      EXPECT_GT(fit["poses_needed"].get<int>(), 0);
    } else {
      EXPECT_EQ(fit["poses_needed"], 0);
      EXPECT_EQ(verdict.find("too few poses"), std::string::npos) << verdict;
    }
  }
}

// Item 4: URDF limits, read the same by both readers.
TEST(BadInput, UrdfLimits) {
  const std::string swapped = write_temp_xml(
      "<robot name='r'>\n  <link name='base'/>\n  <link name='l1'/>\n"
      "  <joint name='j1' type='revolute'><parent link='base'/><child link='l1'/><axis xyz='0 0 1'/>\n"
      "    <limit lower='1' upper='-1' effort='1' velocity='1'/></joint>\n</robot>\n", "swapped");
  const std::string none = write_temp_xml(
      "<robot name='r'>\n  <link name='base'/>\n  <link name='l1'/>\n"
      "  <joint name='j1' type='revolute'><parent link='base'/><child link='l1'/><axis xyz='0 0 1'/></joint>\n</robot>\n",
      "nolimit");
  const std::string prismatic = write_temp_xml(
      "<robot name='r'>\n  <link name='base'/>\n  <link name='l1'/>\n"
      "  <joint name='j1' type='prismatic'><parent link='base'/><child link='l1'/><axis xyz='0 0 1'/>\n"
      "    <limit lower='0.2' upper='0.1' effort='1' velocity='1'/></joint>\n</robot>\n", "prismatic");
  const std::string mimic = write_temp_xml(
      "<robot name='r'>\n  <link name='base'/>\n  <link name='l1'/>\n  <link name='l2'/>\n"
      "  <joint name='j1' type='revolute'><parent link='base'/><child link='l1'/><axis xyz='0 0 1'/>\n"
      "    <limit lower='-1' upper='1' effort='1' velocity='1'/></joint>\n"
      "  <joint name='j2' type='revolute'><parent link='l1'/><child link='l2'/><axis xyz='0 1 0'/>\n"
      "    <limit lower='-1' upper='1' effort='1' velocity='1'/>\n    <mimic joint='j1'/></joint>\n</robot>\n", "mimic");
  for (const std::string reader : {"", " --reader urdfdom"}) {
    refused("fk-diff --model " + swapped + " --body l1 --poses 5" + reader,
            "line 4: joint 'j1': <limit> has lower 1 above upper -1; an empty range has no pose");
    refused("fk-diff --model " + prismatic + " --body l1 --poses 5" + reader, "has lower 0.2 above upper 0.1");
    refused("fk-diff --model " + none + " --body l1 --poses 5" + reader,
            "line 4: joint 'j1' is revolute and has no <limit>");
    refused("fk-diff --model " + mimic + " --body l2 --poses 5" + reader, "line 9: joint 'j2' has <mimic>");
  }
  refused("model-diff " + swapped + " " + swapped + " --frame-a l1 --frame-b l1", "above upper");
  refused("ik --model " + none + " --body l1 --target 0,0,0", "has no <limit>");
}

// Item 10: MuJoCo's line number in a URDF error is the line of the user's file, not of armkin's
// edited copy (which has a <mujoco><compiler> added and is printed anew).
TEST(BadInput, UrdfErrorLineIsTheUsersLine) {
  const std::string urdf = write_temp_xml(
      "<robot name='r'>\n\n\n  <link name='base'/>\n  <link name='l1'/>\n"
      "  <joint name='j1' type='revolute'><parent link='base'/><child link='nope'/><axis xyz='0 0 1'/>\n"
      "    <limit lower='-1' upper='1' effort='1' velocity='1'/></joint>\n</robot>\n", "line");
  refused("fk-diff --model " + urdf + " --body l1", "Element 'joint', line 6");
}

// Item 11: the body count is bounded before MuJoCo compiles (2000 links took 76 s).
TEST(BadInput, BodyCount) {
  std::string links, joints;
  for (int i = 0; i <= 1001; ++i) links += "<link name='l" + std::to_string(i) + "'/>";
  for (int i = 0; i < 1001; ++i)
    joints += "<joint name='j" + std::to_string(i) + "' type='fixed'><parent link='l" + std::to_string(i) +
              "'/><child link='l" + std::to_string(i + 1) + "'/></joint>";
  const std::string urdf = write_temp_xml("<robot name='many'>" + links + joints + "</robot>", "many");
  refused("fk-diff --model " + urdf + " --body l3", "has 1002 <link> elements; armkin loads at most 1000");
  std::string bodies;
  for (int i = 0; i < 1001; ++i) bodies += "<body name='b" + std::to_string(i) + "'><geom size='0.1'/></body>";
  const std::string mjcf = write_temp_xml("<mujoco><worldbody>" + bodies + "</worldbody></mujoco>", "many");
  refused("fk-diff --model " + mjcf + " --body b3", "has 1001 <body> elements; armkin loads at most 1000");
}

// Item 4 and 5 and 9 and 10: calibrate.
TEST(BadInput, Calibrate) {
  const std::string header = "shoulder_pan,shoulder_lift,elbow_flex,wrist_flex,wrist_roll,x,y,z\n";
  const std::string huge = write_temp_xml(header + "0,0,0,0,0,0.1,0.2,1e308\n0,0.1,0,0,0,0.1,0.2,0.3\n", "huge");
  refused("calibrate --data " + huge, "column 'z': 1e+308 m is beyond 1000 m from the origin");
  refused("calibrate --data /dev/zero", "data file '/dev/zero' is not a regular file");
  refused("calibrate --data /tmp", "data file '/tmp' is not a regular file: it is a directory");
  refused("calibrate --data ''", "--data");
  const std::string fifo = testing::TempDir() + "armkin_bad_input_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  refused("calibrate --data " + fifo, "is not a regular file");  // no hang
  refused("calibrate --simulate --poses 20 --no-sweep --write-model " + fifo, "--write-model '" + fifo + "' is not a regular file: it is a FIFO");
  std::remove(fifo.c_str());
  // Flags of the other mode.
  for (const std::string flag : {"--poses 20", "--noise 0.001", "--no-sweep"})
    refused("calibrate --data " + huge + " " + flag, "applies to --simulate only, not to --data");
  refused("calibrate --data " + huge + " --simulate-params zeros", "--simulate-params needs --simulate");
  for (const std::string flag : {"--degrees", "--expected-noise 0.001", "--allow-out-of-range"})
    refused("calibrate --simulate " + flag, "applies to --data only, not to --simulate");
  // --expected-noise below its floor was raised to 1e-9 m in silence: refused, as 0 and above 0.1 m are.
  for (const std::string v : {"0", "1e-12", "1e-10", "9.99e-10", "-0.001", "0.5", "nan"})
    refused("calibrate --data " + huge + " --expected-noise " + v, "--expected-noise must be within [1e-09, 0.1] m, got ");
  refused("calibrate --data " + huge + " --expected-noise 1e-12", "got 1e-12 (below the floor: residuals under it are rounding, not noise)");
  const RunResult noise = run_armkin("calibrate --simulate --noise 1e300");
  EXPECT_EQ(noise.code, 2);
  EXPECT_NE(noise.err.find("--noise must be from 0 to 0.1, got 1e+300"), std::string::npos) << noise.err;
  EXPECT_LT(noise.err.size(), 120u) << noise.err;
  refused("calibrate --simulate --holdout ''", "--holdout");
  refused("calibrate --simulate --write-model ''", "--write-model");
  refused("calibrate --simulate --write-model /no/such/dir/out.xml", "--write-model '/no/such/dir/out.xml': the folder /no/such/dir does not exist");
}

// Item 6: --write-model is atomic: a model that does not load back never replaces a file.
TEST(BadInput, WriteModelIsAtomic) {
  // Unnamed joints: the calibrated file cannot name the chain, so its load-back fails.
  const std::string unnamed = write_temp_xml(
      "<mujoco><worldbody><body name='l1' pos='0 0 0.1'><joint type='hinge' axis='0 0 1' limited='true' range='-1 1'/>"
      "<geom size='0.02' mass='0.1'/><body name='l2' pos='0 0 0.1'><joint type='hinge' axis='0 1 0' limited='true' range='-1 1'/>"
      "<geom size='0.02' mass='0.1'/><site name='tip' pos='0.1 0 0.05'/></body></body></worldbody></mujoco>", "unnamed");
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / ("armkin_write_model_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path target = dir / "out.xml";
  std::ofstream(target) << "precious";
  const RunResult r = run_armkin("calibrate --model " + unnamed + " --site tip --simulate --poses 30 --no-sweep --params zeros --write-model " + target.string());
  if (r.code != 0) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_EQ(slurp(target), "precious");
  }
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "no temporary file is left behind";
  // A model file named a--b: its name goes into an XML comment, which may not hold "--".
  const std::filesystem::path dashed = dir / "a--b.xml";
  std::filesystem::copy_file(md_arm("type='hinge' axis='0 1 0' limited='true' range='-1 1'", "dash"), dashed,
                             std::filesystem::copy_options::overwrite_existing);
  const std::filesystem::path out = dir / "dashed-out.xml";
  const RunResult d = run_armkin("calibrate --model " + dashed.string() + " --site tip --simulate --poses 30 --no-sweep --params zeros --write-model " + out.string());
  ASSERT_EQ(d.code, 0) << d.err;
  const RunResult back = run_armkin("fk-diff --model " + out.string() + " --site tip --poses 5");
  EXPECT_EQ(back.code, 0) << back.err;
  const std::string text = slurp(out);
  const size_t open = text.find("<!--"), close = text.find("-->", open + 4);
  ASSERT_NE(close, std::string::npos);
  EXPECT_EQ(text.substr(open + 4, close - open - 4).find("--"), std::string::npos) << text.substr(open, close - open + 3);
  std::filesystem::remove_all(dir);
}

// Item 4: calibrate --simulate perturbs a slide's zero in metres, and reports it in m.
TEST(BadInput, CalibrateSlideUnits) {
  const std::string slide = md_arm("type='slide' axis='0 1 0' limited='true' range='-0.1 0.1'", "cslide");
  const RunResult r = run_armkin("calibrate --model " + slide + " --site tip --simulate --poses 40 --no-sweep --params zeros --json");
  ASSERT_EQ(r.code, 0) << r.err;
  bool seen = false;
  const nlohmann::json j = r.json();
  for (const auto& p : j["parameters"]) {
    if (p["name"] != "j2 zero") continue;
    seen = true;
    EXPECT_EQ(p["unit"], "m");
    EXPECT_LE(std::abs(p["true_value"].get<double>()), 2e-3);
  }
  EXPECT_TRUE(seen) << r.out;
}

// Item 7: exactly one line on stderr: the loader's notes wait for success; a newline in a file
// name is escaped.
TEST(BadInput, OneLineOnStderr) {
  const std::string meshes = write_temp_xml(
      "<mujoco><asset><mesh name='m' file='no-such-mesh.stl'/></asset><worldbody><body name='l1' pos='0 0 0.1'>"
      "<joint name='j1' type='hinge' axis='0 0 1'/><geom type='mesh' mesh='m'/><geom size='0.02' mass='0.1'/>"
      "<site name='tip' pos='0.1 0 0'/></body></worldbody></mujoco>", "meshes");
  refused("fk-diff --model " + meshes + " --site tip --poses 0", "--poses");
  refused("model-diff " + meshes + " " + meshes + " --frame-a tip --frame-b tip --poses 0", "--poses must be from 1 to 1000000, got 0");
  refused("workspace --model " + meshes + " --site tip --samples 10 --usable --voxel 0", "--voxel 0 must be above 0 m");
  refused("ik --model " + meshes + " --site tip --target 0.1,0,0.1 --method newton", "unknown IK method");
  const RunResult ok = run_armkin("fk-diff --model " + meshes + " --site tip --poses 5");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.err.find("armkin: note: "), std::string::npos) << ok.err;  // printed once it succeeded
  refused("fk-diff --model '/tmp/a\nb.xml'", "/tmp/a\\nb.xml");
}

// ---------------------------------------------------------------------------- issue 38

namespace fs = std::filesystem;

// A fresh folder for one test's files.
fs::path fresh_dir(const std::string& name) {
  const fs::path d = armkin::test::test_temp_dir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string q(const fs::path& p) {
  std::string s(1, '\'');  // piece by piece: GCC 12's -Wrestrict misfires on "x" + std::string&&
  s += p.string();
  s += '\'';
  return s;
}

const std::string kSo101Header = "shoulder_pan,shoulder_lift,elbow_flex,wrist_flex,wrist_roll,x,y,z\n";

// Item 1: no output replaces what the command reads: the data, the model, a file it includes,
// the other model, by any path or link. Each is refused before anything is computed.
TEST(BadInput, WritersNeverReplaceAnInput) {
  const fs::path d = fresh_dir("writers-inputs");
  fs::create_directory(d / "sub");
  const std::string csv = kSo101Header + "0,0,0,0,0,0.1,0.2,0.3\n0,0.1,0,0,0,0.1,0.2,0.25\n";
  std::ofstream(d / "obs.csv") << csv;
  fs::create_symlink(d / "obs.csv", d / "link.csv");
  fs::create_hard_link(d / "obs.csv", d / "hard.csv");
  const std::string same_data = "is the same file as --data " + q(d / "obs.csv");
  // The case, then spellings it does not give.
  for (const fs::path& target : {d / "obs.csv", d / "sub" / ".." / "obs.csv", d / "link.csv", d / "hard.csv"}) {
    refused("calibrate --data " + q(d / "obs.csv") + " --write-model " + q(target),
            "--write-model " + q(target) + " " + same_data);
    refused("calibrate --data " + q(d / "link.csv") + " --write-model " + q(target), "is the same file as --data");
  }
  EXPECT_EQ(slurp(d / "obs.csv"), csv);
  EXPECT_TRUE(fs::is_symlink(d / "link.csv"));
  // The model, and a file it includes.
  const std::string arm = md_arm("type='hinge' axis='0 1 0' limited='true' range='-1 1'", "writers-arm");
  fs::copy_file(arm, d / "part.xml");
  std::ofstream(d / "main.xml") << "<mujoco><include file='part.xml'/></mujoco>";
  const std::string main_xml = (d / "main.xml").string(), part = (d / "part.xml").string();
  const std::string part_text = slurp(part);
  refused("calibrate --model " + main_xml + " --site tip --simulate --no-sweep --write-model " + main_xml,
          "--write-model '" + main_xml + "' is the same file as --model '" + main_xml + "'");
  refused("calibrate --model " + main_xml + " --site tip --simulate --no-sweep --write-model " + q(d / "sub" / ".." / "part.xml"),
          "is the same file as the file --model includes '" + part + "'");
  refused("render --model " + main_xml + " --site tip --pose 0,0 --out " + q(d / "." / "part.xml"),
          "--out " + q(d / "." / "part.xml") + " is the same file as the file --model includes");
  refused("render --pose 0,0,0,0,0 --out " + q(embedded_so101()), "is the same file as --model");
  // model-diff --render: either model.
  fs::copy_file(arm, d / "b-file.xml");
  fs::create_symlink(d / "b-file.xml", d / "b.xml");
  refused("model-diff " + main_xml + " " + q(d / "b.xml") + " --frame-a tip --frame-b tip --render " + q(d / "b.xml"),
          "--render " + q(d / "b.xml") + " is the same file as model B");
  refused("model-diff " + main_xml + " " + q(d / "b.xml") + " --frame-a tip --frame-b tip --render " + main_xml,
          "is the same file as model A");
  // A file inside --out DIR that is the model by another name.
  fs::create_directory(d / "ws");
  fs::create_symlink(main_xml, d / "ws" / "workspace_top.svg");
  refused("workspace --model " + main_xml + " --site tip --samples 1000 --out " + q(d / "ws"),
          "--out " + q(d / "ws" / "workspace_top.svg") + " is the same file as --model");
  fs::create_directory(d / "report");
  fs::create_symlink(embedded_so101(), d / "report" / "results.json");
  refused("lesson --quick --out " + q(d / "report"), "--out " + q(d / "report" / "results.json") + " is the same file as --model");
  EXPECT_EQ(slurp(part), part_text);
  EXPECT_TRUE(fs::exists(d / "report" / "results.json"));
}

// Item 1: a target that exists and is not a regular file is refused, before anything is drawn or
// fitted; nothing is ever written to it (never a real device: the check refuses first).
TEST(BadInput, WritersRefuseSpecialFiles) {
  const fs::path d = fresh_dir("writers-special");
  ASSERT_EQ(mkfifo((d / "fifo.png").c_str(), 0600), 0);
  fs::create_directory(d / "dir.png");
  fs::create_symlink("/dev/null", d / "null.png");
  const std::string pose = "render --pose 0,0,0,0,0 --out ";
  refused(pose + "/dev/zero", "--out '/dev/zero' is not a regular file: it is a character device");
  refused(pose + "/dev/full", "--out '/dev/full' is not a regular file: it is a character device");
  refused(pose + q(d / "null.png"), "is not a regular file: it is a symlink to a character device");
  refused(pose + q(d / "fifo.png"), "is not a regular file: it is a FIFO", 60);
  refused(pose + q(d / "dir.png"), "is not a regular file: it is a directory; give a file name");
  refused(pose + q(d / "dir.png/"), "is not a regular file: it is a directory");
  refused(pose + q(d / "new" / ""), "names a folder; give a file name");
  refused("calibrate --simulate --no-sweep --write-model /dev/full", "--write-model '/dev/full' is not a regular file: it is a character device");
  refused("calibrate --simulate --no-sweep --write-model " + q(d / "dir.png"), "it is a directory");
  const std::string so101 = embedded_so101();
  refused("model-diff " + so101 + " " + so101 + " --render /dev/zero", "--render '/dev/zero' is not a regular file: it is a character device");
  refused("model-diff " + so101 + " " + so101 + " --render " + q(d / "fifo.png"), "it is a FIFO", 60);
  // Inside --out DIR, each file; and DIR itself.
  fs::create_directory(d / "ws");
  ASSERT_EQ(mkfifo((d / "ws" / "workspace_side.svg").c_str(), 0600), 0);
  refused("workspace --samples 1000 --out " + q(d / "ws"), "--out " + q(d / "ws" / "workspace_side.svg") + " is not a regular file: it is a FIFO", 60);
  fs::create_directory(d / "report");
  fs::create_directory(d / "report" / "report.md");
  refused("lesson --quick --out " + q(d / "report"), "--out " + q(d / "report" / "report.md") + " is not a regular file: it is a directory");
  refused("workspace --samples 1000 --out /dev/null", "--out '/dev/null' is not a folder: it is a character device");
  refused("lesson --quick --out /dev/null", "--out '/dev/null' is not a folder: it is a character device");
  // A FIFO where the folder is wanted: refused without opening it, by both folder outputs.
  ASSERT_EQ(mkfifo((d / "fifo-dir").c_str(), 0600), 0);
  for (const std::string command : {"lesson --quick", "workspace --samples 1000"})
    refused(command + " --out " + q(d / "fifo-dir"), "--out " + q(d / "fifo-dir") + " is not a folder: it is a FIFO", 60);
  EXPECT_EQ(armkin::file_kind(d / "fifo.png"), "a FIFO");
  EXPECT_TRUE(fs::is_empty(d / "dir.png"));
  // Through a symlink to a regular file, that file is replaced whole and the link stays (as
  // /dev/stdout's link does when stdout is a file).
  std::ofstream(d / "named.xml") << "old";
  fs::create_symlink(d / "named.xml", d / "link.xml");
  const RunResult ok = run_armkin("calibrate --simulate --no-sweep --poses 30 --write-model " + q(d / "link.xml"));
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::is_symlink(d / "link.xml"));
  EXPECT_NE(slurp(d / "named.xml").find("<mujoco"), std::string::npos);
}

// Item 6: a special file as an input is "not a regular file", and is never opened in a way that
// waits: a FIFO as --model, as either model of model-diff, in <include>, as --data.
TEST(BadInput, SpecialFilesAsInputsAreNotRegularFiles) {
  const fs::path d = fresh_dir("special-inputs");
  const fs::path fifo = d / "model.xml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink(fifo, d / "to-fifo.urdf");
  const std::string so101 = embedded_so101();
  refused("fk-diff --model " + q(fifo), "model file " + q(fifo) + " is not a regular file: it is a FIFO", 60);
  refused("ik --model " + q(d / "to-fifo.urdf") + " --target 0.2,0,0.15", "is not a regular file: it is a symlink to a FIFO", 60);
  refused("model-diff " + so101 + " " + q(fifo), "model file " + q(fifo) + " is not a regular file: it is a FIFO", 60);
  refused("model-diff " + q(fifo) + " " + so101 + " --render " + q(d / "x.png"), "is not a regular file: it is a FIFO", 60);
  refused("fk-diff --model /dev/null", "model file '/dev/null' is not a regular file: it is a character device");
  refused("calibrate --data " + q(d / "to-fifo.urdf"), "data file " + q(d / "to-fifo.urdf") + " is not a regular file", 60);
  for (const std::string& include : {fifo.string(), std::string("/dev/zero"), d.string(), (d / "to-fifo.urdf").string()}) {
    const std::string model = write_temp_xml("<mujoco><include file='" + include + "'/><worldbody/></mujoco>", "inc-special");
    refused("fk-diff --model " + model, "includes '" + include + "', which is not a regular file: it is a", 60);
  }
}

// Item 6: a CSV in another encoding is named as such, in one line.
TEST(BadInput, CsvEncodingsAreNamed) {
  const fs::path d = fresh_dir("csv-encodings");
  const std::string csv = kSo101Header + "0,0,0,0,0,0.1,0.2,0.3\n0,0.1,0,0,0,0.1,0.2,0.25\n";
  auto utf16 = [&](bool little, bool bom) {
    std::string out = bom ? (little ? "\xFF\xFE" : "\xFE\xFF") : "";
    for (char c : csv) out += little ? std::string{c, '\0'} : std::string{'\0', c};
    return out;
  };
  std::string crlf_cr = csv;
  crlf_cr.replace(crlf_cr.find('\n'), 1, "\r\n");
  crlf_cr.replace(crlf_cr.rfind('\n'), 1, "\r");
  std::string cr_only = csv;
  for (char& c : cr_only) c = c == '\n' ? '\r' : c;
  const std::string bom = "\xEF\xBB\xBF";
  const std::vector<std::pair<std::string, std::string>> cases{
      {utf16(true, true), "the file is UTF-16 (it starts with a byte-order mark)"},
      {utf16(false, true), "the file is UTF-16"},
      {utf16(true, false), "looks like UTF-16 without a byte-order mark"},
      {utf16(false, false), "looks like UTF-16 without a byte-order mark"},
      {std::string("\xFF\xFE\0\0", 4) + "x", "the file is UTF-32"},
      {csv.substr(0, csv.size() - 3) + std::string(1, '\0') + "\n", "line 3: an encoding problem: a NUL byte"},
      {cr_only, "line 1: an encoding problem: the lines end in CR alone"},
      {crlf_cr, "an encoding problem: a CR without LF"},
      {bom + bom + csv, "line 1: an encoding problem: a second UTF-8 byte-order mark"},
      {bom + csv + bom + "0,0.2,0,0,0,0.1,0.2,0.2\n", "line 4: an encoding problem: a second UTF-8 byte-order mark"}};
  int k = 0;
  for (const auto& [text, needle] : cases) {
    const fs::path file = d / ("case" + std::to_string(k++) + ".csv");
    std::ofstream(file, std::ios::binary) << text;
    refused("calibrate --data " + q(file), needle);
  }
  // One BOM and CRLF line ends are fine.
  std::string crlf;
  for (char c : csv) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  std::ofstream(d / "ok.csv", std::ios::binary) << bom + crlf;
  const RunResult r = run_armkin("calibrate --data " + q(d / "ok.csv") + " --params zeros --json");
  EXPECT_EQ(r.err.find("encoding"), std::string::npos) << r.err;
}

// Item 5: the top level: an option before the command is named, with the commands; --version.
TEST(BadInput, TopLevelOptions) {
  for (const std::string args : {"--bogus fk-diff", "-x", "--json", "--model m.xml fk-diff", "--help=x fk-diff"}) {
    const std::string word = args.substr(0, args.find(' '));
    refused(args, "unknown option '" + word + "' before the command; options there: --help, --version; commands: fk-diff, break");
  }
  refused("fk-diff-x", "unknown command 'fk-diff-x'; commands: fk-diff");
  for (const std::string args : {"--version", "--version fk-diff"}) {
    const RunResult r = run_armkin(args);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, std::string("armkin ") + armkin::kVersionString + "\n");
    EXPECT_EQ(r.err, "");
  }
}

// Item 6: numbers in messages keep the digits that tell them from the limit.
TEST(BadInput, MessageNumbersKeepTheirDigits) {
  refused("render --pose 0,0,1.6900001,0,0 --out " + q(armkin::test::test_temp_dir() / "n.png"),
          "--pose: joint elbow_flex: 1.6900001 is outside its range [-1.69, 1.69] rad");
  refused("ik --target 0.2,0,0.15 --from 0,0,-1.69000000001,0,0", "elbow_flex = -1.69000000001 is outside its limits [-1.69, 1.69]");
  const fs::path d = fresh_dir("csv-digits");
  std::ofstream(d / "obs.csv") << kSo101Header << "0,0,1.6900001,0,0,0.1,0.2,0.3\n";
  refused("calibrate --data " + q(d / "obs.csv"), "column 'elbow_flex': 1.6900001 is outside the joint's range [-1.69, 1.69] rad");
  refused("calibrate --simulate --holdout 0.90000001", "--holdout must be from 0 to 0.9, got 0.90000001");
}

// Issue 38, item 2: what the compiled model holds is bounded in the text, before MuJoCo compiles
// (a 300-byte <replicate count="10000"> took 93 s): replicate counts multiply, in included files
// too, for every command.
TEST(BadInput, ModelsThatMultiply) {
  const std::string link = "<body name='b' pos='0 0 0.1'><joint name='j' axis='0 0 1'/><geom size='0.02' mass='0.1'/>"
                           "<site name='tip' pos='0.1 0 0'/></body>";
  const auto model = [&](const std::string& world, const std::string& stem) {
    return write_temp_xml("<mujoco>\n<worldbody>\n" + world + "</worldbody></mujoco>", stem);
  };
  refused("fk-diff --model " + model("<replicate count='10000' offset='0.1 0 0'>" + link + "</replicate>", "rep") +
              " --site tip_0",
          "line 3: <replicate count=\"10000\">: the count must be from 1 to 1000");
  const std::string nested =
      model("<replicate count='8' offset='1 0 0'>\n<replicate count='8' offset='0 1 0'>\n<replicate count='16' "
            "offset='0 0 1'>" + link + "</replicate></replicate></replicate>", "nested");
  refused("ik --model " + nested + " --site tip --target 0.1,0,0.1",
          "line 5: <replicate count=\"16\"> inside others makes 1024 copies (the product of the counts); armkin loads at most 1000");
  refused("model-diff " + nested + " " + nested + " --frame-a tip --frame-b tip", "makes 1024 copies");
  // In an included file, around a body with 30 geoms: 700 bodies, 22400 elements.
  std::string geoms;
  for (int i = 0; i < 30; ++i) geoms += "<geom size='0.01'/>";
  const std::string part = write_temp_xml("<mujoco><replicate count='700' offset='0.1 0 0'><body><joint/>" + geoms +
                                          "</body></replicate></mujoco>", "part");
  const std::string heavy = model(link + "<include file='" + std::filesystem::path(part).filename().string() + "'/>", "heavy");
  refused("settle --model " + heavy + " --site tip --targets 1", "elements in <worldbody>");
  refused("jacobian-diff --model " + heavy + " --site tip", "armkin loads at most 20000");
  refused("fk-diff --model " + model("<flexcomp name='cloth' type='grid' count='60 60 1' spacing='.1 .1 .1' dim='2'/>" + link,
                                     "flex") + " --site tip",
          "line 3: <flexcomp> makes a deformable object of many bodies, which armkin does not load");
  refused("fk-diff --model " + write_temp_xml("<mujoco><asset>\n<hfield name='h' nrow='8000' ncol='8000' size='1 1 1 1'/>"
                                              "</asset><worldbody>" + link + "</worldbody></mujoco>", "hfield") + " --site tip",
          "line 2: <hfield> nrow 8000 x ncol 8000 makes more height samples than armkin loads (16777216)");
  refused("fk-diff --model " + write_temp_xml("<mujoco><asset><model name='o' file='other.xml'/></asset><worldbody>" + link +
                                              "</worldbody></mujoco>", "attach") + " --site tip",
          "<model> brings in another model file, which armkin does not read");
}

// Issue 38, item 3: a range whose lower is above its upper compiles, under autolimits, as an
// unlimited joint (IK reached 2.27 rad on a +-1.69 joint; model-diff said "agree exactly").
TEST(BadInput, RangesThatVanish) {
  const std::string swapped = arm("pos='0 0 0.1'", "axis='0 1 0' range='1.69 -1.69'");
  refused("ik --model " + swapped + " --site tip --target 0.1,0,0.2",
          "joint 'j2' range \"1.69 -1.69\" has lower 1.69 above upper -1.69; an empty range has no pose");
  refused("model-diff " + swapped + " " + arm("pos='0 0 0.1'") + " --frame-a tip --frame-b tip", "above upper -1.69");
  // Whatever limited says; a single value is no range either; settle reads the same text.
  for (const auto& [command, joint, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"fk-diff", "limited='true' range='0.5 -0.5'", "range \"0.5 -0.5\" has lower 0.5 above upper -0.5"},
           {"fk-diff", "limited='false' range='3 2'", "range \"3 2\" has lower 3 above upper 2"},
           {"settle --targets 1", "range='0.5 0.5'", "range \"0.5 0.5\" is a single value"}})
    refused(command + " --model " + arm("pos='0 0 0.1'", "axis='0 1 0' " + joint) + " --site tip", needle);
  const std::string by_class = write_temp_xml(
      "<mujoco>\n<default>\n<default class='arm'>\n<joint range='45 -45'/></default></default><worldbody>"
      "<body name='l1' childclass='arm'><joint name='j1' axis='0 0 1'/><geom size='0.02' mass='0.1'/>"
      "<site name='tip' pos='0.1 0 0'/></body></worldbody></mujoco>", "class");
  refused("fk-diff --model " + by_class + " --site tip", "line 4: default class 'arm' joint range \"45 -45\" has lower 45 above upper -45");
  std::string actuated = arm_xml("pos='0 0 0.1'", "axis='0 1 0'", "pos='0 0 0.1'");
  actuated.insert(actuated.rfind("</mujoco>"), "<actuator><position joint='j2' kp='1' ctrlrange='1 -1'/></actuator>");
  refused("fk-diff --model " + write_temp_xml(actuated, "ctrl") + " --site tip",
          "position ctrlrange \"1 -1\" has lower 1 above upper -1");
}

// A URDF <limit> without lower or upper (the URDF rule reads it as 0, never meant in silence),
// or with both equal (MuJoCo drops it).
TEST(BadInput, UrdfLimitsThatVanish) {
  const auto urdf = [](const std::string& limit, const std::string& type) {
    return write_temp_xml("<robot name='r'>\n  <link name='base'/>\n  <link name='l1'/>\n  <joint name='j1' type='" + type +
                              "'><parent link='base'/><child link='l1'/><axis xyz='0 0 1'/>\n    " + limit + "</joint>\n</robot>\n",
                          "limit");
  };
  for (const std::string reader : {"", " --reader urdfdom"}) {
    refused("fk-diff --model " + urdf("<limit upper='1.5' effort='1' velocity='1'/>", "revolute") + " --body l1" + reader,
            "line 4: joint 'j1' is revolute and its <limit> has no lower; give both lower and upper");
    refused("fk-diff --model " + urdf("<limit lower='-0.1' effort='1' velocity='1'/>", "prismatic") + " --body l1" + reader,
            "joint 'j1' is prismatic and its <limit> has no upper");
    refused("fk-diff --model " + urdf("<limit effort='1' velocity='1'/>", "revolute") + " --body l1" + reader, "has no lower");
    // Equal bounds: MuJoCo ignores the limit (the joint moved freely), urdfdom held it.
    refused("fk-diff --model " + urdf("<limit lower='0' upper='0' effort='1' velocity='1'/>", "revolute") + " --body l1" + reader,
            "line 4: joint 'j1': <limit> has lower and upper both 0, which MuJoCo ignores, leaving the joint unlimited");
    refused("fk-diff --model " + urdf("<limit lower='0.3' upper='0.3'/>", "prismatic") + " --body l1" + reader,
            "has lower and upper both 0.3");
  }
  refused("ik --model " + urdf("<limit lower='0.3' upper='0.3'/>", "prismatic") + " --body l1 --target 0,0,0.3",
          "has lower and upper both 0.3");
  // A continuous joint's <limit> carries effort and velocity only.
  const RunResult ok = run_armkin("fk-diff --model " + urdf("<limit effort='1' velocity='1'/>", "continuous") + " --body l1 --poses 5");
  EXPECT_EQ(ok.code, 0) << ok.err;
}

// Issue 38, item 4: the kinematics-only path drops every missing asset file, not only meshes; a
// physics command drops the textures and skins and refuses the height field.
TEST(BadInput, MissingAssetFilesDoNotBlockKinematics) {
  const std::string assets = write_temp_xml(
      "<mujoco><asset><texture name='t' type='2d' file='no-such.png'/><material name='m' texture='t'/>"
      "<texture type='skybox' fileright='r.png' fileleft='l.png' fileup='u.png' filedown='d.png' filefront='f.png' "
      "fileback='b.png'/><skin file='no-such.skn'/><hfield name='h' file='no-such-terrain.png' size='1 1 1 1'/></asset>"
      "<worldbody><geom type='hfield' hfield='h'/><body name='l1' pos='0 0 0.1'><joint name='j1' axis='0 0 1' limited='true' range='-1 1'/>"
      "<geom size='0.02' mass='0.1' material='m'/><site name='tip' pos='0.1 0 0'/></body></worldbody></mujoco>", "assets");
  for (const std::string command : {"fk-diff --poses 5", "jacobian-diff --poses 5", "ik --target 0.1,0,0.1"}) {
    const RunResult r = run_armkin(command + " --model " + assets + " --site tip");
    EXPECT_EQ(r.code, 0) << command << ": " << r.err;
    // The texture, the six faces of the skybox, the skin and the height field.
    EXPECT_NE(r.err.find("kinematics only: 9 asset files are missing (first: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("dropped 2 textures (unset on 1 material), 1 skin and 1 height field with the 1 geom that uses it"),
              std::string::npos) << r.err;
  }
  refused("settle --model " + assets + " --site tip --targets 1",
          "1 height-field file is missing (first: ");
}

}  // namespace
}  // namespace armkin::test
