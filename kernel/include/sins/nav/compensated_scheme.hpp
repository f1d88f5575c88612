// Coning- and sculling-compensated body-motion schemes (Savage, "Strapdown Inertial Navigation
// Integration Algorithm Design", J. Guidance Control Dyn. 21(1) and 21(2), 1998; the "one sample
// plus previous" forms).
//
// CompensatedIncrements takes increment samples (dtheta, dv over each interval):
//   phi_IB  = dtheta_m + 1/12 dtheta_{m-1} x dtheta_m                         (coning)
//   dv_sf^B = dv_m + 1/2 dtheta_m x dv_m                                      (rotation)
//           + 1/12 (dtheta_{m-1} x dv_m + dv_{m-1} x dtheta_m)                (sculling)
//   dV_BN   = (I + 1/2 phi_IN^) C_BN,m-1 dv_sf^B    (the N frame turns by phi_IN over the step)
//
// CompensatedRates takes the seed's rate samples. The trapezoid rule plus a tau^2/12 omega x omega
// term removes only half of the trapezoid's coning error. Instead, the body rate and specific force
// on (t_{m-1}, t_m] are taken as the quadratics through the last three samples,
//   omega(t) = a + b t + c t^2 (t from t_{m-1}),  a = omega_{m-1},
//   b = (omega_m - omega_{m-2}) / (2 tau),  c = (omega_m - 2 omega_{m-1} + omega_{m-2}) / (2
//   tau^2),
// (f(t) = p + q t + r t^2 likewise), and the second-order Bortz and velocity integrals are taken
// exactly for them (docs/reference-formulas.md). With A = a tau, B = b tau^2, C = c tau^3 and
// P, Q, R the same for f:
//   theta   = tau/12 (5 omega_m + 8 omega_{m-1} - omega_{m-2})     (the rebuilt increment)
//   phi_IB  = theta + (A x B + A x C) / 12 + (B x C) / 60
//   dv_sf^B = dv + 1/2 theta x dv + (A x Q - B x P + A x R - C x P) / 12 + (B x R - C x Q) / 60
// On the first step, without primed samples, the missing older samples are taken equal to the
// newest one.
#pragma once

#include "sins/math/mat3.hpp"
#include "sins/math/mixed.hpp"
#include "sins/math/vec3.hpp"
#include "sins/nav/navigator.hpp"
#include "sins/scalar/traits.hpp"

namespace sins::nav {

template <class P>
class CompensatedIncrements {
 public:
  using sample_type = IncrementSample<P>;

  constexpr void reset(typename P::time /*tau_s*/) { has_previous_ = false; }

  // The increment over (t_{-1}, t_0], before the first step.
  constexpr void prime(const sample_type& s, const math::Mat3<typename P::dcm>& /*c_bn*/) {
    previous_ = s;
    has_previous_ = true;
  }

  // phi_IB = dtheta_m + 1/12 dtheta_{m-1} x dtheta_m
  constexpr math::Vec3<typename P::angle> rotation_vector(
      const sample_type& s, const math::Mat3<typename P::dcm>& c_bn_prev) {
    using Ang = typename P::angle;
    if (!has_previous_) {
      prime(s, c_bn_prev);  // the first-step rule: no coning or sculling term on the first step
    }
    const math::Vec3<Ang> coning = math::cross_as<Ang>(previous_.dtheta_b_rad, s.dtheta_b_rad);
    return s.dtheta_b_rad + math::scale_as<Ang>(coning, one_twelfth<typename P::dcm>());
  }

  // dV_BN = (I + 1/2 phi_IN^) C_BN,m-1 (dv + 1/2 dtheta x dv + 1/12 (dtheta' x dv + dv' x dtheta))
  constexpr math::Vec3<typename P::vel> velocity_increment(
      const sample_type& s, const math::Mat3<typename P::dcm>& c_bn_prev,
      const math::Mat3<typename P::dcm>& /*c_bn*/, const math::Vec3<typename P::angle>& phi_in) {
    using V = typename P::vel;
    using D = typename P::dcm;
    const math::Vec3<V> rotation = math::cross_as<V>(s.dtheta_b_rad, s.dv_b_mps);
    const math::Vec3<V> sculling = math::cross_as<V>(previous_.dtheta_b_rad, s.dv_b_mps) +
                                   math::cross_as<V>(previous_.dv_b_mps, s.dtheta_b_rad);
    const math::Vec3<V> dv_sf_b = (s.dv_b_mps + math::scale_as<V>(rotation, lit<D>("0.5"))) +
                                  math::scale_as<V>(sculling, one_twelfth<D>());
    const math::Vec3<V> dv_n = math::mat_vec<V>(c_bn_prev, dv_sf_b);
    return dv_n + math::scale_as<V>(math::cross_as<V>(phi_in, dv_n), lit<D>("0.5"));
  }

  constexpr void advance(const sample_type& s) { previous_ = s; }

 private:
  template <class D>
  static constexpr D one_twelfth() {
    return lit<D>("0.08333333333333333333333333333333333333333333");
  }

  sample_type previous_{};
  bool has_previous_ = false;
};

template <class P>
class CompensatedRates {
 public:
  using sample_type = RateSample<P>;

  constexpr void reset(typename P::time tau_s) {
    // tau / 2 and tau / 12, once at initialisation (12 itself does not fit every time format).
    half_tau_s_ = tau_s * lit<typename P::time>("0.5");
    tau_over_12_s_ = tau_s * lit<typename P::time>("0.0833333333333333333333333333");
    has_previous_ = false;
  }

  // Rate samples before t_0, oldest first; the last two are kept (scaled, see fit).
  constexpr void prime(const sample_type& s, const math::Mat3<typename P::dcm>& /*c_bn*/) {
    const ScaledSample x = scaled(s);
    prev2_ = has_previous_ ? prev1_ : x;
    prev1_ = x;
    has_previous_ = true;
  }

  // phi_IB = theta + (A x B + A x C) / 12 + (B x C) / 60 for the quadratic omega(t) through the
  // samples at t_{m-2}, t_{m-1}, t_m (see the top of this file).
  constexpr math::Vec3<typename P::angle> rotation_vector(
      const sample_type& s, const math::Mat3<typename P::dcm>& /*c_bn_prev*/) {
    using Ang = typename P::angle;
    using D = typename P::dcm;
    newest_ = scaled(s);
    if (!has_previous_) {
      // The first-step rule: the older samples equal the newest.
      prev1_ = newest_;
      prev2_ = newest_;
      has_previous_ = true;
    }
    gyro_ = fit(newest_.gyro, prev1_.gyro, prev2_.gyro);
    accel_ = fit(newest_.accel, prev1_.accel, prev2_.accel);
    const math::Vec3<Ang> ab_ac =
        math::cross_as<Ang>(gyro_.a, gyro_.b) + math::cross_as<Ang>(gyro_.a, gyro_.c);
    return (gyro_.integral + math::scale_as<Ang>(ab_ac, lit<D>("0.0833333333333333333333333333"))) +
           math::scale_as<Ang>(math::cross_as<Ang>(gyro_.b, gyro_.c),
                               lit<D>("0.0166666666666666666666666666"));
  }

  // dV_BN = (I + 1/2 phi_IN^) C_BN,m-1 dv_sf^B, with the rotation and sculling terms of the two
  // quadratics in closed form.
  constexpr math::Vec3<typename P::vel> velocity_increment(
      const sample_type& /*s*/, const math::Mat3<typename P::dcm>& c_bn_prev,
      const math::Mat3<typename P::dcm>& /*c_bn*/, const math::Vec3<typename P::angle>& phi_in) {
    using V = typename P::vel;
    using D = typename P::dcm;
    const auto& g = gyro_;
    const auto& f = accel_;
    const math::Vec3<V> rotation = math::cross_as<V>(g.integral, f.integral);
    const math::Vec3<V> twelfths = (math::cross_as<V>(g.a, f.b) - math::cross_as<V>(g.b, f.a)) +
                                   (math::cross_as<V>(g.a, f.c) - math::cross_as<V>(g.c, f.a));
    const math::Vec3<V> sixtieths = math::cross_as<V>(g.b, f.c) - math::cross_as<V>(g.c, f.b);
    const math::Vec3<V> dv_sf_b =
        ((f.integral + math::scale_as<V>(rotation, lit<D>("0.5"))) +
         math::scale_as<V>(twelfths, lit<D>("0.0833333333333333333333333333"))) +
        math::scale_as<V>(sixtieths, lit<D>("0.0166666666666666666666666666"));
    const math::Vec3<V> dv_n = math::mat_vec<V>(c_bn_prev, dv_sf_b);
    return dv_n + math::scale_as<V>(math::cross_as<V>(phi_in, dv_n), lit<D>("0.5"));
  }

  constexpr void advance(const sample_type& /*s*/) {
    prev2_ = prev1_;
    prev1_ = newest_;  // the scaled form of the sample rotation_vector was given
  }

 private:
  // The quadratic x(t) = a + b t + c t^2 on [t_{m-1}, t_m] (t from t_{m-1}) through the samples
  // x_{m-2}, x_{m-1}, x_m, scaled by powers of tau: A = a tau, B = b tau^2, C = c tau^3, and
  // its integral over the interval, tau/12 (5 x_m + 8 x_{m-1} - x_{m-2}).
  template <class R>
  struct Quadratic {
    math::Vec3<R> a;
    math::Vec3<R> b;
    math::Vec3<R> c;
    math::Vec3<R> integral;
  };

  // One triad of a sample scaled into R, x tau / 2 and x tau / 12 (one rounding each), so that
  // the sums of fit stay within R's range for every sample the sensor can deliver. Each sample is
  // scaled once, when it is the newest, and kept for the two steps after.
  template <class R>
  struct Scaled {
    math::Vec3<R> half;     // x tau / 2
    math::Vec3<R> twelfth;  // x tau / 12
  };
  struct ScaledSample {
    Scaled<typename P::angle> gyro;
    Scaled<typename P::vel> accel;
  };

  [[nodiscard]] constexpr ScaledSample scaled(const sample_type& s) const {
    return {{math::scale_as<typename P::angle>(s.omega_ib_b_radps, half_tau_s_),
             math::scale_as<typename P::angle>(s.omega_ib_b_radps, tau_over_12_s_)},
            {math::scale_as<typename P::vel>(s.f_b_mps2, half_tau_s_),
             math::scale_as<typename P::vel>(s.f_b_mps2, tau_over_12_s_)}};
  }

  // The quadratic through the scaled samples at t_m, t_{m-1} and t_{m-2}.
  template <class R>
  [[nodiscard]] static constexpr Quadratic<R> fit(const Scaled<R>& x_m, const Scaled<R>& x_m1,
                                                  const Scaled<R>& x_m2) {
    const math::Vec3<R>& h_m = x_m.half;
    const math::Vec3<R>& h_m1 = x_m1.half;
    const math::Vec3<R>& h_m2 = x_m2.half;
    const math::Vec3<R>& t_m = x_m.twelfth;
    const math::Vec3<R>& t_m1 = x_m1.twelfth;
    const math::Vec3<R>& t_m2 = x_m2.twelfth;
    const math::Vec3<R> t_m_4 = (t_m + t_m) + (t_m + t_m);
    const math::Vec3<R> t_m1_4 = (t_m1 + t_m1) + (t_m1 + t_m1);
    return {h_m1 + h_m1, h_m - h_m2, (h_m - (h_m1 + h_m1)) + h_m2,
            ((t_m_4 + t_m) + (t_m1_4 + t_m1_4)) - t_m2};
  }

  ScaledSample newest_{};  // the sample at t_m, scaled
  ScaledSample prev1_{};   // the sample at t_{m-1}, scaled
  ScaledSample prev2_{};   // the sample at t_{m-2}, scaled
  Quadratic<typename P::angle> gyro_{};
  Quadratic<typename P::vel> accel_{};
  typename P::time half_tau_s_{};
  typename P::time tau_over_12_s_{};
  bool has_previous_ = false;
};

}  // namespace sins::nav
