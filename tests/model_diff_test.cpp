// model-diff on real files and on synthetic pairs made here from the embedded SO-101: a known
// joint offset, a flipped axis, a moved tool frame and a changed link length. Each must be found,
// fitted to what was changed and named in the verdict.
#include "armkin/experiments/model_diff.hpp"

#include <gtest/gtest.h>


#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>

#include "armkin/error.hpp"
#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"
#include "cli_helpers.hpp"
#include "error_of.hpp"
#include "mujoco_fixture.hpp"
#include "temp_dir.hpp"

namespace armkin::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

std::string so101_text() { return test::slurp(std::string(ARMKIN_SOURCE_DIR) + "/models/so101/so101.xml"); }

// The embedded SO-101 with substrings replaced (each must occur exactly once).
std::string variant(const std::vector<std::pair<std::string, std::string>>& edits, const std::string& stem) {
  std::string xml = so101_text();
  for (const auto& [from, to] : edits) {
    const size_t at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(xml.find(from, at + 1), std::string::npos) << from;
    if (at != std::string::npos) xml.replace(at, from.size(), to);
  }
  return test::write_temp_xml(xml, stem);
}
std::string variant(const std::string& from, const std::string& to, const std::string& stem) {
  return variant({{from, to}}, stem);
}

ModelDiffResult diff(const std::string& b, FitKind fit, int poses = 400) {
  ModelDiffConfig cfg;
  cfg.model_a = test::embedded_so101();
  cfg.model_b = b;
  cfg.fit = fit;
  cfg.poses = poses;
  return run_model_diff(cfg);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ModelDiff, EmbeddedAgainstMenagerieIsTheSameArm) {
  if (test::reference_so101().empty()) ARMKIN_MISSING("reference model not present");
  ModelDiffConfig cfg;
  cfg.model_a = test::embedded_so101();
  cfg.model_b = test::reference_so101();
  const ModelDiffResult r = run_model_diff(cfg);
  EXPECT_EQ(r.poses, 2000);
  EXPECT_LE(r.raw.worst_m, 1e-15);
  EXPECT_LE(r.raw.worst_rotation_deg, 1e-12);
  EXPECT_TRUE(r.first_divergence.empty()) << r.first_divergence;
  ASSERT_EQ(r.joints.size(), 5u);
  for (const auto& row : r.joints) {
    EXPECT_EQ(row.a, row.b);
    EXPECT_LE(row.anchor_gap_m, 1e-15) << row.a;
  }
  EXPECT_LE(r.after_fit.worst_m, 1e-12);
  EXPECT_TRUE(has(r.verdict, "same arm: the models agree")) << r.verdict;
}

// The makers' files (../shared/models/so-arm100), read through the loader of every --model:
// meshes absent, the URDF's fixed links kept.
std::string makers(const std::string& file) {
  const std::string path = std::string(ARMKIN_SOURCE_DIR) + "/../shared/models/so-arm100/" + file;
  return std::filesystem::exists(path) ? path : "";
}

ModelDiffResult diff_files(const std::string& a, const std::string& frame_a, const std::string& b,
                           const std::string& frame_b, FitKind fit) {
  ModelDiffConfig cfg;
  cfg.model_a = a;
  cfg.frame_a = frame_a;
  cfg.model_b = b;
  cfg.frame_b = frame_b;
  cfg.fit = fit;
  return run_model_diff(cfg);
}

TEST(ModelDiff, MenagerieAgainstMakersUrdfDiffersByTheToolFrame) {
  if (test::reference_so101().empty() || makers("so101_new_calib.urdf").empty())
    ARMKIN_MISSING("reference models not present");
  const ModelDiffResult r = diff_files(test::reference_so101(), "gripperframe", makers("so101_new_calib.urdf"),
                                       "gripper_frame_link", FitKind::kFrames);
  // The tool frames are 19.9 mm and a quarter turn apart; every joint agrees to the URDF's rounding.
  EXPECT_NEAR(r.raw.median_m, 0.0199, 0.0002);
  EXPECT_NEAR(r.raw.worst_rotation_deg, 90.0, 0.01);
  EXPECT_EQ(r.first_divergence, "tool");
  for (const auto& row : r.joints) EXPECT_LE(row.anchor_gap_m, 1e-5) << row.a;
  EXPECT_LE(r.after_fit.worst_m, 10e-6);
  EXPECT_TRUE(has(r.verdict, "same arm: the tool frames differ by 19.9 mm")) << r.verdict;
}

TEST(ModelDiff, MakersUrdfAgainstMakersMjcfTurnTheToolFrame) {
  if (makers("so101_new_calib.urdf").empty() || makers("so101_new_calib.xml").empty())
    ARMKIN_MISSING("reference models not present");
  const ModelDiffResult r = diff_files(makers("so101_new_calib.urdf"), "gripper_frame_link",
                                       makers("so101_new_calib.xml"), "gripperframe", FitKind::kAll);
  // Same tool point to a few micrometres, tool axes a quarter turn apart.
  EXPECT_LE(r.raw.worst_m, 1e-5);
  EXPECT_NEAR(r.raw.worst_rotation_deg, 90.0, 0.01);
  EXPECT_EQ(r.first_divergence, "tool");
  EXPECT_LE(r.after_fit.worst_m, 10e-6);
  EXPECT_TRUE(has(r.verdict, "same arm")) << r.verdict;
}

TEST(ModelDiff, EmbeddedAgainstMakersUrdfIsMenageriesGap) {
  if (makers("so101_new_calib.urdf").empty()) ARMKIN_MISSING("reference models not present");
  const ModelDiffResult r = diff_files(test::embedded_so101(), "gripperframe", makers("so101_new_calib.urdf"),
                                       "gripper_frame_link", FitKind::kFrames);
  EXPECT_NEAR(r.raw.median_m, 0.0199, 0.0002);
  EXPECT_EQ(r.first_divergence, "tool");
  EXPECT_LE(r.after_fit.worst_m, 10e-6);
}

TEST(ModelDiff, KnownJointOffsetIsFittedAndNamed) {
  // ref = 0.1 makes B's body sit at its offset when its reading is 0.1: A's angle = q - 0.1.
  const std::string b = variant("<joint name=\"elbow_flex\" class=\"servo\"", "<joint name=\"elbow_flex\" class=\"servo\" ref=\"0.1\"", "offset");
  const ModelDiffResult r = diff(b, FitKind::kZeros);
  EXPECT_GT(r.raw.median_m, 5e-3);
  EXPECT_EQ(r.first_divergence, "wrist_flex");  // the first frame that elbow_flex moves
  EXPECT_NEAR(r.fit.joint_offsets_rad[2], -0.1, 1e-6);
  for (int c : {0, 1, 3, 4}) EXPECT_NEAR(r.fit.joint_offsets_rad[c], 0, 1e-9) << c;
  for (int s : r.fit.joint_signs) EXPECT_EQ(s, 1);
  EXPECT_LE(r.after_fit.worst_m, 1e-12);
  EXPECT_EQ(r.fit.rank, 5);
  EXPECT_TRUE(has(r.verdict, "same arm: joint elbow_flex's zero differs by -5.7°")) << r.verdict;
}

TEST(ModelDiff, FlippedAxisIsASignAndNamed) {
  const std::string b =
      variant("<joint name=\"wrist_flex\" class=\"servo\" axis=\"0 0 1\"", "<joint name=\"wrist_flex\" class=\"servo\" axis=\"0 0 -1\"", "flip");
  const ModelDiffResult r = diff(b, FitKind::kAll);
  EXPECT_NEAR(r.joints[3].axis_gap_deg, 180, 1e-9);
  EXPECT_TRUE(r.joints[3].diverges);
  EXPECT_EQ(r.first_divergence, "wrist_flex");
  EXPECT_EQ(r.fit.joint_signs, (std::vector<int>{1, 1, 1, -1, 1}));
  for (double o : r.fit.joint_offsets_rad) EXPECT_NEAR(o, 0, 1e-6);
  EXPECT_LE(r.after_fit.worst_m, 1e-12);
  EXPECT_EQ(r.fit.rank, 15);  // 17 parameters: pan zero ~ base yaw, roll zero ~ tool roll
  EXPECT_EQ(r.fit.unidentifiable.size(), 2u);
  EXPECT_TRUE(has(r.verdict, "joint wrist_flex turns the other way")) << r.verdict;
  EXPECT_FALSE(has(r.verdict, "tool")) << r.verdict;
}

TEST(ModelDiff, MovedToolFrameIsFittedAndNamed) {
  const std::string b = variant("name=\"gripperframe\" group=\"3\" pos=\"0.012 -0.000218 -0.098127\" quat=\"1 0 1 0\"",
                                "name=\"gripperframe\" group=\"3\" pos=\"0.022 -0.000218 -0.093127\" quat=\"0 0 1 0\"", "tool");
  const ModelDiffResult r = diff(b, FitKind::kFrames);
  EXPECT_EQ(r.first_divergence, "tool");
  EXPECT_NEAR(r.tool_gap_m, std::hypot(0.010, 0.005), 1e-12);
  EXPECT_NEAR(r.tool_rotation_gap_deg, 90, 1e-9);
  const Vec3 want{0.010, 0, 0.005};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.fit.tool_xyz_m[i], want[i], 1e-6) << i;
    EXPECT_NEAR(r.fit.tool_rotvec_rad[i], i == 1 ? kPi / 2 : 0, 1e-6) << i;
    EXPECT_NEAR(r.fit.base_xyz_m[i], 0, 1e-9) << i;
    EXPECT_NEAR(r.fit.base_rotvec_rad[i], 0, 1e-9) << i;
  }
  EXPECT_EQ(r.fit.tool_body, "gripper");
  EXPECT_LE(r.after_fit.worst_m, 1e-12);
  EXPECT_TRUE(has(r.verdict, "same arm: the tool frames differ by 11.2 mm (10.00, 0.00, 5.00 mm) and 90.0° about y"))
      << r.verdict;
}

TEST(ModelDiff, ChangedLinkLengthRemainsAndIsLocated) {
  // lower_arm sits 5 mm further along upper_arm's x: no zero, sign or frame explains that.
  const std::string b = variant("name=\"lower_arm\" pos=\"-0.11257 -0.028 0\"", "name=\"lower_arm\" pos=\"-0.11757 -0.028 0\"", "link");
  const double longer = std::hypot(0.11757, 0.028) - std::hypot(0.11257, 0.028);
  {
    // With the zeros fitted, shoulder_lift's and elbow_flex's zeros can turn the link in the
    // plane of their parallel axes: the length is what the poses fix (one null direction).
    const ModelDiffResult r = diff(b, FitKind::kAll);
    EXPECT_EQ(r.first_divergence, "elbow_flex");
    EXPECT_NEAR(r.joints[2].anchor_gap_m, 0.005, 1e-12);
    EXPECT_GT(r.after_fit.worst_m, 1e-4);
    ASSERT_TRUE(r.link.present);
    EXPECT_EQ(r.link.joint, "elbow_flex");
    EXPECT_EQ(r.link.body, "lower_arm");
    EXPECT_NEAR(r.link.length_change_m, longer, 1e-6);
    EXPECT_EQ(r.link.params - r.link.rank, 3);
    EXPECT_LE(r.link.after_worst_m, 1e-9);
    EXPECT_TRUE(has(r.verdict, "a geometric difference remains at joint elbow_flex")) << r.verdict;
    EXPECT_TRUE(has(r.verdict, "the link to it (body lower_arm's offset) is 4.858 mm longer")) << r.verdict;
  }
  {
    // With the frames alone, the shift itself is determined.
    const ModelDiffResult r = diff(b, FitKind::kFrames);
    ASSERT_TRUE(r.link.present);
    EXPECT_EQ(r.link.body, "lower_arm");
    EXPECT_NEAR(r.link.shift_m[0], -0.005, 1e-6);
    EXPECT_NEAR(r.link.shift_m[1], 0, 1e-6);
    EXPECT_NEAR(r.link.shift_m[2], 0, 1e-6);
    EXPECT_NEAR(r.link.length_change_m, longer, 1e-6);
    EXPECT_EQ(r.link.rank, r.link.params);
    EXPECT_LE(r.link.after_worst_m, 1e-9);
  }
}

TEST(ModelDiff, JointMapPairsRenamedJoints) {
  const std::string b = variant({{"<joint name=\"wrist_roll\"", "<joint name=\"roll\""}, {"joint=\"wrist_roll\"", "joint=\"roll\""}}, "renamed");
  ModelDiffConfig cfg;
  cfg.model_a = test::embedded_so101();
  cfg.model_b = b;
  cfg.poses = 100;
  cfg.fit = FitKind::kNone;
  EXPECT_THROW(run_model_diff(cfg), InputError);
  cfg.joint_map = parse_joint_map("wrist_roll:roll,shoulder_pan:shoulder_pan,shoulder_lift:shoulder_lift,"
                                  "elbow_flex:elbow_flex,wrist_flex:wrist_flex");
  const ModelDiffResult r = run_model_diff(cfg);
  EXPECT_EQ(r.joint_map.back(), (std::pair<std::string, std::string>{"wrist_roll", "roll"}));  // A's path order
  EXPECT_LE(r.raw.worst_m, 1e-15);
  EXPECT_TRUE(has(r.verdict, "same arm")) << r.verdict;
}

TEST(ModelDiff, SameSeedSameNumbers) {
  const std::string b = variant("<joint name=\"elbow_flex\" class=\"servo\"", "<joint name=\"elbow_flex\" class=\"servo\" ref=\"0.1\"", "seed");
  const ModelDiffResult x = diff(b, FitKind::kNone, 50), y = diff(b, FitKind::kNone, 50);
  EXPECT_EQ(x.raw.median_m, y.raw.median_m);
  EXPECT_EQ(x.raw.worst_q, y.raw.worst_q);
}

TEST(ModelDiff, BadInput) {
  ModelDiffConfig cfg;
  cfg.model_a = test::embedded_so101();
  cfg.model_b = test::embedded_so101();
  const auto refusal = [&] { return test::error_of([&] { run_model_diff(cfg); }); };
  cfg.frame_b = "nope";
  std::string e = refusal();
  EXPECT_TRUE(has(e, "frame 'nope' is neither a site nor a body of model B")) << e;
  EXPECT_TRUE(has(e, "sites: baseframe, gripperframe")) << e;
  cfg.frame_b = "gripperframe";
  cfg.joint_map = parse_joint_map("shoulder_pan:elbow");
  e = refusal();
  EXPECT_TRUE(has(e, "joint 'elbow', which is not on model B's path")) << e;
  EXPECT_THROW(parse_joint_map("a:b,c"), InputError);
  EXPECT_THROW(parse_joint_map("a::b"), InputError);
  EXPECT_THROW(parse_fit_kind("some"), InputError);
  // Different joint counts and no map: the gripper's own frame adds the gripper joint.
  cfg.joint_map.clear();
  cfg.frame_b = "moving_jaw_so101_v1";
  e = refusal();
  EXPECT_TRUE(has(e, "model A has 5 joints on the path to 'gripperframe' and model B has 6")) << e;
}


// Issue 27: what needs no model is checked first; an empty path is never the embedded model.
TEST(ModelDiff, RefusesEmptyPathsAndFramesAndTooFewPoses) {
  ModelDiffConfig cfg;
  cfg.model_a = test::embedded_so101();
  cfg.model_b = "";
  EXPECT_THROW(check_model_diff_config(cfg), InputError);
  EXPECT_THROW(run_model_diff(cfg), InputError);
  cfg.model_b = cfg.model_a;
  cfg.frame_b = "";
  EXPECT_THROW(check_model_diff_config(cfg), InputError);
  cfg.frame_b = "gripperframe";
  check_model_diff_config(cfg);
  cfg.poses = 1;  // 12 residuals for the 17 parameters of --fit all
  try {
    run_model_diff(cfg);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "gives 12 residuals for the 17 parameters")) << e.what();
  }
  cfg.fit = FitKind::kZeros;  // 5 parameters: 12 residuals are enough
  EXPECT_NO_THROW(run_model_diff(cfg));
  EXPECT_STREQ(joint_type_text(JointType::kSlide), "slide");
}

// A fit on too few poses picks one of many equally good values: the verdict names none of them,
// says the poses are too few and how many reach the rank the parameters have. --poses 2 --fit
// all against the makers' URDF named a 7.9 deg shoulder_pan zero that 2000 poses show is not there.
TEST(ModelDiff, ARankDeficientFitNamesNoParameterAndThePosesNeeded) {
  if (makers("so101_new_calib.urdf").empty()) ARMKIN_MISSING("reference models not present");
  ModelDiffConfig cfg;
  cfg.model_a = test::embedded_so101();
  cfg.model_b = makers("so101_new_calib.urdf");
  cfg.frame_b = "gripper_frame_link";
  cfg.fit = FitKind::kAll;
  cfg.poses = 2;
  const ModelDiffResult r = run_model_diff(cfg);
  EXPECT_EQ(r.fit.params, 17);
  EXPECT_EQ(r.fit.identifiable, 15);  // a base turn about shoulder_pan, a tool turn about wrist_roll
  EXPECT_LT(r.fit.rank, 15);
  ASSERT_TRUE(r.fit.rank_deficient());
  EXPECT_GT(r.fit.poses_needed, 2);
  EXPECT_TRUE(has(r.verdict, "too few poses for the fit: its rank is " + std::to_string(r.fit.rank) +
                                 " on 2 poses, below the 15 its parameters have")) << r.verdict;
  EXPECT_TRUE(has(r.verdict, marks_of("{poses} ") + std::to_string(r.fit.poses_needed) + " or more reaches rank 15")) << r.verdict;
  for (const char* finding : {"zero differs", "turns the other way", "frames differ", "bases differ", "same arm", "geometric"})
    EXPECT_FALSE(has(r.verdict, finding)) << r.verdict;
  EXPECT_FALSE(r.link.present);
  // poses_needed is the least count that reaches the rank: the count below it falls short (or is
  // refused for too few residuals), and the count itself is full rank.
  cfg.poses = r.fit.poses_needed;
  const ModelDiffResult enough = run_model_diff(cfg);
  EXPECT_EQ(enough.fit.rank, 15);
  EXPECT_FALSE(enough.fit.rank_deficient());
  EXPECT_EQ(enough.fit.poses_needed, 0);
  EXPECT_FALSE(has(enough.verdict, "too few poses")) << enough.verdict;
  if (r.fit.poses_needed - 1 > 2) {
    cfg.poses = r.fit.poses_needed - 1;
    EXPECT_TRUE(run_model_diff(cfg).fit.rank_deficient());
  }
  // 2000 poses: the same arm, no shoulder_pan zero.
  cfg.poses = 2000;
  const ModelDiffResult many = run_model_diff(cfg);
  EXPECT_EQ(many.fit.rank, 15);
  EXPECT_TRUE(has(many.verdict, "same arm")) << many.verdict;
  EXPECT_FALSE(has(many.verdict, "shoulder_pan's zero")) << many.verdict;
  // Three poses with --fit frames (12 parameters) and one with --fit zeros: the same rule.
  cfg.poses = 1;
  cfg.fit = FitKind::kFrames;
  const ModelDiffResult one = run_model_diff(cfg);
  if (one.fit.rank_deficient()) {
    EXPECT_TRUE(has(one.verdict, "too few poses for the fit")) << one.verdict;
    EXPECT_GT(one.fit.poses_needed, 1);
  } else {
    EXPECT_EQ(one.fit.rank, one.fit.identifiable);
  }
}

// A slide's fitted zero is a length, named as one however small: a 5 um zero was "same arm: the
// models agree to 6.5e-19 m (rounding)".
TEST(ModelDiff, ASlidesZeroIsALengthNeverRounding) {
  auto slide_arm = [](const std::string& ref, const std::string& stem) {
    return test::write_temp_xml("<mujoco><compiler angle='radian'/><worldbody><body name='l1' pos='0 0 0.1'>"
                                "<joint name='j1' type='hinge' axis='0 0 1' limited='true' range='-1 1'/>"
                                "<geom size='0.02' mass='0.1'/><body name='l2' pos='0 0 0.1'><joint name='j2' type='slide' "
                                "axis='1 0 0' limited='true' range='-0.05 0.05' ref='" + ref + "'/><geom size='0.02' "
                                "mass='0.1'/><site name='tip' pos='0.1 0 0.05'/></body></body></worldbody></mujoco>",
                                stem);
  };
  ModelDiffConfig cfg;
  cfg.model_a = slide_arm("0", "slide_a");
  cfg.frame_a = cfg.frame_b = "tip";
  cfg.poses = 200;
  cfg.fit = FitKind::kZeros;
  for (const auto& [ref, text] : std::vector<std::pair<std::string, std::string>>{
           {"0.003", "-3.0 mm"}, {"0.00002", "-20.0 µm"}, {"0.000005", "-5.0 µm"}, {"0.0000002", "-0.2 µm"}}) {
    SCOPED_TRACE(ref);
    cfg.model_b = slide_arm(ref, "slide_b");
    const ModelDiffResult r = run_model_diff(cfg);
    EXPECT_TRUE(r.joints[1].slide);
    EXPECT_NEAR(r.fit.joint_offsets_rad[1], -std::stod(ref), 1e-12) << "a length in m";
    EXPECT_TRUE(has(r.verdict, "same arm: joint j2's zero differs by " + text)) << r.verdict;
    EXPECT_FALSE(has(r.verdict, "the models agree")) << r.verdict;
  }
  // The same file: nothing to name.
  cfg.model_b = cfg.model_a;
  EXPECT_TRUE(has(run_model_diff(cfg).verdict, "same arm: the models agree exactly"));
}

// A joint without a name is named "#<id> (unnamed)" in the tables and messages, not "".
TEST(ModelDiff, UnnamedJointsAreNamedAsUnnamed) {
  auto arm = [](const std::string& j1, const std::string& j2, const std::string& stem) {
    return test::write_temp_xml("<mujoco><compiler angle='radian'/><worldbody><body name='l1' pos='0 0 0.1'>"
                                "<joint " + j1 + " type='hinge' axis='0 0 1' limited='true' range='-1 1'/>"
                                "<geom size='0.02' mass='0.1'/><body name='l2' pos='0 0 0.1'><joint " + j2 +
                                " type='hinge' axis='0 1 0' limited='true' range='-1 1'/><geom size='0.02' mass='0.1'/>"
                                "<site name='tip' pos='0.1 0 0.05'/></body></body></worldbody></mujoco>",
                                stem);
  };
  ModelDiffConfig cfg;
  cfg.model_a = arm("", "", "unnamed_a");
  cfg.model_b = arm("", "", "unnamed_b");
  cfg.frame_a = cfg.frame_b = "tip";
  cfg.poses = 50;
  cfg.fit = FitKind::kZeros;
  const ModelDiffResult r = run_model_diff(cfg);
  ASSERT_EQ(r.joints.size(), 2u);
  EXPECT_EQ(r.joints[0].a, "#0 (unnamed)");
  EXPECT_EQ(r.joints[1].b, "#1 (unnamed)");
  EXPECT_EQ(r.joint_map[1].first, "#1 (unnamed)");
  EXPECT_TRUE(has(r.verdict, "same arm")) << r.verdict;
  EXPECT_EQ(joint_label("elbow", 3), "elbow");
  // Against named joints: the message names the unnamed joint as such.
  cfg.model_b = arm("name='j1'", "name='j2'", "named_b");
  try {
    run_model_diff(cfg);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "joint #0 (unnamed) of model A is not on model B's path to 'tip' (j1, j2)")) << e.what();
    EXPECT_FALSE(has(e.what(), "''")) << e.what();
  }
  // One unnamed joint in B, paired by --joint-map with its label.
  cfg.model_b = arm("name='j1'", "", "half_b");
  cfg.joint_map = parse_joint_map("#0 (unnamed):j1,#1 (unnamed):#1 (unnamed)");
  const ModelDiffResult mapped = run_model_diff(cfg);
  EXPECT_EQ(mapped.joints[0].b, "j1");
  EXPECT_EQ(mapped.joints[1].b, "#1 (unnamed)");
  EXPECT_LE(mapped.raw.worst_m, 1e-15);
}

// render: the run draws model A at the worst raw pose and writes the PNG through the one writer;
// the JSON says where, and a run without render keeps its JSON (no key).
TEST(ModelDiff, RenderWritesThePictureOfTheWorstPose) {
  if (!mj::renderer_available()) ARMKIN_MISSING(mj::renderer_missing());
  const std::filesystem::path dir = test::test_temp_dir() / "model-diff-render";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ModelDiffConfig cfg;
  cfg.model_a = test::embedded_so101();
  cfg.model_b = variant("<joint name=\"elbow_flex\" class=\"servo\"",
                        "<joint name=\"elbow_flex\" class=\"servo\" ref=\"0.1\"", "render-b");
  cfg.poses = 20;
  cfg.fit = FitKind::kNone;
  EXPECT_FALSE(to_json(run_model_diff(cfg)).contains("render"));
  cfg.render = (dir / "diff.png").string();
  const ModelDiffResult r = run_model_diff(cfg);
  EXPECT_EQ(r.render, *cfg.render);
  EXPECT_EQ(to_json(r)["render"], *cfg.render);
  const std::string bytes = test::slurp(*cfg.render);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const mj::Image img = mj::decode_png(bytes);
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 600);
  std::filesystem::remove_all(dir);
}

// A target the one writer refuses is refused before any work (here before a tool frame that is
// in neither model), naming render (a ParamError, which each face spells): either model, a FIFO,
// a folder, a missing folder, /dev/null. Nothing is written.
TEST(ModelDiff, RenderRefusesBadTargetsBeforeAnyWork) {
  const test::RefusedTargets bad = test::refused_targets("model-diff-render-refused", ".png");
  const std::string a = (bad.dir / "a.xml").string(), b = (bad.dir / "b.xml").string();
  std::ofstream(a) << so101_text();
  std::ofstream(b) << so101_text();
  auto refused = [&](const std::string& target, const std::string& words) {
    SCOPED_TRACE(target);
    ModelDiffConfig cfg;
    cfg.model_a = a;
    cfg.model_b = b;
    cfg.frame_b = "no_such_frame";
    cfg.render = target;
    try {
      run_model_diff(cfg);
      ADD_FAILURE() << "no error";
    } catch (const ParamError& e) {
      EXPECT_EQ(std::string(e.what()), "render '" + target + "'" + words);
    }
  };
  refused(a, " is the same file as model A '" + a + "', which armkin reads; give another file name");
  refused(b, " is the same file as model B '" + b + "', which armkin reads; give another file name");
  for (const auto& [target, words] : bad.targets) refused(target, words);
  EXPECT_FALSE(std::filesystem::exists(bad.dir / "no"));
  std::filesystem::remove_all(bad.dir);
}


}  // namespace
}  // namespace armkin::experiments
