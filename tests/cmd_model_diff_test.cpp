// The model-diff subcommand as a user runs it: the JSON keys, the table, determinism, bad input.
#include <string>

#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::test {
namespace {

std::string so101_variant_with_offset() {
  std::string xml = slurp(std::string(ARMKIN_SOURCE_DIR) + "/models/so101/so101.xml");
  const std::string from = "<joint name=\"shoulder_lift\" class=\"servo\"";
  xml.replace(xml.find(from), from.size(), from + " ref=\"-0.2\"");
  return write_temp_xml(xml, "offset");
}

TEST(ModelDiffCommand, JsonCarriesTheDocumentedKeys) {
  const std::string b = so101_variant_with_offset();
  const auto j = json_of("model-diff " + embedded_so101() + " " + b + " --poses 300 --fit zeros --json");
  expect_keys(j, {"command", "model_a", "model_b", "frame_a", "frame_b", "joint_map", "poses", "seed", "raw",
                          "joints", "first_divergence", "fit", "after_fit", "verdict"});
  for (const char* key : {"median_m", "worst_m", "worst_rotation_deg"}) EXPECT_TRUE(j["raw"].contains(key)) << key;
  for (const char* key : {"a", "b", "anchor_gap_m", "axis_gap_deg", "range_a", "range_b"})
    EXPECT_TRUE(j["joints"][0].contains(key)) << key;
  for (const char* key : {"kind", "joint_offsets_rad", "joint_signs", "base", "tool", "rank", "unidentifiable"})
    EXPECT_TRUE(j["fit"].contains(key)) << key;
  for (const char* key : {"xyz_m", "rotvec_rad"}) {
    EXPECT_TRUE(j["fit"]["base"].contains(key)) << key;
    EXPECT_TRUE(j["fit"]["tool"].contains(key)) << key;
  }
  for (const char* key : {"median_m", "worst_m"}) EXPECT_TRUE(j["after_fit"].contains(key)) << key;
  EXPECT_EQ(j["command"], "model-diff");
  EXPECT_EQ(j["poses"], 300);
  EXPECT_EQ(j["fit"]["kind"], "zeros");
  EXPECT_EQ(j["first_divergence"], "elbow_flex");
  EXPECT_NEAR(j["fit"]["joint_offsets_rad"][1].get<double>(), 0.2, 1e-6);
  EXPECT_LE(j["after_fit"]["worst_m"].get<double>(), 1e-12);
  EXPECT_NE(j["verdict"].get<std::string>().find("joint shoulder_lift's zero differs by 11.5°"), std::string::npos)
      << j["verdict"];
}

TEST(ModelDiffCommand, TableAndDeterminism) {
  const std::string b = so101_variant_with_offset();
  const std::string args = "model-diff " + embedded_so101() + " " + b + " --poses 100 --seed 3 --fit none";
  const RunResult a = run_armkin(args);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("first divergence: joint elbow_flex"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("verdict: the models differ by"), std::string::npos) << a.out;
  EXPECT_EQ(a.out, run_armkin(args).out);
  EXPECT_EQ(run_armkin(args + " --json").out, run_armkin(args + " --json").out);
}

TEST(ModelDiffCommand, BadInput) {
  const std::string so101 = embedded_so101();
  expect_bad_input("model-diff " + so101 + " /no/such/model.xml", "model file '/no/such/model.xml' not found");
  const std::string text = write_temp_xml("this is neither MJCF nor URDF", "garbage");
  expect_bad_input("model-diff " + so101 + " " + text, "is neither MJCF nor URDF");
  expect_bad_input("model-diff " + so101 + " " + so101 + " --joint-map shoulder_pan:elbow",
                   "joint 'elbow', which is not on model B's path to 'gripperframe'; joints: shoulder_pan");
  expect_bad_input("model-diff " + so101 + " " + so101 + " --joint-map shoulder_pan", "is not of the form joint_a:joint_b");
  expect_bad_input("model-diff " + so101 + " " + so101 + " --frame-b moving_jaw_so101_v1",
                   "model A has 5 joints on the path to 'gripperframe' and model B has 6");
  expect_bad_input("model-diff " + so101 + " " + so101 + " --frame-a tip",
                   "frame 'tip' is neither a site nor a body of model A");
  expect_bad_input("model-diff " + so101 + " " + so101 + " --fit some", "unknown --fit 'some'; choices: none, zeros, frames, all");
  expect_bad_input("model-diff " + so101 + " " + so101 + " --poses 0", "--poses must be from 1 to 1000000, got 0");
  expect_bad_input("model-diff " + so101, "B is required");
}

}  // namespace
}  // namespace armkin::test
