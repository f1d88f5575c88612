// Test helpers shared by every suite: a double into a kernel scalar and back (the kernel itself
// never converts through double), and bit-for-bit equality of two scalars.
#pragma once

#include <bit>
#include <cstdint>

#include "sins/scalar/fixed.hpp"

namespace sins::test {

template <class T>
T from_host(double x) {
  if constexpr (is_fixed_v<T>) {
    return sins::from_double<T>(x);
  } else {
    return static_cast<T>(x);
  }
}

template <class T>
double to_host(T x) {
  if constexpr (is_fixed_v<T>) {
    return sins::to_double(x);
  } else {
    return static_cast<double>(x);
  }
}

// The same bits: raw integers for fixed point, bit patterns for floating point (so that -0.0 and
// +0.0 differ and a NaN equals itself).
template <class T>
bool same_bits(T a, T b) {
  if constexpr (is_fixed_v<T>) {
    return a.raw() == b.raw();
  } else if constexpr (sizeof(T) == 4) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
  } else {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  }
}

}  // namespace sins::test
