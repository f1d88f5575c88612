// Binary fixed-point numbers: Fixed<Storage, FracBits, Overflow>.
//
// value = raw * 2^-FracBits, raw a two's-complement std::int32_t or std::int64_t.
//
// Arithmetic rules (the same bits on every compiler and processor):
//   + and -   exact, unless the result leaves the storage range (overflow).
//   * and /   computed exactly on a double-width intermediate (64 bits for int32 storage,
//             128 bits for int64 storage, see wide_int.hpp) and rounded once to nearest, ties to
//             even. Rounding is applied to the magnitude, which is the same as ties-to-even on the
//             signed value because that rule is symmetric.
//   casts     fixed_cast<To>(x) and mul<To>(a, b) / div<To>(a, b) between formats round the same
//   way.
//
// Overflow is a policy:
//   saturate  (default) clamps to max()/min() and raises FixedStatus::overflow;
//   wrap      keeps the low bits (two's complement, computed in unsigned arithmetic) and also
//   raises
//             FixedStatus::overflow, so an overflow is never silent.
// Division by zero raises FixedStatus::divide_by_zero and gives max()/min() by the sign of the
// dividend (0 for 0/0) under saturate, and 0 under wrap. No operation has undefined behaviour.
//
// The status is sticky, like the IEEE-754 exception flags: it accumulates until the caller reads
// and clears it (fixed_status(), clear_fixed_status()). It is one word per program: a navigation
// task owns it while it runs. In a constant expression an overflow is a compile error instead.
#pragma once

#include <cstdint>
#include <limits>
#include <type_traits>

#include "sins/scalar/decimal.hpp"
#include "sins/scalar/wide_int.hpp"

namespace sins {

// Sticky status bits raised by fixed-point arithmetic.
enum class FixedStatus : std::uint32_t {
  none = 0U,
  overflow = 1U << 0U,
  divide_by_zero = 1U << 1U,
  invalid = 1U << 2U,  // NaN converted to fixed point
};

namespace detail {
inline constinit std::uint32_t fixed_status_word = 0U;

// Non-constexpr on purpose: reaching it during constant evaluation is a compile error, which is how
// an overflowing constant expression is reported.
inline void fixed_overflow_in_constant_expression() {}

// Raises `flag` when `condition` holds, without a branch at run time.
constexpr void record_fixed_status(bool condition, FixedStatus flag) {
  if (std::is_constant_evaluated()) {
    if (condition) {
      fixed_overflow_in_constant_expression();
    }
  } else {
    fixed_status_word |= static_cast<std::uint32_t>(condition) * static_cast<std::uint32_t>(flag);
  }
}

constexpr void raise_fixed_status(FixedStatus flag) {
  if (std::is_constant_evaluated()) {
    if (flag != FixedStatus::none) {
      fixed_overflow_in_constant_expression();
    }
  } else {
    fixed_status_word |= static_cast<std::uint32_t>(flag);
  }
}
}  // namespace detail

// The accumulated status bits (a FixedStatus mask).
[[nodiscard]] inline std::uint32_t fixed_status() {
  return detail::fixed_status_word;
}

// True when `flag` has been raised since the last clear.
[[nodiscard]] inline bool fixed_status_raised(FixedStatus flag) {
  return (detail::fixed_status_word & static_cast<std::uint32_t>(flag)) != 0U;
}

inline void clear_fixed_status() {
  detail::fixed_status_word = 0U;
}

// Overflow policies.
struct saturate {
  static constexpr bool saturates = true;
};
struct wrap {
  static constexpr bool saturates = false;
};

template <class Storage, int FracBits, class Overflow = saturate>
class Fixed;

namespace detail {

template <class S>
struct FixedStorageTraits;
template <>
struct FixedStorageTraits<std::int32_t> {
  using unsigned_type = std::uint32_t;
  using wide_type = std::uint64_t;
};
template <>
struct FixedStorageTraits<std::int64_t> {
  using unsigned_type = std::uint64_t;
  using wide_type = DefaultU128;
};

template <class S>
using UnsignedOf = typename FixedStorageTraits<S>::unsigned_type;

// |x| as an unsigned number; exact for the most negative value too. Branch-free.
template <class S>
[[nodiscard]] constexpr UnsignedOf<S> magnitude(S x) {
  using U = UnsignedOf<S>;
  const U negative_mask = static_cast<U>(U{0} - static_cast<U>(x < 0));
  return static_cast<U>((static_cast<U>(x) ^ negative_mask) - negative_mask);
}

// Selects `if_true` or `if_false` by `condition` with masks rather than a branch, so that the
// saturating path costs the same instructions as the normal one (constant cost per cycle).
template <class U>
[[nodiscard]] constexpr U select_bits(bool condition, U if_true, U if_false) {
#if defined(__x86_64__)
  // x86-64: a conditional move (CMOV). Both operands first pass through an empty asm statement,
  // so they are computed into registers before the select: without it the compiler may move the
  // work of one side (a saturation bound) behind a branch, whose cost then depends on the data.
  // The cycle-cost tests check that it does not.
  if constexpr (sizeof(U) == 4 || sizeof(U) == 8) {
    if (!std::is_constant_evaluated()) {
      asm("" : "+r"(if_true), "+r"(if_false));
      return condition ? if_true : if_false;
    }
  }
#endif
  const U mask = static_cast<U>(U{0} - static_cast<U>(condition));
  return static_cast<U>((if_true & mask) | (if_false & static_cast<U>(~mask)));
}

// The signed storage value for a wide magnitude and a sign, with the overflow policy applied.
// Branch-free: the same instructions whether or not the value overflows.
template <class S, class Overflow, class W>
[[nodiscard]] constexpr S narrow(W mag, bool negative) {
  using U = UnsignedOf<S>;
  constexpr U kMaxPositive = static_cast<U>(std::numeric_limits<S>::max());
  // The largest magnitude of the sign: max for positive, |min| = max + 1 for negative.
  const U limit = static_cast<U>(kMaxPositive + static_cast<U>(negative));
  const bool overflow = !wide_le(mag, limit);
  record_fixed_status(overflow, FixedStatus::overflow);
  const U negative_mask = static_cast<U>(U{0} - static_cast<U>(negative));
  const U low = static_cast<U>(low_word(mag));
  const U wrapped = static_cast<U>((low ^ negative_mask) - negative_mask);
  if constexpr (Overflow::saturates) {
    // `limit` as a bit pattern is max() for positive and min() for negative results.
    return static_cast<S>(select_bits(overflow, limit, wrapped));
  } else {
    return static_cast<S>(wrapped);
  }
}

// The magnitude form of mul_raw: |a| |b| on the wide type, rounded, then signed.
template <class W, class SR, class Overflow, class SA, class SB>
[[nodiscard]] constexpr SR mul_raw_magnitude(SA a, SB b, int fa, int fb, int fr) {
  using N = std::conditional_t<(sizeof(SA) > sizeof(SB)), UnsignedOf<SA>, UnsignedOf<SB>>;
  const bool negative = (a < 0) != (b < 0);
  const W product = wide_mul<W>(static_cast<N>(magnitude(a)), static_cast<N>(magnitude(b)));
  return narrow<SR, Overflow>(shr_round_even(product, static_cast<unsigned>(fa + fb - fr)),
                              negative);
}

// Raw result of a product: (a * 2^-fa) * (b * 2^-fb) expressed with `fr` fractional bits,
// rounded to nearest even. Requires fr <= fa + fb. W is the wide type; exposed so that the tests
// can run the native and the portable 128-bit paths against each other.
//
// With a built-in wide type (std::uint64_t, unsigned __int128) the product is formed signed and
// rounded by shr_round_even_signed: fewer instructions than the magnitude form, and the same
// result, since rounding to nearest even is symmetric. The tests run both forms against each other.
template <class W>
struct SignedWide {
  using type = void;  // no signed counterpart: the magnitude form is used
};
template <>
struct SignedWide<std::uint64_t> {
  using type = std::int64_t;
};
#if SINS_HAVE_NATIVE_INT128
template <>
struct SignedWide<NativeU128> {
  __extension__ using type = __int128;
};
#endif

// The signed wide value q narrowed to SR with the overflow policy: q fits iff sign-extending its
// low word gives q back; otherwise saturation takes max() or min() by the sign of q (the bound
// ~0 ^ max = min for negative q, 0 ^ max = max otherwise). Branch-free.
template <class SR, class Overflow, class I>
[[nodiscard]] constexpr SR narrow_signed(I q) {
  using U = UnsignedOf<SR>;
  const auto low = static_cast<U>(q);
  const bool overflow = static_cast<I>(static_cast<SR>(low)) != q;
  record_fixed_status(overflow, FixedStatus::overflow);
  if constexpr (Overflow::saturates) {
    constexpr U kMaxPositive = static_cast<U>(std::numeric_limits<SR>::max());
    const U bound = static_cast<U>(static_cast<U>(q >> (sizeof(I) * 8U - 1U)) ^ kMaxPositive);
    return static_cast<SR>(select_bits(overflow, bound, low));
  } else {
    return static_cast<SR>(low);
  }
}

// floor(x / 2^shift) rounded to nearest, ties to even, for a signed wide x and 1 <= shift < bits,
// as one addition and one arithmetic shift: with q0 = floor(x / 2^shift) and b its lowest bit,
//   round(x / 2^shift) = floor((x + 2^(shift-1) - 1 + b) / 2^shift).
// (Remainder r below one half: the addend keeps the sum below the next multiple; above one half
// it reaches it; exactly one half: it reaches it iff b = 1, i.e. q0 odd.) |x| + 2^shift must fit I.
template <class I, class W>
[[nodiscard]] constexpr I shr_round_even_signed(I x, unsigned shift) {
  const auto bits = static_cast<W>(x);
  if constexpr (sizeof(W) > sizeof(std::uint64_t)) {
    if (shift < 64U) {
      // The addend fits one word: one add with carry instead of two wide additions.
      const auto low = static_cast<std::uint64_t>(bits);
      const std::uint64_t addend =
          ((std::uint64_t{1} << (shift - 1U)) - 1U) + ((low >> shift) & 1U);
      return static_cast<I>(static_cast<I>(static_cast<W>(bits + static_cast<W>(addend))) >> shift);
    }
  }
  const W floor_bit = static_cast<W>(static_cast<W>(bits >> shift) & 1U);
  const W half_minus_one = static_cast<W>((W{1} << (shift - 1U)) - 1U);
  return static_cast<I>(static_cast<I>(static_cast<W>(bits + half_minus_one + floor_bit)) >> shift);
}

// Signed 64 x 64 -> 128-bit product on the portable U128 (the q64 formats on 32-bit processors):
// the product of the two's-complement patterns, corrected by
//   a b = ua ub - 2^64 (ub if a < 0) - 2^64 (ua if b < 0)   (mod 2^128),
// which is exact since |a b| <= 2^126. No magnitudes, no branch.
// All of it in unsigned words: an arithmetic shift is sar_word, a sign is sign_word.
[[nodiscard]] SINS_FIXED_INLINE constexpr std::uint64_t sign_word(std::uint64_t x) {
  return std::uint64_t{0} - (x >> 63U);  // all ones for a negative two's-complement word
}

// floor(x / 2^s) of a two's-complement word, 0 <= s < 64 (an arithmetic shift).
[[nodiscard]] SINS_FIXED_INLINE constexpr std::uint64_t sar_word(std::uint64_t x, unsigned s) {
  return s == 0U ? x : (x >> s) | (sign_word(x) << (64U - s));
}

[[nodiscard]] SINS_FIXED_INLINE constexpr U128 signed_wide_mul(std::int64_t a, std::int64_t b) {
  using u64 = std::uint64_t;
  const auto ua = static_cast<u64>(a);
  const auto ub = static_cast<u64>(b);
#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
  // Armv7E-M (Cortex-M4/M7): the same product with UMULL and UMAAL, which add two 32-bit words
  // to a 32 x 32 -> 64 product without a carry out ((2^32 - 1)^2 + 2 (2^32 - 1) = 2^64 - 1):
  //   w1:w0 = a0 b0;  w3:w2 = a0 b1;  w2:w1 = a1 b0 + w1 + w2;  w3:w2 = a1 b1 + w2 + w3,
  // then the sign correction on the high words. Bit for bit the portable result below.
  if (!std::is_constant_evaluated()) {
    const auto a0 = static_cast<std::uint32_t>(ua);
    const auto a1 = static_cast<std::uint32_t>(ua >> 32U);
    const auto b0 = static_cast<std::uint32_t>(ub);
    const auto b1 = static_cast<std::uint32_t>(ub >> 32U);
    std::uint32_t w0 = 0;
    std::uint32_t w1 = 0;
    std::uint32_t w2 = 0;
    std::uint32_t w3 = 0;
    std::uint32_t t = 0;
    asm("umull %[w0], %[w1], %[a0], %[b0]\n\t"
        "umull %[w2], %[w3], %[a0], %[b1]\n\t"
        "umaal %[w1], %[w2], %[a1], %[b0]\n\t"
        "umaal %[w2], %[w3], %[a1], %[b1]\n\t"
        "and   %[t], %[b0], %[a1], asr #31\n\t"
        "subs  %[w2], %[w2], %[t]\n\t"
        "and   %[t], %[b1], %[a1], asr #31\n\t"
        "sbc   %[w3], %[w3], %[t]\n\t"
        "and   %[t], %[a0], %[b1], asr #31\n\t"
        "subs  %[w2], %[w2], %[t]\n\t"
        "and   %[t], %[a1], %[b1], asr #31\n\t"
        "sbc   %[w3], %[w3], %[t]"
        : [w0] "=&r"(w0), [w1] "=&r"(w1), [w2] "=&r"(w2), [w3] "=&r"(w3), [t] "=&r"(t)
        : [a0] "r"(a0), [a1] "r"(a1), [b0] "r"(b0), [b1] "r"(b1)
        : "cc");
    return {(static_cast<u64>(w3) << 32U) | w2, (static_cast<u64>(w1) << 32U) | w0};
  }
#endif
  U128 p = wide_mul<U128>(ua, ub);
  p.hi = p.hi - (ub & sign_word(ua)) - (ua & sign_word(ub));
  return p;
}

// floor(x / 2^shift) rounded to nearest, ties to even, of a two's-complement U128, 0 <= shift <=
// 126, by the rule of shr_round_even_signed (one addition of 2^(shift-1) - 1 + bit `shift` of x,
// one arithmetic shift). |x| + 2^shift must stay below 2^127.
[[nodiscard]] SINS_FIXED_INLINE constexpr U128 sar_round_even(U128 x, unsigned shift) {
  using u64 = std::uint64_t;
  if (shift == 0U) {
    return x;
  }
  if (shift < 64U) {
    const u64 addend = ((u64{1} << (shift - 1U)) - 1U) + ((x.lo >> shift) & 1U);
    const u64 lo = x.lo + addend;
    const u64 hi = x.hi + static_cast<u64>(lo < addend);
    return {sar_word(hi, shift), (lo >> shift) | (hi << (64U - shift))};
  }
  const unsigned high_shift = shift - 64U;
  const U128 one{0U, 1U};
  const U128 addend = add(sub(shl(one, shift - 1U), one), U128{0U, (x.hi >> high_shift) & 1U});
  const U128 sum = add(x, addend);
  return {sign_word(sum.hi), sar_word(sum.hi, high_shift)};
}

// A two's-complement U128 narrowed to 64 bits with the overflow policy, as narrow_signed does: it
// fits iff its high word is the sign extension of its low word; otherwise saturation takes the
// bound of `toward_negative`.
template <class Overflow>
[[nodiscard]] SINS_FIXED_INLINE constexpr std::int64_t narrow_two_word(U128 q,
                                                                       bool toward_negative) {
  using u64 = std::uint64_t;
  const bool overflow = q.hi != sign_word(q.lo);
  record_fixed_status(overflow, FixedStatus::overflow);
  if constexpr (Overflow::saturates) {
    constexpr u64 kMaxPositive = static_cast<u64>(std::numeric_limits<std::int64_t>::max());
    const u64 bound = kMaxPositive + static_cast<u64>(toward_negative);
#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
    // Two conditional moves in an IT block: fewer instructions than select_bits' masks, and,
    // unlike a conditional expression left to the compiler, never a branch.
    if (!std::is_constant_evaluated()) {
      auto lo = static_cast<std::uint32_t>(q.lo);
      auto hi = static_cast<std::uint32_t>(q.lo >> 32U);
      asm("cmp   %[overflow], #0\n\t"
          "itt   ne\n\t"
          "movne %[lo], %[bound_lo]\n\t"
          "movne %[hi], %[bound_hi]"
          : [lo] "+&r"(lo), [hi] "+&r"(hi)
          : [overflow] "r"(static_cast<std::uint32_t>(overflow)),
            [bound_lo] "r"(static_cast<std::uint32_t>(bound)),
            [bound_hi] "r"(static_cast<std::uint32_t>(bound >> 32U))
          : "cc");
      return static_cast<std::int64_t>((static_cast<u64>(hi) << 32U) | lo);
    }
#endif
    return static_cast<std::int64_t>(select_bits(overflow, bound, q.lo));
  } else {
    return static_cast<std::int64_t>(q.lo);
  }
}

#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
// Armv7E-M, saturating, 32 < shift < 64: a two's-complement 128-bit value w3:w2:w1:w0 (32-bit
// words) rounded to nearest even after a right shift by `shift`, narrowed to 64 bits, and
// saturated to the bound of the sign of `sign_source` when it does not fit. With k = shift - 32:
//   round: add 2^(shift-1) - 1 + b, b = bit k of w1 (sar_round_even's rule): 2^(k-1) - 1 to
//          w1 and 2^32 - 1 + b to w0, whose carry is (w0 != 0 or b = 1);
//   shift: lo = w1 >> k | w2 << (32 - k), hi = w2 >> k | w3 << (32 - k);
//   fits iff w3 >> k (arithmetic) is the sign extension of hi (narrow_two_word's test).
// The same bits as sar_round_even then narrow_two_word with toward_negative = (sign_source < 0),
// with shifts by registers (no immediates needed). Raises FixedStatus::overflow.
[[nodiscard]] SINS_FIXED_INLINE inline std::int64_t armv7em_round_narrow(
    std::uint32_t w0, std::uint32_t w1, std::uint32_t w2, std::uint32_t w3,
    std::uint32_t sign_source, unsigned shift) {
  const std::uint32_t k = shift - 32U;
  const std::uint32_t k_complement = 32U - k;
  const std::uint32_t half_minus_one = (std::uint32_t{1} << (k - 1U)) - 1U;
  std::uint32_t t = 0;
  std::uint32_t sign = 0;
  std::uint32_t overflow = 0;
  asm("lsr   %[t], %[w1], %[k]\n\t"
      "and   %[t], %[t], #1\n\t"
      "orr   %[t], %[t], %[w0]\n\t"
      "cmp   %[t], #1\n\t"
      "adcs  %[w1], %[w1], %[hm1]\n\t"
      "adcs  %[w2], %[w2], #0\n\t"
      "adc   %[w3], %[w3], #0\n\t"
      "lsr   %[w1], %[w1], %[k]\n\t"
      "lsl   %[t], %[w2], %[nk]\n\t"
      "orr   %[w1], %[w1], %[t]\n\t"
      "lsr   %[w2], %[w2], %[k]\n\t"
      "lsl   %[t], %[w3], %[nk]\n\t"
      "orr   %[w2], %[w2], %[t]\n\t"
      "asr   %[sign], %[src], #31\n\t"
      "asr   %[t], %[w3], %[k]\n\t"
      "mov   %[overflow], #0\n\t"
      "cmp   %[t], %[w2], asr #31\n\t"
      "itttt ne\n\t"
      "mvnne %[w1], %[sign]\n\t"
      "eorne %[w2], %[sign], #0x80000000\n\t"
      "mvnne %[w2], %[w2]\n\t"
      "movne %[overflow], #1"
      : [w1] "+&r"(w1), [w2] "+&r"(w2), [w3] "+&r"(w3), [t] "=&r"(t), [sign] "=&r"(sign),
        [overflow] "=&r"(overflow)
      : [w0] "r"(w0), [src] "r"(sign_source), [k] "r"(k), [nk] "r"(k_complement),
        [hm1] "r"(half_minus_one)
      : "cc");
  record_fixed_status(overflow != 0U, FixedStatus::overflow);
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(w2) << 32U) | w1);
}

// Armv7E-M, saturating: p0 + p1 + p2 for 36 <= shift <= 62, or p0 - p1 for kDifference and
// 36 <= shift <= 63, of the signed products p_i = a_i b_i, summed modulo 2^128 in 32-bit words
// with ADDS/ADCS (SUBS/SBCS), then rounded and narrowed by armv7em_round_narrow: the same bits as
// round_wrapped_sum_of_products_two_word (and, for a difference, which cannot wrap since
// |p0 - p1| < 2^127, as round_sum_of_products_portable at shift 63). Its saturation sign comes from
// G = sum (p_i >> 65), here from G' = sum +-(w3_i >> 1) (w3_i the top word of p_i, |w3_i| <= 2^30,
// so G' fits 32 bits): each term is within one of p_i / 2^97, so S / 2^97 lies within 3 of G',
// while a sum that overflows has |S| / 2^97 >= 2^(shift-34) - 2^-34 >= 4 - 2^-34 for shift >= 36;
// G' then has the sign of S.
// With `sum_low` given (fixed_dot3_with_feedback), `carried` (|carried| <= 2^62) joins the sum
// and not G': it moves S / 2^97 by at most 2^-35, which the margin above absorbs; `sum_low`
// receives the low 64 bits of the sum before rounding. Without it, `carried` is ignored.
template <bool kDifference>
[[nodiscard]] SINS_FIXED_INLINE inline std::int64_t armv7em_dot_two_word(
    std::int64_t a0, std::int64_t b0, std::int64_t a1, std::int64_t b1, std::int64_t a2,
    std::int64_t b2, unsigned shift, std::int64_t carried = 0, std::uint64_t* sum_low = nullptr) {
  const U128 p0 = signed_wide_mul(a0, b0);
  auto s0 = static_cast<std::uint32_t>(p0.lo);
  auto s1 = static_cast<std::uint32_t>(p0.lo >> 32U);
  auto s2 = static_cast<std::uint32_t>(p0.hi);
  auto s3 = static_cast<std::uint32_t>(p0.hi >> 32U);
  auto g = static_cast<std::uint32_t>(static_cast<std::int32_t>(s3) >> 1);
  // The 128-bit sum in one carry chain; the top words for G' in C++ (an ADD with ASR #1). Only
  // the first three words are written before an input is read: they are early-clobber.
  const auto accumulate = [&](const U128& p, bool subtract) {
    const auto q0 = static_cast<std::uint32_t>(p.lo);
    const auto q1 = static_cast<std::uint32_t>(p.lo >> 32U);
    const auto q2 = static_cast<std::uint32_t>(p.hi);
    const auto q3 = static_cast<std::uint32_t>(p.hi >> 32U);
    if (subtract) {
      asm("subs  %[s0], %[s0], %[q0]\n\t"
          "sbcs  %[s1], %[s1], %[q1]\n\t"
          "sbcs  %[s2], %[s2], %[q2]\n\t"
          "sbc   %[s3], %[s3], %[q3]"
          : [s0] "+&r"(s0), [s1] "+&r"(s1), [s2] "+&r"(s2), [s3] "+r"(s3)
          : [q0] "r"(q0), [q1] "r"(q1), [q2] "r"(q2), [q3] "r"(q3)
          : "cc");
      g = static_cast<std::uint32_t>(
          g - static_cast<std::uint32_t>(static_cast<std::int32_t>(q3) >> 1));
    } else {
      asm("adds  %[s0], %[s0], %[q0]\n\t"
          "adcs  %[s1], %[s1], %[q1]\n\t"
          "adcs  %[s2], %[s2], %[q2]\n\t"
          "adc   %[s3], %[s3], %[q3]"
          : [s0] "+&r"(s0), [s1] "+&r"(s1), [s2] "+&r"(s2), [s3] "+r"(s3)
          : [q0] "r"(q0), [q1] "r"(q1), [q2] "r"(q2), [q3] "r"(q3)
          : "cc");
      g = static_cast<std::uint32_t>(
          g + static_cast<std::uint32_t>(static_cast<std::int32_t>(q3) >> 1));
    }
  };
  accumulate(signed_wide_mul(a1, b1), kDifference);
  if constexpr (!kDifference) {
    accumulate(signed_wide_mul(a2, b2), false);
  } else {
    (void)a2;
    (void)b2;
  }
  if (sum_low != nullptr) {  // known at compile time: the carried form gives both
    const auto c = static_cast<std::uint64_t>(carried);
    const std::uint32_t g_before = g;
    accumulate(U128{sign_word(c), c}, false);
    g = g_before;
    *sum_low = (static_cast<std::uint64_t>(s1) << 32U) | s0;
  }
  return armv7em_round_narrow(s0, s1, s2, s3, g, shift);
}
#endif

#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
// Armv7E-M: a + b (a - b for kSubtract) of 64-bit fixed-point raw values, saturating: one
// ADDS/ADCS (SUBS/SBCS) pair, whose V flag is the signed overflow, and on overflow the bound of
// a's sign (the only direction an overflowing sum or difference can take) by four conditional
// instructions. The same bits and status as Fixed's portable operator+ and operator-.
template <bool kSubtract>
[[nodiscard]] SINS_FIXED_INLINE inline std::int64_t armv7em_add_saturate(std::int64_t a,
                                                                         std::int64_t b) {
  auto lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(a));
  auto hi = static_cast<std::uint32_t>(static_cast<std::uint64_t>(a) >> 32U);
  const auto b_lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(b));
  const auto b_hi = static_cast<std::uint32_t>(static_cast<std::uint64_t>(b) >> 32U);
  std::uint32_t sign = 0;
  std::uint32_t overflow = 0;
  if constexpr (kSubtract) {
    asm("asr   %[sign], %[hi], #31\n\t"
        "subs  %[lo], %[lo], %[b_lo]\n\t"
        "sbcs  %[hi], %[hi], %[b_hi]\n\t"
        "mov   %[overflow], #0\n\t"
        "itttt vs\n\t"
        "mvnvs %[lo], %[sign]\n\t"
        "eorvs %[hi], %[sign], #0x80000000\n\t"
        "mvnvs %[hi], %[hi]\n\t"
        "movvs %[overflow], #1"
        : [lo] "+&r"(lo), [hi] "+&r"(hi), [sign] "=&r"(sign), [overflow] "=&r"(overflow)
        : [b_lo] "r"(b_lo), [b_hi] "r"(b_hi)
        : "cc");
  } else {
    asm("asr   %[sign], %[hi], #31\n\t"
        "adds  %[lo], %[lo], %[b_lo]\n\t"
        "adcs  %[hi], %[hi], %[b_hi]\n\t"
        "mov   %[overflow], #0\n\t"
        "itttt vs\n\t"
        "mvnvs %[lo], %[sign]\n\t"
        "eorvs %[hi], %[sign], #0x80000000\n\t"
        "mvnvs %[hi], %[hi]\n\t"
        "movvs %[overflow], #1"
        : [lo] "+&r"(lo), [hi] "+&r"(hi), [sign] "=&r"(sign), [overflow] "=&r"(overflow)
        : [b_lo] "r"(b_lo), [b_hi] "r"(b_hi)
        : "cc");
  }
  record_fixed_status(overflow != 0U, FixedStatus::overflow);
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(hi) << 32U) | lo);
}
#endif

// The signed form of mul_raw on the portable U128, for 64-bit operands and result: about a third
// of the instructions of the magnitude form on the Cortex-M4F. `shift` is 0..126.
template <class Overflow>
[[nodiscard]] SINS_FIXED_INLINE constexpr std::int64_t mul_raw_two_word(std::int64_t a,
                                                                        std::int64_t b,
                                                                        unsigned shift) {
#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
  // Armv7E-M, saturating, 32 < shift < 64 (every q64 product): after signed_wide_mul's product,
  // rounding, shift, overflow test and saturation in one block (armv7em_round_narrow, with the
  // product's own sign).
  if constexpr (Overflow::saturates) {
    if (!std::is_constant_evaluated() && shift > 32U && shift < 64U) {
      const U128 p = signed_wide_mul(a, b);
      const auto w3 = static_cast<std::uint32_t>(p.hi >> 32U);
      return armv7em_round_narrow(static_cast<std::uint32_t>(p.lo),
                                  static_cast<std::uint32_t>(p.lo >> 32U),
                                  static_cast<std::uint32_t>(p.hi), w3, w3, shift);
    }
  }
#endif
  const U128 q = sar_round_even(signed_wide_mul(a, b), shift);
  return narrow_two_word<Overflow>(q, is_negative(q));
}

template <class W, class SR, class Overflow, class SA, class SB>
[[nodiscard]] SINS_FIXED_INLINE constexpr SR mul_raw(SA a, SB b, int fa, int fb, int fr) {
  using I = typename SignedWide<W>::type;
  if constexpr (std::is_same_v<W, U128> && std::is_same_v<SA, std::int64_t> &&
                std::is_same_v<SB, std::int64_t> && std::is_same_v<SR, std::int64_t>) {
    return mul_raw_two_word<Overflow>(a, b, static_cast<unsigned>(fa + fb - fr));
  } else if constexpr (std::is_void_v<I>) {
    return mul_raw_magnitude<W, SR, Overflow>(a, b, fa, fb, fr);
  } else {
    // |a b| <= 2^(2n-2) for n-bit operands, so the rounding addend cannot overflow I.
    const auto shift = static_cast<unsigned>(fa + fb - fr);
    const I product = static_cast<I>(static_cast<I>(a) * static_cast<I>(b));
    const I q = shift == 0U ? product : shr_round_even_signed<I, W>(product, shift);
    return narrow_signed<SR, Overflow>(q);
  }
}

// a b + carried for 64-bit raw values, exactly, rounded to nearest even after a right shift by
// `shift` (1 <= shift <= 62) and narrowed to 64 bits with the overflow policy; the low 64 bits of
// the sum before rounding go to `sum_low`. |a b| <= 2^126 and |carried| <= 2^62, so the sum never
// leaves the signed 128-bit range. W selects the native or the portable two-word path.
template <class W, class Overflow>
[[nodiscard]] SINS_FIXED_INLINE constexpr std::int64_t mul_raw_carried(
    std::int64_t a, std::int64_t b, unsigned shift, std::int64_t carried, std::uint64_t& sum_low) {
  using I = typename SignedWide<W>::type;
  if constexpr (std::is_void_v<I>) {
    const auto c = static_cast<std::uint64_t>(carried);
    const U128 sum = add(signed_wide_mul(a, b), U128{sign_word(c), c});
    sum_low = sum.lo;
#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
    // Armv7E-M, saturating, 32 < shift < 64: rounded and narrowed in one block, as a product is
    // (mul_raw_two_word); the sum cannot wrap, so its top word has its sign.
    if constexpr (Overflow::saturates) {
      if (!std::is_constant_evaluated() && shift > 32U && shift < 64U) {
        const auto w3 = static_cast<std::uint32_t>(sum.hi >> 32U);
        return armv7em_round_narrow(static_cast<std::uint32_t>(sum.lo),
                                    static_cast<std::uint32_t>(sum.lo >> 32U),
                                    static_cast<std::uint32_t>(sum.hi), w3, w3, shift);
      }
    }
#endif
    const U128 q = sar_round_even(sum, shift);
    return narrow_two_word<Overflow>(q, is_negative(q));
  } else {
    const I sum = static_cast<I>(static_cast<I>(a) * static_cast<I>(b) + static_cast<I>(carried));
    sum_low = static_cast<std::uint64_t>(static_cast<W>(sum));
    return narrow_signed<std::int64_t, Overflow>(shr_round_even_signed<I, W>(sum, shift));
  }
}

// Raw result of a quotient: (a * 2^-fa) / (b * 2^-fb) with `fr` fractional bits, rounded to nearest
// even. Requires 0 <= fr - fa + fb and that |a| * 2^(fr - fa + fb) fits the wide type.
template <class W, class SR, class Overflow, class SA, class SB>
[[nodiscard]] constexpr SR div_raw(SA a, SB b, int fa, int fb, int fr) {
  using N = std::conditional_t<(sizeof(SA) > sizeof(SB)), UnsignedOf<SA>, UnsignedOf<SB>>;
  if (b == 0) {
    raise_fixed_status(FixedStatus::divide_by_zero);
    if constexpr (Overflow::saturates) {
      if (a == 0) {
        return SR{0};
      }
      return a < 0 ? std::numeric_limits<SR>::min() : std::numeric_limits<SR>::max();
    } else {
      return SR{0};
    }
  }
  const bool negative = (a < 0) != (b < 0);
  const N den = static_cast<N>(magnitude(b));
  const W num = shl(widen<W>(magnitude(a)), static_cast<unsigned>(fr - fa + fb));
  auto [quotient, remainder] = divmod(num, den);
  // Round to nearest even: compare the remainder with den/2 without overflowing (2r vs den).
  const N rest = static_cast<N>(den - remainder);
  const bool odd = (low_word(quotient) & 1U) != 0U;
  if (remainder > rest || (remainder == rest && odd)) {
    quotient = increment(quotient);
  }
  return narrow<SR, Overflow>(quotient, negative);
}

// Raw value of x (fraction bits `from`) re-expressed with `to` fraction bits, rounded to nearest
// even when bits are dropped; overflow follows the policy.
template <class SR, class Overflow, class SX>
[[nodiscard]] constexpr SR cast_raw(SX x, int from, int to) {
  using N = std::conditional_t<(sizeof(SX) > sizeof(SR)), UnsignedOf<SX>, UnsignedOf<SR>>;
  using W = typename FixedStorageTraits<std::make_signed_t<N>>::wide_type;
  const bool negative = x < 0;
  const W mag = widen<W>(magnitude(x));
  if (to >= from) {
    const auto shift = static_cast<unsigned>(to - from);
    // |x| <= 2^(bits(N) - 1), so any shift up to bits(N) fits W. A longer shift of a non-zero
    // value overflows every storage, and its low bits (the wrapped result) are all zero.
    if (shift > static_cast<unsigned>(std::numeric_limits<N>::digits)) {
      if (x == 0) {
        return SR{0};
      }
      return narrow<SR, Overflow>(
          shl(widen<W>(1U), static_cast<unsigned>(std::numeric_limits<N>::digits)), negative);
    }
    return narrow<SR, Overflow>(shl(mag, shift), negative);
  }
  return narrow<SR, Overflow>(shr_round_even(mag, static_cast<unsigned>(from - to)), negative);
}

// Exact power of two 2^e for |e| < 1023, usable in constant expressions.
[[nodiscard]] constexpr double exact_pow2(int e) {
  double r = 1.0;
  for (; e > 0; --e) {
    r *= 2.0;
  }
  for (; e < 0; ++e) {
    r *= 0.5;
  }
  return r;
}

}  // namespace detail

template <class Storage, int FracBits, class Overflow>
class Fixed {
  static_assert(std::is_same_v<Storage, std::int32_t> || std::is_same_v<Storage, std::int64_t>,
                "Fixed storage is std::int32_t or std::int64_t");
  static_assert(FracBits >= 0 && FracBits < std::numeric_limits<Storage>::digits,
                "FracBits must leave the sign bit: 0 <= FracBits < bits - 1");
  static_assert(std::is_same_v<Overflow, saturate> || std::is_same_v<Overflow, wrap>,
                "Overflow policy is sins::saturate or sins::wrap");

 public:
  using storage_type = Storage;
  using overflow_policy = Overflow;
  using wide_type = typename detail::FixedStorageTraits<Storage>::wide_type;
  static constexpr int frac_bits = FracBits;
  static constexpr int total_bits = std::numeric_limits<Storage>::digits + 1;

  // Zero.
  constexpr Fixed() = default;

  // The number whose raw two's-complement representation is `raw` (value raw * 2^-FracBits).
  [[nodiscard]] static constexpr Fixed from_raw(Storage raw) {
    Fixed f;
    f.raw_ = raw;
    return f;
  }

  // A decimal constant, rounded once to nearest even at compile time, e.g.
  // Fixed::from_decimal("0.7071067811865475244"). Out of range or malformed: compile error.
  [[nodiscard]] static consteval Fixed from_decimal(const char* text) {
    const detail::DecimalNumber number(text);
    using U = detail::UnsignedOf<Storage>;
    constexpr U kMaxPositive = static_cast<U>(std::numeric_limits<Storage>::max());
    const U limit = number.negative() ? static_cast<U>(kMaxPositive + 1U) : kMaxPositive;
    const U mag = static_cast<U>(detail::round_to_fixed_magnitude(number, FracBits, limit));
    return from_raw(static_cast<Storage>(number.negative() ? static_cast<U>(U{0} - mag) : mag));
  }

  // An integer value; overflow follows the policy.
  [[nodiscard]] static constexpr Fixed from_int(std::int32_t value) {
    return from_raw(detail::cast_raw<Storage, Overflow>(value, 0, FracBits));
  }

  [[nodiscard]] static constexpr Fixed max() {
    return from_raw(std::numeric_limits<Storage>::max());
  }
  [[nodiscard]] static constexpr Fixed min() {
    return from_raw(std::numeric_limits<Storage>::min());
  }
  // One unit in the last place, 2^-FracBits.
  [[nodiscard]] static constexpr Fixed lsb() { return from_raw(Storage{1}); }

  [[nodiscard]] constexpr Storage raw() const { return raw_; }

  // Ordering is the ordering of the raw integers.
  friend constexpr bool operator==(Fixed a, Fixed b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Fixed a, Fixed b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Fixed a, Fixed b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Fixed a, Fixed b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Fixed a, Fixed b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Fixed a, Fixed b) { return a.raw_ >= b.raw_; }

  [[nodiscard]] friend constexpr Fixed operator+(Fixed a, Fixed b) {
#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
    if constexpr (std::is_same_v<Storage, std::int64_t> && Overflow::saturates) {
      if (!std::is_constant_evaluated()) {
        return from_raw(detail::armv7em_add_saturate<false>(a.raw_, b.raw_));
      }
    }
#endif
    using U = detail::UnsignedOf<Storage>;
#if defined(__x86_64__)
    // The processor's overflow flag (OF): the same test as the sign test below.
    Storage sum_raw{};
    const bool overflow = __builtin_add_overflow(a.raw_, b.raw_, &sum_raw);
    const auto sum = static_cast<U>(sum_raw);
#else
    const U sum = static_cast<U>(static_cast<U>(a.raw_) + static_cast<U>(b.raw_));
    // Overflow iff both operands have the same sign and the sum's sign differs.
    const bool overflow = (((static_cast<U>(a.raw_) ^ sum) & (static_cast<U>(b.raw_) ^ sum)) >>
                           (total_bits - 1)) != 0U;
#endif
    return checked(overflow, a.raw_ < 0, sum);
  }

  [[nodiscard]] friend constexpr Fixed operator-(Fixed a, Fixed b) {
#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
    if constexpr (std::is_same_v<Storage, std::int64_t> && Overflow::saturates) {
      if (!std::is_constant_evaluated()) {
        return from_raw(detail::armv7em_add_saturate<true>(a.raw_, b.raw_));
      }
    }
#endif
    using U = detail::UnsignedOf<Storage>;
#if defined(__x86_64__)
    Storage diff_raw{};
    const bool overflow = __builtin_sub_overflow(a.raw_, b.raw_, &diff_raw);
    const auto diff = static_cast<U>(diff_raw);
#else
    const U diff = static_cast<U>(static_cast<U>(a.raw_) - static_cast<U>(b.raw_));
    // Overflow iff the operands have different signs and the difference's sign differs from a's.
    const bool overflow =
        (((static_cast<U>(a.raw_) ^ static_cast<U>(b.raw_)) & (static_cast<U>(a.raw_) ^ diff)) >>
         (total_bits - 1)) != 0U;
#endif
    return checked(overflow, a.raw_ < 0, diff);
  }

  [[nodiscard]] friend constexpr Fixed operator-(Fixed a) {
    using U = detail::UnsignedOf<Storage>;
    const U negated = static_cast<U>(U{0} - static_cast<U>(a.raw_));
    return checked(a.raw_ == std::numeric_limits<Storage>::min(), false, negated);
  }

  [[nodiscard]] constexpr Fixed operator+() const {
    return *this;
  }

  [[nodiscard]] SINS_FIXED_INLINE friend constexpr Fixed operator*(Fixed a, Fixed b) {
    return from_raw(detail::mul_raw<wide_type, Storage, Overflow>(a.raw_, b.raw_, FracBits,
                                                                  FracBits, FracBits));
  }

  [[nodiscard]] friend constexpr Fixed operator/(Fixed a, Fixed b) {
    return from_raw(detail::div_raw<wide_type, Storage, Overflow>(a.raw_, b.raw_, FracBits,
                                                                  FracBits, FracBits));
  }

  constexpr Fixed& operator+=(Fixed b) {
    return *this = *this + b;
  }
  constexpr Fixed& operator-=(Fixed b) {
    return *this = *this - b;
  }
  constexpr Fixed& operator*=(Fixed b) {
    return *this = *this * b;
  }
  constexpr Fixed& operator/=(Fixed b) {
    return *this = *this / b;
  }

 private:
  // Result of an addition, subtraction or negation: the two's-complement bits `wrapped`, or on
  // overflow the bound that saturation clamps to (min() when `toward_negative`). Branch-free.
  [[nodiscard]] static constexpr Fixed checked(bool overflow, bool toward_negative,
                                               detail::UnsignedOf<Storage> wrapped) {
    using U = detail::UnsignedOf<Storage>;
    detail::record_fixed_status(overflow, FixedStatus::overflow);
    if constexpr (Overflow::saturates) {
      constexpr U kMaxPositive = static_cast<U>(std::numeric_limits<Storage>::max());
      const U bound = static_cast<U>(kMaxPositive + static_cast<U>(toward_negative));
      return from_raw(static_cast<Storage>(detail::select_bits(overflow, bound, wrapped)));
    } else {
      return from_raw(static_cast<Storage>(wrapped));
    }
  }

  Storage raw_ = 0;
};

template <class T>
inline constexpr bool is_fixed_v = false;
template <class S, int F, class O>
inline constexpr bool is_fixed_v<Fixed<S, F, O>> = true;

template <class T>
concept FixedPoint = is_fixed_v<T>;

// x re-expressed in format To, rounded to nearest even; To's overflow policy applies.
template <FixedPoint To, FixedPoint From>
[[nodiscard]] constexpr To fixed_cast(From x) {
  return To::from_raw(detail::cast_raw<typename To::storage_type, typename To::overflow_policy>(
      x.raw(), From::frac_bits, To::frac_bits));
}

namespace detail {
template <class A, class B>
using WiderWide =
    std::conditional_t<(sizeof(typename A::storage_type) >= sizeof(typename B::storage_type)),
                       typename A::wide_type, typename B::wide_type>;
}  // namespace detail

// a * b in the format R (R::frac_bits <= A::frac_bits + B::frac_bits), rounded once.
template <FixedPoint R, FixedPoint A, FixedPoint B>
[[nodiscard]] SINS_FIXED_INLINE constexpr R mul(A a, B b) {
  static_assert(R::frac_bits <= A::frac_bits + B::frac_bits,
                "the result cannot have more fraction bits than the exact product");
  return R::from_raw(detail::mul_raw<detail::WiderWide<A, B>, typename R::storage_type,
                                     typename R::overflow_policy>(a.raw(), b.raw(), A::frac_bits,
                                                                  B::frac_bits, R::frac_bits));
}

// a / b in the format R, rounded once. Requires R::frac_bits - A::frac_bits + B::frac_bits to be
// between 0 and 63 so that the shifted dividend fits the wide intermediate.
template <FixedPoint R, FixedPoint A, FixedPoint B>
[[nodiscard]] constexpr R div(A a, B b) {
  constexpr int shift = R::frac_bits - A::frac_bits + B::frac_bits;
  static_assert(shift >= 0 && shift < 64, "dividend shift must be 0..63 bits");
  using W = detail::WiderWide<A, B>;
  static_assert(sizeof(typename A::storage_type) * 8 + shift <= sizeof(W) * 8,
                "shifted dividend does not fit the wide intermediate");
  return R::from_raw(detail::div_raw<W, typename R::storage_type, typename R::overflow_policy>(
      a.raw(), b.raw(), A::frac_bits, B::frac_bits, R::frac_bits));
}

namespace detail {

// Exact sum of signed products S = p_0 + p_1 + p_2, each |p_i| <= 2^(2n-2) for n-bit storage,
// rounded to nearest even after a right shift by `shift` (>= 2) and narrowed with the overflow
// policy. Three such products can exceed the signed wide range, so S is carried halved:
//   H = sum (p_i >> 1) + (L >> 1),  L = sum (p_i & 1),  S = 2 H + l,  l = L & 1,
// with |H| < 2^(2n-1). Then floor(S / 2^s) = floor(H / 2^(s-1)), whose lowest bit b is bit s-1
// of H, and the rounding of shr_round_even_signed on S becomes, on H,
//   round(S / 2^s) = floor((H + 2^(s-2) - 1 + (b | l)) / 2^(s-1))
// (the addend 2^(s-1) - 1 + b + l on S, halved and floored, is 2^(s-2) - 1 + (b | l)).
template <class SR, class Overflow, class I, class W>
[[nodiscard]] constexpr SR round_sum_of_products(I p0, I p1, I p2, unsigned shift) {
  // The low bits need one word only.
  using Word = std::conditional_t<(sizeof(W) > sizeof(std::uint64_t)), std::uint64_t, W>;
  const auto low_bits = static_cast<Word>(
      (static_cast<Word>(p0) & 1U) + (static_cast<Word>(p1) & 1U) + (static_cast<Word>(p2) & 1U));
  const I halved = static_cast<I>(
      static_cast<I>(static_cast<I>(p0 >> 1) + static_cast<I>(p1 >> 1)) +
      static_cast<I>(static_cast<I>(p2 >> 1) + static_cast<I>(static_cast<W>(low_bits >> 1U))));
  // round(S / 2^s) = round_even(H / 2^(s-1)) with the tie broken by b | l instead of b.
  const unsigned halved_shift = shift - 1U;
  const auto bits = static_cast<W>(halved);
  if constexpr (sizeof(W) > sizeof(std::uint64_t)) {
    if (halved_shift < 64U) {
      const auto low = static_cast<std::uint64_t>(bits);
      const std::uint64_t addend = (((std::uint64_t{1} << halved_shift) >> 1U) - 1U) +
                                   (((low >> halved_shift) | low_bits) & 1U);
      return narrow_signed<SR, Overflow>(static_cast<I>(
          static_cast<I>(static_cast<W>(bits + static_cast<W>(addend))) >> halved_shift));
    }
  }
  const W round_bit =
      static_cast<W>((static_cast<W>(bits >> halved_shift) | static_cast<W>(low_bits)) & 1U);
  const W addend = static_cast<W>(((W{1} << halved_shift) >> 1U) - 1U);  // 2^(s-2) - 1
  return narrow_signed<SR, Overflow>(
      static_cast<I>(static_cast<I>(static_cast<W>(bits + addend + round_bit)) >> halved_shift));
}

// The same sum for 4 <= shift <= n - 2, without carrying it halved. S is summed modulo 2^(2n)
// (wrapping, in the unsigned wide type) and rounded as if it were exact. That is right whenever
// the result fits SR, since then |S| < 2^(2n-2) and nothing wrapped; and whenever it does not, the
// wrapped value does not fit either: |S| <= 3 * 2^(2n-2) puts a wrapped S at least 2^(2n-2) from
// zero, and a sum that only wraps in the rounding addition lands near -2^(2n-1); shifted by at
// most n - 2 bits, neither fits n bits. Saturation then needs the sign of S, which the wrapped
// value may have lost. G = sum (p_i >> (n+1)) gives it: each term is at most 2^(n-3), so G cannot
// overflow the half width; S / 2^(n+1) lies in [G, G + 3); and an overflowing S has
// |S| / 2^(n+1) >= 2^(shift-2) - 2^(shift-2-n), just under 4 for shift >= 4, so G >= 1 for a
// positive S and G < 0 for a negative one.
//
// `carried` (|carried| <= 2^shift, fixed_dot3_with_feedback) joins S and not G: it moves
// S / 2^(n+1) by at most 2^(shift-n-1) <= 1/8, which the margins above absorb. When `sum_low` is
// given, it receives the low 64 bits of S before rounding.
template <class SR, class Overflow, class I, class W>
[[nodiscard]] constexpr SR round_wrapped_sum_of_products(I p0, I p1, I p2, unsigned shift,
                                                         I carried = 0,
                                                         std::uint64_t* sum_low = nullptr) {
  constexpr unsigned half_bits = sizeof(I) * 4U;
  const auto sum = static_cast<I>(static_cast<W>(
      static_cast<W>(static_cast<W>(static_cast<W>(p0) + static_cast<W>(p1)) + static_cast<W>(p2)) +
      static_cast<W>(carried)));
  if (sum_low != nullptr) {
    *sum_low = static_cast<std::uint64_t>(static_cast<W>(sum));
  }
  const I q = shr_round_even_signed<I, W>(sum, shift);
  using Half = std::conditional_t<(sizeof(I) > sizeof(std::int64_t)), std::int64_t, std::int32_t>;
  const auto upper = [](I p) { return static_cast<Half>(p >> (half_bits + 1U)); };
  const auto upper_sum = static_cast<Half>(static_cast<Half>(upper(p0) + upper(p1)) + upper(p2));
  using U = UnsignedOf<SR>;
  const auto low = static_cast<U>(q);
  const bool overflow = static_cast<I>(static_cast<SR>(low)) != q;
  record_fixed_status(overflow, FixedStatus::overflow);
  if constexpr (Overflow::saturates) {
    constexpr U kMaxPositive = static_cast<U>(std::numeric_limits<SR>::max());
    const U bound = static_cast<U>(kMaxPositive + static_cast<U>(upper_sum < 0));
    return static_cast<SR>(select_bits(overflow, bound, low));
  } else {
    return static_cast<SR>(low);
  }
}

// round_wrapped_sum_of_products on the portable two-word type, for 64-bit storage and
// 4 <= shift <= 62: the signed products summed modulo 2^128, rounded, and narrowed; the sign for
// saturation from G = sum (p_i >> 65) (the argument above, with n = 64).
// `carried` and `sum_low` as in round_wrapped_sum_of_products.
template <class Overflow>
[[nodiscard]] SINS_FIXED_INLINE constexpr std::int64_t round_wrapped_sum_of_products_two_word(
    const std::int64_t (&a)[3], const std::int64_t (&b)[3], unsigned shift,
    const bool (&subtract)[3], std::int64_t carried = 0, std::uint64_t* sum_low = nullptr) {
  const auto carried_bits = static_cast<std::uint64_t>(carried);
  U128 sum{sign_word(carried_bits), carried_bits};
  std::int64_t upper_sum = 0;
  for (int i = 0; i < 3; ++i) {
    const U128 p = signed_wide_mul(a[i], b[i]);
    // -p = ~p + 1: the negation of a product below 2^126 in magnitude never overflows.
    const std::uint64_t flip = std::uint64_t{0} - static_cast<std::uint64_t>(subtract[i]);
    const U128 term = add(U128{p.hi ^ flip, p.lo ^ flip}, U128{0U, flip & 1U});
    sum = add(sum, term);
    upper_sum += static_cast<std::int64_t>(sar_word(term.hi, 1U));
  }
  if (sum_low != nullptr) {
    *sum_low = sum.lo;
  }
  return narrow_two_word<Overflow>(sar_round_even(sum, shift), upper_sum < 0);
}

// The same on the portable two-word type: products formed from magnitudes and negated as needed.
template <class SR, class Overflow>
[[nodiscard]] constexpr SR round_sum_of_products_portable(
    const std::int64_t (&a)[3], const std::int64_t (&b)[3], unsigned shift,
    const bool (&subtract)[3] = {false, false, false}) {
  U128 q{};
  std::uint64_t r_sum = 0;
  for (int i = 0; i < 3; ++i) {
    const U128 mag = wide_mul<U128>(magnitude(a[i]), magnitude(b[i]));
    const bool negative = ((a[i] < 0) != (b[i] < 0)) != subtract[i];
    const U128 p = negative ? negate(mag) : mag;
    r_sum += p.lo & 3U;
    q = add(q, sar(p, 2U));
  }
  q = add(q, U128{0U, r_sum >> 2U});
  const std::uint64_t r = r_sum & 3U;
  const unsigned s = shift - 2U;
  const U128 floor_q = s == 0U ? q : sar(q, s);
  const U128 one{0U, 1U};
  const U128 mask = sub(shl(one, s), one);
  const U128 rem = add(shl(U128{q.hi & mask.hi, q.lo & mask.lo}, 2U), U128{0U, r});
  const U128 half = shl(one, shift - 1U);
  // Above one half, or exactly one half with an odd floor: 0 or 1, formed without a branch.
  const std::uint64_t round_up = static_cast<std::uint64_t>(less(half, rem)) |
                                 (static_cast<std::uint64_t>(rem == half) & (floor_q.lo & 1U));
  const U128 total = add(floor_q, U128{0U, round_up});
  // The total fits SR iff it is the sign extension of its low bits.
  using U = UnsignedOf<SR>;
  const auto low = static_cast<U>(total.lo);
  const auto low_signed = static_cast<SR>(low);
  const std::uint64_t extension = low_signed < 0 ? ~std::uint64_t{0} : std::uint64_t{0};
  const bool fits_64 =
      total.hi == (static_cast<std::int64_t>(total.lo) < 0 ? ~std::uint64_t{0} : 0U);
  const bool fits =
      fits_64 & ((total.lo & ~static_cast<std::uint64_t>(std::numeric_limits<U>::max())) ==
                 (extension & ~static_cast<std::uint64_t>(std::numeric_limits<U>::max())));
  const bool overflow = !fits;
  record_fixed_status(overflow, FixedStatus::overflow);
  if constexpr (Overflow::saturates) {
    constexpr U kMaxPositive = static_cast<U>(std::numeric_limits<SR>::max());
    return static_cast<SR>(select_bits(
        overflow, static_cast<U>(kMaxPositive + static_cast<U>(is_negative(total))), low));
  } else {
    return static_cast<SR>(low);
  }
}

}  // namespace detail

namespace detail {

// s0 a0 b0 + s1 a1 b1 + s2 a2 b2 (s_i = -1 where subtract[i]) exactly, rounded once into R.
// With `carried` (in units of the exact products' LSB) added to the sum before it is rounded, and
// the sum's low 64 bits written to `sum_low` when it is given: both for fixed_dot3_with_feedback,
// which takes the wrapped-sum forms only (64-bit storage, 4 <= shift <= 62).
template <FixedPoint R, FixedPoint A, FixedPoint B>
[[nodiscard]] SINS_FIXED_INLINE constexpr R signed_dot3(A a0, B b0, A a1, B b1, A a2, B b2,
                                                        const bool (&subtract)[3],
                                                        std::int64_t carried = 0,
                                                        std::uint64_t* sum_low = nullptr) {
  constexpr int shift = A::frac_bits + B::frac_bits - R::frac_bits;
  static_assert(shift >= 2, "a rounded dot product needs two fraction bits to drop");
  using SR = typename R::storage_type;
  using OR = typename R::overflow_policy;
  using W = WiderWide<A, B>;
  using I = typename SignedWide<W>::type;
  if constexpr (std::is_void_v<I>) {
    const std::int64_t a[3] = {a0.raw(), a1.raw(), a2.raw()};
    const std::int64_t b[3] = {b0.raw(), b1.raw(), b2.raw()};
#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
    // Armv7E-M: the sums of fixed_dot3 (shift <= 62, see round_wrapped_sum_of_products) and the
    // differences of fixed_difference_of_products (shift <= 63: two products never wrap) in
    // assembly.
    if constexpr (std::is_same_v<SR, std::int64_t> && OR::saturates && shift >= 36 && shift <= 63) {
      if (!std::is_constant_evaluated() && !subtract[0] && !subtract[2]) {
        if (!subtract[1] && shift <= 62) {
          return R::from_raw(armv7em_dot_two_word<false>(a[0], b[0], a[1], b[1], a[2], b[2], shift,
                                                         carried, sum_low));
        }
        if (subtract[1] && (a[2] == 0 || b[2] == 0)) {
          return R::from_raw(armv7em_dot_two_word<true>(a[0], b[0], a[1], b[1], a[2], b[2], shift));
        }
      }
    }
#endif
    if constexpr (std::is_same_v<SR, std::int64_t> && shift >= 4 && shift <= 62) {
      return R::from_raw(round_wrapped_sum_of_products_two_word<OR>(
          a, b, static_cast<unsigned>(shift), subtract, carried, sum_low));
    } else {
      return R::from_raw(
          round_sum_of_products_portable<SR, OR>(a, b, static_cast<unsigned>(shift), subtract));
    }
  } else {
    // |a b| < 2^(2n-2), so negating a product never overflows the wide type.
    const auto product = [&](auto x, auto y, bool minus) {
      const I p = static_cast<I>(static_cast<I>(x.raw()) * static_cast<I>(y.raw()));
      return minus ? static_cast<I>(-p) : p;
    };
    constexpr auto storage_bits = static_cast<int>(sizeof(I) * 4U);
    if constexpr (shift >= 4 && shift <= storage_bits - 2) {
      return R::from_raw(round_wrapped_sum_of_products<SR, OR, I, W>(
          product(a0, b0, subtract[0]), product(a1, b1, subtract[1]), product(a2, b2, subtract[2]),
          static_cast<unsigned>(shift), static_cast<I>(carried), sum_low));
    } else {
      return R::from_raw(round_sum_of_products<SR, OR, I, W>(
          product(a0, b0, subtract[0]), product(a1, b1, subtract[1]), product(a2, b2, subtract[2]),
          static_cast<unsigned>(shift)));
    }
  }
}

}  // namespace detail

// (a0 b0 + a1 b1) + a2 b2 computed exactly and rounded once into R (to nearest, ties to even): the
// dot product of the kernel's fixed-point linear algebra (sins::sum_of_products in traits.hpp).
// Requires R::frac_bits <= A::frac_bits + B::frac_bits - 2.
template <FixedPoint R, FixedPoint A, FixedPoint B>
[[nodiscard]] constexpr R fixed_dot3(A a0, B b0, A a1, B b1, A a2, B b2) {
  return detail::signed_dot3<R>(a0, b0, a1, b1, a2, b2, {false, false, false});
}

// a b - c d computed exactly and rounded once into R (the cross-product component).
template <FixedPoint R, FixedPoint A, FixedPoint B>
[[nodiscard]] constexpr R fixed_difference_of_products(A a, B b, A c, B d) {
  return detail::signed_dot3<R>(a, b, c, d, A{}, B{}, {false, true, false});
}

// The rounding residual a product carries to the next one (mul_with_feedback), in units of the
// exact product's LSB.
struct RoundingResidual {
  std::int64_t units = 0;
};

namespace detail {
// The formats rounding with error feedback takes: 64-bit storage, either overflow policy (under
// wrap the residual is taken from the low bits in the same way, and is the same whenever the result
// fits).
template <class R, class A, class B>
inline constexpr bool feedback_formats_v =
    (std::is_same_v<typename R::storage_type, std::int64_t> &&
     std::is_same_v<typename A::storage_type, std::int64_t> &&
     std::is_same_v<typename B::storage_type, std::int64_t>);

// The residual a rounding with feedback leaves, from the low 64 bits of the exact sum and the
// rounded raw result q: bits 0..Shift of sum_low - q 2^Shift, sign-extended. That is the
// remainder itself, |remainder| <= 2^(Shift-1), unless q saturated; then it is the remainder
// wrapped into [-2^Shift, 2^Shift), so that the residual stays bounded.
template <int Shift>
[[nodiscard]] SINS_FIXED_INLINE constexpr std::int64_t feedback_residual(std::uint64_t sum_low,
                                                                         std::int64_t q_raw) {
  constexpr unsigned kSpare = 63U - static_cast<unsigned>(Shift);
  const std::uint64_t remainder =
      sum_low - (static_cast<std::uint64_t>(q_raw) << static_cast<unsigned>(Shift));
  return static_cast<std::int64_t>(remainder << kSpare) >> kSpare;
}
}  // namespace detail

// a * b rounded into R with error feedback: the residual the previous call left joins the exact
// product before it is rounded once (to nearest even), and the new residual is what that rounding
// dropped, a b + r - q 2^s with |a b + r - q 2^s| <= 2^(s-1), taken from the low 64 bits of the
// sum. So over n calls the sum of the results stays within half an LSB of R of the exact sum,
// instead of drifting by up to n / 2 LSB when the roundings repeat (constant inputs), and each
// result is within one LSB of the exact product (detail::feedback_residual: also when q
// saturates). 64-bit storage, 1 <= s = A::frac_bits + B::frac_bits - R::frac_bits
// <= 62. Branch-free.
template <FixedPoint R, FixedPoint A, FixedPoint B>
[[nodiscard]] SINS_FIXED_INLINE constexpr R mul_with_feedback(A a, B b,
                                                              RoundingResidual& residual) {
  constexpr int shift = A::frac_bits + B::frac_bits - R::frac_bits;
  static_assert(detail::feedback_formats_v<R, A, B>,
                "error feedback on a product is for 64-bit formats");
  static_assert(shift >= 1 && shift <= 62, "the residual must fit 63 bits");
  std::uint64_t sum_low = 0;
  const R q =
      R::from_raw(detail::mul_raw_carried<detail::WiderWide<A, B>, typename R::overflow_policy>(
          a.raw(), b.raw(), static_cast<unsigned>(shift), residual.units, sum_low));
  residual.units = detail::feedback_residual<shift>(sum_low, q.raw());
  return q;
}

// (a0 b0 + a1 b1) + a2 b2 rounded into R with error feedback, as mul_with_feedback does for one
// product: the residual the previous call left joins the exact sum before it is rounded once, and
// the new residual is what that rounding dropped, S + r - q 2^s with |S + r - q 2^s| <= 2^(s-1),
// taken from the low 64 bits of the sum. So the rounding errors of a product repeated step after
// step (a direction cosine matrix times a nearly constant rotation) do not add up: the sum of the
// results stays within half an LSB of the exact sum (detail::feedback_residual: also when q
// saturates). 64-bit storage, 4 <= s = A::frac_bits + B::frac_bits - R::frac_bits
// <= 62. Branch-free.
template <FixedPoint R, FixedPoint A, FixedPoint B>
[[nodiscard]] SINS_FIXED_INLINE constexpr R fixed_dot3_with_feedback(A a0, B b0, A a1, B b1, A a2,
                                                                     B b2,
                                                                     RoundingResidual& residual) {
  constexpr int shift = A::frac_bits + B::frac_bits - R::frac_bits;
  static_assert(detail::feedback_formats_v<R, A, B>,
                "error feedback on a dot product is for 64-bit formats");
  static_assert(shift >= 4 && shift <= 62, "the residual must fit the wrapped-sum forms");
  std::uint64_t sum_low = 0;
  const R q = detail::signed_dot3<R>(a0, b0, a1, b1, a2, b2, {false, false, false}, residual.units,
                                     &sum_low);
  residual.units = detail::feedback_residual<shift>(sum_low, q.raw());
  return q;
}

// Host code and tests only: the kernel never converts through double. The value of x, rounded to
// nearest even once if the storage has more significant bits than a double.
template <FixedPoint T>
[[nodiscard]] constexpr double to_double(T x) {
  return static_cast<double>(x.raw()) * detail::exact_pow2(-T::frac_bits);
}

// Host code and tests only. The double rounded to nearest even into T. NaN gives 0 and raises
// FixedStatus::invalid; out-of-range values follow T's overflow policy (wrap gives 0 for values
// beyond 2^64 LSB).
template <FixedPoint T>
[[nodiscard]] constexpr T from_double(double value) {
  using S = typename T::storage_type;
  if (value != value) {
    detail::raise_fixed_status(FixedStatus::invalid);
    return T{};
  }
  const bool negative = value < 0.0;
  const double scaled = (negative ? -value : value) * detail::exact_pow2(T::frac_bits);
  constexpr double kTwo52 = 4503599627370496.0;
  constexpr double kTwo64 = 18446744073709551616.0;
  if (!(scaled < kTwo64)) {
    detail::raise_fixed_status(FixedStatus::overflow);
    if constexpr (T::overflow_policy::saturates) {
      return negative ? T::min() : T::max();
    } else {
      return T{};
    }
  }
  // Below 2^52, adding and removing 2^52 rounds to an integer, ties to even (IEEE default mode);
  // from 2^52 on, every double is already an integer.
  const double rounded = scaled < kTwo52 ? (scaled + kTwo52) - kTwo52 : scaled;
  const auto mag = static_cast<std::uint64_t>(rounded);
  using W = detail::WiderWide<T, Fixed<std::int64_t, 0>>;
  return T::from_raw(
      detail::narrow<S, typename T::overflow_policy>(detail::widen<W>(mag), negative));
}

}  // namespace sins
