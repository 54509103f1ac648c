// The MJCF text reader: the numbers as written give the compiled model's numbers bit for bit,
// the FK built from them agrees with mj_kinematics, and every other way of setting a frame is
// refused with one line naming the element and the attribute.
#include "armkin/mjcf_text.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "armkin/error.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "error_of.hpp"
#include "mujoco_fixture.hpp"
#include "same_frames.hpp"
#include "temp_dir.hpp"

namespace armkin {
namespace {

namespace fs = std::filesystem;

// Every frame number and the structure, exactly.
void expect_same_arrays(const KinematicArrays& t, const KinematicArrays& c) {
  check_same_structure(t, c);
  test::expect_same_frames(t, c, 1e-15);
}

void expect_text_equals_compiled(const std::string& path) {
  SCOPED_TRACE(path);
  const auto m = mj::load_model(path);
  expect_same_arrays(read_mjcf_text(path), mj::kinematic_arrays(m.get()));
}

experiments::FkDiffResult fk_from_text(const std::string& path, const std::string& site, int poses = 300) {
  experiments::FkDiffConfig c;
  c.model = path;
  c.chain.site = site;
  c.poses = poses;
  c.offsets_from = experiments::OffsetsFrom::kText;
  return experiments::run_fk_diff(c);
}

TEST(MjcfText, ThreeArmsGiveTheCompiledNumbersBitForBit) {
  expect_text_equals_compiled(test::embedded_so101());  // scene.xml: through its <include>
  expect_text_equals_compiled(test::arm6());
  if (!test::reference_so101().empty()) expect_text_equals_compiled(test::reference_so101());
}

TEST(MjcfText, FkFromTheTextAgreesWithMujocoOnTheThreeArms) {
  for (const auto& [path, site] : {std::pair<std::string, std::string>{test::embedded_so101(), "gripperframe"},
                                   {test::arm6(), "tool"},
                                   {test::reference_so101(), "gripperframe"}}) {
    if (path.empty()) continue;  // the reference model is not in this checkout
    SCOPED_TRACE(path);
    const auto r = fk_from_text(path, site);
    EXPECT_EQ(r.offsets_from, experiments::OffsetsFrom::kText);
    EXPECT_EQ(r.text_vs_compiled, 0.0);
    EXPECT_LE(r.worst_position_m, 1e-15);
    EXPECT_EQ(r.mujoco_kernel_worst_position_m, 0.0);  // the same numbers, MuJoCo's operations
  }
}

TEST(MjcfText, TrapChainsFromTheirText) {
  // Unnormalised quaternions and axes, refs, slides, a free distractor, a side branch.
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    const std::string path = test::write_temp_xml(test::trap_model_xml(seed), "trap");
    expect_text_equals_compiled(path);
    const auto r = fk_from_text(path, "tip", 100);
    EXPECT_LE(r.worst_position_m, 1e-14);
    // The same numbers as the compiled chain, so the same answers to the bit.
    experiments::FkDiffConfig c;
    c.model = path;
    c.chain.site = "tip";
    c.poses = 100;
    const auto compiled = experiments::run_fk_diff(c);
    EXPECT_EQ(r.worst_position_m, compiled.worst_position_m);
    EXPECT_EQ(r.mujoco_kernel_worst_position_m, compiled.mujoco_kernel_worst_position_m);
  }
}

// A small model around one element, with a floor-free world.
std::string arm(const std::string& compiler, const std::string& defaults, const std::string& body_attrs,
                const std::string& inside) {
  return "<mujoco>" + compiler + "<default>" + defaults + "</default><worldbody><body name=\"link\" " + body_attrs +
         "><joint name=\"j\" axis=\"0 1 0\" range=\"-1 1\"/><geom type=\"sphere\" size=\"0.1\"/>" + inside +
         "</body></worldbody></mujoco>";
}

TEST(MjcfText, DegreesDefaultsAndTypesAsMujocoReadsThem) {
  // No compiler angle: degrees, MuJoCo's default; a hinge's ref and range are converted.
  const std::string deg =
      "<mujoco><default><default class=\"s\"><joint type=\"slide\" range=\"-0.1 0.2\" limited=\"true\"/></default>"
      "</default><worldbody><body name=\"a\" pos=\"0.1 0 0\" quat=\"0.9 0.1 0.2 0.3\">"
      "<joint name=\"h\" axis=\"1 2 3\" ref=\"30\" range=\"-90 45\" limited=\"true\"/><geom size=\"0.1\"/>"
      "<body name=\"b\" childclass=\"s\" pos=\"0 0.2 0\"><joint name=\"s1\" axis=\"0 0 2\" ref=\"0.05\"/>"
      "<geom size=\"0.1\"/><site name=\"tip\" pos=\"0 0 0.1\" quat=\"1 1 0 0\"/></body></body></worldbody></mujoco>";
  const std::string path = test::write_temp_xml(deg, "deg");
  expect_text_equals_compiled(path);
  const KinematicArrays t = read_mjcf_text(path);
  EXPECT_EQ(t.jnt_type[1], 2);  // slide, from the childclass
  EXPECT_NEAR(t.qpos0[0], 30 * 3.14159265358979323846 / 180, 1e-16);
  EXPECT_LE(fk_from_text(path, "tip", 50).worst_position_m, 1e-15);
}

TEST(MjcfText, NestedIncludesAreSplicedInPlace) {
  const fs::path dir = armkin::test::test_temp_dir() / "mjcf-text";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "main.xml") << "<mujoco><compiler angle=\"radian\"/><include file=\"sub/arm.xml\"/>"
                                     "<worldbody><body name=\"late\" pos=\"1 0 0\"><joint name=\"late_j\"/>"
                                     "<geom size=\"0.1\"/></body></worldbody></mujoco>";
  std::ofstream(dir / "sub" / "arm.xml") << "<mujoco><include file=\"sub/tip.xml\"/><worldbody><body name=\"a\" "
                                            "pos=\"0 0 0.1\"><joint name=\"ja\" axis=\"0 1 0\"/><geom size=\"0.1\"/>"
                                            "</body></worldbody></mujoco>";
  std::ofstream(dir / "sub" / "tip.xml") << "<mujoco><worldbody><site name=\"world_site\" pos=\"0 1 0\"/>"
                                            "</worldbody></mujoco>";
  expect_text_equals_compiled((dir / "main.xml").string());
  const KinematicArrays t = read_mjcf_text((dir / "main.xml").string());
  EXPECT_EQ(t.body_names, (std::vector<std::string>{"world", "a", "late"}));
  fs::remove_all(dir);
}

// Exactly one line, naming the element and the attribute.
void expect_refused(const std::string& xml, const std::string& element, const std::string& attribute) {
  SCOPED_TRACE(xml);
  const std::string path = test::write_temp_xml(xml, "refused");
  const std::string what = test::error_of([&] { read_mjcf_text(path); });
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  EXPECT_NE(what.find(element), std::string::npos) << what;
  EXPECT_NE(what.find(attribute), std::string::npos) << what;
}

TEST(MjcfText, RefusesEveryOtherWayOfSettingAFrame) {
  const std::string rad = "<compiler angle=\"radian\"/>";
  expect_refused(arm(rad, "", "euler=\"0.1 0 0\"", ""), "body 'link'", "euler");
  expect_refused(arm(rad, "", "axisangle=\"0 0 1 0.5\"", ""), "body 'link'", "axisangle");
  expect_refused(arm(rad, "", "xyaxes=\"1 0 0 0 1 0\"", ""), "body 'link'", "xyaxes");
  expect_refused(arm(rad, "", "zaxis=\"0 0 1\"", ""), "body 'link'", "zaxis");
  expect_refused(arm(rad, "", "", "<site name=\"s\" type=\"capsule\" size=\"0.01\" fromto=\"0 0 0 0 0 1\"/>"),
                 "site 's'", "fromto");
  expect_refused(arm(rad, "", "", "<site name=\"s\" euler=\"0 0 1\"/>"), "site 's'", "euler");
  // Degrees with an axis-angle: named as such.
  expect_refused(arm("", "", "axisangle=\"0 0 1 30\"", ""), "angle=\"degree\"", "axisangle");
  // A default class (the top one, or one a childclass names) setting a frame attribute.
  expect_refused(arm(rad, "<joint axis=\"1 0 0\"/>", "", ""), "default class 'main'", "joint 'axis'");
  expect_refused(arm(rad, "<default class=\"c\"><site quat=\"1 0 0 1\"/></default>", "childclass=\"c\"",
                     "<site name=\"s\"/>"),
                 "default class 'c'", "site 'quat'");
  expect_refused(arm(rad, "<default class=\"c\"><joint pos=\"0 0 1\"/></default>", "", ""), "default class 'c'",
                 "joint 'pos'");
  expect_refused("<mujoco><compiler angle=\"radian\" coordinate=\"global\"/><worldbody/></mujoco>", "compiler",
                 "coordinate");
  expect_refused("<mujoco><worldbody><frame pos=\"1 0 0\"><body name=\"b\"/></frame></worldbody></mujoco>",
                 "<frame>", "line");
  expect_refused(arm(rad, "", "", "<site name=\"s\" pos=\"0 0\"/>"), "site 's'", "pos");  // two numbers
}

TEST(MjcfText, RefusedFileFailsTheFkDiffBeforeAnyPose) {
  std::string xml = test::trap_model_xml(3);
  xml = std::regex_replace(xml, std::regex("quat=\"[^\"]*\""), "euler=\"0.1 0.2 0.3\"",
                           std::regex_constants::format_first_only);
  const std::string path = test::write_temp_xml(xml, "trap_euler");
  EXPECT_THROW(fk_from_text(path, "tip", 10), InputError);
  experiments::FkDiffConfig compiled;  // the compiled path still reads the same file
  compiled.model = path;
  compiled.chain.site = "tip";
  compiled.poses = 10;
  EXPECT_LE(experiments::run_fk_diff(compiled).worst_position_m, 1e-14);
}

TEST(MjcfText, StructureMismatchIsNamed) {
  const auto m = mj::load_model(test::arm6());
  KinematicArrays c = mj::kinematic_arrays(m.get());
  KinematicArrays t = read_mjcf_text(test::arm6());
  t.jnt_names[2] = "renamed";
  const std::string what = test::error_of([&] { check_same_structure(t, c); });
  EXPECT_NE(what.find("jnt_names[2]"), std::string::npos) << what;
}

// fk-diff --offsets-from text reads the document the MuJoCo loader read and pre-edited (one parse):
// what the pre-edit drops or rewrites (a missing mesh, its geom and contact pair, MuJoCo 3
// attributes below MuJoCo 3, asset paths, an added <compiler>) must change nothing the text
// reader returns.
TEST(MjcfText, TheLoadersEditedDocumentGivesTheSameArrays) {
  const std::string xml =
      "<mujoco><compiler meshdir=\"assets\"/><asset><mesh name=\"m\" file=\"gone.stl\"/></asset>"
      "<default><joint actuatorfrcrange=\"-1 1\" range=\"-30 60\"/></default>"
      "<worldbody><body name=\"a\" pos=\"0.1 0 0\" quat=\"0.9 0.1 0.2 0.3\" gravcomp=\"1\">"
      "<joint name=\"h\" axis=\"1 2 3\" ref=\"30\" limited=\"true\" actuatorfrcrange=\"-2 2\"/>"
      "<geom name=\"shell\" type=\"mesh\" mesh=\"m\"/><geom name=\"keep\" size=\"0.1\"/>"
      "<body name=\"b\" pos=\"0 0.2 0\"><joint name=\"s\" type=\"slide\" axis=\"0 0 2\"/><geom size=\"0.1\"/>"
      "<site name=\"tip\" pos=\"0 0 0.1\" quat=\"1 1 0 0\"/></body></body></worldbody>"
      "<contact><pair geom1=\"shell\" geom2=\"keep\"/></contact></mujoco>";
  const std::string path = test::write_temp_xml(xml, "edited");
  const KinematicArrays fresh = read_mjcf_text(path);
  ModelFile file = read_model_file(path);
  const mj::PreparedModel prepared = mj::prepare_model_file(file, {mj::ModelUse::kKinematics, 2002002});
  ASSERT_EQ(prepared.edits.notes.size(), 2u);  // the mesh and the MuJoCo 3 attributes went
  EXPECT_EQ(prepared.edits.mesh_geoms_dropped, 1);
  EXPECT_EQ(prepared.edits.contact_pairs_dropped, 1);
  const KinematicArrays edited = read_mjcf_text(file);
  expect_same_arrays(edited, fresh);
  EXPECT_EQ(edited.jnt_range, fresh.jnt_range);
  EXPECT_EQ(edited.jnt_type, fresh.jnt_type);
  EXPECT_NEAR(edited.jnt_range[1], 60 * 3.14159265358979323846 / 180, 1e-15);  // from the default
}

TEST(MjcfText, MissingOrBrokenFiles) {
  EXPECT_THROW(read_mjcf_text("/nonexistent/model.xml"), InputError);
  EXPECT_THROW(read_mjcf_text(test::write_temp_xml("<mujoco><worldbody>", "broken")), InputError);
  const std::string urdf = test::write_temp_xml("<robot name=\"urdf\"/>", "urdf");
  EXPECT_EQ(test::error_of([&] { read_mjcf_text(urdf); }), urdf + " has no <mujoco> root element");
}

}  // namespace
}  // namespace armkin
