// Tests of the binary32/binary64 functions in sins/math/float_math.hpp: accuracy against MPFR over
// the registered sweeps, square-root exactness and hardware/software agreement, special values,
// compile-time evaluation and sincos consistency.
#include "sins/math/float_math.hpp"

#include <gtest/gtest.h>

#include <mpfr.h>
#include "sweep_points.hpp"

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sins/accuracy/harness.hpp"

namespace {

namespace sm = sins::math;
namespace sa = sins::accuracy;

// ---- compile-time evaluation

static_assert(sm::sqrt(4.0) == 2.0);
static_assert(sm::sqrt(2.25f) == 1.5f);
static_assert(sm::sqrt(0x1p-1074) == 0x1p-537);
static_assert(sm::sqrt(2.0) == 0x1.6a09e667f3bcdp+0);
static_assert(sm::rsqrt(0.25) == 2.0);
static_assert(std::bit_cast<std::uint64_t>(sm::abs(-0.0)) == 0u);
static_assert(sm::abs(-1.5f) == 1.5f);
static_assert(sm::sin(0.0) == 0.0 && sm::cos(0.0) == 1.0);
static_assert(sm::sin(1.0) == 0x1.aed548f090ceep-1);  // correctly rounded sin(1)
static_assert(sm::cos(3.0f) < -0.9899f && sm::cos(3.0f) > -0.99f);
static_assert(sm::sincos(0.5).sin == sm::sin(0.5) && sm::sincos(0.5).cos == sm::cos(0.5));
static_assert(sm::atan2(1.0, 1.0) == 0x1.921fb54442d18p-1);
static_assert(sm::atan2(-0.0f, -1.0f) == -0x1.921fb6p+1f);
static_assert(sm::asin(1.0f) == 0x1.921fb6p+0f);
static_assert(sm::asin(0.5) > 0.5235987755 && sm::asin(0.5) < 0.5235987756);
static_assert(sm::sin_x_over_x(0.0) == 1.0 && sm::sin_x_over_x(0.0f) == 1.0f);
static_assert(sm::one_minus_cos_x_over_x_sq(0.0) == 0.5 &&
              sm::one_minus_cos_x_over_x_sq(0.0f) == 0.5f);

template <class T>
auto bits(T x) {
  return sm::detail::to_bits(x);
}

// ---- accuracy sweeps from the shared registry (one TEST per function × type)

void expect_sweep_within_bound(const char* function, const char* type, const char* variant = "") {
  const sa::Case* c = sa::find_case(function, type, variant);
  ASSERT_NE(c, nullptr) << function << " " << type;
  const sa::Result r = c->run(sins::test::kSweepPoints, sa::kDefaultSeed);
  EXPECT_GE(r.points, sins::test::kSweepPoints);
  EXPECT_LE(r.max_error, r.bound) << r.function << "/" << r.type << " worst input "
                                  << r.worst_input;
  EXPECT_LE(r.mean_error, r.max_error);
  std::printf("%s %s: max %.3f %s, mean %.4f, worst at %s\n", function, type, r.max_error,
              r.unit.c_str(), r.mean_error, r.worst_input.c_str());
}

#define SINS_ACCURACY_TEST(fn, type)       \
  TEST(float_math_accuracy, fn##_##type) { \
    expect_sweep_within_bound(#fn, #type); \
  }

SINS_ACCURACY_TEST(sqrt, float)
SINS_ACCURACY_TEST(sqrt, double)
SINS_ACCURACY_TEST(rsqrt, float)
SINS_ACCURACY_TEST(rsqrt, double)
SINS_ACCURACY_TEST(sin, float)
SINS_ACCURACY_TEST(sin, double)
SINS_ACCURACY_TEST(cos, float)
SINS_ACCURACY_TEST(cos, double)
SINS_ACCURACY_TEST(atan2, float)
SINS_ACCURACY_TEST(atan2, double)
SINS_ACCURACY_TEST(asin, float)
SINS_ACCURACY_TEST(asin, double)
SINS_ACCURACY_TEST(sin_x_over_x, float)
SINS_ACCURACY_TEST(sin_x_over_x, double)
SINS_ACCURACY_TEST(one_minus_cos_x_over_x_sq, float)
SINS_ACCURACY_TEST(one_minus_cos_x_over_x_sq, double)

#define SINS_ACCURACY_TEST_WIDE(fn, type)          \
  TEST(float_math_accuracy, fn##_##type##_wide) {  \
    expect_sweep_within_bound(#fn, #type, "wide"); \
  }

SINS_ACCURACY_TEST_WIDE(sin_x_over_x, float)
SINS_ACCURACY_TEST_WIDE(sin_x_over_x, double)
SINS_ACCURACY_TEST_WIDE(one_minus_cos_x_over_x_sq, float)
SINS_ACCURACY_TEST_WIDE(one_minus_cos_x_over_x_sq, double)

// ---- square root: software path against the hardware instruction, bit for bit

template <class T>
std::vector<T> sqrt_edge_cases() {
  using L = std::numeric_limits<T>;
  std::vector<T> e{T(0),
                   -T(0),
                   T(1),
                   T(2),
                   T(4),
                   L::min(),
                   L::max(),
                   L::denorm_min(),
                   -L::denorm_min(),
                   L::infinity(),
                   -L::infinity(),
                   L::quiet_NaN(),
                   -L::quiet_NaN(),
                   L::signaling_NaN(),
                   -T(1),
                   T(0.5)};
  for (int s = -3; s <= 3; ++s) {
    e.push_back(sa::step_ulps(L::min(), s));
    e.push_back(sa::step_ulps(T(1), s));
    e.push_back(sa::step_ulps(L::max(), s > 0 ? -s : s));
  }
  return e;
}

template <class T, class Bits>
void check_soft_equals_hw() {
#if SINS_MATH_HW_SQRT_F32 && SINS_MATH_HW_SQRT_F64
  std::mt19937_64 rng(0x5eed'0001u);
  std::size_t mismatches = 0;
  auto check = [&mismatches](T x) {
    const T soft = sm::detail::sqrt_soft(x);
    const T hw = sm::detail::sqrt_hw(x);
    if (bits(soft) != bits(hw)) {
      if (++mismatches < 10) {
        ADD_FAILURE() << "sqrt(" << sa::describe_value(x) << "): soft " << sa::describe_value(soft)
                      << " hw " << sa::describe_value(hw);
      }
    }
  };
  for (T x : sqrt_edge_cases<T>()) {
    check(x);
  }
  for (int i = 0; i < 10'000'000; ++i) {
    check(std::bit_cast<T>(static_cast<Bits>(rng())));
  }
  EXPECT_EQ(mismatches, 0u);
#else
  GTEST_SKIP() << "no hardware square root on this target";
#endif
}

TEST(float_math_sqrt, SoftEqualsHardwareFloat) {
  check_soft_equals_hw<float, std::uint32_t>();
}
TEST(float_math_sqrt, SoftEqualsHardwareDouble) {
  check_soft_equals_hw<double, std::uint64_t>();
}

// The software result is the correctly rounded root: it equals MPFR's sqrt rounded to p bits,
// and (s − ulp/2)² < x < (s + ulp/2)² holds exactly.
template <class T, class Bits>
void check_soft_sqrt_exact() {
  constexpr int kP = std::numeric_limits<T>::digits;
  std::mt19937_64 rng(0x5eed'0002u);
  sa::MpfrValue x_m(kP);
  sa::MpfrValue root(kP);
  sa::MpfrValue half_ulp(64);
  sa::MpfrValue bound(4 * kP + 8);
  std::size_t failures = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    constexpr Bits kMaxFinite = std::bit_cast<Bits>(std::numeric_limits<T>::max());
    const T x =
        std::bit_cast<T>(static_cast<Bits>(rng() % (static_cast<std::uint64_t>(kMaxFinite) + 1u)));
    const T s = sm::detail::sqrt_soft(x);
    if constexpr (std::is_same_v<T, float>) {
      mpfr_set_flt(x_m.get(), x, MPFR_RNDN);
    } else {
      mpfr_set_d(x_m.get(), x, MPFR_RNDN);
    }
    mpfr_sqrt(root.get(), x_m.get(), MPFR_RNDN);
    bool ok = false;
    if constexpr (std::is_same_v<T, float>) {
      ok = mpfr_get_flt(root.get(), MPFR_RNDN) == s;
    } else {
      ok = mpfr_get_d(root.get(), MPFR_RNDN) == s;
    }
    if (x != T(0)) {
      // Bracketing with exact arithmetic: precision 4p+8 holds (s ± ulp/2)² exactly.
      mpfr_set_ui_2exp(half_ulp.get(), 1u, mpfr_get_exp(root.get()) - kP - 1, MPFR_RNDN);
      mpfr_set_d(bound.get(), static_cast<double>(s), MPFR_RNDN);
      mpfr_sub(bound.get(), bound.get(), half_ulp.get(), MPFR_RNDN);
      mpfr_sqr(bound.get(), bound.get(), MPFR_RNDN);
      ok = ok && mpfr_cmp(bound.get(), x_m.get()) < 0;
      mpfr_set_d(bound.get(), static_cast<double>(s), MPFR_RNDN);
      mpfr_add(bound.get(), bound.get(), half_ulp.get(), MPFR_RNDN);
      mpfr_sqr(bound.get(), bound.get(), MPFR_RNDN);
      ok = ok && mpfr_cmp(bound.get(), x_m.get()) > 0;
    }
    if (!ok && ++failures < 10) {
      ADD_FAILURE() << "sqrt_soft(" << sa::describe_value(x) << ") = " << sa::describe_value(s);
    }
  }
  EXPECT_EQ(failures, 0u);
}

TEST(float_math_sqrt, SoftIsCorrectlyRoundedFloat) {
  check_soft_sqrt_exact<float, std::uint32_t>();
}
TEST(float_math_sqrt, SoftIsCorrectlyRoundedDouble) {
  check_soft_sqrt_exact<double, std::uint64_t>();
}

template <class T>
void check_sqrt_special(T (*f)(T)) {
  using L = std::numeric_limits<T>;
  const auto nan_bits = bits(sm::detail::canonical_nan<T>());
  EXPECT_EQ(bits(f(-T(1))), nan_bits);
  EXPECT_EQ(bits(f(-L::infinity())), nan_bits);
  EXPECT_EQ(bits(f(-L::quiet_NaN())), nan_bits);
  EXPECT_EQ(bits(f(L::quiet_NaN())), nan_bits);
  EXPECT_EQ(bits(f(-L::denorm_min())), nan_bits);
  EXPECT_EQ(bits(f(-T(0))), bits(-T(0)));
  EXPECT_EQ(bits(f(T(0))), bits(T(0)));
  EXPECT_EQ(f(L::infinity()), L::infinity());
  EXPECT_EQ(f(T(0.25)), T(0.5));
}

TEST(float_math_sqrt, SpecialValues) {
  check_sqrt_special<float>([](float x) { return sm::sqrt(x); });
  check_sqrt_special<double>([](double x) { return sm::sqrt(x); });
  check_sqrt_special<float>([](float x) { return sm::detail::sqrt_soft(x); });
  check_sqrt_special<double>([](double x) { return sm::detail::sqrt_soft(x); });
  EXPECT_EQ(bits(sm::detail::canonical_nan<float>()), 0x7FC0'0000u);
  EXPECT_EQ(bits(sm::detail::canonical_nan<double>()), 0x7FF8'0000'0000'0000u);
}

TEST(float_math_rsqrt, SpecialValues) {
  EXPECT_EQ(sm::rsqrt(0.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(sm::rsqrt(-0.0f), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(bits(sm::rsqrt(std::numeric_limits<double>::infinity())), 0u);
  EXPECT_EQ(bits(sm::rsqrt(-2.0)), bits(sm::detail::canonical_nan<double>()));
  EXPECT_EQ(bits(sm::rsqrt(std::numeric_limits<float>::quiet_NaN())),
            bits(sm::detail::canonical_nan<float>()));
  EXPECT_EQ(sm::rsqrt(4.0f), 0.5f);
}

TEST(float_math_abs, ClearsTheSignBitOnly) {
  EXPECT_EQ(bits(sm::abs(-0.0)), 0u);
  EXPECT_EQ(bits(sm::abs(-0.0f)), 0u);
  EXPECT_EQ(sm::abs(-std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
  const float neg_nan = std::bit_cast<float>(0xFFC0'1234u);
  EXPECT_EQ(bits(sm::abs(neg_nan)), 0x7FC0'1234u);
  EXPECT_EQ(sm::abs(-3.5), 3.5);
  EXPECT_EQ(sm::abs(2.0f), 2.0f);
}

// ---- trigonometry: special values, out-of-domain behaviour, sincos consistency

template <class T>
void check_trig_special() {
  using L = std::numeric_limits<T>;
  const auto nan_bits = bits(sm::detail::canonical_nan<T>());
  for (T x : {L::infinity(), -L::infinity(), L::quiet_NaN(), -L::quiet_NaN()}) {
    EXPECT_EQ(bits(sm::sin(x)), nan_bits);
    EXPECT_EQ(bits(sm::cos(x)), nan_bits);
    EXPECT_EQ(bits(sm::sincos(x).sin), nan_bits);
    EXPECT_EQ(bits(sm::sincos(x).cos), nan_bits);
  }
  EXPECT_EQ(bits(sm::sin(-T(0))), bits(-T(0)));
  EXPECT_EQ(bits(sm::sin(T(0))), bits(T(0)));
  EXPECT_EQ(sm::cos(-T(0)), T(1));
  EXPECT_EQ(sm::sin(L::denorm_min()), L::denorm_min());
  // Beyond the Cody–Waite domain: finite, |value| <= 1, sin² + cos² ≈ 1.
  for (T x : {T(3e6), T(-7.5e6), T(1e15), T(1e30), L::max(), -L::max()}) {
    const sm::SinCos<T> sc = sm::sincos(x);
    EXPECT_LE(sm::abs(sc.sin), T(1)) << sa::describe_value(x);
    EXPECT_LE(sm::abs(sc.cos), T(1)) << sa::describe_value(x);
    EXPECT_NEAR(static_cast<double>(sc.sin * sc.sin + sc.cos * sc.cos), 1.0, 1e-6);
  }
}

TEST(float_math_trig, SpecialValuesFloat) {
  check_trig_special<float>();
}
TEST(float_math_trig, SpecialValuesDouble) {
  check_trig_special<double>();
}

template <class T, class Bits>
void check_sincos_bit_equal() {
  std::mt19937_64 rng(0x5eed'0003u);
  std::size_t mismatches = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    // Half random bit patterns (every magnitude, NaN and inf included), half moderate angles.
    T x = (i & 1) != 0 ? std::bit_cast<T>(static_cast<Bits>(rng()))
                       : static_cast<T>(sa::uniform(rng, -100.0, 100.0));
    const sm::SinCos<T> sc = sm::sincos(x);
    if (bits(sc.sin) != bits(sm::sin(x)) || bits(sc.cos) != bits(sm::cos(x))) {
      if (++mismatches < 10) {
        ADD_FAILURE() << "sincos(" << sa::describe_value(x) << ")";
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(float_math_trig, SincosBitEqualFloat) {
  check_sincos_bit_equal<float, std::uint32_t>();
}
TEST(float_math_trig, SincosBitEqualDouble) {
  check_sincos_bit_equal<double, std::uint64_t>();
}

// ---- atan2 (C99 Annex F.9.1.4) and asin special values

template <class T>
void check_atan2_special() {
  using L = std::numeric_limits<T>;
  using C = sm::detail::TrigConstants<T>;
  const T inf = L::infinity();
  const T pi = C::kPiHi;
  const T pio2 = C::kPio2Hi;
  struct Row {
    T y, x, expected;
  };
  const Row rows[] = {
      {T(0), T(0), T(0)},         {-T(0), T(0), -T(0)},
      {T(0), -T(0), pi},          {-T(0), -T(0), -pi},
      {T(0), -T(2), pi},          {-T(0), -T(2), -pi},
      {T(0), T(2), T(0)},         {-T(0), T(2), -T(0)},
      {T(3), T(0), pio2},         {T(3), -T(0), pio2},
      {-T(3), T(0), -pio2},       {-T(3), -T(0), -pio2},
      {T(3), -inf, pi},           {-T(3), -inf, -pi},
      {T(3), inf, T(0)},          {-T(3), inf, -T(0)},
      {inf, T(5), pio2},          {-inf, -T(5), -pio2},
      {inf, -inf, C::kThreePio4}, {-inf, -inf, -C::kThreePio4},
      {inf, inf, C::kPio4},       {-inf, inf, -C::kPio4},
      {T(1), T(1), C::kPio4},     {-T(1), -T(1), -C::kThreePio4},
  };
  for (const Row& r : rows) {
    EXPECT_EQ(bits(sm::atan2(r.y, r.x)), bits(r.expected))
        << "atan2(" << sa::describe_value(r.y) << ", " << sa::describe_value(r.x) << ")";
  }
  const auto nan_bits = bits(sm::detail::canonical_nan<T>());
  EXPECT_EQ(bits(sm::atan2(L::quiet_NaN(), T(1))), nan_bits);
  EXPECT_EQ(bits(sm::atan2(T(1), -L::quiet_NaN())), nan_bits);
  // Tiny ratio: atan2 = y/x, subnormal results included.
  EXPECT_EQ(sm::atan2(L::denorm_min(), T(1)), L::denorm_min());
  EXPECT_EQ(sm::atan2(L::min(), L::max()), T(0));
}

// Every entry of atan2's table is atan(j/128) rounded to nearest (head) and the remainder rounded
// to nearest (tail), against MPFR at 256 bits.
template <class T>
void check_atan_table() {
  using C = sm::detail::TrigConstants<T>;
  sa::MpfrValue angle(256);
  sa::MpfrValue remainder(256);
  for (int j = 0; j <= 128; ++j) {
    mpfr_set_si(angle.get(), j, MPFR_RNDN);
    mpfr_div_ui(angle.get(), angle.get(), 128U, MPFR_RNDN);
    mpfr_atan(angle.get(), angle.get(), MPFR_RNDN);
    const auto index = static_cast<std::size_t>(j);
    if constexpr (std::is_same_v<T, float>) {
      EXPECT_EQ(C::kAtan128Hi[index], mpfr_get_flt(angle.get(), MPFR_RNDN)) << j;
      mpfr_sub_d(remainder.get(), angle.get(), static_cast<double>(C::kAtan128Hi[index]),
                 MPFR_RNDN);
      EXPECT_EQ(C::kAtan128Lo[index], mpfr_get_flt(remainder.get(), MPFR_RNDN)) << j;
    } else {
      EXPECT_EQ(C::kAtan128Hi[index], mpfr_get_d(angle.get(), MPFR_RNDN)) << j;
      mpfr_sub_d(remainder.get(), angle.get(), C::kAtan128Hi[index], MPFR_RNDN);
      EXPECT_EQ(C::kAtan128Lo[index], mpfr_get_d(remainder.get(), MPFR_RNDN)) << j;
    }
  }
}

TEST(float_math_atan2, TableIsAtanOfJOver128RoundedToNearestFloat) {
  check_atan_table<float>();
}
TEST(float_math_atan2, TableIsAtanOfJOver128RoundedToNearestDouble) {
  check_atan_table<double>();
}

TEST(float_math_atan2, SpecialValuesFloat) {
  check_atan2_special<float>();
}
TEST(float_math_atan2, SpecialValuesDouble) {
  check_atan2_special<double>();
}

template <class T>
void check_asin_special() {
  using L = std::numeric_limits<T>;
  const auto nan_bits = bits(sm::detail::canonical_nan<T>());
  EXPECT_EQ(bits(sm::asin(sa::step_ulps(T(1), 1))), nan_bits);
  EXPECT_EQ(bits(sm::asin(sa::step_ulps(-T(1), -1))), nan_bits);
  EXPECT_EQ(bits(sm::asin(L::infinity())), nan_bits);
  EXPECT_EQ(bits(sm::asin(L::quiet_NaN())), nan_bits);
  EXPECT_EQ(bits(sm::asin(-T(0))), bits(-T(0)));
  EXPECT_EQ(sm::asin(T(1)), sm::detail::TrigConstants<T>::kPio2Hi);
  EXPECT_EQ(sm::asin(-T(1)), -sm::detail::TrigConstants<T>::kPio2Hi);
  EXPECT_EQ(sm::asin(L::denorm_min()), L::denorm_min());
}

TEST(float_math_asin, SpecialValuesFloat) {
  check_asin_special<float>();
}
TEST(float_math_asin, SpecialValuesDouble) {
  check_asin_special<double>();
}

// ---- rotation-vector coefficients

template <class T>
void check_rotation_coefficients() {
  EXPECT_EQ(sm::sin_x_over_x(T(0)), T(1));
  EXPECT_EQ(sm::one_minus_cos_x_over_x_sq(T(0)), T(0.5));
  // Finite, positive and decreasing up to |x| = 1 and a little beyond.
  T prev_s = T(2);
  T prev_c = T(1);
  for (int i = 0; i <= 400; ++i) {
    const T x_sq = static_cast<T>(i) * T(0.005);  // up to 2 rad²
    const T s = sm::sin_x_over_x(x_sq);
    const T c = sm::one_minus_cos_x_over_x_sq(x_sq);
    EXPECT_TRUE(s > T(0) && s <= T(1) && s <= prev_s) << i;
    EXPECT_TRUE(c > T(0) && c <= T(0.5) && c <= prev_c) << i;
    prev_s = s;
    prev_c = c;
  }
}

TEST(float_math_rotation, CoefficientsFloat) {
  check_rotation_coefficients<float>();
}
TEST(float_math_rotation, CoefficientsDouble) {
  check_rotation_coefficients<double>();
}

}  // namespace
