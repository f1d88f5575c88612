// The Cortex-M4F's q64 products, dot products and additions (the Armv7E-M assembly of
// sins/scalar/fixed.hpp and wide_int.hpp: wide_mul, signed_wide_mul, mul_raw_two_word,
// armv7em_dot_two_word, armv7em_add_saturate) against the portable two-word arithmetic they
// replace, on the target. Products: random operands of every magnitude and sign, every shift from
// 33 to 63, operands at the ends of the range (saturation in both directions) and rounding ties.
// Sums a0 b0 + a1 b1 + a2 b2 (shifts 36 to 62) and differences a0 b0 - a1 b1 (36 to 63): random
// operands, sums that cancel, that overflow in either direction or wrap modulo 2^128 (three
// products of 2^126), and ties; each against round_wrapped_sum_of_products_two_word and
// round_sum_of_products_portable. The same sums with a carried residual added before rounding
// (fixed_dot3_with_feedback): value, status and the sum's low word against the two-word form.
// Saturating additions and subtractions (armv7em_add_saturate
// behind Fixed's operators): random operands near the range's ends and the edge operands. Prints
// the counts and exits with status 1 on the first mismatch, which it prints.
#include <cstdint>

#include "check_random.hpp"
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

// The unsigned 64 x 64 -> 128-bit product from four 32 x 32 -> 64-bit products in C++ (the
// portable form of d::wide_mul, which the target takes from UMULL and UMAAL).
d::U128 portable_wide_mul(std::uint64_t a, std::uint64_t b) {
  constexpr std::uint64_t kMask32 = 0xFFFFFFFFU;
  const std::uint64_t ll = (a & kMask32) * (b & kMask32);
  const std::uint64_t lh = (a & kMask32) * (b >> 32U);
  const std::uint64_t hl = (a >> 32U) * (b & kMask32);
  const std::uint64_t hh = (a >> 32U) * (b >> 32U);
  const std::uint64_t mid = (ll >> 32U) + (lh & kMask32) + (hl & kMask32);
  return {hh + (lh >> 32U) + (hl >> 32U) + (mid >> 32U), (mid << 32U) | (ll & kMask32)};
}

PortableProduct portable_product(std::int64_t a, std::int64_t b, unsigned shift) {
  using u64 = std::uint64_t;
  const auto ua = static_cast<u64>(a);
  const auto ub = static_cast<u64>(b);
  d::U128 p = portable_wide_mul(ua, ub);
  p.hi = p.hi - (ub & d::sign_word(ua)) - (ua & d::sign_word(ub));
  const d::U128 q = d::sar_round_even(p, shift);
  const bool overflow = q.hi != d::sign_word(q.lo);
  const u64 bound = 0x7FFFFFFFFFFFFFFFULL + static_cast<u64>(d::is_negative(q));
  return {static_cast<std::int64_t>(d::select_bits(overflow, bound, q.lo)), overflow};
}

// The operands, a fixed sequence.
struct Random : sins::firmware::CheckRandom {
  Random() : CheckRandom{0x9E3779B97F4A7C15ULL} {}
};

std::uint64_t products = 0;

// " shift=S got=G want=W" on a mismatch line, each value marked when it overflowed.
sins::golden::Line& got_want(sins::golden::Line& line, unsigned shift, std::int64_t got,
                             bool got_overflow, std::int64_t want, bool want_overflow) {
  return line.text(" shift=")
      .number(shift)
      .text(" got=")
      .hex(static_cast<std::uint64_t>(got), 16)
      .text(got_overflow ? " (overflow)" : "")
      .text(" want=")
      .hex(static_cast<std::uint64_t>(want), 16)
      .text(want_overflow ? " (overflow)" : "");
}

bool check(std::int64_t a, std::int64_t b, unsigned shift) {
  ++products;
  const auto ua = static_cast<std::uint64_t>(a);
  const auto ub = static_cast<std::uint64_t>(b);
  if (!(d::wide_mul<d::U128>(ua, ub) == portable_wide_mul(ua, ub))) {
    sins::golden::Line()
        .text("mismatch in the unsigned product a=")
        .hex(ua, 16)
        .text(" b=")
        .hex(ub, 16)
        .emit();
    return false;
  }
  sins::clear_fixed_status();
  const std::int64_t got = d::mul_raw_two_word<sins::saturate>(a, b, shift);
  const bool got_overflow = sins::fixed_status() != 0U;
  const PortableProduct portable = portable_product(a, b, shift);
  const std::int64_t want = portable.value;
  const bool want_overflow = portable.overflow;
  if (got == want && got_overflow == want_overflow) {
    return true;
  }
  sins::golden::Line line;
  line.text("mismatch a=")
      .hex(static_cast<std::uint64_t>(a), 16)
      .text(" b=")
      .hex(static_cast<std::uint64_t>(b), 16);
  got_want(line, shift, got, got_overflow, want, want_overflow).emit();
  return false;
}

std::uint64_t sums = 0;

// One sum (or difference) of products through the assembly and both portable forms: value and
// overflow flag.
bool check_dot(const std::int64_t (&a)[3], const std::int64_t (&b)[3], unsigned shift,
               bool difference) {
  ++sums;
  const bool subtract[3] = {false, difference, false};
  const std::int64_t b2 = difference ? 0 : b[2];
  const std::int64_t bb[3] = {b[0], b[1], b2};
  sins::clear_fixed_status();
  const std::int64_t got =
      difference ? d::armv7em_dot_two_word<true>(a[0], b[0], a[1], b[1], a[2], b2, shift)
                 : d::armv7em_dot_two_word<false>(a[0], b[0], a[1], b[1], a[2], b2, shift);
  const bool got_overflow = sins::fixed_status() != 0U;
  sins::clear_fixed_status();
  const std::int64_t portable =
      d::round_sum_of_products_portable<std::int64_t, sins::saturate>(a, bb, shift, subtract);
  const bool portable_overflow = sins::fixed_status() != 0U;
  // The wrapped form holds for shifts up to 62 (at 63 only the portable one is the reference).
  sins::clear_fixed_status();
  const std::int64_t wrapped =
      shift <= 62U
          ? d::round_wrapped_sum_of_products_two_word<sins::saturate>(a, bb, shift, subtract)
          : portable;
  const bool wrapped_overflow = shift <= 62U ? sins::fixed_status() != 0U : portable_overflow;
  if (got == wrapped && got == portable && got_overflow == wrapped_overflow &&
      got_overflow == portable_overflow) {
    return true;
  }
  sins::golden::Line line;
  line.text(difference ? "mismatch (difference)" : "mismatch (sum)");
  for (int i = 0; i < 3; ++i) {
    line.text(" a=").hex(static_cast<std::uint64_t>(a[i]), 16);
    line.text(" b=").hex(static_cast<std::uint64_t>(bb[i]), 16);
  }
  got_want(line, shift, got, got_overflow, wrapped, wrapped_overflow)
      .text(" portable=")
      .hex(static_cast<std::uint64_t>(portable), 16)
      .emit();
  return false;
}

std::uint64_t carried_sums = 0;

// A sum of products with `carried` added before rounding, through the assembly and the portable
// two-word form: value, overflow flag and the low 64 bits of the sum.
bool check_carried_dot(const std::int64_t (&a)[3], const std::int64_t (&b)[3], unsigned shift,
                       std::int64_t carried) {
  ++carried_sums;
  const bool none[3] = {false, false, false};
  std::uint64_t got_low = 0;
  sins::clear_fixed_status();
  const std::int64_t got =
      d::armv7em_dot_two_word<false>(a[0], b[0], a[1], b[1], a[2], b[2], shift, carried, &got_low);
  const bool got_overflow = sins::fixed_status() != 0U;
  std::uint64_t want_low = 0;
  sins::clear_fixed_status();
  const std::int64_t want = d::round_wrapped_sum_of_products_two_word<sins::saturate>(
      a, b, shift, none, carried, &want_low);
  const bool want_overflow = sins::fixed_status() != 0U;
  if (got == want && got_overflow == want_overflow && got_low == want_low) {
    return true;
  }
  sins::golden::Line line;
  line.text("mismatch (carried sum)");
  for (int i = 0; i < 3; ++i) {
    line.text(" a=").hex(static_cast<std::uint64_t>(a[i]), 16);
    line.text(" b=").hex(static_cast<std::uint64_t>(b[i]), 16);
  }
  line.text(" carried=").hex(static_cast<std::uint64_t>(carried), 16);
  got_want(line, shift, got, got_overflow, want, want_overflow).emit();
  return false;
}

// A residual as fixed_dot3_with_feedback carries it: |carried| <= 2^(shift - 1), the ends included.
std::int64_t carried_residual(Random& rng, unsigned shift) {
  const std::int64_t half = std::int64_t{1} << (shift - 1U);
  switch (rng.next() % 4U) {
    case 0:
      return half;
    case 1:
      return -half;
    default:
      return static_cast<std::int64_t>(rng.next() % (2U * static_cast<std::uint64_t>(half) + 1U)) -
             half;
  }
}

std::uint64_t additions = 0;

// a + b and a - b through Fixed's operators (the assembly on the target) against the portable
// rule: the wrapped two's-complement result, or on a signed overflow the bound of a's sign.
bool check_add(std::int64_t a, std::int64_t b) {
  using Q = sins::Fixed<std::int64_t, 60>;
  using u64 = std::uint64_t;
  for (int subtract = 0; subtract < 2; ++subtract) {
    ++additions;
    const auto ua = static_cast<u64>(a);
    const auto ub = static_cast<u64>(b);
    const u64 wrapped = subtract != 0 ? ua - ub : ua + ub;
    const bool want_overflow = subtract != 0 ? (((ua ^ ub) & (ua ^ wrapped)) >> 63U) != 0U
                                             : (((ua ^ wrapped) & (ub ^ wrapped)) >> 63U) != 0U;
    const u64 bound = 0x7FFFFFFFFFFFFFFFULL + (ua >> 63U);
    const auto want = static_cast<std::int64_t>(want_overflow ? bound : wrapped);
    sins::clear_fixed_status();
    const Q x = Q::from_raw(a);
    const Q y = Q::from_raw(b);
    const std::int64_t got = (subtract != 0 ? x - y : x + y).raw();
    const bool got_overflow = sins::fixed_status() != 0U;
    if (got != want || got_overflow != want_overflow) {
      sins::golden::Line()
          .text(subtract != 0 ? "mismatch a - b, a=" : "mismatch a + b, a=")
          .hex(ua, 16)
          .text(" b=")
          .hex(ub, 16)
          .text(" got=")
          .hex(static_cast<u64>(got), 16)
          .text(got_overflow ? " (overflow)" : "")
          .text(" want=")
          .hex(static_cast<u64>(want), 16)
          .text(want_overflow ? " (overflow)" : "")
          .emit();
      return false;
    }
  }
  return true;
}

bool check_dots(Random& rng) {
  constexpr std::int64_t kMax = 0x7FFFFFFFFFFFFFFFLL;
  constexpr std::int64_t kMin = -kMax - 1;
  for (int i = 0; i < 150000; ++i) {
    std::int64_t a[3];
    std::int64_t b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = static_cast<std::int64_t>(rng.next()) >> (rng.next() % 64U);
      b[k] = static_cast<std::int64_t>(rng.next()) >> (rng.next() % 64U);
    }
    // Sums at shifts 36..62, differences at 36..63.
    const bool difference = (i & 1) != 0;
    const auto shift = static_cast<unsigned>(36U + rng.next() % (difference ? 28U : 27U));
    if (!check_dot(a, b, shift, difference)) {
      return false;
    }
    const unsigned sum_shift = shift > 62U ? 62U : shift;
    if (!check_carried_dot(a, b, sum_shift, carried_residual(rng, sum_shift))) {
      return false;
    }
    // Cancellation: the second product nearly the negative of the first (or, for a difference,
    // nearly equal to it).
    const auto negated = static_cast<std::int64_t>(0U - static_cast<std::uint64_t>(a[0]));
    const std::int64_t c[3] = {a[0], (i & 2) != 0 ? a[0] : negated, a[2]};
    const std::int64_t e[3] = {
        b[0], static_cast<std::int64_t>(static_cast<std::uint64_t>(b[0]) ^ (rng.next() & 0xFFFFU)),
        b[2] >> 40U};
    if (!check_dot(c, e, shift > 62U ? 62U : shift, (i & 2) != 0)) {
      return false;
    }
  }
  constexpr std::int64_t kEdges[] = {0,
                                     1,
                                     -1,
                                     std::int64_t{1} << 62,
                                     -(std::int64_t{1} << 62),
                                     kMax,
                                     kMin,
                                     0x100000000LL,
                                     -0x100000000LL};
  for (unsigned shift = 36U; shift <= 63U; ++shift) {
    // Differences at every shift, sums up to 62.
    for (const std::int64_t x : kEdges) {
      for (const std::int64_t y : kEdges) {
        for (const std::int64_t z : kEdges) {
          // Every combination of the edges, as sums (wrapping modulo 2^128 for three products
          // of 2^126) and as differences.
          const std::int64_t a[3] = {x, y, z};
          const std::int64_t b[3] = {y, z, x};
          const std::int64_t all_min[3] = {kMin, kMin, kMin};
          if (!check_dot(a, b, shift, true) || !check_dot(a, a, shift, true)) {
            return false;
          }
          if (shift <= 62U && (!check_dot(a, b, shift, false) || !check_dot(a, a, shift, false) ||
                               !check_dot(all_min, all_min, shift, false))) {
            return false;
          }
          if (shift <= 62U &&
              (!check_carried_dot(a, b, shift, carried_residual(rng, shift)) ||
               !check_carried_dot(all_min, all_min, shift, -(std::int64_t{1} << (shift - 1U))))) {
            return false;
          }
        }
      }
    }
    // Ties: a sum of exactly (2 m + 1) 2^(shift - 1), split over two products.
    for (int m = -3; m <= 3; ++m) {
      const std::int64_t tie = (2 * static_cast<std::int64_t>(m) + 1) << (shift - 33U);
      const std::int64_t a[3] = {tie, std::int64_t{1} << 20, 0};
      const std::int64_t b[3] = {std::int64_t{1} << 32, 0, 0};
      const std::int64_t c[3] = {tie, tie, 0};
      const std::int64_t e[3] = {std::int64_t{1} << 32, std::int64_t{1} << 31, 0};
      if ((shift <= 62U && (!check_dot(a, b, shift, false) || !check_dot(c, e, shift, false))) ||
          !check_dot(c, e, shift, true)) {
        return false;
      }
    }
  }
  return true;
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
  if (!check_dots(rng)) {
    return 1;
  }
  for (int i = 0; i < 100000; ++i) {
    const auto a = static_cast<std::int64_t>(rng.next()) >> (rng.next() % 4U);
    const auto b = static_cast<std::int64_t>(rng.next()) >> (rng.next() % 4U);
    if (!check_add(a, b)) {
      return 1;
    }
  }
  for (const std::int64_t a : kEdges) {
    for (const std::int64_t b : kEdges) {
      if (!check_add(a, b)) {
        return 1;
      }
    }
  }
  sins::golden::Line()
      .text("fixed_mul: ")
      .number(products)
      .text(" q64 products and ")
      .number(sums)
      .text(" sums and differences of products, ")
      .number(carried_sums)
      .text(" sums with a carried residual, and ")
      .number(additions)
      .text(" sums and differences equal the portable two-word arithmetic")
      .emit();
  return 0;
}
