// The Cortex-M4F's binary64 addition against its reference, on the target: the run-time library
// functions of platform/cortex-m/aeabi_binary64.cpp (Thumb-2 assembly for two normal operands)
// against sins::platform::soft_binary64::add (integer C++, which test_soft_binary64 checks
// against the host's FPU bit for bit). Operand pairs of every class: random normal operands at
// every exponent difference, sums on and beside rounding boundaries, operands whose bits beyond
// the guard word decide the rounding, cancellations down to the subnormal range, overflow, zeros,
// subnormals, infinities and NaN. Prints the count of pairs and exits with status 1 on the first
// mismatch, which it prints.
#include <bit>
#include <cstdint>

#include "check_random.hpp"
#include "golden_case.hpp"
#include "sins/platform/soft_binary64.hpp"

namespace sb = sins::platform::soft_binary64;

extern "C" {
[[gnu::pcs("aapcs")]] double __aeabi_dadd(double a, double b) noexcept;
[[gnu::pcs("aapcs")]] double __aeabi_dsub(double a, double b) noexcept;
[[gnu::pcs("aapcs")]] double __aeabi_drsub(double a, double b) noexcept;
}

namespace {

// The operands, a fixed sequence.
struct Random : sins::firmware::CheckRandom {
  Random() : CheckRandom{0x9E3779B97F4A7C15ULL} {}
};

std::uint64_t with_exponent(Random& rng, std::uint64_t e) {
  return (rng.next() & sb::kSignBit) | ((e & sb::kExponentMax) << 52U) |
         (rng.next() & sb::kFractionMask);
}

std::uint64_t pairs = 0;

// One pair through the three entry points; false (and a printed line) on a mismatch.
bool check(std::uint64_t a, std::uint64_t b) {
  ++pairs;
  const double x = std::bit_cast<double>(a);
  const double y = std::bit_cast<double>(b);
  const std::uint64_t sum = std::bit_cast<std::uint64_t>(__aeabi_dadd(x, y));
  const std::uint64_t difference = std::bit_cast<std::uint64_t>(__aeabi_dsub(x, y));
  const std::uint64_t reverse = std::bit_cast<std::uint64_t>(__aeabi_drsub(x, y));
  const std::uint64_t want_sum = sb::add(a, b);
  const std::uint64_t want_difference = sb::subtract(a, b);
  const std::uint64_t want_reverse = sb::subtract(b, a);
  if (sum == want_sum && difference == want_difference && reverse == want_reverse) {
    return true;
  }
  sins::golden::Line()
      .text("mismatch a=")
      .hex(a, 16)
      .text(" b=")
      .hex(b, 16)
      .text(" add=")
      .hex(sum, 16)
      .text(" want=")
      .hex(want_sum, 16)
      .text(" sub=")
      .hex(difference, 16)
      .text(" want=")
      .hex(want_difference, 16)
      .text(" rsub=")
      .hex(reverse, 16)
      .text(" want=")
      .hex(want_reverse, 16)
      .emit();
  return false;
}

}  // namespace

int main() {
  Random rng;
  // Normal operands at every exponent difference 0..69, both orders of magnitude.
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t ea = 1U + rng.next() % 2046U;
    const std::uint64_t d = rng.next() % 70U;
    const std::uint64_t eb = ea > d ? ea - d : 0U;
    if (!check(with_exponent(rng, ea), with_exponent(rng, eb)) ||
        !check(with_exponent(rng, eb), with_exponent(rng, ea))) {
      return 1;
    }
  }
  // Sums on and beside rounding boundaries: b a multiple k/4 of a's ulp, a near a binade's ends.
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t ea = 60U + rng.next() % 1987U;
    std::uint64_t a = with_exponent(rng, ea);
    if ((i & 1) != 0) {
      a = (a & ~sb::kFractionMask) |
          ((i & 2) != 0 ? sb::kFractionMask - rng.next() % 4U : rng.next() % 4U);
    }
    const std::uint64_t k = 1U + rng.next() % 15U;
    const int lead = 63 - std::countl_zero(k);
    const std::uint64_t eb = ea - 54U + static_cast<std::uint64_t>(lead);
    const std::uint64_t b = (rng.next() & sb::kSignBit) | (eb << 52U) |
                            ((k << static_cast<unsigned>(52 - lead)) & sb::kFractionMask);
    if (!check(a, b)) {
      return 1;
    }
  }
  // b with a few bits set, one of them its lowest, at every exponent difference 2..69: the guard
  // word of the aligned b is then a power of two, a tie or zero while bits beyond it survive only
  // as the sticky bit, which decides the rounding (sums and differences).
  for (std::uint64_t d = 2; d < 70U; ++d) {
    for (unsigned k = 0; k < 52U; ++k) {
      const std::uint64_t ea = 100U + rng.next() % 1900U;
      const std::uint64_t fraction = (std::uint64_t{1} << k) | 1U;
      const std::uint64_t b = (rng.next() & sb::kSignBit) | ((ea - d) << 52U) | fraction;
      const std::uint64_t a = (rng.next() & sb::kSignBit) | (ea << 52U) |
                              ((k & 1U) != 0U ? sb::kFractionMask : rng.next() & 3U);
      if (!check(a, b) || !check(a, b ^ sb::kSignBit) || !check(a, b & ~sb::kFractionMask)) {
        return 1;
      }
    }
  }
  // Cancellation: x - x, x and -x one ulp apart, and operands in the lowest binades.
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t x = with_exponent(rng, rng.next() % 2047U);
    if (!check(x, x ^ sb::kSignBit) || !check(x, (x + 1U) ^ sb::kSignBit) ||
        !check(with_exponent(rng, rng.next() % 3U), with_exponent(rng, rng.next() % 3U))) {
      return 1;
    }
  }
  // Special operands against each other.
  constexpr std::uint64_t kSpecial[] = {
      0x0000000000000000ULL, 0x8000000000000000ULL, 0x3FF0000000000000ULL, 0xBFF0000000000000ULL,
      0x7FF0000000000000ULL, 0xFFF0000000000000ULL, 0x7FF8000000000000ULL, 0x7FF0000000000001ULL,
      0x0000000000000001ULL, 0x8000000000000001ULL, 0x0010000000000000ULL, 0x8010000000000000ULL,
      0x7FEFFFFFFFFFFFFFULL, 0xFFEFFFFFFFFFFFFFULL, 0x000FFFFFFFFFFFFFULL, 0x0010000000000001ULL,
      0x3FE0000000000000ULL, 0x7FE0000000000000ULL};
  for (const std::uint64_t a : kSpecial) {
    for (const std::uint64_t b : kSpecial) {
      if (!check(a, b)) {
        return 1;
      }
    }
  }
  sins::golden::Line()
      .text("soft_binary64: ")
      .number(pairs)
      .text(" operand pairs, addition, subtraction and reverse subtraction equal the reference")
      .emit();
  return 0;
}
