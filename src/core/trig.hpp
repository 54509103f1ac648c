// Sine and cosine for the FK's fast kernel: one argument reduction, both values, no branches.
//
// The kernel needs sin and cos of every joint angle before its pass over the chain. libm computes
// them one call at a time; this version is straight-line code that the compiler vectorises across
// the joints of a pose. Within |x| <= kSinCosReducedRange it is within one unit in the last place
// of libm's result (and equal to it for most x), except within about 1e-10 rad of the zeros of
// sin and cos, where the absolute error stays below 1e-24 (tests/trig_test.cpp measures both);
// outside that range, and for non-finite x, it returns libm's values.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace armkin {

// The largest |x| for which the three-part pi/2 below reduces exactly: k = round(x * 2/pi) stays
// under 2^20, so k * kPio2Hi and k * kPio2Mid (33 significant bits each) are exact products.
inline constexpr double kSinCosReducedRange = 1e5;

// A bit cast that is not a function call: std::bit_cast would pass GCC vector types by value
// through a function compiled for the baseline ABI.
#if defined(__GNUC__)
#define ARMKIN_BIT_CAST(T, x) __builtin_bit_cast(T, x)
#else
#define ARMKIN_BIT_CAST(T, x) std::bit_cast<T>(x)
#endif

namespace trig_detail {

inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
// pi/2 = kPio2Hi + kPio2Mid + kPio2Lo: the first two hold 33 bits each (the rest zero).
inline constexpr double kPio2Hi = 0x1.921fb544p+0;
inline constexpr double kPio2Mid = 0x1.0b4611a6p-34;
inline constexpr double kPio2Lo = 0x1.3198a2e037073p-69;
// 1.5 * 2^52: adding it rounds to an integer held in the low mantissa bits.
inline constexpr double kRoundMagic = 0x1.8p52;

// Taylor coefficients 1/n! with alternating signs. On |r| <= pi/4 the first omitted terms
// (r^19/19! and r^18/18!) are below 1e-19 and 3e-18, far under the last place of the result.
inline constexpr double kS3 = -1.0 / 6, kS5 = 1.0 / 120, kS7 = -1.0 / 5040, kS9 = 1.0 / 362880,
                        kS11 = -1.0 / 39916800, kS13 = 1.0 / 6227020800,
                        kS15 = -1.0 / 1307674368000, kS17 = 1.0 / 355687428096000;
inline constexpr double kC4 = 1.0 / 24, kC6 = -1.0 / 720, kC8 = 1.0 / 40320,
                        kC10 = -1.0 / 3628800, kC12 = 1.0 / 479001600,
                        kC14 = -1.0 / 87178291200, kC16 = 1.0 / 20922789888000;

}  // namespace trig_detail

// sin(x) and cos(x) with no branch and no libm call, valid for |x| <= kSinCosReducedRange. V is
// double, or a vector of doubles (GCC's vector extension) with U the vector of uint64_t of the
// same width: every lane then gets exactly the double result.
// quarter_turns (per lane) shifts the result to sin and cos of x + quarter_turns * pi/2, exactly:
// the shift is added to the quadrant, so it only swaps and negates, and x + q pi/2 is never
// rounded.
template <class V, class U>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void sin_cos_lanes(const V& x, V& s, V& c, const U& quarter_turns = U{}) {
  using namespace trig_detail;
  // x = k pi/2 + r with |r| <= pi/4; the quadrant is k mod 4, read from the rounded sum's bits.
  const V y = x * kTwoOverPi + kRoundMagic;
  const V k = y - kRoundMagic;
  const U quadrant = ARMKIN_BIT_CAST(U, y) + quarter_turns;
  // x - k kPio2Hi is exact, and so is k kPio2Mid; adding the tail to it first leaves one rounded
  // subtraction (a second one would cost a unit in the last place). Its price is an absolute
  // error of about 1e-26 in r, which only shows in the relative error of sin or cos within about
  // 1e-10 rad of their zeros.
  const V r = (x - k * kPio2Hi) - (k * kPio2Mid + k * kPio2Lo);
  const V z = r * r;
  // Both polynomials in Estrin's form (pairs first, then z^2 and z^4): half the dependent steps of
  // Horner's rule, since the FK kernel waits for these values before its first joint.
  const V z2 = z * z, z4 = z2 * z2;
  const V sin_p = ((kS3 + kS5 * z) + (kS7 + kS9 * z) * z2) + ((kS11 + kS13 * z) + (kS15 + kS17 * z) * z2) * z4;
  // r + (r z) p would round r = -0 to +0; sin(+-0) is r itself.
  const V sin_r = r == 0.0 ? r : r + (r * z) * sin_p;  // sin(+-0) = +-0
  // cos r = 1 - z/2 + z^2 p(z); the rounding error of 1 - z/2 is recovered and added back.
  const V cos_p = ((kC4 + kC6 * z) + (kC8 + kC10 * z) * z2) + ((kC12 + kC14 * z) + kC16 * z2) * z4;
  const V half_z = 0.5 * z;
  const V w = 1.0 - half_z;
  const V cos_r = w + (((1.0 - w) - half_z) + z2 * cos_p);
  // Quadrants 1 and 3 swap the two; 2 and 3 negate the sine, 1 and 2 the cosine.
  // Odd quadrants swap sine and cosine (a select: one blend on AVX2, a masked move on AVX-512F).
  const auto swap = (quadrant & 1) != 0;
  const U s_bits = ARMKIN_BIT_CAST(U, swap ? cos_r : sin_r) ^ ((quadrant & 2) << 62);
  const U c_bits = ARMKIN_BIT_CAST(U, swap ? sin_r : cos_r) ^ (((quadrant + 1) & 2) << 62);
  s = ARMKIN_BIT_CAST(V, s_bits);
  c = ARMKIN_BIT_CAST(V, c_bits);
}

// The batch kernel's sine and cosine (forward_kinematics_end_many): the same reduction and
// quadrant logic, with shorter minimax polynomials on |r| <= pi/4 (fdlibm's __kernel_sin and
// __kernel_cos coefficients, degree 13 and 14, error below 2^-58 relative) instead of the Taylor
// ones, and compiled where multiplies and adds fuse. Not bit-identical to sin_cos_lanes (an ulp
// here and there); tests/trig_test.cpp bounds it against libm.
namespace trig_detail {
inline constexpr double kMS1 = -1.66666666666666324348e-01, kMS2 = 8.33333333332248946124e-03,
                        kMS3 = -1.98412698298579493134e-04, kMS4 = 2.75573137070700676789e-06,
                        kMS5 = -2.50507602534068634195e-08, kMS6 = 1.58969099521155010221e-10;
inline constexpr double kMC1 = 4.16666666666666019037e-02, kMC2 = -1.38888888888741095749e-03,
                        kMC3 = 2.48015872894767294178e-05, kMC4 = -2.75573143513906633035e-07,
                        kMC5 = 2.08757232129817482790e-09, kMC6 = -1.13596475577881948265e-11;

// Every constant of sin_cos_lanes_minimax, each in the 8 lanes of the widest vector.
struct alignas(64) Splat {
  double lane[8];
};
constexpr Splat splat(double v) { return {{v, v, v, v, v, v, v, v}}; }
enum MinimaxConstant {
  kSin6, kSin5, kSin4, kSin3, kSin2, kSin1,  // kMS6 to kMS1
  kCos6, kCos5, kCos4, kCos3, kCos2, kCos1,  // kMC6 to kMC1
  kTwoOverPiC, kRoundMagicC, kPio2HiC, kPio2MidC, kPio2LoC, kHalfC,
  kAbsMaskC,  // all bits but the sign's
  kRangeC,    // kSinCosReducedRange
  kMinimaxConstants
};
inline constexpr Splat kMinimaxSplats[kMinimaxConstants] = {
    splat(kMS6), splat(kMS5), splat(kMS4), splat(kMS3), splat(kMS2), splat(kMS1),
    splat(kMC6), splat(kMC5), splat(kMC4), splat(kMC3), splat(kMC2), splat(kMC1),
    splat(kTwoOverPi), splat(kRoundMagic), splat(kPio2Hi), splat(kPio2Mid), splat(kPio2Lo), splat(0.5),
    splat(std::bit_cast<double>(~(uint64_t{1} << 63))), splat(kSinCosReducedRange)};
// A reference, not a vector by value (a vector returned by value would change the ABI of a
// function compiled for the baseline). GCC's and Clang's vectors alias their element type, and
// each row is aligned for the widest vector.
template <class V>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline const V& load_splat(const Splat* table, MinimaxConstant i) {
  return *reinterpret_cast<const V*>(table[i].lane);
}
// p = the degree-5 polynomial in z whose coefficients are table[top] (of z^5) to table[top + 5],
// by Horner's rule: each coefficient the addend of a multiply-add.
template <class V>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void horner5(const Splat* table, MinimaxConstant top, const V& z, V& p) {
  p = load_splat<V>(table, top);
  for (int i = 1; i <= 5; ++i) p = p * z + load_splat<V>(table, static_cast<MinimaxConstant>(top + i));
}
}  // namespace trig_detail

// `outside` gets (ORs in) all ones in the lanes whose x is outside the reduced range or not
// finite, which the caller then gives libm's values.
template <class V, class U>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void sin_cos_lanes_minimax(const V& x, V& s, V& c, const U& quarter_turns, U& outside) {
  using namespace trig_detail;
  constexpr uint64_t kSign = uint64_t{1} << 63;
  // Every constant is read from the table as an operand of its multiply or add. A constant GCC
  // can see is broadcast into a register first, one more instruction each (a fifth of the AVX2
  // kernel's), since AVX2's 16 registers cannot hold them all; the empty asm hides the table's
  // contents, so each read is a load folded into the instruction that uses it.
  const Splat* t = kMinimaxSplats;
#if defined(__GNUC__)
  asm volatile("" : "+r"(t));
#endif
  const V y = x * load_splat<V>(t, kTwoOverPiC) + load_splat<V>(t, kRoundMagicC);
  const V k = y - load_splat<V>(t, kRoundMagicC);
  const U quadrant = ARMKIN_BIT_CAST(U, y) + quarter_turns;
  const V r = (x - k * load_splat<V>(t, kPio2HiC)) -
              (k * load_splat<V>(t, kPio2MidC) + k * load_splat<V>(t, kPio2LoC));
  const V z = r * r;
  // Horner's rule (the batch kernel runs many angles at once, so its longer chain of dependent
  // steps is hidden).
  V sin_p, cos_p;
  horner5(t, kSin6, z, sin_p);
  horner5(t, kCos6, z, cos_p);
  // |r^3 p| < |r|, so the sum has r's sign; OR-ing r's sign bit in keeps sin(-0) = -0, which
  // r + (-0 z) p alone would round to +0.
  const U sin_r_bits = ARMKIN_BIT_CAST(U, r + (r * z) * sin_p) | (ARMKIN_BIT_CAST(U, r) & kSign);
  const V sin_r = ARMKIN_BIT_CAST(V, sin_r_bits);
  // cos r = 1 - z/2 + z^2 p(z); the rounding error of 1 - z/2 is recovered and added back.
  const V half_z = z * load_splat<V>(t, kHalfC);
  const V w = 1.0 - half_z;
  const V cos_r = w + (((1.0 - w) - half_z) + (z * z) * cos_p);
  // Odd quadrants swap sine and cosine (the mask "even" needs one compare, "odd" two); quadrants
  // 2 and 3 negate the sine, 1 and 2 the cosine: bit 1 of q and of q + 1, moved to the sign bit.
  const auto even = (quadrant & 1) == 0;
  const U s_bits = ARMKIN_BIT_CAST(U, even ? sin_r : cos_r) ^ ((quadrant << 62) & kSign);
  const U c_bits = ARMKIN_BIT_CAST(U, even ? cos_r : sin_r) ^ (((quadrant + 1) << 62) & kSign);
  s = ARMKIN_BIT_CAST(V, s_bits);
  c = ARMKIN_BIT_CAST(V, c_bits);
  const V ax = ARMKIN_BIT_CAST(V, ARMKIN_BIT_CAST(U, x) & ARMKIN_BIT_CAST(U, load_splat<V>(t, kAbsMaskC)));  // |x|
  outside |= ~ARMKIN_BIT_CAST(U, ax <= load_splat<V>(t, kRangeC));  // NaN compares false
}

inline void sin_cos_reduced(double x, double& s, double& c) { sin_cos_lanes<double, uint64_t>(x, s, c); }

inline uint64_t get_lane(uint64_t v, int) { return v; }
template <class U>
inline uint64_t get_lane(const U& v, int l) { return v[l]; }

// Vectors of two and four doubles, and their uint64_t twins, for sin_cos_lanes (GCC and Clang
// vector extensions, which armkin's FK needs).
using Lanes2 = double __attribute__((vector_size(16)));
using Lanes2U = uint64_t __attribute__((vector_size(16)));
using Lanes4 = double __attribute__((vector_size(32)));
using Lanes4U = uint64_t __attribute__((vector_size(32)));

// Whether any lane of x lies outside the reduced range or is not finite: one compare of |x|
// (NaN compares false), then the lanes.
template <class V, class U, int W>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline bool any_lane_outside(const V& x) {
  constexpr uint64_t kAbs = ~(uint64_t{1} << 63);
  const V ax = ARMKIN_BIT_CAST(V, ARMKIN_BIT_CAST(U, x) & kAbs);
  const auto inside = ax <= kSinCosReducedRange;
  if constexpr (W == 1) {
    return !inside;
  } else {
    bool all = true;
    for (int l = 0; l < W; ++l) all = all && inside[l] != 0;
    return !all;
  }
}

// Whether any lane of a mask (sin_cos_lanes_minimax's `outside`) is set.
template <class U, int W>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline bool any_lane_set(const U& mask) {
  bool any = false;
  for (int l = 0; l < W; ++l) any |= mask[l] != 0;
  return any;
}

// libm's values for the angles of x[0, n) outside the reduced range (the rare slow path).
inline void sin_cos_outside(const double* x, int n, double* s, double* c) {
  for (int i = 0; i < n; ++i) {
    if (!(std::fabs(x[i]) <= kSinCosReducedRange)) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
  }
}

// sin and cos of n angles: s[i] = sin(x[i]), c[i] = cos(x[i]).
inline void sin_cos(const double* x, int n, double* s, double* c) {
  int i = 0;
  bool outside = false;
  for (; i + 2 <= n; i += 2) {
    Lanes2 xv, sv, cv;
    std::memcpy(&xv, x + i, sizeof(xv));
    sin_cos_lanes<Lanes2, Lanes2U>(xv, sv, cv);
    std::memcpy(s + i, &sv, sizeof(sv));
    std::memcpy(c + i, &cv, sizeof(cv));
    outside |= any_lane_outside<Lanes2, Lanes2U, 2>(xv);
  }
  for (; i < n; ++i) {
    sin_cos_reduced(x[i], s[i], c[i]);
    outside |= any_lane_outside<double, uint64_t, 1>(x[i]);
  }
  if (outside) sin_cos_outside(x, n, s, c);
}

inline void sin_cos(double x, double& s, double& c) { sin_cos(&x, 1, &s, &c); }

}  // namespace armkin
