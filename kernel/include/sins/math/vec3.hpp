// Three-component vectors for every kernel scalar (float, double, sins::Fixed).
//
// Vec3<T> is a public aggregate of three T: trivially copyable when T is, no constructors, no heap,
// no virtual functions, usable in constant expressions. Vec3<double>{{1.0, 2.0, 3.0}} builds one;
// Vec3<T>{} is the zero vector.
//
// Evaluation order is part of the interface, so that a result has the same bits on every
// compiler (the kernel is built with -ffp-contract=off, so nothing is fused):
//   element-wise ops   each component on its own: one rounding per component;
//   dot(a, b)          (a0*b0 + a1*b1) + a2*b2, via detail::sum_of_products;
//   cross(a, b)        c0 = a1*b2 - a2*b1, c1 = a2*b0 - a0*b2, c2 = a0*b1 - a1*b0.
// For fixed point, every such sum of products is computed exactly and rounded once.
// Every three-term product sum in mat3.hpp goes through the same detail::sum_of_products, so a
// matrix-vector product and a dot product of the same numbers round identically.
#pragma once

#include <cstddef>

#include "sins/scalar/traits.hpp"

namespace sins::math {

template <Scalar T>
struct Vec3 {
  using value_type = T;

  T v[3];

  // Component i (0, 1 or 2); no range check.
  [[nodiscard]] constexpr T& operator[](std::size_t i) { return v[i]; }
  [[nodiscard]] constexpr const T& operator[](std::size_t i) const { return v[i]; }
};

namespace detail {

// (p0*q0 + p1*q1) + p2*q2: the one three-term product sum of the kernel's linear algebra.
// For fixed point the exact sum is rounded once instead (sins::sum_of_products, traits.hpp).
template <Scalar T>
[[nodiscard]] constexpr T sum_of_products(T p0, T q0, T p1, T q1, T p2, T q2) {
  return sins::sum_of_products<T>(p0, q0, p1, q1, p2, q2);
}

// Half the three-term product sum. Floating point: the rounded sum times 1/2 (exact). Fixed point:
// the exact sum rounded once into a format with one fraction bit fewer, read back with the same
// raw value: round(sum * 2^(F-1)) * 2^-F, one rounding of sum/2 (instead of rounding the sum and
// then its half).
template <Scalar T>
[[nodiscard]] constexpr T half_sum_of_products(T p0, T q0, T p1, T q1, T p2, T q2) {
  if constexpr (is_fixed_v<T>) {
    using Wider = Fixed<typename T::storage_type, T::frac_bits - 1, typename T::overflow_policy>;
    return T::from_raw(sins::sum_of_products<Wider>(p0, q0, p1, q1, p2, q2).raw());
  } else {
    return sins::sum_of_products<T>(p0, q0, p1, q1, p2, q2) * lit<T>("0.5");
  }
}

}  // namespace detail

// a == b: every component compares equal (so +0 == -0, NaN != NaN for floating point).
template <Scalar T>
[[nodiscard]] constexpr bool operator==(const Vec3<T>& a, const Vec3<T>& b) {
  return a.v[0] == b.v[0] && a.v[1] == b.v[1] && a.v[2] == b.v[2];
}

// a + b, component-wise.
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2]}};
}

// a - b, component-wise.
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]}};
}

// -a, component-wise (exact; a saturating fixed-point min() becomes max()).
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> operator-(const Vec3<T>& a) {
  return {{-a.v[0], -a.v[1], -a.v[2]}};
}

// s * a: each component s * a_i, rounded once.
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> operator*(T s, const Vec3<T>& a) {
  return {{s * a.v[0], s * a.v[1], s * a.v[2]}};
}

// a * s, the same products as s * a.
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> operator*(const Vec3<T>& a, T s) {
  return s * a;
}

// a . b = (a0*b0 + a1*b1) + a2*b2.
template <Scalar T>
[[nodiscard]] constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return detail::sum_of_products(a.v[0], b.v[0], a.v[1], b.v[1], a.v[2], b.v[2]);
}

// a x b = (a1*b2 - a2*b1, a2*b0 - a0*b2, a0*b1 - a1*b0), right-handed.
//
// skew(a) * b (mat3.hpp) evaluates (0*b0 + (-a2)*b1) + a1*b2 for component 0, and likewise for the
// others. For floating point, multiplication rounds symmetrically in sign, so (-a2)*b1 ==
// -(a2*b1); adding the exact zero 0*b0 changes nothing, and x + (-y) is x - y. For fixed point
// both round the same exact value once (sins::sum_of_products, sins::difference_of_products).
// Hence skew(a) * b has the same bits as cross(a, b) for fixed point (unless -a_i saturates), and
// for floating point whenever the inputs are finite and the component is not zero (a zero
// component may differ in the sign of the zero).
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {{sins::difference_of_products<T>(a.v[1], b.v[2], a.v[2], b.v[1]),
           sins::difference_of_products<T>(a.v[2], b.v[0], a.v[0], b.v[2]),
           sins::difference_of_products<T>(a.v[0], b.v[1], a.v[1], b.v[0])}};
}

// |a|^2 = a . a.
template <Scalar T>
[[nodiscard]] constexpr T norm_sq(const Vec3<T>& a) {
  return dot(a, a);
}

}  // namespace sins::math
