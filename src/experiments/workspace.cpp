#include "armkin/experiments/workspace.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/params.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

#include "armkin/batch.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/text.hpp"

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

double grid_bytes(const Grid& g, int threads, bool maps = true) {
  // Three bits per voxel and thread (reached, usable, dexterous), with the maps four of 32-bit counts per
  // thread, and the one-byte-a-voxel grid of the result.
  const double n = g.nx < 0 ? 1e21 : g.cells();
  const double map_bytes = g.nx < 0 || !maps ? 0 : 4.0 * 4 * g.nx * (g.ny + g.nz);
  return threads * (3 * n / 8 + map_bytes) + n;
}

void check_config(const WorkspaceConfig& c) {
  if (!(c.samples >= 1 && c.samples <= 10000000000LL))
    throw ParamError("{samples} " + std::to_string(c.samples) + " is out of range; use 1 to 1e10");
  if (!std::isfinite(c.voxel)) throw ParamError("{voxel} must be a finite number of metres");
  if (!(c.voxel > 0)) throw ParamError("{voxel} " + number_text(c.voxel) + " must be above 0 m");
  // Larger than any arm: a voxel's volume (voxel^3) would overflow long before, and a grid of one
  // cell measures nothing.
  if (c.voxel > kMaxVoxelM)
    throw ParamError("{voxel} " + number_text(c.voxel) + " is too large; use at most " + number_text(kMaxVoxelM) + " m");
  check_threads(c.threads);  // the batches' limit (armkin/batch.hpp), in the parameter's words
  if (c.direction) {
    if (c.axis < 0 || c.axis > 2) throw InputError("unknown end-frame axis; axes: x, y, z");
    for (double v : c.direction_W)
      if (!std::isfinite(v)) throw ParamError("{direction} must be finite");
    // The overflow-safe normalisation that ik uses (armkin/spatial.hpp): 1e-300 and 1e200 are fine.
    Vec3 unit;
    if (!normalized(c.direction_W, unit)) throw ParamError("{direction} must not be the zero vector");
    if (!std::isfinite(c.cone_deg) || !(c.cone_deg > 0 && c.cone_deg <= 180))
      throw ParamError("{cone} " + number_text(c.cone_deg) + " is out of range; use a half-angle in (0, 180] degrees");
  }
}

// A sub-block's binning input: each sample's voxel index (-1 outside the grid) when
// Run::voxel_index, else its map cells and voxel layer (top_at -1 outside the grid; side_at only
// when the maps are counted); and its flags.
struct Cells {
  std::vector<int32_t> top_at, side_at, layer, voxel;
  std::vector<uint8_t> flag;
  int n = 0;  // samples in the sub-block
};

// Per-thread accumulators, and the thread's scratch arrays (allocated once).
// The voxel flags are bitmaps (one bit a voxel, voxel i at bit i % 64 of word i / 64): a grid of
// a byte a voxel was megabytes per thread, and its scattered updates missed the caches.
struct alignas(64) Tally {  // a cache line of its own: the threads write their own tallies only
  std::vector<uint64_t> bits[3];  // reached, usable, dexterous (the last two empty unless checked)
  std::vector<uint32_t> top, top_usable, side, side_usable;
  int64_t usable = 0, dexterous = 0;
  std::vector<double> q, p, R, lowest;  // q: kSub samples in columns; p: their x, y and z columns
  Cells cells;  // the sub-block being binned
};

struct Run {
  const Chain* chain;
  const WorkspaceConfig* config;
  Grid grid;
  double voxel, floor_z;
  bool usable, dexterous;
  // No maps and fewer than 2^31 voxels: voxels_of gives each sample's voxel index, and the
  // binning reads one int a sample instead of two and a product (its share of the map's time
  // went from 12.5 % to 9 %).
  bool voxel_index = false;
  Vec3 dir_W{};  // unit
  double cos_cone = 0;
  std::vector<double> lo{}, span{};  // each coordinate's sampling range
};

// A block's samples are drawn, put through the kernel and binned kSub at a time, so that the
// angles, points and cells stay in the first-level cache (a whole block's angles are 8192 x dof
// doubles). The angles and points are in columns (structure of arrays), the kernel's lanes: no
// transposes. kSub is a multiple of RngLanes' 16 samples a step, so the draws are the block's
// numbers in order, as if drawn at once.
constexpr int kSub = 256;
static_assert(kBlock % kSub == 0 && kSub % (2 * RngLanes::kLanes) == 0);

// What the cells are made from: the grid's origin, 1 / voxel, and its counts (a copy, so that
// the loops' int stores cannot alias them).
struct GridScale {
  double ox, oy, oz, inv;
  int nx, ny, nz;
};

// A point's voxel (ix, iy, iz): (p - origin) / voxel truncated, which is its floor where it is
// >= 0; false (and the voxel 0) for a point below 0 or at or beyond the grid's count on an axis
// (only a non-finite one). Branch-free, inlined into each clone below so that their loops
// vectorise; a clone per instruction set (integer results: every build gives the same cells).
[[gnu::always_inline]] inline bool voxel_cell(const GridScale& s, double x, double y, double z, int32_t& ix,
                                              int32_t& iy, int32_t& iz) {
  const double tx = (x - s.ox) * s.inv, ty = (y - s.oy) * s.inv, tz = (z - s.oz) * s.inv;
  const bool inside = (tx >= 0) & (ty >= 0) & (tz >= 0) & (tx < s.nx) & (ty < s.ny) & (tz < s.nz);
  ix = inside ? static_cast<int32_t>(tx) : 0;
  iy = inside ? static_cast<int32_t>(ty) : 0;
  iz = inside ? static_cast<int32_t>(tz) : 0;
  return inside;
}

// The map cells and voxel layers of n points: top_at -1 outside the grid; side_at (the side
// map's cell) only when it is not null: when the maps are counted (the null test is the same for
// every point: the loop is unswitched).
__attribute__((target_clones("avx512f", "avx2", "default"))) void cells_of(const double* x, const double* y,
                                                                             const double* z, int n, GridScale s,
                                                                             int32_t* top_at, int32_t* side_at,
                                                                             int32_t* layer) {
  for (int i = 0; i < n; ++i) {
    int32_t ix, iy, iz;
    const bool inside = voxel_cell(s, x[i], y[i], z[i], ix, iy, iz);
    top_at[i] = inside ? iy * s.nx + ix : -1;
    if (side_at) side_at[i] = iz * s.nx + ix;
    layer[i] = iz;
  }
}

// The voxel indices of n points, (iz * ny + iy) * nx + ix or -1 outside, for Run::voxel_index (a
// loop of its own: one writing either form behind a test was not vectorised).
__attribute__((target_clones("avx512f", "avx2", "default"))) void voxels_of(const double* x, const double* y,
                                                                              const double* z, int n, GridScale s,
                                                                              int32_t* voxel) {
  for (int i = 0; i < n; ++i) {
    int32_t ix, iy, iz;
    const bool inside = voxel_cell(s, x[i], y[i], z[i], ix, iy, iz);
    voxel[i] = inside ? (iz * s.ny + iy) * s.nx + ix : -1;
  }
}

// The cells (and flags) of the points t.p (and t.R, t.lowest) of n samples into c.
void stage(const Run& run, Tally& t, Cells& c, int n) {
  const Grid& g = run.grid;
  const double* z = t.p.data() + 2 * kSub;
  const GridScale s{g.origin[0], g.origin[1], g.origin[2], 1 / run.voxel, g.nx, g.ny, g.nz};
  if (run.voxel_index)
    voxels_of(t.p.data(), t.p.data() + kSub, z, n, s, c.voxel.data());
  else
    cells_of(t.p.data(), t.p.data() + kSub, z, n, s, c.top_at.data(), run.config->maps ? c.side_at.data() : nullptr,
             c.layer.data());
  if (run.usable || run.dexterous) {
    for (int i = 0; i < n; ++i) {
      uint8_t f = 0;
      if (run.usable && z[i] > run.floor_z && t.lowest[i] > run.floor_z)
        f |= WorkspaceResult::kUsable;
      if (run.dexterous) {
        const double* Ri = &t.R[9 * static_cast<size_t>(i)];
        const int ax = run.config->axis;
        const double d = Ri[ax] * run.dir_W[0] + Ri[3 + ax] * run.dir_W[1] + Ri[6 + ax] * run.dir_W[2];
        if (d >= run.cos_cone) f |= WorkspaceResult::kDexterous;
      }
      c.flag[i] = f;
    }
  }
  c.n = n;
}

// The bitmap and map updates of c's samples (kFlags: and the usable and dexterous ones; kMaps:
// and the projection maps' counts; kVoxelIndex: c's cells are voxel indices).
template <bool kFlags, bool kMaps, bool kVoxelIndex>
void bin(const Run& run, Tally& t, Cells& c) {
  const int64_t plane = static_cast<int64_t>(run.grid.nx) * run.grid.ny;
  uint64_t *reached = t.bits[0].data(), *usable_bits = t.bits[1].data(), *dexterous_bits = t.bits[2].data();
  uint32_t *top = t.top.data(), *side = t.side.data(), *top_u = t.top_usable.data(), *side_u = t.side_usable.data();
  const int32_t* top_at = c.top_at.data();
  const int32_t* side_at = c.side_at.data();
  const int32_t* layer = c.layer.data();
  const int32_t* voxel = c.voxel.data();
  const int n = c.n;
  int64_t usable = 0, dexterous = 0;
  for (int i = 0; i < n; ++i) {
    int64_t at;
    if constexpr (kVoxelIndex) {
      if (voxel[i] < 0) continue;
      at = voxel[i];
    } else {
      if (top_at[i] < 0) continue;
      at = layer[i] * plane + top_at[i];
    }
    const uint64_t bit = uint64_t{1} << (at & 63);
    reached[at >> 6] |= bit;
    if constexpr (kMaps) {
      ++top[top_at[i]];
      ++side[side_at[i]];
    }
    if constexpr (kFlags) {
      const uint8_t f = c.flag[i];
      if (f & WorkspaceResult::kDexterous) {
        dexterous_bits[at >> 6] |= bit;
        ++dexterous;
      }
      if (f & WorkspaceResult::kUsable) {
        usable_bits[at >> 6] |= bit;
        ++usable;
        if constexpr (kMaps) {
          ++top_u[top_at[i]];
          ++side_u[side_at[i]];
        }
      }
    }
  }
  t.usable += usable;
  t.dexterous += dexterous;
}

// Samples [lo, hi) of block b into t (lo, hi within the block): block b's samples come from an
// RngLanes seeded from (seed, b), so every sample is the same whichever thread draws it, and the
// map the same for any thread count (the tallies are sums and unions).
void run_block(const Run& run, Tally& t, int64_t b, int64_t lo, int64_t hi) {
  const Chain& chain = *run.chain;
  const int dof = chain.dof();
  RngLanes rng(run.config->seed * 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(b) * 0xbf58476d1ce4e5b9ULL + 1);
  const int first = static_cast<int>(lo - b * kBlock), last = static_cast<int>(hi - b * kBlock);
  const bool flags = run.usable || run.dexterous, maps = run.config->maps;
  const auto binning = run.voxel_index ? (flags ? bin<true, false, true> : bin<false, false, true>)
                                 : (flags ? (maps ? bin<true, true, false> : bin<true, false, false>)
                                          : (maps ? bin<false, true, false> : bin<false, false, false>));
  // Every sub-block from the block's start is drawn (the stream's order), the ones before
  // `first` only to be dropped.
  for (int s0 = 0; s0 < last; s0 += kSub) {
    rng.uniform_columns(run.lo.data(), run.span.data(), dof, t.q.data(), kSub, kSub);
    const int a = std::max(first, s0) - s0, n = std::min(last, s0 + kSub) - s0 - a;  // used: [a, a + n)
    if (n <= 0) continue;
    double* p = t.p.data();
    forward_kinematics_end_columns(chain, t.q.data() + a, kSub, n, p, p + kSub, p + 2 * kSub,
                                   run.dexterous ? t.R.data() : nullptr, run.usable ? t.lowest.data() : nullptr);
    stage(run, t, t.cells, n);
    binning(run, t, t.cells);
  }
}

// One phase's samples [begin, end) as a pool job over its blocks: item k is block b0 + k.
struct PhaseJob {
  const Run* run;
  std::vector<Tally>* tallies;
  int64_t begin, end, b0;
  std::atomic<int64_t>* done;  // samples binned so far, for the progress
};

void phase_job(const void* context, BatchWorkspace::Slot& slot, int k_begin, int k_end) {
  const PhaseJob& c = *static_cast<const PhaseJob*>(context);
  Tally& t = (*c.tallies)[slot.index];
  const WorkspaceConfig& config = *c.run->config;
  for (int k = k_begin; k < k_end; ++k) {
    const int64_t b = c.b0 + k;
    const int64_t lo = std::max(c.begin, b * kBlock), hi = std::min(c.end, (b + 1) * kBlock);
    run_block(*c.run, t, b, lo, hi);
    const int64_t d = c.done->fetch_add(hi - lo, std::memory_order_relaxed) + (hi - lo);
    // The progress callback is called from the calling thread only (slot 0), as promised.
    if (slot.index == 0 && config.progress) config.progress(d, config.samples);
  }
}

// The occupied voxels of the union of the threads' bitmaps v, a word at a time (the popcnt
// instruction where the CPU has it: std::popcount is a library call in a baseline x86-64 build).
__attribute__((target_clones("popcnt", "default"))) int64_t count_union(const std::vector<Tally>& tallies, int v) {
  int64_t count = 0;
  const size_t words = tallies[0].bits[v].size();
  for (size_t w = 0; w < words; ++w) {
    uint64_t x = 0;
    for (const Tally& t : tallies) x |= t.bits[v][w];
    count += std::popcount(x);
  }
  return count;
}

// The threads' bitmaps ORed into the first thread's, a pool job over ranges of kMergeWords words.
constexpr int kMergeWords = 4096;
struct MergeJob {
  std::vector<Tally>* tallies;
};
void merge_bitmaps(const void* context, BatchWorkspace::Slot&, int k_begin, int k_end) {
  std::vector<Tally>& tallies = *static_cast<const MergeJob*>(context)->tallies;
  for (int v = 0; v < 3; ++v) {
    std::vector<uint64_t>& into = tallies[0].bits[v];
    const size_t end = std::min(into.size(), static_cast<size_t>(k_end) * kMergeWords);
    for (size_t t = 1; t < tallies.size(); ++t)
      for (size_t w = static_cast<size_t>(k_begin) * kMergeWords; w < end; ++w) into[w] |= tallies[t].bits[v][w];
  }
}

// Byte j of kSpread[b] is bit j of b: eight voxels' flags from eight bits at once (stored as a
// little-endian word, so byte j lands on voxel j).
static_assert(std::endian::native == std::endian::little);
constexpr auto kSpread = [] {
  std::array<uint64_t, 256> t{};
  for (int b = 0; b < 256; ++b)
    for (int j = 0; j < 8; ++j) t[b] |= static_cast<uint64_t>((b >> j) & 1) << (8 * j);
  return t;
}();

// The 64 bits of a bitmap of `words` words (or none) from bit `at` on; bits past its end are 0.
inline uint64_t bits64(const uint64_t* bits, size_t words, int64_t at) {
  if (bits == nullptr) return 0;
  const size_t w = static_cast<size_t>(at >> 6);
  const int o = static_cast<int>(at & 63);
  uint64_t v = bits[w] >> o;
  if (o != 0 && w + 1 < words) v |= bits[w + 1] << (64 - o);
  return v;
}

// The result's byte grid (zeroed before) and reach envelope from the merged bitmaps, a pool job
// over the grid's layers: each item writes its own layer's bytes and envelope entry. A row is read
// 64 voxels at a time: a run of empty voxels is left as it is, a run of merely reached ones is one
// memset, any other a byte per voxel from kSpread. |x| is largest at a row's first or last reached voxel, so only
// those two are measured.
struct FinishJob {
  const uint64_t* bits[3];  // reached, usable, dexterous (null: not checked)
  size_t words;
  const Grid* grid;
  double voxel;
  Vec3 base_W;
  WorkspaceResult* r;
};

void finish_layers(const void* context, BatchWorkspace::Slot&, int z_begin, int z_end) {
  const FinishJob& c = *static_cast<const FinishJob*>(context);
  const Grid& g = *c.grid;
  uint8_t* grid = c.r->grid.data();
  for (int iz = z_begin; iz < z_end; ++iz) {
    double best = -1;
    for (int iy = 0; iy < g.ny; ++iy) {
      const int64_t a = (static_cast<int64_t>(iz) * g.ny + iy) * g.nx;  // the row's first bit
      int first = -1, last = -1;
      for (int ix = 0; ix < g.nx; ix += 64) {
        const int n = std::min(64, g.nx - ix);
        const uint64_t mask = n == 64 ? ~uint64_t{0} : (uint64_t{1} << n) - 1;
        const uint64_t reached = bits64(c.bits[0], c.words, a + ix) & mask;
        const uint64_t usable = bits64(c.bits[1], c.words, a + ix) & reached;
        const uint64_t dexterous = bits64(c.bits[2], c.words, a + ix) & reached;
        uint8_t* out = grid + a + ix;
        if (reached == 0) continue;
        if (first < 0) first = ix + std::countr_zero(reached);
        last = ix + 63 - std::countl_zero(reached);
        if (reached == mask && usable == 0 && dexterous == 0) {
          std::memset(out, WorkspaceResult::kReached, n);
          continue;
        }
        for (int j = 0; j < n; j += 8) {
          const uint64_t bytes = kSpread[(reached >> j) & 0xff] | kSpread[(usable >> j) & 0xff] << 1 |
                                 kSpread[(dexterous >> j) & 0xff] << 2;
          std::memcpy(out + j, &bytes, std::min(8, n - j));  // little-endian: byte k is voxel ix + j + k
        }
      }
      if (first < 0) continue;
      const double y = g.origin[1] + (iy + 0.5) * c.voxel - c.base_W[1];
      for (int ix : {first, last}) {
        const double x = g.origin[0] + (ix + 0.5) * c.voxel - c.base_W[0];
        best = std::max(best, std::sqrt(x * x + y * y));
      }
    }
    if (best >= 0) c.r->envelope_r[iz] = best;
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
    throw ParamError("{usable} needs a floor geom '" + config.floor + "' on the world body; named geoms: " +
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

  const double reach = reach_bounds(chain).radius;
  const double largest = reach / (1 / kMaxVoxelPerReach);  // divided, not times 0.1: 0.1 m / 10 is 0.01 m
  if (config.voxel > largest)
    throw ParamError("{voxel} " + number_text(config.voxel) + " m is more than a tenth of the arm's reach (" +
                     number_text(reach) + " m), too coarse to measure a volume; use at most " +
                     number_text(largest) + " m");
  const Grid grid = make_grid(chain, config.voxel);
  const double bytes = grid_bytes(grid, config.threads, config.maps);
  const MemoryRequest grids(bytes, "{voxel} " + number_text(config.voxel) + " m is too small: its grids need",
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

  Run run{&chain, &config, grid, config.voxel, r.floor_z, config.usable, config.direction};
  run.voxel_index = grid.cells() < 2147483648.0 && !config.maps;
  if (config.direction) {
    normalized(config.direction_W, run.dir_W);  // nonzero and finite: check_config
    run.cos_cone = std::cos(config.cone_deg * M_PI / 180);
  }
  for (int c = 0; c < chain.dof(); ++c) {
    const Range range = sample_range(chain, c);
    run.lo.push_back(range.lower);
    run.span.push_back(range.upper - range.lower);
  }
  // The one thread pool (armkin/batch.hpp): when the system refuses a thread, it joins every
  // thread it started and says so in one line. No IK runs on it: no seed tables.
  BatchWorkspace pool(chain, config.threads, 0);
  std::vector<Tally> tallies(config.threads);
  const size_t cells = static_cast<size_t>(grid.nx) * grid.ny * grid.nz;
  for (Tally& t : tallies) {
    const size_t words = (cells + 63) / 64;
    t.bits[0].assign(words, 0);
    if (config.usable) t.bits[1].assign(words, 0);
    if (config.direction) t.bits[2].assign(words, 0);
    t.top.assign(config.maps ? static_cast<size_t>(grid.nx) * grid.ny : 0, 0);
    t.top_usable.assign(config.usable ? t.top.size() : 0, 0);
    t.side.assign(config.maps ? static_cast<size_t>(grid.nx) * grid.nz : 0, 0);
    t.side_usable.assign(config.usable ? t.side.size() : 0, 0);
    t.q.resize(static_cast<size_t>(kSub) * chain.dof());
    t.p.resize(3 * kSub);
    t.R.resize(config.direction ? 9 * kSub : 0);
    t.lowest.resize(config.usable ? kSub : 0);
    Cells& c = t.cells;
    c.side_at.resize(config.maps ? kSub : 0);
    c.layer.resize(run.voxel_index ? 0 : kSub);
    c.voxel.resize(run.voxel_index ? kSub : 0);
    c.top_at.resize(run.voxel_index ? 0 : kSub);
    c.flag.resize(kSub);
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
      const int64_t b0 = begin / kBlock, b1 = (end + kBlock - 1) / kBlock;
      const PhaseJob job{&run, &tallies, begin, end, b0, &done};
      // Blocks one at a time: each is thousands of samples, so the pool's counter is touched rarely.
      pool.run(phase_job, &job, static_cast<int>(b1 - b0), 1);
    }
    begin = end;
    for (int v = 0; v < 3; ++v) {
      double& slot = phase == 0 ? vols[v]->quarter : phase == 1 ? vols[v]->half : vols[v]->all;
      const double voxels = static_cast<double>(count_union(tallies, v));
      slot = voxels * litres;
      if (phase == 2) vols[v]->voxels = voxels;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (config.progress) config.progress(config.samples, config.samples);

  r.grid.assign(cells, 0);  // the reached voxels' bytes are written below
  // The maps (when counted): the usable ones zero when the floor was not checked.
  r.top.assign(tallies[0].top.size(), 0);
  r.top_usable = r.top;
  r.side.assign(tallies[0].side.size(), 0);
  r.side_usable = r.side;
  for (const Tally& t : tallies) {
    for (size_t i = 0; i < r.top.size(); ++i) r.top[i] += t.top[i];
    for (size_t i = 0; i < r.side.size(); ++i) r.side[i] += t.side[i];
    for (size_t i = 0; i < t.top_usable.size(); ++i) r.top_usable[i] += t.top_usable[i];
    for (size_t i = 0; i < t.side_usable.size(); ++i) r.side_usable[i] += t.side_usable[i];
    r.usable_samples += t.usable;
    r.dexterous_samples += t.dexterous;
  }
  // The byte grid and the envelope (per layer, the farthest reached voxel centre from the base's
  // vertical axis), on the pool.
  r.envelope_z.resize(grid.nz);
  r.envelope_r.assign(grid.nz, std::nan(""));
  for (int iz = 0; iz < grid.nz; ++iz) r.envelope_z[iz] = grid.origin[2] + (iz + 0.5) * config.voxel;
  const int merge_items = static_cast<int>((tallies[0].bits[0].size() + kMergeWords - 1) / kMergeWords);
  const MergeJob merge{&tallies};
  if (tallies.size() > 1) pool.run(merge_bitmaps, &merge, merge_items, 1);
  const auto plane = [&](int v) { return tallies[0].bits[v].empty() ? nullptr : tallies[0].bits[v].data(); };
  const FinishJob finish{{plane(0), plane(1), plane(2)}, tallies[0].bits[0].size(), &grid, config.voxel, r.base_W, &r};
  pool.run(finish_layers, &finish, grid.nz, 1);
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

const ExperimentParams& workspace_params() {
  static const ExperimentParams d{
      "workspace",
      "reachable, usable and dexterous volumes from sampled joint space",
      {{"samples", ArgKind::kInt, "100000000", "", 1, static_cast<double>(kMaxWorkspaceSamples), {},
        "joint-space samples, 1 to 1e10 (100000000 or 1e8)"},
       {"voxel", ArgKind::kReal, "0.005", "m", 0, 0, {}, "voxel edge, m"},
       {"usable", ArgKind::kFlag, "", "", 0, 0, {}, "also the usable volume: tool above the floor, no arm geom below it"},
       {"direction", ArgKind::kDirection, "", "", 0, 0, {},
        "also the dexterous volume: end-frame AXIS:DX,DY,DZ (axis x, y or z)", "", true},
       {"cone", ArgKind::kReal, "10", "deg", 0, 0, {}, "half-angle of the --direction cone, degrees, in (0, 180]"},
       {"threads", ArgKind::kInt, "2", "", 1, kMaxThreads, {}, "threads"},
       {"timing", ArgKind::kFlag, "", "", 0, 0, {}, "add the wall-clock seconds to --json and the table (not deterministic)"},
       {"seed", ArgKind::kSeed, "1", "", 0, 0, {}, "random seed"}}};
  return d;
}

namespace {
// 100000000 or 1e8: a whole number of samples in [1, 1e10].
int64_t parse_samples(const std::string& text) {
  size_t used = 0;
  double v = std::nan("");
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v))
    throw ParamError("{samples} takes a count such as 100000000 or 1e8, got " + quoted(text));
  if (v != std::floor(v)) throw ParamError("{samples} " + text + " is not a whole number");
  if (!(std::fabs(v) < 1e18))  // beyond what check_count can print as a whole number
    throw ParamError("{samples} must be from 1 to " + std::to_string(kMaxWorkspaceSamples) + ", got " + text);
  check_count("{samples}", static_cast<long long>(v), kMaxWorkspaceSamples);
  return static_cast<int64_t>(v);
}
}  // namespace

WorkspaceConfig workspace_config(const Args& args) {
  WorkspaceConfig c = chain_config<WorkspaceConfig>(args);
  c.samples = parse_samples(args.text("samples"));
  c.voxel = args.number("voxel");  // NaN reaches the experiment's own check and words
  c.usable = args.flag("usable");
  c.seed = args.seed("seed");
  c.threads = static_cast<int>(args.integer("threads"));
  const double cone = args.number("cone");
  if (!std::isfinite(cone) || !(cone > 0 && cone <= 180))
    throw ParamError("{cone} " + number_text(cone) + " is out of range; use a half-angle in (0, 180] degrees");
  if (args.given("direction")) {
    const IkDirection d = args.direction("direction");
    c.direction = true;
    c.axis = d.axis;
    c.direction_W = d.direction_W;
    c.cone_deg = cone;
  } else if (args.given("cone")) {
    throw ParamError("{cone} needs {direction} AXIS:DX,DY,DZ");
  }
  return c;
}

nlohmann::json run_workspace_json(const Args& args) {
  return to_json(run_workspace(workspace_config(args)), args.flag("timing"));
}

}  // namespace armkin::experiments
