// The Cortex-M4F's binary64 division against the run-time library's, on the target: the calls the
// compiler emits go to __wrap___aeabi_ddiv (platform/cortex-m/aeabi_binary64.cpp), which divides
// two normal operands with a normal quotient by soft_binary64::divide_normal and hands every other
// pair to the library's routine, linked as __real___aeabi_ddiv. The two are compared bit for bit
// on operand pairs of every class: random normal operands at every exponent and with exponent
// differences across the fast path's limits (quotients near the subnormal range and near
// overflow), quotients near 1 on both sides, quotients on and beside rounding boundaries (a the
// rounded product b q, and its neighbours), exact quotients of short significands, significands at
// the ends of their binades, zeros, subnormals, infinities and NaN against each other and against
// normal operands. Prints the count of pairs and exits with status 1 on the first mismatch, which
// it prints.
#include <bit>
#include <cstdint>

#include "check_binary64.hpp"
#include "check_random.hpp"
#include "golden_case.hpp"
#include "sins/platform/soft_binary64.hpp"

namespace sb = sins::platform::soft_binary64;
using sins::firmware::binary64_with_exponent;

extern "C" {
[[gnu::pcs("aapcs")]] double __aeabi_ddiv(double a, double b) noexcept;
[[gnu::pcs("aapcs")]] double __real___aeabi_ddiv(double a, double b) noexcept;
[[gnu::pcs("aapcs")]] double __aeabi_dmul(double a, double b) noexcept;
}

namespace {

// The operands, a fixed sequence.
struct Random : sins::firmware::CheckRandom {
  Random() : CheckRandom{0x9FB21C651E98DF25ULL} {}
};

std::uint64_t pairs = 0;

// a / b; false (and a printed line) on a mismatch.
bool check(std::uint64_t a, std::uint64_t b) {
  ++pairs;
  const double x = std::bit_cast<double>(a);
  const double y = std::bit_cast<double>(b);
  const auto quotient = std::bit_cast<std::uint64_t>(__aeabi_ddiv(x, y));
  const auto want = std::bit_cast<std::uint64_t>(__real___aeabi_ddiv(x, y));
  if (quotient == want) {
    return true;
  }
  sins::golden::Line()
      .text("mismatch a=")
      .hex(a, 16)
      .text(" b=")
      .hex(b, 16)
      .text(" div=")
      .hex(quotient, 16)
      .text(" want=")
      .hex(want, 16)
      .emit();
  return false;
}

// a / b and b / a.
bool check_both(std::uint64_t a, std::uint64_t b) {
  return check(a, b) && check(b, a);
}

}  // namespace

int main() {
  Random rng;
  // Random normal operands: exponents anywhere, and exponent differences that put the quotient's
  // biased exponent near the fast path's limits 1 and 2045.
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t ea = 1U + rng.next() % 2046U;
    const std::uint64_t eb = 1U + rng.next() % 2046U;
    if (!check_both(binary64_with_exponent(rng, ea, rng.next()),
                    binary64_with_exponent(rng, eb, rng.next()))) {
      return 1;
    }
    const std::uint64_t low_b = 1027U + rng.next() % 1019U;
    const std::uint64_t low_a = low_b - 1023U + rng.next() % 7U - 3U;  // quotient exponent -3..3
    const std::uint64_t high_b = 1U + rng.next() % 1000U;
    const std::uint64_t high_a = high_b + 1020U + rng.next() % 7U;  // 2043..2049
    if (!check(binary64_with_exponent(rng, low_a, rng.next()),
               binary64_with_exponent(rng, low_b, rng.next())) ||
        !check(binary64_with_exponent(rng, high_a, rng.next()),
               binary64_with_exponent(rng, high_b, rng.next()))) {
      return 1;
    }
  }
  // Quotients near 1 and near powers of two: the same significand, and significands a few units
  // apart on either side.
  for (int i = 0; i < 50000; ++i) {
    const std::uint64_t eb = 200U + rng.next() % 1600U;
    const std::uint64_t b = binary64_with_exponent(rng, eb, rng.next()) & ~sb::kSignBit;
    const std::uint64_t ea = eb + rng.next() % 5U - 2U;
    const std::uint64_t same = (ea << 52U) | (b & sb::kFractionMask);
    if (!check(same, b) || !check(same + 1U, b) || !check(same - 1U, b) ||
        !check(same + 1U + rng.next() % 8U, b) || !check(same - 1U - rng.next() % 8U, b)) {
      return 1;
    }
  }
  // Quotients on and beside rounding boundaries: a = b q rounded, for random q, and its two
  // neighbours; and exact quotients: short significands whose product is exact.
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t b = binary64_with_exponent(rng, 900U + rng.next() % 200U, rng.next());
    const std::uint64_t q = binary64_with_exponent(rng, 1000U + rng.next() % 48U, rng.next());
    const auto product = std::bit_cast<std::uint64_t>(
        __aeabi_dmul(std::bit_cast<double>(b), std::bit_cast<double>(q)));
    const std::uint64_t fb = (rng.next() % (std::uint64_t{1} << 26U)) << 26U;
    const std::uint64_t fq = (rng.next() % (std::uint64_t{1} << 26U)) << 26U;
    const std::uint64_t short_b = binary64_with_exponent(rng, 1000U + rng.next() % 48U, fb);
    const std::uint64_t short_q = binary64_with_exponent(rng, 1000U + rng.next() % 48U, fq);
    const auto exact = std::bit_cast<std::uint64_t>(
        __aeabi_dmul(std::bit_cast<double>(short_b), std::bit_cast<double>(short_q)));
    if (!check(product, b) || !check(product + 1U, b) || !check(product - 1U, b) ||
        !check(exact, short_b) || !check(exact, short_q)) {
      return 1;
    }
  }
  // Significands at the ends of their binades, at exponents across the range.
  constexpr std::uint64_t kFractions[] = {0U, 1U, 2U, sb::kFractionMask - 1U, sb::kFractionMask};
  constexpr std::uint64_t kExponents[] = {1U, 2U, 1022U, 1023U, 1024U, 2045U, 2046U};
  for (const std::uint64_t fa : kFractions) {
    for (const std::uint64_t fb : kFractions) {
      for (const std::uint64_t ea : kExponents) {
        for (const std::uint64_t eb : kExponents) {
          if (!check((ea << 52U) | fa, (eb << 52U) | fb) ||
              !check((ea << 52U) | fa | sb::kSignBit, (eb << 52U) | fb)) {
            return 1;
          }
        }
      }
    }
  }
  // Special operands against each other and against random operands (check_special_operands).
  if (!sins::firmware::check_special_operands(rng, check, check_both)) {
    return 1;
  }
  sins::golden::Line()
      .text("binary64_div: ")
      .number(pairs)
      .text(" operand pairs, the fast path equals the run-time library")
      .emit();
  return 0;
}
