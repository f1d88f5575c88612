// The navigation step t_{m-1} -> t_m (docs/seed-algorithm.md, "One step"), written once for every
// preset and every body-motion scheme.
//
// The navigator does what every scheme shares: the Earth model, second-order Adams-Bashforth
// integration of the navigation-frame rate omega_IN, of the transport rate omega_EN and of the
// gravity/Coriolis acceleration (seed eqs. 11, 14), the rotation-vector updates of C_BN and C_NE
// (seed eq. 8), the height (seed eq. 15) and the re-orthonormalisation. A Scheme turns the IMU
// samples into the body rotation vector phi_IB and the specific-force velocity increment in N:
//   SeedRates              (seed_scheme.hpp) trapezoid on rate samples, the seed's reference scheme
//   CompensatedIncrements  (compensated_scheme.hpp) coning and sculling from increments
//   CompensatedRates       (compensated_scheme.hpp) increments rebuilt from three rate samples
// The scheme is a template parameter: chosen at compile time, no virtual dispatch.
#pragma once

#include <cstdint>
#include <type_traits>

#include "sins/earth/wgs84.hpp"
#include "sins/math/common.hpp"
#include "sins/math/mat3.hpp"
#include "sins/math/mixed.hpp"
#include "sins/math/rotation.hpp"
#include "sins/math/vec3.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/state.hpp"
#include "sins/scalar/traits.hpp"

namespace sins::nav {

// How the vertical channel is integrated.
enum class VerticalMode : std::uint8_t {
  free,    // seed eq. 15: H follows V_U (unstable, time constant about 9.5 min)
  fixed,   // laboratory: H stays at its initial value and V_U is held at zero
  damped,  // third-order loop on an external height (barometric or GNSS), VerticalLoop below
};

// Gains of the third-order vertical damping loop. With dh = H - H_ext the loop adds
//   dH/dt   += -k1 dh,   dV_U/dt += -k2 dh - e,   de/dt = k3 dh,
// so that the height error obeys s^3 + k1 s^2 + (k2 - 2 g/R) s + k3 = 0 (the inertial channel's own
// 2 g/R feeds back positively). Placing all three roots at -1/T gives
//   k1 = 3/T,  k2 = 3/T^2 + 2 g/R,  k3 = 1/T^3.
// The default T = 100 s is slow enough to follow a barometric height's noise loosely and fast
// enough to absorb an accelerometer bias within minutes; e converges to the vertical bias.
// The gains are stored multiplied by tau, for the per-step update.
template <class P>
struct VerticalLoop {
  typename P::dcm k1_tau;  // k1 tau (dimensionless)
  typename P::dcm k2_tau;  // k2 tau (1/s)
  typename P::dcm k3_tau;  // k3 tau (1/s^2)
};

// The loop for the inverse time constant 1/T (1/s) at step tau; set-up only.
template <class P>
[[nodiscard]] constexpr VerticalLoop<P> vertical_loop(typename P::dcm inv_t,
                                                      typename P::time tau_s) {
  using D = typename P::dcm;
  const D tau = scalar_cast<D>(tau_s);
  // 2 g / R with g = 9.81 m/s^2 and R = 6371 km: 3.08e-6 1/s^2.
  const D two_g_over_r = lit<D>("3.0796e-6");
  return {(lit<D>("3") * inv_t) * tau, ((lit<D>("3") * inv_t) * inv_t + two_g_over_r) * tau,
          ((inv_t * inv_t) * inv_t) * tau};
}

// One IMU rate sample in body axes: angular rate omega_IB^B and specific force f^B at t_m.
template <class P>
struct RateSample {
  math::Vec3<typename P::rate> omega_ib_b_radps;
  math::Vec3<typename P::accel> f_b_mps2;
};

// One IMU increment sample in body axes over (t_{m-1}, t_m]: the integrals of omega_IB^B and of
// f^B (what a FOG and accelerometer counter deliver).
template <class P>
struct IncrementSample {
  math::Vec3<typename P::angle> dtheta_b_rad;
  math::Vec3<typename P::vel> dv_b_mps;
};

// The Adams-Bashforth terms at t_{m-2}; their values at t_{m-1} are recomputed from the state.
template <class P>
struct AdamsHistory {
  math::Vec3<typename P::rate> omega_in_n_prev2;  // omega_IN^N at t_{m-2}
  math::Vec3<typename P::rate> omega_en_n_prev2;  // omega_EN^N at t_{m-2}
  math::Vec3<typename P::accel> vdot_gc_prev2;    // gravity + Coriolis acceleration at t_{m-2}
};

// Frame rates and accelerations of the Adams terms at one state.
template <class P>
struct AdamsTerms {
  math::Vec3<typename P::rate> omega_in_n;  // omega_IE^N + omega_EN^N
  math::Vec3<typename P::rate> omega_en_n;
  math::Vec3<typename P::accel> vdot_gc;  // -(2 omega_IE + omega_EN) x V + g^N (seed eq. 14)
};

template <class P>
[[nodiscard]] constexpr AdamsTerms<P> adams_terms(const NavState<P>& s,
                                                  const earth::EarthReciprocals<P>& recip) {
  using A = typename P::accel;
  const auto& c = s.c_ne.m;
  const auto earth = earth::earth_at_state<P>(c[2][0], c[2][1], c[2][2], s.v_n_mps, recip);
  AdamsTerms<P> t{};
  t.omega_in_n = earth.omega_ie_n + earth.omega_en_n;
  t.omega_en_n = earth.omega_en_n;
  const auto coriolis_rate = (earth.omega_ie_n + earth.omega_ie_n) + earth.omega_en_n;
  t.vdot_gc = -math::cross_as<A>(coriolis_rate, s.v_n_mps);
  t.vdot_gc.v[2] = t.vdot_gc.v[2] - earth.gravity_mps2;
  return t;
}

// 3 x_{m-1} - x_{m-2}, the Adams-Bashforth-2 combination (the printed "+" is erratum, seed eq. 14).
template <class T>
[[nodiscard]] constexpr math::Vec3<T> adams2(const math::Vec3<T>& newest,
                                             const math::Vec3<T>& older) {
  return ((newest + newest) + newest) - older;
}

// The error feedback of the C_BN and C_NE products (fixed point, math::mul_with_feedback); empty
// for floating point, which multiplies as written.
struct FixedPointProductFeedback {
  math::ProductResidual c_bn;
  math::ProductResidual c_ne;
};
struct NoProductFeedback {};
template <class P>
using ProductFeedback = std::conditional_t<std::is_floating_point_v<typename P::dcm>,
                                           NoProductFeedback, FixedPointProductFeedback>;

// The navigation state and its step, for preset P and body-motion scheme Scheme<P>.
template <class P, template <class> class Scheme>
class Navigator {
 public:
  using scheme_type = Scheme<P>;
  using sample_type = typename scheme_type::sample_type;
  using time_type = typename P::time;

  // Starts at `initial`, with step tau (s). The missing Adams history is taken equal to the values
  // at the initial state (the first-step rule).
  constexpr void initialize(const NavState<P>& initial, time_type tau_s, VerticalMode mode) {
    state_ = initial;
    half_tau_s_ = tau_s * lit<time_type>("0.5");
    mode_ = mode;
    fixed_height_m_ = initial.h_m;
    external_height_m_ = initial.h_m;
    vertical_error_mps2_ = typename P::accel{};
    c_ne_residual_ = math::Mat3<typename P::dcm>{};
    h_residual_m_ = typename P::height{};
    if constexpr (!std::is_floating_point_v<typename P::dcm>) {
      // The fixed-point error feedback starts from nothing (floating point does not use it).
      feedback_ = ProductFeedback<P>{};
      phi_in_residual_[0] = phi_in_residual_[1] = phi_in_residual_[2] = RoundingResidual{};
      phi_en_residual_[0] = phi_en_residual_[1] = RoundingResidual{};
    }
    loop_ = vertical_loop<P>(lit<typename P::dcm>("0.01"), tau_s);  // T = 100 s
    reciprocals_ = earth::exact_reciprocals<P>(state_.c_ne.m[2][2], state_.h_m);
    const AdamsTerms<P> t = adams_terms(state_, reciprocals_);
    adams_ = {t.omega_in_n, t.omega_en_n, t.vdot_gc};
    scheme_ = scheme_type{};
    scheme_.reset(tau_s);
    orthonormalization_phase_ = 0U;
    status_ = 0U;
  }

  // Hands the scheme a sample from before t_0 (e.g. the last samples of alignment), oldest first,
  // without stepping: the first step then uses real history instead of the first-step rule.
  constexpr void prime(const sample_type& sample) { scheme_.prime(sample, state_.c_bn); }

  // One step t_{m-1} -> t_m with the sample that ends it (seed eqs. 2, 8, 11, 14, 15).
  constexpr void step(const sample_type& sample) {
    using D = typename P::dcm;
    using Ang = typename P::angle;
    using V = typename P::vel;
    using H = typename P::height;

    // Values at t_{m-1}; the reciprocals follow the state by one Newton iteration.
    earth::track_reciprocals(reciprocals_, state_.c_ne.m[2][2], state_.h_m);
    const AdamsTerms<P> now = adams_terms(state_, reciprocals_);

    // phi_IN = -1/2 (3 omega_IN,m-1 - omega_IN,m-2) tau                 (Adams-Bashforth 2)
    // (Fixed point rounds each component with error feedback, so that a constant rate does not
    // turn a repeated rounding into an attitude drift; floating point multiplies as written.)
    const math::Vec3<typename P::rate> omega_in_ab2 =
        adams2(now.omega_in_n, adams_.omega_in_n_prev2);
    const math::Vec3<Ang> phi_in = -math::Vec3<Ang>{
        {sins::mul_with_feedback<Ang>(omega_in_ab2.v[0], half_tau_s_, phi_in_residual_[0]),
         sins::mul_with_feedback<Ang>(omega_in_ab2.v[1], half_tau_s_, phi_in_residual_[1]),
         sins::mul_with_feedback<Ang>(omega_in_ab2.v[2], half_tau_s_, phi_in_residual_[2])}};
    // C_BN,m = exp(phi_IN^) C_BN,m-1 exp(phi_IB^)                       (seed eq. 8)
    // (Fixed point rounds the product with exp(phi_IB^) with error feedback, element by element:
    // under a constant body rate that factor is the same matrix every step, and its roundings,
    // repeated, added up to a tilt drift of 1.6e-16 rad/s on the parallel flight of
    // tests/kernel/test_nav_seed.cpp. Floating point multiplies as written.)
    const math::Mat3<D> c_bn_prev = state_.c_bn;
    const math::Vec3<Ang> phi_ib = scheme_.rotation_vector(sample, c_bn_prev);
    if constexpr (std::is_floating_point_v<D>) {
      state_.c_bn =
          math::small_rotation_matrix<D>(phi_in) * c_bn_prev * math::rotation_matrix<D>(phi_ib);
    } else {
      state_.c_bn = math::mul_with_feedback(math::small_rotation_matrix<D>(phi_in) * c_bn_prev,
                                            math::rotation_matrix<D>(phi_ib), feedback_.c_bn);
    }

    // dV_BN from the scheme; dV_gc = 1/2 (3 Vdot_gc,m-1 - Vdot_gc,m-2) tau  (seed eq. 14)
    const math::Vec3<V> dv_bn = scheme_.velocity_increment(sample, c_bn_prev, state_.c_bn, phi_in);
    const math::Vec3<V> dv_gc =
        math::scale_as<V>(adams2(now.vdot_gc, adams_.vdot_gc_prev2), half_tau_s_);
    const V v_up_prev = state_.v_n_mps.v[2];
    state_.v_n_mps = (state_.v_n_mps + dv_bn) + dv_gc;

    // C_NE,m = C_NE,m-1 exp(phi_EN^), phi_EN = 1/2 (3 omega_EN,m-1 - omega_EN,m-2) tau  (eq. 11)
    // (omega_EN has no vertical component, so neither has phi_EN. Fixed point rounds it with error
    // feedback, as phi_IN.)
    using Rate = typename P::rate;
    const auto adams_en = [&](int i) {
      const Rate x = now.omega_en_n.v[i];
      return sins::mul_with_feedback<Ang>(((x + x) + x) - adams_.omega_en_n_prev2.v[i], half_tau_s_,
                                          phi_en_residual_[i]);
    };
    // Floating point adds the increment C_NE,m-1 (exp(phi_EN^) - I) to each element with the sum's
    // rounding carried to the next step (math::add_compensated): the increments, 3e-8 per step at
    // 200 m/s, are a few ulp of the elements near 1, and the product with exp(phi_EN^) rounds them
    // the same way step after step (binary64: a drift of 5e-6 m in 21 s of straight flight).
    // Fixed point's LSB is absolute and its sums are exact: there the product, its roundings fed
    // back as C_BN's are (the factor changes as slowly).
    if constexpr (std::is_floating_point_v<D>) {
      math::Mat3<D> dc_ne =
          state_.c_ne * math::small_horizontal_rotation_increment<D>(adams_en(0), adams_en(1));
      if constexpr (P::orthonormalization == Orthonormalization::every_step) {
        // Corrected every step (below): C_NE,m-1's orthonormality correction joins the increment,
        // so that one carried sum takes both.
        dc_ne = dc_ne - math::orthonormality_correction(state_.c_ne);
      }
      math::add_compensated(state_.c_ne, dc_ne, c_ne_residual_);
    } else {
      state_.c_ne = math::mul_with_feedback(
          state_.c_ne, math::small_horizontal_rotation_matrix<D>(adams_en(0), adams_en(1)),
          feedback_.c_ne);
    }

    // H_m = H_m-1 + 1/2 (V_U,m-1 + V_U,m) tau                            (seed eq. 15)
    // (Floating point carries the rounding of the sum, as for C_NE: at 3 km a binary64 ulp is
    // 4.5e-13 m, a binary32 ulp 2.4e-4 m, against 1e-4 m per step at 0.1 m/s.)
    const auto advance_height = [&](H increment_m) {
      if constexpr (std::is_floating_point_v<H>) {
        math::add_compensated(state_.h_m, increment_m, h_residual_m_);
      } else {
        state_.h_m = state_.h_m + increment_m;
      }
    };
    if (mode_ == VerticalMode::fixed) {
      state_.v_n_mps.v[2] = V{};
      state_.h_m = fixed_height_m_;
      h_residual_m_ = H{};
    } else if (mode_ == VerticalMode::damped) {
      // The third-order loop on dh = H_{m-1} - H_ext (VerticalLoop).
      using A = typename P::accel;
      const H dh = state_.h_m - external_height_m_;
      state_.v_n_mps.v[2] =
          state_.v_n_mps.v[2] - (sins::mul<V>(loop_.k2_tau, dh) +
                                 sins::mul<V>(vertical_error_mps2_, half_tau_s_ + half_tau_s_));
      vertical_error_mps2_ = vertical_error_mps2_ + sins::mul<A>(loop_.k3_tau, dh);
      advance_height(sins::mul<H>(v_up_prev + state_.v_n_mps.v[2], half_tau_s_) -
                     sins::mul<H>(loop_.k1_tau, dh));
    } else {
      advance_height(sins::mul<H>(v_up_prev + state_.v_n_mps.v[2], half_tau_s_));
    }

    // Keep both matrices orthonormal with first-order corrections on a fixed schedule, the same
    // work every step (P::orthonormalization, preset.hpp): both matrices every step; or C_BN and
    // C_NE in turn, one per step, each corrected every 2 ms; or a pair of rows of one matrix per
    // step, the matrices alternately and each matrix's pairs (0, 1), (1, 2), (2, 0) in turn, so
    // each pair every 6 ms.
    // Single precision needs every step: there the per-step attitude increments of a slow carrier
    // are of the order of the rounding itself, and correcting C_BN only every other step lets that
    // rounding drift (60 times the attitude error over an hour standing still).
    // Where both are corrected every step (binary32), C_NE's correction has already been added
    // with its increment, its rounding carried (above): the corrections are below an ulp too, and
    // subtracted plainly they moved binary32's position by 555 m on the 10-minute parallel flight
    // of tests/kernel/test_nav_seed.cpp (14 m carried). C_BN's correction is subtracted plainly:
    // C_BN's own update is a product and keeps no residual, and a residual for its corrections
    // alone made binary32's attitude at rest 500 times worse. (In binary64 the same carry moves
    // the position on that flight by 4e-8 m and is left out: corrected in turn, each step costs the
    // same with the plain form.)
    // Fixed point corrects a pair of rows per step: its products round to an absolute LSB of
    // 8.7e-19 with their errors fed back, so the matrices leave orthonormality by a few LSB between
    // two visits, and the pair costs about half the products of a whole matrix (on the parallel
    // flight of tests/kernel/test_nav_seed.cpp q64's horizontal error went from 4.7e-8 to
    // 1.4e-8 m with it).
    if constexpr (P::orthonormalization == Orthonormalization::row_pairs_in_turn) {
      const unsigned phase = orthonormalization_phase_;
      math::Mat3<D>& corrected = (phase & 1U) == 0U ? state_.c_bn : state_.c_ne;
      math::orthonormalize_row_pair(corrected, phase >> 1U);
      orthonormalization_phase_ = static_cast<std::uint8_t>(phase == 5U ? 0U : phase + 1U);
    } else if constexpr (P::orthonormalization == Orthonormalization::matrices_in_turn) {
      math::Mat3<D>& corrected = orthonormalization_phase_ == 0U ? state_.c_bn : state_.c_ne;
      corrected = math::orthonormalize_step(corrected);
      orthonormalization_phase_ = static_cast<std::uint8_t>(orthonormalization_phase_ ^ 1U);
    } else {
      state_.c_bn = math::orthonormalize_step(state_.c_bn);
      if constexpr (!std::is_floating_point_v<D>) {
        state_.c_ne = math::orthonormalize_step(state_.c_ne);
      }
    }

    adams_ = {now.omega_in_n, now.omega_en_n, now.vdot_gc};
    scheme_.advance(sample);
  }

  [[nodiscard]] constexpr const NavState<P>& state() const { return state_; }

  // The geographic solution, with the fixed-point status raised since initialize() in `status`.
  [[nodiscard]] NavOutputs<P> outputs() {
    return with_status([this] { return nav::outputs<P>(state_); });
  }

  // The solution as the navigation frame carries it (nav::frame_outputs), with the status.
  [[nodiscard]] FrameOutputs frame_outputs() {
    return with_status([this] { return nav::frame_outputs<P>(state_); });
  }

  // The latest external height (barometric or GNSS) for VerticalMode::damped.
  constexpr void set_external_height(typename P::height h_m) { external_height_m_ = h_m; }

  // Replaces the default damping loop (T = 100 s), e.g. vertical_loop<P>(1/T, tau).
  constexpr void set_vertical_loop(const VerticalLoop<P>& loop) { loop_ = loop; }

  // The loop's estimate e of the vertical acceleration error (m/s^2); the vertical accelerometer
  // bias once the loop has settled.
  [[nodiscard]] constexpr typename P::accel vertical_error_mps2() const {
    return vertical_error_mps2_;
  }

 private:
  // The outputs `compute` gives, with the fixed-point status raised before and during it.
  template <class Compute>
  [[nodiscard]] auto with_status(Compute compute) {
    status_ |= fixed_status();
    clear_fixed_status();
    auto out = compute();
    status_ |= fixed_status();
    clear_fixed_status();
    out.status = status_;
    return out;
  }

  NavState<P> state_{};
  AdamsHistory<P> adams_{};
  scheme_type scheme_{};
  earth::EarthReciprocals<P> reciprocals_{};
  time_type half_tau_s_{};
  typename P::height fixed_height_m_{};
  typename P::height external_height_m_{};
  typename P::accel vertical_error_mps2_{};
  VerticalLoop<P> loop_{};
  RoundingResidual phi_in_residual_[3]{};  // error feedback of phi_IN (fixed point)
  VerticalMode mode_ = VerticalMode::free;
  std::uint8_t orthonormalization_phase_ = 0U;  // the next matrix (and row) to correct
  std::uint32_t status_ = 0U;
  RoundingResidual phi_en_residual_[2]{};        // error feedback of phi_EN (fixed point)
  math::Mat3<typename P::dcm> c_ne_residual_{};  // carried rounding of C_NE (floating point)
  typename P::height h_residual_m_{};            // carried rounding of H (floating point)
  [[no_unique_address]] ProductFeedback<P> feedback_{};  // (fixed point)
};

}  // namespace sins::nav
