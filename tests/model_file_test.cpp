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
#include <utility>
#include <vector>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/random.hpp"
#include "error_of.hpp"
#include "mujoco_fixture.hpp"
#include "reference_poses.hpp"
#include "same_frames.hpp"
#include "temp_dir.hpp"

namespace armkin {
namespace {

namespace fs = std::filesystem;
using test::error_of;

const std::string kShared = ARMKIN_SOURCE_DIR "/../shared/models/so-arm100";
const std::string kUrdf = kShared + "/so101_new_calib.urdf";
const std::string kMakersMjcf = kShared + "/so101_new_calib.xml";

bool have_shared() { return fs::exists(kUrdf) && fs::exists(kMakersMjcf); }

// A fresh directory for one test's files.
fs::path fresh_dir(const std::string& name) {
  const fs::path d = armkin::test::test_temp_dir() / "model-file" / name;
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
  EXPECT_EQ(a.jnt_type, b.jnt_type);
  test::expect_same_frames(a, b);  // bit for bit: the edits move no frame
}

// ------------------------------------------------------------------------ the makers' files

TEST(ModelFile, MakersUrdfLoadsWithoutItsMeshesAndKeepsTheToolFrame) {
  if (!have_shared()) ARMKIN_MISSING("../shared/models/so-arm100 not present");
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
  if (!have_shared()) ARMKIN_MISSING("../shared/models/so-arm100 not present");
  const mj::Arm arm = mj::load_arm(kUrdf, {"", "gripper_frame_link", {}}, mj::ModelFileOptions{});
  FkWorkspace ws(arm.chain);
  double worst = 0;
  test::for_reference_poses(arm, arm.chain, 7, 2000, [&](const double* q, const mj::ReferencePose& ref) {
    forward_kinematics(arm.chain, q, ws);
    worst = std::max(worst, norm(sub(ws.p_WE, ref.p_WE)));
  });
  EXPECT_LE(worst, 1e-15);
}

TEST(ModelFile, MakersUrdfIsRefusedForPhysics) {
  if (!have_shared()) ARMKIN_MISSING("../shared/models/so-arm100 not present");
  const std::string msg = error_of([&] { mj::load_model_file(kUrdf, {mj::ModelUse::kPhysics}); });
  EXPECT_NE(msg.find("13 mesh files are missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("physics"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

TEST(ModelFile, MakersMjcfLoadsForKinematicsWithKvDropped) {
  if (!have_shared()) ARMKIN_MISSING("../shared/models/so-arm100 not present");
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
  if (test::reference_so101().empty()) ARMKIN_MISSING("so101-mujoco2 not present");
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
    const std::string msg = error_of([&] { mj::prepare_model_file(path); });
    EXPECT_NE(msg.find("is neither MJCF nor URDF"), std::string::npos) << name << ": " << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << name << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  // A broken MJCF or URDF is named as what it meant to be.
  for (const auto& [name, text, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"model.xml", "<mujoco><worldbody>", "looks like MJCF but is not well-formed XML"},
           {"robot.urdf", "<?xml version='1.0'?>\n<robot name='r'><link name='a'></robot>",
            "looks like URDF but is not well-formed XML"}}) {
    const std::string msg = error_of([&] { mj::prepare_model_file(write(d / name, text)); });
    EXPECT_NE(msg.find(needle), std::string::npos) << name << ": " << msg;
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

// kMeshArm in d with its included assets and the one mesh file that is there; the arm's path.
std::string write_mesh_arm(const fs::path& d) {
  const std::string path = write(d / "arm.xml", kMeshArm);
  write(d / "parts/assets.xml", kMeshAssets);
  write_stl(d / "assets/tetra.stl");
  return path;
}

TEST(ModelFile, MjcfMissingMeshesAreDroppedForKinematicsOnly) {
  const fs::path d = fresh_dir("mjcf-meshes");
  const std::string path = write_mesh_arm(d);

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

  const std::string refused = error_of([&] { mj::load_model_file(path, {mj::ModelUse::kPhysics}); });
  EXPECT_NE(refused.find("2 mesh files are missing"), std::string::npos) << refused;
  // With every mesh there, physics compiles the file itself, untouched.
  write_stl(d / "assets/missing_shell.stl");
  write_stl(d / "assets/sub/box_from_mesh.stl");
  const mj::PreparedModel full = mj::prepare_model_file(path, {mj::ModelUse::kPhysics});
  EXPECT_TRUE(full.xml.empty());
  const mj::LoadedModel physics = mj::load_model_file(path, {mj::ModelUse::kPhysics});
  EXPECT_EQ(physics.model->nmesh, 3);
  EXPECT_EQ(physics.model->npair, 1);
}

// Issue 38, item 4: every asset file a kinematic command does not need, not only meshes. The
// textures (one a cube of six files, one face missing), the skin and one height field are
// missing; a builtin texture and a height field without a file stay.
const char* kAssetArm = R"(<mujoco model="assets">
  <compiler angle="radian" texturedir="tex" meshdir="geo" autolimits="true"/>
  <asset>
    <texture name="wood" type="2d" file="wood.png"/>
    <texture type="cube" fileright="r.png" fileleft="l.png" fileup="u.png" filedown="d.png" filefront="f.png"
             fileback="b.png"/>
    <texture name="grid" type="2d" builtin="checker" width="8" height="8" rgb1="0 0 0" rgb2="1 1 1"/>
    <material name="woody" texture="wood" rgba="0.6 0.4 0.2 1"/>
    <material name="gridded" texture="grid"/>
    <material name="plain" rgba="1 0 0 1"/>
    <hfield name="terrain" file="terrain.png" size="1 1 0.1 0.1"/>
    <hfield name="pad" nrow="4" ncol="4" size="1 1 0.1 0.1"/>
    <skin file="arm.skn"/>
  </asset>
  <worldbody>
    <geom name="ground" type="hfield" hfield="terrain"/>
    <geom name="flat" type="hfield" hfield="pad" pos="3 0 0"/>
    <body name="link1" pos="0 0 0.1">
      <joint name="j1" axis="0 1 0" range="-1 1"/>
      <geom name="g1" size="0.02" material="woody"/>
      <body name="link2" pos="0 0.05 0.2">
        <joint name="j2" axis="1 0 0" range="-1 1"/>
        <geom size="0.02" material="gridded"/>
        <site name="tip" pos="0 0 0.1"/>
      </body>
    </body>
  </worldbody>
  <contact><pair geom1="ground" geom2="g1"/></contact>
</mujoco>
)";

TEST(ModelFile, MissingTexturesSkinsAndHeightFieldsAreDropped) {
  const fs::path d = fresh_dir("mjcf-assets");
  const std::string path = write(d / "arm.xml", kAssetArm);
  for (const char* face : {"r", "l", "u", "d", "f"}) write(d / "tex" / (std::string(face) + ".png"), "x");

  const mj::LoadedModel k = mj::load_model_file(path);
  EXPECT_EQ(k.edits.textures_dropped, 2);
  EXPECT_EQ(k.edits.materials_edited, 1);
  EXPECT_EQ(k.edits.skins_dropped, 1);
  EXPECT_EQ(k.edits.hfields_dropped, 1);
  EXPECT_EQ(k.edits.hfield_geoms_dropped, 1);
  EXPECT_EQ(k.edits.contact_pairs_dropped, 1);
  EXPECT_EQ(k.edits.missing_asset_files,
            (std::vector<std::string>{(d / "tex/wood.png").string(), (d / "tex/b.png").string(),
                                      (d / "geo/terrain.png").string(), (d / "geo/arm.skn").string()}));
  EXPECT_EQ(k.model->ntex, 1);  // the builtin one
  EXPECT_EQ(k.model->nhfield, 1);
  EXPECT_EQ(k.model->nskin, 0);
  EXPECT_EQ(k.model->ngeom, 3);
  EXPECT_EQ(k.model->nmat, 3);  // "woody" keeps its colour without its texture
  ASSERT_EQ(k.notes.size(), 1u);
  EXPECT_EQ(k.notes[0], "kinematics only: 4 asset files are missing (first: " + (d / "tex/wood.png").string() +
                            "); dropped 2 textures (unset on 1 material), 1 skin and 1 height field with the 1 geom that "
                            "uses it");

  // The frames are those of the file written without the missing assets.
  std::string bare = kAssetArm;
  for (const std::string cut :
       {"    <texture name=\"wood\" type=\"2d\" file=\"wood.png\"/>\n", " texture=\"wood\"",
        "    <hfield name=\"terrain\" file=\"terrain.png\" size=\"1 1 0.1 0.1\"/>\n", "    <skin file=\"arm.skn\"/>\n",
        "    <geom name=\"ground\" type=\"hfield\" hfield=\"terrain\"/>\n",
        "  <contact><pair geom1=\"ground\" geom2=\"g1\"/></contact>\n"}) {
    ASSERT_NE(bare.find(cut), std::string::npos) << cut;
    bare.erase(bare.find(cut), cut.size());
  }
  bare.erase(bare.find("    <texture type=\"cube\""), bare.find("    <texture name=\"grid\"") - bare.find("    <texture type=\"cube\""));
  const mj::LoadedModel ref = mj::load_model_file(write(d / "bare.xml", bare));
  EXPECT_TRUE(ref.notes.empty());
  expect_same_kinematics(mj::kinematic_arrays(k.model.get()), mj::kinematic_arrays(ref.model.get()));

  // Physics needs the height field; textures and skins only colour a picture, so they go there too.
  EXPECT_EQ(error_of([&] { mj::load_model_file(path, {mj::ModelUse::kPhysics}); }),
            "model '" + path + "': 1 height-field file is missing (first: " + (d / "geo/terrain.png").string() +
                "); physics needs the collision geometry, so this command cannot run without them (kinematics-only "
                "commands drop the height fields)");
  std::string no_terrain = kAssetArm;
  no_terrain.replace(no_terrain.find("file=\"terrain.png\""), 18, "nrow=\"2\" ncol=\"2\"");
  const mj::LoadedModel p = mj::load_model_file(write(d / "physics.xml", no_terrain), {mj::ModelUse::kPhysics});
  EXPECT_EQ(p.model->nhfield, 2);
  EXPECT_EQ(p.model->ngeom, 4);
  EXPECT_EQ(p.model->npair, 1);
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_EQ(p.notes[0], "3 asset files are missing (first: " + (d / "tex/wood.png").string() +
                            "); dropped 2 textures (unset on 1 material) and 1 skin (textures and skins only colour a "
                            "picture)");
}

// The loader from a file read once (what fk-diff does) edits and prints as from the path; a
// document is pre-edited once only.
TEST(ModelFile, AFileReadOnceIsPreparedAsThePathIs) {
  const fs::path d = fresh_dir("read-once");
  const std::string path = write_mesh_arm(d);
  const mj::PreparedModel by_path = mj::prepare_model_file(path);
  ModelFile file = read_model_file(path);
  EXPECT_EQ(file.included(), (std::vector<std::string>{(d / "parts/assets.xml").string()}));
  const mj::PreparedModel by_file = mj::prepare_model_file(file);
  EXPECT_FALSE(by_file.xml.empty());
  EXPECT_EQ(by_file.xml, by_path.xml);
  EXPECT_EQ(by_file.edits.notes, by_path.edits.notes);
  EXPECT_EQ(by_file.edits.missing_files, by_path.edits.missing_files);
  EXPECT_THROW(mj::prepare_model_file(file), std::logic_error);
  ModelFile again = read_model_file(path);
  const mj::LoadedModel loaded = mj::load_model_file(again);
  EXPECT_EQ(loaded.model->ngeom, 1);
  EXPECT_EQ(loaded.format, ModelFormat::kMjcf);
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

// ------------------------------------------------------------------- URDF joint types

// A two-link URDF whose joint has `type` (the whole attribute, or nothing), and a transmission
// that names the joint without a type (not a <robot> joint: never checked).
std::string urdf_with_joint(const std::string& type) {
  return R"(<robot name="r">
  <link name="base"/>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>
  <joint name="j1" )" + type + R"(><parent link="base"/><child link="l1"/><origin xyz="0.1 0.2 0.3" rpy="0 0 0.5"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <transmission name="t"><type>transmission_interface/SimpleTransmission</type>
    <joint name="j1"><hardwareInterface>EffortJointInterface</hardwareInterface></joint></transmission>
</robot>)";
}

// The five types MuJoCo 2.2.2 places after armkin's edits, as it places them.
TEST(ModelFile, UrdfJointTypesThatMujocoTakes) {
  const fs::path d = fresh_dir("urdf-types");
  struct Case {
    std::string type;
    std::vector<int> jnt_type;  // what MuJoCo makes of it
    std::vector<int> limited;
  };
  // MuJoCo 2.2.2 reads <limit> for every type: a continuous joint with one is a limited hinge
  // (urdfdom's reading, URDF, and MuJoCo 4.2.0 leave it unlimited), and a planar joint's first
  // slide gets it.
  const int continuous_limited = mj::urdf_limits_continuous_joints(mj::linked_version());
  const std::vector<Case> cases{{"revolute", {mjJNT_HINGE}, {1}},
                                {"continuous", {mjJNT_HINGE}, {continuous_limited}},
                                {"prismatic", {mjJNT_SLIDE}, {1}},
                                {"fixed", {}, {}},
                                {"planar", {mjJNT_SLIDE, mjJNT_SLIDE, mjJNT_HINGE}, {1, 0, 0}}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.type);
    const mj::LoadedModel m = mj::load_model_file(write(d / (c.type + ".urdf"), urdf_with_joint("type=\"" + c.type + "\"")));
    ASSERT_EQ(m.model->njnt, static_cast<int>(c.jnt_type.size()));
    for (int j = 0; j < m.model->njnt; ++j) {
      EXPECT_EQ(m.model->jnt_type[j], c.jnt_type[j]);
      EXPECT_EQ(m.model->jnt_limited[j], c.limited[j]);
    }
    const int l1 = body_id(m.model.get(), "l1");
    ASSERT_GE(l1, 0);
    EXPECT_EQ(m.model->body_pos[3 * l1 + 1], 0.2);  // the frame is the origin's
  }
}

// Anything else crashed MuJoCo 2.2.2 (SIGSEGV, no message) or was refused by it without naming the
// joint: one line before MuJoCo reads the file, naming the joint, the type and the valid types.
TEST(ModelFile, UrdfJointTypesOutsideUrdfAreOneLine) {
  const fs::path d = fresh_dir("urdf-bad-types");
  const std::string valid = "use revolute, continuous, prismatic, fixed or planar";
  struct Case {
    std::string attribute, needle;
  };
  const std::vector<Case> cases{
      {"type=\"Revolute\"", "joint 'j1' has type \"Revolute\", which is not a URDF joint type; " + valid + " (types are lower case)"},
      {"type=\"PRISMATIC\"", "has type \"PRISMATIC\""},
      {"type=\"banana\"", "joint 'j1' has type \"banana\", which is not a URDF joint type; " + valid},
      {"type=\"ball\"", "has type \"ball\""},
      {"type=\"spherical\"", "has type \"spherical\""},
      {"type=\"revolute \"", "has type \"revolute \""},
      {"type=\"\"", "has type \"\""},
      {"type=\"nan\"", "has type \"nan\""},  // a type, not a number
      {"", "joint 'j1' has no type; " + valid},
      {"type=\"floating\"", "joint 'j1' is floating: MuJoCo " + mj::version() + " makes it a free joint"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.attribute);
    const std::string path = write(d / "robot.urdf", urdf_with_joint(c.attribute));
    for (const auto use : {mj::ModelUse::kKinematics, mj::ModelUse::kPhysics}) {
      const std::string what = error_of([&] { mj::prepare_model_file(path, {use}); });
      EXPECT_NE(what.find(c.needle), std::string::npos) << what;
      EXPECT_NE(what.find("model '" + path + "' line 4: "), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    EXPECT_THROW(mj::load_model_file(path), InputError);
  }
}

// ------------------------------------------------------------------- numbers in the text

// Refused by the loader for `use`, with the message containing every needle.
void expect_refused(const std::string& path, const std::vector<std::string>& needles) {
  for (const auto use : {mj::ModelUse::kKinematics, mj::ModelUse::kPhysics}) {
    const std::string what = error_of([&] { mj::load_model_file(path, {use}); });
    for (const auto& n : needles) EXPECT_NE(what.find(n), std::string::npos) << "needle: " << n << "\n" << what;
    EXPECT_NE(what.find("; every number in a model file must be finite"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// A two-body MJCF arm; each field, when set, replaces that place's attributes. Every place has a
// trap MuJoCo itself lets through (a first entry nan makes a vector zeros, inf is taken silently).
struct Mjcf {
  std::string defaults, body, joint, geom, site, inertial, rest;
  std::string xml() const {
    const auto or_else = [](const std::string& a, const std::string& b) { return a.empty() ? b : a; };
    return "<mujoco><default>" + defaults + "</default><worldbody>"
           "<body name='l1' pos='0 0 0.1'><joint name='j1' axis='0 0 1'/><geom size='0.02' mass='0.1'/>"
           "<body name='l2' " + or_else(body, "pos='0 0 0.1'") + "><joint name='j2' " + or_else(joint, "axis='0 1 0'") +
           "/><geom name='g2' " + or_else(geom, "size='0.02'") + "/>"
           "<inertial " + or_else(inertial, "pos='0 0 0' mass='0.1' diaginertia='1e-4 1e-4 1e-4'") + "/>"
           "<site name='tip' " + or_else(site, "pos='0 0 0.1'") + "/></body></body>"
           "</worldbody>" + rest + "</mujoco>";
  }
};

TEST(ModelFile, NonFiniteMjcfNumbersAreRefusedWhereverTheyAre) {
  const fs::path d = fresh_dir("mjcf-nonfinite");
  struct Case {
    Mjcf model;
    std::vector<std::string> needles;
  };
  const auto body = [](const std::string& a) { Mjcf m; m.body = a; return m; };
  const auto joint = [](const std::string& a) { Mjcf m; m.joint = a; return m; };
  const auto geom = [](const std::string& a) { Mjcf m; m.geom = a; return m; };
  const auto site = [](const std::string& a) { Mjcf m; m.site = a; return m; };
  const auto inertial = [](const std::string& a) { Mjcf m; m.inertial = a; return m; };
  const auto defaults = [](const std::string& a) { Mjcf m; m.defaults = a; return m; };
  const auto rest = [](const std::string& a) { Mjcf m; m.rest = a; return m; };
  const std::vector<Case> cases{
      // The issue's case: MuJoCo 2.2.2 made this link offset (0, 0, 0), and armkin passed it.
      {body("euler='nan -0.028 0'"), {"body 'l2' euler is not finite (\"nan -0.028 0\", entry 1 is nan)"}},
      {body("quat='NaN 0 0 1'"), {"body 'l2' quat is not finite", "entry 1 is NaN"}},
      {body("quat='NAN 0 0 1'"), {"entry 1 is NAN"}},
      {body("quat='-nan 0 0 1'"), {"entry 1 is -nan"}},
      {body("quat='1 0 0 +inf'"), {"entry 4 is +inf"}},
      {body("axisangle='0 0 1 -Infinity'"), {"body 'l2' axisangle", "entry 4 is -Infinity"}},
      {body("xyaxes='1 0 0 0 1 1e999'"), {"body 'l2' xyaxes", "entry 6 is 1e999"}},
      {body("zaxis='0 nan(0x1) 1'"), {"body 'l2' zaxis", "entry 2 is nan(0x1)"}},
      {joint("axis='INF 0 1'"), {"joint 'j2' axis is not finite", "entry 1 is INF"}},
      {joint("range='nan 1' limited='true'"), {"joint 'j2' range"}},
      {joint("ref='inf'"), {"joint 'j2' ref is not finite (\"inf\")"}},
      {joint("pos='0 0 -1e400'"), {"joint 'j2' pos", "entry 3 is -1e400"}},
      {joint("springref='nan' damping='1'"), {"joint 'j2' springref"}},
      {joint("damping='inf'"), {"joint 'j2' damping"}},
      {geom("fromto='nan 0 0 0 0 0.1'"), {"geom 'g2' fromto"}},
      {geom("size='nan'"), {"geom 'g2' size"}},
      {geom("rgba='nan 0 0 1'"), {"geom 'g2' rgba"}},  // off the chain, but still a number that is not one
      {site("pos='nan 0 0.1'"), {"site 'tip' pos", "entry 1 is nan"}},
      {site("quat='1 0 inf 0'"), {"site 'tip' quat"}},
      {inertial("pos='0 0 0' mass='inf' diaginertia='1 1 1'"), {"body 'l2' inertial mass is not finite (\"inf\")"}},
      {inertial("pos='nan 0 0' mass='1' diaginertia='1 1 1'"), {"body 'l2' inertial pos"}},
      {inertial("pos='0 0 0' mass='1' fullinertia='1 1 1 0 0 -nan'"), {"body 'l2' inertial fullinertia", "entry 6 is -nan"}},
      {defaults("<default class='arm'><joint range='0 nan'/></default>"), {"default class 'arm' joint range", "line 1"}},
      {defaults("<geom size='inf'/>"), {"default class 'main' geom size"}},
      {rest("<option gravity='0 0 nan'/>"), {"mujoco option gravity"}},
      {rest("<actuator><position joint='j2' kp='nan'/></actuator>"), {"actuator position kp"}},
  };
  for (const Case& c : cases) {
    const std::string xml = c.model.xml();
    SCOPED_TRACE(xml);
    expect_refused(write(d / "arm.xml", xml), c.needles);
  }
}

TEST(ModelFile, NonFiniteNumbersInAnIncludedFileNameThatFile) {
  const fs::path d = fresh_dir("mjcf-include-nonfinite");
  write(d / "parts/link.xml",
        "<mujoco>\n<body name='l2' pos='0 0 0.1'>\n<joint name='j2' axis='nan 1 0'/><geom size='0.02'/></body>\n</mujoco>");
  const std::string main = write(d / "arm.xml",
                                 "<mujoco><worldbody><body name='l1'><joint name='j1'/><geom size='0.02'/>"
                                 "<include file='parts/link.xml'/></body></worldbody></mujoco>");
  expect_refused(main, {"model '" + main + "', included file 'parts/link.xml' line 3: joint 'j2' axis is not finite"});
  // One level further down.
  write(d / "parts/outer.xml", "<mujoco><include file='parts/link.xml'/></mujoco>");
  const std::string nested = write(d / "nested.xml",
                                   "<mujoco><worldbody><body name='l1'><joint name='j1'/><geom size='0.02'/>"
                                   "<include file='parts/outer.xml'/></body></worldbody></mujoco>");
  expect_refused(nested, {"included file 'parts/link.xml' line 3: joint 'j2' axis"});
}

// A URDF arm with `attrs` in place of each place's ordinary attributes.
std::string urdf_arm(const std::string& origin, const std::string& axis = "xyz=\"0 0 1\"",
                     const std::string& limit = "lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"",
                     const std::string& inertial = "<mass value=\"1\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>",
                     const std::string& more = "") {
  return R"(<robot name="r">
  <link name="base"/>
  <link name="l1"><inertial>)" + inertial + R"(</inertial></link>
  <link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin )" + origin + R"(/>
    <axis )" + axis + R"(/><limit )" + limit + R"(/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>)" + more + R"(</joint>
</robot>)";
}

TEST(ModelFile, NonFiniteUrdfNumbersAreRefused) {
  const fs::path d = fresh_dir("urdf-nonfinite");
  const std::string o = "xyz=\"0 0 0.1\" rpy=\"0 0 0\"";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      // model-diff called an arm with this origin "the same arm" as one without the rotation.
      {urdf_arm("xyz=\"0 0 0.1\" rpy=\"nan 0.3 0\""), {"joint 'j1' origin rpy is not finite (\"nan 0.3 0\", entry 1 is nan)"}},
      {urdf_arm("xyz=\"NaN 0 0.1\" rpy=\"0 0 0\""), {"joint 'j1' origin xyz", "entry 1 is NaN"}},
      {urdf_arm("xyz=\"0 -inf 0.1\""), {"joint 'j1' origin xyz", "entry 2 is -inf"}},
      {urdf_arm(o, "xyz=\"0 0 1e999\""), {"joint 'j1' axis xyz", "entry 3 is 1e999"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-nan\" upper=\"1\" effort=\"1\" velocity=\"1\""), {"joint 'j1' limit lower"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"Infinity\" effort=\"1\" velocity=\"1\""), {"joint 'j1' limit upper"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"1\" effort=\"inf\" velocity=\"1\""), {"joint 'j1' limit effort"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"NAN\""), {"joint 'j1' limit velocity"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"", "<mass value=\"nan\"/>"),
       {"link 'l1' mass value is not finite (\"nan\")"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"",
                "<origin xyz=\"inf 0 0\"/><mass value=\"1\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>"),
       {"link 'l1' origin xyz"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"",
                "<mass value=\"1\"/><inertia ixx=\"nan\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>"),
       {"link 'l1' inertia ixx"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"",
                "<mass value=\"1\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>",
                "<mimic joint=\"j1\" multiplier=\"nan\" offset=\"0\"/>"),
       {"joint 'j2' mimic multiplier"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"",
                "<mass value=\"1\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>",
                "<mimic joint=\"j1\" multiplier=\"1\" offset=\"-inf\"/>"),
       {"joint 'j2' mimic offset"}},
      {urdf_arm(o, "xyz=\"0 0 1\"", "lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"",
                "<mass value=\"1\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>",
                "<dynamics damping=\"nan\" friction=\"0\"/>"),
       {"joint 'j2' dynamics damping"}},
  };
  for (const auto& [xml, needles] : cases) {
    SCOPED_TRACE(xml);
    expect_refused(write(d / "arm.urdf", xml), needles);
  }
}

// Names, classes, references and file names are text: one that reads like "nan" or "inf" is
// not a number. Numbers that are finite in any spelling pass too.
TEST(ModelFile, TextThatReadsLikeNanIsNotANumber) {
  const fs::path d = fresh_dir("text-like-nan");
  const std::string mjcf = write(d / "arm.xml",
      "<mujoco model='inf'><default><default class='nan'><joint damping='0.1'/></default></default>"
      "<asset><material name='Infinity' rgba='1 0 0 1'/><mesh name='NaN' file='inf.stl'/></asset>"
      "<worldbody><body name='nan' pos='0 0 1e-999' childclass='nan'><joint name='inf' axis='0 .5 1'/>"
      "<geom name='-nan' size='+0.02' material='Infinity' mass='1E-1'/><geom mesh='NaN'/>"
      "<site name='INF' pos='.1 -0. 1.5e+0'/></body></worldbody>"
      "<contact><exclude body1='nan' body2='world'/></contact></mujoco>");
  const mj::LoadedModel m = mj::load_model_file(mjcf);  // inf.stl is missing: dropped with its geom
  EXPECT_EQ(m.edits.mesh_assets_dropped, 1);
  EXPECT_EQ(m.model->njnt, 1);
  const std::string urdf = write(d / "robot.urdf", R"(<robot name="nan">
  <link name="inf"/>
  <link name="nan"><inertial><mass value="1"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><geometry><mesh filename="package://inf/meshes/nan.stl"/></geometry><material name="NaN"/></visual></link>
  <joint name="Infinity" type="continuous"><parent link="inf"/><child link="nan"/><origin xyz="0 0 1e-400" rpy="-0 0 0"/></joint>
</robot>)");
  const mj::LoadedModel u = mj::load_model_file(urdf);
  EXPECT_EQ(u.model->njnt, 1);
  EXPECT_EQ(u.edits.mesh_geoms_dropped, 1);
}

}  // namespace
}  // namespace armkin
