#include "armkin/experiments/workspace.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <system_error>
#include <thread>

#include "armkin/batch.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"

namespace armkin::experiments {

namespace {

constexpr int kBlock = 8192;  // samples drawn from one generator: the unit of work and of seeding

// A sphere about the first joint's anchor that holds every tool point: the anchor is fixed, and
// each later offset (and slide) can move the point by at most its length.
struct Bounds {
  Vec3 centre{};
  double radius = 0;
};
Bounds reach_bounds(const Chain& chain) {
  Bounds b;
  b.centre = chain.frames()[0].F.p;
  for (size_t k = 1; k < chain.frames().size(); ++k) b.radius += norm(chain.frames()[k].F.p);
  b.radius += norm(chain.tip().p);
  for (int c = 0; c < chain.dof(); ++c) {
    const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
    if (j.type == JointType::kSlide) {
      const Range r = sample_range(chain, c);
      b.radius += std::max(std::fabs(r.lower - j.qpos0), std::fabs(r.upper - j.qpos0));
    }
  }
  return b;
}

struct Grid {
  Vec3 origin{};
  int nx = 0, ny = 0, nz = 0;
  double cells() const { return static_cast<double>(nx) * ny * nz; }
};

Grid make_grid(const Chain& chain, double voxel) {
  const Bounds b = reach_bounds(chain);
  const double half = b.radius + voxel;  // one spare voxel each side
  const double n = std::ceil(2 * half / voxel);
  Grid g;
  if (!(n < 1e7)) {  // a per-axis count that would overflow: report it through the memory check
    g.nx = g.ny = g.nz = -1;
    return g;
  }
  g.nx = g.ny = g.nz = static_cast<int>(n);
  for (int i = 0; i < 3; ++i) g.origin[i] = b.centre[i] - half;
  return g;
}

double grid_bytes(const Grid& g, int threads) {
  // One byte of flags per voxel and thread, and four maps of 32-bit counts per thread.
  const double n = g.nx < 0 ? 1e21 : g.cells();
  const double maps = g.nx < 0 ? 0 : 4.0 * 4 * g.nx * (g.ny + g.nz);
  return threads * (n + maps);
}

std::string human_bytes(double b) {
  char buf[48];
  if (b >= 1e9)
    std::snprintf(buf, sizeof buf, "%.3g GB", b / 1e9);
  else
    std::snprintf(buf, sizeof buf, "%.3g MB", b / 1e6);
  return buf;
}

double memory_limit() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const double phys = pages > 0 && page > 0 ? static_cast<double>(pages) * page : 8e9;
  return phys / 2;  // leave the rest to everything else on the machine
}

// Joins every thread of a vector when it goes out of scope.
struct JoinAll {
  std::vector<std::thread>& threads;
  ~JoinAll() {
    for (auto& t : threads) t.join();
  }
};

void check_config(const WorkspaceConfig& c) {
  if (!(c.samples >= 1 && c.samples <= 10000000000LL))
    throw InputError("--samples " + std::to_string(c.samples) + " is out of range; use 1 to 1e10");
  if (!std::isfinite(c.voxel)) throw InputError("--voxel must be a finite number of metres");
  if (!(c.voxel > 0)) throw InputError("--voxel " + number_text(c.voxel) + " must be above 0 m");
  // Larger than any arm: a voxel's volume (voxel^3) would overflow long before, and a grid of one
  // cell measures nothing.
  if (c.voxel > kMaxVoxelM)
    throw InputError("--voxel " + number_text(c.voxel) + " is too large; use at most " + number_text(kMaxVoxelM) + " m");
  check_thread_count(c.threads);  // the batches' limit (armkin/batch.hpp)
  if (c.direction) {
    if (c.axis < 0 || c.axis > 2) throw InputError("unknown end-frame axis; axes: x, y, z");
    for (double v : c.direction_W)
      if (!std::isfinite(v)) throw InputError("--direction must be finite");
    // The overflow-safe normalisation that ik uses (armkin/spatial.hpp): 1e-300 and 1e200 are fine.
    Vec3 unit;
    if (!normalized(c.direction_W, unit)) throw InputError("--direction must not be the zero vector");
    if (!std::isfinite(c.cone_deg) || !(c.cone_deg > 0 && c.cone_deg <= 180))
      throw InputError("--cone " + number_text(c.cone_deg) + " is out of range; use a half-angle in (0, 180] degrees");
  }
}

// Per-thread accumulators.
struct Tally {
  std::vector<uint8_t> flags;
  std::vector<uint32_t> top, top_usable, side, side_usable;
  int64_t usable = 0, dexterous = 0;
};

struct Run {
  const Chain* chain;
  const WorkspaceConfig* config;
  Grid grid;
  double voxel, floor_z;
  bool usable, dexterous;
  Vec3 dir_W{};  // unit
  double cos_cone = 0;
};

// Samples [s_begin, s_end), in blocks of kBlock: block b's samples come from an Rng seeded from
// (seed, b), so every sample is the same whichever thread draws it, and the map the same for any
// thread count. Thread t of `stride` takes every stride-th block.
void run_blocks(const Run& run, Tally& t, int64_t s_begin, int64_t s_end, int thread, int stride,
                std::atomic<int64_t>* done) {
  const Chain& chain = *run.chain;
  const int dof = chain.dof();
  std::vector<double> q(static_cast<size_t>(kBlock) * dof), p(3 * kBlock), R(run.dexterous ? 9 * kBlock : 0),
      lowest(run.usable ? kBlock : 0);
  std::vector<Range> ranges(dof);
  for (int c = 0; c < dof; ++c) ranges[c] = sample_range(chain, c);
  const Grid& g = run.grid;
  const double inv = 1 / run.voxel;
  const int64_t b0 = s_begin / kBlock, b1 = (s_end + kBlock - 1) / kBlock;
  for (int64_t b = b0 + thread; b < b1; b += stride) {
    const int64_t lo = std::max(s_begin, b * kBlock), hi = std::min(s_end, (b + 1) * kBlock);
    const int skip = static_cast<int>(lo - b * kBlock), n = static_cast<int>(hi - lo);
    Rng rng(run.config->seed * 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(b) * 0xbf58476d1ce4e5b9ULL + 1);
    for (int i = 0; i < skip + n; ++i) {  // the block's rows from its start: the same numbers always
      double* qi = &q[static_cast<size_t>(i < skip ? 0 : i - skip) * dof];
      for (int c = 0; c < dof; ++c) qi[c] = rng.uniform(ranges[c].lower, ranges[c].upper);
    }
    forward_kinematics_end_many(chain, q.data(), n, p.data(), run.dexterous ? R.data() : nullptr,
                                run.usable ? lowest.data() : nullptr);
    for (int i = 0; i < n; ++i) {
      const double* pi = &p[3 * static_cast<size_t>(i)];
      const int ix = static_cast<int>(std::floor((pi[0] - g.origin[0]) * inv));
      const int iy = static_cast<int>(std::floor((pi[1] - g.origin[1]) * inv));
      const int iz = static_cast<int>(std::floor((pi[2] - g.origin[2]) * inv));
      if (ix < 0 || iy < 0 || iz < 0 || ix >= g.nx || iy >= g.ny || iz >= g.nz) continue;  // non-finite only
      uint8_t f = WorkspaceResult::kReached;
      const bool usable = run.usable && pi[2] > run.floor_z && lowest[i] > run.floor_z;
      if (usable) f |= WorkspaceResult::kUsable;
      if (run.dexterous) {
        const double* Ri = &R[9 * static_cast<size_t>(i)];
        const int a = run.config->axis;
        const double d = Ri[a] * run.dir_W[0] + Ri[3 + a] * run.dir_W[1] + Ri[6 + a] * run.dir_W[2];
        if (d >= run.cos_cone) {
          f |= WorkspaceResult::kDexterous;
          ++t.dexterous;
        }
      }
      const size_t at = (static_cast<size_t>(iz) * g.ny + iy) * g.nx + ix;
      t.flags[at] |= f;
      ++t.top[static_cast<size_t>(iy) * g.nx + ix];
      ++t.side[static_cast<size_t>(iz) * g.nx + ix];
      if (usable) {
        ++t.usable;
        ++t.top_usable[static_cast<size_t>(iy) * g.nx + ix];
        ++t.side_usable[static_cast<size_t>(iz) * g.nx + ix];
      }
    }
    if (done) done->fetch_add(n, std::memory_order_relaxed);
  }
}

}  // namespace

double workspace_memory(const Chain& chain, double voxel, int threads) {
  return grid_bytes(make_grid(chain, voxel), threads);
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
    throw InputError("--usable needs a floor geom '" + config.floor + "' on the world body; named geoms: " +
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

  const Grid grid = make_grid(chain, config.voxel);
  const double bytes = grid_bytes(grid, config.threads);
  if (!(bytes <= memory_limit()))
    throw InputError("--voxel " + number_text(config.voxel) + " m is too small: its grids need " + human_bytes(bytes) +
                     " (" + (grid.nx < 0 ? std::string("more than 1e7") : std::to_string(grid.nx)) +
                     " voxels a side, " + std::to_string(config.threads) + " threads), over the " +
                     human_bytes(memory_limit()) + " allowed (half this machine's memory); use a larger voxel");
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

  Run run{&chain, &config, grid, config.voxel, r.floor_z, config.usable, config.direction};
  if (config.direction) {
    normalized(config.direction_W, run.dir_W);  // nonzero and finite: check_config
    run.cos_cone = std::cos(config.cone_deg * M_PI / 180);
  }
  std::vector<Tally> tallies(config.threads);
  const size_t cells = static_cast<size_t>(grid.nx) * grid.ny * grid.nz;
  for (Tally& t : tallies) {
    t.flags.assign(cells, 0);
    t.top.assign(static_cast<size_t>(grid.nx) * grid.ny, 0);
    t.top_usable = t.top;
    t.side.assign(static_cast<size_t>(grid.nx) * grid.nz, 0);
    t.side_usable = t.side;
  }
  // Three phases (samples up to 1/4, 1/2, all), the volumes counted after each.
  const int64_t ends[3] = {config.samples / 4, config.samples / 2, config.samples};
  WorkspaceVolumes* vols[3] = {&r.reachable, &r.usable, &r.dexterous};
  const double litres = config.voxel * config.voxel * config.voxel * 1000;
  std::atomic<int64_t> done{0};
  const auto t0 = std::chrono::steady_clock::now();
  int64_t begin = 0;
  for (int phase = 0; phase < 3; ++phase) {
    const int64_t end = ends[phase];
    if (end > begin) {
      auto work = [&, begin, end](int t, std::atomic<int64_t>* d) {
        run_blocks(run, tallies[t], begin, end, t, config.threads, d);
      };
      // Every thread that started is joined however this block is left: when the system refuses
      // one, the others finish their blocks (a joinable std::thread would end the process).
      std::vector<std::thread> workers;
      workers.reserve(config.threads);
      const JoinAll join_all{workers};
      const auto start = [&](int t) {
        try {
          workers.emplace_back(work, t, &done);
        } catch (const std::system_error& e) {
          throw InputError("workspace: thread " + std::to_string(t + 1) + " of " + std::to_string(config.threads) +
                           " did not start (" + e.what() + "); use fewer threads");
        }
      };
      for (int t = 1; t < config.threads; ++t) start(t);
      if (config.progress) {
        start(0);
        while (true) {
          const int64_t d = done.load(std::memory_order_relaxed);
          config.progress(d, config.samples);
          if (d >= end) break;
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
      } else {
        work(0, nullptr);
      }
    }
    begin = end;
    // Count the occupied voxels of the union of the threads' grids.
    int64_t counts[3] = {0, 0, 0};
    for (size_t i = 0; i < cells; ++i) {
      uint8_t f = 0;
      for (const Tally& t : tallies) f |= t.flags[i];
      counts[0] += f & 1;
      counts[1] += (f >> 1) & 1;
      counts[2] += (f >> 2) & 1;
    }
    for (int v = 0; v < 3; ++v) {
      double& slot = phase == 0 ? vols[v]->quarter : phase == 1 ? vols[v]->half : vols[v]->all;
      slot = counts[v] * litres;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (config.progress) config.progress(config.samples, config.samples);

  r.grid.assign(cells, 0);
  r.top.assign(tallies[0].top.size(), 0);
  r.top_usable = r.top;
  r.side.assign(tallies[0].side.size(), 0);
  r.side_usable = r.side;
  for (const Tally& t : tallies) {
    for (size_t i = 0; i < cells; ++i) r.grid[i] |= t.flags[i];
    for (size_t i = 0; i < r.top.size(); ++i) {
      r.top[i] += t.top[i];
      r.top_usable[i] += t.top_usable[i];
    }
    for (size_t i = 0; i < r.side.size(); ++i) {
      r.side[i] += t.side[i];
      r.side_usable[i] += t.side_usable[i];
    }
    r.usable_samples += t.usable;
    r.dexterous_samples += t.dexterous;
  }
  // The envelope: per layer, the farthest reached voxel centre from the base's vertical axis.
  r.envelope_z.resize(grid.nz);
  r.envelope_r.assign(grid.nz, std::nan(""));
  for (int iz = 0; iz < grid.nz; ++iz) {
    r.envelope_z[iz] = grid.origin[2] + (iz + 0.5) * config.voxel;
    double best = -1;
    for (int iy = 0; iy < grid.ny; ++iy) {
      const double y = grid.origin[1] + (iy + 0.5) * config.voxel - r.base_W[1];
      for (int ix = 0; ix < grid.nx; ++ix) {
        if (!(r.grid[(static_cast<size_t>(iz) * grid.ny + iy) * grid.nx + ix] & WorkspaceResult::kReached)) continue;
        const double x = grid.origin[0] + (ix + 0.5) * config.voxel - r.base_W[0];
        best = std::max(best, std::sqrt(x * x + y * y));
      }
    }
    if (best >= 0) r.envelope_r[iz] = best;
  }
  // The lesson's IK targets.
  if (config.ik_targets > 0) {
    r.targets = make_ik_targets(chain_in, config.ik_targets, config.seed);
    for (const Vec3& t : r.targets) r.target_below_floor.push_back(t[2] < r.floor_z);
  }
  return r;
}

WorkspaceResult run_workspace(const WorkspaceConfig& config) {
  check_config(config);
  const mj::Arm arm = mj::load_arm(config.model, config.chain);
  WorkspaceResult r = workspace_map(arm.chain, arm.arrays, config);
  r.run = run_info(arm.model_path, arm.chain, RunInfo::Items::kSamples, config.samples, config.seed);
  return r;
}

}  // namespace armkin::experiments
