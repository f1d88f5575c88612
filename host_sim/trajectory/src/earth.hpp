// WGS-84 geometry and normal gravity for the trajectory generator, written pole-safely in terms of
// the ellipsoid's unit normal n (ECEF) instead of latitude and longitude.
//
// The constants are the navigation kernel's own (kernel/include/sins/earth/wgs84.hpp), so that the
// inverse problem uses exactly the Earth model of the navigation it feeds.
#pragma once

#include <cmath>

#include "jet.hpp"
#include "sins/earth/wgs84.hpp"

namespace sins::sim::detail {

inline constexpr double kSemiMajorAxis_m = 6378137.0;
inline constexpr double kE2 = sins::earth::Wgs84<double>::e2;
inline constexpr double kOneMinusE2 = sins::earth::Wgs84<double>::one_minus_e2;
inline constexpr double kTwoF = sins::earth::Wgs84<double>::two_f;
inline constexpr double kOnePlusFPlusM = sins::earth::Wgs84<double>::one_plus_f_plus_m;
inline constexpr double kGammaE_mps2 = sins::earth::Wgs84Gravity<double>::gamma_e_mps2;
inline constexpr double kSomigliana = sins::earth::Wgs84Gravity<double>::k_somigliana;
inline constexpr double kEarthRate_radps = sins::earth::earth_rate_radps<double>;

// Footpoint on the ellipsoid with unit normal n: with w = sqrt(1 - e^2 n_z^2) and the prime
// vertical radius N = a / w,
//   r0(n) = N (n_x, n_y, (1 - e^2) n_z)
// (the usual geodetic-to-ECEF formula with cos(phi) cos(lambda) = n_x, ... ; no trigonometry).
template <class T>
Vec3<T> footpoint(const Vec3<T>& n) {
  using std::sqrt;
  const T prime_vertical = kSemiMajorAxis_m / sqrt(1.0 - kE2 * (n.z * n.z));
  return {prime_vertical * n.x, prime_vertical * n.y, (prime_vertical * kOneMinusE2) * n.z};
}

// The map from a rate of the unit normal (tangent vector dn) to the horizontal velocity of a
// point at height h above the footpoint: v_h = (d r0/dn + h) dn.
//
// Differentiating r0(n) along a tangent dn gives d r0 = N dn - c m (m . dn) with m = z - n_z n (the
// tangent projection of the polar axis, |m| = cos(phi)) and c = a e^2 / w^3; in the local
// North/East axes this is the familiar diag(M, N) with M - N = -c cos^2(phi). Written with m it has
// no division by cos(phi) and holds at the poles.
template <class T>
Vec3<T> horizontal_metric(const Vec3<T>& n, const T& h_m, const Vec3<T>& dn) {
  using std::sqrt;
  const T inv_w = 1.0 / sqrt(1.0 - kE2 * (n.z * n.z));
  const T prime_vertical = kSemiMajorAxis_m * inv_w;
  const T c = (kSemiMajorAxis_m * kE2) * (inv_w * inv_w * inv_w);
  const Vec3<T> m{-(n.z * n.x), -(n.z * n.y), 1.0 - n.z * n.z};
  const T m_dot = dot(m, dn);
  return (prime_vertical + h_m) * dn - (c * m_dot) * m;
}

// Inverse of horizontal_metric on the tangent plane (Sherman-Morrison on N + h - c m m^T):
//   dn = (v + c / (M + h) m (m . v)) / (N + h),  M = a (1 - e^2) / w^3.
inline Vec3<double> inverse_horizontal_metric(const Vec3<double>& n, double h_m,
                                              const Vec3<double>& v) {
  const double inv_w = 1.0 / std::sqrt(1.0 - kE2 * (n.z * n.z));
  const double inv_w3 = inv_w * inv_w * inv_w;
  const double prime_vertical = kSemiMajorAxis_m * inv_w;
  const double meridian = kSemiMajorAxis_m * kOneMinusE2 * inv_w3;
  const double c = kSemiMajorAxis_m * kE2 * inv_w3;
  const Vec3<double> m{-(n.z * n.x), -(n.z * n.y), 1.0 - n.z * n.z};
  const double gain = c / (meridian + h_m) * dot(m, v);
  return (1.0 / (prime_vertical + h_m)) * (v + gain * m);
}

// WGS-84 normal gravity magnitude, the kernel's series (seed "Earth model"), s = sin(phi):
//   g0 = gamma_e (1 + k s^2) / sqrt(1 - e^2 s^2)
//   g  = g0 [1 - 2 (H/a)(1 + f + m - 2 f s^2) + 3 (H/a)^2]
// It is gravitation plus the centrifugal acceleration of the Earth's rotation, directed along
// minus the ellipsoid normal (no deflection), as in the kernel (g^N = (0, 0, -g)).
inline double normal_gravity_mps2(double sin_lat, double h_m) {
  const double s2 = sin_lat * sin_lat;
  const double eta = h_m / kSemiMajorAxis_m;
  const double g0 = kGammaE_mps2 * (1.0 + kSomigliana * s2) / std::sqrt(1.0 - kE2 * s2);
  return g0 * ((1.0 - (2.0 * eta) * (kOnePlusFPlusM - kTwoF * s2)) + (3.0 * eta) * eta);
}

// Geodetic normal and height of an ECEF point, pole-safe.
//
// The footpoint r0 of p satisfies p = r0 + lambda grad(r0) with grad = (x/a^2, y/a^2, z/b^2). With
// mu = lambda / a^2 and beta2 = b^2/a^2 = 1 - e^2 that gives r0 = (p_x/(1+mu), p_y/(1+mu),
// p_z beta2/(beta2+mu)), and the ellipsoid equation becomes one equation in mu:
//   G(mu) = rho^2/(1+mu)^2 + z^2 beta2/(beta2+mu)^2 - 1 = 0   (rho, z in units of a),
// solved by Newton's method from mu0 (mu = h/N for a point at height h). Then
// n = normalize(p_x/(1+mu), p_y/(1+mu), p_z/(beta2+mu)) and h = (p - r0) . n.
// Nothing divides by rho, so the poles are ordinary points. Newton converges quadratically; from
// a start within a few hundred metres two iterations reach the rounding level (h to ~1e-9 m).
struct Geodetic {
  Vec3<double> n;
  double h_m = 0.0;
};
inline Geodetic geodetic_from_ecef(const Vec3<double>& p_m, double mu0) {
  const double beta2 = kOneMinusE2;
  const double rx = p_m.x / kSemiMajorAxis_m;
  const double ry = p_m.y / kSemiMajorAxis_m;
  const double rz = p_m.z / kSemiMajorAxis_m;
  const double rho2 = rx * rx + ry * ry;
  const double z2b = rz * rz * beta2;
  double mu = mu0;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double u1 = 1.0 / (1.0 + mu);
    const double u2 = 1.0 / (beta2 + mu);
    const double g = rho2 * u1 * u1 + z2b * u2 * u2 - 1.0;
    const double dg = -2.0 * (rho2 * u1 * u1 * u1 + z2b * u2 * u2 * u2);
    const double step = g / dg;
    mu -= step;
    if (std::abs(step) <= 1e-15) {  // |mu| ~ 1e-3: below this the step is rounding
      break;
    }
  }
  // p - r0 = mu v with v = (p_x/(1+mu), p_y/(1+mu), p_z/(beta2+mu)) along the normal: no
  // cancellation between p and r0.
  const Vec3<double> v{p_m.x / (1.0 + mu), p_m.y / (1.0 + mu), p_m.z / (beta2 + mu)};
  const double v_norm = norm(v);
  return {(1.0 / v_norm) * v, mu * v_norm};
}

// mu = h / N for a point at height h above the footpoint with normal n (start value above).
inline double geodetic_mu(const Vec3<double>& n, double h_m) {
  return h_m * std::sqrt(1.0 - kE2 * (n.z * n.z)) / kSemiMajorAxis_m;
}

}  // namespace sins::sim::detail
