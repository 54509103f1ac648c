#include "armkin/voxels.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

#include <unistd.h>  // sysconf: the L2 cache size

#include "armkin/batch.hpp"
#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/random.hpp"

namespace armkin {

namespace {

constexpr int kBlock = 8192;  // samples drawn from one generator: the unit of work and of seeding

}  // namespace

double voxel_reach(const Chain& chain) {
  double radius = 0;
  for (size_t k = 1; k < chain.frames().size(); ++k) radius += norm(chain.frames()[k].F.p);
  radius += norm(chain.tip().p);
  for (int c = 0; c < chain.dof(); ++c) {
    const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
    if (j.type == JointType::kSlide) {
      const Range r = sample_range(chain, c);
      radius += std::max(std::fabs(r.lower - j.qpos0), std::fabs(r.upper - j.qpos0));
    }
  }
  return radius;
}

VoxelGrid voxel_grid(const Chain& chain, double voxel) {
  const Vec3 centre = chain.frames()[0].F.p;
  const double half = voxel_reach(chain) + voxel;  // one spare voxel each side
  const double n = std::ceil(2 * half / voxel);
  VoxelGrid g;
  if (!(n < 1e7)) {  // a per-axis count that would overflow: report it through the memory check
    g.nx = g.ny = g.nz = -1;
    return g;
  }
  g.nx = g.ny = g.nz = static_cast<int>(n);
  for (int i = 0; i < 3; ++i) g.origin[i] = centre[i] - half;
  return g;
}

double voxel_memory_bytes(const VoxelGrid& g, int threads, bool maps) {
  // Three bits per voxel and thread (reached, usable, dexterous), with the maps four of 32-bit counts per
  // thread, and the one-byte-a-voxel grid of the result.
  const double n = g.nx < 0 ? 1e21 : g.cells();
  const double map_bytes = g.nx < 0 || !maps ? 0 : 4.0 * 4 * g.nx * (g.ny + g.nz);
  return threads * (3 * n / 8 + map_bytes) + n;
}

namespace {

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
  Cells cells[2];  // the sub-block being staged, and the one before it, binned after it
};

struct Run {
  const Chain* chain;
  const VoxelSampling* config;
  VoxelGrid grid;
  double voxel, floor_z;
  bool usable, dexterous;
  // No maps and fewer than 2^31 voxels: voxels_of gives each sample's voxel index, and the
  // binning reads one int a sample instead of two and a product (its share of the map's time
  // went from 12.5 % to 9 %).
  bool voxel_index = false;
  // Bin each sub-block one sub-block late, its bitmap words prefetched when its cells are made:
  // only where a thread's reached bitmap outgrows the L2 cache (Zen 3's 512 KB at 5 mm). Where it
  // fits (Zen 5's 1 MB), the late binning and its prefetch cost the workspace a third of its time.
  bool bin_late = false;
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
[[gnu::always_inline]] inline void cells_body(const double* x, const double* y, const double* z, int n,
                                              GridScale s, int32_t* top_at, int32_t* side_at, int32_t* layer) {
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
[[gnu::always_inline]] inline void voxels_body(const double* x, const double* y, const double* z, int n,
                                               GridScale s, int32_t* voxel) {
  for (int i = 0; i < n; ++i) {
    int32_t ix, iy, iz;
    const bool inside = voxel_cell(s, x[i], y[i], z[i], ix, iy, iz);
    voxel[i] = inside ? (iz * s.ny + iy) * s.nx + ix : -1;
  }
}

// The two loops built for each instruction set, picked by Run::simd (which sample_voxels has
// checked against the CPU).
#define ARMKIN_VOXEL_BUILDS(attr, suffix)                                                                         \
  attr void cells_##suffix(const double* x, const double* y, const double* z, int n, GridScale s, int32_t* top_at, \
                           int32_t* side_at, int32_t* layer) {                                                     \
    cells_body(x, y, z, n, s, top_at, side_at, layer);                                                             \
  }                                                                                                                \
  attr void voxels_##suffix(const double* x, const double* y, const double* z, int n, GridScale s, int32_t* voxel) { \
    voxels_body(x, y, z, n, s, voxel);                                                                             \
  }
ARMKIN_VOXEL_BUILDS(, baseline)
#if defined(__x86_64__) && defined(__GNUC__)
#define ARMKIN_VOXEL_X86 1
ARMKIN_VOXEL_BUILDS(__attribute__((target("avx2"))), avx2)
ARMKIN_VOXEL_BUILDS(__attribute__((target("avx512f"))), avx512)
#else
#define ARMKIN_VOXEL_X86 0
#endif
#undef ARMKIN_VOXEL_BUILDS

void cells_of(detail::FkSimd simd, const double* x, const double* y, const double* z, int n, GridScale s,
              int32_t* top_at, int32_t* side_at, int32_t* layer) {
#if ARMKIN_VOXEL_X86
  if (simd == detail::FkSimd::kAvx512) return cells_avx512(x, y, z, n, s, top_at, side_at, layer);
  if (simd == detail::FkSimd::kAvx2) return cells_avx2(x, y, z, n, s, top_at, side_at, layer);
#endif
  cells_baseline(x, y, z, n, s, top_at, side_at, layer);
}

void voxels_of(detail::FkSimd simd, const double* x, const double* y, const double* z, int n, GridScale s,
               int32_t* voxel) {
#if ARMKIN_VOXEL_X86
  if (simd == detail::FkSimd::kAvx512) return voxels_avx512(x, y, z, n, s, voxel);
  if (simd == detail::FkSimd::kAvx2) return voxels_avx2(x, y, z, n, s, voxel);
#endif
  voxels_baseline(x, y, z, n, s, voxel);
}

// The cells (and flags) of the points t.p (and t.R, t.lowest) of n samples into c.
void stage(const Run& run, Tally& t, Cells& c, int n) {
  const VoxelGrid& g = run.grid;
  const double* z = t.p.data() + 2 * kSub;
  const GridScale s{g.origin[0], g.origin[1], g.origin[2], 1 / run.voxel, g.nx, g.ny, g.nz};
  if (run.voxel_index)
    voxels_of(run.config->simd, t.p.data(), t.p.data() + kSub, z, n, s, c.voxel.data());
  else
    cells_of(run.config->simd, t.p.data(), t.p.data() + kSub, z, n, s, c.top_at.data(), run.config->maps ? c.side_at.data() : nullptr,
             c.layer.data());
  if (run.usable || run.dexterous) {
    for (int i = 0; i < n; ++i) {
      uint8_t f = 0;
      if (run.usable && z[i] > run.floor_z && t.lowest[i] > run.floor_z)
        f |= kVoxelUsable;
      if (run.dexterous) {
        const double* Ri = &t.R[9 * static_cast<size_t>(i)];
        const int ax = run.config->axis;
        const double d = Ri[ax] * run.dir_W[0] + Ri[3 + ax] * run.dir_W[1] + Ri[6 + ax] * run.dir_W[2];
        if (d >= run.cos_cone) f |= kVoxelDexterous;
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
      if (f & kVoxelDexterous) {
        dexterous_bits[at >> 6] |= bit;
        ++dexterous;
      }
      if (f & kVoxelUsable) {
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

// Asks for the bitmap words that binning c will write (the voxel index path; the maps' path
// leaves it to the binning).
void prefetch_words(const Run& run, const Tally& t, const Cells& c) {
  if (!run.voxel_index) return;
  const uint64_t* reached = t.bits[0].data();
  const int32_t* voxel = c.voxel.data();
  for (int i = 0; i < c.n; ++i)
    if (voxel[i] >= 0) __builtin_prefetch(reached + (voxel[i] >> 6), 1);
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
  // `first` only to be dropped. With run.bin_late each is binned one sub-block late, its bitmap
  // words prefetched when its cells are made: the draws and the kernel of the next sub-block hide
  // the words' trip from the shared cache (a thread's bitmap is 0.7 MB at 5 mm, beyond Zen 3's
  // 512 KB L2).
  Cells* pending = nullptr;
  for (int s0 = 0; s0 < last; s0 += kSub) {
    rng.uniform_columns(run.lo.data(), run.span.data(), dof, t.q.data(), kSub, kSub, run.config->simd);
    const int a = std::max(first, s0) - s0, n = std::min(last, s0 + kSub) - s0 - a;  // used: [a, a + n)
    if (n <= 0) continue;
    double* p = t.p.data();
    detail::forward_kinematics_end_columns_simd(chain, t.q.data() + a, kSub, n, p, p + kSub, p + 2 * kSub,
                                                run.dexterous ? t.R.data() : nullptr, run.config->simd,
                                                run.usable ? t.lowest.data() : nullptr);
    Cells& c = t.cells[(s0 / kSub) & 1];
    stage(run, t, c, n);
    if (!run.bin_late) {
      binning(run, t, c);
      continue;
    }
    prefetch_words(run, t, c);
    if (pending) binning(run, t, *pending);
    pending = &c;
  }
  if (pending) binning(run, t, *pending);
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
  const VoxelSampling& config = *c.run->config;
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
  const VoxelGrid* grid;
  double voxel;
  Vec3 base_W;
  VoxelCounts* r;
};

void finish_layers(const void* context, BatchWorkspace::Slot&, int z_begin, int z_end) {
  const FinishJob& c = *static_cast<const FinishJob*>(context);
  const VoxelGrid& g = *c.grid;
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
          std::memset(out, kVoxelReached, n);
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

VoxelCounts sample_voxels(const Chain& chain, const VoxelGrid& grid, const VoxelSampling& s) {
  check_thread_count(s.threads);
  if (!detail::fk_simd_available(s.simd)) throw InputError(std::string("this CPU has no ") + detail::to_string(s.simd));
  VoxelCounts r;
  Run run{&chain, &s, grid, s.voxel, s.floor_z, s.usable, s.dexterous};
  run.voxel_index = grid.cells() < 2147483648.0 && !s.maps;
  run.dir_W = s.dir_W;
  run.cos_cone = s.cos_cone;
  for (int c = 0; c < chain.dof(); ++c) {
    const Range range = sample_range(chain, c);
    run.lo.push_back(range.lower);
    run.span.push_back(range.upper - range.lower);
  }
  // The one thread pool (armkin/batch.hpp): when the system refuses a thread, it joins every
  // thread it started and says so in one line. No IK runs on it: no seed tables.
  BatchWorkspace pool(chain, s.threads, 0);
  std::vector<Tally> tallies(s.threads);
  const size_t cells = static_cast<size_t>(grid.nx) * grid.ny * grid.nz;
  const size_t words = (cells + 63) / 64;  // of each bitmap
  // The reached bitmap (the words the prefetch asks for) against L2; sysconf says 0 or -1 where
  // the system does not know: not late.
  const long l2_bytes = sysconf(_SC_LEVEL2_CACHE_SIZE);
  run.bin_late = run.voxel_index && l2_bytes > 0 && words * sizeof(uint64_t) > static_cast<size_t>(l2_bytes);
  for (Tally& t : tallies) {
    t.bits[0].assign(words, 0);
    if (s.usable) t.bits[1].assign(words, 0);
    if (s.dexterous) t.bits[2].assign(words, 0);
    t.top.assign(s.maps ? static_cast<size_t>(grid.nx) * grid.ny : 0, 0);
    t.top_usable.assign(s.usable ? t.top.size() : 0, 0);
    t.side.assign(s.maps ? static_cast<size_t>(grid.nx) * grid.nz : 0, 0);
    t.side_usable.assign(s.usable ? t.side.size() : 0, 0);
    t.q.resize(static_cast<size_t>(kSub) * chain.dof());
    t.p.resize(3 * kSub);
    t.R.resize(s.dexterous ? 9 * kSub : 0);
    t.lowest.resize(s.usable ? kSub : 0);
    for (Cells& c : t.cells) {
      c.side_at.resize(s.maps ? kSub : 0);
      c.layer.resize(run.voxel_index ? 0 : kSub);
      c.voxel.resize(run.voxel_index ? kSub : 0);
      c.top_at.resize(run.voxel_index ? 0 : kSub);
      c.flag.resize(kSub);
    }
  }
  // Three phases (samples up to 1/4, 1/2, all), the voxels counted after each.
  const int64_t ends[3] = {s.samples / 4, s.samples / 2, s.samples};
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
    for (int v = 0; v < 3; ++v) r.voxels[phase][v] = count_union(tallies, v);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (s.progress) s.progress(s.samples, s.samples);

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
  for (int iz = 0; iz < grid.nz; ++iz) r.envelope_z[iz] = grid.origin[2] + (iz + 0.5) * s.voxel;
  const int merge_items = static_cast<int>((tallies[0].bits[0].size() + kMergeWords - 1) / kMergeWords);
  const MergeJob merge{&tallies};
  if (tallies.size() > 1) pool.run(merge_bitmaps, &merge, merge_items, 1);
  const auto plane = [&](int v) { return tallies[0].bits[v].empty() ? nullptr : tallies[0].bits[v].data(); };
  const FinishJob finish{{plane(0), plane(1), plane(2)}, tallies[0].bits[0].size(), &grid, s.voxel,
                         chain.frames()[0].F.p, &r};
  pool.run(finish_layers, &finish, grid.nz, 1);
  return r;
}

}  // namespace armkin
