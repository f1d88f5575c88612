// Tests of sins::math::Vec3 / Mat3 (vec3.hpp, mat3.hpp) for double, float and fixed point.
//
// Exactness claims (same bits) are checked bitwise; rounding claims against a double-precision
// reference or an algebraic identity with a tolerance in units of the type's resolution.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sins/math/common.hpp"
#include "sins/math/mat3.hpp"
#include "sins/math/rotation.hpp"
#include "sins/math/vec3.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins/scalar/traits.hpp"

namespace {

using sins::lit;
using sins::math::Mat3;
using sins::math::Vec3;

using Q4_60 = sins::Fixed<std::int64_t, 60>;
using Q15_16 = sins::Fixed<std::int32_t, 16>;

// ---------------------------------------------------------------------------------------------
// Layout: public aggregates, trivially copyable, no padding or hidden members.

template <class T>
constexpr bool layout_ok() {
  return std::is_aggregate_v<Vec3<T>> && std::is_aggregate_v<Mat3<T>> &&
         std::is_trivially_copyable_v<Vec3<T>> && std::is_trivially_copyable_v<Mat3<T>> &&
         std::is_standard_layout_v<Vec3<T>> && std::is_standard_layout_v<Mat3<T>> &&
         sizeof(Vec3<T>) == 3 * sizeof(T) && sizeof(Mat3<T>) == 9 * sizeof(T) &&
         !std::is_polymorphic_v<Mat3<T>>;
}
static_assert(layout_ok<double>());
static_assert(layout_ok<float>());
static_assert(layout_ok<Q4_60>());
static_assert(layout_ok<Q15_16>());
static_assert(std::is_trivial_v<Vec3<double>> && std::is_trivial_v<Mat3<float>>);

// ---------------------------------------------------------------------------------------------
// Everything in constant expressions. The inputs are dyadic fractions, so every result below is
// exact in all four types and compared with ==.

template <class T>
constexpr bool constexpr_checks() {
  using sins::math::column;
  using sins::math::cross;
  using sins::math::dot;
  using sins::math::from_rows;
  using sins::math::mul_transpose;
  using sins::math::orthonormalize_step;
  using sins::math::outer;
  using sins::math::row;
  using sins::math::skew;
  using sins::math::transpose;
  using sins::math::transpose_mul;
  using V = Vec3<T>;
  using M = Mat3<T>;
  constexpr T one = lit<T>("1");
  constexpr T zero{};
  const M eye = sins::math::identity<T>();
  const V e0{{one, zero, zero}};
  const V e1{{zero, one, zero}};
  const V e2{{zero, zero, one}};
  const V a{{lit<T>("0.5"), lit<T>("-0.25"), lit<T>("0.75")}};
  const V b{{lit<T>("-0.125"), lit<T>("0.375"), lit<T>("0.5")}};
  const V c{{lit<T>("0.25"), lit<T>("0.5"), lit<T>("-0.5")}};
  const M p = from_rows(a, b, c);
  const M q = from_rows(c, a, b);

  bool ok = true;
  // Right-handed basis, dot and cross of known values.
  ok = ok && cross(e0, e1) == e2 && cross(e1, e2) == e0 && cross(e2, e0) == e1;
  ok = ok && dot(a, b) == lit<T>("0.21875");
  ok = ok && cross(a, b) == V{{lit<T>("-0.40625"), lit<T>("-0.34375"), lit<T>("0.15625")}};
  ok = ok && sins::math::norm_sq(a) == lit<T>("0.875");
  // Element-wise operations.
  ok = ok && (a + b) - b == a && -(-a) == a && lit<T>("2") * a == a + a && a * one == a;
  ok = ok && a[0] == lit<T>("0.5") && p(2, 1) == lit<T>("0.5") && row(p, 1) == b &&
       column(p, 0) == V{{a[0], b[0], c[0]}};
  ok = ok && (p + q) - q == p && -(-p) == p && lit<T>("2") * p == p + p && p * one == p;
  // Products.
  ok = ok && skew(a) * b == cross(a, b);
  ok = ok && eye * p == p && p * eye == p && eye * a == a;
  ok = ok && transpose(transpose(p)) == p && transpose(p)(0, 2) == p(2, 0);
  ok = ok && transpose_mul(p, q) == transpose(p) * q && mul_transpose(p, q) == p * transpose(q);
  ok = ok && transpose_mul(p, a) == transpose(p) * a;
  ok = ok && outer(a, b) * c == dot(b, c) * a;
  ok = ok && p * V{{one, zero, zero}} == column(p, 0);
  // Re-orthonormalisation: exact orthonormal matrices are fixed points; a normality error of
  // 1e-2 on the diagonal drops to 1.5e-4 (the step's -3/2 delta^2).
  const M perm{{{zero, -one, zero}, {zero, zero, one}, {-one, zero, zero}}};
  ok = ok && orthonormalize_step(eye) == eye && orthonormalize_step(perm) == perm;
  const T delta = lit<T>("0.01");
  const M stretched{{{one + delta, zero, zero}, {zero, one, zero}, {zero, zero, one - delta}}};
  const M fixed_up = orthonormalize_step(stretched);
  ok = ok && sins::math::abs(fixed_up(0, 0) - one) < delta * lit<T>("0.025") &&
       sins::math::abs(fixed_up(2, 2) - one) < delta * lit<T>("0.025") && fixed_up(1, 1) == one;
  return ok;
}
static_assert(constexpr_checks<double>());
static_assert(constexpr_checks<float>());
static_assert(constexpr_checks<Q4_60>());
static_assert(constexpr_checks<Q15_16>());

// ---------------------------------------------------------------------------------------------
// Per-type test support: conversion from/to double, resolution, bit pattern.

template <class T>
struct Num;
template <>
struct Num<double> {
  static double from(double d) { return d; }
  static double to(double x) { return x; }
  static std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
  static constexpr double eps = 0x1p-52;
};
template <>
struct Num<float> {
  static float from(double d) { return static_cast<float>(d); }
  static double to(float x) { return static_cast<double>(x); }
  static std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }
  static constexpr double eps = 0x1p-23;
};
template <class S, int F>
struct Num<sins::Fixed<S, F>> {
  using T = sins::Fixed<S, F>;
  static T from(double d) { return sins::from_double<T>(d); }
  static double to(T x) { return sins::to_double(x); }
  static S bits(T x) { return x.raw(); }
  // One LSB; also no better than what a double reference resolves near 1.
  static constexpr double eps = sins::detail::exact_pow2(-F);
};

// Deterministic pseudo-random numbers (splitmix64), uniform in [-amplitude, amplitude).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  double uniform(double amplitude) {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    z ^= z >> 31U;
    const double unit = static_cast<double>(z >> 11U) * 0x1p-53;  // [0, 1)
    return amplitude * (2.0 * unit - 1.0);
  }

 private:
  std::uint64_t state_;
};

template <class T>
Vec3<T> random_vec(Rng& rng, double amplitude) {
  return {{Num<T>::from(rng.uniform(amplitude)), Num<T>::from(rng.uniform(amplitude)),
           Num<T>::from(rng.uniform(amplitude))}};
}

template <class T>
Mat3<T> random_mat(Rng& rng, double amplitude) {
  Mat3<T> a{};
  for (auto& r : a.m) {
    for (auto& x : r) {
      x = Num<T>::from(rng.uniform(amplitude));
    }
  }
  return a;
}

using DMat = std::array<std::array<double, 3>, 3>;

template <class T>
DMat to_dmat(const Mat3<T>& a) {
  DMat d{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      d[i][j] = Num<T>::to(a.m[i][j]);
    }
  }
  return d;
}

template <class T>
Mat3<T> from_dmat(const DMat& d) {
  Mat3<T> a{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      a.m[i][j] = Num<T>::from(d[i][j]);
    }
  }
  return a;
}

DMat dmul(const DMat& a, const DMat& b) {
  DMat c{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t k = 0; k < 3; ++k) {
        c[i][j] += a[i][k] * b[k][j];
      }
    }
  }
  return c;
}

// Reference sum of products x0*y0 + x1*y1 + x2*y2, accurate to about 2^-100 before the final
// rounding to double (error-free products by fma and compensated summation, Ogita, Rump & Oishi,
// "Accurate sum and dot product", SIAM J. Sci. Comput. 26(6), 2005, algorithm Dot2).
double accurate_dot(const std::array<double, 3>& x, const std::array<double, 3>& y) {
  double sum = 0.0;
  double compensation = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double p = x[k] * y[k];
    const double p_err = std::fma(x[k], y[k], -p);
    const double t = sum + p;
    const double z = t - sum;
    const double t_err = (sum - (t - z)) + (p - z);
    sum = t;
    compensation += t_err + p_err;
  }
  return sum + compensation;
}

// A B with every element from accurate_dot.
DMat accurate_mul(const DMat& a, const DMat& b) {
  DMat c{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      c[i][j] = accurate_dot(a[i], {b[0][j], b[1][j], b[2][j]});
    }
  }
  return c;
}

// Frobenius norm of C C^T - I, evaluated in double from C's values.
template <class T>
double orthonormality_error(const Mat3<T>& c) {
  const DMat d = to_dmat(c);
  double sum = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      double p = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        p += d[i][k] * d[j][k];
      }
      const double e = p - (i == j ? 1.0 : 0.0);
      sum += e * e;
    }
  }
  return std::sqrt(sum);
}

template <class T>
double max_abs_diff(const Mat3<T>& a, const DMat& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      worst = std::fmax(worst, std::fabs(Num<T>::to(a.m[i][j]) - b[i][j]));
    }
  }
  return worst;
}

// Rotation by `angle_rad` about the unit axis (Rodrigues), in double.
DMat rotation(double ax, double ay, double az, double angle_rad) {
  const double n = std::sqrt(ax * ax + ay * ay + az * az);
  const double x = ax / n;
  const double y = ay / n;
  const double z = az / n;
  const double s = std::sin(angle_rad);
  const double k = 1.0 - std::cos(angle_rad);
  return {{{1.0 - k * (y * y + z * z), -s * z + k * x * y, s * y + k * x * z},
           {s * z + k * x * y, 1.0 - k * (x * x + z * z), -s * x + k * y * z},
           {-s * y + k * x * z, s * x + k * y * z, 1.0 - k * (x * x + y * y)}}};
}

template <class T>
void expect_same_bits(const Vec3<T>& a, const Vec3<T>& b) {
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(Num<T>::bits(a[i]), Num<T>::bits(b[i])) << "component " << i;
  }
}

template <class T>
void expect_same_bits(const Mat3<T>& a, const Mat3<T>& b) {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_EQ(Num<T>::bits(a(i, j)), Num<T>::bits(b(i, j))) << "element " << i << "," << j;
    }
  }
}

template <class T>
class LinalgTest : public ::testing::Test {
 protected:
  void SetUp() override { sins::clear_fixed_status(); }
  // No test here may overflow or divide by zero in fixed point.
  void TearDown() override { EXPECT_EQ(sins::fixed_status(), 0U); }
  // Tolerance of k units of the type's resolution plus k units of the double reference.
  static double tol(double k) { return k * (Num<T>::eps + 0x1p-52); }
  static constexpr int kSamples = 500;
};

using ScalarTypes = ::testing::Types<double, float, Q4_60, Q15_16>;
TYPED_TEST_SUITE(LinalgTest, ScalarTypes);

// ---------------------------------------------------------------------------------------------

TYPED_TEST(LinalgTest, CrossIsPerpendicularAndSatisfiesLagrangeIdentity) {
  using T = TypeParam;
  using sins::math::cross;
  using sins::math::dot;
  Rng rng(1);
  double worst_perp = 0.0;
  double worst_lagrange = 0.0;
  for (int n = 0; n < this->kSamples; ++n) {
    // |components| < 0.5 keeps |a|^2 |b|^2 < 1 inside Q4.60's range of +-8.
    const Vec3<T> a = random_vec<T>(rng, 0.5);
    const Vec3<T> b = random_vec<T>(rng, 0.5);
    const Vec3<T> axb = cross(a, b);
    worst_perp = std::fmax(worst_perp, std::fabs(Num<T>::to(dot(axb, a))));
    worst_perp = std::fmax(worst_perp, std::fabs(Num<T>::to(dot(axb, b))));
    // |a x b|^2 = |a|^2 |b|^2 - (a.b)^2
    const T ab = dot(a, b);
    const T lagrange = dot(axb, axb) - (dot(a, a) * dot(b, b) - ab * ab);
    worst_lagrange = std::fmax(worst_lagrange, std::fabs(Num<T>::to(lagrange)));
    // a x a = 0 and b x a = -(a x b) exactly: the same products, commuted.
    EXPECT_EQ(cross(a, a), Vec3<T>{});
    EXPECT_EQ(cross(b, a), -axb);
  }
  EXPECT_LE(worst_perp, this->tol(2.0));
  EXPECT_LE(worst_lagrange, this->tol(4.0));
}

TYPED_TEST(LinalgTest, CrossMatchesDoubleReference) {
  using T = TypeParam;
  Rng rng(2);
  double worst = 0.0;
  for (int n = 0; n < this->kSamples; ++n) {
    const Vec3<T> a = random_vec<T>(rng, 1.0);
    const Vec3<T> b = random_vec<T>(rng, 1.0);
    const Vec3<T> c = sins::math::cross(a, b);
    const auto d = [](const Vec3<T>& v, std::size_t i) { return Num<T>::to(v[i]); };
    const double ref[3] = {accurate_dot({d(a, 1), -d(a, 2), 0.0}, {d(b, 2), d(b, 1), 0.0}),
                           accurate_dot({d(a, 2), -d(a, 0), 0.0}, {d(b, 0), d(b, 2), 0.0}),
                           accurate_dot({d(a, 0), -d(a, 1), 0.0}, {d(b, 1), d(b, 0), 0.0})};
    for (std::size_t i = 0; i < 3; ++i) {
      worst = std::fmax(worst, std::fabs(Num<T>::to(c[i]) - ref[i]));
    }
  }
  // Two products rounded and one difference rounded, each at most half a unit of a value < 2.
  EXPECT_LE(worst, this->tol(3.0));
  EXPECT_GT(worst, 0.0);  // the comparison is not vacuous: rounding is visible
}

TYPED_TEST(LinalgTest, SkewTimesVectorHasTheBitsOfCross) {
  using T = TypeParam;
  using sins::math::cross;
  using sins::math::skew;
  Rng rng(3);
  for (int n = 0; n < this->kSamples; ++n) {
    const Vec3<T> a = random_vec<T>(rng, 1.0);
    const Vec3<T> b = random_vec<T>(rng, 1.0);
    expect_same_bits(skew(a) * b, cross(a, b));
    // skew(a) is skew-symmetric and skew(a) a = 0.
    EXPECT_EQ(sins::math::transpose(skew(a)), -skew(a));
    EXPECT_EQ(skew(a) * a, Vec3<T>{});
  }
  // With zero components the values still agree (a zero may differ in sign for floats).
  const T one = lit<T>("1");
  const T half = lit<T>("0.5");
  const Vec3<T> x{{one, T{}, T{}}};
  const Vec3<T> y{{T{}, -half, T{}}};
  EXPECT_EQ(skew(x) * y, cross(x, y));
  EXPECT_EQ(skew(y) * x, cross(y, x));
  EXPECT_EQ(cross(x, y), (Vec3<T>{{T{}, T{}, -half}}));
}

// The reference sum of three products: for floating point, accumulating from zero in k order
// rounds exactly like (p0 + p1) + p2; for fixed point, the exact sum of the raw products rounded
// once to nearest even (independently of the kernel's split-sum implementation).
template <class T>
T reference_dot(const T (&x)[3], const T (&y)[3]) {
  if constexpr (sins::is_fixed_v<T>) {
    __extension__ using I128 = __int128;
    I128 sum = 0;
    for (int k = 0; k < 3; ++k) {
      sum += static_cast<I128>(x[k].raw()) * static_cast<I128>(y[k].raw());
    }
    constexpr int f = T::frac_bits;
    I128 q = sum >> f;  // floor
    const I128 rem = sum - (q << f);
    const I128 half = static_cast<I128>(1) << (f - 1);
    if (rem > half || (rem == half && (q & 1) != 0)) {
      ++q;
    }
    return T::from_raw(static_cast<typename T::storage_type>(q));
  } else {
    T acc{};
    for (int k = 0; k < 3; ++k) {
      acc = acc + x[k] * y[k];
    }
    return acc;
  }
}

TYPED_TEST(LinalgTest, ProductsMatchTripleLoopExactly) {
  using T = TypeParam;
  Rng rng(4);
  for (int n = 0; n < this->kSamples; ++n) {
    const Mat3<T> a = random_mat<T>(rng, 1.0);
    const Mat3<T> b = random_mat<T>(rng, 1.0);
    const Vec3<T> v = random_vec<T>(rng, 1.0);
    Mat3<T> loop{};
    Vec3<T> loop_v{};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        const T col[3] = {b.m[0][j], b.m[1][j], b.m[2][j]};
        loop.m[i][j] = reference_dot(a.m[i], col);
      }
      const T vv[3] = {v[0], v[1], v[2]};
      loop_v[i] = reference_dot(a.m[i], vv);
    }
    expect_same_bits(a * b, loop);
    expect_same_bits(a * v, loop_v);
    // Row i of A times v is dot(row i, v), to the bit.
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(Num<T>::bits((a * v)[i]), Num<T>::bits(sins::math::dot(sins::math::row(a, i), v)));
    }
  }
}

TYPED_TEST(LinalgTest, MatrixProductMatchesDoubleReference) {
  using T = TypeParam;
  Rng rng(5);
  double worst = 0.0;
  for (int n = 0; n < this->kSamples; ++n) {
    const Mat3<T> a = random_mat<T>(rng, 1.0);
    const Mat3<T> b = random_mat<T>(rng, 1.0);
    worst = std::fmax(worst, max_abs_diff(a * b, accurate_mul(to_dmat(a), to_dmat(b))));
  }
  // Three products and two sums, |partial sums| < 4: at most 3/2 + 2 + 2 units.
  EXPECT_LE(worst, this->tol(6.0));
  EXPECT_GT(worst, 0.0);
}

TYPED_TEST(LinalgTest, TransposeProductsEqualExplicitTransposes) {
  using T = TypeParam;
  using sins::math::mul_transpose;
  using sins::math::transpose;
  using sins::math::transpose_mul;
  Rng rng(6);
  for (int n = 0; n < this->kSamples; ++n) {
    const Mat3<T> a = random_mat<T>(rng, 1.0);
    const Mat3<T> b = random_mat<T>(rng, 1.0);
    const Vec3<T> v = random_vec<T>(rng, 1.0);
    expect_same_bits(transpose_mul(a, b), transpose(a) * b);
    expect_same_bits(mul_transpose(a, b), a * transpose(b));
    expect_same_bits(transpose_mul(a, v), transpose(a) * v);
    expect_same_bits(transpose(transpose(a)), a);
    // (A B)^T = B^T A^T to the bit: the same products, commuted, summed in the same order.
    expect_same_bits(transpose(a * b), transpose(b) * transpose(a));
    // A A^T is exactly symmetric.
    const Mat3<T> aat = mul_transpose(a, a);
    expect_same_bits(aat, transpose(aat));
  }
}

TYPED_TEST(LinalgTest, AssociativeAndDistributiveWithinRounding) {
  using T = TypeParam;
  Rng rng(7);
  double worst_assoc = 0.0;
  double worst_assoc_v = 0.0;
  double worst_distrib = 0.0;
  for (int n = 0; n < this->kSamples; ++n) {
    // |elements| < 0.5 keeps every intermediate below 2 (Q4.60 range).
    const Mat3<T> a = random_mat<T>(rng, 0.5);
    const Mat3<T> b = random_mat<T>(rng, 0.5);
    const Mat3<T> c = random_mat<T>(rng, 0.5);
    const Vec3<T> v = random_vec<T>(rng, 0.5);
    worst_assoc = std::fmax(worst_assoc, max_abs_diff((a * b) * c, to_dmat(a * (b * c))));
    const Vec3<T> d = (a * b) * v - a * (b * v);
    const Vec3<T> e = a * (b + c) * v - (a * b + a * c) * v;
    for (std::size_t i = 0; i < 3; ++i) {
      worst_assoc_v = std::fmax(worst_assoc_v, std::fabs(Num<T>::to(d[i])));
      worst_distrib = std::fmax(worst_distrib, std::fabs(Num<T>::to(e[i])));
    }
  }
  EXPECT_LE(worst_assoc, this->tol(8.0));
  EXPECT_LE(worst_assoc_v, this->tol(8.0));
  EXPECT_LE(worst_distrib, this->tol(12.0));
}

TYPED_TEST(LinalgTest, OuterProductAndIdentity) {
  using T = TypeParam;
  using sins::math::identity;
  using sins::math::outer;
  Rng rng(8);
  for (int n = 0; n < this->kSamples; ++n) {
    const Vec3<T> a = random_vec<T>(rng, 1.0);
    const Vec3<T> b = random_vec<T>(rng, 1.0);
    const Mat3<T> m = random_mat<T>(rng, 1.0);
    const Mat3<T> ab = outer(a, b);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        EXPECT_EQ(Num<T>::bits(ab(i, j)), Num<T>::bits(a[i] * b[j]));
      }
    }
    expect_same_bits(sins::math::transpose(ab), outer(b, a));
    EXPECT_EQ(identity<T>() * m, m);
    EXPECT_EQ(m * identity<T>(), m);
    EXPECT_EQ(identity<T>() * a, a);
    EXPECT_EQ(sins::math::transpose_mul(identity<T>(), a), a);
  }
}

// C = (I + E) R with E symmetric, |C C^T - I| = eps: one step gives ~3/4 eps^2 (header comment)
// and keeps the attitude R; further steps converge to rounding level.
template <class T>
void check_orthonormalization(double target_eps, std::uint64_t seed, double floor) {
  Rng rng(seed);
  const double kPi = 3.14159265358979323846;
  for (int n = 0; n < 50; ++n) {
    const DMat r = rotation(rng.uniform(1.0), rng.uniform(1.0), rng.uniform(1.0), rng.uniform(kPi));
    // Random symmetric E with |2E|_F = target_eps.
    DMat e{};
    double norm_sq = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = i; j < 3; ++j) {
        e[i][j] = rng.uniform(1.0);
        e[j][i] = e[i][j];
      }
    }
    for (const auto& row : e) {
      for (double x : row) {
        norm_sq += x * x;
      }
    }
    DMat i_plus_e{};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        i_plus_e[i][j] = e[i][j] * (0.5 * target_eps / std::sqrt(norm_sq)) + (i == j ? 1.0 : 0.0);
      }
    }
    Mat3<T> c = from_dmat<T>(dmul(i_plus_e, r));
    const double eps0 = orthonormality_error(c);
    ASSERT_GT(eps0, 0.8 * target_eps);
    ASSERT_LT(eps0, 1.2 * target_eps);

    c = sins::math::orthonormalize_step(c);
    const double eps1 = orthonormality_error(c);
    EXPECT_LE(eps1, 3.0 * eps0 * eps0 + floor) << "sample " << n;
    // The attitude is kept: C' - R = E' R with |E'| ~ 3/2 |E|^2.
    EXPECT_LE(max_abs_diff(c, r), 1.5 * eps0 * eps0 + floor) << "sample " << n;

    double previous = eps1;
    for (int step = 0; step < 4; ++step) {
      c = sins::math::orthonormalize_step(c);
      const double next = orthonormality_error(c);
      EXPECT_LE(next, 3.0 * previous * previous + floor) << "sample " << n << " step " << step;
      previous = next;
    }
    EXPECT_LE(previous, floor) << "sample " << n;
    EXPECT_LE(max_abs_diff(c, r), 2.0 * floor) << "sample " << n;
  }
}

TYPED_TEST(LinalgTest, OrthonormalizeStepIsQuadratic) {
  using T = TypeParam;
  // Rounding floor of |C C^T - I|_F for C rounded to T: a few units of resolution.
  const double floor = this->tol(16.0);
  check_orthonormalization<T>(1e-3, 9, floor);
  check_orthonormalization<T>(1e-2, 10, floor);
}

// The pair correction (orthonormalize_row_pair): each call changes only its two rows; visiting
// the pairs (0, 1), (1, 2), (2, 0) in turn converges to rounding level and keeps the attitude R of
// C = (I + E) R, E symmetric, to second order in E (a product of symmetric factors is not
// symmetric; a correction that rotated at first order, as one row corrected alone does, would
// leave C a quarter of the orthogonality errors, about 2e-4 here, away from R); and exact
// rotations stay as they are.
template <class T>
void check_row_pair_orthonormalization(std::uint64_t seed, double floor) {
  Rng rng(seed);
  const double kPi = 3.14159265358979323846;
  for (int n = 0; n < 50; ++n) {
    const DMat r = rotation(rng.uniform(1.0), rng.uniform(1.0), rng.uniform(1.0), rng.uniform(kPi));
    DMat i_plus_e{};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = i; j < 3; ++j) {
        i_plus_e[i][j] = 1e-3 * rng.uniform(1.0) + (i == j ? 1.0 : 0.0);
        i_plus_e[j][i] = i_plus_e[i][j];
      }
    }
    Mat3<T> c = from_dmat<T>(dmul(i_plus_e, r));
    const double eps0 = orthonormality_error(c);
    ASSERT_GT(eps0, 1e-4);
    for (int visit = 0; visit < 12; ++visit) {
      const auto pair = static_cast<std::size_t>(visit % 3);
      const std::size_t third = (pair + 2U) % 3U;
      const Mat3<T> before = c;
      sins::math::orthonormalize_row_pair(c, pair);
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(Num<T>::bits(c(third, k)), Num<T>::bits(before(third, k)))
            << "sample " << n << " pair " << pair;
      }
    }
    EXPECT_LE(orthonormality_error(c), floor) << "sample " << n;
    EXPECT_LE(max_abs_diff(c, r), 0.5 * eps0 * eps0 + 2.0 * floor) << "sample " << n;
  }
}

TYPED_TEST(LinalgTest, RowPairOrthonormalizationConvergesWithoutRotating) {
  using T = TypeParam;
  check_row_pair_orthonormalization<T>(12, this->tol(16.0));
  const Mat3<T> eye = sins::math::identity<T>();
  const T one = lit<T>("1");
  const T zero{};
  const Mat3<T> perm{{{zero, -one, zero}, {zero, zero, one}, {-one, zero, zero}}};
  for (std::size_t pair = 0; pair < 3; ++pair) {
    Mat3<T> c = eye;
    sins::math::orthonormalize_row_pair(c, pair);
    expect_same_bits(c, eye);
    c = perm;
    sins::math::orthonormalize_row_pair(c, pair);
    expect_same_bits(c, perm);
  }
}

TYPED_TEST(LinalgTest, OrthonormalizeStepLeavesExactRotationsUnchanged) {
  using T = TypeParam;
  const T one = lit<T>("1");
  const T zero{};
  const Mat3<T> eye = sins::math::identity<T>();
  expect_same_bits(sins::math::orthonormalize_step(eye), eye);
  // Every signed permutation matrix with determinant +1 or -1.
  const std::size_t perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                   {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  int checked = 0;
  for (const auto& p : perms) {
    for (unsigned signs = 0; signs < 8U; ++signs) {
      Mat3<T> c{{{zero, zero, zero}, {zero, zero, zero}, {zero, zero, zero}}};
      for (std::size_t i = 0; i < 3; ++i) {
        c.m[i][p[i]] = ((signs >> i) & 1U) != 0U ? -one : one;
      }
      expect_same_bits(sins::math::orthonormalize_step(c), c);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 48);
}

TYPED_TEST(LinalgTest, OrthonormalizeStepDoesNotChangeRotationError) {
  using T = TypeParam;
  // A pure rotation error is invisible to C C^T: rotating by a small angle and then
  // re-orthonormalising keeps the rotated matrix (to rounding), not the original one.
  Rng rng(11);
  for (int n = 0; n < 50; ++n) {
    const DMat r = rotation(rng.uniform(1.0), rng.uniform(1.0), rng.uniform(1.0), rng.uniform(3.0));
    const DMat small = rotation(rng.uniform(1.0), rng.uniform(1.0), rng.uniform(1.0), 1e-3);
    const DMat rotated = dmul(small, r);
    const Mat3<T> c = sins::math::orthonormalize_step(from_dmat<T>(rotated));
    EXPECT_LE(max_abs_diff(c, rotated), this->tol(8.0)) << "sample " << n;
    EXPECT_GT(max_abs_diff(c, r), 5e-4) << "sample " << n;
  }
}

}  // namespace

// The horizontal small rotation (no third component, used for the transport rate) gives the bits
// of the general one with a zero third component, for floating and fixed point.
namespace {

template <class D>
void check_horizontal_rotation_matches_general() {
  std::uint64_t state = 0x9E3779B97F4A7C15ULL;
  const auto uniform = [&state] {  // in [-1e-4, 1e-4]
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * 2e-4;
  };
  for (int i = 0; i < 1000; ++i) {
    D x{};
    D y{};
    if constexpr (std::is_floating_point_v<D>) {
      x = static_cast<D>(uniform());
      y = static_cast<D>(uniform());
    } else {
      x = sins::from_double<D>(uniform());
      y = sins::from_double<D>(uniform());
    }
    const sins::math::Mat3<D> general =
        sins::math::small_rotation_matrix<D>(sins::math::Vec3<D>{{x, y, D{}}});
    const sins::math::Mat3<D> horizontal = sins::math::small_horizontal_rotation_matrix<D>(x, y);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(general.m[r][c] == horizontal.m[r][c]) << i << " " << r << " " << c;
      }
    }
  }
}

TEST(Rotation, HorizontalSmallRotationMatchesTheGeneralOne) {
  check_horizontal_rotation_matches_general<double>();
  check_horizontal_rotation_matches_general<float>();
  check_horizontal_rotation_matches_general<sins::Fixed<std::int64_t, 60>>();
}

// The increment form is the matrix minus the identity: its off-diagonal elements have the same
// bits, and each diagonal element is the small quantity whose difference from 1 the matrix holds
// (exactly so, or within the rounding of 1 - q, half an ulp of 1).
template <class D>
void check_horizontal_rotation_increment() {
  std::uint64_t state = 0x9e3779b97f4a7c15ULL;
  const auto uniform = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * 2e-4;
  };
  using Bits = std::conditional_t<sizeof(D) == 8, std::uint64_t, std::uint32_t>;
  constexpr double half_ulp_of_one = std::numeric_limits<D>::epsilon() / 2.0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = static_cast<D>(uniform());
    const auto y = static_cast<D>(uniform());
    const Mat3<D> m = sins::math::small_horizontal_rotation_matrix<D>(x, y);
    const Mat3<D> inc = sins::math::small_horizontal_rotation_increment<D>(x, y);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        if (r != c) {
          EXPECT_EQ(std::bit_cast<Bits>(m.m[r][c]), std::bit_cast<Bits>(inc.m[r][c]))
              << i << " " << r << " " << c;
        } else {
          EXPECT_LT(inc.m[r][c], D{0}) << i << " " << r;
          EXPECT_NEAR(static_cast<double>(m.m[r][c]), 1.0 + static_cast<double>(inc.m[r][c]),
                      half_ulp_of_one)
              << i << " " << r;
        }
      }
    }
  }
}

TEST(Rotation, HorizontalSmallRotationIncrementIsTheMatrixMinusIdentity) {
  check_horizontal_rotation_increment<double>();
  check_horizontal_rotation_increment<float>();
}

// add_compensated: a million increments of 3e-8 (the per-step C_NE increment at 200 m/s) on 0.7
// stay within an ulp of the exact sum, where the plain sum in binary32 loses all of them (each is
// below half an ulp of 0.7) and in binary64 drifts coherently.
template <class T>
void check_compensated_sum(double plain_error_at_least) {
  constexpr int kSteps = 1'000'000;
  const auto increment = static_cast<T>(3e-8);
  T compensated = static_cast<T>(0.7);
  T residual{};
  T plain = compensated;
  for (int i = 0; i < kSteps; ++i) {
    sins::math::add_compensated(compensated, increment, residual);
    plain = plain + increment;
  }
  const double exact = static_cast<double>(static_cast<T>(0.7)) +
                       static_cast<double>(increment) * static_cast<double>(kSteps);
  const double ulp = static_cast<double>(std::numeric_limits<T>::epsilon());
  EXPECT_LE(std::abs(static_cast<double>(compensated) - exact), ulp);
  EXPECT_GE(std::abs(static_cast<double>(plain) - exact), plain_error_at_least);
}

// mul_with_feedback in fixed point: from a zero residual each element is the plain product's, and
// its residual is what the rounding dropped; the same product repeated sums, element by element,
// to within one LSB of n times the exact sum, where the plain products drift. In floating point it
// is the plain product, the residuals left alone.
TEST(ProductWithFeedback, CarriesEachElementsRounding) {
  __extension__ using I128 = __int128;
  Rng rng(11);
  const Mat3<Q4_60> a = random_mat<Q4_60>(rng, 1.0);
  const Mat3<Q4_60> b = random_mat<Q4_60>(rng, 1.0);
  const auto exact = [&](std::size_t i, std::size_t j) {
    I128 sum = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      sum += static_cast<I128>(a.m[i][k].raw()) * static_cast<I128>(b.m[k][j].raw());
    }
    return sum;
  };
  sins::math::ProductResidual residual{};
  const Mat3<Q4_60> first = sins::math::mul_with_feedback(a, b, residual);
  EXPECT_EQ(first, a * b);
  I128 drift[3][3]{};
  I128 plain_drift[3][3]{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      drift[i][j] = (static_cast<I128>(first.m[i][j].raw()) << 60) - exact(i, j);
      EXPECT_EQ(static_cast<I128>(residual.element[i][j].units), -drift[i][j]);
      plain_drift[i][j] = drift[i][j];
    }
  }
  const Mat3<Q4_60> plain = a * b;
  for (int n = 2; n <= 5000; ++n) {
    const Mat3<Q4_60> c = sins::math::mul_with_feedback(a, b, residual);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        drift[i][j] += (static_cast<I128>(c.m[i][j].raw()) << 60) - exact(i, j);
        plain_drift[i][j] += (static_cast<I128>(plain.m[i][j].raw()) << 60) - exact(i, j);
        ASSERT_LE(drift[i][j], static_cast<I128>(1) << 60) << n;
        ASSERT_GE(drift[i][j], -(static_cast<I128>(1) << 60)) << n;
      }
    }
  }
  int plain_drifted = 0;
  for (const auto& row : plain_drift) {
    for (const I128 d : row) {
      plain_drifted +=
          (d > (static_cast<I128>(10) << 60) || d < -(static_cast<I128>(10) << 60)) ? 1 : 0;
    }
  }
  EXPECT_GE(plain_drifted, 7);  // almost every plain element drifts by more than 10 LSB

  const Mat3<double> x = random_mat<double>(rng, 1.0);
  const Mat3<double> y = random_mat<double>(rng, 1.0);
  sins::math::ProductResidual untouched{};
  untouched.element[1][2].units = 42;
  EXPECT_EQ(sins::math::mul_with_feedback(x, y, untouched), x * y);
  EXPECT_EQ(untouched.element[1][2].units, 42);
}

TEST(CompensatedSum, CarriesTheRoundingOfSmallIncrements) {
  check_compensated_sum<float>(0.029);  // plain: 0.7 unchanged, 0.03 short
  check_compensated_sum<double>(1e-12);
}

}  // namespace
