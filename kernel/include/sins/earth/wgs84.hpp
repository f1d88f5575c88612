// WGS-84 Earth model in the wander-azimuth frame, from the position matrix C_NE alone.
//
// With s = sin(phi) = C_NE[2][2], sin(delta) cos(phi) = C_NE[2][0] and cos(delta) cos(phi) =
// C_NE[2][1] (docs/seed-algorithm.md, "Earth model" and "State"), every quantity below is a
// polynomial in these three numbers and 1/sqrt(1 - e^2 s^2): no trigonometry and no division by
// cos(phi), so the model is finite at the poles.
//
// Radii are carried normalised by the semi-major axis a (rho = R/a, eta = H/a, all near 1 or small)
// so that a fixed-point preset holds them in its dimensionless format.
#pragma once

#include "sins/math/fixed_math.hpp"
#include "sins/math/float_math.hpp"
#include "sins/math/vec3.hpp"
#include "sins/scalar/traits.hpp"

namespace sins::earth {

// WGS-84 defining and derived constants, as decimal text rounded once into each type.
template <class T>
struct Wgs84 {
  // 1/a, a = 6378137 m.
  static constexpr T inv_a_per_m = lit<T>("1.56785594288739799725217567449554627001583691e-7");
  // e^2 = f (2 - f), f = 1/298.257223563.
  static constexpr T e2 = lit<T>("0.00669437999014131699613723354004478530600096560");
  static constexpr T one_minus_e2 = lit<T>("0.993305620009858683003862766459955214693999034");
  // 2 f.
  static constexpr T two_f = lit<T>("0.00670562132949496143969105723704111191146527236");
  // 1 + f + m with m = u^2 a^2 b / GM (normal gravity, height correction).
  static constexpr T one_plus_f_plus_m = lit<T>("1.00680259717158832602687302512359922596057429");
};

// Normal gravity on the ellipsoid and its series in height (Somigliana form, seed "Earth model").
template <class T>
struct Wgs84Gravity {
  static constexpr T gamma_e_mps2 = lit<T>("9.7803253359");
  static constexpr T k_somigliana = lit<T>("0.00193185265241");
};

// Earth rotation rate u = 7.292115e-5 rad/s.
template <class T>
inline constexpr T earth_rate_radps = lit<T>("7.292115e-5");

// Earth quantities at one navigation state, in N axes.
template <class P>
struct EarthAtState {
  math::Vec3<typename P::rate> omega_ie_n;  // Earth rate (seed eq. 5)
  math::Vec3<typename P::rate> omega_en_n;  // transport rate, vertical component 0 (seed eq. 7)
  typename P::accel gravity_mps2;           // normal gravity g (positive); g^N = (0, 0, -g)
};

// Transport-rate gains k_xi, k_eta, k_s (seed eq. 7) written without cos(phi) in a denominator:
// with k2 = 1/(R_N + H), k3 = 1/(M + H) and R_N - M = a e^2 cos^2(phi) / w^3 (w^2 = 1 - e^2 s^2),
//   k3 - k2 = D cos^2(phi),  D = a e^2 k2 k3 / w^3,
// so that k_xi = k2 + D C20^2, k_eta = k2 + D C21^2, k_s = -D C20 C21. They are carried
// multiplied by a (dimensionless, near 1), and the transport rate divides by a once at the end
// (divide_by_semi_major_axis).
template <class P>
struct TransportGains {
  typename P::dcm a_k_xi;
  typename P::dcm a_k_eta;
  typename P::dcm a_k_s;
};

// x / a, a = 6378137 m, rounded once into R. Fixed point carries 1/a as m 2^-23 with
// m = 2^23 / a = 1.3152... in the 60-bit format of P::dcm, so that the quotient keeps the full
// relative precision of its format: 1/a = 1.57e-7 itself in a Q1.62 word would have 40 significant
// bits (relative error 1.4e-12, which as a transport-rate error tilts the platform by 3e-14 rad in
// 10 minutes). Floating point: x times the rounded 1/a.
template <class P, class R, class X>
[[nodiscard]] constexpr R divide_by_semi_major_axis(X x) {
  if constexpr (is_fixed_v<R>) {
    using D = typename P::dcm;
    constexpr D m = lit<D>("1.3152128905352769938933578880478735405025009654073");
    return R::from_raw(sins::detail::mul_raw<sins::detail::WiderWide<X, D>,
                                             typename R::storage_type, typename R::overflow_policy>(
        x.raw(), m.raw(), X::frac_bits, D::frac_bits + 23, R::frac_bits));
  } else {
    return x * Wgs84<R>::inv_a_per_m;
  }
}

// The reciprocals the model needs: 1/w = R_N/a, a k2 = a/(R_N + H) and a k3 = a/(M + H).
//
// They change by about 1e-9 of their value per millisecond, so the step keeps them up to date by
// one Newton iteration per cycle from the previous cycle's values instead of dividing and taking a
// square root: multiplications only, the same instructions for every state, and the remaining
// error of an iteration is about 1.5 times the square of the relative change (1e-18 or less).
// Exact values (division and rsqrt) are computed once at initialisation.
//
// The struct also keeps the terms of the state they were computed for (s^2, H/a, 1/w^3), so that
// the Earth model that follows in the same step does not compute them again.
template <class P>
struct EarthReciprocals {
  typename P::dcm inv_w;   // 1 / sqrt(1 - e^2 s^2)
  typename P::dcm kappa2;  // a / (R_N + H)
  typename P::dcm kappa3;  // a / (M + H)
  typename P::dcm s2;      // sin^2(phi)
  typename P::dcm eta;     // H / a
  typename P::dcm inv_w3;  // 1 / w^3
};

namespace detail {

// w^2 = 1 - e^2 s^2 and eta = H/a.
template <class P>
struct EarthArguments {
  typename P::dcm s2;
  typename P::dcm w2;
  typename P::dcm eta;
};

template <class P>
[[nodiscard]] constexpr EarthArguments<P> earth_arguments(typename P::dcm s,
                                                          typename P::height h_m) {
  using D = typename P::dcm;
  const D s2 = s * s;
  return {s2, lit<D>("1") - Wgs84<D>::e2 * s2, divide_by_semi_major_axis<P, D>(h_m)};
}

}  // namespace detail

// Exact reciprocals at a state (initialisation only: uses rsqrt and division).
template <class P>
[[nodiscard]] constexpr EarthReciprocals<P> exact_reciprocals(typename P::dcm s,
                                                              typename P::height h_m) {
  using D = typename P::dcm;
  const auto arg = detail::earth_arguments<P>(s, h_m);
  const D one = lit<D>("1");
  const D inv_w = math::rsqrt(arg.w2);
  const D inv_w3 = (inv_w * inv_w) * inv_w;
  const D rho_m = Wgs84<D>::one_minus_e2 * inv_w3;
  return {inv_w, one / (inv_w + arg.eta), one / (rho_m + arg.eta), arg.s2, arg.eta, inv_w3};
}

// One Newton iteration of each reciprocal towards its value at the new state:
//   y <- y (3 - x y^2) / 2  for y = 1/sqrt(x),   y <- y (2 - x y)  for y = 1/x.
template <class P>
constexpr void track_reciprocals(EarthReciprocals<P>& r, typename P::dcm s,
                                 typename P::height h_m) {
  using D = typename P::dcm;
  const auto arg = detail::earth_arguments<P>(s, h_m);
  const D two = lit<D>("2");
  const D three = lit<D>("3");
  const D half = lit<D>("0.5");
  r.inv_w = (r.inv_w * (three - arg.w2 * (r.inv_w * r.inv_w))) * half;
  r.inv_w3 = (r.inv_w * r.inv_w) * r.inv_w;
  const D rho_m = Wgs84<D>::one_minus_e2 * r.inv_w3;
  r.kappa2 = r.kappa2 * (two - (r.inv_w + arg.eta) * r.kappa2);
  r.kappa3 = r.kappa3 * (two - (rho_m + arg.eta) * r.kappa3);
  r.s2 = arg.s2;
  r.eta = arg.eta;
}

// Evaluates the Earth model for position matrix row 2 (c20, c21, s = C_NE[2][0..2]), velocity V^N
// and the reciprocals (with s^2, H/a and 1/w^3) at that state.
template <class P>
[[nodiscard]] constexpr EarthAtState<P> earth_at_state(typename P::dcm c20, typename P::dcm c21,
                                                       typename P::dcm s,
                                                       const math::Vec3<typename P::vel>& v_n,
                                                       const EarthReciprocals<P>& r) {
  using D = typename P::dcm;
  using Rate = typename P::rate;
  using A = typename P::accel;
  using K = Wgs84<D>;

  const D one = lit<D>("1");
  const D d_gain = ((K::e2 * r.kappa2) * r.kappa3) * r.inv_w3;  // a D
  const TransportGains<P> gains{
      r.kappa2 + d_gain * (c20 * c20),
      r.kappa2 + d_gain * (c21 * c21),
      -(d_gain * (c20 * c21)),
  };

  EarthAtState<P> out{};
  const Rate u = earth_rate_radps<Rate>;
  out.omega_ie_n = {{sins::mul<Rate>(u, c20), sins::mul<Rate>(u, c21), sins::mul<Rate>(u, s)}};
  // seed eq. 7: omega_EN^N = (k_s V1 - k_eta V2, k_xi V1 - k_s V2, 0), as (a k V) / a
  using V = typename P::vel;
  const V a_omega_en_x =
      sins::difference_of_products<V>(gains.a_k_s, v_n.v[0], gains.a_k_eta, v_n.v[1]);
  const V a_omega_en_y =
      sins::difference_of_products<V>(gains.a_k_xi, v_n.v[0], gains.a_k_s, v_n.v[1]);
  out.omega_en_n = {{divide_by_semi_major_axis<P, Rate>(a_omega_en_x),
                     divide_by_semi_major_axis<P, Rate>(a_omega_en_y), Rate{}}};

  // g0 = gamma_e (1 + k s^2) / w;  g = g0 [1 - 2 eta (1 + f + m - 2 f s^2) + 3 eta^2]
  const D height_factor = (one - (lit<D>("2") * r.eta) * (K::one_plus_f_plus_m - K::two_f * r.s2)) +
                          (lit<D>("3") * r.eta) * r.eta;
  const D shape = ((one + Wgs84Gravity<D>::k_somigliana * r.s2) * r.inv_w) * height_factor;
  out.gravity_mps2 = sins::mul<A>(Wgs84Gravity<A>::gamma_e_mps2, shape);
  return out;
}

}  // namespace sins::earth
