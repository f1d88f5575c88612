// The integer binary64 addition and conversions that replace the Cortex-M run-time library's
// (sins/platform/soft_binary64.hpp), against the host's IEEE-754 hardware: the same bits for every
// operand class and every exponent difference, the case that library gets wrong included.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "sins/platform/soft_binary64.hpp"

namespace {

namespace sb = sins::platform::soft_binary64;

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

// The hardware's sum; NaN results compared as "some NaN" (payload rules differ between FPUs).
void expect_sum_matches(std::uint64_t a, std::uint64_t b) {
  const double hw = std::bit_cast<double>(a) + std::bit_cast<double>(b);
  const std::uint64_t soft = sb::add(a, b);
  if (hw != hw) {
    const double s = std::bit_cast<double>(soft);
    ASSERT_TRUE(s != s) << std::hex << a << " + " << b;
    return;
  }
  ASSERT_EQ(soft, bits(hw)) << std::hex << a << " + " << b;
  ASSERT_EQ(sb::subtract(a, b ^ sb::kSignBit), bits(hw)) << std::hex << a << " - " << b;
}

// A random binary64 with the given biased exponent field and a random sign and fraction.
std::uint64_t with_exponent(std::mt19937_64& rng, std::uint64_t e) {
  return (rng() & sb::kSignBit) | (e << 52U) | (rng() & sb::kFractionMask);
}

TEST(SoftBinary64, SumsMatchTheHardwareForEveryExponentDifference) {
  std::mt19937_64 rng(0x5eed0b64U);
  for (int i = 0; i < 4'000'000; ++i) {
    const std::uint64_t ea = 1U + rng() % 2046U;
    const std::uint64_t d = rng() % 70U;  // 0 .. 69: beyond 57 only the sticky bit is left
    const std::uint64_t eb = ea > d ? ea - d : 0U;
    expect_sum_matches(with_exponent(rng, ea), with_exponent(rng, eb));
  }
}

// Exponent difference 33 with a one-binade loss: 1 - y for y just above 2^-33, where the Cortex-M
// run-time library drops the round bit.
TEST(SoftBinary64, TheCaseTheRunTimeLibraryRoundsWronglyIsCorrectlyRounded) {
  EXPECT_EQ(sb::add(bits(1.0), 0xbdef0d650f4508dbULL), 0x3fefffffffe0f29bULL);
  EXPECT_EQ(sb::add(bits(1.0), 0xbdef0d650f4508dbULL), bits(1.0 + -0x1.f0d650f4508dbp-33));
  std::mt19937_64 rng(0x5eed0b65U);
  for (int i = 0; i < 1'000'000; ++i) {
    const std::uint64_t ea = 2U + rng() % 2000U;
    const std::uint64_t a = with_exponent(rng, ea + 33U) & ~sb::kSignBit;
    const std::uint64_t b = with_exponent(rng, ea) | sb::kSignBit;
    expect_sum_matches(a, b);
  }
}

// Sums that land exactly on, or one unit beside, a rounding boundary of the result: b is a small
// multiple of a quarter of a's ulp (ties, carries into the next binade, borrows out of a binade),
// including the largest finite values, whose carry overflows.
TEST(SoftBinary64, TiesAndRoundingCarriesMatchTheHardware) {
  std::mt19937_64 rng(0x5eed0b68U);
  for (int i = 0; i < 1'000'000; ++i) {
    const std::uint64_t ea = 60U + rng() % 1987U;
    // a near the ends of its binade half of the time, where carries and borrows happen.
    std::uint64_t a = with_exponent(rng, ea);
    if ((i & 1) != 0) {
      a = (a & ~sb::kFractionMask) | ((i & 2) != 0 ? sb::kFractionMask - rng() % 4U : rng() % 4U);
    }
    const std::uint64_t k = 1U + rng() % 15U;  // b = k * ulp(a) / 4, exact in binary64
    const int lead = 63 - std::countl_zero(k);
    const std::uint64_t eb = ea - 54U + static_cast<std::uint64_t>(lead);
    const std::uint64_t fraction = (k << (52 - lead)) & sb::kFractionMask;
    const std::uint64_t b = (rng() & sb::kSignBit) | (eb << 52U) | fraction;
    expect_sum_matches(a, b);
  }
  for (const std::uint64_t a :
       {0x7FEFFFFFFFFFFFFFULL, 0xFFEFFFFFFFFFFFFFULL, 0x7FE0000000000000ULL}) {
    for (std::uint64_t k = 1; k < 16U; ++k) {
      const int lead = 63 - std::countl_zero(k);
      const std::uint64_t eb = 0x7FEU - 54U + static_cast<std::uint64_t>(lead);
      const std::uint64_t b = (eb << 52U) | ((k << (52 - lead)) & sb::kFractionMask);
      expect_sum_matches(a, b);
      expect_sum_matches(a, b ^ sb::kSignBit);
    }
  }
}

TEST(SoftBinary64, SpecialOperandsCancellationAndTheSubnormalRange) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double min_normal = std::numeric_limits<double>::min();
  const double max = std::numeric_limits<double>::max();
  const std::vector<double> special = {0.0,
                                       -0.0,
                                       1.0,
                                       -1.0,
                                       inf,
                                       -inf,
                                       nan,
                                       tiny,
                                       -tiny,
                                       min_normal,
                                       -min_normal,
                                       max,
                                       -max,
                                       0.5,
                                       3.0 * tiny,
                                       min_normal - tiny,
                                       1e308,
                                       -1e-308,
                                       0x1p-1022 + 0x1p-1074};
  for (const double a : special) {
    for (const double b : special) {
      expect_sum_matches(bits(a), bits(b));
    }
  }
  // Exact cancellation is +0; x + -x for random x.
  std::mt19937_64 rng(0x5eed0b66U);
  for (int i = 0; i < 100'000; ++i) {
    const std::uint64_t x = with_exponent(rng, rng() % 2047U);
    expect_sum_matches(x, x ^ sb::kSignBit);
    // Near-cancellation: x and -x one ulp apart, and values around the subnormal boundary.
    expect_sum_matches(x, (x + 1U) ^ sb::kSignBit);
    expect_sum_matches(with_exponent(rng, rng() % 3U), with_exponent(rng, rng() % 3U));
  }
  // Overflow to infinity and NaN operands keep their payload, quieted.
  EXPECT_EQ(sb::add(bits(max), bits(max)), bits(inf));
  EXPECT_EQ(sb::add(0x7FF0000000000001ULL, bits(1.0)), 0x7FF8000000000001ULL);
  EXPECT_EQ(sb::add(bits(inf), bits(-inf)), sb::kDefaultNan);
}

// The division path for normal operands against the hardware's quotient: where it answers, the
// same bits; where it declines, the quotient is not normal (or an operand is not).
void expect_quotient_matches(std::uint64_t a, std::uint64_t b, std::size_t& answered) {
  std::uint64_t q = 0;
  const double hw = std::bit_cast<double>(a) / std::bit_cast<double>(b);
  if (sb::divide_normal(a, b, q)) {
    ++answered;
    ASSERT_EQ(q, bits(hw)) << std::hex << a << " / " << b;
  } else {
    const auto e = (bits(hw) >> 52U) & sb::kExponentMax;
    const auto ea = (a >> 52U) & sb::kExponentMax;
    const auto eb = (b >> 52U) & sb::kExponentMax;
    const bool normal_operands =
        ea != 0U && ea != sb::kExponentMax && eb != 0U && eb != sb::kExponentMax;
    // Declined although both are normal: the exact quotient lies below the normal range (the
    // rounded one is then subnormal, or the smallest normal number), or the rounded one is in the
    // top binade or infinite (the path leaves biased exponent 2046 to the general routine).
    ASSERT_TRUE(!normal_operands || e <= 1U || e >= 2046U) << std::hex << a << " / " << b;
  }
}

TEST(SoftBinary64, QuotientsOfNormalOperandsMatchTheHardware) {
  std::mt19937_64 rng(0x5eed0b69U);
  std::size_t answered = 0;
  // Random operands at every exponent field, across the limits of a normal quotient.
  for (int i = 0; i < 4'000'000; ++i) {
    expect_quotient_matches(with_exponent(rng, 1U + rng() % 2046U),
                            with_exponent(rng, 1U + rng() % 2046U), answered);
  }
  // Quotients near 1 (significands equal or one apart, either side), exact quotients (a = b q for
  // short q), and quotients on and beside rounding ties (a = b q rounded, q random).
  for (int i = 0; i < 1'000'000; ++i) {
    const std::uint64_t ea = 200U + rng() % 1600U;
    const std::uint64_t b = with_exponent(rng, ea);
    const auto step = static_cast<std::uint64_t>(static_cast<std::int64_t>(rng() % 5U) - 2);
    expect_quotient_matches((b & ~(sb::kExponentMax << 52U)) | ((ea + rng() % 3U - 1U) << 52U), b,
                            answered);
    expect_quotient_matches(b + step, b, answered);
    const double q_short = static_cast<double>(rng() % 4096U + 1U) / 64.0;
    expect_quotient_matches(bits(std::bit_cast<double>(b) * q_short), b, answered);
    const double q = std::bit_cast<double>(with_exponent(rng, 1023U));
    const std::uint64_t product = bits(std::bit_cast<double>(b) * q);
    expect_quotient_matches(product, b, answered);
    expect_quotient_matches(product + 1U, b, answered);
    expect_quotient_matches(product - 1U, b, answered);
  }
  // Significands at the ends of their binades.
  const std::uint64_t fractions[] = {0U, 1U, 2U, sb::kFractionMask - 1U, sb::kFractionMask};
  const std::uint64_t dividend_exponents[] = {1U, 2U, 1023U, 2045U, 2046U};
  const std::uint64_t divisor_exponents[] = {1U, 2U, 1022U, 1023U, 1024U, 2046U};
  for (const std::uint64_t fa : fractions) {
    for (const std::uint64_t fb : fractions) {
      for (const std::uint64_t ea : dividend_exponents) {
        for (const std::uint64_t eb : divisor_exponents) {
          expect_quotient_matches((ea << 52U) | fa, (eb << 52U) | fb, answered);
          expect_quotient_matches((ea << 52U) | fa | sb::kSignBit, (eb << 52U) | fb, answered);
        }
      }
    }
  }
  // The path takes nearly every pair of the loops above (all but those with a quotient outside
  // the normal range).
  EXPECT_GT(answered, std::size_t{7'500'000});
  // Zeros, subnormals, infinities and NaN are declined.
  std::uint64_t q = 0;
  for (const double x :
       {0.0, -0.0, std::numeric_limits<double>::denorm_min(),
        std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_FALSE(sb::divide_normal(bits(x), bits(1.0), q));
    EXPECT_FALSE(sb::divide_normal(bits(1.0), bits(x), q));
  }
}

TEST(SoftBinary64, ConversionsMatchTheHardware) {
  std::mt19937_64 rng(0x5eed0b67U);
  for (int i = 0; i < 2'000'000; ++i) {
    const auto f = static_cast<std::uint32_t>(rng());
    const float x = std::bit_cast<float>(f);
    if (x == x) {
      ASSERT_EQ(sb::from_binary32(f), bits(static_cast<double>(x))) << std::hex << f;
    } else {
      // NaN: quieted, payload kept in the top fraction bits.
      ASSERT_EQ(sb::from_binary32(f), (static_cast<std::uint64_t>(f >> 31U) << 63U) |
                                          0x7FF8000000000000ULL |
                                          (static_cast<std::uint64_t>(f & 0x7FFFFFU) << 29U));
    }
    const std::uint64_t u = rng() >> (rng() % 64U);
    ASSERT_EQ(sb::from_uint64(u), bits(static_cast<double>(u))) << u;
    const auto s = static_cast<std::int64_t>(rng()) >> (rng() % 64U);
    ASSERT_EQ(sb::from_int64(s), bits(static_cast<double>(s))) << s;
  }
  for (const std::int64_t s : {std::numeric_limits<std::int64_t>::min(), std::int64_t{-1},
                               std::int64_t{0}, std::numeric_limits<std::int64_t>::max()}) {
    EXPECT_EQ(sb::from_int64(s), bits(static_cast<double>(s))) << s;
  }
  EXPECT_EQ(sb::from_uint64(~std::uint64_t{0}), bits(18446744073709551615.0));
  // Every binary32 subnormal boundary.
  for (std::uint32_t f : {0x00000001U, 0x007FFFFFU, 0x00800000U, 0x80000001U, 0x807FFFFFU}) {
    EXPECT_EQ(sb::from_binary32(f), bits(static_cast<double>(std::bit_cast<float>(f)))) << f;
  }
}

}  // namespace
