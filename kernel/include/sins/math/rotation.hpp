// The direction-cosine matrix of a rotation vector (seed eq. 2, 9, 10; the Rodrigues formula):
//   exp(skew(phi)) = I + a skew(phi) + b skew(phi)^2,
//   a = sin|phi| / |phi|,  b = (1 - cos|phi|) / |phi|^2,  skew(phi)^2 = phi phi^T - |phi|^2 I.
// The coefficients take |phi|^2, so no square root is taken; both are fixed-degree polynomials
// (float_math.hpp, fixed_math.hpp), so the cost is the same for every rotation vector.
#pragma once

#include <type_traits>

#include "sins/math/fixed_math.hpp"
#include "sins/math/float_math.hpp"
#include "sins/math/mat3.hpp"
#include "sins/math/vec3.hpp"
#include "sins/scalar/traits.hpp"

namespace sins::math {

namespace detail {

// A rotation vector's components in D and their squares, each computed once.
template <class D>
struct RotationTerms {
  D x, y, z, xx, yy, zz;

  [[nodiscard]] constexpr D norm_sq() const { return (xx + yy) + zz; }
};

template <class D, class A>
[[nodiscard]] constexpr RotationTerms<D> rotation_terms(const Vec3<A>& phi) {
  const D x = scalar_cast<D>(phi.v[0]);
  const D y = scalar_cast<D>(phi.v[1]);
  const D z = scalar_cast<D>(phi.v[2]);
  return {x, y, z, x * x, y * y, z * z};
}

// I + a skew(phi) + b skew(phi)^2, with skew(phi)^2 = phi phi^T - |phi|^2 I written out element by
// element.
template <class D>
[[nodiscard]] constexpr Mat3<D> rodrigues(const RotationTerms<D>& t, D a, D b) {
  const D one = lit<D>("1");
  const D bxy = b * (t.x * t.y);
  const D bxz = b * (t.x * t.z);
  const D byz = b * (t.y * t.z);
  const D ax = a * t.x;
  const D ay = a * t.y;
  const D az = a * t.z;
  return {{{one - b * (t.yy + t.zz), bxy - az, bxz + ay},
           {bxy + az, one - b * (t.xx + t.zz), byz - ax},
           {bxz - ay, byz + ax, one - b * (t.xx + t.yy)}}};
}

}  // namespace detail

// exp(skew(phi)) in the matrix type D from a rotation vector phi (rad) in A. For fixed point the
// function is never inlined: its products are long, and inlined into the navigation step it made
// the q64 step 236 instructions longer on the Cortex-M4F than the call (cycle-cost firmware).
template <class D, class A>
requires std::is_floating_point_v<D>
[[nodiscard]] constexpr Mat3<D> rotation_matrix(const Vec3<A>& phi_rad) {
  const auto t = detail::rotation_terms<D>(phi_rad);
  const D phi_sq = t.norm_sq();
  return detail::rodrigues(t, sin_x_over_x(phi_sq), one_minus_cos_x_over_x_sq(phi_sq));
}

template <class D, class A>
requires(!std::is_floating_point_v<D>)
    [[nodiscard, gnu::noinline]] constexpr Mat3<D> rotation_matrix(const Vec3<A>& phi_rad) {
  const auto t = detail::rotation_terms<D>(phi_rad);
  const D phi_sq = t.norm_sq();
  return detail::rodrigues(t, sin_x_over_x(phi_sq), one_minus_cos_x_over_x_sq(phi_sq));
}

// exp(skew(phi)) for a small rotation, |phi| <= 1e-4 rad: the coefficients truncated after their
// phi^2 terms, a = 1 - phi^2/6 and b = 1/2 - phi^2/24. The first dropped terms, phi^4/120 and
// phi^4/720, are below 8.4e-19: under the rounding of every preset. Used for the navigation-frame
// rotations (omega_IN tau, omega_EN tau), which at 1 kHz stay below 1e-4 rad for any frame rate
// below 0.1 rad/s (the Earth rate is 7.3e-5 rad/s, the transport rate V/R of a 1000 m/s carrier
// 1.6e-4 rad/s).
template <class D, class A>
[[nodiscard]] constexpr Mat3<D> small_rotation_matrix(const Vec3<A>& phi_rad) {
  const auto t = detail::rotation_terms<D>(phi_rad);
  const D phi_sq = t.norm_sq();
  const D a = lit<D>("1") - phi_sq * lit<D>("0.1666666666666666666666666666666666667");
  const D b = lit<D>("0.5") - phi_sq * lit<D>("0.04166666666666666666666666666666666667");
  return detail::rodrigues(t, a, b);
}

// small_rotation_matrix for a rotation vector with no third component, (x, y, 0): the transport
// rate of the wander-azimuth frame has none (seed eq. 7). The same matrix without the products
// of the zero component:
//   [[1 - b y^2, b x y, a y], [b x y, 1 - b x^2, -a x], [-a y, a x, 1 - b (x^2 + y^2)]].
namespace detail {
// The terms both forms below share: x, y, their squares, phi^2 and the coefficients a, b.
template <class D>
struct HorizontalRotationTerms {
  D x, y, xx, yy, phi_sq, a, b;
};

template <class D, class A>
[[nodiscard, gnu::always_inline]] constexpr HorizontalRotationTerms<D> horizontal_rotation_terms(
    A phi_x_rad, A phi_y_rad) {
  const D x = scalar_cast<D>(phi_x_rad);
  const D y = scalar_cast<D>(phi_y_rad);
  const D xx = x * x;
  const D yy = y * y;
  const D phi_sq = xx + yy;
  const D a = lit<D>("1") - phi_sq * lit<D>("0.1666666666666666666666666666666666667");
  const D b = lit<D>("0.5") - phi_sq * lit<D>("0.04166666666666666666666666666666666667");
  return {x, y, xx, yy, phi_sq, a, b};
}
}  // namespace detail

template <class D, class A>
[[nodiscard]] constexpr Mat3<D> small_horizontal_rotation_matrix(A phi_x_rad, A phi_y_rad) {
  const auto t = detail::horizontal_rotation_terms<D>(phi_x_rad, phi_y_rad);
  const D one = lit<D>("1");
  const D bxy = t.b * (t.x * t.y);
  const D ax = t.a * t.x;
  const D ay = t.a * t.y;
  return {
      {{one - t.b * t.yy, bxy, ay}, {bxy, one - t.b * t.xx, -ax}, {-ay, ax, one - t.b * t.phi_sq}}};
}

// small_horizontal_rotation_matrix minus the identity, each diagonal element formed as the small
// quantity it is (-b y^2, not (1 - b y^2) - 1):
//   [[-b y^2, b x y, a y], [b x y, -b x^2, -a x], [-a y, a x, -b (x^2 + y^2)]].
// For an update C + C (exp(phi^) - I) whose sum keeps its rounding (add_compensated).
template <class D, class A>
[[nodiscard]] constexpr Mat3<D> small_horizontal_rotation_increment(A phi_x_rad, A phi_y_rad) {
  const auto t = detail::horizontal_rotation_terms<D>(phi_x_rad, phi_y_rad);
  const D bxy = t.b * (t.x * t.y);
  const D ax = t.a * t.x;
  const D ay = t.a * t.y;
  return {{{-(t.b * t.yy), bxy, ay}, {bxy, -(t.b * t.xx), -ax}, {-ay, ax, -(t.b * t.phi_sq)}}};
}

}  // namespace sins::math
