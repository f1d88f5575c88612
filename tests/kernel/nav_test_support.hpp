// Host-side support for the navigation tests: closed-form truth in double precision written with
// <cmath> (independent of the kernel's math), conversions into each preset, and error measures.
#pragma once

#include <cmath>
#include <cstdint>

#include "sins/math/mat3.hpp"
#include "sins/math/vec3.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"
#include "sins/nav/state.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins_test/scalars.hpp"

namespace sins::test {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;

// WGS-84, written out independently of kernel/include/sins/earth/wgs84.hpp.
struct Earth {
  static constexpr double a = 6378137.0;
  static constexpr double f = 1.0 / 298.257223563;
  static constexpr double e2 = f * (2.0 - f);
  static constexpr double u = 7.292115e-5;
  static constexpr double gm = 3.986004418e14;

  static double meridian_radius(double lat) {
    const double s = std::sin(lat);
    const double w2 = 1.0 - e2 * s * s;
    return a * (1.0 - e2) / (w2 * std::sqrt(w2));
  }
  static double normal_radius(double lat) {
    const double s = std::sin(lat);
    return a / std::sqrt(1.0 - e2 * s * s);
  }
  // Normal gravity with the second-order height series of docs/seed-algorithm.md.
  static double gravity(double lat, double h) {
    const double s = std::sin(lat);
    const double b = a * (1.0 - f);
    const double m = u * u * a * a * b / gm;
    const double g0 = 9.7803253359 * (1.0 + 0.00193185265241 * s * s) / std::sqrt(1.0 - e2 * s * s);
    return g0 * (1.0 - 2.0 * h / a * (1.0 + f + m - 2.0 * f * s * s) + 3.0 * h * h / (a * a));
  }
};

template <class T>
math::Vec3<T> vec_from_host(const math::Vec3<double>& v) {
  return {{from_host<T>(v.v[0]), from_host<T>(v.v[1]), from_host<T>(v.v[2])}};
}

template <class T>
math::Mat3<double> mat_to_host(const math::Mat3<T>& m) {
  math::Mat3<double> r{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = to_host(m.m[i][j]);
    }
  }
  return r;
}

// Geographic truth at one time.
struct Truth {
  double lat_rad;
  double lon_rad;
  double h_m;
  double v_east_mps;
  double v_north_mps;
  double v_up_mps;
  double heading_rad;
  double pitch_rad;
  double roll_rad;
};

// C_BG (body to ENU) of heading, pitch, roll, by elementary rotations in double.
inline math::Mat3<double> body_to_enu(double heading, double pitch, double roll) {
  const double sp = std::sin(heading), cp = std::cos(heading);
  const double st = std::sin(pitch), ct = std::cos(pitch);
  const double sg = std::sin(roll), cg = std::cos(roll);
  const math::Vec3<double> x{{ct * sp, ct * cp, st}};
  const math::Vec3<double> up{{-st * sp, -st * cp, ct}};
  const math::Vec3<double> right{{cp, -sp, 0.0}};
  const math::Vec3<double> y = cg * up + sg * right;
  const math::Vec3<double> z = cg * right - sg * up;
  return {{{x.v[0], y.v[0], z.v[0]}, {x.v[1], y.v[1], z.v[1]}, {x.v[2], y.v[2], z.v[2]}}};
}

// Errors of a navigated state against truth.
struct NavErrors {
  double horizontal_m;
  double height_m;
  double velocity_mps;
  double attitude_rad;  // angle of the rotation between navigated and true C_BG
};

template <class P>
NavErrors nav_errors(const nav::NavState<P>& state, const Truth& truth,
                     const math::Mat3<double>& c_bg_true) {
  const auto out = nav::outputs<P>(state);
  NavErrors e{};
  const double lat = to_host(out.lat_rad);
  const double dlat = lat - truth.lat_rad;
  double dlon = to_host(out.lon_rad) - truth.lon_rad;
  dlon = std::remainder(dlon, 2.0 * kPi);
  const double north = dlat * (Earth::meridian_radius(truth.lat_rad) + truth.h_m);
  const double east =
      dlon * std::cos(truth.lat_rad) * (Earth::normal_radius(truth.lat_rad) + truth.h_m);
  e.horizontal_m = std::hypot(north, east);
  e.height_m = std::abs(to_host(out.h_m) - truth.h_m);
  e.velocity_mps = std::sqrt(std::pow(to_host(out.v_east_mps) - truth.v_east_mps, 2) +
                             std::pow(to_host(out.v_north_mps) - truth.v_north_mps, 2) +
                             std::pow(to_host(out.v_up_mps) - truth.v_up_mps, 2));
  // Navigated C_BG = C_NG(delta) C_BN, compared with the true C_BG through the skew part of
  // R = C_true^T C_nav: |vee(R - R^T)| / 2 = sin(angle).
  const double d = to_host(out.wander_rad);
  const math::Mat3<double> c_ng{
      {{std::cos(d), -std::sin(d), 0.0}, {std::sin(d), std::cos(d), 0.0}, {0.0, 0.0, 1.0}}};
  const math::Mat3<double> c_bg_nav = c_ng * mat_to_host(state.c_bn);
  const math::Mat3<double> r = math::transpose_mul(c_bg_true, c_bg_nav);
  const double sx = 0.5 * (r.m[2][1] - r.m[1][2]);
  const double sy = 0.5 * (r.m[0][2] - r.m[2][0]);
  const double sz = 0.5 * (r.m[1][0] - r.m[0][1]);
  e.attitude_rad = std::asin(std::min(1.0, std::sqrt(sx * sx + sy * sy + sz * sz)));
  return e;
}

template <class P>
NavErrors nav_errors(const nav::NavState<P>& state, const Truth& truth) {
  return nav_errors(state, truth, body_to_enu(truth.heading_rad, truth.pitch_rad, truth.roll_rad));
}

template <class P>
nav::InitialConditions<P> initial_conditions(const Truth& t, double wander_rad) {
  using A = typename P::angle;
  using V = typename P::vel;
  return {from_host<A>(t.lat_rad),    from_host<A>(t.lon_rad),
          from_host<A>(wander_rad),   from_host<typename P::height>(t.h_m),
          from_host<V>(t.v_east_mps), from_host<V>(t.v_north_mps),
          from_host<V>(t.v_up_mps),   from_host<A>(t.heading_rad),
          from_host<A>(t.pitch_rad),  from_host<A>(t.roll_rad)};
}

// Exact IMU signals and truth for a carrier at constant ENU velocity (v_east, v_north = 0,
// v_up = 0) and constant attitude relative to ENU, at constant latitude and height: the carrier
// follows a parallel, lon(t) = lon0 + lon_rate t with lon_rate = v_east / ((R_N + H) cos lat).
// In ENU, omega_EG = (0, lon_rate cos lat, lon_rate sin lat), and with dV/dt|_G = 0 the specific
// force is f = (2 omega_IE + omega_EG) x V - g^G. The wander frame turns against ENU at
// d(delta)/dt = -lon_rate sin lat (free azimuth: omega_EN has no vertical component).
class ParallelFlight {
 public:
  ParallelFlight(double lat, double lon, double h, double v_east, double heading, double pitch,
                 double roll)
      : lat_(lat),
        lon_(lon),
        h_(h),
        v_east_(v_east),
        heading_(heading),
        pitch_(pitch),
        roll_(roll) {
    lon_rate_ = v_east_ / ((Earth::normal_radius(lat_) + h_) * std::cos(lat_));
    const math::Vec3<double> w_ie{{0.0, Earth::u * std::cos(lat_), Earth::u * std::sin(lat_)}};
    const math::Vec3<double> w_eg{{0.0, lon_rate_ * std::cos(lat_), lon_rate_ * std::sin(lat_)}};
    const math::Mat3<double> c_bg = body_to_enu(heading_, pitch_, roll_);
    const math::Vec3<double> v{{v_east_, 0.0, 0.0}};
    const math::Vec3<double> g{{0.0, 0.0, -Earth::gravity(lat_, h_)}};
    // Body rate: omega_IB = omega_IG (constant attitude in G).
    omega_ib_b_ = math::transpose_mul(c_bg, w_ie + w_eg);
    f_b_ = math::transpose_mul(c_bg, math::cross((w_ie + w_ie) + w_eg, v) - g);
  }

  Truth truth(double t) const {
    return {lat_, lon_ + lon_rate_ * t, h_, v_east_, 0.0, 0.0, heading_, pitch_, roll_};
  }
  double wander_at(double t, double wander0) const {
    return wander0 - lon_rate_ * std::sin(lat_) * t;
  }
  const math::Vec3<double>& omega_ib_b() const { return omega_ib_b_; }
  const math::Vec3<double>& f_b() const { return f_b_; }

 private:
  double lat_, lon_, h_, v_east_, heading_, pitch_, roll_;
  double lon_rate_ = 0.0;
  math::Vec3<double> omega_ib_b_{};
  math::Vec3<double> f_b_{};
};

// Classical coning (docs/reference-formulas.md) of half-angle alpha at angular frequency Omega,
// superposed on a base attitude of a carrier standing still on the Earth:
//   C_BG(t) = C_BG0 R(q(t)),  q(t) = [cos(a/2), 0, sin(a/2) cos(Omega t), sin(a/2) sin(Omega t)],
//   omega_cone^B = (-2 Omega sin^2(a/2), -Omega sin(a) sin(Omega t), Omega sin(a) cos(Omega t)),
// and omega_IB^B = omega_cone^B + C_BG^T omega_IE^G, f^B = C_BG^T (0, 0, g). The coning increment
// is in closed form; the Earth-rate and specific-force increments come from 4-node Gauss-Legendre
// quadrature over each interval (the integrands are smooth over 1 ms: error below 1e-17).
class ConingOnEarth {
 public:
  ConingOnEarth(double lat, double lon, double h, double heading, double half_angle,
                double omega_radps)
      : lat_(lat), lon_(lon), h_(h), heading_(heading), alpha_(half_angle), omega_(omega_radps) {
    c_bg0_ = body_to_enu(heading_, 0.0, 0.0);
    w_ie_g_ = {{0.0, Earth::u * std::cos(lat_), Earth::u * std::sin(lat_)}};
    g_ = Earth::gravity(lat_, h_);
  }

  math::Mat3<double> c_bg(double t) const {
    const double ha = 0.5 * alpha_;
    const double q0 = std::cos(ha);
    const double q2 = std::sin(ha) * std::cos(omega_ * t);
    const double q3 = std::sin(ha) * std::sin(omega_ * t);
    // Rotation matrix of the unit quaternion (q0, 0, q2, q3).
    const math::Mat3<double> r{{{1.0 - 2.0 * (q2 * q2 + q3 * q3), -2.0 * q0 * q3, 2.0 * q0 * q2},
                                {2.0 * q0 * q3, 1.0 - 2.0 * q3 * q3, 2.0 * q2 * q3},
                                {-2.0 * q0 * q2, 2.0 * q2 * q3, 1.0 - 2.0 * q2 * q2}}};
    return c_bg0_ * r;
  }

  math::Vec3<double> omega_ib_b(double t) const {
    const double s = std::sin(0.5 * alpha_);
    const math::Vec3<double> cone{{-2.0 * omega_ * s * s,
                                   -omega_ * std::sin(alpha_) * std::sin(omega_ * t),
                                   omega_ * std::sin(alpha_) * std::cos(omega_ * t)}};
    return cone + math::transpose_mul(c_bg(t), w_ie_g_);
  }

  math::Vec3<double> f_b(double t) const {
    return math::transpose_mul(c_bg(t), math::Vec3<double>{{0.0, 0.0, g_}});
  }

  // Exact angle and velocity increments over (t0, t0 + h].
  void increments(double t0, double h, math::Vec3<double>* dtheta, math::Vec3<double>* dv) const {
    const double s = std::sin(0.5 * alpha_);
    const double mid = omega_ * (t0 + 0.5 * h);
    const double chord = 2.0 * std::sin(alpha_) * std::sin(0.5 * omega_ * h);
    *dtheta = {{-2.0 * omega_ * h * s * s, -chord * std::sin(mid), chord * std::cos(mid)}};
    // Gauss-Legendre, 4 nodes on [-1, 1].
    constexpr double kNode[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                 0.8611363115940526};
    constexpr double kWeight[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                   0.3478548451374538};
    math::Vec3<double> earth{};
    math::Vec3<double> force{};
    for (int k = 0; k < 4; ++k) {
      const double t = t0 + 0.5 * h * (1.0 + kNode[k]);
      const double w = 0.5 * h * kWeight[k];
      earth = earth + w * math::transpose_mul(c_bg(t), w_ie_g_);
      force = force + w * f_b(t);
    }
    *dtheta = *dtheta + earth;
    *dv = force;
  }

  Truth truth() const { return {lat_, lon_, h_, 0.0, 0.0, 0.0, heading_, 0.0, 0.0}; }

 private:
  double lat_, lon_, h_, heading_, alpha_, omega_;
  math::Mat3<double> c_bg0_{};
  math::Vec3<double> w_ie_g_{};
  double g_ = 0.0;
};

}  // namespace sins::test
