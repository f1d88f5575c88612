// Tests of the fixed-point math functions (sins/math/fixed_math.hpp): accuracy against MPFR from
// the shared case registry, special values, status flags, compile-time evaluation, and agreement
// of the native and portable 128-bit paths.
#include <gtest/gtest.h>

#include "sweep_points.hpp"

#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>

#include "sins/accuracy/harness.hpp"
#include "sins/math/fixed_math.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins/scalar/traits.hpp"

namespace {

namespace sa = sins::accuracy;
namespace sm = sins::math;
namespace fd = sins::math::fixed_detail;

using Q15_16 = sins::Fixed<std::int32_t, 16>;
using Q3_28 = sins::Fixed<std::int32_t, 28>;
using Q31_32 = sins::Fixed<std::int64_t, 32>;
using Q15_48 = sins::Fixed<std::int64_t, 48>;
using Q3_60 = sins::Fixed<std::int64_t, 60>;

// ---- compile-time evaluation

static_assert(sm::sin_x_over_x(Q3_60{}) == Q3_60::from_int(1));
static_assert(sm::sin_x_over_x(Q15_16{}) == Q15_16::from_int(1));
static_assert(sm::one_minus_cos_x_over_x_sq(Q3_60{}) == Q3_60::from_decimal("0.5"));
static_assert(sm::one_minus_cos_x_over_x_sq(Q3_28{}) == Q3_28::from_decimal("0.5"));
static_assert(sm::sqrt(Q3_60::from_int(4)) == Q3_60::from_int(2));
static_assert(sm::sqrt(Q15_16::from_decimal("2")) ==
              Q15_16::from_decimal("1.41421356237309504880"));
static_assert(sm::rsqrt(Q3_60::from_decimal("0.25")) == Q3_60::from_int(2));
static_assert(sm::sin(Q3_60{}) == Q3_60{} && sm::cos(Q3_60{}) == Q3_60::from_int(1));
static_assert(sm::cos(Q15_16{}) == Q15_16::from_int(1));
static_assert(sm::sin(Q31_32::from_decimal("0.5")) ==
              Q31_32::from_decimal("0.479425538604203000273"));
static_assert(sm::atan2(Q3_60::from_int(1), Q3_60{}) == sins::half_pi_v<Q3_60>);
static_assert(sm::atan2(Q3_60{}, Q3_60::from_int(-1)) == sins::pi_v<Q3_60>);
static_assert(sm::asin(Q3_60::from_int(1)) == sins::half_pi_v<Q3_60>);
static_assert(sm::asin(Q3_28::from_int(-1)) == -sins::half_pi_v<Q3_28>);
static_assert(sm::sincos(Q3_60::from_decimal("1.25")).sin == sm::sin(Q3_60::from_decimal("1.25")));

// ---- accuracy sweeps from the shared registry (one TEST per function × type)

void expect_sweep_within_bound(const char* function, const char* type) {
  const sa::Case* c = sa::find_case(function, type);
  ASSERT_NE(c, nullptr) << function << " " << type;
  const sa::Result r = c->run(sins::test::kSweepPoints, sa::kDefaultSeed);
  EXPECT_GE(r.points, sins::test::kSweepPoints);
  EXPECT_LE(r.max_error, r.bound) << r.function << "/" << r.type << " worst input "
                                  << r.worst_input;
  EXPECT_LE(r.max_error, 2.0);
  std::printf("%s %s: max %.3f %s, mean %.4f, worst at %s\n", function, type, r.max_error,
              r.unit.c_str(), r.mean_error, r.worst_input.c_str());
}

#define SINS_FIXED_ACCURACY_TEST(fn, type, name) \
  TEST(FixedMathAccuracy, fn##_##type) {         \
    expect_sweep_within_bound(#fn, name);        \
  }

#define SINS_FIXED_ACCURACY_TESTS(type, name)        \
  SINS_FIXED_ACCURACY_TEST(sqrt, type, name)         \
  SINS_FIXED_ACCURACY_TEST(rsqrt, type, name)        \
  SINS_FIXED_ACCURACY_TEST(sin, type, name)          \
  SINS_FIXED_ACCURACY_TEST(cos, type, name)          \
  SINS_FIXED_ACCURACY_TEST(atan2, type, name)        \
  SINS_FIXED_ACCURACY_TEST(asin, type, name)         \
  SINS_FIXED_ACCURACY_TEST(sin_x_over_x, type, name) \
  SINS_FIXED_ACCURACY_TEST(one_minus_cos_x_over_x_sq, type, name)

SINS_FIXED_ACCURACY_TESTS(Q15_16, "Q15.16")
SINS_FIXED_ACCURACY_TESTS(Q3_28, "Q3.28")
SINS_FIXED_ACCURACY_TESTS(Q31_32, "Q31.32")
SINS_FIXED_ACCURACY_TESTS(Q15_48, "Q15.48")
SINS_FIXED_ACCURACY_TESTS(Q3_60, "Q3.60")

// ---- exactness of sqrt / rsqrt estimates (margin of the fixed correction steps)

// Reference nearest integer square root by bisection on 128 bits.
std::uint64_t isqrt_reference(fd::Wide n) {
  std::uint64_t lo = 0;
  std::uint64_t hi = std::uint64_t{1} << 63U;
  // largest q with q^2 <= n
  while (lo < hi) {
    const std::uint64_t mid = lo + (hi - lo + 1U) / 2U;
    if (!fd::less(n, fd::mul_full<sins::detail::U128>(mid, mid))) {
      lo = mid;
    } else {
      hi = mid - 1U;
    }
  }
  // nearest: n > q^2 + q -> q + 1
  const fd::Wide qq = fd::add(fd::mul_full<sins::detail::U128>(lo, lo), fd::Wide{0U, lo});
  return fd::less(qq, n) ? lo + 1U : lo;
}

TEST(FixedMathSqrt, IntegerSquareRootIsNearestOverAllMagnitudes) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200000; ++i) {
    const auto bits = static_cast<unsigned>(1U + rng() % 126U);
    fd::Wide n{rng(), rng()};
    n = fd::shr(n, 128U - bits);
    n.lo |= 1U;
    ASSERT_EQ(fd::isqrt_nearest<sins::detail::DefaultU128>(n), isqrt_reference(n))
        << n.hi << ":" << n.lo;
  }
  // Perfect squares and their neighbours.
  for (std::uint64_t q : {1ULL, 2ULL, 3ULL, 0xFFFFFFFFULL, 0x100000000ULL, 0x7FFFFFFFFFFFFFFFULL,
                          0x4000000000000000ULL, 0x5A827999FCEF3242ULL}) {
    const fd::Wide sq = fd::mul_full<sins::detail::U128>(q, q);
    for (int d = -1; d <= 1; ++d) {
      const fd::Wide n = d < 0 ? fd::sub(sq, fd::Wide{0, 1})
                               : fd::add(sq, fd::Wide{0, static_cast<std::uint64_t>(d)});
      if (n.hi == 0 && n.lo == 0) {
        continue;
      }
      if (fd::less(fd::Wide{std::uint64_t{1} << 62U, 0}, n)) {
        continue;  // beyond the documented 2^126
      }
      EXPECT_EQ(fd::isqrt_nearest<sins::detail::DefaultU128>(n), isqrt_reference(n));
    }
  }
}

TEST(FixedMathSqrt, SpecialValuesAndFlags) {
  sins::clear_fixed_status();
  EXPECT_EQ(sm::sqrt(Q3_60{}), Q3_60{});
  EXPECT_EQ(sm::sqrt(Q3_60::lsb()), Q3_60::from_raw(std::int64_t{1} << 30));
  EXPECT_EQ(sm::sqrt(Q15_16::from_int(1)), Q15_16::from_int(1));
  EXPECT_EQ(sins::fixed_status(), 0U);
  EXPECT_EQ(sm::sqrt(-Q3_60::lsb()), Q3_60{});
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::invalid));
  sins::clear_fixed_status();
  // sqrt(max) of Q31.32: round(sqrt((2^63 - 1) * 2^32)).
  EXPECT_EQ(sm::sqrt(Q31_32::max()).raw(), 0xB504F333F9DELL);
}

// hypot(x, y) = sqrt(x^2 + y^2) within 1 LSB for every magnitude, checked exactly in integers:
// (H - 1)^2 <= X^2 + Y^2 <= (H + 1)^2 for the raw values X, Y, H. The plain sqrt(x*x + y*y)
// fails this for small arguments (the squares lose their low bits). Beyond the format: saturation.
TEST(FixedMathHypot, WithinOneLsbDownToTheSmallestArguments) {
  std::mt19937_64 rng(7);
  __extension__ using U = unsigned __int128;
  int plain_failures = 0;
  for (int i = 0; i < 200000; ++i) {
    const int magnitude_bits = 1 + static_cast<int>(rng() % 62U);  // raw values up to 2^62
    const auto draw = [&] {
      const auto v = static_cast<std::int64_t>(rng() >> (64 - magnitude_bits));
      return (rng() & 1U) != 0U ? -v : v;
    };
    const Q3_60 x = Q3_60::from_raw(draw());
    const Q3_60 y = Q3_60::from_raw(draw() >> (rng() % 20U));
    const Q3_60 h = sins::math::hypot(x, y);
    const auto ax = static_cast<U>(x.raw() < 0 ? -x.raw() : x.raw());
    const auto ay = static_cast<U>(y.raw() < 0 ? -y.raw() : y.raw());
    // The value sqrt(X^2 + Y^2) in raw units, compared through squares (2^-120 scale).
    const U sum = ax * ax + ay * ay;
    const auto hr = static_cast<U>(h.raw());
    ASSERT_GE(h.raw(), 0);
    ASSERT_LE(hr > 0 ? (hr - 1) * (hr - 1) : 0, sum) << x.raw() << " " << y.raw();
    ASSERT_GE((hr + 1) * (hr + 1), sum) << x.raw() << " " << y.raw();
    const Q3_60 plain = sins::math::sqrt(x * x + y * y);
    const auto pr = static_cast<U>(plain.raw());
    plain_failures += ((pr + 1) * (pr + 1) < sum || (pr > 0 && (pr - 1) * (pr - 1) > sum)) ? 1 : 0;
  }
  EXPECT_GT(plain_failures, 1000);  // the case the scaling exists for
  EXPECT_EQ(sins::math::hypot(Q3_60{}, Q3_60{}).raw(), 0);
  EXPECT_EQ(sins::math::hypot(Q3_60::from_int(3), Q3_60::from_int(4)), Q3_60::from_int(5));
  EXPECT_EQ(sins::math::hypot(Q3_60::from_raw(-3), Q3_60::from_raw(4)).raw(), 5);
  sins::clear_fixed_status();
  EXPECT_EQ(sins::math::hypot(Q3_60::from_int(6), Q3_60::from_int(-6)), Q3_60::max());
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::overflow));
  sins::clear_fixed_status();
  // The largest arguments are halved before squaring: within 1 LSB, and no false overflow.
  EXPECT_LE(Q3_60::max().raw() - sins::math::hypot(Q3_60::max(), Q3_60{}).raw(), 1);
  EXPECT_EQ(sins::fixed_status(), 0U);
}

TEST(FixedMathRsqrt, SpecialValuesAndFlags) {
  sins::clear_fixed_status();
  EXPECT_EQ(sm::rsqrt(Q3_60::from_int(1)), Q3_60::from_int(1));
  EXPECT_EQ(sm::rsqrt(Q3_60::from_int(4)), Q3_60::from_decimal("0.5"));
  EXPECT_EQ(sins::fixed_status(), 0U);
  // 1/sqrt(2^-60) = 2^30 does not fit Q3.60.
  EXPECT_EQ(sm::rsqrt(Q3_60::lsb()), Q3_60::max());
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::overflow));
  sins::clear_fixed_status();
  using Q3_60w = sins::Fixed<std::int64_t, 60, sins::wrap>;
  EXPECT_EQ(sm::rsqrt(Q3_60w::lsb()), Q3_60w{});
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::overflow));
  sins::clear_fixed_status();
  EXPECT_EQ(sm::rsqrt(Q3_60{}), Q3_60::max());
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::divide_by_zero));
  sins::clear_fixed_status();
  EXPECT_EQ(sm::rsqrt(-Q3_60::from_int(1)), Q3_60{});
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::invalid));
  sins::clear_fixed_status();
  // Q15.16: 1/sqrt(2^-16) = 256 fits.
  EXPECT_EQ(sm::rsqrt(Q15_16::lsb()), Q15_16::from_int(256));
  EXPECT_EQ(sins::fixed_status(), 0U);
}

// ---- sin / cos / sincos

template <class T>
void expect_sincos_bit_equal(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  using S = typename T::storage_type;
  for (int i = 0; i < 200000; ++i) {
    auto raw = static_cast<S>(rng());
    if (i % 2 == 0) {
      raw =
          static_cast<S>(raw >> (static_cast<int>(rng() % 60U) % (std::numeric_limits<S>::digits)));
    }
    const T x = T::from_raw(raw);
    const sm::SinCos<T> sc = sm::sincos(x);
    ASSERT_EQ(sc.sin, sm::sin(x)) << raw;
    ASSERT_EQ(sc.cos, sm::cos(x)) << raw;
  }
}

TEST(FixedMathSinCos, SincosBitEqualToSinAndCos) {
  expect_sincos_bit_equal<Q15_16>(1);
  expect_sincos_bit_equal<Q3_28>(2);
  expect_sincos_bit_equal<Q31_32>(3);
  expect_sincos_bit_equal<Q3_60>(4);
}

TEST(FixedMathSinCos, ExactValues) {
  EXPECT_EQ(sm::sin(Q3_60{}), Q3_60{});
  EXPECT_EQ(sm::cos(Q3_60{}), Q3_60::from_int(1));
  EXPECT_EQ(sm::sin(sins::half_pi_v<Q3_60>), Q3_60::from_int(1));
  EXPECT_EQ(sm::cos(sins::pi_v<Q3_28>), Q3_28::from_int(-1));
  EXPECT_EQ(sm::sin(-sins::half_pi_v<Q15_16>), Q15_16::from_int(-1));
  // Odd / even symmetry, including the most negative raw value (|min| is not representable).
  for (std::int64_t raw :
       {std::int64_t{1}, std::int64_t{12345678901}, std::int64_t{-987654321012345}}) {
    const Q3_60 x = Q3_60::from_raw(raw);
    EXPECT_EQ(sm::sin(-x), -sm::sin(x));
    EXPECT_EQ(sm::cos(-x), sm::cos(x));
  }
  sins::clear_fixed_status();
  (void)sm::sincos(Q31_32::min());
  (void)sm::atan2(Q31_32::min(), Q31_32::min());
  (void)sm::asin(Q3_60::min());  // |x| > 1: invalid, no overflow
  EXPECT_FALSE(sins::fixed_status_raised(sins::FixedStatus::overflow));
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::invalid));
  sins::clear_fixed_status();
}

// ---- atan2 / asin

TEST(FixedMathAtan2, AxesAndQuadrants) {
  const Q3_60 one = Q3_60::from_int(1);
  const Q3_60 zero{};
  EXPECT_EQ(sm::atan2(zero, zero), zero);
  EXPECT_EQ(sm::atan2(zero, one), zero);
  EXPECT_EQ(sm::atan2(zero, -one), sins::pi_v<Q3_60>);
  EXPECT_EQ(sm::atan2(one, zero), sins::half_pi_v<Q3_60>);
  EXPECT_EQ(sm::atan2(-one, zero), -sins::half_pi_v<Q3_60>);
  const Q3_60 quarter = Q3_60::from_decimal("0.785398163397448309615660845819875721");
  EXPECT_EQ(sm::atan2(one, one), quarter);
  EXPECT_EQ(sm::atan2(Q3_60::max(), Q3_60::max()), quarter);
  EXPECT_EQ(sm::atan2(-one, one), -quarter);
  EXPECT_EQ(sm::atan2(one, -one), sins::pi_v<Q3_60> - quarter);
  EXPECT_EQ(sm::atan2(-one, -one), quarter - sins::pi_v<Q3_60>);
}

TEST(FixedMathAsin, DomainAndEnds) {
  sins::clear_fixed_status();
  EXPECT_EQ(sm::asin(Q3_60{}), Q3_60{});
  EXPECT_EQ(sm::asin(Q3_60::from_int(1)), sins::half_pi_v<Q3_60>);
  EXPECT_EQ(sm::asin(Q3_60::from_decimal("0.5")),
            Q3_60::from_decimal("0.523598775598298873077107230546583814"));
  EXPECT_EQ(sins::fixed_status(), 0U);
  EXPECT_EQ(sm::asin(Q3_60::from_int(2)), sins::half_pi_v<Q3_60>);
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::invalid));
  sins::clear_fixed_status();
}

// ---- rotation coefficients

TEST(FixedMathRotation, ValuesAtZeroAndClamp) {
  EXPECT_EQ(sm::sin_x_over_x(Q3_60{}), Q3_60::from_int(1));
  EXPECT_EQ(sm::one_minus_cos_x_over_x_sq(Q3_60{}), Q3_60::from_decimal("0.5"));
  EXPECT_EQ(sm::sin_x_over_x(Q15_16{}), Q15_16::from_int(1));
  EXPECT_EQ(sm::one_minus_cos_x_over_x_sq(Q3_28{}), Q3_28::from_decimal("0.5"));
  // Negative x_sq is treated as 0, x_sq > 4 as 4.
  EXPECT_EQ(sm::sin_x_over_x(-Q31_32::from_int(3)), Q31_32::from_int(1));
  EXPECT_EQ(sm::sin_x_over_x(Q31_32::from_int(1000)), sm::sin_x_over_x(Q31_32::from_int(4)));
  EXPECT_EQ(sm::one_minus_cos_x_over_x_sq(Q31_32::max()),
            sm::one_minus_cos_x_over_x_sq(Q31_32::from_int(4)));
  // Truncated series beyond 0.1 rad stays close: sin(1)/1 and (1 - cos 1)/1 within 2^-30.
  const double sinc1 = sins::to_double(sm::sin_x_over_x(Q3_60::from_int(1)));
  const double cosc1 = sins::to_double(sm::one_minus_cos_x_over_x_sq(Q3_60::from_int(1)));
  EXPECT_NEAR(sinc1, 0.8414709848078965, 0x1p-30);
  EXPECT_NEAR(cosc1, 0.45969769413186023, 0x1p-30);
}

// ---- abs / min / max from common.hpp

TEST(FixedMathCommon, AbsMinMax) {
  sins::clear_fixed_status();
  EXPECT_EQ(sm::abs(Q3_60::from_int(-2)), Q3_60::from_int(2));
  EXPECT_EQ(sm::abs(Q3_60::max()), Q3_60::max());
  EXPECT_EQ(sins::fixed_status(), 0U);
  EXPECT_EQ(sm::abs(Q3_60::min()), Q3_60::max());
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::overflow));
  sins::clear_fixed_status();
  EXPECT_EQ(sm::abs(Q15_16::min()), Q15_16::max());
  EXPECT_TRUE(sins::fixed_status_raised(sins::FixedStatus::overflow));
  sins::clear_fixed_status();
  EXPECT_EQ(sm::min(Q3_60::from_int(1), Q3_60::min()), Q3_60::min());
  EXPECT_EQ(sm::max(Q3_60::from_int(1), Q3_60::min()), Q3_60::from_int(1));
}

// ---- native and portable 128-bit paths give the same bits

#if SINS_HAVE_NATIVE_INT128
template <class T>
void expect_paths_agree(std::uint64_t seed) {
  using Native = sins::detail::NativeU128;
  using Portable = sins::detail::U128;
  using S = typename T::storage_type;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 20000; ++i) {
    const T x = T::from_raw(static_cast<S>(rng()));
    const T y = T::from_raw(static_cast<S>(static_cast<S>(rng()) >> (rng() % 20U)));
    const T unit = T::from_raw(
        static_cast<S>(static_cast<S>(rng()) >> (std::numeric_limits<S>::digits - T::frac_bits)));
    const auto s_n = fd::sincos_impl<Native, T, true, true>(x);
    const auto s_p = fd::sincos_impl<Portable, T, true, true>(x);
    ASSERT_EQ(s_n.sin, s_p.sin);
    ASSERT_EQ(s_n.cos, s_p.cos);
    ASSERT_EQ((fd::sqrt_impl<Native>(sm::abs(x))), (fd::sqrt_impl<Portable>(sm::abs(x))));
    ASSERT_EQ((fd::rsqrt_impl<Native>(sm::abs(y))), (fd::rsqrt_impl<Portable>(sm::abs(y))));
    ASSERT_EQ((fd::atan2_impl<Native>(x, y)), (fd::atan2_impl<Portable>(x, y)));
    ASSERT_EQ((fd::asin_impl<Native>(unit)), (fd::asin_impl<Portable>(unit)));
    ASSERT_EQ((fd::sin_x_over_x_impl<Native>(unit)), (fd::sin_x_over_x_impl<Portable>(unit)));
    ASSERT_EQ((fd::one_minus_cos_x_over_x_sq_impl<Native>(unit)),
              (fd::one_minus_cos_x_over_x_sq_impl<Portable>(unit)));
  }
  sins::clear_fixed_status();
}

TEST(FixedMathPaths, NativeAndPortableAgree) {
  expect_paths_agree<Q15_16>(11);
  expect_paths_agree<Q3_28>(12);
  expect_paths_agree<Q31_32>(13);
  expect_paths_agree<Q15_48>(14);
  expect_paths_agree<Q3_60>(15);
}
#endif

}  // namespace
