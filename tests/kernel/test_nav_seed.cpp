// The seed scheme on trajectories with closed-form truth: stationary, a parallel flight over the
// ellipsoid, and the pole. Perfect sensors, 1 kHz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "nav_test_support.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"

namespace {

using sins::nav::PresetF32;
using sins::nav::PresetF64;
using sins::nav::PresetQ64;
using sins::test::Earth;
using sins::test::kDegToRad;
using sins::test::NavErrors;
using sins::test::ParallelFlight;
using sins::test::Truth;

constexpr double kTau = 0.001;

template <class P>
sins::nav::RateSample<P> sample_from_host(const sins::math::Vec3<double>& omega,
                                          const sins::math::Vec3<double>& f) {
  return {sins::test::vec_from_host<typename P::rate>(omega),
          sins::test::vec_from_host<typename P::accel>(f)};
}

// Runs the seed scheme on the constant-signal trajectory `flight` for `steps` steps and returns
// the errors at the end and their maxima over the run (sampled every `check_every` steps).
struct RunResult {
  NavErrors final_errors;
  NavErrors max_errors;
  bool finite;
  bool fixed_point_flag;
};

template <class P, template <class> class Scheme = sins::nav::SeedRates>
RunResult run_parallel_flight(const ParallelFlight& flight, double wander0, int steps,
                              sins::nav::VerticalMode mode, int check_every = 1000) {
  sins::clear_fixed_status();
  const auto ic = sins::test::initial_conditions<P>(flight.truth(0.0), wander0);
  sins::nav::Navigator<P, Scheme> navigator;
  navigator.initialize(sins::nav::initial_state<P>(ic),
                       sins::test::from_host<typename P::time>(kTau), mode);
  typename sins::nav::Navigator<P, Scheme>::sample_type sample{};
  if constexpr (std::is_same_v<decltype(sample), sins::nav::IncrementSample<P>>) {
    // Constant signals: the increments are the rates times tau, exactly.
    sample = {sins::test::vec_from_host<typename P::angle>(kTau * flight.omega_ib_b()),
              sins::test::vec_from_host<typename P::vel>(kTau * flight.f_b())};
  } else {
    sample = sample_from_host<P>(flight.omega_ib_b(), flight.f_b());
  }
  RunResult r{};
  r.finite = true;
  for (int m = 1; m <= steps; ++m) {
    navigator.step(sample);
    if (m % check_every == 0 || m == steps) {
      const NavErrors e = sins::test::nav_errors(navigator.state(), flight.truth(m * kTau));
      r.final_errors = e;
      r.max_errors.horizontal_m = std::max(r.max_errors.horizontal_m, e.horizontal_m);
      r.max_errors.height_m = std::max(r.max_errors.height_m, e.height_m);
      r.max_errors.velocity_mps = std::max(r.max_errors.velocity_mps, e.velocity_mps);
      r.max_errors.attitude_rad = std::max(r.max_errors.attitude_rad, e.attitude_rad);
      r.finite = r.finite && std::isfinite(e.horizontal_m) && std::isfinite(e.velocity_mps) &&
                 std::isfinite(e.attitude_rad);
    }
  }
  r.fixed_point_flag = sins::fixed_status() != 0U;
  return r;
}

void print_errors(const char* label, const char* preset, const NavErrors& e) {
  std::printf(
      "[ figures  ] %s %s: horizontal %.3e m, height %.3e m, velocity %.3e m/s, attitude %.3e "
      "rad\n",
      label, preset, e.horizontal_m, e.height_m, e.velocity_mps, e.attitude_rad);
}

// Stationary at 60 deg latitude for one hour, height fixed (the laboratory case).
ParallelFlight stationary_60() {
  return ParallelFlight(60.0 * kDegToRad, 30.0 * kDegToRad, 150.0, 0.0, 0.3, 0.01, -0.02);
}

constexpr int kOneHourSteps = 3'600'000;

TEST(SeedScheme, StationaryOneHourF64) {
  const RunResult r = run_parallel_flight<PresetF64>(stationary_60(), 0.25, kOneHourSteps,
                                                     sins::nav::VerticalMode::fixed, 10'000);
  print_errors("stationary 60deg 1h (max)", "f64", r.max_errors);
  EXPECT_LE(r.max_errors.attitude_rad, 1e-9);
  EXPECT_LE(r.max_errors.horizontal_m, 1e-3);
  EXPECT_LE(r.max_errors.velocity_mps, 1e-6);
}

TEST(SeedScheme, StationaryOneHourQ64) {
  const RunResult r = run_parallel_flight<PresetQ64>(stationary_60(), 0.25, kOneHourSteps,
                                                     sins::nav::VerticalMode::fixed, 10'000);
  print_errors("stationary 60deg 1h (max)", "q64", r.max_errors);
  EXPECT_FALSE(r.fixed_point_flag);
  EXPECT_LE(r.max_errors.attitude_rad, 1e-9);
  EXPECT_LE(r.max_errors.horizontal_m, 1e-3);
  EXPECT_LE(r.max_errors.velocity_mps, 1e-6);
}

TEST(SeedScheme, StationaryOneHourF32) {
  // Single precision: the inputs themselves carry 6e-8 relative error. The bounds are what f32 is
  // measured to reach, with margin; the figures line reports the values. The position follows the
  // velocity error (0.11 m/s at most, a Schuler oscillation; 190 m of position at most in the
  // hour): f32 carries the rounding of its per-step C_NE increments and corrections
  // (navigator.hpp), which otherwise round away at these speeds and leave the position where it
  // started.
  const RunResult r = run_parallel_flight<PresetF32>(stationary_60(), 0.25, kOneHourSteps,
                                                     sins::nav::VerticalMode::fixed, 10'000);
  print_errors("stationary 60deg 1h (max)", "f32", r.max_errors);
  EXPECT_LE(r.max_errors.attitude_rad, 1e-5);
  EXPECT_LE(r.max_errors.horizontal_m, 250.0);
  EXPECT_LE(r.max_errors.velocity_mps, 0.2);
}

// A carrier flying east along the 45 deg parallel at 250 m/s, 3 km high, for 10 minutes. The
// signals are constant in body axes, so the trapezoid and the rotation vector are exact for the
// body rate; what remains is the Adams-Bashforth-2 truncation of the slowly turning
// navigation-frame terms, O(tau^2) per unit time, far below a millimetre.
ParallelFlight parallel_45() {
  return ParallelFlight(45.0 * kDegToRad, 10.0 * kDegToRad, 3000.0, 250.0, 90.0 * kDegToRad,
                        2.0 * kDegToRad, 0.0);
}

constexpr int kTenMinuteSteps = 600'000;

TEST(SeedScheme, ParallelFlightMatchesClosedFormQ64) {
  const RunResult r = run_parallel_flight<PresetQ64>(parallel_45(), 0.0, kTenMinuteSteps,
                                                     sins::nav::VerticalMode::free);
  print_errors("parallel 45deg 10min (max)", "q64", r.max_errors);
  EXPECT_FALSE(r.fixed_point_flag);
  EXPECT_LE(r.max_errors.horizontal_m, 1e-3);
  EXPECT_LE(r.max_errors.height_m, 1e-3);
  EXPECT_LE(r.max_errors.velocity_mps, 1e-5);
  EXPECT_LE(r.max_errors.attitude_rad, 1e-9);
}

// With constant signals every step repeats the same roundings. q64 rounds the per-step rotation
// vectors with error feedback (sins::mul_with_feedback), so they do not add up to a tilt drift,
// and it feeds back the roundings of C_BN's product with exp(phi_IB^) and of C_NE's with
// exp(phi_EN^) (math::mul_with_feedback, navigator.hpp), factors that are nearly the same matrix
// every step: rounded plainly they tilt q64 by 1.6e-16 rad/s, and its horizontal error reaches
// 1.3e-7 m, 2.3 times f64's. Fed back, every error of q64 is below f64's: horizontal 1.4e-8
// against 5.6e-8 m, attitude 2.0e-14 against 1.6e-13 rad (f64 carries the rounding of its height
// sum, navigator.hpp, so its height follows its vertical velocity error). The horizontal error
// also depends on how q64 re-orthonormalises: a pair of rows per step keeps it at 1.4e-8 m, one
// row per step (which rotates the matrix, mat3.hpp) made it 1.5e-7 m.
TEST(SeedScheme, ParallelFlightQ64DoesNotLoseToF64) {
  const RunResult q64 = run_parallel_flight<PresetQ64>(parallel_45(), 0.0, kTenMinuteSteps,
                                                       sins::nav::VerticalMode::free);
  const RunResult f64 = run_parallel_flight<PresetF64>(parallel_45(), 0.0, kTenMinuteSteps,
                                                       sins::nav::VerticalMode::free);
  EXPECT_LE(q64.max_errors.horizontal_m, 1.1 * f64.max_errors.horizontal_m);
  EXPECT_LE(q64.max_errors.velocity_mps, 1.1 * f64.max_errors.velocity_mps);
  EXPECT_LE(q64.max_errors.attitude_rad, 1.1 * f64.max_errors.attitude_rad);
  EXPECT_LE(q64.max_errors.height_m, 1.1 * f64.max_errors.height_m);
}

// Binary32 on the same flight. Its per-step C_NE increments (4e-8 at 250 m/s) and orthonormality
// corrections are below an ulp of the elements near 1, so summed plainly they round the same way
// step after step; with their rounding carried (navigator.hpp) the position follows the velocity,
// and what remains is binary32's attitude and velocity error.
TEST(SeedScheme, ParallelFlightF32PositionFollowsTheVelocity) {
  const RunResult r = run_parallel_flight<PresetF32>(parallel_45(), 0.0, kTenMinuteSteps,
                                                     sins::nav::VerticalMode::free);
  print_errors("parallel 45deg 10min (max)", "f32", r.max_errors);
  EXPECT_LE(r.max_errors.horizontal_m, 20.0);  // 9.1 km with both summed plainly
  EXPECT_LE(r.max_errors.height_m, 1.0);
  EXPECT_LE(r.max_errors.velocity_mps, 0.15);
}

TEST(SeedScheme, ParallelFlightMatchesClosedFormF64) {
  const RunResult r = run_parallel_flight<PresetF64>(parallel_45(), 0.0, kTenMinuteSteps,
                                                     sins::nav::VerticalMode::free);
  print_errors("parallel 45deg 10min (max)", "f64", r.max_errors);
  EXPECT_LE(r.max_errors.horizontal_m, 1e-3);
  EXPECT_LE(r.max_errors.height_m, 1e-3);
  EXPECT_LE(r.max_errors.velocity_mps, 1e-5);
  EXPECT_LE(r.max_errors.attitude_rad, 1e-9);
}

// Without coning or sculling the compensated schemes agree with the seed scheme within its
// truncation error: on the parallel flight all three meet the same closed-form bounds, and they
// differ from each other by far less than those bounds.
TEST(CompensatedSchemes, AgreeWithTheSeedSchemeWithoutConing) {
  using sins::nav::CompensatedIncrements;
  using sins::nav::CompensatedRates;
  const RunResult seed = run_parallel_flight<PresetF64>(parallel_45(), 0.0, kTenMinuteSteps,
                                                        sins::nav::VerticalMode::free);
  const RunResult inc = run_parallel_flight<PresetF64, CompensatedIncrements>(
      parallel_45(), 0.0, kTenMinuteSteps, sins::nav::VerticalMode::free);
  const RunResult rates = run_parallel_flight<PresetF64, CompensatedRates>(
      parallel_45(), 0.0, kTenMinuteSteps, sins::nav::VerticalMode::free);
  print_errors("parallel 45deg 10min increments (max)", "f64", inc.max_errors);
  print_errors("parallel 45deg 10min rates+fit (max)", "f64", rates.max_errors);
  for (const RunResult* r : {&inc, &rates}) {
    EXPECT_LE(r->max_errors.horizontal_m, 1e-3);
    EXPECT_LE(r->max_errors.velocity_mps, 1e-5);
    EXPECT_LE(r->max_errors.attitude_rad, 1e-9);
    EXPECT_NEAR(r->final_errors.horizontal_m, seed.final_errors.horizontal_m, 1e-4);
  }
}

// A vertical accelerometer bias of 1e-3 m/s^2 for one hour, standing still: the free channel
// diverges (time constant about 9.5 min), the damped loop holds the external height and its error
// state converges to the bias.
template <class P>
struct VerticalRun {
  double height_error_m;
  double vertical_error_mps2;
};

template <class P>
VerticalRun<P> run_vertical(sins::nav::VerticalMode mode) {
  const ParallelFlight still = stationary_60();
  const Truth t = still.truth(0.0);
  const auto ic = sins::test::initial_conditions<P>(t, 0.0);
  sins::nav::SeedNavigator<P> navigator;
  navigator.initialize(sins::nav::initial_state<P>(ic),
                       sins::test::from_host<typename P::time>(kTau), mode);
  navigator.set_external_height(sins::test::from_host<typename P::height>(t.h_m));
  constexpr double kBias = 1e-3;
  const auto c_bg = sins::test::body_to_enu(t.heading_rad, t.pitch_rad, t.roll_rad);
  const auto biased_f =
      still.f_b() + sins::math::transpose_mul(c_bg, sins::math::Vec3<double>{{0.0, 0.0, kBias}});
  const auto sample = sample_from_host<P>(still.omega_ib_b(), biased_f);
  for (int m = 0; m < kOneHourSteps; ++m) {
    navigator.step(sample);
  }
  return {std::abs(sins::test::to_host(navigator.state().h_m) - t.h_m),
          sins::test::to_host(navigator.vertical_error_mps2())};
}

TEST(VerticalChannel, DampedLoopHoldsTheExternalHeightAndLearnsTheBias) {
  const auto free_run = run_vertical<PresetF64>(sins::nav::VerticalMode::free);
  const auto damped = run_vertical<PresetF64>(sins::nav::VerticalMode::damped);
  const auto damped_q64 = run_vertical<PresetQ64>(sins::nav::VerticalMode::damped);
  std::printf(
      "[ figures  ] vertical bias 1e-3 m/s^2, 1 h: free %.3e m, damped f64 %.3e m (e = %.6e), "
      "damped q64 %.3e m (e = %.6e)\n",
      free_run.height_error_m, damped.height_error_m, damped.vertical_error_mps2,
      damped_q64.height_error_m, damped_q64.vertical_error_mps2);
  EXPECT_GT(free_run.height_error_m, 1000.0);
  EXPECT_LT(damped.height_error_m, 0.01);
  EXPECT_NEAR(damped.vertical_error_mps2, 1e-3, 1e-5);
  EXPECT_LT(damped_q64.height_error_m, 0.01);
  EXPECT_NEAR(damped_q64.vertical_error_mps2, 1e-3, 1e-5);
}

// A saturating input is never silent: the outputs carry the overflow status.
TEST(SeedScheme, SaturationIsReportedInTheOutputs) {
  sins::clear_fixed_status();
  const auto ic = sins::test::initial_conditions<PresetQ64>(stationary_60().truth(0.0), 0.0);
  sins::nav::SeedNavigator<PresetQ64> navigator;
  navigator.initialize(sins::nav::initial_state<PresetQ64>(ic),
                       sins::test::from_host<PresetQ64::time>(kTau), sins::nav::VerticalMode::free);
  const auto clean =
      sample_from_host<PresetQ64>(stationary_60().omega_ib_b(), stationary_60().f_b());
  navigator.step(clean);
  EXPECT_EQ(navigator.outputs().status, 0U);
  // 2000 m/s^2 on two samples: the trapezoid's sum leaves the acceleration format.
  const auto violent = sample_from_host<PresetQ64>({{0.0, 0.0, 0.0}}, {{2000.0, 0.0, 0.0}});
  navigator.step(violent);
  navigator.step(violent);
  const auto out = navigator.outputs();
  EXPECT_NE(out.status & static_cast<std::uint32_t>(sins::FixedStatus::overflow), 0U);
  // Sticky: it stays reported after clean steps.
  navigator.step(clean);
  EXPECT_NE(navigator.outputs().status, 0U);
}

// At the pole exactly, stationary and moving: the wander-azimuth model has no cos(lat) division,
// so nothing becomes NaN or saturates.
template <class P>
void check_pole(double speed_mps) {
  sins::clear_fixed_status();
  const Truth t{90.0 * kDegToRad, 0.0, 1000.0, 0.0, speed_mps, 0.0, 0.0, 0.0, 0.0};
  const auto ic = sins::test::initial_conditions<P>(t, 0.0);
  sins::nav::SeedNavigator<P> navigator;
  navigator.initialize(sins::nav::initial_state<P>(ic),
                       sins::test::from_host<typename P::time>(kTau),
                       sins::nav::VerticalMode::fixed);
  // Earth rate along Up, and the specific force that holds the carrier against gravity.
  const sins::math::Mat3<double> c_bg = sins::test::body_to_enu(0.0, 0.0, 0.0);
  const sins::math::Vec3<double> w_ie{{0.0, 0.0, Earth::u}};
  const sins::math::Vec3<double> g{{0.0, 0.0, Earth::gravity(t.lat_rad, t.h_m)}};
  const auto sample = sample_from_host<P>(sins::math::transpose_mul(c_bg, w_ie),
                                          sins::math::transpose_mul(c_bg, g));
  for (int m = 0; m < 60'000; ++m) {
    navigator.step(sample);
  }
  const auto out = sins::nav::outputs<P>(navigator.state());
  const double values[] = {
      sins::test::to_host(out.lat_rad),     sins::test::to_host(out.lon_rad),
      sins::test::to_host(out.wander_rad),  sins::test::to_host(out.v_east_mps),
      sins::test::to_host(out.v_north_mps), sins::test::to_host(out.heading_rad),
      sins::test::to_host(out.pitch_rad),   sins::test::to_host(out.roll_rad)};
  for (const double v : values) {
    EXPECT_TRUE(std::isfinite(v));
  }
  EXPECT_EQ(sins::fixed_status(), 0U);
  if (speed_mps == 0.0) {
    EXPECT_NEAR(sins::test::to_host(out.lat_rad), t.lat_rad, 1e-6);
  } else {
    // 60 s at speed_mps carries the carrier over the pole and some 15 km down the far side.
    EXPECT_LT(sins::test::to_host(out.lat_rad), 89.95 * kDegToRad);
    EXPECT_GT(sins::test::to_host(out.lat_rad), 89.7 * kDegToRad);
  }
}

TEST(SeedScheme, PoleStationaryAndMovingStayFinite) {
  check_pole<PresetF64>(0.0);
  check_pole<PresetF64>(250.0);
  check_pole<PresetF32>(0.0);
  check_pole<PresetF32>(250.0);
  check_pole<PresetQ64>(0.0);
  check_pole<PresetQ64>(250.0);
}

}  // namespace
