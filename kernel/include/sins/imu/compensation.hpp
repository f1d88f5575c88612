// Sensor pre-processing, one stage ahead of the navigation step: calibration, sensor-to-body axes,
// and the accelerometer size effect.
//
// For each triad (gyros, accelerometers) the sensor model is raw = (I + S) x + b, with S the scale
// factor and misalignment matrix and b the bias, both in sensor axes. The compensation applies the
// inverted model x = M (raw - b), M = (I + S)^-1 computed by the caller (host calibration tools).
// Then x is taken into body axes by the sensor-to-body matrix, by default the seed's signed
// permutation (docs/seed-algorithm.md, "Frames"):
//   a_x = -ACC_Z, a_y = ACC_X, a_z = ACC_Y;   omega_x = FOG_Z, omega_y = -FOG_X, omega_z = -FOG_Y.
//
// Size effect: the accelerometer that measures body axis k sits at r_k (body axes, from the
// reference point) and senses the k-th component of f_0 + omega_dot x r_k + omega x (omega x r_k).
// The compensation removes that component for each axis, with omega_dot at t_m from the last four
// samples (the derivative of the cubic through them, cubic_end_difference),
//   omega_dot x r_k ~ (11/6 omega_m - 3 omega_m-1 + 3/2 omega_m-2 - 1/3 omega_m-3) x (r_k / tau),
// so the lever arms are also stored divided by tau (m/s) and no division happens in the cycle.
// Missing earlier samples are taken equal to the first one (omega_dot = 0 on the first sample).
//
// Increment input (Delta theta, Delta v over each interval): the bias becomes b tau per
// increment, and accelerometer k's increment carries the integral of the lever-arm terms over
// the interval. With omega the cubic through the last four increments' mean rates,
//   int omega_dot x r_k dt   = (omega(t_m) - omega(t_m-1)) x r_k
//     ~ (11/6 Dtheta_m - 3 Dtheta_m-1 + 3/2 Dtheta_m-2 - 1/3 Dtheta_m-3) x (r_k / tau),
//   int omega x (omega x r_k) dt ~ Delta theta_m x (Delta theta_m x (r_k / tau))
//                                 + 1/12 d x (d x (r_k / tau)),  d = Delta theta_m - Delta
//                                 theta_m-1.
// For omega linear in time, omega = mean + omega_dot (t - t_mid), the centripetal integral is
// tau mean x (mean x r) + (tau^3 / 12) omega_dot x (omega_dot x r), and d = omega_dot tau^2: both
// terms are then exact. Again no division in the cycle.
#pragma once

#include <type_traits>

#include "sins/math/mat3.hpp"
#include "sins/math/mixed.hpp"
#include "sins/math/vec3.hpp"
#include "sins/nav/navigator.hpp"
#include "sins/scalar/traits.hpp"

namespace sins::imu {

// One raw sample in sensor axes (FOG_X/Y/Z in rad/s, ACC_X/Y/Z in m/s^2).
template <class P>
struct SensorSample {
  math::Vec3<typename P::rate> gyro_radps;
  math::Vec3<typename P::accel> accel_mps2;
};

// One raw increment sample in sensor axes over (t_{m-1}, t_m] (FOG_X/Y/Z in rad, ACC_X/Y/Z in m/s).
template <class P>
struct SensorIncrements {
  math::Vec3<typename P::angle> gyro_rad;
  math::Vec3<typename P::vel> accel_mps;
};

// The seed's sensor-to-body matrix for the gyros (columns: FOG_X, FOG_Y, FOG_Z).
template <class D>
[[nodiscard]] constexpr math::Mat3<D> seed_gyro_to_body() {
  const D one = lit<D>("1");
  return {{{D{}, D{}, one}, {-one, D{}, D{}}, {D{}, -one, D{}}}};
}

// The seed's sensor-to-body matrix for the accelerometers (columns: ACC_X, ACC_Y, ACC_Z).
template <class D>
[[nodiscard]] constexpr math::Mat3<D> seed_accel_to_body() {
  const D one = lit<D>("1");
  return {{{D{}, D{}, -one}, {one, D{}, D{}}, {D{}, one, D{}}}};
}

// Positions (m, body axes) of the accelerometers measuring body x, y and z in the seed's unit:
// body x is measured by ACC_Z, y by ACC_X, z by ACC_Y.
template <class D>
struct SeedAccelerometerPositions {
  static constexpr math::Vec3<D> body_x{{lit<D>("-0.01963"), D{}, lit<D>("-0.00431")}};
  static constexpr math::Vec3<D> body_y{
      {lit<D>("-0.02797"), lit<D>("-0.00555"), lit<D>("0.02975")}};
  static constexpr math::Vec3<D> body_z{{lit<D>("0.00603"), D{}, lit<D>("0.02158")}};
};

// Compensation parameters of one triad.
template <class P, class Bias>
struct TriadCalibration {
  math::Mat3<typename P::dcm> inverse_scale;  // M = (I + S)^-1
  math::Vec3<Bias> bias;                      // b, sensor axes
  math::Mat3<typename P::dcm> sensor_to_body;
};

template <class P>
struct CompensationParameters {
  TriadCalibration<P, typename P::rate> gyro;
  TriadCalibration<P, typename P::accel> accel;
  // Position r_k (m) of the accelerometer measuring body axis k (k = x, y, z), and r_k / tau (m/s).
  math::Vec3<typename P::dcm> lever_m[3];
  math::Vec3<typename P::vel> lever_over_tau_mps[3];
  typename P::time tau_s;  // the sample interval lever_over_tau_mps was computed for
};

// The seed's unit: no calibration, the seed's axes and accelerometer positions, for step tau.
template <class P>
[[nodiscard]] constexpr CompensationParameters<P> seed_unit(typename P::time tau_s) {
  using D = typename P::dcm;
  using V = typename P::vel;
  CompensationParameters<P> p{};
  const math::Mat3<D> identity = math::identity<D>();
  p.gyro = {identity, {}, seed_gyro_to_body<D>()};
  p.accel = {identity, {}, seed_accel_to_body<D>()};
  // 1/tau, once at set-up.
  const V inv_tau = lit<V>("1") / scalar_cast<V>(tau_s);
  using Pos = SeedAccelerometerPositions<D>;
  p.lever_m[0] = Pos::body_x;
  p.lever_m[1] = Pos::body_y;
  p.lever_m[2] = Pos::body_z;
  for (int k = 0; k < 3; ++k) {
    p.lever_over_tau_mps[k] = math::scale_as<V>(p.lever_m[k], inv_tau);
  }
  p.tau_s = tau_s;
  return p;
}

// 11/6 x0 - 3 x1 + 3/2 x2 - 1/3 x3 for the newest sample x0 and three before it: tau times the
// derivative at the newest sample of the cubic through four rate samples (the third-order backward
// difference), and also the change of rate over the newest interval, tau (omega(t_m) -
// omega(t_m-1)), for four increments (the cubic through their mean rates). Both are exact for a
// rate cubic in time. The error is O(tau^4 d4omega/dt4), in phase with the rate for a vibration,
// so that it does not rectify into a velocity drift; a quadratic fit leaves an O(tau^3
// d3omega/dt3) error in phase with omega_dot, which does (1.2e-3 m/s in 60 s of 1 deg, 10 Hz
// coning, against 8.7e-5 m/s with the cubic, the same as without any size effect).
// Fixed point sums 11/6 x0 + 3/2 x2 - 1/3 x3 exactly and rounds it once (sins::sum_of_products),
// then subtracts 3 x1, which is exact; floating point rounds each product and sum as written.
template <class R, class D, class X>
[[nodiscard]] constexpr math::Vec3<R> cubic_end_difference(const math::Vec3<X>& x0,
                                                           const math::Vec3<X>& x1,
                                                           const math::Vec3<X>& x2,
                                                           const math::Vec3<X>& x3) {
  constexpr D c0 = lit<D>("1.833333333333333333333333");
  constexpr D c3 = lit<D>("0.3333333333333333333333333");
  if constexpr (is_fixed_v<R>) {
    static_assert(std::is_same_v<R, X>, "3 x1 is exact in the samples' own format");
    constexpr D c2 = lit<D>("1.5");
    constexpr D minus_c3 = -c3;
    const auto component = [&](int i) {
      return sins::sum_of_products<R>(c0, x0.v[i], c2, x2.v[i], minus_c3, x3.v[i]) -
             ((x1.v[i] + x1.v[i]) + x1.v[i]);
    };
    return {{component(0), component(1), component(2)}};
  } else {
    return (math::scale_as<R>(x0, c0) - math::scale_as<R>(x1, lit<D>("3"))) +
           (math::scale_as<R>(x2, lit<D>("1.5")) - math::scale_as<R>(x3, c3));
  }
}

template <class P>
class Compensator {
 public:
  // The biases per increment, b tau, and the products sensor_to_body M of each triad are formed
  // once here, so that a sample takes one matrix per triad. (For the seed's signed permutations
  // and M = I the product is exact, and so is every result; in general it rounds once more, in the
  // matrix instead of in every sample.)
  constexpr explicit Compensator(const CompensationParameters<P>& params)
      : params_(params),
        gyro_to_body_(params.gyro.sensor_to_body * params.gyro.inverse_scale),
        accel_to_body_(params.accel.sensor_to_body * params.accel.inverse_scale),
        gyro_bias_per_sample_rad_(
            math::scale_as<typename P::angle>(params.gyro.bias, params.tau_s)),
        accel_bias_per_sample_mps_(
            math::scale_as<typename P::vel>(params.accel.bias, params.tau_s)) {}

  // Calibrated body-axis rate sample at the reference point. Constant cost.
  constexpr nav::RateSample<P> compensate(const SensorSample<P>& raw) {
    using Rate = typename P::rate;
    using A = typename P::accel;
    using V = typename P::vel;
    const math::Vec3<Rate> omega =
        math::mat_vec<Rate>(gyro_to_body_, raw.gyro_radps - params_.gyro.bias);
    math::Vec3<A> f = math::mat_vec<A>(accel_to_body_, raw.accel_mps2 - params_.accel.bias);
    if (!has_previous_) {
      omega_prev_ = omega;
      omega_prev2_ = omega;
      omega_prev3_ = omega;
      has_previous_ = true;
    }
    const math::Vec3<Rate> d_omega =
        cubic_end_difference<Rate, typename P::dcm>(omega, omega_prev_, omega_prev2_, omega_prev3_);
    for (int k = 0; k < 3; ++k) {
      // omega_dot x r_k ~ d_omega x (r_k / tau), and omega x (omega x r_k); only component k of
      // the outer products is sensed by accelerometer k.
      const A tangential = math::cross_component_as<A>(d_omega, params_.lever_over_tau_mps[k], k);
      const A centripetal = double_cross_component<A, V>(omega, params_.lever_m[k], k);
      f.v[k] = f.v[k] - (tangential + centripetal);
    }
    omega_prev3_ = omega_prev2_;
    omega_prev2_ = omega_prev_;
    omega_prev_ = omega;
    return {omega, f};
  }

  // Calibrated body-axis increments at the reference point (file comment). Constant cost. Use one
  // Compensator for one input form: rate samples or increments.
  constexpr nav::IncrementSample<P> compensate_increments(const SensorIncrements<P>& raw) {
    using Ang = typename P::angle;
    using V = typename P::vel;
    const math::Vec3<Ang> dtheta =
        math::mat_vec<Ang>(gyro_to_body_, raw.gyro_rad - gyro_bias_per_sample_rad_);
    math::Vec3<V> dv = math::mat_vec<V>(accel_to_body_, raw.accel_mps - accel_bias_per_sample_mps_);
    if (!has_previous_) {
      dtheta_prev_ = dtheta;
      dtheta_prev2_ = dtheta;
      dtheta_prev3_ = dtheta;
      has_previous_ = true;
    }
    const math::Vec3<Ang> d_dtheta = dtheta - dtheta_prev_;
    const math::Vec3<Ang> d_omega_tau = cubic_end_difference<Ang, typename P::dcm>(
        dtheta, dtheta_prev_, dtheta_prev2_, dtheta_prev3_);
    for (int k = 0; k < 3; ++k) {
      // Only component k of the outer products is sensed by accelerometer k.
      const math::Vec3<V>& r_over_tau = params_.lever_over_tau_mps[k];
      const V tangential = math::cross_component_as<V>(d_omega_tau, r_over_tau, k);
      const V centripetal = double_cross_component<V, V>(dtheta, r_over_tau, k);
      const V spread = double_cross_component<V, V>(d_dtheta, r_over_tau, k);  // d x (d x r/tau)
      const V spread_term =
          sins::mul<V>(spread, lit<typename P::dcm>("0.083333333333333333333333"));
      dv.v[k] = dv.v[k] - ((tangential + centripetal) + spread_term);
    }
    dtheta_prev3_ = dtheta_prev2_;
    dtheta_prev2_ = dtheta_prev_;
    dtheta_prev_ = dtheta;
    return {dtheta, dv};
  }

 private:
  // Component k of w x (w x r), with w x r in U: only its components k + 1 and k + 2 (mod 3) enter,
  // so the third is not formed. The same bits as cross_component_as<R>(w, cross_as<U>(w, r), k).
  template <class R, class U, class W, class L>
  [[nodiscard]] static constexpr R double_cross_component(const math::Vec3<W>& w,
                                                          const math::Vec3<L>& r, int k) {
    const int j = (k + 1) % 3;
    const int i = (k + 2) % 3;
    const U u_j = math::cross_component_as<U>(w, r, j);
    const U u_i = math::cross_component_as<U>(w, r, i);
    // (w x u)_k = w_j u_i - w_i u_j
    return sins::difference_of_products<R>(w.v[j], u_i, w.v[i], u_j);
  }

  CompensationParameters<P> params_;
  math::Mat3<typename P::dcm> gyro_to_body_;   // sensor_to_body M, gyros
  math::Mat3<typename P::dcm> accel_to_body_;  // sensor_to_body M, accelerometers
  math::Vec3<typename P::angle> gyro_bias_per_sample_rad_;
  math::Vec3<typename P::vel> accel_bias_per_sample_mps_;
  math::Vec3<typename P::rate> omega_prev_{};
  math::Vec3<typename P::rate> omega_prev2_{};
  math::Vec3<typename P::rate> omega_prev3_{};
  math::Vec3<typename P::angle> dtheta_prev_{};
  math::Vec3<typename P::angle> dtheta_prev2_{};
  math::Vec3<typename P::angle> dtheta_prev3_{};
  bool has_previous_ = false;
};

}  // namespace sins::imu
