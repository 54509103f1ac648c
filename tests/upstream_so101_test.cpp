// The upstream Menagerie SO-101 (../shared/models/so101-menagerie, with its meshes), natively,
// through every experiment: it needs MuJoCo 3.1.3 or later, so on an older MuJoCo (the sanitized
// pass links Debian's 2.2.2) each test reports itself as not applicable by version.
#include <gtest/gtest.h>

#include <filesystem>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/experiments/workspace.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"
#include "temp_dir.hpp"

namespace armkin::experiments {
namespace {

namespace fs = std::filesystem;

#ifdef NDEBUG
constexpr int kTargets = 200;
#else
constexpr int kTargets = 24;
#endif

// An experiment's defaults on the upstream model.
template <class Config>
Config on(const std::string& path) {
  Config c;
  c.model = path;
  return c;
}

TEST(UpstreamSo101, LoadsWithItsMeshesForPhysics) {
  ARMKIN_REQUIRE_UPSTREAM_SO101(path);
  mj::ModelFileOptions opt;
  opt.use = mj::ModelUse::kPhysics;
  const mj::LoadedModel m = mj::load_model_file(path, opt);
  EXPECT_TRUE(m.notes.empty()) << m.notes.front();  // nothing dropped: today's MuJoCo reads it all
  const mj::Arm arm = mj::load_arm(path, {});
  EXPECT_EQ(arm.chain.dof(), 5);
  EXPECT_EQ(arm.chain.coord_names(),
            (std::vector<std::string>{"shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex", "wrist_roll"}));
}

TEST(UpstreamSo101, FkDiffIsRoundingAndTheMujocoOrderKernelIsExact) {
  ARMKIN_REQUIRE_UPSTREAM_SO101(path);
  const FkDiffResult r = run_fk_diff(on<FkDiffConfig>(path));
  EXPECT_EQ(r.run.count, 2000);
  EXPECT_EQ(r.mujoco_version, mj::version());
  EXPECT_LE(r.worst_position_m, 1e-14);
  EXPECT_LE(r.worst_rotation, 1e-14);
  EXPECT_EQ(r.mujoco_kernel_worst_position_m, 0.0);
  EXPECT_EQ(r.mujoco_kernel_worst_rotation, 0.0);
}

TEST(UpstreamSo101, JacobianDiffAnalyticRowsMatchMjJacSite) {
  ARMKIN_REQUIRE_UPSTREAM_SO101(path);
  const JacobianDiffResult r = run_jacobian_diff(on<JacobianDiffConfig>(path));
  EXPECT_LE(r.worst_position_jacobian, 1e-14);
  EXPECT_LE(r.worst_rotation_jacobian, 1e-14);
  EXPECT_LE(r.worst_complex_step, 1e-14);
  EXPECT_EQ(r.mujoco_kernel_worst_rotation_jacobian, 0.0);
}

TEST(UpstreamSo101, SettleFreeSpaceBelowAMillimetre) {
  ARMKIN_REQUIRE_UPSTREAM_SO101(path);
  SettleConfig cfg = on<SettleConfig>(path);
  cfg.targets = kTargets;
  const SettleResult r = run_settle(cfg);
  EXPECT_EQ(r.warnings, 0) << r.first_warning;
  EXPECT_EQ(r.kp, 998.22);
  EXPECT_GT(r.free.poses, kTargets / 2);
  EXPECT_GE(r.free.median_gap_m, 0.05e-3);
  EXPECT_LT(r.free.median_gap_m, 1e-3);
  EXPECT_GT(r.contact.median_gap_m, 10e-3);  // pressed into the floor: centimetres
  EXPECT_GE(r.predicted_over_measured, 0.7);
  EXPECT_LE(r.predicted_over_measured, 1.3);
}

TEST(UpstreamSo101, WorkspaceUsableWithTheMeshGeoms) {
  ARMKIN_REQUIRE_UPSTREAM_SO101(path);
  WorkspaceConfig cfg = on<WorkspaceConfig>(path);
  cfg.samples = 200000;
  cfg.voxel = 0.02;
  cfg.usable = true;
  const WorkspaceResult r = run_workspace(cfg);
  EXPECT_TRUE(r.usable_checked);
  EXPECT_GT(r.arm_geoms, 10);
  EXPECT_GT(r.usable.all, 0.0);
  EXPECT_LT(r.usable.all, r.reachable.all);
}

// The CLI: every physics command runs on it, and the lesson writes a complete report.
TEST(UpstreamSo101, EveryCommandRunsAndTheLessonWritesItsReport) {
  ARMKIN_REQUIRE_UPSTREAM_SO101(path);
  const std::string m = " --model '" + path + "'";
  for (const std::string args : {"fk-diff --poses 50", "jacobian-diff --poses 50", "settle --targets 6 --seconds 0.5",
                                 "kp-sweep --targets 4 --seconds 0.5", "ladder --targets 6 --seconds 0.5",
                                 "workspace --samples 20000 --voxel 0.02 --usable"}) {
    const test::RunResult r = test::run_armkin(args + m + " --json");
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    EXPECT_NO_THROW(r.json()) << args;
  }
  const fs::path dir = armkin::test::test_temp_dir() / "upstream-lesson";
  fs::remove_all(dir);
  const test::RunResult r = test::run_armkin("lesson --quick" + m + " --out '" + dir.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"results.json", "report.md", "report.html"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string md = test::slurp(dir / "report.md");
  EXPECT_NE(md.find("so101-menagerie"), std::string::npos);
  EXPECT_NE(md.find("MuJoCo " + mj::version()), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace armkin::experiments
