// The kernel flown on the simulator's trajectories with perfect sensors (exact signals, no frame
// rounding): second-order convergence of the seed scheme on every motion kind, the classical
// coning figures, a 10-minute maneuvering flight, and the independent reference mechanization as
// a cross-check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sins_sim/app/errors.hpp"
#include "sins_sim/app/nav_driver.hpp"
#include "sins_sim/reference_mechanization.hpp"
#include "sins_sim/scenario.hpp"
#include "sins_sim/trajectory.hpp"

namespace {

using sins::sim::BodyIncrements;
using sins::sim::MotionKind;
using sins::sim::MotionSegment;
using sins::sim::StartState;
using sins::sim::Trajectory;
using sins::sim::app::NavDriver;
using sins::sim::app::NavDriverConfig;

struct Flight {
  std::string name;
  StartState start;
  std::vector<MotionSegment> motions;
  double duration_s;
};

StartState level_flight(double speed_mps) {
  StartState s;
  s.lat_deg = 55.75;
  s.lon_deg = 37.6;
  s.height_m = 3000.0;
  s.heading_deg = 30.0;
  s.speed_mps = speed_mps;
  return s;
}

MotionSegment segment(MotionKind kind, double duration_s) {
  MotionSegment m;
  m.kind = kind;
  m.duration_s = duration_s;
  return m;
}

// One flight per motion kind, 20 s each, after a 1 s hold.
std::vector<Flight> one_flight_per_kind() {
  std::vector<Flight> flights;
  const auto add = [&](const std::string& name, const MotionSegment& m, double speed) {
    flights.push_back({name, level_flight(speed), {segment(MotionKind::hold, 1.0), m}, 21.0});
  };
  add("hold", segment(MotionKind::hold, 20.0), 200.0);
  MotionSegment turn = segment(MotionKind::turn, 20.0);
  turn.rate_dps = 3.0;
  add("turn", turn, 200.0);
  MotionSegment climb = segment(MotionKind::climb, 20.0);
  climb.rate_mps = 10.0;
  add("climb", climb, 200.0);
  MotionSegment accelerate = segment(MotionKind::accelerate, 20.0);
  accelerate.accel_mps2 = 2.0;
  add("accelerate", accelerate, 200.0);
  MotionSegment coning = segment(MotionKind::coning, 20.0);
  coning.half_angle_deg = 1.0;
  coning.frequency_hz = 2.0;
  add("coning", coning, 0.0);
  MotionSegment sculling = segment(MotionKind::sculling, 20.0);
  sculling.angle_deg = 1.0;
  sculling.displacement_m = 0.05;
  sculling.frequency_hz = 2.0;
  add("sculling", sculling, 0.0);
  MotionSegment wobble = segment(MotionKind::wobble, 20.0);
  wobble.lateral_m = 0.5;
  wobble.vertical_m = 0.3;
  wobble.roll_deg = 0.5;
  wobble.pitch_deg = 0.3;
  wobble.yaw_deg = 0.2;
  wobble.period_s = 4.0;
  add("wobble", wobble, 200.0);
  return flights;
}

struct Errors {
  double horizontal_m = 0.0;
  double velocity_mps = 0.0;
  double attitude_rad = 0.0;
};

void fold(Errors& e, const sins::sim::app::ErrorSample& s) {
  const auto f = sins::sim::app::figures(s);
  e.horizontal_m = std::max(e.horizontal_m, f.horizontal_m);
  e.velocity_mps = std::max(e.velocity_mps, f.velocity_mps);
  e.attitude_rad = std::max(e.attitude_rad, f.attitude_rad);
}

// Flies the kernel (f64) on exact signals at rate_hz; the largest errors against truth, sampled
// every 0.1 s. The damped vertical channel follows the true height (a perfect altimeter).
Errors fly_kernel(const Trajectory& trajectory, double duration_s, double rate_hz,
                  sins::sim::NavScheme scheme, sins::sim::ImuOutputKind input,
                  sins::sim::HeightMode height = sins::sim::HeightMode::free,
                  sins::sim::NavPreset preset = sins::sim::NavPreset::f64) {
  NavDriverConfig config;
  config.preset = preset;
  config.scheme = scheme;
  config.input = input;
  config.height = height;
  config.rate_hz = rate_hz;
  NavDriver driver(config, trajectory.truth(0.0));
  const auto n = static_cast<long>(std::llround(duration_s * rate_hz));
  const auto stride = static_cast<long>(std::llround(rate_hz / 10.0));
  Errors errors;
  for (long m = 1; m <= n; ++m) {
    const double t1 = static_cast<double>(m) / rate_hz;
    if (height == sins::sim::HeightMode::damped) {
      driver.set_external_height(trajectory.truth(t1).height_m);  // a perfect altimeter
    }
    if (input == sins::sim::ImuOutputKind::increments) {
      driver.step_exact(trajectory.increments(static_cast<double>(m - 1) / rate_hz, t1));
    } else {
      driver.step_exact(trajectory.signals(t1));
    }
    if (m % stride == 0) {
      fold(errors, sins::sim::app::compare(driver.record(t1), trajectory.truth(t1)));
    }
  }
  return errors;
}

TEST(KernelOnTrajectories, SeedSchemeConvergesAtSecondOrderOnEveryMotionKind) {
  for (const Flight& f : one_flight_per_kind()) {
    const Trajectory trajectory(f.start, f.motions, f.duration_s);
    // 100 Hz and 200 Hz: slow enough that the scheme's truncation error is far above rounding.
    const Errors coarse = fly_kernel(trajectory, f.duration_s, 100.0, sins::sim::NavScheme::seed,
                                     sins::sim::ImuOutputKind::rates);
    const Errors fine = fly_kernel(trajectory, f.duration_s, 200.0, sins::sim::NavScheme::seed,
                                   sins::sim::ImuOutputKind::rates);
    const double ratio_attitude = coarse.attitude_rad / fine.attitude_rad;
    const double ratio_velocity = coarse.velocity_mps / fine.velocity_mps;
    std::printf(
        "[ figures  ] %-10s seed, tau 10 ms -> 5 ms: attitude %.3e -> %.3e rad (x%.2f), "
        "velocity %.3e -> %.3e m/s (x%.2f)\n",
        f.name.c_str(), coarse.attitude_rad, fine.attitude_rad, ratio_attitude, coarse.velocity_mps,
        fine.velocity_mps, ratio_velocity);
    // Second order: about 4x. The larger of the two errors is the one the scheme dominates.
    const double ratio = coarse.attitude_rad > 1e-9 ? ratio_attitude : ratio_velocity;
    EXPECT_GT(ratio, 3.0) << f.name;
    EXPECT_LT(ratio, 5.5) << f.name;
  }
}

TEST(KernelOnTrajectories, ClassicalConingSeedAndCompensated) {
  // 1 deg half-cone, 10 Hz, 60 s at 1 kHz, perfect sensors, stationary carrier.
  StartState start = level_flight(0.0);
  MotionSegment coning = segment(MotionKind::coning, 62.0);
  coning.half_angle_deg = 1.0;
  coning.frequency_hz = 10.0;
  const Trajectory trajectory(start, {coning}, 62.0);
  const Errors seed = fly_kernel(trajectory, 62.0, 1000.0, sins::sim::NavScheme::seed,
                                 sins::sim::ImuOutputKind::rates, sins::sim::HeightMode::fixed);
  const Errors increments =
      fly_kernel(trajectory, 62.0, 1000.0, sins::sim::NavScheme::compensated,
                 sins::sim::ImuOutputKind::increments, sins::sim::HeightMode::fixed);
  const Errors rates = fly_kernel(trajectory, 62.0, 1000.0, sins::sim::NavScheme::compensated,
                                  sins::sim::ImuOutputKind::rates, sins::sim::HeightMode::fixed);
  std::printf(
      "[ figures  ] coning 1 deg 10 Hz 60 s: seed %.4e rad, compensated increments %.4e rad "
      "(%.3e m, %.3e m/s), compensated rates %.4e rad (%.3e m, %.3e m/s)\n",
      seed.attitude_rad, increments.attitude_rad, increments.horizontal_m, increments.velocity_mps,
      rates.attitude_rad, rates.horizontal_m, rates.velocity_mps);
  // The seed's trapezoid, done faithfully: about 7.6e-4 rad (within 10 %; the 2 s envelopes at
  // both ends shorten the full-amplitude part to about 58 s).
  EXPECT_NEAR(seed.attitude_rad, 7.6e-4, 0.1 * 7.6e-4);
  EXPECT_LT(increments.attitude_rad, seed.attitude_rad / 1000.0);
  EXPECT_LT(rates.attitude_rad, seed.attitude_rad / 1000.0);
}

TEST(KernelOnTrajectories, TenMinuteManeuveringFlightSeedScheme) {
  // Straight legs with SAR wobble and one turn, 10 minutes at 1 kHz, perfect sensors.
  StartState start = level_flight(200.0);
  start.heading_deg = 90.0;
  MotionSegment wobble = segment(MotionKind::wobble, 240.0);
  wobble.lateral_m = 0.5;
  wobble.vertical_m = 0.3;
  wobble.roll_deg = 0.5;
  wobble.pitch_deg = 0.3;
  wobble.yaw_deg = 0.2;
  wobble.period_s = 8.0;
  MotionSegment turn = segment(MotionKind::turn, 60.0);
  turn.rate_dps = 3.0;
  const Trajectory trajectory(start, {wobble, turn, wobble, segment(MotionKind::hold, 60.0)},
                              600.0);
  // The wobble moves the carrier vertically: the height is damped by a perfect altimeter.
  const Errors seed = fly_kernel(trajectory, 600.0, 1000.0, sins::sim::NavScheme::seed,
                                 sins::sim::ImuOutputKind::rates, sins::sim::HeightMode::damped);
  std::printf(
      "[ figures  ] maneuvering flight 10 min, seed f64: horizontal %.3e m, velocity %.3e m/s, "
      "attitude %.3e rad\n",
      seed.horizontal_m, seed.velocity_mps, seed.attitude_rad);
  EXPECT_LT(seed.horizontal_m, 1.0);
  EXPECT_LT(seed.velocity_mps, 1e-2);
}

// The fixed-point preset against double on every motion kind, seed scheme, 1 kHz, exact signals.
// Velocity and attitude errors are the scheme's truncation error in both presets and agree to a
// few digits. The horizontal errors are the truncation error too, now that f64 carries the
// rounding of its per-step C_NE increments (navigator.hpp; without that, f64 added a coherent
// drift of 5e-6 m on the hold, which on the turn happened to cancel part of the truncation error).
TEST(KernelOnTrajectories, Q64DoesNotLoseToF64) {
  for (const Flight& f : one_flight_per_kind()) {
    const Trajectory trajectory(f.start, f.motions, f.duration_s);
    const auto fly = [&](sins::sim::NavPreset preset) {
      return fly_kernel(trajectory, f.duration_s, 1000.0, sins::sim::NavScheme::seed,
                        sins::sim::ImuOutputKind::rates, sins::sim::HeightMode::free, preset);
    };
    const Errors f64 = fly(sins::sim::NavPreset::f64);
    const Errors q64 = fly(sins::sim::NavPreset::q64);
    std::printf(
        "[ figures  ] %-10s f64 / q64: horizontal %.3e / %.3e m, velocity %.3e / %.3e m/s, "
        "attitude %.3e / %.3e rad\n",
        f.name.c_str(), f64.horizontal_m, q64.horizontal_m, f64.velocity_mps, q64.velocity_mps,
        f64.attitude_rad, q64.attitude_rad);
    EXPECT_LE(q64.horizontal_m, 1.1 * f64.horizontal_m) << f.name;
    EXPECT_LE(q64.velocity_mps, 1.1 * f64.velocity_mps) << f.name;
    EXPECT_LE(q64.attitude_rad, 1.1 * f64.attitude_rad) << f.name;
  }
}

// The reference mechanization's state as a navigation record, to compare it like the kernel's.
sins::sim::app::NavRecord as_record(const sins::sim::TruthState& r, double t_s) {
  sins::sim::app::NavRecord rec;
  rec.t_s = t_s;
  rec.lat_rad = r.lat_rad;
  rec.lon_rad = r.lon_rad;
  rec.height_m = r.height_m;
  rec.v_enu_mps = r.v_enu_mps;
  rec.heading_rad = r.heading_rad;
  rec.pitch_rad = r.pitch_rad;
  rec.roll_rad = r.roll_rad;
  rec.c_be = r.c_be;
  rec.v_e_mps = sins::sim::app::enu_axes(r.lat_rad, r.lon_rad) * r.v_enu_mps;
  return rec;
}

// The reference mechanization (host_sim/reference, no kernel code) and the kernel on the same
// exact signals: both close to truth, the reference (higher order) closer.
TEST(KernelOnTrajectories, ReferenceMechanizationCrossCheck) {
  for (const Flight& f : one_flight_per_kind()) {
    const Trajectory trajectory(f.start, f.motions, f.duration_s);
    const double rate_hz = 1000.0;
    sins::sim::ReferenceMechanization reference(trajectory.truth(0.0), 1.0 / rate_hz);
    reference.prime_rates(trajectory.signals(0.0));
    Errors ref;
    const auto n = static_cast<long>(std::llround(f.duration_s * rate_hz));
    for (long m = 1; m <= n; ++m) {
      const double t = static_cast<double>(m) / rate_hz;
      reference.step_rates(trajectory.signals(t));
      if (m % 100 == 0) {
        fold(ref, sins::sim::app::compare(as_record(reference.as_truth(), t), trajectory.truth(t)));
      }
    }
    const Errors kernel = fly_kernel(trajectory, f.duration_s, rate_hz, sins::sim::NavScheme::seed,
                                     sins::sim::ImuOutputKind::rates);
    std::printf(
        "[ figures  ] %-10s 1 kHz: kernel seed horizontal %.3e m attitude %.3e rad; reference "
        "%.3e m %.3e rad\n",
        f.name.c_str(), kernel.horizontal_m, kernel.attitude_rad, ref.horizontal_m,
        ref.attitude_rad);
    EXPECT_LT(ref.horizontal_m, 1e-3) << f.name;
    EXPECT_LT(kernel.horizontal_m, 1e-1) << f.name;
    EXPECT_LE(ref.attitude_rad, kernel.attitude_rad * 1.5 + 1e-10) << f.name;
  }
}

// The same cross-check on the trajectory of every example scenario (its first two minutes,
// perfect sensors): the reference mechanization stays at the simulator's accuracy, so that it can
// stand for truth, and the kernel is within its scheme's error.
TEST(KernelOnTrajectories, ReferenceCrossCheckOnEveryExampleScenario) {
  for (const char* name : {"sar_flight", "stationary_lab", "coning", "polar_crossing"}) {
    const sins::sim::Scenario s =
        sins::sim::load_scenario(std::string(SINS_EXAMPLES_DIR) + "/" + name + ".toml");
    const Trajectory trajectory(s.start, s.motions, s.duration_s);
    const double duration = std::min(s.duration_s, 120.0);
    sins::sim::ReferenceMechanization reference(trajectory.truth(0.0), 1.0 / s.rate_hz);
    reference.prime_rates(trajectory.signals(0.0));
    NavDriverConfig config;
    config.scheme = sins::sim::NavScheme::compensated;
    config.height = sins::sim::HeightMode::damped;
    config.rate_hz = s.rate_hz;
    NavDriver kernel(config, trajectory.truth(0.0));
    Errors ref;
    Errors nav;
    Errors nav_against_reference;
    const auto n = static_cast<long>(std::llround(duration * s.rate_hz));
    for (long m = 1; m <= n; ++m) {
      const double t = static_cast<double>(m) / s.rate_hz;
      const sins::sim::BodySignals signals = trajectory.signals(t);
      reference.step_rates(signals);
      kernel.set_external_height(trajectory.truth(t).height_m);
      kernel.step_exact(signals);
      if (m % 100 == 0) {
        const sins::sim::TruthState truth = trajectory.truth(t);
        const sins::sim::TruthState r = reference.as_truth();
        fold(ref, sins::sim::app::compare(as_record(r, t), truth));
        const sins::sim::app::NavRecord k = kernel.record(t);
        fold(nav, sins::sim::app::compare(k, truth));
        fold(nav_against_reference, sins::sim::app::compare(k, r));
      }
    }
    std::printf(
        "[ figures  ] %-15s %3.0f s: reference %.3e m %.3e rad; kernel (compensated f64) "
        "against truth %.3e m %.3e rad, against the reference %.3e m %.3e rad\n",
        name, duration, ref.horizontal_m, ref.attitude_rad, nav.horizontal_m, nav.attitude_rad,
        nav_against_reference.horizontal_m, nav_against_reference.attitude_rad);
    EXPECT_LT(ref.horizontal_m, 1e-4) << name;
    EXPECT_LT(ref.attitude_rad, 1e-8) << name;  // coning: 1.7e-9 rad, the others below 1e-13
    EXPECT_LT(nav.horizontal_m, 1e-2) << name;
    EXPECT_LT(nav_against_reference.horizontal_m, 1e-2) << name;
  }
}

}  // namespace
