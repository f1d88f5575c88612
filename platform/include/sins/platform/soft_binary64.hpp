// IEEE-754 binary64 addition, a division path for normal operands, and conversions to binary64 in
// integer arithmetic, rounded to nearest, ties to even, as IEEE 754-2019 sect. 4.3.1 and 5.4
// require.
//
// Processors without a double-precision FPU (the Cortex-M4F has single precision only) take
// `double` arithmetic from the compiler's run-time library. The one in GNU Arm Embedded 12.2
// (libgcc's ieee754-df.S) rounds some subtractions wrongly: when the exponents differ by exactly 33
// and the result loses one binade, the operand's low word has been folded into a sticky bit before
// the one-bit normalising shift, so the round bit is lost and the result comes out one ulp low when
// that bit was 1 (e.g. 1.0 + -0x1.f0d650f4508dbp-33 gives 0x1.ffffffffe0f29ap-1 instead of
// ...29bp-1). The f64 preset then differs from the desktop's bits. platform/cortex-m links these
// functions in place of libgcc's (aeabi_binary64.cpp), so the kernel's f64 results are the same
// on every target (docs/determinism.md); the tests check them against the host's hardware.
//
// NaN results: a NaN operand is returned quieted (the first one if both are NaN), and an invalid
// operation (inf - inf) gives the default NaN 0x7FF8000000000000. No exceptions are signalled.
#pragma once

#include <bit>
#include <cstdint>

#include "sins/scalar/wide_int.hpp"

namespace sins::platform::soft_binary64 {

inline constexpr std::uint64_t kSignBit = std::uint64_t{1} << 63U;
inline constexpr std::uint64_t kFractionMask = (std::uint64_t{1} << 52U) - 1U;
inline constexpr std::uint64_t kExponentMax = 0x7FFU;
inline constexpr std::uint64_t kQuietBit = std::uint64_t{1} << 51U;
inline constexpr std::uint64_t kDefaultNan = 0x7FF8000000000000ULL;

namespace detail {

[[nodiscard]] constexpr std::uint64_t exponent_field(std::uint64_t x) {
  return (x >> 52U) & kExponentMax;
}

[[nodiscard]] constexpr bool is_nan(std::uint64_t x) {
  return exponent_field(x) == kExponentMax && (x & kFractionMask) != 0U;
}

// A binary64 from its sign bit, biased exponent e >= 1 and significand m with 3 extra low bits
// (guard, round, sticky): m < 2^56, and m >= 2^55 unless the value is subnormal (e == 1). Rounds to
// nearest even, carries into the exponent, and overflows to infinity.
[[nodiscard]] constexpr std::uint64_t round_and_pack(std::uint64_t sign, std::uint64_t e,
                                                     std::uint64_t m) {
  const std::uint64_t low = m & 7U;
  m >>= 3U;
  if (low > 4U || (low == 4U && (m & 1U) != 0U)) {
    ++m;
  }
  if ((m >> 53U) != 0U) {  // rounding carried out of the significand
    m >>= 1U;
    ++e;
  }
  if (e >= kExponentMax) {
    return sign | (kExponentMax << 52U);
  }
  // Without the implicit bit the value is subnormal, whose exponent field is 0.
  const std::uint64_t field = (m >> 52U) != 0U ? e : 0U;
  return sign | (field << 52U) | (m & kFractionMask);
}

// An integer magnitude with a sign as a binary64, rounded to nearest even.
[[nodiscard]] constexpr std::uint64_t from_magnitude(std::uint64_t sign, std::uint64_t magnitude) {
  if (magnitude == 0U) {
    return sign;
  }
  // Place the leading one at bit 55 (52 fraction bits and 3 extra bits below), keeping a sticky bit
  // for what a right shift drops.
  const int lead = 63 - std::countl_zero(magnitude);
  const auto e = static_cast<std::uint64_t>(1023 + lead);
  std::uint64_t m = 0;
  if (lead <= 55) {
    m = magnitude << static_cast<unsigned>(55 - lead);
  } else {
    const auto shift = static_cast<unsigned>(lead - 55);
    const std::uint64_t dropped = magnitude & ((std::uint64_t{1} << shift) - 1U);
    m = (magnitude >> shift) | (dropped != 0U ? 1U : 0U);
  }
  return round_and_pack(sign, e, m);
}

}  // namespace detail

// a + b for binary64 bit patterns, every operand class: NaN, infinity, zero and subnormal
// operands and subnormal results. add() takes it for the operands its fast path does not cover.
[[nodiscard, gnu::noinline]] constexpr std::uint64_t add_any(std::uint64_t a, std::uint64_t b) {
  using detail::exponent_field;
  if (detail::is_nan(a)) {
    return a | kQuietBit;
  }
  if (detail::is_nan(b)) {
    return b | kQuietBit;
  }
  std::uint64_t ea = exponent_field(a);
  std::uint64_t eb = exponent_field(b);
  if (ea == kExponentMax) {  // a is infinite
    return eb == kExponentMax && ((a ^ b) & kSignBit) != 0U ? kDefaultNan : a;
  }
  if (eb == kExponentMax) {
    return b;
  }
  if (((a | b) & ~kSignBit) == 0U) {  // both zero: -0 only if both are -0
    return a & b;
  }
  // |a| >= |b|: the magnitudes of IEEE values order as their bit patterns.
  if ((a & ~kSignBit) < (b & ~kSignBit)) {
    const std::uint64_t t = a;
    a = b;
    b = t;
    const std::uint64_t te = ea;
    ea = eb;
    eb = te;
  }
  // Significands with the implicit bit (subnormals: exponent 1, no implicit bit) and 3 extra bits.
  std::uint64_t ma = (a & kFractionMask) | (ea != 0U ? std::uint64_t{1} << 52U : 0U);
  std::uint64_t mb = (b & kFractionMask) | (eb != 0U ? std::uint64_t{1} << 52U : 0U);
  ea = ea != 0U ? ea : 1U;
  eb = eb != 0U ? eb : 1U;
  ma <<= 3U;
  mb <<= 3U;
  // Align b; what falls off becomes the sticky bit. With three extra bits this is exact enough:
  // a shift of 0 or 1 loses nothing, and after a larger one the result loses at most one binade.
  const std::uint64_t d = ea - eb;
  if (d >= 58U) {
    mb = mb != 0U ? 1U : 0U;
  } else if (d != 0U) {
    const std::uint64_t dropped = mb & ((std::uint64_t{1} << d) - 1U);
    mb = (mb >> d) | (dropped != 0U ? 1U : 0U);
  }
  const std::uint64_t sign = a & kSignBit;
  std::uint64_t m = ((a ^ b) & kSignBit) != 0U ? ma - mb : ma + mb;
  if (m == 0U) {
    return 0U;  // exact cancellation is +0 when rounding to nearest
  }
  std::uint64_t e = ea;
  if ((m >> 56U) != 0U) {  // the sum carried into a new binade
    m = (m >> 1U) | (m & 1U);
    ++e;
  }
  // Normalise after cancellation, down to the subnormal range at most.
  const int lead = 63 - std::countl_zero(m);
  if (lead < 55) {
    auto shift = static_cast<std::uint64_t>(55 - lead);
    if (shift > e - 1U) {
      shift = e - 1U;
    }
    m <<= shift;
    e -= shift;
  }
  return detail::round_and_pack(sign, e, m);
}

namespace detail {

// x / 2^d with every bit shifted out ORed into bit 0 ("jamming"), 0 <= d: the result is x / 2^d
// rounded to odd, so a later rounding at bit 2 or above sees the same value class (below, at or
// above half way) as it would for the exact quotient.
[[nodiscard]] constexpr std::uint64_t shift_right_jam(std::uint64_t x, std::uint64_t d) {
  if (d >= 63U) {
    return x != 0U ? 1U : 0U;
  }
  const std::uint64_t dropped = x << ((64U - d) & 63U);  // d == 0: x itself, which is not dropped
  return (x >> d) | (d != 0U && dropped != 0U ? 1U : 0U);
}

}  // namespace detail

// a + b for binary64 bit patterns. Two normal operands take the path below, written for 32-bit
// processors; a zero, subnormal, infinite or NaN operand goes to add_any. Both round to nearest
// even and give the same bits.
//
// With |a| >= |b|, the significands get the implicit bit at bit 62 and 10 bits below the 53 of the
// result (s = m 2^10). b's is shifted right by the exponent difference with jamming. Adding gives a
// value in [2^62, 2^64): one right shift (jamming) brings a carry back to bit 62. Subtracting: for
// a difference of at most 10 the shift was exact, so a cancellation of any depth is exact and is
// normalised by the count of leading zeros, down to the subnormal range (a subnormal difference of
// normal numbers is exact); for a larger difference the result is at least 2^61 and loses at most
// one bit position, and since s_a is even and the jammed s_b odd when inexact, the difference is
// still rounded to odd. Rounding to nearest even then looks at the low 10 bits.
[[nodiscard]] constexpr std::uint64_t add(std::uint64_t a, std::uint64_t b) {
  const std::uint32_t ea = static_cast<std::uint32_t>(a >> 52U) & 0x7FFU;
  const std::uint32_t eb = static_cast<std::uint32_t>(b >> 52U) & 0x7FFU;
  const bool a_normal = ea - 1U < kExponentMax - 1U;  // 1 <= ea <= 2046
  const bool b_normal = eb - 1U < kExponentMax - 1U;
  if (!a_normal || !b_normal) {
    if (a_normal && (b << 1U) == 0U) {
      return a;  // x + ±0 = x
    }
    if (b_normal && (a << 1U) == 0U) {
      return b;
    }
    return add_any(a, b);
  }
  std::uint64_t ua = a & ~kSignBit;
  std::uint64_t ub = b & ~kSignBit;
  std::uint64_t sign = a & kSignBit;
  const bool opposite = ((a ^ b) & kSignBit) != 0U;
  if (ua < ub) {  // the magnitudes of IEEE values order as their bit patterns
    const std::uint64_t t = ua;
    ua = ub;
    ub = t;
    sign ^= kSignBit & (opposite ? kSignBit : 0U);
  }
  const auto e_big = static_cast<std::uint32_t>(ua >> 52U);
  const auto e_small = static_cast<std::uint32_t>(ub >> 52U);
  constexpr std::uint64_t kImplicit = std::uint64_t{1} << 52U;
  const std::uint64_t sa = ((ua & kFractionMask) | kImplicit) << 10U;
  const std::uint64_t sb =
      detail::shift_right_jam(((ub & kFractionMask) | kImplicit) << 10U, e_big - e_small);
  std::uint64_t s = 0;
  auto e = static_cast<std::int32_t>(e_big);
  if (!opposite) {
    s = sa + sb;  // < 2^64: each is below 2^63
    if ((s >> 63U) != 0U) {
      s = (s >> 1U) | (s & 1U);
      ++e;
    }
  } else {
    s = sa - sb;
    if (s == 0U) {
      return 0U;  // exact cancellation is +0 when rounding to nearest
    }
    int shift = std::countl_zero(s) - 1;  // the leading one to bit 62
    if (shift >= e) {
      shift = e - 1;  // a subnormal result: exponent field 0, no implicit bit, no rounding
    }
    e -= shift;
    s <<= static_cast<unsigned>(shift);
  }
  const std::uint64_t low = s & 0x3FFU;
  std::uint64_t m = (s + 0x200U) >> 10U;  // in [2^52, 2^53], or below 2^52 if subnormal
  if (low == 0x200U) {
    m &= ~std::uint64_t{1};  // a tie: to even
  }
  // The implicit bit adds one to the exponent field, and a rounding carry to 2^53 one more.
  const std::uint64_t magnitude = (static_cast<std::uint64_t>(e - 1) << 52U) + m;
  if (magnitude >= (kExponentMax << 52U)) {
    return sign | (kExponentMax << 52U);  // overflow to infinity
  }
  return sign | magnitude;
}

// a - b.
[[nodiscard]] constexpr std::uint64_t subtract(std::uint64_t a, std::uint64_t b) {
  return add(a, b ^ kSignBit);
}

// a / b for two normal operands whose quotient is normal: writes the quotient, rounded to nearest
// even, and returns true; returns false (and writes nothing) for every other pair, which the
// caller's general routine takes (zeros, subnormals, infinities, NaN, quotients that overflow or
// fall into the subnormal range, whose exponent this path does not reach: the biased exponent of
// the quotient's leading bit must lie in 1..2045). Written for 32-bit processors, where a 64-bit
// division is a library call: the quotient comes from a reciprocal by multiplications only.
//
// With the significands ma, mb in [2^52, 2^53), ma doubled when below mb, the quotient's 54-bit
// truncation is Q = floor(ma 2^53 / mb) in [2^53, 2^54): 53 bits of significand and the round
// bit, with the remainder ma 2^53 - Q mb as the sticky bit. For d = mb 2^11 in [2^63, 2^64) the
// reciprocal R = 2^127 / d = 2^116 / mb is approximated from below: r0 from a 32-bit division of
// 2^31 by the top 16 bits of d plus one, within 2^-14 relative; then two Newton steps
//   r <- r + floor(r floor((2^127 - d r) / 2^64) / 2^63),
// each of which stays at or below R and squares the relative error (plus at most 3 units of the
// truncations): within 2^-55.9. Then floor(ma r / 2^63) is Q, Q - 1 or Q - 2, and the remainder,
// exact in 64 bits, corrects it with two conditional steps. (An exact quotient is never a tie:
// its last bit is 0.)
[[nodiscard]] constexpr bool divide_normal(std::uint64_t a, std::uint64_t b,
                                           std::uint64_t& quotient) {
  constexpr std::uint64_t kImplicit = std::uint64_t{1} << 52U;
  const std::uint64_t ea = detail::exponent_field(a);
  const std::uint64_t eb = detail::exponent_field(b);
  if (ea - 1U >= kExponentMax - 1U || eb - 1U >= kExponentMax - 1U) {
    return false;  // not both normal
  }
  std::uint64_t ma = (a & kFractionMask) | kImplicit;
  const std::uint64_t mb = (b & kFractionMask) | kImplicit;
  // The biased exponent of the quotient's leading bit.
  auto e = static_cast<std::int64_t>(ea) - static_cast<std::int64_t>(eb) + 1023;
  if (ma < mb) {
    ma <<= 1U;
    e -= 1;
  }
  if (e < 1 || e > 2045) {
    return false;
  }
  const std::uint64_t d = mb << 11U;
  const auto d16 = static_cast<std::uint32_t>(d >> 48U);
  std::uint64_t r = static_cast<std::uint64_t>(0x80000000U / (d16 + 1U)) << 48U;
  for (int step = 0; step < 2; ++step) {
    const sins::detail::U128 dr =
        sins::detail::wide_mul<sins::detail::U128>(d, r);  // at most 2^127
    const std::uint64_t error_hi =
        (std::uint64_t{1} << 63U) - dr.hi - (dr.lo != 0U ? 1U : 0U);  // (2^127 - d r) / 2^64
    const sins::detail::U128 correction = sins::detail::wide_mul<sins::detail::U128>(r, error_hi);
    r += (correction.hi << 1U) | (correction.lo >> 63U);
  }
  const sins::detail::U128 qr = sins::detail::wide_mul<sins::detail::U128>(ma, r);
  std::uint64_t q = (qr.hi << 1U) | (qr.lo >> 63U);
  // ma 2^53 - q mb is below 3 mb < 2^64, so the low words give it exactly.
  std::uint64_t remainder = (ma << 53U) - q * mb;
  for (int fix = 0; fix < 2; ++fix) {
    const bool over = remainder >= mb;
    remainder -= over ? mb : 0U;
    q += over ? 1U : 0U;
  }
  std::uint64_t significand = q >> 1U;  // [2^52, 2^53)
  const bool round_bit = (q & 1U) != 0U;
  if (round_bit && (remainder != 0U || (significand & 1U) != 0U)) {
    ++significand;  // a carry into bit 53 raises the exponent by one
  }
  // The implicit bit of the significand adds 1 to the exponent field e - 1.
  quotient = ((a ^ b) & kSignBit) + ((static_cast<std::uint64_t>(e - 1) << 52U) + significand);
  return true;
}

// Conversions to binary64: exact for binary32 and 32-bit integers, rounded to nearest even for
// 64-bit integers.
[[nodiscard]] constexpr std::uint64_t from_binary32(std::uint32_t f) {
  const std::uint64_t sign = static_cast<std::uint64_t>(f >> 31U) << 63U;
  const std::uint32_t e = (f >> 23U) & 0xFFU;
  const std::uint64_t fraction = f & 0x7FFFFFU;
  if (e == 0xFFU) {  // infinity, or NaN quieted with its payload kept
    return sign | (kExponentMax << 52U) | (fraction << 29U) | (fraction != 0U ? kQuietBit : 0U);
  }
  if (e == 0U) {
    if (fraction == 0U) {
      return sign;
    }
    // Subnormal binary32: value = fraction * 2^-149, a normal binary64.
    const int lead = 63 - std::countl_zero(fraction);
    const auto e64 = static_cast<std::uint64_t>(1023 - 149 + lead);
    return sign | (e64 << 52U) | ((fraction << static_cast<unsigned>(52 - lead)) & kFractionMask);
  }
  return sign | (static_cast<std::uint64_t>(e - 127U + 1023U) << 52U) | (fraction << 29U);
}

[[nodiscard]] constexpr std::uint64_t from_int64(std::int64_t i) {
  const std::uint64_t magnitude =
      i < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(i) : static_cast<std::uint64_t>(i);
  return detail::from_magnitude(i < 0 ? kSignBit : 0U, magnitude);
}

[[nodiscard]] constexpr std::uint64_t from_uint64(std::uint64_t u) {
  return detail::from_magnitude(0U, u);
}

}  // namespace sins::platform::soft_binary64
