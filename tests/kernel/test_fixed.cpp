// Fixed-point arithmetic: rounding, overflow policies, the two 128-bit paths, casts and constants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "sins/scalar/fixed.hpp"
#include "sins/scalar/traits.hpp"

namespace {

using sins::Fixed;
using sins::FixedStatus;
using sins::detail::U128;

#if SINS_HAVE_NATIVE_INT128
__extension__ using I128 = __int128;
using sins::detail::NativeU128;

// Independent reference for round(a * b / 2^shift) to nearest, ties to even, on signed 128-bit
// values with floor division (a different derivation from the kernel's magnitude rounding).
I128 reference_mul_round(std::int64_t a, std::int64_t b, int shift) {
  const I128 product = static_cast<I128>(a) * static_cast<I128>(b);
  if (shift == 0) {
    return product;
  }
  const I128 unit = static_cast<I128>(1) << shift;
  I128 floor_q = product / unit;
  I128 rem = product % unit;
  if (rem < 0) {  // make it a floor division
    rem += unit;
    floor_q -= 1;
  }
  const I128 twice = rem * 2;
  if (twice > unit || (twice == unit && (floor_q % 2 != 0))) {
    floor_q += 1;
  }
  return floor_q;
}

// Independent reference for round(a * 2^shift / b) to nearest, ties to even.
I128 reference_div_round(std::int64_t a, std::int64_t b, int shift) {
  const I128 num = static_cast<I128>(a) * (static_cast<I128>(1) << shift);
  I128 den = b;
  I128 n = num;
  if (den < 0) {
    den = -den;
    n = -n;
  }
  I128 floor_q = n / den;
  I128 rem = n % den;
  if (rem < 0) {
    rem += den;
    floor_q -= 1;
  }
  const I128 twice = rem * 2;
  if (twice > den || (twice == den && (floor_q % 2 != 0))) {
    floor_q += 1;
  }
  return floor_q;
}

// The expected saturated storage value for an exact integer result.
std::int64_t saturate64(I128 v, bool* overflow) {
  constexpr auto kMax = static_cast<I128>(std::numeric_limits<std::int64_t>::max());
  constexpr auto kMin = static_cast<I128>(std::numeric_limits<std::int64_t>::min());
  *overflow = v > kMax || v < kMin;
  if (v > kMax) {
    return std::numeric_limits<std::int64_t>::max();
  }
  if (v < kMin) {
    return std::numeric_limits<std::int64_t>::min();
  }
  return static_cast<std::int64_t>(v);
}
#endif

// Random 64-bit operands biased towards the interesting places: full range, small magnitudes,
// values near the limits, and exact ties.
class OperandSource {
 public:
  explicit OperandSource(std::uint64_t seed) : rng_(seed) {}

  std::int64_t next64() {
    const std::uint64_t kind = rng_() % 8U;
    const std::uint64_t bits = rng_();
    switch (kind) {
      case 0:
        return static_cast<std::int64_t>(bits);
      case 1:  // magnitude of random bit length
        return static_cast<std::int64_t>(bits >> (rng_() % 64U)) * ((rng_() & 1U) != 0U ? -1 : 1);
      case 2:  // near +max / min
        return (rng_() & 1U) != 0U
                   ? std::numeric_limits<std::int64_t>::max() - static_cast<std::int64_t>(bits % 4U)
                   : std::numeric_limits<std::int64_t>::min() +
                         static_cast<std::int64_t>(bits % 4U);
      case 3:  // small integers
        return static_cast<std::int64_t>(bits % 9U) - 4;
      case 4:  // powers of two (products become exact ties after the shift)
        return (std::int64_t{1} << (bits % 62U)) * ((rng_() & 1U) != 0U ? -1 : 1);
      case 5:  // odd multiples of a power of two
        return static_cast<std::int64_t>(((bits >> 40U) | 1U) << (rng_() % 30U)) *
               ((rng_() & 1U) != 0U ? -1 : 1);
      default:  // around one in common formats
        return static_cast<std::int64_t>(bits >> (rng_() % 40U + 20U)) *
               ((rng_() & 1U) != 0U ? -1 : 1);
    }
  }

  int shift(int max_shift) {
    return static_cast<int>(rng_() % static_cast<std::uint64_t>(max_shift + 1));
  }

 private:
  std::mt19937_64 rng_;
};

class FixedTest : public ::testing::Test {
 protected:
  void SetUp() override { sins::clear_fixed_status(); }
  void TearDown() override { sins::clear_fixed_status(); }
};

// --- the two 128-bit paths ----------------------------------------------------------------------

#if SINS_HAVE_NATIVE_INT128
TEST_F(FixedTest, PortableAndNativeProductsAgreeOnTenMillionOperands) {
  OperandSource source(0x5eed0001U);
  constexpr int kOperands = 10'000'000;
  int mismatches = 0;
  for (int i = 0; i < kOperands; ++i) {
    const std::int64_t a = source.next64();
    const std::int64_t b = source.next64();
    const int shift = source.shift(126);
    sins::clear_fixed_status();
    const auto portable =
        sins::detail::mul_raw<U128, std::int64_t, sins::saturate>(a, b, shift, 0, 0);
    const bool portable_flag = sins::fixed_status_raised(FixedStatus::overflow);
    sins::clear_fixed_status();
    const auto native =
        sins::detail::mul_raw<NativeU128, std::int64_t, sins::saturate>(a, b, shift, 0, 0);
    const bool native_flag = sins::fixed_status_raised(FixedStatus::overflow);
    if (portable != native || portable_flag != native_flag) {
      if (++mismatches < 5) {
        ADD_FAILURE() << "mul a=" << a << " b=" << b << " shift=" << shift
                      << " portable=" << portable << " native=" << native;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST_F(FixedTest, PortableAndNativeQuotientsAgreeOnTenMillionOperands) {
  OperandSource source(0x5eed0002U);
  constexpr int kOperands = 10'000'000;
  int mismatches = 0;
  for (int i = 0; i < kOperands; ++i) {
    const std::int64_t a = source.next64();
    std::int64_t b = source.next64();
    if (b == 0) {
      b = 1;
    }
    const int shift = source.shift(62);
    const auto portable =
        sins::detail::div_raw<U128, std::int64_t, sins::saturate>(a, b, 0, 0, shift);
    const auto native =
        sins::detail::div_raw<NativeU128, std::int64_t, sins::saturate>(a, b, 0, 0, shift);
    if (portable != native) {
      if (++mismatches < 5) {
        ADD_FAILURE() << "div a=" << a << " b=" << b << " shift=" << shift
                      << " portable=" << portable << " native=" << native;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST_F(FixedTest, ProductsMatchAnIndependentSignedReference) {
  OperandSource source(0x5eed0003U);
  for (int i = 0; i < 2'000'000; ++i) {
    const std::int64_t a = source.next64();
    const std::int64_t b = source.next64();
    const int shift = source.shift(126);
    bool expect_overflow = false;
    const std::int64_t expected = saturate64(reference_mul_round(a, b, shift), &expect_overflow);
    sins::clear_fixed_status();
    const auto got = sins::detail::mul_raw<U128, std::int64_t, sins::saturate>(a, b, shift, 0, 0);
    ASSERT_EQ(got, expected) << "a=" << a << " b=" << b << " shift=" << shift;
    ASSERT_EQ(sins::fixed_status_raised(FixedStatus::overflow), expect_overflow);
  }
}

// Sums, differences and negations of 64-bit storage against the exact value clamped, with the
// overflow flag, under both policies (wrap keeps the low 64 bits and still raises the flag).
TEST_F(FixedTest, SumsAndDifferencesMatchAClampedWideReference) {
  using Q = Fixed<std::int64_t, 60>;
  using QWrap = Fixed<std::int64_t, 60, sins::wrap>;
  OperandSource source(0x5eed0007U);
  for (int i = 0; i < 2'000'000; ++i) {
    const std::int64_t a = source.next64();
    const std::int64_t b = source.next64();
    const I128 exact[3] = {static_cast<I128>(a) + b, static_cast<I128>(a) - b,
                           -static_cast<I128>(a)};
    for (int op = 0; op < 3; ++op) {
      bool expect_overflow = false;
      const std::int64_t expected = saturate64(exact[op], &expect_overflow);
      sins::clear_fixed_status();
      const Q got = op == 0   ? Q::from_raw(a) + Q::from_raw(b)
                    : op == 1 ? Q::from_raw(a) - Q::from_raw(b)
                              : -Q::from_raw(a);
      ASSERT_EQ(got.raw(), expected) << "op " << op << " a=" << a << " b=" << b;
      ASSERT_EQ(sins::fixed_status_raised(FixedStatus::overflow), expect_overflow)
          << "op " << op << " a=" << a << " b=" << b;
      sins::clear_fixed_status();
      const QWrap wrapped = op == 0   ? QWrap::from_raw(a) + QWrap::from_raw(b)
                            : op == 1 ? QWrap::from_raw(a) - QWrap::from_raw(b)
                                      : -QWrap::from_raw(a);
      ASSERT_EQ(wrapped.raw(), static_cast<std::int64_t>(
                                   static_cast<std::uint64_t>(static_cast<NativeU128>(exact[op]))))
          << "op " << op << " a=" << a << " b=" << b;
      ASSERT_EQ(sins::fixed_status_raised(FixedStatus::overflow), expect_overflow);
    }
  }
}

// The same for 32-bit storage, against the exact value in 64 bits.
TEST_F(FixedTest, Int32SumsAndDifferencesMatchAClampedWideReference) {
  using Q = Fixed<std::int32_t, 16>;
  OperandSource source(0x5eed0008U);
  constexpr std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
  constexpr std::int64_t kMin = std::numeric_limits<std::int32_t>::min();
  for (int i = 0; i < 2'000'000; ++i) {
    // The high halves of the 64-bit operands: their near-limit cases stay near the 32-bit limits.
    const auto a = static_cast<std::int32_t>(source.next64() >> 32);
    const auto b = static_cast<std::int32_t>(source.next64() >> 32);
    const std::int64_t exact[3] = {std::int64_t{a} + b, std::int64_t{a} - b, -std::int64_t{a}};
    for (int op = 0; op < 3; ++op) {
      sins::clear_fixed_status();
      const Q got = op == 0   ? Q::from_raw(a) + Q::from_raw(b)
                    : op == 1 ? Q::from_raw(a) - Q::from_raw(b)
                              : -Q::from_raw(a);
      const std::int64_t expected = std::clamp(exact[op], kMin, kMax);
      ASSERT_EQ(got.raw(), expected) << "op " << op << " a=" << a << " b=" << b;
      ASSERT_EQ(sins::fixed_status_raised(FixedStatus::overflow), expected != exact[op])
          << "op " << op << " a=" << a << " b=" << b;
    }
  }
}

TEST_F(FixedTest, QuotientsMatchAnIndependentSignedReference) {
  OperandSource source(0x5eed0004U);
  for (int i = 0; i < 2'000'000; ++i) {
    const std::int64_t a = source.next64();
    std::int64_t b = source.next64();
    if (b == 0) {
      b = -1;
    }
    const int shift = source.shift(62);
    bool expect_overflow = false;
    const std::int64_t expected = saturate64(reference_div_round(a, b, shift), &expect_overflow);
    sins::clear_fixed_status();
    const auto got = sins::detail::div_raw<U128, std::int64_t, sins::saturate>(a, b, 0, 0, shift);
    ASSERT_EQ(got, expected) << "a=" << a << " b=" << b << " shift=" << shift;
    ASSERT_EQ(sins::fixed_status_raised(FixedStatus::overflow), expect_overflow);
  }
}

TEST_F(FixedTest, EdgeOperandsAgreeOnBothPathsAndWithTheReference) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
  const std::int64_t edges[] = {0,
                                1,
                                -1,
                                2,
                                -2,
                                3,
                                kMax,
                                kMin,
                                kMax - 1,
                                kMin + 1,
                                kMax / 2,
                                kMin / 2,
                                1LL << 31,
                                -(1LL << 31),
                                1LL << 32,
                                (1LL << 32) + 1,
                                1LL << 62,
                                -(1LL << 62),
                                0x5555555555555555LL,
                                -0x5555555555555555LL};
  for (const std::int64_t a : edges) {
    for (const std::int64_t b : edges) {
      // Products shift by up to 126 bits (fa + fb - fr for 63 fraction bits each), quotients by
      // up to 62.
      for (int shift = 0; shift <= 126; ++shift) {
        bool expect_overflow = false;
        const std::int64_t expected =
            saturate64(reference_mul_round(a, b, shift), &expect_overflow);
        EXPECT_EQ((sins::detail::mul_raw<U128, std::int64_t, sins::saturate>(a, b, shift, 0, 0)),
                  expected);
        EXPECT_EQ(
            (sins::detail::mul_raw<NativeU128, std::int64_t, sins::saturate>(a, b, shift, 0, 0)),
            expected);
        if (b != 0 && shift <= 62) {
          const std::int64_t q = saturate64(reference_div_round(a, b, shift), &expect_overflow);
          EXPECT_EQ((sins::detail::div_raw<U128, std::int64_t, sins::saturate>(a, b, 0, 0, shift)),
                    q);
          EXPECT_EQ(
              (sins::detail::div_raw<NativeU128, std::int64_t, sins::saturate>(a, b, 0, 0, shift)),
              q);
        }
      }
    }
  }
}
#endif

#if SINS_HAVE_NATIVE_INT128
// Three pairs of operands of one random magnitude (1 to 63 bits) and random signs; the bits.
int random_dot_operands(std::mt19937_64& rng, std::int64_t (&a)[3], std::int64_t (&b)[3]) {
  const int bits = 1 + static_cast<int>(rng() % 63U);
  for (int k = 0; k < 3; ++k) {
    a[k] = static_cast<std::int64_t>(rng() >> (64 - bits)) * ((rng() & 1U) != 0U ? -1 : 1);
    b[k] = static_cast<std::int64_t>(rng() >> (64 - bits)) * ((rng() & 1U) != 0U ? -1 : 1);
  }
  return bits;
}

// Sums of three products rounded once (fixed_dot3): the native path, the portable path and an
// exact signed reference agree, including operands at the limits where the exact sum needs 129
// bits.
TEST_F(FixedTest, DotProductsRoundTheExactSumOnceOnBothPaths) {
  using Q = Fixed<std::int64_t, 60>;
  std::mt19937_64 rng(0x5eed0008U);
  int compared_with_reference = 0;
  for (int i = 0; i < 2'000'000; ++i) {
    std::int64_t a[3];
    std::int64_t b[3];
    const int bits = random_dot_operands(rng, a, b);
    const bool extreme = rng() % 50U == 0U;
    if (extreme) {
      a[0] = b[0] = std::numeric_limits<std::int64_t>::min();
      a[1] = b[1] = std::numeric_limits<std::int64_t>::max();
    }
    const bool subtract[3] = {false, (rng() & 1U) != 0U, false};
    sins::clear_fixed_status();
    const Q native = sins::detail::signed_dot3<Q>(Q::from_raw(a[0]), Q::from_raw(b[0]),
                                                  Q::from_raw(a[1]), Q::from_raw(b[1]),
                                                  Q::from_raw(a[2]), Q::from_raw(b[2]), subtract);
    const std::uint32_t native_flags = sins::fixed_status();
    sins::clear_fixed_status();
    const std::int64_t portable =
        sins::detail::round_sum_of_products_portable<std::int64_t, sins::saturate>(a, b, 60,
                                                                                   subtract);
    ASSERT_EQ(native.raw(), portable) << i;
    ASSERT_EQ(native_flags, sins::fixed_status()) << i;
    if (bits <= 62 && !extreme) {  // the exact sum then fits a signed 128-bit integer
      I128 sum = 0;
      for (int k = 0; k < 3; ++k) {
        const I128 p = static_cast<I128>(a[k]) * static_cast<I128>(b[k]);
        sum += subtract[k] ? -p : p;
      }
      bool overflow = false;
      const std::int64_t expected = saturate64(
          [&] {
            I128 q = sum >> 60;
            const I128 rem = sum - (q << 60);
            const I128 half = static_cast<I128>(1) << 59;
            if (rem > half || (rem == half && (q & 1) != 0)) {
              ++q;
            }
            return q;
          }(),
          &overflow);
      ASSERT_EQ(native.raw(), expected) << i;
      ++compared_with_reference;
    }
  }
  EXPECT_GT(compared_with_reference, 1'000'000);
}
// The two-word wrapped sum (the q64 dot product on 32-bit processors, 4 <= shift <= 62) against
// the portable form, which carries the exact sum: the same result and status on every shift,
// with products at the limits, where the 128-bit sum wraps.
TEST_F(FixedTest, TwoWordWrappedDotProductMatchesThePortableForm) {
  std::mt19937_64 rng(0x5eed0009U);
  constexpr std::int64_t kLimits[] = {std::numeric_limits<std::int64_t>::min(),
                                      std::numeric_limits<std::int64_t>::max(), -1, 0, 1};
  for (int i = 0; i < 2'000'000; ++i) {
    std::int64_t a[3];
    std::int64_t b[3];
    const int bits = 1 + static_cast<int>(rng() % 64U);
    for (int k = 0; k < 3; ++k) {
      a[k] = static_cast<std::int64_t>(rng() >> (64 - bits));
      b[k] = static_cast<std::int64_t>(rng() >> (64 - bits));
      a[k] = (rng() & 1U) != 0U ? static_cast<std::int64_t>(0ULL - static_cast<std::uint64_t>(a[k]))
                                : a[k];
      if (rng() % 20U == 0U) {
        a[k] = kLimits[rng() % 5U];
        b[k] = kLimits[rng() % 5U];
      }
    }
    const bool subtract[3] = {(rng() & 1U) != 0U, (rng() & 1U) != 0U, (rng() & 1U) != 0U};
    const auto shift = static_cast<unsigned>(4U + rng() % 59U);
    sins::clear_fixed_status();
    const std::int64_t two_word =
        sins::detail::round_wrapped_sum_of_products_two_word<sins::saturate>(a, b, shift, subtract);
    const std::uint32_t two_word_flags = sins::fixed_status();
    sins::clear_fixed_status();
    const std::int64_t portable =
        sins::detail::round_sum_of_products_portable<std::int64_t, sins::saturate>(a, b, shift,
                                                                                   subtract);
    ASSERT_EQ(two_word, portable) << i << " shift " << shift;
    ASSERT_EQ(two_word_flags, sins::fixed_status()) << i << " shift " << shift;
  }
}

// The dot product's wrapped-sum form (4 <= shift <= n - 2) against the halved form, which carries
// the exact sum: the same result and the same status on both storage widths and every shift,
// including products at the limits where the sum wraps.
template <class SR, class I, class W>
void expect_wrapped_sum_matches_halved_sum(std::uint64_t seed) {
  constexpr int n = static_cast<int>(sizeof(SR) * 8U);
  std::mt19937_64 rng(seed);
  const auto operand = [&]() {
    switch (rng() % 8U) {
      case 0:
        return std::numeric_limits<SR>::min();
      case 1:
        return std::numeric_limits<SR>::max();
      default: {
        const auto bits = static_cast<unsigned>(1U + rng() % static_cast<unsigned>(n - 1));
        const auto mag = static_cast<SR>(rng() >> (64U - bits));
        return (rng() & 1U) != 0U ? static_cast<SR>(-mag) : mag;
      }
    }
  };
  int overflows = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    I p[3];
    for (auto& x : p) {
      x = static_cast<I>(static_cast<I>(operand()) * static_cast<I>(operand()));
    }
    const auto shift =
        static_cast<unsigned>(4 + static_cast<int>(rng() % static_cast<unsigned>(n - 5)));
    sins::clear_fixed_status();
    const SR halved =
        sins::detail::round_sum_of_products<SR, sins::saturate, I, W>(p[0], p[1], p[2], shift);
    const std::uint32_t halved_status = sins::fixed_status();
    sins::clear_fixed_status();
    const SR wrapped = sins::detail::round_wrapped_sum_of_products<SR, sins::saturate, I, W>(
        p[0], p[1], p[2], shift);
    ASSERT_EQ(wrapped, halved) << "i=" << i << " shift=" << shift;
    ASSERT_EQ(sins::fixed_status(), halved_status) << "i=" << i << " shift=" << shift;
    overflows += halved_status != 0U ? 1 : 0;
  }
  EXPECT_GT(overflows, 10'000);  // the saturating cases were exercised
  sins::clear_fixed_status();
}

TEST_F(FixedTest, WrappedDotProductSumsMatchTheHalvedSumOnEveryShift) {
  expect_wrapped_sum_matches_halved_sum<std::int32_t, std::int64_t, std::uint64_t>(0x5eed0011U);
  expect_wrapped_sum_matches_halved_sum<std::int64_t, I128, NativeU128>(0x5eed0012U);
}

// Error feedback: a product repeated n times sums to within one LSB of n times the exact product
// (plain rounding drifts by up to n/2 LSB), every single result is within one LSB of the exact
// product, and a saturating product still saturates and raises the flag.
TEST_F(FixedTest, ProductsWithErrorFeedbackDoNotDriftWhenRepeated) {
  using Rate = Fixed<std::int64_t, 55>;
  using Time = Fixed<std::int64_t, 60>;
  using Angle = Fixed<std::int64_t, 60>;
  constexpr int kShift = 55;
  std::mt19937_64 rng(0x5eed0013U);
  for (int trial = 0; trial < 200; ++trial) {
    const Rate w = Rate::from_raw(static_cast<std::int64_t>(rng()) >> (8 + rng() % 40U));
    const Time half_tau = Time::from_raw(static_cast<std::int64_t>(rng() >> 12U));
    const I128 exact = static_cast<I128>(w.raw()) * static_cast<I128>(half_tau.raw());
    sins::RoundingResidual residual;
    I128 sum = 0;
    constexpr int kCalls = 20'000;
    for (int n = 1; n <= kCalls; ++n) {
      const Angle phi = sins::mul_with_feedback<Angle>(w, half_tau, residual);
      const I128 scaled = static_cast<I128>(phi.raw()) << kShift;
      ASSERT_LE(scaled - exact, static_cast<I128>(1) << kShift) << trial;
      ASSERT_GE(scaled - exact, -(static_cast<I128>(1) << kShift)) << trial;
      sum += scaled;
      const I128 drift = sum - exact * n;
      ASSERT_LE(drift, static_cast<I128>(1) << kShift) << trial << " " << n;
      ASSERT_GE(drift, -(static_cast<I128>(1) << kShift)) << trial << " " << n;
    }
  }
  // A product whose plain rounding repeats the same error: 1 * 2^-55 times 1/3 is 10.667 LSB of
  // Q3.60, which rounds to 11 every time, a drift of a third of an LSB per call.
  const Rate w = Rate::from_raw(1);
  const Time third = Time::from_raw((std::int64_t{1} << 60) / 3);
  sins::RoundingResidual residual;
  std::int64_t with_feedback = 0;
  std::int64_t plain = 0;
  for (int n = 0; n < 3000; ++n) {
    with_feedback += sins::mul_with_feedback<Angle>(w, third, residual).raw();
    plain += sins::mul<Angle>(w, third).raw();
  }
  EXPECT_EQ(plain, 33000);
  EXPECT_LE(std::abs(with_feedback - 32000), 1);
  EXPECT_FALSE(sins::fixed_status_raised(FixedStatus::overflow));

  sins::RoundingResidual saturating;
  const Angle big = sins::mul_with_feedback<Angle>(Rate::max(), Time::max(), saturating);
  EXPECT_EQ(big.raw(), Angle::max().raw());
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
  sins::clear_fixed_status();
}

// Dot products with error feedback (fixed_dot3_with_feedback, the q64 C_BN and C_NE products):
// on random operands and residuals, the result is the exact sum plus the residual rounded once to
// nearest even, and the new residual is what that rounding dropped; the portable two-word form
// gives the same result, status and sum; a saturated result keeps its residual within 2^60.
// Operands of up to 62 bits are checked against the exact sum; of 63 bits, where three products
// can leave the signed 128-bit range, the two paths against each other.
TEST_F(FixedTest, DotProductsWithErrorFeedbackRoundTheCarriedSumOnBothPaths) {
  using Q = Fixed<std::int64_t, 60>;
  constexpr I128 kHalf = static_cast<I128>(1) << 59;
  std::mt19937_64 rng(0x5eed0014U);
  int saturated = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    std::int64_t a[3];
    std::int64_t b[3];
    const int bits = random_dot_operands(rng, a, b);
    const auto carried = static_cast<std::int64_t>(
        static_cast<I128>(rng() % ((std::uint64_t{1} << 60) + 1U)) - kHalf);
    sins::RoundingResidual residual{carried};
    sins::clear_fixed_status();
    const Q got = sins::fixed_dot3_with_feedback<Q>(Q::from_raw(a[0]), Q::from_raw(b[0]),
                                                    Q::from_raw(a[1]), Q::from_raw(b[1]),
                                                    Q::from_raw(a[2]), Q::from_raw(b[2]), residual);
    const std::uint32_t got_flags = sins::fixed_status();
    sins::clear_fixed_status();
    std::uint64_t portable_low = 0;
    const bool none[3] = {false, false, false};
    const std::int64_t portable =
        sins::detail::round_wrapped_sum_of_products_two_word<sins::saturate>(
            a, b, 60, none, carried, &portable_low);
    ASSERT_EQ(got.raw(), portable) << i;
    ASSERT_EQ(got_flags, sins::fixed_status()) << i;
    ASSERT_LE(residual.units, std::int64_t{1} << 60) << i;
    ASSERT_GE(residual.units, -(std::int64_t{1} << 60)) << i;
    if (bits > 62) {
      continue;  // the exact sum may need 129 bits: the two paths agree, no reference
    }
    I128 sum = carried;
    for (int k = 0; k < 3; ++k) {
      sum += static_cast<I128>(a[k]) * static_cast<I128>(b[k]);
    }
    ASSERT_EQ(portable_low, static_cast<std::uint64_t>(sum)) << i;
    I128 q = sum >> 60;
    const I128 rem = sum - (q << 60);
    if (rem > kHalf || (rem == kHalf && (q & 1) != 0)) {
      ++q;
    }
    bool overflow = false;
    const std::int64_t expected = saturate64(q, &overflow);
    ASSERT_EQ(got.raw(), expected) << i;
    ASSERT_EQ(got_flags != 0U, overflow) << i;
    if (overflow) {
      ++saturated;
    } else {
      ASSERT_EQ(static_cast<I128>(residual.units), sum - (q << 60)) << i;
      ASSERT_LE(static_cast<I128>(residual.units), kHalf) << i;
      ASSERT_GE(static_cast<I128>(residual.units), -kHalf) << i;
    }
  }
  EXPECT_GT(saturated, 1000);
  sins::clear_fixed_status();
}

// A row times a constant column, repeated: with error feedback the results sum to within one LSB
// of n times the exact dot product; rounded plainly they drift by the same fraction of an LSB
// every call.
TEST_F(FixedTest, DotProductsWithErrorFeedbackDoNotDriftWhenRepeated) {
  using Q = Fixed<std::int64_t, 60>;
  std::mt19937_64 rng(0x5eed0015U);
  int plain_drifted = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Q a[3];
    Q b[3];
    I128 exact = 0;
    for (int k = 0; k < 3; ++k) {
      a[k] = Q::from_raw(static_cast<std::int64_t>(rng()) >> 4U);
      b[k] = Q::from_raw(static_cast<std::int64_t>(rng()) >> (4U + rng() % 40U));
      exact += static_cast<I128>(a[k].raw()) * static_cast<I128>(b[k].raw());
    }
    // The drifts, summed step by step: each call's result times 2^60 minus the exact sum (n times
    // the exact sum itself would leave the 128-bit range).
    sins::RoundingResidual residual;
    I128 drift = 0;
    I128 plain_drift = 0;
    constexpr int kCalls = 10'000;
    for (int n = 1; n <= kCalls; ++n) {
      const Q q = sins::fixed_dot3_with_feedback<Q>(a[0], b[0], a[1], b[1], a[2], b[2], residual);
      drift += (static_cast<I128>(q.raw()) << 60) - exact;
      ASSERT_LE(drift, static_cast<I128>(1) << 60) << trial << " " << n;
      ASSERT_GE(drift, -(static_cast<I128>(1) << 60)) << trial << " " << n;
      const Q plain = sins::fixed_dot3<Q>(a[0], b[0], a[1], b[1], a[2], b[2]);
      plain_drift += (static_cast<I128>(plain.raw()) << 60) - exact;
    }
    plain_drifted += (plain_drift > (static_cast<I128>(100) << 60) ||
                      plain_drift < -(static_cast<I128>(100) << 60))
                         ? 1
                         : 0;
  }
  EXPECT_GT(plain_drifted, 90);  // the plain sums do drift: the feedback is what holds them
  EXPECT_FALSE(sins::fixed_status_raised(FixedStatus::overflow));
}

#endif

TEST_F(FixedTest, Int32ProductsAndQuotientsMatchA64BitReference) {
  std::mt19937_64 rng(0x5eed0005U);
  for (int i = 0; i < 2'000'000; ++i) {
    const auto a = static_cast<std::int32_t>(rng());
    const auto b = static_cast<std::int32_t>(rng() >> (rng() % 32U));
    const int shift = static_cast<int>(rng() % 31U);
    // Reference: exact 64-bit product, floor division by 2^shift, ties to even.
    const std::int64_t product = static_cast<std::int64_t>(a) * b;
    const std::int64_t unit = std::int64_t{1} << shift;
    std::int64_t q = product >= 0 ? product / unit : -((-product + unit - 1) / unit);
    const std::int64_t rem = product - q * unit;  // 0 <= rem < unit
    if (2 * rem > unit || (2 * rem == unit && (q % 2 != 0))) {
      ++q;
    }
    const std::int64_t expected = std::clamp<std::int64_t>(q, INT32_MIN, INT32_MAX);
    ASSERT_EQ(
        (sins::detail::mul_raw<std::uint64_t, std::int32_t, sins::saturate>(a, b, shift, 0, 0)),
        expected)
        << a << " * " << b << " >> " << shift;
  }
}

// --- rounding at exact ties -------------------------------------------------------------------

TEST_F(FixedTest, ProductTiesRoundToEven) {
  using Q = Fixed<std::int32_t, 1>;  // LSB 0.5: products of halves land on quarter ties
  const Q half = Q::from_raw(1);
  // 0.5 * 0.5 = 0.25: tie between 0 and 0.5, rounds to even raw 0.
  EXPECT_EQ((half * half).raw(), 0);
  // 1.5 * 0.5 = 0.75: tie between 0.5 (raw 1) and 1.0 (raw 2) -> raw 2.
  EXPECT_EQ((Q::from_raw(3) * half).raw(), 2);
  // 2.5 * 0.5 = 1.25: tie between 1.0 (raw 2) and 1.5 (raw 3) -> raw 2.
  EXPECT_EQ((Q::from_raw(5) * half).raw(), 2);
  // Symmetric for negative values.
  EXPECT_EQ((-Q::from_raw(3) * half).raw(), -2);
  EXPECT_EQ((-Q::from_raw(5) * half).raw(), -2);
  EXPECT_EQ((-half * half).raw(), 0);
}

TEST_F(FixedTest, QuotientTiesRoundToEven) {
  using Q = Fixed<std::int64_t, 0>;
  EXPECT_EQ((Q::from_raw(1) / Q::from_raw(2)).raw(), 0);  // 0.5 -> 0
  EXPECT_EQ((Q::from_raw(3) / Q::from_raw(2)).raw(), 2);  // 1.5 -> 2
  EXPECT_EQ((Q::from_raw(5) / Q::from_raw(2)).raw(), 2);  // 2.5 -> 2
  EXPECT_EQ((Q::from_raw(-5) / Q::from_raw(2)).raw(), -2);
  EXPECT_EQ((Q::from_raw(5) / Q::from_raw(-2)).raw(), -2);
  EXPECT_EQ((Q::from_raw(7) / Q::from_raw(3)).raw(), 2);  // 2.33 -> 2
  EXPECT_EQ((Q::from_raw(8) / Q::from_raw(3)).raw(), 3);  // 2.67 -> 3
}

// --- overflow policies -------------------------------------------------------------------------

template <class Q>
class FixedPolicyTest : public FixedTest {};
using Formats = ::testing::Types<Fixed<std::int32_t, 16>, Fixed<std::int32_t, 30>,
                                 Fixed<std::int64_t, 32>, Fixed<std::int64_t, 60>>;
TYPED_TEST_SUITE(FixedPolicyTest, Formats);

TYPED_TEST(FixedPolicyTest, SaturationClampsAndRaisesAStickyFlag) {
  using Q = TypeParam;
  EXPECT_EQ(sins::fixed_status(), 0U);
  EXPECT_EQ(Q::max() + Q::lsb(), Q::max());
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
  // Sticky: a clean operation afterwards leaves it raised.
  EXPECT_EQ(Q::lsb() + Q::lsb(), Q::from_raw(2));
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
  sins::clear_fixed_status();
  EXPECT_FALSE(sins::fixed_status_raised(FixedStatus::overflow));

  EXPECT_EQ(Q::min() - Q::lsb(), Q::min());
  EXPECT_EQ(-Q::min(), Q::max());
  EXPECT_EQ(Q::max() - Q::min(), Q::max());
  EXPECT_EQ(Q::min() + Q::min(), Q::min());
  EXPECT_EQ(Q::max() * Q::max(), Q::max());
  EXPECT_EQ(Q::max() * Q::min(), Q::min());
  EXPECT_EQ(Q::min() * Q::min(), Q::max());
  EXPECT_EQ(Q::max() / Q::lsb(), Q::max());
  EXPECT_EQ(Q::min() / Q::lsb(), Q::min());
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
  sins::clear_fixed_status();

  // No flag when results are representable, including the extremes themselves.
  EXPECT_EQ(Q::max() - Q::lsb() + Q::lsb(), Q::max());
  EXPECT_EQ(Q::min() + Q::lsb() - Q::lsb(), Q::min());
  EXPECT_EQ(-Q::max(), Q::min() + Q::lsb());
  EXPECT_EQ(sins::fixed_status(), 0U);
}

TYPED_TEST(FixedPolicyTest, DivisionByZeroSaturatesAndRaisesItsOwnFlag) {
  using Q = TypeParam;
  EXPECT_EQ(Q::lsb() / Q{}, Q::max());
  EXPECT_EQ(-Q::lsb() / Q{}, Q::min());
  EXPECT_EQ(Q{} / Q{}, Q{});
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::divide_by_zero));
  EXPECT_FALSE(sins::fixed_status_raised(FixedStatus::overflow));
}

TYPED_TEST(FixedPolicyTest, WrapIsTwosComplementAndStillReported) {
  using S = typename TypeParam::storage_type;
  using W = Fixed<S, TypeParam::frac_bits, sins::wrap>;
  EXPECT_EQ(W::max() + W::lsb(), W::min());
  EXPECT_EQ(W::min() - W::lsb(), W::max());
  EXPECT_EQ(-W::min(), W::min());
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
  sins::clear_fixed_status();
  // A product that overflows keeps the low bits of the rounded exact product.
  if constexpr (TypeParam::frac_bits + 2 < TypeParam::total_bits) {
    const W big = W::max();
    const W two = W::from_int(2);
    EXPECT_EQ((big * two).raw(),
              static_cast<S>(static_cast<std::make_unsigned_t<S>>(big.raw()) * 2U));
    EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
    sins::clear_fixed_status();
  }
  EXPECT_EQ(W::lsb() / W{}, W{});
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::divide_by_zero));
}

TYPED_TEST(FixedPolicyTest, OneLsbAndSignBehave) {
  using Q = TypeParam;
  const Q one_lsb = Q::lsb();
  EXPECT_EQ((one_lsb + one_lsb).raw(), 2);
  EXPECT_EQ((-one_lsb).raw(), -1);
  EXPECT_EQ((one_lsb - one_lsb), Q{});
  // lsb * lsb = 2^-2F rounds to 0; lsb / lsb = 1 (when 1 is representable).
  EXPECT_EQ(one_lsb * one_lsb, Q{});
  EXPECT_EQ(one_lsb / one_lsb, Q::from_int(1));
  EXPECT_EQ(-one_lsb / one_lsb, -Q::from_int(1));
  EXPECT_LT(-one_lsb, Q{});
  EXPECT_GT(one_lsb, Q{});
  EXPECT_LT(Q::min(), Q::max());
  EXPECT_EQ(sins::fixed_status(), 0U);
}

// --- casts and mixed formats ------------------------------------------------------------------

TEST_F(FixedTest, CastsRoundToEvenAndSaturate) {
  using Fine = Fixed<std::int64_t, 40>;
  using Coarse = Fixed<std::int32_t, 8>;
  // 2^-9 is half an LSB of Coarse: ties to even.
  EXPECT_EQ(sins::fixed_cast<Coarse>(Fine::from_raw(std::int64_t{1} << 31)).raw(), 0);  // 0.5 LSB
  EXPECT_EQ(sins::fixed_cast<Coarse>(Fine::from_raw(std::int64_t{3} << 31)).raw(), 2);  // 1.5 LSB
  EXPECT_EQ(sins::fixed_cast<Coarse>(Fine::from_raw(std::int64_t{5} << 31)).raw(), 2);  // 2.5 LSB
  EXPECT_EQ(sins::fixed_cast<Coarse>(Fine::from_raw(-(std::int64_t{3} << 31))).raw(), -2);
  EXPECT_EQ(sins::fixed_cast<Coarse>(Fine::from_raw((std::int64_t{3} << 31) + 1)).raw(), 2);
  EXPECT_EQ(sins::fixed_cast<Coarse>(Fine::from_raw((std::int64_t{1} << 31) + 1)).raw(), 1);
  EXPECT_EQ(sins::fixed_status(), 0U);
  // Widening is exact and round-trips.
  const Coarse c = Coarse::from_raw(-12345);
  EXPECT_EQ(sins::fixed_cast<Coarse>(sins::fixed_cast<Fine>(c)), c);
  // A value beyond Coarse's range saturates.
  EXPECT_EQ(sins::fixed_cast<Coarse>(Fine::from_int(10'000'000)), Coarse::max());
  EXPECT_EQ(sins::fixed_cast<Coarse>(Fine::from_int(-10'000'000)), Coarse::min());
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
  sins::clear_fixed_status();
  // A left shift past every storage width overflows unless the value is zero.
  using Int = Fixed<std::int64_t, 0>;
  using Q62 = Fixed<std::int64_t, 62>;
  EXPECT_EQ(sins::fixed_cast<Q62>(Int::from_raw(0)), Q62{});
  EXPECT_EQ(sins::fixed_status(), 0U);
  EXPECT_EQ(sins::fixed_cast<Q62>(Int::from_raw(-3)), Q62::min());
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
}

TEST_F(FixedTest, MixedFormatProductsAndQuotientsRoundOnce) {
  using Angle = Fixed<std::int64_t, 60>;
  using Rate = Fixed<std::int64_t, 40>;
  using Out = Fixed<std::int64_t, 50>;
  const Angle a = sins::lit<Angle>("0.1");
  const Rate r = sins::lit<Rate>("-3.0");
  // Product computed exactly then rounded once into Out.
  const Out p = sins::mul<Out>(a, r);
  EXPECT_EQ(p, sins::mul<Out>(r, a));
#if SINS_HAVE_NATIVE_INT128
  EXPECT_EQ(static_cast<I128>(p.raw()), reference_mul_round(a.raw(), r.raw(), 60 + 40 - 50));
#endif
  EXPECT_NEAR(sins::to_double(p), -0.3, 1e-15);
  // Quotient: (0.1 / -3) in Out.
  const Out q = sins::div<Out>(a, r);
  EXPECT_NEAR(sins::to_double(q), 0.1 / -3.0, 1e-15);
  // int32 and int64 operands mix.
  using Small = Fixed<std::int32_t, 16>;
  const Out m = sins::mul<Out>(Small::from_int(3), a);
  EXPECT_NEAR(sins::to_double(m), 0.3, 1e-15);
  EXPECT_EQ(sins::fixed_status(), 0U);
}

// --- constants and conversions -----------------------------------------------------------------

TEST_F(FixedTest, DecimalConstantsAreRoundedOnceAtCompileTime) {
  using Q16 = Fixed<std::int32_t, 16>;
  using Q60 = Fixed<std::int64_t, 60>;
  static_assert(Q16::from_decimal("1.5").raw() == 98304);
  static_assert(Q16::from_decimal("-0.5").raw() == -32768);
  static_assert(Q16::from_decimal("0.0000076293945312500").raw() == 0);   // exactly 0.5 LSB: even
  static_assert(Q16::from_decimal("0.0000228881835937500").raw() == 2);   // exactly 1.5 LSB
  static_assert(Q16::from_decimal("0.00002288818359375001").raw() == 2);  // above the tie
  static_assert(Q16::from_decimal("0.0000076293945312501").raw() == 1);
  static_assert(Q16::from_decimal("32767.9999847412109375").raw() == INT32_MAX);
  static_assert(Q16::from_decimal("-32768").raw() == INT32_MIN);
  static_assert(Q16::from_decimal("1e2").raw() == 100 << 16);
  static_assert(Q16::from_decimal("25e-2").raw() == 1 << 14);
  // pi with 60 fraction bits: round(pi * 2^60) = 3622009729038561421.
  static_assert(sins::pi_v<Q60>.raw() == 3622009729038561421LL);
  static_assert((Q60::from_decimal("1") / Q60::from_decimal("3")).raw() == 384307168202282325LL);
  SUCCEED();
}

TEST_F(FixedTest, DecimalParsingMatchesTheCLibraryForDoublesAndFloats) {
  // glibc's strtod and strtof are correctly rounded; the constexpr parser must agree bit for bit.
  std::mt19937_64 rng(0x5eed0006U);
  int compared = 0;
  int rejected = 0;
  for (int i = 0; i < 20'000; ++i) {
    std::string text = (rng() & 1U) != 0U ? "-" : "";
    const int int_digits = static_cast<int>(rng() % 8U);
    const int frac_digits = static_cast<int>(rng() % 30U) + 1;
    for (int d = 0; d < int_digits; ++d) {
      text += static_cast<char>('0' + rng() % 10U);
    }
    if (int_digits == 0) {
      text += '0';
    }
    text += '.';
    for (int d = 0; d < frac_digits; ++d) {
      text += static_cast<char>('0' + rng() % 10U);
    }
    text += 'e';
    text += std::to_string(static_cast<int>(rng() % 41U) - 20);
    const double expected = std::strtod(text.c_str(), nullptr);
    const float expected_f = std::strtof(text.c_str(), nullptr);
    if (expected == 0.0 || std::abs(expected) < 1e-30) {
      continue;
    }
    const sins::detail::DecimalNumber number(text.c_str());
    // Integer parts of 2^64 and above are rejected (a compile error for a constant).
    ASSERT_EQ(number.integer_part_too_large(), std::abs(expected) >= 0x1p64) << text;
    if (number.integer_part_too_large()) {
      ++rejected;
      continue;
    }
    ++compared;
    const double got = sins::detail::round_to_binary_float<double, 53>(number);
    const float got_f = sins::detail::round_to_binary_float<float, 24>(number);
    ASSERT_EQ(got, expected) << text;
    ASSERT_EQ(got_f, expected_f) << text;
  }
  EXPECT_GT(compared, 15'000);
  EXPECT_GT(rejected, 100);
}

TEST_F(FixedTest, DoubleConversionsAreExactOrRoundedToEven) {
  using Q = Fixed<std::int64_t, 32>;
  EXPECT_EQ(sins::from_double<Q>(1.0).raw(), std::int64_t{1} << 32);
  EXPECT_EQ(sins::from_double<Q>(-0.5).raw(), -(std::int64_t{1} << 31));
  EXPECT_EQ(sins::from_double<Q>(0x1p-33).raw(), 0);  // half an LSB: even
  EXPECT_EQ(sins::from_double<Q>(0x3p-33).raw(), 2);  // 1.5 LSB
  EXPECT_EQ(sins::from_double<Q>(-0x3p-33).raw(), -2);
  EXPECT_EQ(sins::from_double<Q>(0x1.8p-32).raw(), 2);
  EXPECT_EQ(sins::to_double(Q::from_raw(3)), 3.0 * 0x1p-32);
  EXPECT_EQ(sins::fixed_status(), 0U);
  EXPECT_EQ(sins::from_double<Q>(1e30), Q::max());
  EXPECT_EQ(sins::from_double<Q>(-1e30), Q::min());
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::overflow));
  EXPECT_EQ(sins::from_double<Q>(std::numeric_limits<double>::quiet_NaN()), Q{});
  EXPECT_TRUE(sins::fixed_status_raised(FixedStatus::invalid));
  // Round trip for every value a double holds exactly.
  std::mt19937_64 rng(0x5eed0007U);
  for (int i = 0; i < 100'000; ++i) {
    const auto raw = static_cast<std::int64_t>(rng() >> 11U) - (std::int64_t{1} << 52);
    EXPECT_EQ(sins::from_double<Q>(sins::to_double(Q::from_raw(raw))).raw(), raw);
  }
}

TEST_F(FixedTest, ConstantExpressionsAreEvaluatedAtCompileTime) {
  using Q = Fixed<std::int64_t, 48>;
  constexpr Q a = sins::lit<Q>("2.5");
  constexpr Q b = sins::lit<Q>("-0.125");
  static_assert((a * b) == sins::lit<Q>("-0.3125"));
  static_assert((a / b) == sins::lit<Q>("-20"));
  static_assert((a + b) == sins::lit<Q>("2.375"));
  static_assert(-(a - b) == sins::lit<Q>("-2.625"));
  static_assert(Q::from_int(-7) == sins::lit<Q>("-7"));
  static_assert(sins::Scalar<Q> && sins::Scalar<float> && sins::Scalar<double>);
  SUCCEED();
}

}  // namespace
