// Scalars as IEEE-754 bit patterns, bit-exactly on every target: float and double by the IEEE
// conversions, fixed point by integer arithmetic only, rounded to nearest even once. The output
// frame carries binary64 and binary32 fields (sins/proto/nav_frame.hpp), and the navigator's
// frame outputs compute some of them in binary32 from the state (sins/nav/state.hpp).
#pragma once

#include <bit>
#include <cstdint>

#include "sins/scalar/fixed.hpp"
#include "sins/scalar/traits.hpp"

namespace sins {

namespace detail {

// raw * 2^-frac_bits as an IEEE pattern with `fraction_bits` fraction bits and `exponent_bits`
// exponent bits, rounded to nearest even. |raw| < 2^63 and frac_bits <= 63 keep the exponent well
// inside the normal range of binary32 and binary64.
template <int FractionBits, int ExponentBits>
[[nodiscard]] constexpr std::uint64_t fixed_to_ieee_bits(std::int64_t raw, int frac_bits) {
  if (raw == 0) {
    return 0U;
  }
  // |raw| and the sign, branch-free (exact for the most negative value too).
  const std::uint64_t sign_mask = std::uint64_t{0} - (static_cast<std::uint64_t>(raw) >> 63U);
  const std::uint64_t abs_raw = (static_cast<std::uint64_t>(raw) ^ sign_mask) - sign_mask;
  const int lead = 63 - std::countl_zero(abs_raw);
  std::uint64_t significand = 0;
  int exponent = lead - frac_bits;
  if (lead <= FractionBits) {
    significand = abs_raw << static_cast<unsigned>(FractionBits - lead);
  } else {
    const auto shift = static_cast<unsigned>(lead - FractionBits);
    const std::uint64_t kept = abs_raw >> shift;
    const std::uint64_t rest = abs_raw & ((std::uint64_t{1} << shift) - 1U);
    const std::uint64_t half = std::uint64_t{1} << (shift - 1U);
    significand = kept + ((rest > half || (rest == half && (kept & 1U) != 0U)) ? 1U : 0U);
    if ((significand >> (FractionBits + 1)) != 0U) {  // rounded up to the next power of two
      significand >>= 1U;
      ++exponent;
    }
  }
  constexpr int kBias = (1 << (ExponentBits - 1)) - 1;
  const auto biased = static_cast<std::uint64_t>(exponent + kBias);
  const std::uint64_t fraction = significand & ((std::uint64_t{1} << FractionBits) - 1U);
  const std::uint64_t sign = (sign_mask & 1U) << (FractionBits + ExponentBits);
  return sign | (biased << FractionBits) | fraction;
}

}  // namespace detail

// The binary64 bit pattern of a fixed-point value, rounded to nearest even (integer arithmetic
// only). Every Fixed value is a normal binary64 or zero, so only the significand rounds.
template <FixedPoint T>
[[nodiscard]] constexpr std::uint64_t fixed_to_binary64_bits(T x) {
  return detail::fixed_to_ieee_bits<52, 11>(static_cast<std::int64_t>(x.raw()), T::frac_bits);
}

// The binary32 bit pattern of a fixed-point value, rounded to nearest even once (not through
// binary64).
template <FixedPoint T>
[[nodiscard]] constexpr std::uint32_t fixed_to_binary32_bits(T x) {
  return static_cast<std::uint32_t>(
      detail::fixed_to_ieee_bits<23, 8>(static_cast<std::int64_t>(x.raw()), T::frac_bits));
}

// A preset's scalar as a binary64 or binary32 bit pattern (bit-exact on every target).
template <class T>
[[nodiscard]] constexpr std::uint64_t binary64_bits_of(T x) {
  if constexpr (is_fixed_v<T>) {
    return fixed_to_binary64_bits(x);
  } else {
    return std::bit_cast<std::uint64_t>(static_cast<double>(x));
  }
}

template <class T>
[[nodiscard]] constexpr std::uint32_t binary32_bits_of(T x) {
  if constexpr (is_fixed_v<T>) {
    return fixed_to_binary32_bits(x);
  } else {
    return std::bit_cast<std::uint32_t>(static_cast<float>(x));
  }
}

// A preset's scalar rounded once to binary64 and to binary32, as values.
template <class T>
[[nodiscard]] constexpr double to_binary64(T x) {
  return std::bit_cast<double>(binary64_bits_of(x));
}

template <class T>
[[nodiscard]] constexpr float to_binary32(T x) {
  return std::bit_cast<float>(binary32_bits_of(x));
}

}  // namespace sins
