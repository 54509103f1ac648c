// Every count flag's maximum, in one table.
#include "armkin/experiments/limits.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "armkin/error.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "cli_helpers.hpp"

namespace armkin::experiments {
namespace {

TEST(Limits, CheckCount) {
  EXPECT_NO_THROW(check_count("--poses", 1, kMaxPoses));
  EXPECT_NO_THROW(check_count("--poses", kMaxPoses, kMaxPoses));
  try {
    check_count("--poses", kMaxPoses + 1LL, kMaxPoses);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--poses must be from 1 to 1000000, got 1000001");
  }
  EXPECT_THROW(check_count("--targets", 0, kMaxIkTargets), InputError);
  EXPECT_THROW(check_count("--targets", -5, kMaxIkTargets), InputError);
}

// Each command enforces its row of the table: one above the bound is refused in one line that
// names the bound, before any work (a run at the bound itself would take minutes).
TEST(Limits, EveryCommandRefusesOneAboveItsBound) {
  const auto above = [](long long max) { return std::to_string(max + 1); };
  const auto names = [](long long max) { return "from 1 to " + std::to_string(max) + ", got " + std::to_string(max + 1); };
  std::string many_eps, many_kp;
  for (int i = 0; i <= kMaxEpsSteps; ++i) many_eps += (i ? "," : "") + std::string("1e-6");
  for (int i = 0; i <= kMaxKpList; ++i) many_kp += (i ? "," : "") + std::string("5");
  const struct {
    std::string args;
    long long max;
  } cases[] = {
      {"fk-diff --poses " + above(kMaxPoses), kMaxPoses},
      {"break --poses " + above(kMaxPoses), kMaxPoses},
      {"jacobian-diff --poses " + above(kMaxPoses), kMaxPoses},
      {"rank --poses " + above(kMaxPoses), kMaxPoses},
      {"eps-sweep --poses " + above(kMaxSweepPoses), kMaxSweepPoses},
      {"eps-sweep --eps " + many_eps, kMaxEpsSteps},
      {"ik --targets " + above(kMaxIkTargets), kMaxIkTargets},
      {"settle --targets " + above(kMaxSettleTargets), kMaxSettleTargets},
      {"kp-sweep --targets " + above(kMaxSettleTargets), kMaxSettleTargets},
      {"ladder --targets " + above(kMaxSettleTargets), kMaxSettleTargets},
      {"kp-sweep --kp-list " + many_kp, kMaxKpList},
      {"bench --poses " + above(kMaxBenchCount), kMaxBenchCount},
      {"workspace --samples " + above(kMaxWorkspaceSamples), kMaxWorkspaceSamples},
      {"workspace --threads " + above(kMaxThreads), kMaxThreads},
  };
  for (const auto& c : cases) test::expect_bad_input(c.args, names(c.max));
}

// --fine's own grid (1e-1 to 1e-14, four a decade) is within the --eps bound: eps-sweep checks
// its steps against it, whichever chose them.
TEST(Limits, TheFineGridFitsTheStepBound) {
  const std::vector<double> fine = fine_eps_grid();
  EXPECT_EQ(fine.size(), 53u);
  EXPECT_LE(static_cast<int>(fine.size()), kMaxEpsSteps);
  EXPECT_NO_THROW(check_count("--eps (the number of steps)", static_cast<long long>(fine.size()), kMaxEpsSteps));
}

}  // namespace
}  // namespace armkin::experiments
