// Deterministic elementary functions for sins::Fixed, in integer arithmetic only.
//
// Every function works on magnitudes held in unsigned 64-bit words with 64 (or 62/63) fraction
// bits and multiplies them exactly into 128 bits (detail::wide_mul: the compiler's 128-bit type or
// the portable two-word U128, bit-identical). The result is rounded once into the caller's format.
// The internal error is a few units of 2^-64 and the polynomial degrees follow the format, so
// every function stays within 2 LSB of the true value (measured against MPFR for Q15.16, Q3.28,
// Q31.32, Q15.48 and Q3.60: at most 0.67 LSB, see docs/math-accuracy.md); sqrt and rsqrt are
// correctly rounded to nearest.
//
// Formats and domains (F = FracBits, D = storage digits: 31 for int32, 63 for int64):
//   sqrt(x)     any format. x >= 0; x < 0 raises FixedStatus::invalid and gives 0.
//   rsqrt(x)    any format. x > 0; x == 0 raises divide_by_zero and gives max() (saturate) or 0
//               (wrap); x < 0 raises invalid and gives 0. A result above max() raises overflow and
//               gives max() (saturate) or 0 (wrap).
//   sin, cos, sincos  F <= D - 1 (the format holds 1). All representable x: the reduction by pi/2
//               is exact enough for every 64-bit raw value.
//   asin(x)     F <= D - 1 (the format holds pi/2 when it holds 1). |x| <= 1; |x| > 1 raises
//               invalid and gives asin(+-1) = +-pi/2.
//   atan2(y, x) F <= D - 2 (the format holds pi). All inputs; atan2(0, 0) = 0, atan2(0, x<0) = +pi.
//   sin_x_over_x(x_sq), one_minus_cos_x_over_x_sq(x_sq)  F <= D - 1, branch-free, within 2 LSB for
//               0 <= x_sq <= 0.01 rad^2; see their comments for larger arguments.
// No function has undefined behaviour for any input. In a constant expression a raised status flag
// is a compile error (fixed.hpp).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sins/math/common.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins/scalar/wide_int.hpp"

namespace sins::math {

// Fixed-point formats that can hold +-1 (sin, cos, asin, rotation coefficients).
template <class T>
concept FixedHoldsOne = FixedPoint<T> &&
    (T::frac_bits <= std::numeric_limits<typename T::storage_type>::digits - 1);

// Fixed-point formats that can hold +-pi (atan2).
template <class T>
concept FixedHoldsPi = FixedPoint<T> &&
    (T::frac_bits <= std::numeric_limits<typename T::storage_type>::digits - 2);

namespace fixed_detail {

using u64 = std::uint64_t;

// 128 bits as two words, value hi * 2^64 + lo; unsigned or two's complement as stated.
struct Wide {
  u64 hi = 0;
  u64 lo = 0;
};

[[nodiscard]] constexpr u64 high_word(sins::detail::U128 p) {
  return p.hi;
}
#if SINS_HAVE_NATIVE_INT128
[[nodiscard]] constexpr u64 high_word(sins::detail::NativeU128 p) {
  return static_cast<u64>(p >> 64U);
}
#endif

// Exact a * b. W selects the 128-bit implementation (native or portable); both give these bits.
template <class W>
[[nodiscard]] constexpr Wide mul_full(u64 a, u64 b) {
  const W p = sins::detail::wide_mul<W>(a, b);
  return {high_word(p), static_cast<u64>(sins::detail::low_word(p))};
}

// round(a * b / 2^64), half up. Cannot overflow: a * b <= (2^64 - 1)^2.
template <class W>
[[nodiscard]] constexpr u64 mul_hi_round(u64 a, u64 b) {
  const Wide p = mul_full<W>(a, b);
  return p.hi + (p.lo >> 63U);
}

[[nodiscard]] constexpr Wide add(Wide a, Wide b) {
  const u64 lo = a.lo + b.lo;
  return {a.hi + b.hi + (lo < a.lo ? 1U : 0U), lo};
}

[[nodiscard]] constexpr Wide sub(Wide a, Wide b) {
  return {a.hi - b.hi - (a.lo < b.lo ? 1U : 0U), a.lo - b.lo};
}

[[nodiscard]] constexpr bool is_negative(Wide a) {
  return (a.hi >> 63U) != 0U;
}

[[nodiscard]] constexpr Wide negate(Wide a) {
  return sub(Wide{}, a);
}

[[nodiscard]] constexpr bool less(Wide a, Wide b) {
  return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
}

// m * 2^s modulo 2^128, 0 <= s < 128.
[[nodiscard]] constexpr Wide shl(Wide m, unsigned s) {
  if (s == 0U) {
    return m;
  }
  if (s >= 64U) {
    return {m.lo << (s - 64U), 0U};
  }
  return {(m.hi << s) | (m.lo >> (64U - s)), m.lo << s};
}

// floor(m / 2^s) of an unsigned m, 0 <= s < 128.
[[nodiscard]] constexpr Wide shr(Wide m, unsigned s) {
  if (s == 0U) {
    return m;
  }
  if (s >= 64U) {
    return {0U, m.hi >> (s - 64U)};
  }
  return {m.hi >> s, (m.lo >> s) | (m.hi << (64U - s))};
}

// floor(m / 2^s) of a two's-complement m (arithmetic shift), 0 <= s < 128.
[[nodiscard]] constexpr Wide sar(Wide m, unsigned s) {
  if (!is_negative(m)) {
    return shr(m, s);
  }
  const Wide flipped = shr(Wide{~m.hi, ~m.lo}, s);
  return {~flipped.hi, ~flipped.lo};
}

// round(m / 2^s), half up, 1 <= s < 128, for results below 2^64.
[[nodiscard]] constexpr u64 round_shift(Wide m, unsigned s) {
  return shr(m, s).lo + (shr(m, s - 1U).lo & 1U);
}

// round(v / 2^s), half up, for any s >= 0.
[[nodiscard]] constexpr u64 round_shift(u64 v, unsigned s) {
  if (s == 0U) {
    return v;
  }
  if (s > 64U) {
    return 0U;
  }
  if (s == 64U) {
    return v >> 63U;
  }
  return (v >> s) + ((v >> (s - 1U)) & 1U);
}

[[nodiscard]] constexpr int leading_zeros(Wide m) {
  return m.hi != 0U ? std::countl_zero(m.hi) : 64 + std::countl_zero(m.lo);
}

// |v| * (s / 2^64) signed: the two's-complement Wide of +-v.
[[nodiscard]] constexpr Wide signed_wide(u64 magnitude, bool negative) {
  const Wide w{0U, magnitude};
  return negative ? negate(w) : w;
}

// Signed raw value of T for an unsigned magnitude that fits.
template <FixedPoint T>
[[nodiscard]] constexpr T from_magnitude(u64 magnitude, bool negative) {
  using S = typename T::storage_type;
  using U = sins::detail::UnsignedOf<S>;
  const U m = static_cast<U>(magnitude);
  return T::from_raw(static_cast<S>(negative ? static_cast<U>(U{0} - m) : m));
}

// T rounded from a magnitude in units of 2^-64 held in a Wide (integer part in hi).
template <FixedPoint T>
[[nodiscard]] constexpr T from_q64(Wide magnitude, bool negative) {
  return from_magnitude<T>(round_shift(magnitude, static_cast<unsigned>(64 - T::frac_bits)),
                           negative);
}

// Smallest count whose truncation bound (in -log2, floor, table index = count - first) reaches
// `needed_bits`.
template <std::size_t N>
[[nodiscard]] constexpr int terms_needed(const int (&bound_bits)[N], int first, int needed_bits) {
  for (std::size_t i = 0; i < N; ++i) {
    if (bound_bits[i] >= needed_bits) {
      return static_cast<int>(i) + first;
    }
  }
  return -1;  // not reached for F <= 62; a negative count fails the static_asserts below
}

// ---- sqrt and rsqrt ---------------------------------------------------------------------------

// Seed for 1/sqrt(v), v in [1/4, 1): round(2^15 / sqrt(v_mid)) at the midpoints of the 48 bins
// [k/64, (k+1)/64), k = 16..63. Relative error below 2^-6.
inline constexpr std::uint32_t kRsqrtSeed[48] = {
    64535, 62664, 60947, 59364, 57898, 56535, 55265, 54076, 52961, 51912, 50923, 49989,
    49104, 48265, 47467, 46707, 45983, 45292, 44630, 43997, 43390, 42808, 42248, 41710,
    41192, 40693, 40211, 39746, 39297, 38863, 38443, 38036, 37642, 37260, 36889, 36529,
    36179, 35840, 35509, 35188, 34875, 34571, 34274, 33985, 33703, 33427, 33159, 32897};

// y ~ 2^62 / sqrt(v) for v = m * 2^-64 in [1/4, 1) (m in [2^62, 2^64)), i.e. 1/sqrt(v) in Q2.62.
// Newton for 1/sqrt: y' = y + y * e / 2 with e = 1 - v * y^2; the error e shrinks as
// e' ~ (3/4) e^2 from |e| < 2^-4 (seed): 2^-4, 2^-9, 2^-20, 2^-41, then rounding (~2^-61). Four
// fixed steps; in step k the residual is scaled by its known bound so that it keeps 62 bits.
template <class W>
[[nodiscard]] constexpr u64 rsqrt_q62(u64 m) {
  u64 y = static_cast<u64>(kRsqrtSeed[static_cast<std::size_t>((m >> 58U) - 16U)]) << 47U;
  constexpr unsigned kResidualBits[] = {4U, 9U, 20U, 41U};
  for (const unsigned bits : kResidualBits) {
    const u64 y_sq = round_shift(mul_full<W>(y, y), 63U);                      // y^2 * 2^61
    const Wide residual = sub(Wide{u64{1} << 61U, 0U}, mul_full<W>(m, y_sq));  // e * 2^125
    const unsigned scale = 63U - bits;
    const Wide scaled = sar(residual, scale);  // |e| * 2^(125 - scale) < 2^62
    const bool negative = is_negative(scaled);
    const u64 magnitude = negative ? negate(scaled).lo : scaled.lo;
    const u64 step = round_shift(mul_full<W>(y, magnitude), 126U - scale);  // y * e / 2 * 2^62
    y = negative ? y - step : y + step;
  }
  return y;
}

// round(sqrt(n)) for 1 <= n <= 2^126. sqrt(n) = sqrt(v) * 2^(64 - s/2) with n * 2^s = v * 2^128
// (s even, v in [1/4, 1)) and sqrt(v) = v / sqrt(v). The product estimate is within a few units;
// it is then corrected against the exact criterion q(q - 1) < n <= q(q + 1) (q is the nearest
// integer to sqrt(n); a tie is impossible for integer n) with a fixed number of exact steps.
template <class W>
[[nodiscard]] constexpr u64 isqrt_nearest(Wide n) {
  const auto shift = static_cast<unsigned>(leading_zeros(n)) & ~1U;
  const u64 m = shl(n, shift).hi;
  const u64 y = rsqrt_q62<W>(m);
  const u64 root_q63 = round_shift(mul_full<W>(m, y), 63U);  // sqrt(v) * 2^63
  const unsigned half = shift / 2U;
  u64 q = half >= 1U ? round_shift(root_q63, half - 1U) : root_q63 << 1U;
  constexpr int kCorrections = 4;
  for (int i = 0; i < kCorrections; ++i) {
    if (less(mul_full<W>(q, q + 1U), n)) {  // n > q(q + 1): q + 1/2 < sqrt(n)
      ++q;
    }
  }
  for (int i = 0; i < kCorrections; ++i) {
    if (q > 0U && !less(mul_full<W>(q - 1U, q), n)) {  // n <= q(q - 1): q - 1/2 > sqrt(n)
      --q;
    }
  }
  return q;
}

// Three 64-bit words, value w2 * 2^128 + w1 * 2^64 + w0.
struct Triple {
  u64 w2 = 0;
  u64 w1 = 0;
  u64 w0 = 0;
};

// True when (q + 1/2)^2 * n <= 2^k, i.e. 4 q (q + 1) n + n <= 2^(k + 2) (k + 2 <= 188).
// Requires q(q + 1) n < 2^189 (q <= 2^63 + 8, n < 2^63).
template <class W>
[[nodiscard]] constexpr bool rsqrt_candidate_below(u64 q, u64 n, unsigned k_plus_2) {
  const Wide qq = mul_full<W>(q, q + 1U);
  const Wide low = mul_full<W>(qq.lo, n);
  const Wide high = mul_full<W>(qq.hi, n);
  Triple t;
  t.w0 = low.lo;
  t.w1 = low.hi + high.lo;
  t.w2 = high.hi + (t.w1 < low.hi ? 1U : 0U);
  // times 4
  t.w2 = (t.w2 << 2U) | (t.w1 >> 62U);
  t.w1 = (t.w1 << 2U) | (t.w0 >> 62U);
  t.w0 <<= 2U;
  // plus n
  const u64 w0 = t.w0 + n;
  const u64 carry0 = w0 < n ? 1U : 0U;
  const u64 w1 = t.w1 + carry0;
  const u64 carry1 = w1 < carry0 ? 1U : 0U;
  t = {t.w2 + carry1, w1, w0};
  // compare with 2^(k + 2)
  Triple p;
  if (k_plus_2 >= 128U) {
    p.w2 = u64{1} << (k_plus_2 - 128U);
  } else if (k_plus_2 >= 64U) {
    p.w1 = u64{1} << (k_plus_2 - 64U);
  } else {
    p.w0 = u64{1} << k_plus_2;
  }
  if (t.w2 != p.w2) {
    return t.w2 < p.w2;
  }
  if (t.w1 != p.w1) {
    return t.w1 < p.w1;
  }
  return t.w0 <= p.w0;
}

// sqrt(x) = round(sqrt(raw * 2^F)) * 2^-F: the correctly rounded square root.
template <class W, FixedPoint T>
[[nodiscard]] constexpr T sqrt_impl(T x) {
  if (x.raw() < 0) {
    sins::detail::raise_fixed_status(FixedStatus::invalid);
    return T{};
  }
  if (x.raw() == 0) {
    return T{};
  }
  const Wide n = shl(Wide{0U, static_cast<u64>(x.raw())}, static_cast<unsigned>(T::frac_bits));
  return from_magnitude<T>(isqrt_nearest<W>(n), false);
}

// rsqrt(x) = round(2^(3F/2) / sqrt(raw)) * 2^-F: the correctly rounded 1/sqrt(x).
// With raw * 2^s = v * 2^64 (v in [1/4, 1), s of the parity of F): 2^(3F/2) / sqrt(raw) =
// y * 2^e, y = 1/sqrt(v) from rsqrt_q62, e = (3F + s - 64) / 2. The estimate is corrected with
// the exact test (q +- 1/2)^2 raw <=> 2^(3F).
template <class W, FixedPoint T>
[[nodiscard]] constexpr T rsqrt_impl(T x) {
  using S = typename T::storage_type;
  constexpr int kF = T::frac_bits;
  constexpr u64 kMax = static_cast<u64>(std::numeric_limits<S>::max());
  if (x.raw() <= 0) {
    if (x.raw() == 0) {
      sins::detail::raise_fixed_status(FixedStatus::divide_by_zero);
      if constexpr (T::overflow_policy::saturates) {
        return T::max();
      } else {
        return T{};
      }
    }
    sins::detail::raise_fixed_status(FixedStatus::invalid);
    return T{};
  }
  const auto n = static_cast<u64>(x.raw());
  const int lz = std::countl_zero(n);  // >= 1
  const int shift = lz - ((lz + kF) & 1);
  const u64 y = rsqrt_q62<W>(n << static_cast<unsigned>(shift));
  const int e = (3 * kF + shift - 64) / 2;
  bool overflow = e >= 63;
  u64 q = 0U;
  if (!overflow) {
    q = e >= 62 ? y << static_cast<unsigned>(e - 62)
                : round_shift(y, static_cast<unsigned>(62 - e));
    q = q > kMax + 5U ? kMax + 5U : q;
    const auto k_plus_2 = static_cast<unsigned>(3 * kF + 2);
    constexpr int kCorrections = 3;
    for (int i = 0; i < kCorrections; ++i) {
      if (rsqrt_candidate_below<W>(q, n, k_plus_2)) {  // q + 1/2 <= true value
        ++q;
      }
    }
    for (int i = 0; i < kCorrections; ++i) {
      if (q > 0U && !rsqrt_candidate_below<W>(q - 1U, n, k_plus_2)) {  // q - 1/2 > true value
        --q;
      }
    }
    overflow = q > kMax;
  }
  if (overflow) {
    sins::detail::raise_fixed_status(FixedStatus::overflow);
    if constexpr (T::overflow_policy::saturates) {
      return T::max();
    } else {
      return T{};
    }
  }
  return from_magnitude<T>(q, false);
}

// ---- sin and cos ------------------------------------------------------------------------------

// x = n * pi/2 + r for x = m * 2^-F >= 0, |r| <= pi/4 (+ 2^-120).
struct QuarterTurns {
  u64 r = 0;  // |r| * 2^64
  bool r_negative = false;
  unsigned quadrant = 0;  // n mod 4
};

// n = round(x * 2/pi) from 2/pi to 128 bits (floor(2/pi * 2^128)); n needs no more: an n one off
// near a half-integer only makes |r| exceed pi/4 by < 2^-120. Then r * 2^125 = m * 2^(125-F) -
// n * round(pi/2 * 2^125), computed modulo 2^128 (|r| * 2^125 < 2^125, so the wrapped difference
// is exact). The pi/2 rounding contributes n * 2^-126 < 2^(-63.5-F) (n < 2^(62.5-F)): far below one
// LSB for every x.
template <class W>
[[nodiscard]] constexpr QuarterTurns reduce_quarter_turns(u64 m, int frac_bits) {
  constexpr u64 kTwoOverPiHi = 0xA2F9836E4E441529U;
  constexpr u64 kTwoOverPiLo = 0xFC2757D1F534DDC0U;
  constexpr u64 kHalfPiHi = 0x3243F6A8885A308DU;  // round(pi/2 * 2^125), 126 bits
  constexpr u64 kHalfPiLo = 0x313198A2E0370734U;
  const auto f = static_cast<unsigned>(frac_bits);
  // m * (2/pi) * 2^64, truncated: the high 128 bits of the 192-bit product.
  const Wide scaled = add(mul_full<W>(m, kTwoOverPiHi), Wide{0U, mul_full<W>(m, kTwoOverPiLo).hi});
  const unsigned point = 64U + f;
  const u64 n = shr(add(scaled, shl(Wide{0U, 1U}, point - 1U)), point).lo;
  Wide n_half_pi = mul_full<W>(n, kHalfPiLo);
  n_half_pi.hi += n * kHalfPiHi;
  const Wide r = sub(shl(Wide{0U, m}, 125U - f), n_half_pi);
  const bool negative = is_negative(r);
  return {round_shift(negative ? negate(r) : r, 61U), negative, static_cast<unsigned>(n & 3U)};
}

// 1/(2k+1)! * 2^64, k = 0..10 (k = 0 is not used).
inline constexpr u64 kInvOddFactorial[] = {0U,
                                           0x2AAAAAAAAAAAAAABU,
                                           0x0222222222222222U,
                                           0x000D00D00D00D00DU,
                                           0x00002E3BC74AAD8EU,
                                           0x0000006B99159FD5U,
                                           0x00000000B092309DU,
                                           0x0000000000D73F9FU,
                                           0x000000000000CA96U,
                                           0x0000000000000098U,
                                           0x0000000000000000U};
// 1/(2k+2)! * 2^64, k = 0..10.
inline constexpr u64 kInvEvenFactorial[] = {
    0x8000000000000000U, 0x0AAAAAAAAAAAAAABU, 0x005B05B05B05B05BU, 0x0001A01A01A01A02U,
    0x0000049F93EDDE28U, 0x00000008F76C77FCU, 0x000000000C9CBA54U, 0x00000000000D73FAU,
    0x0000000000000B41U, 0x0000000000000008U, 0x0000000000000000U};

// floor(-log2) of the first omitted Taylor term at |r| = pi/4 + 2^-50:
// sin with terms up to r^(2N+1) (index N - 1) omits r^(2N+3)/(2N+3)!,
// 1 - cos with terms up to r^(2N+2) (index N) omits r^(2N+4)/(2N+4)!.
inline constexpr int kSinTruncationBits[] = {8, 14, 21, 29, 37, 45, 54, 63, 72, 82, 92};
inline constexpr int kCosTruncationBits[] = {5, 11, 18, 25, 33, 41, 49, 58, 68, 77, 87, 97};

// Taylor terms so that truncation < 2^-(F+3), i.e. 1/8 LSB.
template <int F>
inline constexpr int kSinTerms = terms_needed(kSinTruncationBits, 1, F + 3);
template <int F>
inline constexpr int kCosTerms = terms_needed(kCosTruncationBits, 0, F + 3);

// sin(r) * 2^64 for r = r_q64 * 2^-64 in [0, pi/4 + eps]:
// sin r = r - r u P(u), u = r^2, P(u) = sum_{k=1..N} (-1)^(k-1) u^(k-1) / (2k+1)! (Taylor).
// Horner from the smallest term: every partial sum lies in (0, 1/(2k+1)!] because
// u / ((2k+2)(2k+3)) < 1, so all steps are unsigned. Each product rounds by <= 2^-65.
template <class W, int N>
[[nodiscard]] constexpr u64 sin_reduced(u64 r) {
  const u64 u = mul_hi_round<W>(r, r);
  u64 p = kInvOddFactorial[N];
  for (int k = N - 1; k >= 1; --k) {
    p = kInvOddFactorial[static_cast<std::size_t>(k)] - mul_hi_round<W>(u, p);
  }
  return r - mul_hi_round<W>(r, mul_hi_round<W>(u, p));
}

// (1 - cos(r)) * 2^64: 1 - cos r = u Q(u), Q(u) = sum_{k=0..N} (-1)^k u^k / (2k+2)! (Taylor),
// Horner as in sin_reduced.
template <class W, int N>
[[nodiscard]] constexpr u64 one_minus_cos_reduced(u64 r) {
  const u64 u = mul_hi_round<W>(r, r);
  u64 q = kInvEvenFactorial[N];
  for (int k = N - 1; k >= 0; --k) {
    q = kInvEvenFactorial[static_cast<std::size_t>(k)] - mul_hi_round<W>(u, q);
  }
  return mul_hi_round<W>(u, q);
}

// sin and/or cos of x from x = n pi/2 + r:
//   n mod 4 = 0: ( sin r,  cos r)   1: ( cos r, -sin r)   2: (-sin r, -cos r)   3: (-cos r,  sin r)
// with sin(-x) = -sin x and cos(-x) = cos x. Only the polynomials needed are evaluated.
template <class W, FixedPoint T, bool kWantSin, bool kWantCos>
[[nodiscard]] constexpr SinCos<T> sincos_impl(T x) {
  constexpr int kF = T::frac_bits;
  static_assert(kSinTerms<kF> > 0 && kCosTerms<kF> >= 0);
  const bool x_negative = x.raw() < 0;
  const QuarterTurns red =
      reduce_quarter_turns<W>(static_cast<u64>(sins::detail::magnitude(x.raw())), kF);
  const bool odd = (red.quadrant & 1U) != 0U;
  const bool need_sin_r = (kWantSin && !odd) || (kWantCos && odd);
  const bool need_cos_r = (kWantSin && odd) || (kWantCos && !odd);
  Wide sin_r{};
  Wide cos_r{};
  if (need_sin_r) {
    sin_r = Wide{0U, sin_reduced<W, kSinTerms<kF>>(red.r)};
  }
  if (need_cos_r) {
    cos_r = sub(Wide{1U, 0U}, Wide{0U, one_minus_cos_reduced<W, kCosTerms<kF>>(red.r)});
  }
  SinCos<T> out{};
  if constexpr (kWantSin) {
    const bool negative = x_negative != ((red.quadrant >= 2U) != (!odd && red.r_negative));
    out.sin = from_q64<T>(odd ? cos_r : sin_r, negative);
  }
  if constexpr (kWantCos) {
    const bool negative = (red.quadrant == 1U || red.quadrant == 2U) != (odd && red.r_negative);
    out.cos = from_q64<T>(odd ? sin_r : cos_r, negative);
  }
  return out;
}

// ---- atan2 and asin ---------------------------------------------------------------------------

// round(1/(2k+1) * 2^64), k = 0..7 (k = 0 is not used).
inline constexpr u64 kInvOdd[] = {0U,
                                  0x5555555555555555U,
                                  0x3333333333333333U,
                                  0x2492492492492492U,
                                  0x1C71C71C71C71C72U,
                                  0x1745D1745D1745D1U,
                                  0x13B13B13B13B13B1U,
                                  0x1111111111111111U};
// round(atan(i/16) * 2^64), i = 0..16.
inline constexpr u64 kAtanSixteenths[] = {
    0x0000000000000000U, 0x0FFAADDB967EF4E3U, 0x1FD5BA9AAC2F6DC6U, 0x2F72F6979CB6044DU,
    0x3EB6EBF25901BAC5U, 0x4D89DCDC1FAF2F35U, 0x5BD86507937BC23AU, 0x6993BB0F308FF2DBU,
    0x76B19C1586ED3DA3U, 0x832BF4A6D9867E2AU, 0x8F005D5EF7F59F9BU, 0x9A2F80E671BDDA20U,
    0xA4BC7D1934F70924U, 0xAEAC4C38B4D8C080U, 0xB8053E2BC2319E74U, 0xC0CE85B8AC526641U,
    0xC90FDAA22168C235U};
constexpr u64 kHalfPiFraction = 0x921FB54442D1846AU;  // round((pi/2 - 1) * 2^64)
constexpr u64 kPiFraction = 0x243F6A8885A308D3U;      // round((pi - 3) * 2^64)

// floor(-log2) of the first omitted term d^(2N+3)/(2N+3) of the atan series at |d| = 0.0332
// (index N - 1).
inline constexpr int kAtanTruncationBits[] = {26, 37, 47, 57, 67, 77, 87};
template <int F>
inline constexpr int kAtanTerms = terms_needed(kAtanTruncationBits, 1, F + 3);

// z ~ 2^126 / d for d in [2^63, 2^64): 1/d' in Q2.62, d' = d * 2^-64 in [1/2, 1).
// Seed 48/17 - 32/17 d' (relative error <= 1/17), then Newton z' = z + z e, e = 1 - d' z,
// e' = e^2: 2^-4, 2^-8, 2^-16, 2^-32, 2^-64; each residual is scaled by its known bound.
template <class W>
[[nodiscard]] constexpr u64 reciprocal_q62(u64 d) {
  constexpr u64 kSeedOffset = 0xB4B4B4B4B4B4B4B5U;  // round(12/17 * 2^64)
  constexpr u64 kSeedSlope = 0x7878787878787878U;   // round(8/17 * 2^64)
  u64 z = kSeedOffset - mul_full<W>(kSeedSlope, d).hi;
  constexpr unsigned kResidualBits[] = {4U, 8U, 16U, 31U};
  for (const unsigned bits : kResidualBits) {
    const Wide residual = sub(Wide{u64{1} << 62U, 0U}, mul_full<W>(d, z));  // e * 2^126
    const unsigned scale = 64U - bits;
    const Wide scaled = sar(residual, scale);
    const bool negative = is_negative(scaled);
    const u64 magnitude = negative ? negate(scaled).lo : scaled.lo;
    const u64 step = round_shift(mul_full<W>(z, magnitude), 126U - scale);
    z = negative ? z - step : z + step;
  }
  return z;
}

// atan(a / b) * 2^64 for 0 <= a <= b, b > 0.
// With c = i/16 the nearest sixteenth to t = a/b (from a 32-bit division of the leading bits;
// |t - c| <= 1/32 + 2^-14): atan t = atan c + atan d, d = (t - c) / (1 + t c) = (16a - i b) /
// (16b + i a), |d| < 0.0315. atan d = d - d u R(u), u = d^2, R(u) = sum_{k=1..N} (-1)^(k-1)
// u^(k-1) / (2k+1) (Taylor), Horner from the smallest term as in sin_reduced.
template <class W, int N>
[[nodiscard]] constexpr u64 atan_ratio(u64 a, u64 b) {
  const auto norm = static_cast<unsigned>(std::countl_zero(b));
  const u64 bn = b << norm;                                  // [2^63, 2^64)
  const u64 an = a << norm;                                  // <= bn
  const auto b_top = static_cast<std::uint32_t>(bn >> 48U);  // [2^15, 2^16)
  const auto a_top = static_cast<std::uint32_t>(an >> 43U);  // < 2^21 + 1
  const std::uint32_t i = (a_top + b_top) / (2U * b_top);    // round(16 a / b), 0..16
  const u64 i64 = i;
  // Numerator 16a - i b (|.| < 2^64, signed) and denominator 16b + i a (in [2^67, 2^69)).
  const Wide numerator = sub(shl(Wide{0U, an}, 4U), mul_full<W>(i64, bn));
  const Wide denominator = add(shl(Wide{0U, bn}, 4U), mul_full<W>(i64, an));
  const bool d_negative = is_negative(numerator);
  const u64 num = d_negative ? negate(numerator).lo : numerator.lo;
  const auto den_shift = static_cast<unsigned>(64 - leading_zeros(denominator));  // 4 or 5
  const u64 den = shr(denominator, den_shift).lo;                                 // [2^63, 2^64)
  const u64 z = reciprocal_q62<W>(den);
  // d = num / (den 2^s) = num z 2^-(126 + s); in units of 2^-64: num z 2^-(62 + s).
  const u64 d = round_shift(mul_full<W>(num, z), 62U + den_shift);
  const u64 u = mul_hi_round<W>(d, d);
  u64 p = kInvOdd[N];
  for (int k = N - 1; k >= 1; --k) {
    p = kInvOdd[static_cast<std::size_t>(k)] - mul_hi_round<W>(u, p);
  }
  const u64 atan_d = d - mul_hi_round<W>(d, mul_hi_round<W>(u, p));
  const u64 base = kAtanSixteenths[i];
  return d_negative ? base - atan_d : base + atan_d;
}

// atan2(ay, ax) * 2^64 in [0, pi/2] for magnitudes ay, ax (0, 0 gives 0):
// atan(ay/ax) when ay <= ax, else pi/2 - atan(ax/ay).
template <class W, int N>
[[nodiscard]] constexpr Wide atan2_first_quadrant(u64 ay, u64 ax) {
  if (ay == 0U && ax == 0U) {
    return Wide{};
  }
  if (ay <= ax) {
    return Wide{0U, atan_ratio<W, N>(ay, ax)};
  }
  return sub(Wide{1U, kHalfPiFraction}, Wide{0U, atan_ratio<W, N>(ax, ay)});
}

// atan2(y, x) in (-pi, pi]: the first-quadrant angle of (|x|, |y|), mirrored to pi - angle for
// x < 0, negated for y < 0.
template <class W, FixedPoint T>
[[nodiscard]] constexpr T atan2_impl(T y, T x) {
  constexpr int kF = T::frac_bits;
  static_assert(kAtanTerms<kF> > 0);
  Wide angle =
      atan2_first_quadrant<W, kAtanTerms<kF>>(static_cast<u64>(sins::detail::magnitude(y.raw())),
                                              static_cast<u64>(sins::detail::magnitude(x.raw())));
  if (x.raw() < 0) {
    angle = sub(Wide{3U, kPiFraction}, angle);
  }
  return from_q64<T>(angle, y.raw() < 0);
}

// asin x = atan2(x, sqrt((1 - x)(1 + x))) with both arguments scaled by 2^63:
// |x| 2^63 = raw 2^(63-F) exactly, sqrt(1 - x^2) 2^63 = round(sqrt((2^F - raw)(2^F + raw)
// 2^(126-2F))) (exact integer square root).
template <class W, FixedPoint T>
[[nodiscard]] constexpr T asin_impl(T x) {
  constexpr int kF = T::frac_bits;
  static_assert(kAtanTerms<kF> > 0);
  constexpr u64 kOne = u64{1} << static_cast<unsigned>(kF);
  u64 a = static_cast<u64>(sins::detail::magnitude(x.raw()));
  if (a > kOne) {
    sins::detail::raise_fixed_status(FixedStatus::invalid);
    a = kOne;
  }
  const Wide one_minus_sq =
      shl(mul_full<W>(kOne - a, kOne + a), static_cast<unsigned>(126 - 2 * kF));
  const u64 cos_side =
      one_minus_sq.hi == 0U && one_minus_sq.lo == 0U ? 0U : isqrt_nearest<W>(one_minus_sq);
  const u64 sin_side = a << static_cast<unsigned>(63 - kF);
  return from_q64<T>(atan2_first_quadrant<W, kAtanTerms<kF>>(sin_side, cos_side), x.raw() < 0);
}

// ---- rotation-vector coefficients -------------------------------------------------------------

// round(2^63 / (2k+1)!) and round(2^63 / (2k+2)!), k = 0..6 (Q1.63).
inline constexpr u64 kSincCoefficient[] = {
    0x8000000000000000U, 0x1555555555555555U, 0x0111111111111111U, 0x0006806806806807U,
    0x0000171DE3A556C7U, 0x00000035CC8ACFEBU, 0x000000005849184FU};
inline constexpr u64 kCoscCoefficient[] = {
    0x4000000000000000U, 0x0555555555555555U, 0x002D82D82D82D82EU, 0x0000D00D00D00D01U,
    0x0000024FC9F6EF14U, 0x000000047BB63BFEU, 0x00000000064E5D2AU};
// floor(-log2) of the first omitted term at x_sq = 0.01 for degree N (index N - 1):
// sin x / x omits u^(N+1)/(2N+3)!, (1 - cos x)/x^2 omits u^(N+1)/(2N+4)!.
inline constexpr int kSincTruncationBits[] = {20, 32, 45, 58, 72, 86};
inline constexpr int kCoscTruncationBits[] = {22, 35, 48, 62, 76, 90};
template <int F>
inline constexpr int kSincDegree = terms_needed(kSincTruncationBits, 1, F + 3);
template <int F>
inline constexpr int kCoscDegree = terms_needed(kCoscTruncationBits, 1, F + 3);

// x_sq clamped to [0, 4] without a branch, as Q3.61 (u * 2^61 <= 2^63).
template <FixedPoint T>
[[nodiscard]] constexpr u64 clamped_x_sq_q61(T x_sq) {
  using S = typename T::storage_type;
  using U = sins::detail::UnsignedOf<S>;
  constexpr int kF = T::frac_bits;
  constexpr int kDigits = std::numeric_limits<S>::digits;
  constexpr S kLimit = [] {
    if constexpr (kF + 2 < kDigits) {
      return static_cast<S>(S{4} << kF);  // 4 rad^2
    } else {
      return std::numeric_limits<S>::max();
    }
  }();
  const S raw = x_sq.raw();
  const auto negative_mask = static_cast<U>(raw >> kDigits);  // all ones when raw < 0
  const auto non_negative = static_cast<S>(static_cast<U>(raw) & ~negative_mask);
  const auto above_mask = static_cast<U>(static_cast<S>(kLimit - non_negative) >> kDigits);
  const auto clamped = static_cast<u64>((static_cast<U>(non_negative) & ~above_mask) |
                                        (static_cast<U>(kLimit) & above_mask));
  if constexpr (kF <= 61) {
    return clamped << static_cast<unsigned>(61 - kF);
  } else {
    return clamped >> static_cast<unsigned>(kF - 61);
  }
}

// Horner sum_{k=0..N} (-1)^k c_k u^k in Q1.63 for u in Q3.61 (0 <= u <= 4). Every partial sum is in
// (0, c_k] because u c_(k+1) < c_k for u < 6, so the arithmetic is unsigned; each product is
// rounded (half up) with shifts and adds only: no branch, N + 0 multiplies of 64 x 64 bits.
template <class W, int N>
[[nodiscard]] constexpr u64 alternating_series_q63(const u64 (&c)[7], u64 u) {
  u64 p = c[N];
  for (int k = N - 1; k >= 0; --k) {
    const Wide prod = mul_full<W>(u, p);  // units 2^-124
    const u64 term = ((prod.hi << 3U) | (prod.lo >> 61U)) + ((prod.lo >> 60U) & 1U);
    p = c[static_cast<std::size_t>(k)] - term;
  }
  return p;
}

template <FixedPoint T>
[[nodiscard]] constexpr T from_q63_unit(u64 v) {
  constexpr int kF = T::frac_bits;
  const u64 raw =
      (v >> static_cast<unsigned>(63 - kF)) + ((v >> static_cast<unsigned>(62 - kF)) & 1U);
  return T::from_raw(static_cast<typename T::storage_type>(raw));
}

template <class W, FixedPoint T>
[[nodiscard]] constexpr T sin_x_over_x_impl(T x_sq) {
  constexpr int kN = kSincDegree<T::frac_bits>;
  static_assert(kN > 0 && kN <= 6);
  return from_q63_unit<T>(alternating_series_q63<W, kN>(kSincCoefficient, clamped_x_sq_q61(x_sq)));
}

template <class W, FixedPoint T>
[[nodiscard]] constexpr T one_minus_cos_x_over_x_sq_impl(T x_sq) {
  constexpr int kN = kCoscDegree<T::frac_bits>;
  static_assert(kN > 0 && kN <= 6);
  return from_q63_unit<T>(alternating_series_q63<W, kN>(kCoscCoefficient, clamped_x_sq_q61(x_sq)));
}

template <class W, FixedPoint T>
[[nodiscard]] constexpr T hypot_impl(T x, T y) {
  using S = typename T::storage_type;
  u64 ax = static_cast<u64>(sins::detail::magnitude(x.raw()));
  u64 ay = static_cast<u64>(sins::detail::magnitude(y.raw()));
  if ((ax | ay) == 0U) {
    return T{};
  }
  // isqrt_nearest takes n <= 2^126.
  const bool halve = ((ax | ay) >> 62U) != 0U;
  if (halve) {  // floor, so that hypot(max, 0) stays max
    ax >>= 1U;
    ay >>= 1U;
  }
  const Wide n = add(mul_full<W>(ax, ax), mul_full<W>(ay, ay));
  const u64 root = isqrt_nearest<W>(n);
  const u64 h = halve ? root << 1U : root;  // root < 2^63 after halving
  constexpr u64 kMax = static_cast<u64>(std::numeric_limits<S>::max());
  const bool overflow = h > kMax;
  sins::detail::record_fixed_status(overflow, FixedStatus::overflow);
  if constexpr (T::overflow_policy::saturates) {
    return from_magnitude<T>(overflow ? kMax : h, false);
  } else {
    return from_magnitude<T>(h, false);
  }
}

}  // namespace fixed_detail

// sqrt(x), correctly rounded to nearest. x < 0: FixedStatus::invalid, result 0.
template <FixedPoint T>
[[nodiscard]] constexpr T sqrt(T x) {
  return fixed_detail::sqrt_impl<sins::detail::DefaultU128>(x);
}

// sqrt(x^2 + y^2), correctly rounded to nearest, for every argument: the exact sum of the squared
// raw values (128 bits) and its nearest integer square root, so that small arguments keep their
// relative precision (sqrt(x * x + y * y) in Q3.60 loses it: x = 1e-7 keeps 36 significant bits,
// its rounded square only 20). Arguments with a magnitude of 2^62 raw or more are halved first
// (the result then within 1 LSB). A result beyond the format follows the overflow policy.
template <FixedPoint T>
[[nodiscard]] constexpr T hypot(T x, T y) {
  return fixed_detail::hypot_impl<sins::detail::DefaultU128>(x, y);
}

// 1/sqrt(x), correctly rounded to nearest. Domain and out-of-range results: see the file comment.
template <FixedPoint T>
[[nodiscard]] constexpr T rsqrt(T x) {
  return fixed_detail::rsqrt_impl<sins::detail::DefaultU128>(x);
}

// sin(x) for every representable x (<= 2 LSB).
template <FixedHoldsOne T>
[[nodiscard]] constexpr T sin(T x) {
  return fixed_detail::sincos_impl<sins::detail::DefaultU128, T, true, false>(x).sin;
}

// cos(x) for every representable x (<= 2 LSB).
template <FixedHoldsOne T>
[[nodiscard]] constexpr T cos(T x) {
  return fixed_detail::sincos_impl<sins::detail::DefaultU128, T, false, true>(x).cos;
}

// {sin(x), cos(x)} from one reduction; bit-identical to sin(x) and cos(x).
template <FixedHoldsOne T>
[[nodiscard]] constexpr SinCos<T> sincos(T x) {
  return fixed_detail::sincos_impl<sins::detail::DefaultU128, T, true, true>(x);
}

// atan2(y, x) in (-pi, pi] (<= 2 LSB); atan2(0, 0) = 0.
template <FixedHoldsPi T>
[[nodiscard]] constexpr T atan2(T y, T x) {
  return fixed_detail::atan2_impl<sins::detail::DefaultU128>(y, x);
}

// asin(x) in [-pi/2, pi/2] (<= 2 LSB). |x| > 1: FixedStatus::invalid, result asin(+-1).
template <FixedHoldsOne T>
[[nodiscard]] constexpr T asin(T x) {
  return fixed_detail::asin_impl<sins::detail::DefaultU128>(x);
}

// sin(x)/x from x_sq = x^2 [rad^2]: the Taylor polynomial 1 - u/3! + u^2/5! - ... of fixed degree
// N(F) in u = x_sq (N = 1 for F <= 17, 2 for F <= 29, 3 for F <= 42, 4 for F <= 55, 5 for
// F <= 69), chosen so that the truncation at x_sq = 0.01 is below 2^-(F+3); within 2 LSB for
// 0 <= x_sq <= 0.01. Branch-free, N multiplies. x_sq is clamped to [0, 4]. Beyond 0.01 the only
// extra error is the truncation, bounded by the first omitted term u^(N+1)/(2N+3)! (the series
// alternates): it grows as (x_sq/0.01)^(N+1); e.g. N = 5: 0.8 LSB of Q.60 at x = 0.2 rad,
// 1.6e-10 at x = 1 rad, 6.6e-7 at x = 2 rad. sin_x_over_x(0) = 1 exactly.
template <FixedHoldsOne T>
[[nodiscard]] constexpr T sin_x_over_x(T x_sq) {
  return fixed_detail::sin_x_over_x_impl<sins::detail::DefaultU128>(x_sq);
}

// (1 - cos x)/x^2 from x_sq = x^2 [rad^2]: the Taylor polynomial 1/2 - u/4! + u^2/6! - ... of fixed
// degree N(F) (N = 1 for F <= 19, 2 for F <= 32, 3 for F <= 45, 4 for F <= 59, 5 for F <= 73),
// truncation at x_sq = 0.01 below 2^-(F+3); within 2 LSB for 0 <= x_sq <= 0.01. Branch-free,
// N multiplies, x_sq clamped to [0, 4]. Beyond 0.01 the extra error is at most the first omitted
// term u^(N+1)/(2N+4)!, growing as (x_sq/0.01)^(N+1); e.g. N = 5: 1.2e-11 at x = 1 rad.
// one_minus_cos_x_over_x_sq(0) = 1/2 exactly.
template <FixedHoldsOne T>
[[nodiscard]] constexpr T one_minus_cos_x_over_x_sq(T x_sq) {
  return fixed_detail::one_minus_cos_x_over_x_sq_impl<sins::detail::DefaultU128>(x_sq);
}

}  // namespace sins::math
