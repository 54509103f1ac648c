// The arm's workspace, mapped: joint space sampled within the limits, the tool point binned into
// voxels, and the volumes that are reachable, usable (tool above the floor and no arm geom below
// it, by armkin's own FK of the geoms' frames) and dexterous (the tool axis within a cone).
// Prints nothing; the grid is dense, so that a caller (the Python module) can hand it on as an
// array.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/run_info.hpp"
#include "armkin/voxels.hpp"

namespace armkin::experiments {

// The largest voxel edge, m: larger than any arm (1e300 made every volume inf). Checked before the
// model is read; with the arm, a voxel is also at most kMaxVoxelPerReach of its reach (the
// bounding radius of every tool point: the link offsets end to end plus each slide's travel), as
// a grid coarser than ten voxels across the reach measures no volume (--voxel 10 gave 1e6 L for a
// 0.44 m arm).
inline constexpr double kMaxVoxelM = 10;
inline constexpr double kMaxVoxelPerReach = 0.1;
// A volume has converged when it changed by at most kConvergedChange from 1/2 to all the samples
// and holds at least kMinConvergedVoxels occupied voxels: on fewer, a 2 % change is under 20
// voxels, and a grid of a handful of voxels "changes" by nothing whatever the samples.
inline constexpr double kConvergedChange = 0.02;
inline constexpr double kMinConvergedVoxels = 1000;

struct WorkspaceConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  int64_t samples = 100000000;  // 1 to 1e10
  double voxel = 0.005;         // edge, m
  bool usable = false;          // also the usable volume (needs the floor geom)
  std::string floor = "floor";  // the floor plane's geom (its height; drawn even without --usable)
  bool direction = false;       // also the dexterous volume:
  int axis = 2;                 //   end-frame axis (0 x, 1 y, 2 z)
  Vec3 direction_W{0, 0, -1};   //   within cone_deg of this world direction
  double cone_deg = 10;         //   (0, 180]
  uint64_t seed = 1;            // the samples, and the lesson's IK targets
  int threads = 2;
  bool timing = false;          // the wall-clock seconds in the JSON and the table (not deterministic)
  int ik_targets = 200;         // the lesson's targets, plotted over the maps
  // The folder the maps go to, workspace_top.svg and workspace_side.svg (created if missing; its
  // parent must exist; checked before any work); none: no maps.
  std::optional<std::string> out;
  // Also count the top and side maps (samples per cell), which only the pictures read (out, the
  // lesson's report; out sets it): they cost a tenth of the run. Without them top, side and their
  // usable twins are empty.
  bool maps = false;
  // Called from the calling thread after each block of samples it bins, with the samples done
  // so far (all the threads'), and once at the end with done = total.
  std::function<void(int64_t done, int64_t total)> progress;
  // The voxel engine's build (armkin/voxels.hpp; the best this CPU runs), for the benchmark.
  detail::FkSimd simd = detail::fk_many_simd();
};

struct WorkspaceVolumes {
  double quarter = 0, half = 0, all = 0;  // litres, after 1/4, 1/2 and all the samples
  double voxels = 0;                      // occupied voxels after all the samples
  double change() const { return all > 0 ? (all - half) / all : 0; }  // from 1/2 to all
  bool enough_voxels() const { return voxels >= kMinConvergedVoxels; }
  bool converged() const { return std::abs(change()) <= kConvergedChange && enough_voxels(); }
};

struct WorkspaceResult {
  RunInfo run;  // count: the samples
  int64_t samples = 0;
  double voxel = 0;
  uint64_t seed = 0;
  int threads = 0;
  // The grid: voxel (ix, iy, iz) spans origin + voxel * [i, i + 1) on each axis; flags at
  // (iz * ny + iy) * nx + ix: bit 0 reached, bit 1 usable, bit 2 dexterous.
  enum Flag : uint8_t { kReached = kVoxelReached, kUsable = kVoxelUsable, kDexterous = kVoxelDexterous };
  Vec3 origin{};
  int nx = 0, ny = 0, nz = 0;
  std::vector<uint8_t> grid;
  double memory_bytes = 0;  // voxel grids and maps allocated for the run
  Vec3 base_W{};            // the first joint's anchor (the base), m
  double floor_z = 0;       // the floor plane's height, m
  bool has_floor = false;   // the model has the floor geom
  bool usable_checked = false, direction_checked = false;
  int arm_geoms = 0;        // moving geoms checked against the floor
  int axis = 2;
  Vec3 direction_W{};
  double cone_deg = 0;
  WorkspaceVolumes reachable, usable, dexterous;
  int64_t usable_samples = 0, dexterous_samples = 0;
  // Samples per map cell: top view (x, y) at [iy * nx + ix], side view (x, z) at [iz * nx + ix];
  // the usable samples likewise. Empty unless WorkspaceConfig::maps.
  std::vector<uint32_t> top, top_usable, side, side_usable;
  // The reach envelope: per voxel layer, its centre height and the farthest reached voxel centre
  // from the base's vertical axis (NaN for an empty layer).
  std::vector<double> envelope_z, envelope_r;
  // The lesson's IK targets (FK of random angles, seed as above) and whether each is below the floor.
  std::vector<Vec3> targets;
  std::vector<unsigned char> target_below_floor;
  double seconds = 0;  // wall time of the sampling (not deterministic)
  double usable_fraction() const { return reachable.all > 0 ? usable.all / reachable.all : 0; }
};

// The voxel grids' memory for a run, in bytes (what the run would allocate), for the up-front
// check; throws InputError as run_workspace does.
double workspace_memory(const Chain& chain, double voxel, int threads);

// Throws InputError for samples outside [1, 1e10], a voxel <= 0, non-finite, above
// kMaxVoxelPerReach of the arm's reach (naming the reach and the largest allowed) or too small for
// the memory (naming the memory it would need), a cone outside (0, 180], a zero direction, an axis
// outside 0..2, threads < 1, or --usable on a model without the floor geom.
WorkspaceResult workspace_map(const Chain& chain, const KinematicArrays& arrays, const WorkspaceConfig& config);
// workspace_map on the loaded config.model / config.chain.
WorkspaceResult run_workspace(const WorkspaceConfig& config);

// workspace's parameters, its config from their values (checked: ParamError names the
// parameter), one run as its --json object.
// The result's JSON; timing: the wall-clock seconds (not deterministic).
nlohmann::json to_json(const WorkspaceResult& r, bool timing = false);
template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp
const Spec<WorkspaceConfig, WorkspaceResult>& workspace_spec();  // src/experiments/workspace/spec.cpp

}  // namespace armkin::experiments
