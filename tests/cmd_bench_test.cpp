// armkin bench: the JSON carries every figure, positive, and the ratios agree with the figures.
// Timings themselves are never asserted (they depend on the machine and its load).
#include <gtest/gtest.h>

#include <filesystem>

#include <cmath>
#include <string>

#include "cli_helpers.hpp"

namespace armkin::test {
namespace {

TEST(CmdBench, QuickJsonHasEveryKeyAndPositiveFigures) {
  const auto j = json_of("bench --quick --json");
  for (const char* key : {"fk_ns", "fk_all_frames_ns", "fk_jacobian_ns", "fk_mujoco_kernel_ns", "ik_us", "ik_dls_us",
                          "mj_kinematics_ns", "mj_jacobian_ns"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j[key].get<double>(), 0) << key;
  }
  ASSERT_TRUE(j.contains("batch_fk_poses_per_s"));
  EXPECT_GT(j["batch_fk_poses_per_s"]["threads_1"].get<double>(), 0);
  EXPECT_GT(j["batch_fk_poses_per_s"]["threads_2"].get<double>(), 0);
  EXPECT_TRUE(j.contains("batch_fk_simd"));
  const bool kdl = j["kdl_available"].get<bool>();
  for (const char* key : {"kdl_fk_ns", "kdl_jacobian_ns", "kdl_lma_us"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    if (kdl) {
      EXPECT_GT(j[key].get<double>(), 0) << key;
    }
  }
  const auto& ratios = j["ratios"];
  for (const char* key : {"fk_vs_mj", "fk_vs_kdl", "jacobian_vs_mj", "jacobian_vs_kdl", "ik_vs_kdl_lma"})
    ASSERT_TRUE(ratios.contains(key)) << key;
  EXPECT_DOUBLE_EQ(ratios["fk_vs_mj"].get<double>(), j["mj_kinematics_ns"].get<double>() / j["fk_ns"].get<double>());
  EXPECT_DOUBLE_EQ(ratios["jacobian_vs_mj"].get<double>(),
                   j["mj_jacobian_ns"].get<double>() / j["fk_jacobian_ns"].get<double>());
  if (kdl) {
    EXPECT_DOUBLE_EQ(ratios["ik_vs_kdl_lma"].get<double>(), j["kdl_lma_us"].get<double>() / j["ik_us"].get<double>());
  }
  EXPECT_EQ(j["seed"].get<int>(), 1);
  EXPECT_EQ(j["end_frame"].get<std::string>(), "gripperframe");
  // The batch's ratios (#29), from the figures beside them.
  const double p1 = j["batch_fk_poses_per_s"]["threads_1"].get<double>(), p2 = j["batch_fk_poses_per_s"]["threads_2"].get<double>();
  EXPECT_DOUBLE_EQ(ratios["batch_simd_speedup"].get<double>(), p1 * j["fk_ns"].get<double>() * 1e-9);
  EXPECT_DOUBLE_EQ(ratios["batch_thread_scaling"].get<double>(), p2 / p1);
  // ... and its ceiling, over the two threads' computing time in the call.
  const double p2_compute = j["batch_fk_compute_poses_per_s_2"].get<double>();
  EXPECT_GT(p2_compute, 0);
  EXPECT_DOUBLE_EQ(ratios["batch_thread_scaling_compute"].get<double>(), p2_compute / p1);
  // The AVX2 build's figure: measured wherever the CPU has AVX2 and FMA (null otherwise).
  if (j["batch_fk_avx2_poses_per_s_1"].is_null()) {
    EXPECT_TRUE(ratios["batch_simd_speedup_avx2"].is_null());
  } else {
    EXPECT_GT(j["batch_fk_avx2_poses_per_s_1"].get<double>(), 0);
    EXPECT_DOUBLE_EQ(ratios["batch_simd_speedup_avx2"].get<double>(),
                     j["batch_fk_avx2_poses_per_s_1"].get<double>() * j["fk_ns"].get<double>() * 1e-9);
  }
  EXPECT_GT(j["workspace_map_s"].get<double>(), 0);
  EXPECT_GT(j["workspace_bare_fk_s"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(ratios["workspace_overhead"].get<double>(),
                   j["workspace_map_s"].get<double>() / j["workspace_bare_fk_s"].get<double>());
  EXPECT_EQ(j["workspace_samples"].get<int64_t>(), 100000);  // --quick
  // Per SIMD build (#43): baseline always, avx2 with AVX2 and FMA, avx512f with AVX-512F; each
  // ratio from the figures beside it, and the default build's workspace figures out's own.
  const auto& by_isa = j["ratios_by_isa"];
  const auto& figures = j["figures_by_isa"];
  ASSERT_TRUE(by_isa.contains("baseline"));
  EXPECT_EQ(by_isa.contains("avx2"), !j["batch_fk_avx2_poses_per_s_1"].is_null());
  for (const auto& [isa, f] : figures.items()) {
    ASSERT_TRUE(by_isa.contains(isa)) << isa;
    const auto& q = by_isa[isa];
    EXPECT_GT(f["batch_fk_poses_per_s_1"].get<double>(), 0) << isa;
    EXPECT_DOUBLE_EQ(q["batch_simd_speedup"].get<double>(),
                     f["batch_fk_poses_per_s_1"].get<double>() * j["fk_ns"].get<double>() * 1e-9) << isa;
    EXPECT_DOUBLE_EQ(q["workspace_overhead"].get<double>(),
                     f["workspace_map_s"].get<double>() / f["workspace_bare_fk_s"].get<double>()) << isa;
    if (isa == "avx512f") {  // the single-pose kernel has no AVX-512F build
      EXPECT_TRUE(q["batch_jacobian_speedup"].is_null());
    } else {
      EXPECT_DOUBLE_EQ(q["batch_jacobian_speedup"].get<double>(),
                       f["batch_jacobian_per_s_1"].get<double>() * j["fk_jacobian_ns"].get<double>() * 1e-9) << isa;
    }
    if (isa == (j["batch_fk_simd"].get<std::string>() == "avx512" ? "avx512f" : j["batch_fk_simd"].get<std::string>())) {
      EXPECT_EQ(f["workspace_map_s"].get<double>(), j["workspace_map_s"].get<double>());
    }
    if (isa == "avx2") {
      EXPECT_EQ(f["batch_fk_poses_per_s_1"].get<double>(), j["batch_fk_avx2_poses_per_s_1"].get<double>());
    }
  }
  EXPECT_EQ(by_isa.size(), figures.size());
  EXPECT_GT(j["batch_fk_rotations_poses_per_s_2"].get<double>(), 0);
  // Pinocchio (#28), from armkin-pinocchio-bench beside the binary: in a build that has it, every
  // key is a positive figure and the ratios are the peer's own; else each is null and a note says why.
  ASSERT_TRUE(j.contains("pinocchio_available"));
  const bool pin = j["pinocchio_available"].get<bool>();
  EXPECT_EQ(pin, std::filesystem::exists(std::filesystem::path(ARMKIN_BINARY).parent_path() / "armkin-pinocchio-bench"));
  for (const char* key : {"pinocchio_fk_ns", "pinocchio_jacobian_ns", "pinocchio_ik_us", "pinocchio_ik_solved_fraction",
                          "pinocchio_rne_ns", "pinocchio_gravity_ns"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    if (pin) {
      EXPECT_GT(j[key].get<double>(), 0) << key;
    } else {
      EXPECT_TRUE(j[key].is_null()) << key;
    }
  }
  for (const char* key : {"fk_vs_pinocchio", "jacobian_vs_pinocchio", "ik_vs_pinocchio", "rne_vs_pinocchio",
                          "gravity_vs_pinocchio"}) {
    ASSERT_TRUE(ratios.contains(key)) << key;
    if (pin) {
      EXPECT_GT(ratios[key].get<double>(), 0) << key;
    }
  }
  if (pin) {
    EXPECT_FALSE(j["pinocchio_version"].get<std::string>().empty());
    EXPECT_LE(j["pinocchio_fk_agreement_m"].get<double>(), 1e-14);
    EXPECT_LE(j["pinocchio_rne_agreement_relative"].get<double>(), 1e-9);
  } else {
    EXPECT_FALSE(j["pinocchio_note"].get<std::string>().empty());
  }
}

// --batch-poses (#29: python_bench.py asks for its own N): outside 1 to 1e6 it is one line, exit 2.
TEST(CmdBench, BatchPosesOutOfRangeIsOneLine) {
  for (const char* bad : {"0", "-5", "1000001"}) {
    const RunResult r = run_armkin(std::string("bench --quick --batch-poses ") + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_TRUE(r.out.empty()) << bad;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find("--batch-poses must be from 1 to 1000000, got"), std::string::npos) << r.err;
  }
}

TEST(CmdBench, TableNamesEverySide) {
  const RunResult r = run_armkin("bench --quick");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* text : {"FK, end frame", "FK + Jacobian", "IK default", "batch FK", "mj_kinematics"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

TEST(CmdBench, BadInputIsOneLine) {
  expect_bad_input("bench --quick --site nowhere", "nowhere");
  expect_bad_input("bench --poses 0", "poses");
}


// The declared counts (experiments::bench_params) replace --quick's budget when given: the same rule
// as Python's bench(quick=True, poses=...). The run reports the counts it used.
TEST(CmdBench, CountsGivenReplaceTheQuickBudget) {
  const auto j = json_of("bench --quick --poses 7 --targets 2 --batch-poses 64 --json");
  EXPECT_EQ(j.at("poses").get<int>(), 7);
  EXPECT_EQ(j.at("targets").get<int>(), 2);
  EXPECT_EQ(j.at("batch_poses").get<int>(), 64);
  EXPECT_EQ(j.at("repetitions").get<int>(), 3);  // the quick budget's
}

}  // namespace
}  // namespace armkin::test
