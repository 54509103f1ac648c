#include "armkin/random.hpp"

#include <cstring>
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

RngLanes::RngLanes(uint64_t seed) {
  for (int l = 0; l < kLanes; ++l)
    for (int w = 0; w < 4; ++w) s_[w][l] = splitmix64(seed);
}

namespace {
static_assert(RngLanes::kLanes == 8);

// xoshiro256** on eight lanes; x * 5 and x * 9 as shifts and adds (no 64-bit vector multiply
// before AVX-512DQ), which is the same product modulo 2^64. Each step's 64 bits a lane make two
// uniforms of 32 bits (the high half for samples i..i+7, the low half for i+8..i+15): the
// step costs twice the conversion, so this halves the steps for samples that need no more
// resolution (2^-32 of a joint's range). The eight lanes are held in registers of U's width
// (eight lanes in one AVX-512F register, two of four in AVX2, four of two in SSE2): GCC lowered
// a 64-byte vector type in an AVX2 build through the stack, and the draws took more of the
// workspace's time than the FK kernel (42 % against 40 %, perf record). The lanes are
// independent and the conversion exact, so every build gives the same numbers. Inlined into one
// function per build below, so that a caller can force one.
template <class U, class D>
[[gnu::always_inline]] inline void uniform_lanes(uint64_t (*state)[RngLanes::kLanes], const double* lo,
                                                 const double* span, int columns, double* out, size_t stride,
                                                 size_t n) {
  constexpr int kL = RngLanes::kLanes;
  constexpr int kW = sizeof(U) / sizeof(uint64_t);  // lanes a register
  constexpr int kParts = kL / kW;
  static_assert(kL % kW == 0 && sizeof(D) == sizeof(U));
  U s0[kParts], s1[kParts], s2[kParts], s3[kParts];
  for (int k = 0; k < kParts; ++k) {
    std::memcpy(&s0[k], state[0] + k * kW, sizeof(U));
    std::memcpy(&s1[k], state[1] + k * kW, sizeof(U));
    std::memcpy(&s2[k], state[2] + k * kW, sizeof(U));
    std::memcpy(&s3[k], state[3] + k * kW, sizeof(U));
  }
  constexpr uint64_t kMantissa32 = 0x000ffffffff00000ULL;  // mantissa bits 20..51
  constexpr uint64_t kOne = 0x3ff0000000000000ULL;
  for (size_t i = 0; i < n; i += 2 * kL) {
    for (int c = 0; c < columns; ++c) {
      double* row = out + static_cast<size_t>(c) * stride + i;
#pragma GCC unroll 4
      for (int k = 0; k < kParts; ++k) {
        const U m5 = (s1[k] << 2) + s1[k];
        const U r7 = (m5 << 7) | (m5 >> 57);
        const U result = (r7 << 3) + r7;
        const U t = s1[k] << 17;
        s2[k] ^= s0[k];
        s3[k] ^= s1[k];
        s1[k] ^= s2[k];
        s0[k] ^= s3[k];
        s2[k] ^= t;
        s3[k] = (s3[k] << 45) | (s3[k] >> 19);
        // 32 bits at the top of the mantissa of a double in [1, 2), minus 1: exact, no integer
        // conversion.
        const U high = ((result >> 12) & kMantissa32) | kOne;
        const U low = ((result << 20) & kMantissa32) | kOne;
        D uh, ul;
        std::memcpy(&uh, &high, sizeof(D));
        std::memcpy(&ul, &low, sizeof(D));
        const D vh = lo[c] + span[c] * (uh - 1.0);
        const D vl = lo[c] + span[c] * (ul - 1.0);
        std::memcpy(row + k * kW, &vh, sizeof(D));
        std::memcpy(row + kL + k * kW, &vl, sizeof(D));
      }
    }
  }
  for (int k = 0; k < kParts; ++k) {
    std::memcpy(state[0] + k * kW, &s0[k], sizeof(U));
    std::memcpy(state[1] + k * kW, &s1[k], sizeof(U));
    std::memcpy(state[2] + k * kW, &s2[k], sizeof(U));
    std::memcpy(state[3] + k * kW, &s3[k], sizeof(U));
  }
}
using U2 = uint64_t __attribute__((vector_size(16)));
using D2 = double __attribute__((vector_size(16)));
using U4 = uint64_t __attribute__((vector_size(32)));
using D4 = double __attribute__((vector_size(32)));
using U8 = uint64_t __attribute__((vector_size(64)));
using D8 = double __attribute__((vector_size(64)));

using Lanes = uint64_t (*)[RngLanes::kLanes];
void uniform_baseline(Lanes state, const double* lo, const double* span, int columns, double* out, size_t stride,
                      size_t n) {
  uniform_lanes<U2, D2>(state, lo, span, columns, out, stride, n);
}
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void uniform_avx2(Lanes state, const double* lo, const double* span, int columns,
                                                  double* out, size_t stride, size_t n) {
  uniform_lanes<U4, D4>(state, lo, span, columns, out, stride, n);
}
__attribute__((target("avx512f"))) void uniform_avx512(Lanes state, const double* lo, const double* span,
                                                       int columns, double* out, size_t stride, size_t n) {
  uniform_lanes<U8, D8>(state, lo, span, columns, out, stride, n);
}
const bool kHaveAvx2 = __builtin_cpu_supports("avx2");
const bool kHaveAvx512 = __builtin_cpu_supports("avx512f");
#endif
}  // namespace

void RngLanes::uniform_columns(const double* lo, const double* span, int columns, double* out, size_t stride,
                               size_t n) {
  uniform_columns(lo, span, columns, out, stride, n, detail::FkSimd::kAvx512);
}

void RngLanes::uniform_columns(const double* lo, const double* span, int columns, double* out, size_t stride,
                               size_t n, detail::FkSimd simd) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (simd == detail::FkSimd::kAvx512 && kHaveAvx512) return uniform_avx512(s_, lo, span, columns, out, stride, n);
  if (simd != detail::FkSimd::kBaseline && kHaveAvx2) return uniform_avx2(s_, lo, span, columns, out, stride, n);
#endif
  uniform_baseline(s_, lo, span, columns, out, stride, n);
}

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
