// armkin ik as a user runs it: exit codes, JSON keys, and one-line errors for bad input.
#include <gtest/gtest.h>

#include "cli_helpers.hpp"

namespace armkin::test {
namespace {

TEST(CmdIk, SingleTargetJson) {
  const auto j = json_of("ik --target 0.25,0.0,0.02 --json");
  EXPECT_EQ(j["command"], "ik");
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["q"].size(), 5u);
  EXPECT_LE(j["residual_m"].get<double>(), 1e-9);
  EXPECT_TRUE(j.contains("iterations"));
  EXPECT_TRUE(j.contains("restarts"));
}

TEST(CmdIk, SingleTargetTableAndExitCodes) {
  // The pose of q = (0.2, 0.3, 0.4, 0.5, 0.1), rounded to a micrometre: feasible.
  RunResult r = run_armkin("ik --target 0.2994,-0.052595,-0.011119 --direction x:0.355135,-0.071989,-0.932039 --from 0,0,0,0,0");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("shoulder_pan"), std::string::npos);
  // The gripper's z axis straight down at this point: infeasible, said so, exit 1.
  r = run_armkin("ik --target 0.25,0.0,0.02 --direction z:0,0,-1");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("unreachable"), std::string::npos);
  EXPECT_NE(r.out.find("closest"), std::string::npos);
  r = run_armkin("ik --target 2,0,0.3");  // out of reach
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("unreachable"), std::string::npos);
  r = run_armkin("ik --target 0.2,0.05,-0.01 --usable --json");  // below the floor
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_EQ(r.json()["below_floor"], true);
  EXPECT_EQ(r.json()["usable"], false);
}

TEST(CmdIk, BatchJson) {
  RunResult r = run_armkin("ik --targets 50 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = r.json();
  expect_keys(j, {"command", "method", "targets", "solved", "median_iterations", "median_residual_m", "below_floor"});
  EXPECT_FALSE(j.contains("usable"));
  EXPECT_EQ(j["targets"], 50);
  EXPECT_EQ(j["solved"], 50);
  EXPECT_EQ(j["iterations"].size(), 50u);
  r = run_armkin("ik --targets 30 --method dls --usable --json --seed 4");
  ASSERT_EQ(r.code, 0) << r.err;
  j = r.json();
  EXPECT_EQ(j["method"], "dls");
  EXPECT_TRUE(j.contains("usable"));
  EXPECT_LE(j["usable"].get<int>(), 30 - j["below_floor"].get<int>());
}

TEST(CmdIk, BatchTable) {
  const RunResult r = run_armkin("ik --targets 20");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("targets solved"), std::string::npos);
  EXPECT_NE(r.out.find("below the floor"), std::string::npos);
}

TEST(CmdIk, BadInput) {
  expect_bad_input("ik --target nan,0,0.1", "--target");
  expect_bad_input("ik --target inf,0,0.1", "--target");
  expect_bad_input("ik --target 0.2,0", "--target");
  expect_bad_input("ik --target 0.2,0,0.1 --from 0,0,0", "--from");
  expect_bad_input("ik --target 0.2,0,0.1 --from 0,5,0,0,0", "outside its limits");
  expect_bad_input("ik --target 0.2,0,0.1 --direction w:0,0,1", "axes: x, y, z");
  expect_bad_input("ik --target 0.2,0,0.1 --direction z:0,0,0", "zero");
  expect_bad_input("ik --method newton", "default, dls");
  expect_bad_input("ik --targets 0", "--targets");
  // The spec's check (Python's words are the same, by name): what another would silently override.
  expect_bad_input("ik --target 0.2,0,0.1 --targets 5", "give --target or --targets, not both");
  expect_bad_input("ik --target 0.2,0,0.1 --compare-kdl", "give --target or --compare-kdl, not both");
  expect_bad_input("ik --target 0.2,0,0.1 --timing", "give --target or --timing, not both");
  expect_bad_input("ik --compare-kdl --method dls", "give --compare-kdl or --method, not both");
  expect_bad_input("ik --compare-kdl --usable", "give --compare-kdl or --usable, not both");
}

#ifdef ARMKIN_HAVE_KDL
TEST(CmdIk, CompareKdl) {
  const auto j = json_of("ik --compare-kdl --targets 20 --json");
  EXPECT_EQ(j["rows"].size(), 6u);
  EXPECT_EQ(j["rows"][3]["solver"], "KDL LMA (position weights)");
}
#endif

}  // namespace
}  // namespace armkin::test
