// The break subcommand as a user runs it: JSON and bad input.
#include "cli_helpers.hpp"

namespace armkin::test {
namespace {

TEST(BreakCommand, AllPairsJson) {
  const auto j = json_of("break --all-pairs --poses 300 --json");
  EXPECT_EQ(j["command"], "break");
  EXPECT_EQ(j["swap"], nlohmann::json({1, 2}));
  EXPECT_EQ(j["pairs"].size(), 15u);
  EXPECT_GT(j["median_m"].get<double>(), 0.01);
}

TEST(BreakCommand, BadInput) {
  expect_bad_input("break --swap 0,9", "--swap: the link offsets to swap must be two different ones from 0 to 5");
  expect_bad_input("break --swap 1", "--swap needs 2 numbers");
  expect_bad_input("break --swap 1,x", "'x' is not a number");
  expect_bad_input("break --swap 1.5,2", "whole offset indices");
  expect_bad_input("break --swap -1,2", "--swap");
  expect_bad_input("break --poses 0", "--poses must be from 1 to ");
}

}  // namespace
}  // namespace armkin::test
