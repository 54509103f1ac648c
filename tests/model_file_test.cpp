// Tests for src/mujoco/model_file.cpp: MJCF and URDF as users have them. The makers' files are
// read from ../shared/models/so-arm100 (without their meshes, as published there); the traps are
// small inline models written to temporary directories.
#include "armkin/mujoco/model_file.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

namespace fs = std::filesystem;

const std::string kShared = ARMKIN_SOURCE_DIR "/../shared/models/so-arm100";
const std::string kUrdf = kShared + "/so101_new_calib.urdf";
const std::string kMakersMjcf = kShared + "/so101_new_calib.xml";

bool have_shared() { return fs::exists(kUrdf) && fs::exists(kMakersMjcf); }

// A fresh directory for one test's files.
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("armkin-model-file-test-" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// A closed tetrahedron (10 mm), binary STL, faces wound outwards.
void write_stl(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream f(p, std::ios::binary);
  const char header[80] = {};
  f.write(header, 80);
  const float v[4][3] = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}, {0, 0, 0.01f}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const uint32_t n = 4;
  f.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : faces) {
    const float normal[3] = {0, 0, 0};
    f.write(reinterpret_cast<const char*>(normal), 12);
    for (int k : t) f.write(reinterpret_cast<const char*>(v[k]), 12);
    const uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

int body_id(const mjModel* m, const std::string& name) { return mj_name2id(m, mjOBJ_BODY, name.c_str()); }

void expect_same_kinematics(const KinematicArrays& a, const KinematicArrays& b) {
  EXPECT_EQ(a.body_names, b.body_names);
  EXPECT_EQ(a.jnt_names, b.jnt_names);
  EXPECT_EQ(a.site_names, b.site_names);
  EXPECT_EQ(a.body_parentid, b.body_parentid);
  EXPECT_EQ(a.body_pos, b.body_pos);  // bit for bit: the edits move no frame
  EXPECT_EQ(a.body_quat, b.body_quat);
  EXPECT_EQ(a.jnt_type, b.jnt_type);
  EXPECT_EQ(a.jnt_axis, b.jnt_axis);
  EXPECT_EQ(a.jnt_pos, b.jnt_pos);
  EXPECT_EQ(a.jnt_limited, b.jnt_limited);
  EXPECT_EQ(a.jnt_range, b.jnt_range);
  EXPECT_EQ(a.qpos0, b.qpos0);
  EXPECT_EQ(a.site_pos, b.site_pos);
  EXPECT_EQ(a.site_quat, b.site_quat);
}

// ------------------------------------------------------------------------ the makers' files

TEST(ModelFile, MakersUrdfLoadsWithoutItsMeshesAndKeepsTheToolFrame) {
  if (!have_shared()) GTEST_SKIP() << "../shared/models/so-arm100 not present";
  const mj::LoadedModel loaded = mj::load_model_file(kUrdf);
  EXPECT_EQ(loaded.format, mj::ModelFormat::kUrdf);
  EXPECT_TRUE(loaded.edits.fixed_links_kept);
  // 13 distinct STL files, used by 17 visual and 17 collision elements.
  EXPECT_EQ(loaded.edits.mesh_assets_dropped, 13);
  EXPECT_EQ(loaded.edits.mesh_geoms_dropped, 34);
  ASSERT_EQ(loaded.notes.size(), 1u);
  EXPECT_NE(loaded.notes[0].find("13 mesh files are missing"), std::string::npos) << loaded.notes[0];
  EXPECT_EQ(loaded.notes[0].find('\n'), std::string::npos);
  // The fixed link is a body at the fixed joint's origin, in gripper_link.
  const mjModel* m = loaded.model.get();
  const int tool = body_id(m, "gripper_frame_link");
  ASSERT_GE(tool, 0);
  EXPECT_EQ(m->body_parentid[tool], body_id(m, "gripper_link"));
  EXPECT_EQ(m->body_jntnum[tool], 0);
  EXPECT_EQ(m->body_pos[3 * tool + 0], -0.0079);
  EXPECT_EQ(m->body_pos[3 * tool + 1], -0.000218121);
  EXPECT_EQ(m->body_pos[3 * tool + 2], -0.0981274);
  EXPECT_EQ(m->ngeom, 0);
  EXPECT_EQ(m->nmesh, 0);
  const Chain chain = extract_chain(mj::kinematic_arrays(m), {"", "gripper_frame_link", {}});
  EXPECT_EQ(chain.coord_names(),
            (std::vector<std::string>{"shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex", "wrist_roll"}));
}

TEST(ModelFile, MakersUrdfFkMatchesMujocoTo1e15) {
  if (!have_shared()) GTEST_SKIP() << "../shared/models/so-arm100 not present";
  const mj::Arm arm = mj::load_arm(kUrdf, {"", "gripper_frame_link", {}}, mj::ModelFileOptions{});
  mj::DataPtr d = mj::make_data(arm.model.get());
  FkWorkspace ws(arm.chain);
  mj::ReferencePose ref;
  Rng rng(7);
  std::vector<double> q(arm.chain.dof());
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    sample_q(arm.chain, rng, q.data());
    forward_kinematics(arm.chain, q.data(), ws);
    mj::reference(arm.model.get(), d.get(), arm.chain, q.data(), false, ref);
    worst = std::max(worst, norm(sub(ws.p_WE, ref.p_WE)));
  }
  EXPECT_LE(worst, 1e-15);
  EXPECT_EQ(mj::warning_count(d.get()), 0);
}

TEST(ModelFile, MakersUrdfIsRefusedForPhysics) {
  if (!have_shared()) GTEST_SKIP() << "../shared/models/so-arm100 not present";
  try {
    mj::load_model_file(kUrdf, {mj::ModelUse::kPhysics});
    FAIL() << "a URDF without its meshes loaded for physics";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("13 mesh files are missing"), std::string::npos) << msg;
    EXPECT_NE(msg.find("physics"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

TEST(ModelFile, MakersMjcfLoadsForKinematicsWithKvDropped) {
  if (!have_shared()) GTEST_SKIP() << "../shared/models/so-arm100 not present";
  if (!mj::rejects_mujoco3_attributes(mj::linked_version()))
    GTEST_SKIP() << "not applicable by version: MuJoCo " << mj::version() << " reads kv itself (the edit is for 2.x)";
  // The file as published: MuJoCo 2.2 rejects it.
  EXPECT_THROW(mj::load_model(kMakersMjcf), InputError);
  const mj::LoadedModel loaded = mj::load_model_file(kMakersMjcf);
  EXPECT_EQ(loaded.format, mj::ModelFormat::kMjcf);
  EXPECT_EQ(loaded.edits.attributes_dropped, std::vector<std::string>{"kv on position (1)"});
  EXPECT_EQ(loaded.edits.mesh_assets_dropped, 13);
  EXPECT_EQ(loaded.edits.mesh_geoms_dropped, 30);
  ASSERT_EQ(loaded.notes.size(), 2u);
  EXPECT_NE(loaded.notes[1].find("kv on position"), std::string::npos) << loaded.notes[1];
  const Chain chain = extract_chain(mj::kinematic_arrays(loaded.model.get()), {});
  EXPECT_EQ(chain.dof(), 5);
  EXPECT_EQ(chain.end().name, "gripperframe");
  EXPECT_THROW(mj::load_model_file(kMakersMjcf, {mj::ModelUse::kPhysics}), InputError);
}

TEST(ModelFile, ModelsThatNeedNothingCompileFromTheirOwnPath) {
  const mj::PreparedModel p = mj::prepare_model_file(test::embedded_so101(), {mj::ModelUse::kPhysics});
  EXPECT_TRUE(p.xml.empty());
  EXPECT_TRUE(p.edits.notes.empty());
  if (test::reference_so101().empty()) GTEST_SKIP() << "so101-mujoco2 not present";
  // The reference model with its meshes (an include, meshdir="../so101-menagerie/assets").
  for (auto use : {mj::ModelUse::kKinematics, mj::ModelUse::kPhysics}) {
    const mj::PreparedModel r = mj::prepare_model_file(test::reference_so101(), {use});
    EXPECT_TRUE(r.xml.empty());
    EXPECT_TRUE(r.edits.missing_files.empty());
  }
}

// ------------------------------------------------------------------------ telling formats apart

TEST(ModelFile, NeitherMjcfNorUrdfIsOneLine) {
  const fs::path d = fresh_dir("neither");
  for (const auto& [name, text, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"notes.txt", "just some text\n", "it is not XML"},
           {"robot.sdf", "<sdf version=\"1.6\"><model name=\"m\"/></sdf>", "its root element is <sdf>"},
           {"empty.urdf", "", "it is not XML"}}) {
    const std::string path = write(d / name, text);
    try {
      mj::prepare_model_file(path);
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("is neither MJCF nor URDF"), std::string::npos) << msg;
      EXPECT_NE(msg.find(needle), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
  // A broken MJCF or URDF is named as what it meant to be.
  for (const auto& [name, text, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"model.xml", "<mujoco><worldbody>", "looks like MJCF but is not well-formed XML"},
           {"robot.urdf", "<?xml version='1.0'?>\n<robot name='r'><link name='a'></robot>",
            "looks like URDF but is not well-formed XML"}}) {
    try {
      mj::prepare_model_file(write(d / name, text));
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(mj::prepare_model_file((d / "absent.xml").string()), InputError);
  EXPECT_THROW(mj::prepare_model_file(d.string()), InputError);  // a directory
}

TEST(ModelFile, FormatComesFromTheRootElementNotTheName) {
  const fs::path d = fresh_dir("names");
  const std::string urdf =
      "<robot name='r'><link name='a'/><link name='b'/>"
      "<joint name='j' type='continuous'><parent link='a'/><child link='b'/></joint></robot>";
  const std::string mjcf = "<mujoco><worldbody><body name='b'><joint name='j'/><geom size='0.1'/></body></worldbody></mujoco>";
  const mj::LoadedModel u = mj::load_model_file(write(d / "robot.xml", urdf));
  EXPECT_EQ(u.format, mj::ModelFormat::kUrdf);
  EXPECT_EQ(u.model->njnt, 1);
  const mj::LoadedModel m = mj::load_model_file(write(d / "model.urdf", mjcf));
  EXPECT_EQ(m.format, mj::ModelFormat::kMjcf);
  EXPECT_EQ(m.model->njnt, 1);
}

// ------------------------------------------------------------------------ MJCF traps

const char* kMeshArm = R"(<mujoco model="trap">
  <compiler angle="radian" meshdir="assets" autolimits="true"/>
  <include file="parts/assets.xml"/>
  <worldbody>
    <body name="link1" pos="0.1 0.2 0.3" quat="0.9 0.1 0.2 0.3">
      <joint name="j1" axis="0 1 0" ref="0.3"/>
      <geom name="shell1" type="mesh" mesh="shell"/>
      <geom name="fitted" type="box" mesh="box_from_mesh"/>
      <body name="link2" pos="0 0 0.2">
        <joint name="j2" type="slide" axis="1 1 0" range="-0.1 0.1"/>
        <geom name="keep" type="mesh" mesh="present"/>
        <site name="tip" pos="0.01 0 0.05" euler="0.1 0.2 0.3"/>
      </body>
    </body>
  </worldbody>
  <contact><pair geom1="shell1" geom2="keep"/></contact>
</mujoco>
)";
const char* kMeshAssets = R"(<mujoco><asset>
  <mesh name="shell" file="missing_shell.stl"/>
  <mesh file="sub/box_from_mesh.stl"/>
  <mesh name="present" file="tetra.stl"/>
</asset></mujoco>
)";
// The same arm as written without any mesh: what the frames must be.
const char* kMeshFreeArm = R"(<mujoco model="trap">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="link1" pos="0.1 0.2 0.3" quat="0.9 0.1 0.2 0.3">
      <joint name="j1" axis="0 1 0" ref="0.3"/>
      <geom size="0.01"/>
      <body name="link2" pos="0 0 0.2">
        <joint name="j2" type="slide" axis="1 1 0" range="-0.1 0.1"/>
        <geom size="0.01"/>
        <site name="tip" pos="0.01 0 0.05" euler="0.1 0.2 0.3"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

TEST(ModelFile, MjcfMissingMeshesAreDroppedForKinematicsOnly) {
  const fs::path d = fresh_dir("mjcf-meshes");
  const std::string path = write(d / "arm.xml", kMeshArm);
  write(d / "parts/assets.xml", kMeshAssets);
  write_stl(d / "assets/tetra.stl");

  const mj::LoadedModel k = mj::load_model_file(path);
  EXPECT_EQ(k.edits.mesh_assets_dropped, 2);
  EXPECT_EQ(k.edits.mesh_geoms_dropped, 2);
  EXPECT_EQ(k.edits.contact_pairs_dropped, 1);
  ASSERT_EQ(k.edits.missing_files.size(), 2u);
  EXPECT_EQ(k.edits.missing_files[0], (d / "assets/missing_shell.stl").string());
  EXPECT_EQ(k.edits.missing_files[1], (d / "assets/sub/box_from_mesh.stl").string());
  EXPECT_EQ(k.model->nmesh, 1);  // the file that is there stays, found from the edited copy
  EXPECT_EQ(k.model->ngeom, 1);
  EXPECT_EQ(k.model->npair, 0);
  ASSERT_EQ(k.notes.size(), 1u);
  EXPECT_NE(k.notes[0].find("2 mesh files are missing"), std::string::npos) << k.notes[0];

  const mj::LoadedModel ref = mj::load_model_file(write(d / "free.xml", kMeshFreeArm));
  expect_same_kinematics(mj::kinematic_arrays(k.model.get()), mj::kinematic_arrays(ref.model.get()));

  try {
    mj::load_model_file(path, {mj::ModelUse::kPhysics});
    FAIL() << "missing meshes loaded for physics";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2 mesh files are missing"), std::string::npos) << e.what();
  }
  // With every mesh there, physics compiles the file itself, untouched.
  write_stl(d / "assets/missing_shell.stl");
  write_stl(d / "assets/sub/box_from_mesh.stl");
  const mj::PreparedModel full = mj::prepare_model_file(path, {mj::ModelUse::kPhysics});
  EXPECT_TRUE(full.xml.empty());
  const mj::LoadedModel physics = mj::load_model_file(path, {mj::ModelUse::kPhysics});
  EXPECT_EQ(physics.model->nmesh, 3);
  EXPECT_EQ(physics.model->npair, 1);
}

TEST(ModelFile, MissingAndCyclicIncludesAreOneLine) {
  const fs::path d = fresh_dir("includes");
  const std::string a = write(d / "a.xml", "<mujoco><include file='nowhere.xml'/></mujoco>");
  EXPECT_THROW(mj::prepare_model_file(a), InputError);
  const std::string b = write(d / "b.xml", "<mujoco><include file='c.xml'/></mujoco>");
  write(d / "c.xml", "<mujoco><include file='b.xml'/></mujoco>");
  try {
    mj::prepare_model_file(b);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("within itself"), std::string::npos) << e.what();
  }
}

// The value each table attribute gets in the probe below.
std::string probe_value(const mj::Mujoco3Attribute& a) {
  if (!a.value.empty()) return a.value;
  if (a.attribute == "actuatorfrcrange") return "-1 1";
  if (a.attribute == "actuatorfrclimited" || a.attribute == "actuatorgravcomp" || a.attribute == "actearly" ||
      a.attribute == "saveinertial")
    return "true";
  if (a.element == "flag") return "disable";
  if (a.element == "camera") return "10 10";
  if (a.attribute == "o_friction") return "1 1 0.005 0.0001 0.0001";
  return "1";
}

// A small model with the attribute on its element.
std::string probe_model(const mj::Mujoco3Attribute& a) {
  const std::string at = " " + a.attribute + "=\"" + probe_value(a) + "\"";
  std::string option, compiler, joint, body, camera, asset, actuator;
  if (a.element == "option") option = "<option" + at + "/>";
  if (a.element == "flag") option = "<option><flag" + at + "/></option>";
  if (a.element == "compiler") compiler = "<compiler" + at + "/>";
  if (a.element == "joint") joint = at;
  if (a.element == "body") body = at;
  if (a.element == "camera") camera = "<camera name='c'" + at + "/>";
  if (a.element == "mesh") asset = "<asset><mesh name='m' vertex='0 0 0 1 0 0 0 1 0 0 0 1'" + at + "/></asset>";
  if (a.element == "position" || a.element == "general")
    actuator = "<actuator><" + a.element + " joint='j'" + at + "/></actuator>";
  if (a.element == "intvelocity") actuator = "<actuator><intvelocity joint='j' actrange='-1 1'" + at + "/></actuator>";
  return "<mujoco>" + compiler + option + asset + "<worldbody>" + camera + "<body name='b'" + body +
         "><joint name='j'" + joint + "/><geom size='0.1'/></body></worldbody>" + actuator + "</mujoco>";
}

TEST(ModelFile, EveryDroppedAttributeIsOneThatMujoco22Rejects) {
  if (!mj::rejects_mujoco3_attributes(mj::linked_version()))
    GTEST_SKIP() << "not applicable by version: the table is for MuJoCo 2.x, this build links " << mj::version();
  const fs::path d = fresh_dir("attributes");
  int i = 0;
  for (const auto& a : mj::mujoco3_physics_attributes()) {
    SCOPED_TRACE(a.attribute + " on " + a.element);
    const std::string path = write(d / ("probe" + std::to_string(i++) + ".xml"), probe_model(a));
    try {
      mj::load_model(path);
      ADD_FAILURE() << "MuJoCo " << mj::version() << " accepts it: it need not be in the table";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_TRUE(msg.find("unrecognized attribute: '" + a.attribute + "'") != std::string::npos ||
                  msg.find("invalid keyword: '" + a.value + "'") != std::string::npos)
          << msg;
    }
    const mj::LoadedModel loaded = mj::load_model_file(path);
    ASSERT_EQ(loaded.edits.attributes_dropped.size(), 1u);
    EXPECT_EQ(loaded.edits.attributes_dropped[0].rfind(a.attribute, 0), 0u) << loaded.edits.attributes_dropped[0];
    EXPECT_THROW(mj::load_model_file(path, {mj::ModelUse::kPhysics}), InputError);  // physics drops nothing
  }
}

TEST(ModelFile, AttributesAreKeptForMujoco3) {
  const fs::path d = fresh_dir("mujoco3");
  const std::string path = write(d / "kv.xml", probe_model({"position", "kv", ""}));
  const mj::PreparedModel p = mj::prepare_model_file(path, {mj::ModelUse::kKinematics, 338});
  EXPECT_TRUE(p.edits.attributes_dropped.empty());
  EXPECT_TRUE(p.xml.empty());
}

// ------------------------------------------------------------------------ URDF traps

TEST(ModelFile, UrdfMeshPathsAsUsersWriteThem) {
  const fs::path d = fresh_dir("urdf-paths");
  // Meshes under a package path, a relative path, and one that is nowhere.
  write_stl(d / "meshes/part.stl");
  write_stl(d / "urdf/assets/other.stl");
  const std::string urdf = R"(<robot name="r">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <collision><geometry><mesh filename="package://my_robot/meshes/part.stl"/></geometry></collision></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><geometry><mesh filename="assets/other.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://my_robot/meshes/gone.stl"/></geometry></collision>
    <collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
  const std::string path = write(d / "urdf/robot.urdf", urdf);
  // The URDF is in urdf/, the package root is its parent.
  const mj::LoadedModel k = mj::load_model_file(path);
  EXPECT_EQ(k.edits.mesh_geoms_dropped, 1);
  ASSERT_EQ(k.edits.missing_files.size(), 1u);
  EXPECT_NE(k.edits.missing_files[0].find("gone.stl"), std::string::npos);
  EXPECT_EQ(k.model->nmesh, 1);  // part.stl (the visual is discarded by MuJoCo's URDF default)
  EXPECT_EQ(k.model->ngeom, 2);  // part.stl and the box
  EXPECT_THROW(mj::load_model_file(path, {mj::ModelUse::kPhysics}), InputError);
  write_stl(d / "meshes/gone.stl");
  const mj::LoadedModel p = mj::load_model_file(path, {mj::ModelUse::kPhysics});
  EXPECT_EQ(p.model->nmesh, 2);
  EXPECT_TRUE(p.notes.empty());
}

}  // namespace
}  // namespace armkin
