// Every count flag's maximum, in one table.
#include "armkin/experiments/limits.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <new>

#include <string>
#include <vector>

#include "armkin/error.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "cli_helpers.hpp"
#include "error_of.hpp"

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

// The rules both faces call: the words name the parameter marked, which each face spells.
using test::error_of;

TEST(Limits, SharedRulesOfThreadsTargetsJointLimitsAndDirections) {
  EXPECT_NO_THROW(check_threads(1));
  EXPECT_NO_THROW(check_threads(kMaxThreads));
  EXPECT_EQ(error_of([] { check_threads(65); }), "threads must be from 1 to 64, got 65");
  EXPECT_EQ(error_of([] { check_threads(0); }), "threads must be from 1 to 64, got 0");
  EXPECT_EQ(error_of([] { refuse_threads("1000000000000000000000000000000"); }),
            "threads must be from 1 to 64, got 1000000000000000000000000000000");
  EXPECT_EQ(default_threads(kParallelFrom - 1), 1);
  EXPECT_GE(default_threads(kParallelFrom), 1);
  EXPECT_LE(default_threads(kParallelFrom), kMaxThreads);

  const double near[6] = {0.2, 0, 0.1, -1e6, 1e6, 0};
  EXPECT_NO_THROW(check_target_range(near, 6));
  const double far[6] = {0.2, 0, 0.1, 0, 1e7, 0};
  EXPECT_EQ(error_of([&] { check_target_range(far + 3, 3); }),
            "target is too far: each coordinate must be within 1e6 m of the origin, got 1e+07");
  EXPECT_EQ(error_of([&] { check_target_range(far, 6); }),
            "target is too far: each coordinate must be within 1e6 m of the origin, got 1e+07 (row 1)");
  const double nan_target[3] = {std::nan(""), 0, 0};
  EXPECT_NE(error_of([&] { check_target_range(nan_target, 3); }), "");

  const mj::Arm arm = mj::load_arm("", ChainSpec{});
  std::vector<double> q(arm.chain.dof(), 0.0);
  EXPECT_NO_THROW(check_joint_limits(arm.chain, q.data(), "from_"));
  q[2] = limit_range(arm.chain, 2).upper + 1e-9;
  EXPECT_EQ(error_of([&] { check_joint_limits(arm.chain, q.data(), "from_"); })
                .rfind("from_ elbow_flex = " + number_text(q[2]) + " is outside its limits [", 0),
            0u);
  q[2] = std::nan("");
  EXPECT_NE(error_of([&] { check_joint_limits(arm.chain, q.data(), "q0"); }).find("q0 elbow_flex = nan"),
            std::string::npos);

  EXPECT_NO_THROW(check_direction(IkDirection{0, {0, 0, -1e-300}}));
  EXPECT_EQ(error_of([] { check_direction(IkDirection{3, {0, 0, 1}}); }), "unknown axis 3 in direction; axes: x, y, z");
  EXPECT_EQ(error_of([] { check_direction(IkDirection{2, {0, std::nan(""), 1}}); }),
            "direction must be three finite numbers");
  EXPECT_EQ(error_of([] { check_direction(IkDirection{2, {0, 0, 0}}); }), "direction must not be the zero vector");
  // parse_direction, the CLI's parser, ends in the same check.
  EXPECT_EQ(error_of([] { parse_direction("z:0,0,0"); }), "direction must not be the zero vector");
}

// Each command enforces its row of the table: one above the bound is refused in one line that
// names the bound, before any work (a run at the bound itself would take minutes).
TEST(Limits, EveryCommandRefusesOneAboveItsBound) {
  const auto above = [](long long max) { return std::to_string(max + 1); };
  const auto names = [](long long max) { return "from 1 to " + std::to_string(max) + ", got " + std::to_string(max + 1); };
  std::string many_eps, many_kp;
  for (int i = 0; i <= kMaxEpsSteps; ++i) many_eps += i ? ",1e-6" : "1e-6";
  for (int i = 0; i <= kMaxKpList; ++i) many_kp += i ? ",5" : "5";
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

// The memory budget: half the machine's memory without an address-space limit.
TEST(Limits, MemoryBudgetIsHalfThePhysicalMemory) {
  const MemoryBudget b = memory_budget();
  const double phys = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  rlimit as{};
  ASSERT_EQ(getrlimit(RLIMIT_AS, &as), 0);
  if (as.rlim_cur == RLIM_INFINITY) {
    EXPECT_EQ(b.bytes, phys / 2);
    EXPECT_STREQ(b.why, "half this machine's memory");
  } else {
    EXPECT_LE(b.bytes, phys / 2);
  }
  EXPECT_EQ(human_bytes(2.5e9), "2.5 GB");
  EXPECT_EQ(human_bytes(6.4e8), "640 MB");
}

// A request over the budget is refused before anything is allocated, naming the parameter.
TEST(Limits, MemoryRequestOverTheBudgetIsRefused) {
  try {
    const MemoryRequest r(1e30, "{voxel} 1e-09 m is too small: its grids need"_marks, " (2 threads)", "; use a larger voxel");
    ADD_FAILURE();
  } catch (const MemoryLimitError& e) {
    EXPECT_EQ(e.marked().rfind(marks_of("{voxel} 1e-09 m is too small: its grids need 1e+21 GB (2 threads), over the "), 0), 0u)
        << e.marked();
    EXPECT_NE(std::string(e.what()).find("allowed (half this machine's memory); use a larger voxel"), std::string::npos)
        << e.what();
  }
}

// A std::bad_alloc inside a request's scope is blamed on it, after the scope has been unwound;
// a request left normally is forgotten.
TEST(Limits, BadAllocIsBlamedOnTheRequestThatAskedForIt) {
  try {
    const MemoryRequest r(5e6, "{poses} 1000 need"_marks, " for the table");
    throw std::bad_alloc();
  } catch (const std::bad_alloc&) {
    EXPECT_EQ(out_of_memory().marked(),
              marks_of("{poses} 1000 need 5 MB for the table, more than this process could allocate (out of memory)"));
  }
  EXPECT_EQ(out_of_memory().marked(), "out of memory: the input asks for more than this process could allocate");
  { const MemoryRequest r(5e6, "{poses} 1000 need"_marks); }
  EXPECT_EQ(out_of_memory().marked(), "out of memory: the input asks for more than this process could allocate");
}

#if !defined(__SANITIZE_ADDRESS__)
// Under an address-space limit the budget is what the limit leaves above what is mapped: a child
// process lowers it (ASan's shadow memory needs an unlimited address space: not there).
TEST(Limits, MemoryBudgetFollowsTheAddressSpaceLimit) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    unsigned long long pages = 0;
    if (!f || std::fscanf(f, "%llu", &pages) != 1) _exit(3);
    std::fclose(f);
    const double mapped = static_cast<double>(pages) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    const rlimit as{static_cast<rlim_t>(mapped + 200e6), RLIM_INFINITY};
    if (setrlimit(RLIMIT_AS, &as) != 0) _exit(4);
    const MemoryBudget b = memory_budget();
    const bool ok = b.bytes > 100e6 && b.bytes <= 200e6 &&
                    std::string(b.why) == "the address-space limit (ulimit -v) less what is mapped";
    bool refused = false;
    try {
      const MemoryRequest r(300e6, "{q} needs"_marks);
    } catch (const MemoryLimitError&) {
      refused = true;
    }
    _exit(ok && refused ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}
#endif

}  // namespace
}  // namespace armkin::experiments
