// Operands shared by the firmware checks of binary64 arithmetic (binary64_mul, binary64_div).
#pragma once

#include <cstdint>

#include "check_random.hpp"
#include "sins/platform/soft_binary64.hpp"

namespace sins::firmware {

// A binary64 with a random sign, the exponent field e (taken modulo 2^11) and the fraction's low
// 52 bits.
inline std::uint64_t binary64_with_exponent(CheckRandom& rng, std::uint64_t e,
                                            std::uint64_t fraction) {
  namespace sb = sins::platform::soft_binary64;
  return (rng.next() & sb::kSignBit) | ((e & sb::kExponentMax) << 52U) |
         (fraction & sb::kFractionMask);
}

// Special operands: both zeros, ±1, both infinities, quiet and signalling NaN of both signs, the
// smallest subnormals, the smallest normals, the largest finite values, the largest subnormal and
// its neighbour above, 0.5, 2^1023 and 2.
inline constexpr std::uint64_t binary64_special_operands[] = {
    0x0000000000000000ULL, 0x8000000000000000ULL, 0x3FF0000000000000ULL, 0xBFF0000000000000ULL,
    0x7FF0000000000000ULL, 0xFFF0000000000000ULL, 0x7FF8000000000000ULL, 0x7FF0000000000001ULL,
    0xFFF8000000000000ULL, 0x0000000000000001ULL, 0x8000000000000001ULL, 0x0010000000000000ULL,
    0x8010000000000000ULL, 0x7FEFFFFFFFFFFFFFULL, 0xFFEFFFFFFFFFFFFFULL, 0x000FFFFFFFFFFFFFULL,
    0x0010000000000001ULL, 0x3FE0000000000000ULL, 0x7FE0000000000000ULL, 0x4000000000000000ULL};

// special(a, b) for every pair of special operands, and then, for each special a, versus(a, x)
// for 200 random x with exponent fields 0 to 2046 (zeros and subnormals among them). Stops and
// returns false at the first call that returns false.
template <class Special, class Versus>
bool check_special_operands(CheckRandom& rng, Special&& special, Versus&& versus) {
  for (const std::uint64_t a : binary64_special_operands) {
    for (const std::uint64_t b : binary64_special_operands) {
      if (!special(a, b)) {
        return false;
      }
    }
    for (int i = 0; i < 200; ++i) {
      const std::uint64_t e = rng.next() % 2047U;
      if (!versus(a, binary64_with_exponent(rng, e, rng.next()))) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace sins::firmware
