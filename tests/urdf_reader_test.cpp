// Tests for src/urdf/urdf_reader.cpp: urdfdom's reading of a URDF, checked against the URDF
// conventions computed by hand and against MuJoCo's own import of the same file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/random.hpp"
#include "armkin/urdf.hpp"
#include "mujoco_fixture.hpp"
#include "reference_poses.hpp"
#include "temp_dir.hpp"

namespace armkin {
namespace {

namespace fs = std::filesystem;

const std::string kUrdf = ARMKIN_SOURCE_DIR "/../shared/models/so-arm100/so101_new_calib.urdf";

std::string write_urdf(const std::string& name, const std::string& text) {
  const fs::path d = armkin::test::test_temp_dir() / "urdf";
  fs::create_directories(d);
  const fs::path p = d / name;
  std::ofstream(p) << text;
  return p.string();
}

// Traps: rpy on every axis (and one past a quarter turn), a fixed link in the middle of the
// chain, a prismatic joint, a continuous joint without an <axis> (URDF's default x), an axis that
// is not unit length, a side branch, meshes that are nowhere (package:// and relative), links
// without <inertial>, and the tool as a fixed link at the end.
const char* kTrapUrdf = R"(<?xml version="1.0"?>
<robot name="traps">
  <link name="base"><visual><geometry><mesh filename="package://traps/meshes/base.stl"/></geometry></visual></link>
  <link name="l1"><collision><geometry><mesh filename="meshes/l1.stl"/></geometry></collision></link>
  <link name="mount"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="side"/>
  <link name="l4"/>
  <link name="tool"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.01 -0.02 0.1" rpy="0.3 -0.7 1.1"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="mount_joint" type="fixed">
    <parent link="l1"/><child link="mount"/>
    <origin xyz="0 0.05 0.02" rpy="1.5708 0 -0.4"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="mount"/><child link="l2"/>
    <origin xyz="0.12 0 0" rpy="-2.1 0.9 3.0"/>
    <axis xyz="0 2 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.08" rpy="0 1.2 0"/>
    <axis xyz="0.6 0 0.8"/><limit lower="-0.03" upper="0.05" effort="1" velocity="1"/>
  </joint>
  <joint name="side_joint" type="revolute">
    <parent link="l2"/><child link="side"/>
    <origin xyz="0 0.1 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="roll" type="continuous">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0.02 0.01 0.03" rpy="0.2 0.4 -0.6"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="l4"/><child link="tool"/>
    <origin xyz="0 0 0.05" rpy="0 3.14159 0"/>
  </joint>
</robot>
)";

Mat3 rot_x(double a) { return {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)}; }
Mat3 rot_y(double a) { return {std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)}; }
Mat3 rot_z(double a) { return {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1}; }

int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

TEST(UrdfReader, RpyIsFixedAxisRollPitchYaw) {
  // R = Rz(yaw) Ry(pitch) Rx(roll), built here from matrices, not quaternions.
  const KinematicArrays k = urdf::read_urdf(write_urdf("rpy.urdf", kTrapUrdf));
  const int b = index_of(k.body_names, "l1");
  ASSERT_GE(b, 0);
  const Mat3 expected = mat_multiply(rot_z(1.1), mat_multiply(rot_y(-0.7), rot_x(0.3)));
  const Mat3 got = quat_to_matrix(Quat{k.body_quat[4 * b], k.body_quat[4 * b + 1], k.body_quat[4 * b + 2], k.body_quat[4 * b + 3]});
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(got[i], expected[i], 1e-15) << i;
  EXPECT_EQ(k.body_pos[3 * b + 0], 0.01);
  EXPECT_EQ(k.body_pos[3 * b + 1], -0.02);
  EXPECT_EQ(k.body_pos[3 * b + 2], 0.1);
}

TEST(UrdfReader, JointsAsTheUrdfDefinesThem) {
  const KinematicArrays k = urdf::read_urdf(write_urdf("joints.urdf", kTrapUrdf));
  EXPECT_EQ(k.body_names[0], "world");
  EXPECT_EQ(k.body_names[1], "base");
  EXPECT_EQ(k.nbody, 9);
  EXPECT_EQ(k.njnt, 5);  // fixed joints are no joints
  const int elbow = index_of(k.jnt_names, "elbow"), slide = index_of(k.jnt_names, "slide"),
            roll = index_of(k.jnt_names, "roll");
  ASSERT_GE(elbow, 0);
  ASSERT_GE(slide, 0);
  ASSERT_GE(roll, 0);
  EXPECT_EQ(k.jnt_type[slide], static_cast<int>(JointType::kSlide));
  EXPECT_EQ(k.jnt_limited[slide], 1);
  EXPECT_EQ(k.jnt_range[2 * slide], -0.03);
  EXPECT_EQ(k.jnt_range[2 * slide + 1], 0.05);
  EXPECT_EQ(k.jnt_type[roll], static_cast<int>(JointType::kHinge));
  EXPECT_EQ(k.jnt_limited[roll], 0);
  EXPECT_EQ(k.jnt_axis[3 * roll], 1.0);  // URDF's default axis
  EXPECT_EQ(k.jnt_axis[3 * elbow + 1], 1.0);  // normalised from (0, 2, 0)
  // The fixed link is a body of its own, in its parent, at the fixed joint's origin.
  const int mount = index_of(k.body_names, "mount");
  EXPECT_EQ(k.body_parentid[mount], index_of(k.body_names, "l1"));
  EXPECT_EQ(k.body_jntnum[mount], 0);
  EXPECT_EQ(k.body_pos[3 * mount + 1], 0.05);
}

// armkin's FK on urdfdom's chain against mj_kinematics on MuJoCo's import of the same file.
double worst_gap_against_mujoco(const std::string& path, const std::string& end_body, int poses) {
  const mj::Arm arm = mj::load_arm(path, {"", end_body, {}}, mj::ModelFileOptions{});
  const Chain chain = extract_chain(urdf::read_urdf(path), {"", end_body, {}});
  EXPECT_EQ(chain.coord_names(), arm.chain.coord_names());
  EXPECT_EQ(chain.bodies().size(), arm.chain.bodies().size());
  for (size_t j = 0; j < chain.joints().size() && j < arm.chain.joints().size(); ++j) {
    EXPECT_EQ(chain.joints()[j].type, arm.chain.joints()[j].type) << chain.joints()[j].name;
    EXPECT_EQ(chain.joints()[j].limited, arm.chain.joints()[j].limited) << chain.joints()[j].name;
    EXPECT_EQ(chain.joints()[j].lower, arm.chain.joints()[j].lower) << chain.joints()[j].name;
    EXPECT_EQ(chain.joints()[j].upper, arm.chain.joints()[j].upper) << chain.joints()[j].name;
  }
  FkWorkspace ws(chain);
  double worst = 0;
  test::for_reference_poses(arm, chain, 3, poses, [&](const double* q, const mj::ReferencePose& ref) {
    forward_kinematics(chain, q, ws);
    worst = std::max(worst, norm(sub(ws.p_WE, ref.p_WE)));
    for (size_t j = 0; j < chain.joints().size(); ++j)
      worst = std::max(worst, norm(sub(ws.anchor_W[j], ref.anchor_W[j])));
  });
  return worst;
}

TEST(UrdfReader, TrapChainAgreesWithMujocosImport) {
  const std::string path = write_urdf("traps.urdf", kTrapUrdf);
  EXPECT_LE(worst_gap_against_mujoco(path, "tool", 500), 1e-14);
  EXPECT_LE(worst_gap_against_mujoco(path, "side", 200), 1e-14);
}

TEST(UrdfReader, MakersUrdfAgreesWithMujocoOver2000Poses) {
  if (!fs::exists(kUrdf)) ARMKIN_MISSING("../shared/models/so-arm100 not present");
  EXPECT_LE(worst_gap_against_mujoco(kUrdf, "gripper_frame_link", 2000), 1e-14);
  const KinematicArrays k = urdf::read_urdf(kUrdf);
  EXPECT_EQ(k.njnt, 6);
  EXPECT_GE(index_of(k.body_names, "gripper_frame_link"), 0);
}

TEST(UrdfReader, BadFilesAreOneLine) {
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"broken.urdf", "<robot name='x'><link name='a'>"},
           {"notrobot.urdf", "<mujoco/>"},
           {"floating.urdf",
            "<robot name='f'><link name='a'/><link name='b'/><joint name='free' type='floating'><parent link='a'/>"
            "<child link='b'/></joint></robot>"}}) {
    try {
      urdf::read_urdf(write_urdf(name, text));
      ADD_FAILURE() << name << " was read";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(urdf::read_urdf("/nonexistent/robot.urdf"), InputError);
}

// Through the layer's one entry: the format is read_model_file's; urdfdom still parses the text.
TEST(UrdfReader, TheLayersModelFileGivesTheSameArrays) {
  const std::string path = write_urdf("layer.urdf", kTrapUrdf);
  const KinematicArrays by_file = urdf::read_urdf(read_model_file(path));
  const KinematicArrays by_path = urdf::read_urdf(path);
  EXPECT_EQ(by_file.body_names, by_path.body_names);
  EXPECT_EQ(by_file.body_pos, by_path.body_pos);
  EXPECT_EQ(by_file.body_quat, by_path.body_quat);
  EXPECT_EQ(by_file.jnt_axis, by_path.jnt_axis);
  EXPECT_EQ(by_file.jnt_range, by_path.jnt_range);
  EXPECT_GT(by_file.njnt, 0);
  const std::string mjcf = write_urdf("robot.urdf", "<mujoco><worldbody/></mujoco>");
  try {
    urdf::read_urdf(read_model_file(mjcf));
    ADD_FAILURE() << "MJCF read by urdfdom";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "urdfdom reads URDF files; '" + mjcf + "' is MJCF");
  }
}

}  // namespace
}  // namespace armkin
