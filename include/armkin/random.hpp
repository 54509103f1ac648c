// Seeded, reproducible random numbers and joint samples.
//
// The generator is xoshiro256** seeded through splitmix64, and the uniform mapping is armkin's
// own, so the same seed gives the same numbers with any compiler or standard library.
#pragma once

#include <cstdint>

#include "armkin/chain.hpp"
#include "armkin/simd.hpp"

namespace armkin {

class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next();
  double uniform();                          // [0, 1), 53 random bits
  double uniform(double lo, double hi);      // [lo, hi)

 private:
  uint64_t s_[4];
};

// kLanes independent xoshiro256** streams stepped together (one SIMD lane each), for bulk draws:
// the workspace's samples. Lane l is seeded through splitmix64 from the seed, lane after lane, so
// the same seed gives the same numbers with any compiler, standard library or instruction set.
// Its numbers are not Rng's.
class RngLanes {
 public:
  static constexpr int kLanes = 8;
  explicit RngLanes(uint64_t seed);
  // Samples in columns: out[c * stride + i] = lo[c] + span[c] * u for c in [0, columns) and i in
  // [0, n), u uniform in [0, 1) with 32 random bits (2^-32 of the range). n must be a multiple
  // of 2 * kLanes: each step gives samples i..i + 15 of one column, column after column. Drawing
  // n samples in two calls gives the same numbers as in one.
  void uniform_columns(const double* lo, const double* span, int columns, double* out, size_t stride, size_t n);
  // The same with the given build (the same numbers in every build; a build the CPU lacks runs
  // the widest it has below it).
  void uniform_columns(const double* lo, const double* span, int columns, double* out, size_t stride, size_t n,
                       detail::FkSimd simd);

 private:
  alignas(64) uint64_t s_[4][kLanes];
};

// Range used to sample an unlimited joint: a hinge turns through [-pi, pi] rad, a slide moves
// through [-kUnlimitedSlide, kUnlimitedSlide] m.
inline constexpr double kUnlimitedSlide = 0.1;

struct Range {
  double lower, upper;
};

// The sampling range of chain coordinate c: jnt_range when limited, else the default above.
Range sample_range(const Chain& chain, int c);

// The hard limits of chain coordinate c: jnt_range when limited, else +-infinity.
Range limit_range(const Chain& chain, int c);

// q[c] uniform within sample_range(chain, c), for every coordinate.
void sample_q(const Chain& chain, Rng& rng, double* q);

}  // namespace armkin
