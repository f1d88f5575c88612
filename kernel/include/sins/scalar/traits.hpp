// One concept for every scalar the kernel is instantiated with: float, double and sins::Fixed.
//
// Kernel code is written once against `sins::Scalar T` and gets its constants from decimal text,
// rounded once at compile time into T (decimal.hpp):
//   constexpr T half = sins::lit<T>("0.5");
//   constexpr T omega_earth = sins::lit<T>("7.292115e-5");
#pragma once

#include <concepts>
#include <cstdint>

#include "sins/scalar/decimal.hpp"
#include "sins/scalar/fixed.hpp"

namespace sins {

template <class T>
struct scalar_traits;

template <>
struct scalar_traits<float> {
  static constexpr bool is_fixed = false;
  static consteval float from_decimal(const char* text) {
    return detail::round_to_binary_float<float, 24>(detail::DecimalNumber(text));
  }
  static constexpr float from_int(std::int32_t v) { return static_cast<float>(v); }
};

template <>
struct scalar_traits<double> {
  static constexpr bool is_fixed = false;
  static consteval double from_decimal(const char* text) {
    return detail::round_to_binary_float<double, 53>(detail::DecimalNumber(text));
  }
  static constexpr double from_int(std::int32_t v) { return static_cast<double>(v); }
};

template <class S, int F, class O>
struct scalar_traits<Fixed<S, F, O>> {
  static constexpr bool is_fixed = true;
  static consteval Fixed<S, F, O> from_decimal(const char* text) {
    return Fixed<S, F, O>::from_decimal(text);
  }
  static constexpr Fixed<S, F, O> from_int(std::int32_t v) { return Fixed<S, F, O>::from_int(v); }
};

// A type the kernel can compute in: ordered, closed under + - * / and negation, with decimal
// constants. Value-initialisation gives zero.
template <class T>
concept Scalar = std::regular<T> && std::totally_ordered<T> && requires(T a, T b) {
  { a + b } -> std::same_as<T>;
  { a - b } -> std::same_as<T>;
  { a* b } -> std::same_as<T>;
  { a / b } -> std::same_as<T>;
  { -a } -> std::same_as<T>;
  { scalar_traits<T>::is_fixed } -> std::convertible_to<bool>;
  { scalar_traits<T>::from_int(std::int32_t{1}) } -> std::same_as<T>;
};

// The decimal constant `text` rounded once to nearest even into T, at compile time.
template <Scalar T>
[[nodiscard]] consteval T lit(const char* text) {
  return scalar_traits<T>::from_decimal(text);
}

// An integer in T (runtime; overflow follows T's policy for fixed point).
template <Scalar T>
[[nodiscard]] constexpr T from_int(std::int32_t value) {
  return scalar_traits<T>::from_int(value);
}

// Constants, correctly rounded into T. A fixed-point format too narrow for a constant fails to
// compile where the constant is used.
template <Scalar T>
inline constexpr T pi_v = lit<T>("3.14159265358979323846264338327950288419716939937510582");
template <Scalar T>
inline constexpr T half_pi_v = lit<T>("1.57079632679489661923132169163975144209858469968755291");
template <Scalar T>
inline constexpr T two_pi_v = lit<T>("6.28318530717958647692528676655900576839433879875021164");

}  // namespace sins

namespace sins {

// Typed arithmetic for code written once for all presets. A fixed-point preset gives each quantity
// family its own format, so a product names its result format: mul<Velocity>(accel, dt). For
// floating point the families share one type and these are the plain operations.
template <class R, class A, class B>
requires std::floating_point<R> && std::same_as<A, R> && std::same_as<B, R>
[[nodiscard]] constexpr R mul(A a, B b) {
  return a * b;
}

template <class R, class A, class B>
requires std::floating_point<R> && std::same_as<A, R> && std::same_as<B, R>
[[nodiscard]] constexpr R div(A a, B b) {
  return a / b;
}

// a * b with error feedback (fixed point: mul_with_feedback in fixed.hpp). Floating point rounds
// relative to the value, so a repeated product does not drift by whole LSBs; it keeps the plain
// product and leaves the residual alone, so that the float presets stay bit for bit as written.
template <class R, class A, class B>
requires std::floating_point<R> && std::same_as<A, R> && std::same_as<B, R>
[[nodiscard]] constexpr R mul_with_feedback(A a, B b, RoundingResidual& /*residual*/) {
  return a * b;
}

// (a0 b0 + a1 b1) + a2 b2 in R. Floating point: each product rounded, summed in that order.
// Fixed point: the exact sum rounded once (fixed_dot3). Both are deterministic; the fixed-point
// form is also the more accurate and the cheaper one.
template <class R, class A, class B>
[[nodiscard]] constexpr R sum_of_products(A a0, B b0, A a1, B b1, A a2, B b2) {
  if constexpr (is_fixed_v<R> && is_fixed_v<A> && is_fixed_v<B>) {
    if constexpr (A::frac_bits + B::frac_bits - R::frac_bits >= 2) {
      return fixed_dot3<R>(a0, b0, a1, b1, a2, b2);
    } else {
      return (mul<R>(a0, b0) + mul<R>(a1, b1)) + mul<R>(a2, b2);
    }
  } else {
    return (mul<R>(a0, b0) + mul<R>(a1, b1)) + mul<R>(a2, b2);
  }
}

// (a0 b0 + a1 b1) + a2 b2 in R with error feedback (fixed point: fixed_dot3_with_feedback in
// fixed.hpp). Floating point: sum_of_products as written, the residual left alone, for the reason
// mul_with_feedback gives.
template <class R, class A, class B>
[[nodiscard]] constexpr R sum_of_products_with_feedback(A a0, B b0, A a1, B b1, A a2, B b2,
                                                        RoundingResidual& residual) {
  if constexpr (is_fixed_v<R>) {
    return fixed_dot3_with_feedback<R>(a0, b0, a1, b1, a2, b2, residual);
  } else {
    (void)residual;
    return sum_of_products<R>(a0, b0, a1, b1, a2, b2);
  }
}

// a b - c d in R: rounded products for floating point, one rounding for fixed point.
template <class R, class A, class B>
[[nodiscard]] constexpr R difference_of_products(A a, B b, A c, B d) {
  if constexpr (is_fixed_v<R> && is_fixed_v<A> && is_fixed_v<B>) {
    if constexpr (A::frac_bits + B::frac_bits - R::frac_bits >= 2) {
      return fixed_difference_of_products<R>(a, b, c, d);
    } else {
      return mul<R>(a, b) - mul<R>(c, d);
    }
  } else {
    return mul<R>(a, b) - mul<R>(c, d);
  }
}

// x in the scalar type R: fixed_cast between fixed formats, identity for floating point.
template <class R, class X>
[[nodiscard]] constexpr R scalar_cast(X x) {
  if constexpr (std::same_as<R, X>) {
    return x;
  } else {
    static_assert(is_fixed_v<R> && is_fixed_v<X>,
                  "scalar_cast converts between fixed formats only");
    return fixed_cast<R>(x);
  }
}

}  // namespace sins
