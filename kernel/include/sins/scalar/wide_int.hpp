// Double-width unsigned arithmetic for fixed-point products and quotients.
//
// A fixed-point multiply or divide is computed exactly on magnitudes twice as wide as the storage
// and rounded once. For 32-bit storage the wide type is std::uint64_t. For 64-bit storage it is
// 128 bits: the compiler's unsigned __int128 where it has one (x86-64, AArch64), and the portable
// two-word U128 elsewhere (32-bit ARM, PowerPC, MIPS). Both give identical bits; the tests run them
// side by side. Define SINS_PORTABLE_INT128 to force the portable path on any compiler.
//
// Every operation used by fixed.hpp is a free function overloaded on the wide type:
//   wide_mul(a, b)           exact a*b of two narrow magnitudes
//   shr_round_even(m, s)     m / 2^s rounded to nearest, ties to even (0 <= s < width)
//   widen<W>(v), increment(m), shl(m, s), low_word(m), wide_le(m, limit)
//   divmod(num, den)         quotient and remainder of a wide numerator by a narrow denominator
#pragma once

#include <cstdint>
#include <type_traits>

namespace sins::detail {

// Two 64-bit words, value = hi * 2^64 + lo.
struct U128 {
  std::uint64_t hi = 0;
  std::uint64_t lo = 0;

  friend constexpr bool operator==(U128, U128) = default;
};

#if defined(__SIZEOF_INT128__)
__extension__ using NativeU128 = unsigned __int128;
#define SINS_HAVE_NATIVE_INT128 1
#else
#define SINS_HAVE_NATIVE_INT128 0
#endif

#if SINS_HAVE_NATIVE_INT128 && !defined(SINS_PORTABLE_INT128)
using DefaultU128 = NativeU128;
#else
using DefaultU128 = U128;
#endif

// Where the 64-bit formats compute on the portable U128 (32-bit processors), the fixed-point
// primitives are always inlined: every call site then gets its shifts as constants, and an
// out-of-line copy with a shift known only at run time never appears. Elsewhere the compiler
// decides, which keeps large test programs quick to build.
#if SINS_HAVE_NATIVE_INT128 && !defined(SINS_PORTABLE_INT128)
#define SINS_FIXED_INLINE
#else
#define SINS_FIXED_INLINE [[gnu::always_inline]]
#endif

// --- built-in unsigned wide types (std::uint64_t for 32-bit storage, NativeU128) -----------------

template <class W>
concept BuiltinWide = std::is_same_v<W, std::uint64_t>
#if SINS_HAVE_NATIVE_INT128
    || std::is_same_v<W, NativeU128>
#endif
    ;

// The wide value equal to a narrow one.
template <BuiltinWide W>
[[nodiscard]] constexpr W widen(std::uint64_t v) {
  return static_cast<W>(v);
}

template <BuiltinWide W>
[[nodiscard]] constexpr W increment(W m) {
  return static_cast<W>(m + 1U);
}

template <BuiltinWide W, class N>
[[nodiscard]] constexpr W wide_mul(N a, N b) {
  static_assert(sizeof(W) == 2 * sizeof(N));
  return static_cast<W>(static_cast<W>(a) * static_cast<W>(b));
}

template <BuiltinWide W>
[[nodiscard]] constexpr W shl(W m, unsigned s) {
  return static_cast<W>(m << s);
}

// m / 2^s rounded to nearest, ties to even.
template <BuiltinWide W>
[[nodiscard]] constexpr W shr_round_even(W m, unsigned s) {
  if (s == 0U) {
    return m;
  }
  const W quotient = static_cast<W>(m >> s);
  const W remainder = static_cast<W>(m & static_cast<W>((W{1} << s) - 1U));
  const W half = static_cast<W>(W{1} << (s - 1U));
  // Branch-free: the same instructions for every operand.
  const bool round_up = (remainder > half) | ((remainder == half) & ((quotient & 1U) != 0U));
  return static_cast<W>(quotient + static_cast<W>(round_up));
}

// True when m <= limit.
template <BuiltinWide W, class N>
[[nodiscard]] constexpr bool wide_le(W m, N limit) {
  return m <= static_cast<W>(limit);
}

template <BuiltinWide W>
[[nodiscard]] constexpr auto low_word(W m) {
  using N = std::conditional_t<sizeof(W) == 8, std::uint32_t, std::uint64_t>;
  return static_cast<N>(m);
}

template <class W, class N>
struct DivMod {
  W quotient;
  N remainder;
};

template <BuiltinWide W, class N>
[[nodiscard]] constexpr DivMod<W, N> divmod(W num, N den) {
  return {static_cast<W>(num / den), static_cast<N>(num % den)};
}

// --- portable U128 ---------------------------------------------------------------------------

// Exact 64x64 -> 128 product from four 32x32 -> 64 partial products (schoolbook).
template <class W, class N>
requires std::is_same_v<W, U128>
[[nodiscard]] SINS_FIXED_INLINE constexpr U128 wide_mul(N a, N b) {
  static_assert(std::is_same_v<N, std::uint64_t>);
#if defined(__arm__) && defined(__ARM_FEATURE_DSP) && defined(__thumb2__)
  // Armv7E-M: UMULL and UMAAL (which adds two 32-bit words to a 32 x 32 -> 64 product without a
  // carry out), the same four partial products as below:
  //   w1:w0 = a0 b0;  w3:w2 = a0 b1;  w2:w1 = a1 b0 + w1 + w2;  w3:w2 = a1 b1 + w2 + w3.
  if (!std::is_constant_evaluated()) {
    std::uint32_t w0 = 0;
    std::uint32_t w1 = 0;
    std::uint32_t w2 = 0;
    std::uint32_t w3 = 0;
    asm("umull %[w0], %[w1], %[a0], %[b0]\n\t"
        "umull %[w2], %[w3], %[a0], %[b1]\n\t"
        "umaal %[w1], %[w2], %[a1], %[b0]\n\t"
        "umaal %[w2], %[w3], %[a1], %[b1]"
        : [w0] "=&r"(w0), [w1] "=&r"(w1), [w2] "=&r"(w2), [w3] "=&r"(w3)
        : [a0] "r"(static_cast<std::uint32_t>(a)), [a1] "r"(static_cast<std::uint32_t>(a >> 32U)),
          [b0] "r"(static_cast<std::uint32_t>(b)), [b1] "r"(static_cast<std::uint32_t>(b >> 32U)));
    return {(static_cast<std::uint64_t>(w3) << 32U) | w2,
            (static_cast<std::uint64_t>(w1) << 32U) | w0};
  }
#endif
  constexpr std::uint64_t kMask32 = 0xFFFFFFFFU;
  const std::uint64_t a_lo = a & kMask32;
  const std::uint64_t a_hi = a >> 32U;
  const std::uint64_t b_lo = b & kMask32;
  const std::uint64_t b_hi = b >> 32U;
  const std::uint64_t ll = a_lo * b_lo;
  const std::uint64_t lh = a_lo * b_hi;
  const std::uint64_t hl = a_hi * b_lo;
  const std::uint64_t hh = a_hi * b_hi;
  // Middle column: at most 3 * (2^32 - 1) < 2^34, so no overflow in 64 bits.
  const std::uint64_t mid = (ll >> 32U) + (lh & kMask32) + (hl & kMask32);
  U128 r;
  r.lo = (mid << 32U) | (ll & kMask32);
  r.hi = hh + (lh >> 32U) + (hl >> 32U) + (mid >> 32U);
  return r;
}

[[nodiscard]] SINS_FIXED_INLINE constexpr U128 shl(U128 m, unsigned s) {
  if (s == 0U) {
    return m;
  }
  if (s >= 64U) {
    return {m.lo << (s - 64U), 0U};
  }
  return {(m.hi << s) | (m.lo >> (64U - s)), m.lo << s};
}

[[nodiscard]] constexpr U128 shr(U128 m, unsigned s) {
  if (s == 0U) {
    return m;
  }
  if (s >= 64U) {
    return {0U, m.hi >> (s - 64U)};
  }
  return {m.hi >> s, (m.lo >> s) | (m.hi << (64U - s))};
}

[[nodiscard]] constexpr bool less(U128 a, U128 b) {
  return (a.hi < b.hi) | ((a.hi == b.hi) & (a.lo < b.lo));
}

[[nodiscard]] SINS_FIXED_INLINE constexpr U128 add(U128 a, U128 b) {
  U128 r;
  r.lo = a.lo + b.lo;
  r.hi = a.hi + b.hi + static_cast<std::uint64_t>(r.lo < a.lo);
  return r;
}

[[nodiscard]] SINS_FIXED_INLINE constexpr U128 sub(U128 a, U128 b) {
  U128 r;
  r.lo = a.lo - b.lo;
  r.hi = a.hi - b.hi - static_cast<std::uint64_t>(a.lo < b.lo);
  return r;
}

// m / 2^s rounded to nearest, ties to even; the same rule as the built-in overload. The shift is a
// constant at every call site in the kernel, so only the arithmetic below depends on the operand.
[[nodiscard]] constexpr U128 shr_round_even(U128 m, unsigned s) {
  if (s == 0U) {
    return m;
  }
  const U128 quotient = shr(m, s);
  const U128 one{0U, 1U};
  const U128 mask = sub(shl(one, s), one);
  const U128 remainder{m.hi & mask.hi, m.lo & mask.lo};
  const U128 half = shl(one, s - 1U);
  const bool round_up = less(half, remainder) || (remainder == half && (quotient.lo & 1U) != 0U);
  return round_up ? add(quotient, one) : quotient;
}

template <class N>
[[nodiscard]] constexpr bool wide_le(U128 m, N limit) {
  return (m.hi == 0U) & (m.lo <= static_cast<std::uint64_t>(limit));
}

[[nodiscard]] constexpr std::uint64_t low_word(U128 m) {
  return m.lo;
}

template <class W>
requires std::is_same_v<W, U128>
[[nodiscard]] constexpr U128 widen(std::uint64_t v) {
  return {0U, v};
}

[[nodiscard]] constexpr U128 increment(U128 m) {
  return add(m, U128{0U, 1U});
}

// Restoring binary long division, one quotient bit per step over all 128 bits: the same number of
// steps for every operand. The partial remainder stays below 2 * den < 2^65, so its 65th bit is
// carried separately.
template <class N>
[[nodiscard]] constexpr DivMod<U128, N> divmod(U128 num, N den) {
  static_assert(std::is_same_v<N, std::uint64_t>);
  U128 quotient{};
  std::uint64_t rem = 0;
  for (int bit = 127; bit >= 0; --bit) {
    const std::uint64_t incoming = bit >= 64 ? (num.hi >> (bit - 64)) & 1U : (num.lo >> bit) & 1U;
    const bool carry = (rem >> 63U) != 0U;
    rem = (rem << 1U) | incoming;
    if (carry || rem >= den) {
      rem -= den;  // modulo 2^64; exact because the true remainder is below den
      if (bit >= 64) {
        quotient.hi |= std::uint64_t{1} << (bit - 64);
      } else {
        quotient.lo |= std::uint64_t{1} << bit;
      }
    }
  }
  return {quotient, rem};
}

// --- U128 as a two's-complement signed number (for sums of signed products) ------------------

[[nodiscard]] constexpr U128 negate(U128 m) {
  return sub(U128{}, m);
}

[[nodiscard]] constexpr bool is_negative(U128 m) {
  return (m.hi >> 63U) != 0U;
}

// Arithmetic shift right (floor division by 2^s) of a two's-complement value, 0 < s < 64.
[[nodiscard]] constexpr U128 sar(U128 m, unsigned s) {
  const std::uint64_t fill = is_negative(m) ? ~std::uint64_t{0} : std::uint64_t{0};
  return {(m.hi >> s) | (fill << (64U - s)), (m.lo >> s) | (m.hi << (64U - s))};
}

}  // namespace sins::detail
