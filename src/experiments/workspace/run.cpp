#include "armkin/experiments/workspace.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/params.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "armkin/batch.hpp"
#include "armkin/experiments/figures/svg.hpp"
#include "armkin/files.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/text.hpp"
#include "armkin/voxels.hpp"

namespace armkin::experiments {

namespace {

void check_config(const WorkspaceConfig& c) {
  if (!(c.samples >= 1 && c.samples <= 10000000000LL))
    throw ParamError("{samples} "_marks + std::to_string(c.samples) + " is out of range; use 1 to 1e10");
  if (!std::isfinite(c.voxel)) throw ParamError("{voxel} must be a finite number of metres"_marks);
  if (!(c.voxel > 0)) throw ParamError("{voxel} "_marks + number_text(c.voxel) + " must be above 0 m");
  // Larger than any arm: a voxel's volume (voxel^3) would overflow long before, and a grid of one
  // cell measures nothing.
  if (c.voxel > kMaxVoxelM)
    throw ParamError("{voxel} "_marks + number_text(c.voxel) + " is too large; use at most " + number_text(kMaxVoxelM) + " m");
  check_threads(c.threads);  // the batches' limit (armkin/batch.hpp), in the parameter's words
  if (c.direction) {
    if (c.axis < 0 || c.axis > 2) throw InputError("unknown end-frame axis; axes: x, y, z");
    for (double v : c.direction_W)
      if (!std::isfinite(v)) throw ParamError("{direction} must be finite"_marks);
    // The overflow-safe normalisation that ik uses (armkin/spatial.hpp): 1e-300 and 1e200 are fine.
    Vec3 unit;
    if (!normalized(c.direction_W, unit)) throw ParamError("{direction} must not be the zero vector"_marks);
    if (!std::isfinite(c.cone_deg) || !(c.cone_deg > 0 && c.cone_deg <= 180))
      throw ParamError("{cone} "_marks + number_text(c.cone_deg) + " is out of range; use a half-angle in (0, 180] degrees");
  }
}

}  // namespace

double workspace_memory(const Chain& chain, double voxel, int threads) {
  return voxel_memory_bytes(voxel_grid(chain, voxel), threads);
}

WorkspaceResult workspace_map(const Chain& chain_in, const KinematicArrays& arrays, const WorkspaceConfig& config) {
  check_config(config);
  WorkspaceResult r;
  r.run = run_info("", chain_in, RunInfo::Items::kSamples, config.samples, config.seed);
  r.samples = config.samples;
  r.voxel = config.voxel;
  r.seed = config.seed;
  r.threads = config.threads;
  // The floor: its height, and which arm geoms can touch it (contype/conaffinity, as MuJoCo pairs them).
  int floor = -1;
  for (int g = 0; g < arrays.ngeom; ++g)
    if (g < static_cast<int>(arrays.geom_names.size()) && arrays.geom_names[g] == config.floor) floor = g;
  r.has_floor = floor >= 0 && arrays.geom_bodyid[floor] == 0;
  if (config.usable && !r.has_floor) {
    std::vector<std::string> names;
    for (const auto& n : arrays.geom_names)
      if (!n.empty()) names.push_back(n);
    throw ParamError("{usable} needs a floor geom '"_marks + config.floor + "' on the world body; named geoms: " +
                     join_names(names));
  }
  r.floor_z = r.has_floor ? arrays.geom_pos[3 * floor + 2] : 0.0;
  // Only the geoms that can touch the floor count (a chain with just those, for the kernel).
  std::vector<ChainGeom> kept;
  for (const ChainGeom& g : chain_in.geoms())
    if (!r.has_floor || (g.contype & arrays.geom_conaffinity[floor]) || (arrays.geom_contype[floor] & g.conaffinity))
      kept.push_back(g);
  const Chain chain = with_geoms(chain_in, kept);
  for (const ChainGeom& g : chain.geoms()) r.arm_geoms += g.frame >= 0;

  const double reach = voxel_reach(chain);
  const double largest = reach / (1 / kMaxVoxelPerReach);  // divided, not times 0.1: 0.1 m / 10 is 0.01 m
  if (config.voxel > largest)
    throw ParamError("{voxel} "_marks + number_text(config.voxel) + " m is more than a tenth of the arm's reach (" +
                     number_text(reach) + " m), too coarse to measure a volume; use at most " +
                     number_text(largest) + " m");
  const VoxelGrid grid = voxel_grid(chain, config.voxel);
  const double bytes = voxel_memory_bytes(grid, config.threads, config.maps);
  const MemoryRequest grids(bytes, "{voxel} "_marks + number_text(config.voxel) + " m is too small: its grids need",
                           " (" + (grid.nx < 0 ? std::string("more than 1e7") : std::to_string(grid.nx)) +
                               " voxels a side, " + std::to_string(config.threads) + " threads)",
                           "; use a larger voxel");
  r.memory_bytes = bytes;
  r.origin = grid.origin;
  r.nx = grid.nx;
  r.ny = grid.ny;
  r.nz = grid.nz;
  r.base_W = chain.frames()[0].F.p;
  r.usable_checked = config.usable;
  r.direction_checked = config.direction;
  r.axis = config.axis;
  r.direction_W = config.direction_W;
  r.cone_deg = config.cone_deg;

  VoxelSampling sampling;
  sampling.samples = config.samples;
  sampling.voxel = config.voxel;
  sampling.seed = config.seed;
  sampling.threads = config.threads;
  sampling.usable = config.usable;
  sampling.floor_z = r.floor_z;
  sampling.dexterous = config.direction;
  sampling.axis = config.axis;
  if (config.direction) {
    normalized(config.direction_W, sampling.dir_W);  // nonzero and finite: check_config
    sampling.cos_cone = std::cos(config.cone_deg * M_PI / 180);
  }
  sampling.maps = config.maps;
  sampling.progress = config.progress;
  sampling.simd = config.simd;
  VoxelCounts counts = sample_voxels(chain, grid, sampling);
  WorkspaceVolumes* vols[3] = {&r.reachable, &r.usable, &r.dexterous};
  const double litres = config.voxel * config.voxel * config.voxel * 1000;
  for (int v = 0; v < 3; ++v) {
    vols[v]->quarter = static_cast<double>(counts.voxels[0][v]) * litres;
    vols[v]->half = static_cast<double>(counts.voxels[1][v]) * litres;
    vols[v]->voxels = static_cast<double>(counts.voxels[2][v]);
    vols[v]->all = vols[v]->voxels * litres;
  }
  r.seconds = counts.seconds;
  r.grid = std::move(counts.grid);
  r.top = std::move(counts.top);
  r.top_usable = std::move(counts.top_usable);
  r.side = std::move(counts.side);
  r.side_usable = std::move(counts.side_usable);
  r.usable_samples = counts.usable_samples;
  r.dexterous_samples = counts.dexterous_samples;
  r.envelope_z = std::move(counts.envelope_z);
  r.envelope_r = std::move(counts.envelope_r);
  // The lesson's IK targets.
  if (config.ik_targets > 0) {
    r.targets = make_ik_targets(chain_in, config.ik_targets, config.seed);
    for (const Vec3& t : r.targets) r.target_below_floor.push_back(t[2] < r.floor_z);
  }
  return r;
}

namespace {
// What out holds: the top view, then the side view.
constexpr const char* kWorkspaceFiles[] = {"workspace_top.svg", "workspace_side.svg"};
}  // namespace

WorkspaceResult run_workspace(const WorkspaceConfig& config) {
  check_config(config);
  // The maps' folder and files, checked before any work (the one writer's rule, against the model's files).
  std::filesystem::path dir;
  std::vector<InputFile> inputs;
  if (config.out) {
    const std::string model = config.model.empty() ? mj::default_model_path() : config.model;
    inputs = as_param([&] { return model_input_files("{model}"_marks, model); });
    dir = as_param([&] { return prepare_out_dir("{out}"_marks, *config.out); });
    for (const char* file : kWorkspaceFiles) as_param([&] { check_output_target(dir / file, "{out}"_marks, inputs); });
  }
  const mj::Arm arm = mj::load_arm(config.model, config.chain);
  WorkspaceResult r;
  if (config.out && !config.maps) {
    WorkspaceConfig with_maps = config;
    with_maps.maps = true;
    r = workspace_map(arm.chain, arm.arrays, with_maps);
  } else {
    r = workspace_map(arm.chain, arm.arrays, config);
  }
  r.run = run_info(arm.model_path, arm.chain, RunInfo::Items::kSamples, config.samples, config.seed);
  if (config.out) {
    const std::string views[] = {svg::workspace_top(r), svg::workspace_side(r)};
    for (int k = 0; k < 2; ++k)
      as_param([&] { write_output_file(dir / kWorkspaceFiles[k], svg::as_file(views[k]), "{out}"_marks, inputs); });
  }
  return r;
}


}  // namespace armkin::experiments
