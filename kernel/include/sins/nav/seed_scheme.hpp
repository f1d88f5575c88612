// The seed's body-motion scheme (docs/seed-algorithm.md, "One step", items 1 and 5): trapezoid
// integration of rate samples and of the specific force,
//   phi_IB = 1/2 (omega_{m-1} + omega_m) tau,
//   dV_BN  = 1/2 (C_BN,m-1 f_{m-1} + C_BN,m f_m) tau.
// It is the reference scheme: second order, no coning or sculling compensation, and reproducible
// bit for bit. On the first step the sample at t_0 is unknown and the newest sample stands in for
// it.
#pragma once

#include "sins/math/mat3.hpp"
#include "sins/math/mixed.hpp"
#include "sins/math/vec3.hpp"
#include "sins/nav/navigator.hpp"
#include "sins/scalar/traits.hpp"

namespace sins::nav {

template <class P>
class SeedRates {
 public:
  using sample_type = RateSample<P>;

  constexpr void reset(typename P::time tau_s) {
    half_tau_s_ = tau_s * lit<typename P::time>("0.5");
    has_previous_ = false;
  }

  // The sample at t_0 (before the first step).
  constexpr void prime(const sample_type& s, const math::Mat3<typename P::dcm>& c_bn) {
    omega_prev_ = s.omega_ib_b_radps;
    f_n_prev_ = math::mat_vec<typename P::accel>(c_bn, s.f_b_mps2);
    has_previous_ = true;
  }

  // phi_IB = 1/2 (omega_{m-1} + omega_m) tau                            (trapezoid)
  constexpr math::Vec3<typename P::angle> rotation_vector(
      const sample_type& s, const math::Mat3<typename P::dcm>& c_bn_prev) {
    if (!has_previous_) {
      prime(s, c_bn_prev);  // the first-step rule: the newest sample stands in for t_0
    }
    using Ang = typename P::angle;
    const math::Vec3<typename P::rate> sum = omega_prev_ + s.omega_ib_b_radps;
    return {{sins::mul_with_feedback<Ang>(sum.v[0], half_tau_s_, phi_residual_[0]),
             sins::mul_with_feedback<Ang>(sum.v[1], half_tau_s_, phi_residual_[1]),
             sins::mul_with_feedback<Ang>(sum.v[2], half_tau_s_, phi_residual_[2])}};
  }

  // dV_BN = 1/2 (C_BN,m-1 f_{m-1} + C_BN,m f_m) tau
  constexpr math::Vec3<typename P::vel> velocity_increment(
      const sample_type& s, const math::Mat3<typename P::dcm>& /*c_bn_prev*/,
      const math::Mat3<typename P::dcm>& c_bn, const math::Vec3<typename P::angle>& /*phi_in*/) {
    f_n_ = math::mat_vec<typename P::accel>(c_bn, s.f_b_mps2);
    return math::scale_as<typename P::vel>(f_n_prev_ + f_n_, half_tau_s_);
  }

  constexpr void advance(const sample_type& s) {
    omega_prev_ = s.omega_ib_b_radps;
    f_n_prev_ = f_n_;
  }

 private:
  math::Vec3<typename P::rate> omega_prev_{};  // body rate sample at t_{m-1}
  math::Vec3<typename P::accel> f_n_prev_{};   // C_BN,m-1 f^B_{m-1}
  math::Vec3<typename P::accel> f_n_{};        // C_BN,m f^B_m, kept for the next step
  typename P::time half_tau_s_{};
  RoundingResidual phi_residual_[3]{};  // error feedback of phi_IB (fixed point)
  bool has_previous_ = false;
};

// The seed's navigator: rate samples, trapezoid body integration.
template <class P>
using SeedNavigator = Navigator<P, SeedRates>;

}  // namespace sins::nav
