// IEEE-754 binary32 values of the IMU frame into a preset's scalar (docs/imu-frame.md, "Values
// into the presets").
//
// A binary32 pattern is sign s (bit 31), exponent field E (bits 30-23) and fraction field M (bits
// 22-0). Its value is
//   E = 0:         (-1)^s * M * 2^-149                    (zero and subnormals)
//   0 < E < 255:   (-1)^s * (2^23 + M) * 2^(E - 150)      (normal numbers)
//   E = 255:       infinity (M = 0) or NaN (M != 0).
//
// Targets:
//   float          the value itself (the same bits).
//   double         the exact widening: every binary32 value is a binary64 value.
//   Fixed<S, F>    the value times 2^F rounded once to the nearest integer, ties to even, computed
//                  from the integer fields with shifts and compares only (no floating-point
//                  operation). A subnormal is M * 2^-149 < 2^-126 and takes the same
//                  rounding; it gives 0 for every F <= 125, so for every Fixed format (F <= 62).
//
// Faults. NaN, infinity, a finite value whose rounded result does not fit the format
// (out_of_range), and, when the caller gives a limit, a finite value with |x| > |limit| compared
// exactly, before rounding (above_limit). A fault gives the value 0 and the fault code; nothing is
// clamped, and the fixed-point status word (fixed.hpp) is never touched.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sins/scalar/fixed.hpp"

namespace sins::proto {

static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4U,
              "the binary32 conversion needs float to be IEEE-754 binary32");

enum class Binary32Fault : std::uint8_t {
  none,
  not_a_number,
  infinite,
  out_of_range,  // finite, but the rounded value does not fit the target format
  above_limit,   // finite and representable, but its magnitude exceeds the caller's limit
};

// A converted value and its classification; value is 0 unless fault is none.
template <class T>
struct Binary32Value {
  T value;
  Binary32Fault fault;

  [[nodiscard]] constexpr bool ok() const { return fault == Binary32Fault::none; }
};

namespace detail {

inline constexpr std::uint32_t binary32_sign_mask = 0x80000000U;
inline constexpr std::uint32_t binary32_exponent_mask = 0x7F800000U;
inline constexpr std::uint32_t binary32_fraction_mask = 0x007FFFFFU;
inline constexpr int binary32_fraction_bits = 23;
// The exponent of the integer significand's last bit for E = 1 (and for subnormals): 1 - 127 - 23.
inline constexpr int binary32_min_exponent = -149;

// |x| * 2^frac_bits for a finite binary32 magnitude (the bits without the sign): the value rounded
// to nearest, ties to even; the value rounded down; and whether the rounding dropped non-zero bits.
// too_large when the exact value is 2^64 or more.
struct ScaledMagnitude {
  std::uint64_t rounded;
  std::uint64_t floor;
  bool inexact;
  bool too_large;
};

[[nodiscard]] constexpr ScaledMagnitude scale_binary32_magnitude(std::uint32_t magnitude_bits,
                                                                 int frac_bits) {
  const std::uint32_t exponent_field =
      magnitude_bits >> static_cast<unsigned>(binary32_fraction_bits);
  const std::uint32_t fraction_field = magnitude_bits & binary32_fraction_mask;
  // Integer significand m and the exponent of its last bit: |x| = m * 2^e.
  const std::uint32_t significand =
      exponent_field == 0U ? fraction_field
                           : fraction_field | (1U << static_cast<unsigned>(binary32_fraction_bits));
  const int exponent = exponent_field == 0U
                           ? binary32_min_exponent
                           : binary32_min_exponent + static_cast<int>(exponent_field) - 1;
  if (significand == 0U) {
    return {0U, 0U, false, false};
  }
  // |x| * 2^F = m * 2^k.
  const int k = exponent + frac_bits;
  if (k >= 0) {
    // m * 2^k < 2^(bit_width(m) + k).
    if (k + static_cast<int>(std::bit_width(significand)) > 64) {
      return {0U, 0U, false, true};
    }
    const std::uint64_t exact = static_cast<std::uint64_t>(significand) << static_cast<unsigned>(k);
    return {exact, exact, false, false};
  }
  const auto shift = static_cast<unsigned>(-k);
  // m < 2^24 <= 2^(shift - 1): below one half of the last place, so the value rounds to 0.
  if (shift > 24U) {
    return {0U, 0U, true, false};
  }
  const std::uint32_t floor = significand >> shift;
  const std::uint32_t remainder = significand & ((1U << shift) - 1U);
  const std::uint32_t half = 1U << (shift - 1U);
  const bool round_up = remainder > half || (remainder == half && (floor & 1U) != 0U);
  return {static_cast<std::uint64_t>(floor) + (round_up ? 1U : 0U), floor, remainder != 0U, false};
}

// The conversion into Fixed<S, F, O>; limit_magnitude is the largest |x| * 2^F accepted (exact).
template <class T>
[[nodiscard]] constexpr Binary32Value<T> binary32_to_fixed(std::uint32_t bits,
                                                           std::uint64_t limit_magnitude,
                                                           bool check_limit) {
  using S = typename T::storage_type;
  using U = sins::detail::UnsignedOf<S>;
  const bool negative = (bits & binary32_sign_mask) != 0U;
  const std::uint32_t magnitude_bits = bits & ~binary32_sign_mask;
  if ((magnitude_bits & binary32_exponent_mask) == binary32_exponent_mask) {
    const bool nan = (magnitude_bits & binary32_fraction_mask) != 0U;
    return {T{}, nan ? Binary32Fault::not_a_number : Binary32Fault::infinite};
  }
  const ScaledMagnitude scaled = scale_binary32_magnitude(magnitude_bits, T::frac_bits);
  // max() for a positive value, |min()| = max() + 1 for a negative one.
  const std::uint64_t format_magnitude =
      static_cast<std::uint64_t>(std::numeric_limits<S>::max()) + (negative ? 1U : 0U);
  if (scaled.too_large || scaled.rounded > format_magnitude) {
    return {T{}, Binary32Fault::out_of_range};
  }
  // |x| > limit exactly: the floor above the limit, or equal to it with bits dropped.
  if (check_limit &&
      (scaled.floor > limit_magnitude || (scaled.floor == limit_magnitude && scaled.inexact))) {
    return {T{}, Binary32Fault::above_limit};
  }
  const auto mag = static_cast<U>(scaled.rounded);
  // Two's-complement negation by mask: (mag XOR -1) + 1 for a negative value.
  const U negative_mask = static_cast<U>(U{0} - static_cast<U>(negative));
  const U raw = static_cast<U>((mag ^ negative_mask) - negative_mask);
  return {T::from_raw(static_cast<S>(raw)), Binary32Fault::none};
}

// The conversion into float or double; limit_magnitude >= 0, compared with |x|.
template <class T>
[[nodiscard]] constexpr Binary32Value<T> binary32_to_floating(std::uint32_t bits, T limit_magnitude,
                                                              bool check_limit) {
  const std::uint32_t magnitude_bits = bits & ~binary32_sign_mask;
  if ((magnitude_bits & binary32_exponent_mask) == binary32_exponent_mask) {
    const bool nan = (magnitude_bits & binary32_fraction_mask) != 0U;
    return {T{0}, nan ? Binary32Fault::not_a_number : Binary32Fault::infinite};
  }
  // Both conversions are exact: float to float, and float to double.
  const auto value = static_cast<T>(std::bit_cast<float>(bits));
  const auto magnitude = static_cast<T>(std::bit_cast<float>(magnitude_bits));
  if (check_limit && magnitude > limit_magnitude) {
    return {T{0}, Binary32Fault::above_limit};
  }
  return {value, Binary32Fault::none};
}

template <class T>
inline constexpr bool is_binary32_target_v =
    std::is_same_v<T, float> || std::is_same_v<T, double> || is_fixed_v<T>;

}  // namespace detail

// The binary32 pattern `bits` as a T (float, double or Fixed). Faults: NaN, infinity, and for
// Fixed a rounded value outside [min(), max()].
template <class T>
[[nodiscard]] constexpr Binary32Value<T> from_binary32_bits(std::uint32_t bits) {
  static_assert(detail::is_binary32_target_v<T>, "the target is float, double or sins::Fixed");
  if constexpr (is_fixed_v<T>) {
    return detail::binary32_to_fixed<T>(bits, 0U, false);
  } else {
    return detail::binary32_to_floating<T>(bits, T{0}, false);
  }
}

// The same, and also a fault (above_limit) when |x| > |limit|, compared exactly: a sensor's range
// in the target scalar, e.g. from_binary32_bits(bits, P::rate::from_decimal("10")).
template <class T>
[[nodiscard]] constexpr Binary32Value<T> from_binary32_bits(std::uint32_t bits, T limit) {
  static_assert(detail::is_binary32_target_v<T>, "the target is float, double or sins::Fixed");
  if constexpr (is_fixed_v<T>) {
    return detail::binary32_to_fixed<T>(
        bits, static_cast<std::uint64_t>(sins::detail::magnitude(limit.raw())), true);
  } else {
    return detail::binary32_to_floating<T>(bits, limit < T{0} ? -limit : limit, true);
  }
}

// A decoded frame value (ImuFrame::fog, ImuFrame::acc) by its bit pattern.
template <class T>
[[nodiscard]] constexpr Binary32Value<T> from_binary32(float x) {
  return from_binary32_bits<T>(std::bit_cast<std::uint32_t>(x));
}

template <class T>
[[nodiscard]] constexpr Binary32Value<T> from_binary32(float x, T limit) {
  return from_binary32_bits<T>(std::bit_cast<std::uint32_t>(x), limit);
}

}  // namespace sins::proto
