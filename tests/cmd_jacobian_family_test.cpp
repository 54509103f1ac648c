// The jacobian-diff, eps-sweep and rank subcommands as a user runs them: JSON keys, tables and
// bad input.
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::test {
namespace {

TEST(JacobianDiffCommand, JsonCarriesTheDocumentedKeys) {
  const auto j = json_of("jacobian-diff --poses 200 --json");
  expect_keys(j, {"command", "poses", "seed", "worst_position_jacobian", "worst_rotation_jacobian",
                          "worst_complex_step", "end_frame", "joints"});
  EXPECT_EQ(j["command"], "jacobian-diff");
  EXPECT_EQ(j["poses"], 200);
  EXPECT_LE(j["worst_position_jacobian"].get<double>(), 1e-14);
  EXPECT_LE(j["worst_rotation_jacobian"].get<double>(), 1e-14);
  EXPECT_LE(j["worst_complex_step"].get<double>(), 1e-14);
}

TEST(JacobianDiffCommand, TableAndChainOptions) {
  const RunResult r = run_armkin("jacobian-diff --poses 50 --model " + arm6() + " --site tool");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("end frame  tool"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("analytic, position rows"), std::string::npos);
  EXPECT_NE(r.out.find("complex step"), std::string::npos);
  const RunResult b = run_armkin("jacobian-diff --poses 50 --body lower_arm --joints shoulder_lift,elbow_flex --json");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(b.json()["end_frame"], "lower_arm");
  EXPECT_EQ(b.json()["joints"].size(), 2u);
}

TEST(EpsSweepCommand, JsonRowsAndValley) {
  const auto j = json_of("eps-sweep --poses 100 --json");
  EXPECT_EQ(j["command"], "eps-sweep");
  EXPECT_EQ(j["poses"], 100);
  ASSERT_EQ(j["rows"].size(), 6u);
  for (const auto& row : j["rows"])
    for (const char* key : {"eps", "forward", "central", "complex_step"}) EXPECT_TRUE(row.contains(key)) << key;
  EXPECT_EQ(j["rows"][0]["eps"].get<double>(), 1e-2);
  EXPECT_EQ(j["rows"][5]["eps"].get<double>(), 1e-12);
  for (const char* column : {"forward", "central"}) {
    EXPECT_TRUE(j["valley"][column].contains("eps")) << column;
    EXPECT_TRUE(j["valley"][column].contains("worst")) << column;
  }
  EXPECT_EQ(j["valley"]["forward"]["eps"].get<double>(), 1e-8);
  EXPECT_LE(j["valley"]["forward"]["worst"].get<double>(), 1e-7);
  EXPECT_LT(j["valley"]["central"]["worst"].get<double>(), j["valley"]["forward"]["worst"].get<double>());
}

TEST(EpsSweepCommand, TableMarksTheValleysAndShowsTheLesson) {
  const RunResult r = run_armkin("eps-sweep --poses 50");
  ASSERT_EQ(r.code, 0) << r.err;
  int stars = 0;
  for (char c : r.out) stars += c == '*';
  EXPECT_EQ(stars, 3) << r.out;  // one in the legend, one per valley
  EXPECT_NE(r.out.find("sqrt(machine eps) = 1.49e-08"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cbrt(machine eps) = 6.06e-06"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lesson forward"), std::string::npos);
  EXPECT_NE(r.out.find("1.8e-08"), std::string::npos);  // the lesson's valley bottom
}

TEST(EpsSweepCommand, FineGridAndOwnList) {
  const RunResult fine = run_armkin("eps-sweep --fine --poses 20 --json");
  ASSERT_EQ(fine.code, 0) << fine.err;
  EXPECT_EQ(fine.json()["rows"].size(), 53u);
  const RunResult own = run_armkin("eps-sweep --eps 1e-3,1e-7,3e-9 --poses 20 --seed 3 --json");
  ASSERT_EQ(own.code, 0) << own.err;
  EXPECT_EQ(own.json()["rows"].size(), 3u);
  EXPECT_EQ(own.json()["rows"][2]["eps"].get<double>(), 3e-9);
  EXPECT_EQ(own.json()["seed"], 3);
  EXPECT_EQ(own.out, run_armkin("eps-sweep --eps 1e-3,1e-7,3e-9 --poses 20 --seed 3 --json").out);
}

TEST(EpsSweepCommand, BadInput) {
  expect_bad_input("eps-sweep --eps 0", "--eps: every step must be from 1e-300 to 1 (rad or m), got 0");
  expect_bad_input("eps-sweep --eps 1e-3,-1e-3", "--eps: every step must be from 1e-300 to 1 (rad or m), got -0.001");
  expect_bad_input("eps-sweep --eps=-1e-3", "every step must be from 1e-300 to 1");
  expect_bad_input("eps-sweep --eps nan", "--eps: 'nan' is not a finite number");
  expect_bad_input("eps-sweep --eps inf", "--eps: 'inf' is not a finite number");
  expect_bad_input("eps-sweep --eps 1e400", "not a finite number");
  expect_bad_input("eps-sweep --eps ''", "--eps needs at least one number, got an empty list");
  expect_bad_input("eps-sweep --eps abc", "--eps: 'abc' is not a number");
  expect_bad_input("eps-sweep --eps 1e-2,,1e-4", "is not a number");
  expect_bad_input("eps-sweep --fine --eps 1e-3", "--fine");
  expect_bad_input("eps-sweep --poses 0", "--poses must be from 1 to ");
  expect_bad_input("eps-sweep --site nope", "unknown site 'nope'");
}

TEST(RankCommand, So101JsonAndTable) {
  const auto j = json_of("rank --poses 300 --json");
  EXPECT_EQ(j["command"], "rank");
  EXPECT_EQ(j["poses"], 300);
  EXPECT_EQ(j["rank_full"], 5);
  EXPECT_EQ(j["rank_position"], 3);
  EXPECT_TRUE(j["min_singular"].contains("median"));
  EXPECT_TRUE(j["min_singular"].contains("min"));
  EXPECT_GT(j["min_singular"]["min"].get<double>(), 0.0);
  ASSERT_FALSE(j["nearest_full"].empty());
  EXPECT_TRUE(j["nearest_full"][0]["q"].contains("elbow_flex"));

  const RunResult t = run_armkin("rank --poses 100");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("full 6 x 5      rank 5"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("position 3 x 5  rank 3"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("wrist_roll"), std::string::npos);
}

TEST(RankCommand, SixJointArm) {
  const RunResult r = run_armkin("rank --poses 200 --json --model " + arm6() + " --site tool");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["rank_full"], 6);
  EXPECT_EQ(r.json()["rank_position"], 3);
}

TEST(RankCommand, BadInput) {
  expect_bad_input("rank --poses 0", "--poses must be from 1 to ");
  expect_bad_input("rank --poses x", "--poses");
  expect_bad_input("rank --site nope", "unknown site 'nope'");
  expect_bad_input("jacobian-diff --poses 0", "--poses must be from 1 to ");
  expect_bad_input("jacobian-diff --joints nope", "joint 'nope' is unknown");
  expect_bad_input("jacobian-diff --seed x", "--seed");
}

}  // namespace
}  // namespace armkin::test
