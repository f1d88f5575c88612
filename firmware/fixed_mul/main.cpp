// The Cortex-M4F's q64 product (the Armv7E-M assembly of sins/scalar/fixed.hpp:
// signed_wide_mul, mul_raw_two_word) against the portable two-word arithmetic it replaces, on
// the target: random operands of every magnitude and sign, every shift from 33 to 63, operands
// at the ends of the range (saturation in both directions) and rounding ties. Prints the count of
// products and exits with status 1 on the first mismatch, which it prints.
#include <cstdint>

#include "golden_case.hpp"
#include "sins/scalar/fixed.hpp"

namespace d = sins::detail;

namespace {

// The portable form: four 32 x 32 products (wide_mul), the sign correction, sar_round_even and
// the saturating narrowing with select_bits; and whether it saturated.
struct PortableProduct {
  std::int64_t value;
  bool overflow;
};

PortableProduct portable_product(std::int64_t a, std::int64_t b, unsigned shift) {
  using u64 = std::uint64_t;
  const auto ua = static_cast<u64>(a);
  const auto ub = static_cast<u64>(b);
  d::U128 p = d::wide_mul<d::U128>(ua, ub);
  p.hi = p.hi - (ub & d::sign_word(ua)) - (ua & d::sign_word(ub));
  const d::U128 q = d::sar_round_even(p, shift);
  const bool overflow = q.hi != d::sign_word(q.lo);
  const u64 bound = 0x7FFFFFFFFFFFFFFFULL + static_cast<u64>(d::is_negative(q));
  return {static_cast<std::int64_t>(d::select_bits(overflow, bound, q.lo)), overflow};
}

struct Random {
  std::uint64_t state = 0x9E3779B97F4A7C15ULL;
  std::uint64_t next() {
    state ^= state >> 12U;
    state ^= state << 25U;
    state ^= state >> 27U;
    return state * 0x2545F4914F6CDD1DULL;
  }
};

std::uint64_t products = 0;

bool check(std::int64_t a, std::int64_t b, unsigned shift) {
  ++products;
  sins::clear_fixed_status();
  const std::int64_t got = d::mul_raw_two_word<sins::saturate>(a, b, shift);
  const bool got_overflow = sins::fixed_status() != 0U;
  const PortableProduct portable = portable_product(a, b, shift);
  const std::int64_t want = portable.value;
  const bool want_overflow = portable.overflow;
  if (got == want && got_overflow == want_overflow) {
    return true;
  }
  sins::golden::Line()
      .text("mismatch a=")
      .hex(static_cast<std::uint64_t>(a), 16)
      .text(" b=")
      .hex(static_cast<std::uint64_t>(b), 16)
      .text(" shift=")
      .number(shift)
      .text(" got=")
      .hex(static_cast<std::uint64_t>(got), 16)
      .text(got_overflow ? " (overflow)" : "")
      .text(" want=")
      .hex(static_cast<std::uint64_t>(want), 16)
      .text(want_overflow ? " (overflow)" : "")
      .emit();
  return false;
}

}  // namespace

int main() {
  Random rng;
  for (int i = 0; i < 200000; ++i) {
    const auto a = static_cast<std::int64_t>(rng.next()) >> (rng.next() % 64U);
    const auto b = static_cast<std::int64_t>(rng.next()) >> (rng.next() % 64U);
    const auto shift = static_cast<unsigned>(33U + rng.next() % 31U);
    if (!check(a, b, shift)) {
      return 1;
    }
  }
  constexpr std::int64_t kEdges[] = {0,
                                     1,
                                     -1,
                                     2,
                                     -2,
                                     std::int64_t{1} << 62,
                                     -(std::int64_t{1} << 62),
                                     0x7FFFFFFFFFFFFFFFLL,
                                     -0x7FFFFFFFFFFFFFFFLL - 1,
                                     0x100000000LL,
                                     -0x100000000LL,
                                     0xFFFFFFFFLL,
                                     -0xFFFFFFFFLL};
  for (unsigned shift = 33U; shift < 64U; ++shift) {
    for (const std::int64_t a : kEdges) {
      for (const std::int64_t b : kEdges) {
        // Ties: a product of exactly (2 m + 1) 2^(shift - 1) for a few m.
        const std::int64_t tie =
            static_cast<std::int64_t>((static_cast<std::uint64_t>(a) << 1U | 1U) << (shift - 33U));
        if (!check(a, b, shift) || !check(tie, std::int64_t{1} << 32, shift) ||
            !check(-tie, std::int64_t{1} << 32, shift)) {
          return 1;
        }
      }
    }
  }
  sins::golden::Line()
      .text("fixed_mul: ")
      .number(products)
      .text(" q64 products equal the portable two-word arithmetic")
      .emit();
  return 0;
}
