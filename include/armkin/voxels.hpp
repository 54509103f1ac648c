// The voxel engine behind the workspace map: joint space drawn uniformly within the sampling
// ranges (RngLanes, one stream per block of samples), the tool points from the batch FK kernel in
// columns, binned into one bitmap of voxels per thread on the library's thread pool, and the
// occupied voxels counted after 1/4, 1/2 and all the samples. Prints nothing; the experiment
// (armkin/experiments/workspace.hpp) turns the counts into volumes.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/simd.hpp"
#include "armkin/spatial.hpp"

namespace armkin {

// A voxel's flags in VoxelCounts::grid.
enum VoxelFlag : uint8_t { kVoxelReached = 1, kVoxelUsable = 2, kVoxelDexterous = 4 };

// The grid about the arm: voxel (ix, iy, iz) spans origin + voxel * [i, i + 1) on each axis.
struct VoxelGrid {
  Vec3 origin{};
  int nx = 0, ny = 0, nz = 0;  // -1 each: a count a side of 1e7 or more (too small a voxel)
  double cells() const { return static_cast<double>(nx) * ny * nz; }
};

// The radius about the first joint's anchor of a sphere that holds every tool point, m: the link
// offsets end to end plus each slide's travel.
double voxel_reach(const Chain& chain);
// The cube of voxels about that sphere, one spare voxel each side.
VoxelGrid voxel_grid(const Chain& chain, double voxel);
// The bytes sample_voxels allocates on `threads` threads (maps: with the projection maps);
// 1e21 and more for a grid whose count overflowed.
double voxel_memory_bytes(const VoxelGrid& grid, int threads, bool maps = true);

struct VoxelSampling {
  int64_t samples = 0;  // >= 1
  double voxel = 0;     // edge, m: the grid's
  uint64_t seed = 0;    // block b's samples come from a stream seeded from (seed, b)
  int threads = 1;      // 1 to kMaxBatchThreads
  bool usable = false;  // flag the samples with the tool point and every moving geom above floor_z
  double floor_z = 0;
  bool dexterous = false;  // flag the samples whose end-frame axis is within the cone:
  int axis = 2;            //   0 x, 1 y, 2 z
  Vec3 dir_W{};            //   unit world direction
  double cos_cone = 0;     //   cosine of the half-angle
  bool maps = false;       // count the top and side maps
  // Called from the calling thread after each block it bins, with the samples done so far.
  std::function<void(int64_t done, int64_t total)> progress;
  // The draws', the FK kernel's and the binning's build (detail::fk_many_simd(): the best here).
  // Every build gives the same voxels up to the FK kernel's rounding (5e-16 m).
  detail::FkSimd simd = detail::fk_many_simd();
};

struct VoxelCounts {
  // Occupied voxels after 1/4, 1/2 and all the samples: [phase][0 reached, 1 usable, 2 dexterous]
  // (0 for a flag not checked).
  int64_t voxels[3][3] = {};
  int64_t usable_samples = 0, dexterous_samples = 0;
  // Per voxel at (iz * ny + iy) * nx + ix: VoxelFlag bits.
  std::vector<uint8_t> grid;
  // Samples per map cell: top (x, y) at [iy * nx + ix], side (x, z) at [iz * nx + ix], and the
  // usable ones (empty unless maps; the usable ones unless usable too).
  std::vector<uint32_t> top, top_usable, side, side_usable;
  // Per voxel layer: its centre height and the farthest reached voxel centre from the base's
  // vertical axis (NaN for an empty layer), m.
  std::vector<double> envelope_z, envelope_r;
  double seconds = 0;  // wall time of the sampling and binning (not deterministic)
};

// The voxels reached by chain's end point over s.samples samples on `grid` (voxel_grid(chain,
// s.voxel)). The same counts for any thread count. Throws InputError for threads outside 1 to
// kMaxBatchThreads or a build this CPU lacks (detail::fk_simd_available), and from the pool.
VoxelCounts sample_voxels(const Chain& chain, const VoxelGrid& grid, const VoxelSampling& s);

}  // namespace armkin
