// The on-board cycle on the host: sins::cycle::OnboardNavCycle for the scenario's preset, scheme
// and IMU output, started at the scenario's initial state. The preset and scheme are chosen once,
// at start: with_onboard_cycle() calls its function with the cycle of the right template
// instantiation, so the cycles themselves make no virtual calls.
#pragma once

#include <fmt/format.h>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "sins/cycle/onboard.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins_sim/scenario.hpp"
#include "sins_sim/types.hpp"

namespace sins::sim::app {

// What the on-board cycle needs from a scenario.
struct OnboardSetup {
  NavPreset preset = NavPreset::f64;
  NavScheme scheme = NavScheme::seed;
  ImuOutputKind input = ImuOutputKind::rates;
  HeightMode height = HeightMode::fixed;
  double rate_hz = 1000.0;
  TruthState initial;  // the start state (wander angle 0)
  std::string scenario_name;
  // Sample periods a cycle may step over; offline runs that want a frame per step use 1.
  std::uint8_t max_steps_per_cycle = sins::cycle::onboard_max_steps_per_cycle;
};

// Checks the combination; the message names the setting and what to change.
inline void check_onboard_setup(const OnboardSetup& s) {
  if (s.height == HeightMode::damped) {
    throw std::runtime_error(
        "[nav] height = \"damped\" needs an external height, which the IMU link does not carry; "
        "use --height fixed or --height free for the on-board cycle");
  }
  if (s.scheme == NavScheme::seed && s.input == ImuOutputKind::increments) {
    throw std::runtime_error(
        "the seed scheme integrates rate samples, but the IMU delivers increments; use "
        "--scheme compensated, or set [imu] output = \"rates\" in the scenario");
  }
  if (!(s.rate_hz > 0.0)) {
    throw std::runtime_error(
        fmt::format("rate_hz = {}: must be a positive number of Hz", s.rate_hz));
  }
}

// A host double to a kernel scalar (host code only: the kernel never converts through double).
template <class T>
[[nodiscard]] T to_kernel_scalar(double x) {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(x);
  } else {
    return sins::from_double<T>(x);
  }
}

// A truth state as the navigation's start, wander angle 0.
template <class P>
[[nodiscard]] sins::nav::InitialConditions<P> initial_conditions(const TruthState& t) {
  sins::nav::InitialConditions<P> ic{};
  ic.lat_rad = to_kernel_scalar<typename P::angle>(t.lat_rad);
  ic.lon_rad = to_kernel_scalar<typename P::angle>(t.lon_rad);
  ic.wander_rad = to_kernel_scalar<typename P::angle>(0.0);
  ic.h_m = to_kernel_scalar<typename P::height>(t.height_m);
  ic.v_east_mps = to_kernel_scalar<typename P::vel>(t.v_enu_mps.x());
  ic.v_north_mps = to_kernel_scalar<typename P::vel>(t.v_enu_mps.y());
  ic.v_up_mps = to_kernel_scalar<typename P::vel>(t.v_enu_mps.z());
  ic.heading_rad = to_kernel_scalar<typename P::angle>(t.heading_rad);
  ic.pitch_rad = to_kernel_scalar<typename P::angle>(t.pitch_rad);
  ic.roll_rad = to_kernel_scalar<typename P::angle>(t.roll_rad);
  return ic;
}

namespace detail {

template <class P, template <class> class Scheme, class Clock, class F>
void run_onboard(const OnboardSetup& s, F&& f) {
  using Cycle = sins::cycle::OnboardNavCycle<P, Scheme, Clock>;
  const sins::nav::InitialConditions<P> ic = initial_conditions<P>(s.initial);
  sins::clear_fixed_status();
  const auto tau_s = to_kernel_scalar<typename P::time>(1.0 / s.rate_hz);
  const auto vertical =
      s.height == HeightMode::free ? sins::nav::VerticalMode::free : sins::nav::VerticalMode::fixed;
  auto cycle = std::make_unique<Cycle>();  // a few kilobytes: not on the stack
  auto config =
      sins::cycle::onboard_cycle_config<P>(sins::nav::initial_state<P>(ic), tau_s, vertical);
  config.max_steps_per_cycle = s.max_steps_per_cycle;
  cycle->initialize(config);
  std::forward<F>(f)(*cycle);
}

template <class P, class Clock, class F>
void run_onboard_preset(const OnboardSetup& s, F&& f) {
  if (s.scheme == NavScheme::seed) {
    run_onboard<P, sins::nav::SeedRates, Clock>(s, std::forward<F>(f));
  } else if (s.input == ImuOutputKind::increments) {
    run_onboard<P, sins::nav::CompensatedIncrements, Clock>(s, std::forward<F>(f));
  } else {
    run_onboard<P, sins::nav::CompensatedRates, Clock>(s, std::forward<F>(f));
  }
}

}  // namespace detail

// Calls f(cycle) with an initialized OnboardNavCycle<P, Scheme, Clock> for the setup; f is a
// generic callable (each instantiation is compiled).
template <class Clock = sins::cycle::NoClock, class F>
void with_onboard_cycle(const OnboardSetup& s, F&& f) {
  check_onboard_setup(s);
  switch (s.preset) {
    case NavPreset::f32:
      detail::run_onboard_preset<sins::nav::PresetF32, Clock>(s, std::forward<F>(f));
      break;
    case NavPreset::f64:
      detail::run_onboard_preset<sins::nav::PresetF64, Clock>(s, std::forward<F>(f));
      break;
    case NavPreset::q64:
      detail::run_onboard_preset<sins::nav::PresetQ64, Clock>(s, std::forward<F>(f));
      break;
  }
}

}  // namespace sins::sim::app
