// The dynamics-diff subcommand as a user runs it: output, JSON and bad input.
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::test {
namespace {

TEST(DynamicsDiffCommand, JsonCarriesTheDocumentedKeys) {
  const auto j = json_of("dynamics-diff --poses 200 --json --per-body");
  expect_keys(j, {"command", "model", "end_frame", "joints", "poses", "seed", "worst_gravity_nm",
                          "worst_gravity_pose", "worst_gravity_relative", "worst_gravity_relative_pose", "worst_rne_nm",
                          "worst_rne_pose", "worst_rne_relative", "worst_rne_relative_pose", "mujoco_version", "notes",
                          "per_body", "first_divergence"});
  EXPECT_EQ(j["command"], "dynamics-diff");
  EXPECT_EQ(j["poses"], 200);
  EXPECT_LE(j["worst_gravity_relative"].get<double>(), 1e-12);
  EXPECT_LE(j["worst_rne_relative"].get<double>(), 1e-11);
  EXPECT_EQ(j["per_body"].size(), 5u);
  EXPECT_TRUE(j["first_divergence"].is_null());
  EXPECT_FALSE(run_armkin("dynamics-diff --poses 5 --json").json().contains("per_body"));
}

TEST(DynamicsDiffCommand, TablePerBodyAndDeterminism) {
  const RunResult a = run_armkin("dynamics-diff --poses 100 --seed 5 --per-body");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("gravity (mj_rne, qvel = qacc = 0)"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("shoulder_lift"), std::string::npos);
  EXPECT_NE(a.out.find("first divergence (from the end frame back): none"), std::string::npos);
  EXPECT_EQ(a.out, run_armkin("dynamics-diff --poses 100 --seed 5 --per-body").out);
}

TEST(DynamicsDiffCommand, BadInput) {
  expect_bad_input("dynamics-diff --poses 0", "--poses must be from 1 to 1000000, got 0");
  expect_bad_input("dynamics-diff --poses x", "--poses must be a whole number");
  expect_bad_input("dynamics-diff --seed -3", "--seed must be a whole number");
  expect_bad_input("dynamics-diff --site nope", "unknown site 'nope'");
  expect_bad_input("dynamics-diff --joints elbow_flex,nope", "joint 'nope'");
  expect_bad_input("dynamics-diff --model /nonexistent.xml", "not found");
}

}  // namespace
}  // namespace armkin::test
