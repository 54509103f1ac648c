// The fk-diff and break experiments, end to end through the library.
#include "armkin/experiments/fk_diff.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "armkin/error.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

TEST(FkDiff, EmbeddedSo101IsRoundingOnly) {
  FkDiffConfig cfg;  // the embedded model, 2000 poses, seed 1
  const auto r = run_fk_diff(cfg);
  EXPECT_EQ(r.run.count, 2000);
  EXPECT_EQ(r.run.joints.size(), 5u);
  // The fast kernel: rounding. The MuJoCo-order kernel: MuJoCo's own bits.
  EXPECT_LE(r.worst_position_m, 1e-15);
  EXPECT_LE(r.worst_rotation, 2e-15);
  EXPECT_LE(r.worst_axis, 2e-15);
  EXPECT_LE(r.worst_anchor_m, 1e-15);
  EXPECT_GT(r.worst_position_m, 0.0);  // not the same operations, so not the same bits
  EXPECT_EQ(r.mujoco_kernel_worst_position_m, 0.0);
  EXPECT_EQ(r.mujoco_kernel_worst_rotation, 0.0);
  ASSERT_EQ(r.per_body.size(), 7u);  // six bodies and the site
  for (const auto& f : r.per_body) EXPECT_EQ(f.position_m, 0.0) << f.body;
  EXPECT_EQ(r.per_body.back().body, "gripperframe");
}

TEST(FkDiff, SameSeedSameResult) {
  FkDiffConfig cfg;
  cfg.poses = 50;
  cfg.seed = 9;
  const auto a = run_fk_diff(cfg), b = run_fk_diff(cfg);
  EXPECT_EQ(a.worst_q, b.worst_q);
  cfg.seed = 10;
  EXPECT_NE(run_fk_diff(cfg).worst_q, a.worst_q);
}

TEST(FkDiff, UrdfdomReadingAgainstMujocosReading) {
  const std::string urdf = ARMKIN_SOURCE_DIR "/../shared/models/so-arm100/so101_new_calib.urdf";
  if (!std::filesystem::exists(urdf)) ARMKIN_MISSING("so-arm100 not present");
  FkDiffConfig cfg;
  cfg.model = urdf;
  cfg.chain.body = "gripper_frame_link";
  cfg.reader = Reader::kUrdfdom;
  const FkDiffResult r = run_fk_diff(cfg);
  EXPECT_EQ(r.reader, "urdfdom");
  EXPECT_EQ(r.run.count, 2000);
  EXPECT_LE(r.worst_position_m, 1e-14);
  EXPECT_LE(r.worst_anchor_m, 1e-14);
  EXPECT_EQ(r.per_body.front().body, "base_link");
  cfg.reader = Reader::kMujoco;
  EXPECT_LE(run_fk_diff(cfg).worst_position_m, 1e-15);
  EXPECT_EQ(parse_reader("urdfdom"), Reader::kUrdfdom);
  EXPECT_THROW(parse_reader("kdl"), InputError);
  cfg.model = "";  // the embedded MJCF: urdfdom cannot read it
  cfg.chain = {};
  cfg.reader = Reader::kUrdfdom;
  EXPECT_THROW(run_fk_diff(cfg), InputError);
}

TEST(FkDiff, RejectsZeroPoses) {
  FkDiffConfig cfg;
  cfg.poses = 0;
  EXPECT_THROW(run_fk_diff(cfg), InputError);
}

TEST(Break, DefaultSwapIsUpperArmLowerArm) {
  BreakConfig cfg;
  const auto r = run_break(cfg);
  EXPECT_EQ(r.swap.name_i, "upper_arm");
  EXPECT_EQ(r.swap.name_j, "lower_arm");
  EXPECT_GT(r.swap.median_m, 0.01);
  EXPECT_GE(r.swap.worst_m, r.swap.median_m);
}

TEST(Break, EveryPairMovesTheTipMoreThanACentimetre) {
  BreakConfig cfg;
  cfg.all_pairs = true;
  const auto r = run_break(cfg);
  ASSERT_EQ(r.offsets.size(), 6u);  // shoulder .. gripper, then gripperframe; base is the mount
  EXPECT_EQ(r.pairs.size(), 15u);
  for (const auto& p : r.pairs) EXPECT_GT(p.median_m, 0.01) << p.name_i << " <-> " << p.name_j;
}

TEST(Break, SwapOutOfRangeNamesTheOffsets) {
  BreakConfig cfg;
  cfg.swap = std::array<int, 2>{0, 6};
  try {
    run_break(cfg);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("5 gripperframe"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace armkin::experiments
