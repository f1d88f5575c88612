// Scalar-generic helpers shared by every scalar type: abs, min, max and the sin/cos pair.
#pragma once

#include <concepts>

namespace sins::math {

// Result of sincos(): both values from one argument reduction.
template <class T>
struct SinCos {
  T sin;
  T cos;
};

// |x|. For a saturating fixed-point type, |min| saturates to max (see fixed.hpp).
template <class T>
[[nodiscard]] constexpr T abs(T x) {
  return x < T{} ? -x : x;
}

// Smaller of two values; returns `a` when they compare equal (so min(+0, -0) is +0).
template <class T>
[[nodiscard]] constexpr T min(T a, T b) {
  return b < a ? b : a;
}

// Larger of two values; returns `a` when they compare equal.
template <class T>
[[nodiscard]] constexpr T max(T a, T b) {
  return a < b ? b : a;
}

// sum += increment with the rounding error of the sum carried in `residual` to the next call
// (compensated summation, Kahan 1965; the error term is Dekker's 1971 Fast2Sum):
//   t = increment + residual,  s = sum + t,  residual = t - (s - sum),  sum = s.
// A quantity that changes by small steps, each below an ulp of its value or not far above it,
// otherwise loses or gains up to half an ulp per step, and with a steady increment always in the
// same direction. The residual is exact while |sum| >= |t| (the case it is for); otherwise it is
// approximate to within an ulp of t. Four operations, no branch.
template <std::floating_point T>
constexpr void add_compensated(T& sum, T increment, T& residual) {
  const T t = increment + residual;
  const T s = sum + t;
  residual = t - (s - sum);
  sum = s;
}

}  // namespace sins::math
