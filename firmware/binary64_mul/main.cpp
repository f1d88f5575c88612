// The Cortex-M4F's binary64 multiplication against the run-time library's, on the target: the
// calls the compiler emits go to __wrap___aeabi_dmul (platform/cortex-m/aeabi_binary64.cpp: a
// Thumb-2 path for normal operands and zeros), which hands every other pair to the library's
// routine, linked as __real___aeabi_dmul. The two are compared bit for bit on operand pairs of
// every class: random normal operands with the exponent sum across the fast path's limits (and
// products that overflow or fall into the subnormal range), significands of few bits whose
// products are exact or exact ties, round bits with one sticky bit at every position, products
// on both sides of a power of two, zeros, subnormals, infinities and NaN. Prints the count of pairs
// and exits with status 1 on the first mismatch, which it prints.
#include <bit>
#include <cstdint>

#include "check_binary64.hpp"
#include "check_random.hpp"
#include "golden_case.hpp"
#include "sins/platform/soft_binary64.hpp"

namespace sb = sins::platform::soft_binary64;
using sins::firmware::binary64_with_exponent;

extern "C" {
[[gnu::pcs("aapcs")]] double __aeabi_dmul(double a, double b) noexcept;
[[gnu::pcs("aapcs")]] double __real___aeabi_dmul(double a, double b) noexcept;
}

namespace {

// The operands, a fixed sequence.
struct Random : sins::firmware::CheckRandom {
  Random() : CheckRandom{0x2545F4914F6CDD1DULL} {}
};

std::uint64_t pairs = 0;

// One pair in both orders; false (and a printed line) on a mismatch.
bool check(std::uint64_t a, std::uint64_t b) {
  for (int order = 0; order < 2; ++order) {
    ++pairs;
    const double x = std::bit_cast<double>(order == 0 ? a : b);
    const double y = std::bit_cast<double>(order == 0 ? b : a);
    const auto product = std::bit_cast<std::uint64_t>(__aeabi_dmul(x, y));
    const auto want = std::bit_cast<std::uint64_t>(__real___aeabi_dmul(x, y));
    if (product != want) {
      sins::golden::Line()
          .text("mismatch a=")
          .hex(std::bit_cast<std::uint64_t>(x), 16)
          .text(" b=")
          .hex(std::bit_cast<std::uint64_t>(y), 16)
          .text(" mul=")
          .hex(product, 16)
          .text(" want=")
          .hex(want, 16)
          .emit();
      return false;
    }
  }
  return true;
}

}  // namespace

int main() {
  Random rng;
  // Random normal operands: exponents anywhere, and exponent sums s = ea + eb near the fast
  // path's limits 1024 and 3067 (the results near the subnormal range and near overflow).
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t ea = 1U + rng.next() % 2046U;
    const std::uint64_t eb = 1U + rng.next() % 2046U;
    if (!check(binary64_with_exponent(rng, ea, rng.next()),
               binary64_with_exponent(rng, eb, rng.next()))) {
      return 1;
    }
    const std::uint64_t low_a = 1U + rng.next() % 1022U;
    const std::uint64_t low_sum = 1020U + rng.next() % 9U;  // 1020..1028
    const std::uint64_t high_a = 1021U + rng.next() % 1025U;
    const std::uint64_t high_sum = 3063U + rng.next() % 9U;  // 3063..3071
    if (!check(binary64_with_exponent(rng, low_a, rng.next()),
               binary64_with_exponent(rng, low_sum - low_a, rng.next())) ||
        !check(binary64_with_exponent(rng, high_a, rng.next()),
               binary64_with_exponent(rng, high_sum - high_a, rng.next()))) {
      return 1;
    }
  }
  // Significands of at most 27 bits: products of at most 54 bits, exact or exact ties (round to
  // even both ways), at ordinary exponents and near the limits.
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t fa = (rng.next() % (std::uint64_t{1} << 26U)) << 26U;
    const std::uint64_t fb = (rng.next() % (std::uint64_t{1} << 26U)) << 26U;
    const std::uint64_t ea = 1000U + rng.next() % 48U;
    const std::uint64_t eb = (i & 3) == 0 ? 1024U - ea + rng.next() % 3U : 1000U + rng.next() % 48U;
    if (!check(binary64_with_exponent(rng, ea, fa), binary64_with_exponent(rng, eb, fb))) {
      return 1;
    }
  }
  // Products just below and just above a power of two (the one-bit normalisation and the rounding
  // carry into the exponent): x times y with y near 1/x, and fractions of all ones.
  for (int i = 0; i < 50000; ++i) {
    const std::uint64_t ea = 900U + rng.next() % 200U;
    const std::uint64_t a = binary64_with_exponent(rng, ea, rng.next());
    const double reciprocal = 1.0 / std::bit_cast<double>(a);
    const std::uint64_t r = std::bit_cast<std::uint64_t>(reciprocal);
    const std::uint64_t ones = binary64_with_exponent(rng, ea, sb::kFractionMask - rng.next() % 8U);
    if (!check(a, r) || !check(a, r + 1U) || !check(a, r - 1U) ||
        !check(ones, binary64_with_exponent(rng, 1023U, rng.next() % 8U))) {
      return 1;
    }
  }
  // (1 + x 2^-52)(1 + 2^-52) with x = 2^51 + 2^k leaves exactly half an ulp plus 2^k below the
  // significand: a round bit with one sticky bit, for every k, so also one that only the lowest
  // word of the 128-bit product holds; x = 2^51 is an exact tie. The same with 2 - 2^-52 as the
  // second factor, whose product needs no normalising shift.
  for (unsigned k = 0; k <= 51U; ++k) {
    const std::uint64_t x = (std::uint64_t{1} << 51U) | (std::uint64_t{1} << k);
    for (const std::uint64_t e : {std::uint64_t{1023U}, 1U + rng.next() % 2046U}) {
      const std::uint64_t a = binary64_with_exponent(rng, e, x);
      if (!check(a, 0x3FF0000000000001ULL) || !check(a, 0x3FFFFFFFFFFFFFFFULL) ||
          !check(binary64_with_exponent(rng, e, std::uint64_t{1} << 51U), 0x3FF0000000000001ULL) ||
          !check(binary64_with_exponent(rng, e, std::uint64_t{1} << k), 0x3FF0000000000001ULL)) {
        return 1;
      }
    }
  }
  // Special operands against each other and against random operands (check_special_operands).
  if (!sins::firmware::check_special_operands(rng, check, check)) {
    return 1;
  }
  sins::golden::Line()
      .text("binary64_mul: ")
      .number(pairs)
      .text(" operand pairs, the fast path equals the run-time library")
      .emit();
  return 0;
}
