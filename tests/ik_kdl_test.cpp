// ik --compare-kdl: KDL's solvers run on the converted chain and are scored like ours.
#include <gtest/gtest.h>

#include "armkin/error.hpp"
#include "armkin/experiments/ik.hpp"

namespace armkin::experiments {
namespace {

#ifdef ARMKIN_HAVE_KDL
TEST(IkKdl, CompareRunsEverySolverOnTheSameTargets) {
  IkCompareConfig cfg;
  cfg.targets = 50;
  const IkCompareResult r = run_ik_compare_kdl(cfg);
  ASSERT_EQ(r.rows.size(), 6u);
  for (const auto& row : r.rows) {
    std::printf("%-28s %-9s %-10s %d/%d %.1f us\n", row.solver.c_str(), row.task.c_str(), row.seed.c_str(),
                row.solved, row.targets, row.median_time_us);
    EXPECT_EQ(row.targets, 50);
    EXPECT_GT(row.median_time_us, 0);
  }
  EXPECT_EQ(r.rows[0].solved, 50);  // armkin default, own seeds
  EXPECT_EQ(r.rows[1].solved, 50);  // armkin default, zero seed
  EXPECT_GE(r.rows[2].solved, 45);  // armkin dls
  EXPECT_GT(r.rows[3].solved, 20);  // KDL LMA converges on most targets, within limits or not
  EXPECT_LE(r.rows[4].solved, r.rows[4].targets);  // KDL NR_JL on the full pose: often not...
  EXPECT_LT(r.rows[4].solved, r.rows[5].solved);    // ...and fewer than armkin on the same task
  EXPECT_GE(r.rows[5].solved, 49);  // armkin default on the full pose
  EXPECT_GE(r.rows[0].solved, r.rows[3].solved);
}
#else
TEST(IkKdl, WithoutKdlIsBadInput) { EXPECT_THROW(run_ik_compare_kdl(IkCompareConfig{}), InputError); }
#endif

}  // namespace
}  // namespace armkin::experiments
