// armkin workspace as a user runs it: JSON, SVG files, the same bytes for the same seed, and one
// line and exit 2 for each kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"
#include "xml_check.hpp"
#include "temp_dir.hpp"

namespace armkin::test {
namespace {

TEST(CmdWorkspace, JsonSvgAndDeterminism) {
  const auto dir = armkin::test::test_temp_dir() / "ws";
  std::filesystem::create_directories(dir);
  const std::string args = "workspace --samples 2e4 --voxel 0.02 --usable --direction z:0,0,-1 --cone 10 --json --out " + dir.string();
  const RunResult r = run_armkin(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
  const auto j = r.json();
  EXPECT_EQ(j["command"], "workspace");
  EXPECT_EQ(j["samples"], 20000);
  EXPECT_GT(j["reachable"]["all_l"].get<double>(), j["usable"]["all_l"].get<double>());
  EXPECT_GT(j["dexterous"]["all_l"].get<double>(), 0);
  EXPECT_TRUE(j["usable_fraction"].is_number());
  EXPECT_TRUE(j["reachable"].contains("converged_2pct"));
  EXPECT_FALSE(j["envelope"].empty());
  EXPECT_EQ(j["ik_targets"]["count"], 200);
  for (const char* name : {"workspace_top.svg", "workspace_side.svg"}) {
    std::string why;
    EXPECT_TRUE(xmllint_ok((dir / name).string(), &why)) << why;
    const std::string svg = slurp(dir / name);
    EXPECT_NE(svg.find("below floor"), std::string::npos);
    EXPECT_NE(svg.find("base"), std::string::npos);
  }
  EXPECT_NE(slurp(dir / "workspace_side.svg").find("floor z"), std::string::npos);
  EXPECT_EQ(run_armkin(args).out, r.out);  // the same seed, the same bytes
  const RunResult table = run_armkin("workspace --samples 1000 --voxel 0.02");
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("not converged to 2 %"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("reach envelope"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// A volume of a handful of voxels that stops changing is not called converged: the note says
// how many voxels it has and how many the rule needs.
TEST(CmdWorkspace, FewVoxelsGetANoteInsteadOfConverged) {
  const std::string tiny = write_temp_xml("<mujoco><worldbody><body name='b' pos='0 0 0.2'><joint name='s' type='slide' "
                                          "axis='1 0 0' range='0 0.1' limited='true'/><geom type='sphere' size='0.01'/>"
                                          "<site name='tip'/></body></worldbody></mujoco>", "tiny");
  const RunResult r = run_armkin("workspace --model " + tiny + " --site tip --samples 20000 --voxel 0.01");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("NOTE: the reachable volume is 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("voxels, too few to say it has converged (it needs 1000"), std::string::npos) << r.out;
  const RunResult j = run_armkin("workspace --model " + tiny + " --site tip --samples 20000 --voxel 0.01 --json");
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_EQ(j.json()["reachable"]["change"], 0.0);
  EXPECT_EQ(j.json()["reachable"]["converged_2pct"], false);
}

TEST(CmdWorkspace, BadInput) {
  expect_bad_input("workspace --voxel 0", "--voxel");
  expect_bad_input("workspace --voxel -0.01", "--voxel");
  expect_bad_input("workspace --voxel nan", "--voxel");
  expect_bad_input("workspace --voxel 1e-5 --samples 10", "GB");
  expect_bad_input("workspace --samples 0", "from 1 to 10000000000");
  expect_bad_input("workspace --samples 2e10", "from 1 to 10000000000");
  expect_bad_input("workspace --samples abc", "--samples");
  expect_bad_input("workspace --samples inf", "--samples");
  expect_bad_input("workspace --samples 10 --direction z:0,0,-1 --cone 0", "(0, 180]");
  expect_bad_input("workspace --samples 10 --direction z:0,0,-1 --cone 181", "(0, 180]");
  expect_bad_input("workspace --samples 10 --direction z:0,0,-1 --cone nan", "(0, 180]");
  expect_bad_input("workspace --samples 10 --direction z:0,nan,-1", "--direction");
  expect_bad_input("workspace --samples 10 --direction w:0,0,-1", "axes: x, y, z");
  expect_bad_input("workspace --samples 10 --cone 20", "--direction");
}

}  // namespace
}  // namespace armkin::test
