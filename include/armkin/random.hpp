// Seeded, reproducible random numbers and joint samples.
//
// The generator is xoshiro256** seeded through splitmix64, and the uniform mapping is armkin's
// own, so the same seed gives the same numbers with any compiler or standard library.
#pragma once

#include <cstdint>

#include "armkin/chain.hpp"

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
  // out[e] = lo[e % period] + span[e % period] * u_e for e in [0, n), u_e uniform in [0, 1) with
  // 52 random bits, drawn from lane e % kLanes. period > 0 must be a multiple of kLanes, n of
  // kLanes too.
  void uniform(const double* lo, const double* span, int period, double* out, size_t n);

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
