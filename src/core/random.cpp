#include "armkin/random.hpp"

#include <limits>
#include <numbers>

namespace armkin {

namespace {
uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

Rng::Rng(uint64_t seed) {
  for (auto& s : s_) s = splitmix64(seed);
}

uint64_t Rng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

Range sample_range(const Chain& chain, int c) {
  const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
  if (j.limited) return {j.lower, j.upper};
  if (j.type == JointType::kSlide) return {-kUnlimitedSlide, kUnlimitedSlide};
  return {-std::numbers::pi, std::numbers::pi};
}

Range limit_range(const Chain& chain, int c) {
  const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
  if (j.limited) return {j.lower, j.upper};
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {-inf, inf};
}

void sample_q(const Chain& chain, Rng& rng, double* q) {
  for (int c = 0; c < chain.dof(); ++c) {
    const Range r = sample_range(chain, c);
    q[c] = rng.uniform(r.lower, r.upper);
  }
}

}  // namespace armkin
