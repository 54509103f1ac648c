// The voxel engine (armkin/voxels.hpp): its voxels against a plain loop of single-pose FK over the
// same draws, the same voxels with every SIMD build this CPU runs, and a refused build.
#include "armkin/voxels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

constexpr int kBlock = 8192;  // the engine's block of samples, each from its own stream

VoxelSampling sampling(int64_t samples, double voxel) {
  VoxelSampling s;
  s.samples = samples;
  s.voxel = voxel;
  s.seed = 5;
  s.threads = 2;
  return s;
}

TEST(Voxels, TheReachedVoxelsAreThoseOfSinglePoseFkOverTheSameDraws) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const Chain& chain = arm.chain;
  const int dof = chain.dof();
  const VoxelSampling s = sampling(3 * kBlock + 1000, 0.01);
  const VoxelGrid grid = voxel_grid(chain, s.voxel);
  const VoxelCounts counts = sample_voxels(chain, grid, s);
  // The draws as the engine makes them: block b from RngLanes seeded from (seed, b), in columns.
  std::vector<double> lo(dof), span(dof), q(static_cast<size_t>(kBlock) * dof), row(dof);
  for (int c = 0; c < dof; ++c) {
    const Range r = sample_range(chain, c);
    lo[c] = r.lower;
    span[c] = r.upper - r.lower;
  }
  std::set<int64_t> reached[3];  // after 1/4, 1/2 and all the samples
  const int64_t ends[3] = {s.samples / 4, s.samples / 2, s.samples};
  FkWorkspace ws(chain);
  for (int64_t b = 0; b * kBlock < s.samples; ++b) {
    RngLanes rng(s.seed * 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(b) * 0xbf58476d1ce4e5b9ULL + 1);
    rng.uniform_columns(lo.data(), span.data(), dof, q.data(), kBlock, kBlock);
    for (int i = 0; i < kBlock && b * kBlock + i < s.samples; ++i) {
      for (int c = 0; c < dof; ++c) row[c] = q[static_cast<size_t>(c) * kBlock + i];
      forward_kinematics_end(chain, row.data(), ws);
      int64_t cell[3];
      for (int k = 0; k < 3; ++k) cell[k] = static_cast<int64_t>(std::floor((ws.p_WE[k] - grid.origin[k]) / s.voxel));
      const int64_t at = (cell[2] * grid.ny + cell[1]) * grid.nx + cell[0];
      for (int phase = 0; phase < 3; ++phase)
        if (b * kBlock + i < ends[phase]) reached[phase].insert(at);
    }
  }
  for (int phase = 0; phase < 3; ++phase) EXPECT_EQ(counts.voxels[phase][0], static_cast<int64_t>(reached[phase].size()));
  ASSERT_EQ(counts.grid.size(), static_cast<size_t>(grid.cells()));
  int64_t in_grid = 0;
  for (size_t v = 0; v < counts.grid.size(); ++v) {
    const bool want = reached[2].count(static_cast<int64_t>(v)) > 0;
    EXPECT_EQ((counts.grid[v] & kVoxelReached) != 0, want) << v;
    in_grid += want;
  }
  EXPECT_EQ(in_grid, static_cast<int64_t>(reached[2].size()));  // every point was inside the grid
  EXPECT_EQ(counts.voxels[2][1], 0);                             // no floor test asked
  EXPECT_GT(reached[2].size(), 1000u);
}

TEST(Voxels, EveryBuildThisCpuRunsGivesTheSameVoxels) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  VoxelSampling s = sampling(50001, 0.01);
  s.usable = true;
  s.floor_z = 0;
  s.dexterous = true;
  s.dir_W = {0, 0, -1};
  s.cos_cone = std::cos(0.5);
  s.maps = true;
  const VoxelGrid grid = voxel_grid(arm.chain, s.voxel);
  s.simd = detail::FkSimd::kBaseline;
  const VoxelCounts want = sample_voxels(arm.chain, grid, s);
  EXPECT_GT(want.voxels[2][1], 0);
  EXPECT_GT(want.voxels[2][2], 0);
  for (const detail::FkSimd simd : detail::fk_many_simd_builds()) {
    s.simd = simd;
    for (const bool maps : {true, false}) {  // the map cells' loop, and the voxel index's
      s.maps = maps;
      const VoxelCounts got = sample_voxels(arm.chain, grid, s);
      for (int phase = 0; phase < 3; ++phase)
        for (int v = 0; v < 3; ++v) EXPECT_EQ(got.voxels[phase][v], want.voxels[phase][v]) << detail::to_string(simd);
      EXPECT_EQ(got.grid, want.grid) << detail::to_string(simd);
      EXPECT_EQ(got.usable_samples, want.usable_samples) << detail::to_string(simd);
      EXPECT_EQ(got.dexterous_samples, want.dexterous_samples) << detail::to_string(simd);
      if (maps) {
        EXPECT_EQ(got.top, want.top) << detail::to_string(simd);
        EXPECT_EQ(got.side_usable, want.side_usable) << detail::to_string(simd);
      } else {
        EXPECT_TRUE(got.top.empty());
      }
    }
  }
}

TEST(Voxels, ABuildThisCpuLacksIsOneLine) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  VoxelSampling s = sampling(1000, 0.01);
  s.simd = detail::FkSimd::kAvx512;
  if (detail::fk_simd_available(s.simd)) GTEST_SKIP() << "this CPU has AVX-512F";
  try {
    sample_voxels(arm.chain, voxel_grid(arm.chain, s.voxel), s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "this CPU has no avx512");
  }
}

TEST(Voxels, TheGridHoldsTheReachAndItsMemoryCountsThreeBitsAVoxelAThread) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const double reach = voxel_reach(arm.chain);
  const VoxelGrid g = voxel_grid(arm.chain, 0.01);
  const double half = reach + 0.01;
  EXPECT_EQ(g.nx, static_cast<int>(std::ceil(2 * half / 0.01)));
  EXPECT_EQ(g.ny, g.nx);
  EXPECT_EQ(g.nz, g.nx);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(g.origin[k], arm.chain.frames()[0].F.p[k] - half);
  EXPECT_DOUBLE_EQ(voxel_memory_bytes(g, 2, false), 2 * 3 * g.cells() / 8 + g.cells());
  EXPECT_EQ(voxel_grid(arm.chain, 1e-9).nx, -1);  // 1e9 voxels a side: refused by the memory check
  EXPECT_GE(voxel_memory_bytes(voxel_grid(arm.chain, 1e-9), 1), 1e21);
}

}  // namespace
}  // namespace armkin
