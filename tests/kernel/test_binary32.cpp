// binary32 frame values into the presets' scalars (sins/proto/binary32.hpp).
//
// The fixed-point reference is sins::from_double<T>(double(f)): binary32 -> binary64 is exact and
// from_double rounds once to nearest even, raising the status word on NaN, infinity or overflow.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "sins/nav/preset.hpp"
#include "sins/proto/binary32.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins/scalar/traits.hpp"

namespace {

using sins::Fixed;
using sins::proto::Binary32Fault;
using sins::proto::from_binary32;
using sins::proto::from_binary32_bits;

using Q8_55 = Fixed<std::int64_t, 55>;   // PresetQ64::rate
using Q11_52 = Fixed<std::int64_t, 52>;  // PresetQ64::accel, vel
using Q3_60 = Fixed<std::int64_t, 60>;   // PresetQ64::angle, dcm
using Q15_16 = Fixed<std::int32_t, 16>;

constexpr std::uint32_t kPlusInf = 0x7F800000U;
constexpr std::uint32_t kMinusInf = 0xFF800000U;
constexpr std::uint32_t kSign = 0x80000000U;

float from_bits(std::uint32_t b) {
  return std::bit_cast<float>(b);
}
std::uint32_t bits_of(float x) {
  return std::bit_cast<std::uint32_t>(x);
}

// The binary32 pattern of (-1)^negative * 2^e for -149 <= e <= 127.
constexpr std::uint32_t pow2_bits(int e, bool negative = false) {
  const std::uint32_t sign = negative ? kSign : 0U;
  if (e < -126) {
    return sign | (1U << static_cast<unsigned>(e + 149));  // subnormal
  }
  return sign | (static_cast<std::uint32_t>(e + 127) << 23U);
}

std::string hex(std::uint32_t bits) {
  std::ostringstream s;
  s << "0x" << std::hex << bits;
  return s.str();
}

// The conversion agrees with the reference: the same value when the reference raises nothing, a
// fault with value 0 when it raises overflow or invalid; and the conversion leaves the status word
// as it found it.
template <class T>
testing::AssertionResult agrees_with_reference(std::uint32_t bits) {
  sins::clear_fixed_status();
  const auto got = from_binary32_bits<T>(bits);
  if (sins::fixed_status() != 0U) {
    return testing::AssertionFailure() << hex(bits) << ": the conversion raised the status word";
  }
  const T ref = sins::from_double<T>(static_cast<double>(from_bits(bits)));
  const bool ref_fault = sins::fixed_status() != 0U;
  sins::clear_fixed_status();
  if (ref_fault != !got.ok()) {
    return testing::AssertionFailure() << hex(bits) << ": fault " << static_cast<int>(got.fault)
                                       << ", reference fault " << ref_fault;
  }
  if (ref_fault) {
    if (got.value.raw() != 0) {
      return testing::AssertionFailure() << hex(bits) << ": fault with non-zero value";
    }
    return testing::AssertionSuccess();
  }
  if (got.value != ref) {
    return testing::AssertionFailure()
           << hex(bits) << ": raw " << got.value.raw() << ", reference raw " << ref.raw();
  }
  return testing::AssertionSuccess();
}

// Every pattern in [first, first + count) against the reference; counts the mismatches and
// reports the first few.
template <class T>
std::uint64_t mismatches_in_range(std::uint64_t first, std::uint64_t count) {
  std::uint64_t bad = 0;
  for (std::uint64_t b = first; b < first + count; ++b) {
    const auto bits = static_cast<std::uint32_t>(b);
    const auto got = from_binary32_bits<T>(bits);
    const T ref = sins::from_double<T>(static_cast<double>(from_bits(bits)));
    const bool ref_fault = sins::fixed_status() != 0U;
    if (ref_fault) {
      sins::clear_fixed_status();
    }
    const bool same =
        ref_fault ? (!got.ok() && got.value.raw() == 0) : (got.ok() && got.value == ref);
    if (!same) {
      if (bad < 5U) {
        ADD_FAILURE() << agrees_with_reference<T>(bits).message();
      }
      ++bad;
    }
  }
  return bad;
}

// --- Exhaustive: every one of the 2^32 patterns into Q15.16, in four shards of 2^30 so that
// ctest runs them in parallel.

class Binary32ExhaustiveQ15_16 : public testing::TestWithParam<std::uint32_t> {};

TEST_P(Binary32ExhaustiveQ15_16, EveryPatternMatchesTheReference) {
#if defined(SINS_SANITIZED_BUILD)
  GTEST_SKIP() << "the 2^32 sweep runs in the unsanitized test build; the per-exponent tests "
                  "below cover every format here";
#endif
  sins::clear_fixed_status();
  constexpr std::uint64_t shard = std::uint64_t{1} << 30U;
  EXPECT_EQ(mismatches_in_range<Q15_16>(shard * GetParam(), shard), 0U);
}

INSTANTIATE_TEST_SUITE_P(Shards, Binary32ExhaustiveQ15_16, testing::Values(0U, 1U, 2U, 3U));

// --- Every exponent, random fractions, for every format.

template <class T>
void check_every_exponent(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uint64_t bad = 0;
  for (std::uint32_t exponent = 0; exponent < 256U; ++exponent) {
    for (const std::uint32_t sign : {0U, kSign}) {
      const std::uint32_t base = sign | (exponent << 23U);
      // The fixed fractions: zero, the last bit, the first bit (a tie when it is the last kept
      // bit's half), all ones; then random ones.
      for (const std::uint32_t fraction :
           {0U, 1U, 2U, 3U, 0x400000U, 0x400001U, 0x3FFFFFU, 0x7FFFFEU, 0x7FFFFFU}) {
        bad += mismatches_in_range<T>(base | fraction, 1U);
      }
      for (int i = 0; i < 20000; ++i) {
        bad += mismatches_in_range<T>(base | static_cast<std::uint32_t>(rng() & 0x7FFFFFU), 1U);
      }
      // Ties at every rounding position: the fraction bits below position p are 100..0, with an
      // odd or even kept part.
      for (unsigned p = 1; p < 23U; ++p) {
        const auto high = static_cast<std::uint32_t>(rng() & 0x7FFFFFU) & ~((1U << p) - 1U);
        bad += mismatches_in_range<T>(base | high | (1U << (p - 1U)), 1U);
        bad += mismatches_in_range<T>(base | (high ^ (1U << p)) | (1U << (p - 1U)), 1U);
      }
    }
  }
  EXPECT_EQ(bad, 0U);
}

TEST(Binary32ToFixed, EveryExponentWithRandomFractionsQ8_55) {
  check_every_exponent<Q8_55>(1U);
}
TEST(Binary32ToFixed, EveryExponentWithRandomFractionsQ11_52) {
  check_every_exponent<Q11_52>(2U);
}
TEST(Binary32ToFixed, EveryExponentWithRandomFractionsQ3_60) {
  check_every_exponent<Q3_60>(3U);
}
TEST(Binary32ToFixed, EveryExponentWithRandomFractionsQ15_16) {
  check_every_exponent<Q15_16>(4U);
}

// --- Edge cases with independently written expectations.

template <class T>
void check_edge_cases() {
  using S = typename T::storage_type;
  constexpr int f = T::frac_bits;
  constexpr int integer_bits = std::numeric_limits<S>::digits - f;  // |x| < 2^integer_bits
  const auto expect_raw = [](std::uint32_t bits, S raw) {
    const auto r = from_binary32_bits<T>(bits);
    EXPECT_TRUE(r.ok()) << hex(bits);
    EXPECT_EQ(r.value.raw(), raw) << hex(bits);
    EXPECT_TRUE(agrees_with_reference<T>(bits));
  };
  const auto expect_fault = [](std::uint32_t bits, Binary32Fault fault) {
    const auto r = from_binary32_bits<T>(bits);
    EXPECT_EQ(r.fault, fault) << hex(bits);
    EXPECT_EQ(r.value.raw(), 0) << hex(bits);
    EXPECT_TRUE(agrees_with_reference<T>(bits));
  };
  const S one = S{1} << f;

  expect_raw(0x00000000U, 0);  // +0
  expect_raw(0x80000000U, 0);  // -0
  expect_raw(0x00000001U, 0);  // smallest subnormal, 2^-149
  expect_raw(0x80000001U, 0);
  expect_raw(0x007FFFFFU, 0);  // largest subnormal, just below 2^-126
  expect_raw(0x807FFFFFU, 0);
  expect_raw(0x00800000U, 0);  // smallest normal, 2^-126
  expect_raw(0x3F800000U, one);
  expect_raw(0xBF800000U, static_cast<S>(-one));

  // Every power of two: 2^e * 2^f = 2^(e + f) LSB; 2^-(f+1) is a tie between 0 and 1 and goes to 0.
  for (int e = -149; e <= 127; ++e) {
    if (e + f >= 0 && e < integer_bits) {
      expect_raw(pow2_bits(e), S{1} << (e + f));
      expect_raw(pow2_bits(e, true), static_cast<S>(-(S{1} << (e + f))));
    } else if (e + f < 0) {
      expect_raw(pow2_bits(e), 0);
      expect_raw(pow2_bits(e, true), 0);
    } else {
      expect_fault(pow2_bits(e), Binary32Fault::out_of_range);
      // -2^integer_bits is min(); anything larger in magnitude is out of range.
      if (e == integer_bits) {
        expect_raw(pow2_bits(e, true), std::numeric_limits<S>::min());
      } else {
        expect_fault(pow2_bits(e, true), Binary32Fault::out_of_range);
      }
    }
  }

  // Ties: (2j + 1) / 2 LSB rounds to the even neighbour; one binary32 step either side does not
  // tie.
  const float half_lsb = from_bits(pow2_bits(-f - 1));
  const S tie_results[] = {0, 2, 2, 4, 4, 6};
  for (int j = 0; j < 6; ++j) {
    const float tie = static_cast<float>(2 * j + 1) * half_lsb;  // exact: a small odd multiple
    expect_raw(bits_of(tie), tie_results[j]);
    expect_raw(bits_of(-tie), static_cast<S>(-tie_results[j]));
    expect_raw(bits_of(tie) + 1U, static_cast<S>(j + 1));  // just above the tie
    expect_raw(bits_of(tie) - 1U, static_cast<S>(j));      // just below it
  }

  // The end of the range: the largest binary32 below 2^integer_bits fits and is exact (its step,
  // 2^(integer_bits - 24), is a multiple of the LSB); 2^integer_bits does not fit.
  const std::uint32_t below_top = pow2_bits(integer_bits) - 1U;
  const S below_top_raw =
      static_cast<S>(std::numeric_limits<S>::max() - ((S{1} << (integer_bits - 24 + f)) - 1));
  expect_raw(below_top, below_top_raw);
  expect_raw(below_top | kSign, static_cast<S>(-below_top_raw));
  expect_fault(pow2_bits(integer_bits), Binary32Fault::out_of_range);
  expect_raw(pow2_bits(integer_bits, true), std::numeric_limits<S>::min());
  expect_fault(pow2_bits(integer_bits, true) + 1U, Binary32Fault::out_of_range);
  expect_fault(0x7F7FFFFFU, Binary32Fault::out_of_range);  // largest finite
  expect_fault(0xFF7FFFFFU, Binary32Fault::out_of_range);

  expect_fault(kPlusInf, Binary32Fault::infinite);
  expect_fault(kMinusInf, Binary32Fault::infinite);
  for (const std::uint32_t nan :
       {0x7F800001U, 0x7FBFFFFFU, 0x7FC00000U, 0x7FC12345U, 0xFFFFFFFFU, 0xFF800001U}) {
    expect_fault(nan, Binary32Fault::not_a_number);
  }
}

TEST(Binary32ToFixed, EdgeCasesQ8_55) {
  check_edge_cases<Q8_55>();
}
TEST(Binary32ToFixed, EdgeCasesQ11_52) {
  check_edge_cases<Q11_52>();
}
TEST(Binary32ToFixed, EdgeCasesQ3_60) {
  check_edge_cases<Q3_60>();
}
TEST(Binary32ToFixed, EdgeCasesQ15_16) {
  check_edge_cases<Q15_16>();
}

TEST(Binary32ToFixed, FaultsNeverTouchTheStatusWord) {
  const std::uint32_t faulty[] = {kPlusInf,    kMinusInf,    0x7FC00000U, 0x7F800001U,
                                  0x7F7FFFFFU, pow2_bits(8), 0xC3800001U};
  sins::clear_fixed_status();
  for (const std::uint32_t b : faulty) {
    EXPECT_FALSE(from_binary32_bits<Q8_55>(b).ok()) << hex(b);
    EXPECT_FALSE(from_binary32_bits<Q8_55>(b, Q8_55::from_decimal("10")).ok()) << hex(b);
    EXPECT_FALSE(from_binary32_bits<Q3_60>(b).ok()) << hex(b);
  }
  EXPECT_FALSE(from_binary32_bits<Q8_55>(0x41300000U, Q8_55::from_decimal("10")).ok());  // 11
  EXPECT_EQ(sins::fixed_status(), 0U);
  // A flag raised by earlier arithmetic stays raised: the conversion neither sets nor clears it.
  sins::detail::raise_fixed_status(sins::FixedStatus::divide_by_zero);
  EXPECT_FALSE(from_binary32_bits<Q3_60>(kPlusInf).ok());
  EXPECT_TRUE(from_binary32_bits<Q3_60>(0x3F800000U).ok());
  EXPECT_EQ(sins::fixed_status(), static_cast<std::uint32_t>(sins::FixedStatus::divide_by_zero));
  sins::clear_fixed_status();
}

TEST(Binary32ToFixed, SensorLimitIsComparedExactlyBeforeRounding) {
  // Limit 1.0 in Q15.16: 1 + 2^-23 rounds to exactly 1.0 but is above the limit.
  const Q15_16 limit = Q15_16::from_int(1);
  EXPECT_TRUE(from_binary32_bits<Q15_16>(0x3F800000U, limit).ok());
  EXPECT_TRUE(from_binary32_bits<Q15_16>(0xBF800000U, limit).ok());
  EXPECT_EQ(from_binary32_bits<Q15_16>(0x3F800001U).value, limit);  // without a limit: rounds
  EXPECT_EQ(from_binary32_bits<Q15_16>(0x3F800001U, limit).fault, Binary32Fault::above_limit);
  EXPECT_EQ(from_binary32_bits<Q15_16>(0xBF800001U, limit).fault, Binary32Fault::above_limit);
  EXPECT_EQ(from_binary32_bits<Q15_16>(0x3F800001U, limit).value.raw(), 0);
  EXPECT_TRUE(from_binary32_bits<Q15_16>(0x3F7FFFFFU, limit).ok());
  // The limit's sign does not matter: |x| > |limit|.
  EXPECT_TRUE(from_binary32_bits<Q15_16>(0x3F800000U, -limit).ok());
  EXPECT_EQ(from_binary32_bits<Q15_16>(0x3F800001U, -limit).fault, Binary32Fault::above_limit);

  // A gyro range of 10 rad/s in the q64 rate format.
  using Rate = sins::nav::PresetQ64::rate;
  const Rate range = Rate::from_decimal("10");
  const float ten = 10.0F;
  EXPECT_TRUE(from_binary32<Rate>(ten, range).ok());
  EXPECT_EQ(from_binary32<Rate>(ten, range).value, range);
  EXPECT_TRUE(from_binary32<Rate>(-ten, range).ok());
  EXPECT_EQ(from_binary32_bits<Rate>(bits_of(ten) + 1U, range).fault, Binary32Fault::above_limit);
  EXPECT_EQ(from_binary32_bits<Rate>(bits_of(-ten) + 1U, range).fault, Binary32Fault::above_limit);
  // A limit that is not a binary32 value: the exact comparison on the raw LSBs.
  const Rate odd_limit = Rate::from_raw((std::int64_t{1} << 55) + 1);  // 1 + 2^-55
  EXPECT_TRUE(from_binary32_bits<Rate>(0x3F800000U, odd_limit).ok());
  EXPECT_EQ(from_binary32_bits<Rate>(0x3F800001U, odd_limit).fault, Binary32Fault::above_limit);
  // Format faults win over the limit; NaN and infinity are classified as such.
  EXPECT_EQ(from_binary32_bits<Rate>(pow2_bits(9), range).fault, Binary32Fault::out_of_range);
  EXPECT_EQ(from_binary32_bits<Rate>(0x7FC00000U, range).fault, Binary32Fault::not_a_number);
  EXPECT_EQ(from_binary32_bits<Rate>(kMinusInf, range).fault, Binary32Fault::infinite);
  // Random limits (log-uniform) and values at and near them, against the exact rule
  // |x| * 2^55 > limit raw.
  std::mt19937_64 rng(99U);
  int compared = 0;
  int above_seen = 0;
  for (int i = 0; i < 200000; ++i) {
    const Rate limit_i = Rate::from_raw(static_cast<std::int64_t>(rng() >> (2U + rng() % 62U)));
    std::uint32_t bits = static_cast<std::uint32_t>(rng());
    if ((i & 1) != 0) {
      // The binary32 nearest the limit, a few steps either side, either sign.
      const float nearest = static_cast<float>(sins::to_double(limit_i));
      const auto step = static_cast<std::uint32_t>(rng() % 5U);
      bits = (rng() & 1U) != 0U ? bits_of(nearest) + step : bits_of(nearest) - step;
      bits |= static_cast<std::uint32_t>(rng() & kSign);
    }
    const auto got = from_binary32_bits<Rate>(bits, limit_i);
    const auto unlimited = from_binary32_bits<Rate>(bits);
    const double x = static_cast<double>(from_bits(bits));
    if (!unlimited.ok()) {
      ASSERT_EQ(got.fault, unlimited.fault) << hex(bits);
      continue;
    }
    // |x| * 2^55 and the limit as exact values: compare in double only when exact. A binary32
    // times 2^55 is exact in double; the limit raw below 2^53 is exact too.
    if (limit_i.raw() < (std::int64_t{1} << 53)) {
      const double scaled = (x < 0.0 ? -x : x) * 36028797018963968.0;  // 2^55
      const bool above = scaled > static_cast<double>(limit_i.raw());
      ASSERT_EQ(got.fault, above ? Binary32Fault::above_limit : Binary32Fault::none) << hex(bits);
      ++compared;
      above_seen += above ? 1 : 0;
    }
    if (got.ok()) {
      ASSERT_EQ(got.value, unlimited.value);
    }
  }
  // Both outcomes occurred often.
  EXPECT_GT(compared, 100000);
  EXPECT_GT(above_seen, 20000);
  EXPECT_LT(above_seen, compared - 20000);
}

// --- float and double.

TEST(Binary32ToFloat, EveryPatternIsTheIdentityOrAFault) {
  std::uint64_t bad = 0;
#if defined(SINS_SANITIZED_BUILD)
  // Every 61st pattern (a prime stride: every exponent, both signs, spread mantissas); the plain
  // build checks all 2^32.
  constexpr std::uint64_t stride = 61U;
#else
  constexpr std::uint64_t stride = 1U;
#endif
  for (std::uint64_t b = 0; b <= 0xFFFFFFFFU; b += stride) {
    const auto bits = static_cast<std::uint32_t>(b);
    const bool special = (bits & kPlusInf) == kPlusInf;
    const auto f = from_binary32_bits<float>(bits);
    const auto d = from_binary32_bits<double>(bits);
    if (special) {
      const Binary32Fault fault =
          (bits & 0x007FFFFFU) != 0U ? Binary32Fault::not_a_number : Binary32Fault::infinite;
      bad += (f.fault != fault || bits_of(f.value) != 0U) ? 1U : 0U;
      bad += (d.fault != fault || std::bit_cast<std::uint64_t>(d.value) != 0U) ? 1U : 0U;
    } else {
      bad += (!f.ok() || bits_of(f.value) != bits) ? 1U : 0U;
      // The widening keeps the sign (including -0), so compare bit patterns.
      const double exact = static_cast<double>(from_bits(bits));
      bad +=
          (!d.ok() || std::bit_cast<std::uint64_t>(d.value) != std::bit_cast<std::uint64_t>(exact))
              ? 1U
              : 0U;
    }
  }
  EXPECT_EQ(bad, 0U);
}

TEST(Binary32ToFloat, SensorLimit) {
  EXPECT_TRUE(from_binary32<float>(10.0F, 10.0F).ok());
  EXPECT_TRUE(from_binary32<float>(-10.0F, 10.0F).ok());
  EXPECT_EQ(from_binary32_bits<float>(bits_of(10.0F) + 1U, 10.0F).fault,
            Binary32Fault::above_limit);
  EXPECT_EQ(from_binary32_bits<float>(bits_of(-10.0F) + 1U, -10.0F).fault,
            Binary32Fault::above_limit);
  EXPECT_EQ(from_binary32_bits<float>(bits_of(10.0F) + 1U, 10.0F).value, 0.0F);
  // A double limit between two binary32 values.
  const double limit = 10.0 + 1e-9;
  EXPECT_TRUE(from_binary32<double>(10.0F, limit).ok());
  EXPECT_EQ(from_binary32_bits<double>(bits_of(10.0F) + 1U, limit).fault,
            Binary32Fault::above_limit);
  EXPECT_EQ(from_binary32<double>(std::numeric_limits<float>::infinity(), limit).fault,
            Binary32Fault::infinite);
  EXPECT_EQ(from_binary32_bits<float>(0x7FC00000U, 1.0F).fault, Binary32Fault::not_a_number);
  // Subnormals and -0 pass unchanged.
  EXPECT_EQ(bits_of(from_binary32_bits<float>(0x80000001U, 1.0F).value), 0x80000001U);
  EXPECT_EQ(bits_of(from_binary32_bits<float>(0x80000000U).value), 0x80000000U);
}

// --- Every preset family, and constant evaluation.

template <class P>
void check_preset() {
  const float rate = 0.25F;     // rad/s
  const float accel = 9.8125F;  // m/s^2, exact in binary32 and in every format
  const auto r = from_binary32<typename P::rate>(rate);
  const auto a = from_binary32<typename P::accel>(accel);
  const auto v = from_binary32<typename P::vel>(accel);
  const auto g = from_binary32<typename P::angle>(-rate);
  ASSERT_TRUE(r.ok() && a.ok() && v.ok() && g.ok()) << P::name;
  EXPECT_EQ(r.value, sins::lit<typename P::rate>("0.25")) << P::name;
  EXPECT_EQ(a.value, sins::lit<typename P::accel>("9.8125")) << P::name;
  EXPECT_EQ(v.value, sins::lit<typename P::vel>("9.8125")) << P::name;
  EXPECT_EQ(g.value, sins::lit<typename P::angle>("-0.25")) << P::name;
  EXPECT_FALSE(from_binary32<typename P::rate>(std::numeric_limits<float>::quiet_NaN()).ok());
}

TEST(Binary32ToPresets, EveryFamilyOfEveryPreset) {
  check_preset<sins::nav::PresetF32>();
  check_preset<sins::nav::PresetF64>();
  check_preset<sins::nav::PresetQ64>();
  // The q64 angle format ends at 8 rad: a 10 rad increment is out of its range.
  EXPECT_EQ(from_binary32<sins::nav::PresetQ64::angle>(10.0F).fault, Binary32Fault::out_of_range);
}

static_assert(from_binary32_bits<Q8_55>(0x3F800000U).value.raw() == std::int64_t{1} << 55);
static_assert(from_binary32_bits<Q15_16>(0xC0490FDBU).value.raw() == -205887);  // -pi: 205887.4
static_assert(from_binary32_bits<Q15_16>(0x37000000U).value.raw() == 0);        // 2^-17: a tie
static_assert(from_binary32_bits<Q3_60>(0x41000000U).fault == Binary32Fault::out_of_range);
static_assert(from_binary32_bits<float>(0x7F800000U).fault == Binary32Fault::infinite);
static_assert(from_binary32_bits<double>(0x3F800000U).value == 1.0);

}  // namespace
