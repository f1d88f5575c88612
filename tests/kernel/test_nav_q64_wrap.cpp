// PresetQ64's saturation never changes a result that fits: the same flight through PresetQ64
// (saturating) and PresetQ64Wrap (the same formats, wrapping) gives the same bits, step by step,
// for every scheme and vertical mode, while no status is raised. And the saturation is real: where
// a value leaves its format, both presets report it, and their states part.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>

#include "nav_test_support.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"

namespace {

using sins::nav::PresetQ64;
using sins::nav::PresetQ64Wrap;
using sins::test::kDegToRad;

constexpr double kTau = 0.001;
constexpr double kTwoPi = 2.0 * sins::test::kPi;

// The same raw bits in the wrap format.
template <class T>
auto as_wrap(T x) {
  return sins::Fixed<typename T::storage_type, T::frac_bits, sins::wrap>::from_raw(x.raw());
}

template <class T>
sins::math::Vec3<decltype(as_wrap(T{}))> as_wrap(const sins::math::Vec3<T>& v) {
  return {{as_wrap(v.v[0]), as_wrap(v.v[1]), as_wrap(v.v[2])}};
}

template <class T>
sins::math::Mat3<decltype(as_wrap(T{}))> as_wrap(const sins::math::Mat3<T>& m) {
  sins::math::Mat3<decltype(as_wrap(T{}))> out{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out.m[i][j] = as_wrap(m.m[i][j]);
    }
  }
  return out;
}

sins::nav::NavState<PresetQ64Wrap> as_wrap(const sins::nav::NavState<PresetQ64>& s) {
  return {as_wrap(s.c_bn), as_wrap(s.c_ne), as_wrap(s.v_n_mps), as_wrap(s.h_m)};
}

sins::nav::RateSample<PresetQ64Wrap> as_wrap(const sins::nav::RateSample<PresetQ64>& s) {
  return {as_wrap(s.omega_ib_b_radps), as_wrap(s.f_b_mps2)};
}

sins::nav::IncrementSample<PresetQ64Wrap> as_wrap(const sins::nav::IncrementSample<PresetQ64>& s) {
  return {as_wrap(s.dtheta_b_rad), as_wrap(s.dv_b_mps)};
}

// The number of raw values that differ between the two states (0: the same bits).
int differing_values(const sins::nav::NavState<PresetQ64>& q,
                     const sins::nav::NavState<PresetQ64Wrap>& w) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      n += q.c_bn.m[i][j].raw() != w.c_bn.m[i][j].raw() ? 1 : 0;
      n += q.c_ne.m[i][j].raw() != w.c_ne.m[i][j].raw() ? 1 : 0;
    }
    n += q.v_n_mps.v[i].raw() != w.v_n_mps.v[i].raw() ? 1 : 0;
  }
  n += q.h_m.raw() != w.h_m.raw() ? 1 : 0;
  return n;
}

// The number of geographic outputs whose raw values differ.
int differing_outputs(const sins::nav::Geographic<PresetQ64>& q,
                      const sins::nav::Geographic<PresetQ64Wrap>& w) {
  const std::int64_t qv[] = {q.lat_rad.raw(),  q.lon_rad.raw(),     q.wander_rad.raw(),
                             q.h_m.raw(),      q.v_east_mps.raw(),  q.v_north_mps.raw(),
                             q.v_up_mps.raw(), q.heading_rad.raw(), q.pitch_rad.raw(),
                             q.roll_rad.raw()};
  const std::int64_t wv[] = {w.lat_rad.raw(),  w.lon_rad.raw(),     w.wander_rad.raw(),
                             w.h_m.raw(),      w.v_east_mps.raw(),  w.v_north_mps.raw(),
                             w.v_up_mps.raw(), w.heading_rad.raw(), w.pitch_rad.raw(),
                             w.roll_rad.raw()};
  int n = 0;
  for (std::size_t i = 0; i < std::size(qv); ++i) {
    n += qv[i] != wv[i] ? 1 : 0;
  }
  return n;
}

// A manoeuvring body, perfect sensors: rates up to 0.5 rad/s and specific forces up to 2 g on
// several frequencies, so that every product of the step sees changing values.
struct BodyMotion {
  [[nodiscard]] static sins::math::Vec3<double> omega_radps(double t) {
    return {{0.5 * std::sin(kTwoPi * 1.3 * t), 0.3 * std::cos(kTwoPi * 0.7 * t),
             0.2 * std::sin(kTwoPi * 2.9 * t + 0.4)}};
  }
  [[nodiscard]] static sins::math::Vec3<double> f_mps2(double t) {
    return {{3.0 * std::sin(kTwoPi * 0.9 * t), 2.0 * std::cos(kTwoPi * 1.7 * t),
             9.8 + 9.0 * std::sin(kTwoPi * 0.4 * t)}};
  }
};

template <template <class> class Scheme>
typename sins::nav::Navigator<PresetQ64, Scheme>::sample_type q64_sample(double t) {
  using Sample = typename sins::nav::Navigator<PresetQ64, Scheme>::sample_type;
  if constexpr (std::is_same_v<Sample, sins::nav::IncrementSample<PresetQ64>>) {
    // Midpoint increments: smooth, and different in every step.
    const double mid = t - 0.5 * kTau;
    return {sins::test::vec_from_host<PresetQ64::angle>(kTau * BodyMotion::omega_radps(mid)),
            sins::test::vec_from_host<PresetQ64::vel>(kTau * BodyMotion::f_mps2(mid))};
  } else {
    return {sins::test::vec_from_host<PresetQ64::rate>(BodyMotion::omega_radps(t)),
            sins::test::vec_from_host<PresetQ64::accel>(BodyMotion::f_mps2(t))};
  }
}

// The start of every flight: 3 km up at `lat_deg`, moving south-east and climbing, turned and
// tilted.
sins::test::Truth moving_start(double lat_deg) {
  return {lat_deg * kDegToRad, 0.4, 3000.0, 150.0, -80.0, 5.0, 0.6, 0.05, -0.03};
}

// The first step whose states differ (0: none), the outputs that differ at the end, and whether a
// status was raised.
struct TwinFlight {
  int first_difference = 0;
  int differing_outputs = 0;
  bool status = false;
};

// Flies `steps` steps from a moving state at `lat_deg` through both presets.
template <template <class> class Scheme>
TwinFlight fly_twins(double lat_deg, sins::nav::VerticalMode mode, int steps) {
  sins::clear_fixed_status();
  const auto ic = sins::test::initial_conditions<PresetQ64>(moving_start(lat_deg), 0.2);
  const sins::nav::NavState<PresetQ64> initial = sins::nav::initial_state<PresetQ64>(ic);
  sins::nav::Navigator<PresetQ64, Scheme> q64;
  sins::nav::Navigator<PresetQ64Wrap, Scheme> wrap;
  const auto tau = sins::test::from_host<PresetQ64::time>(kTau);
  q64.initialize(initial, tau, mode);
  wrap.initialize(as_wrap(initial), as_wrap(tau), mode);
  TwinFlight r{};
  for (int m = 1; m <= steps && r.first_difference == 0; ++m) {
    if (mode == sins::nav::VerticalMode::damped) {
      const auto h_ext =
          sins::test::from_host<PresetQ64::height>(3000.0 + 2.0 * std::sin(m * kTau));
      q64.set_external_height(h_ext);
      wrap.set_external_height(as_wrap(h_ext));
    }
    const auto sample = q64_sample<Scheme>(m * kTau);
    q64.step(sample);
    wrap.step(as_wrap(sample));
    if (differing_values(q64.state(), wrap.state()) != 0) {
      r.first_difference = m;
    }
  }
  r.differing_outputs = differing_outputs(q64.outputs(), wrap.outputs());
  r.status = sins::fixed_status() != 0U || q64.outputs().status != 0U;
  return r;
}

template <template <class> class Scheme>
void expect_same_bits(const char* scheme) {
  using sins::nav::VerticalMode;
  for (const double lat_deg : {0.0, 45.0, 89.9}) {
    for (const VerticalMode mode :
         {VerticalMode::free, VerticalMode::fixed, VerticalMode::damped}) {
      const TwinFlight r = fly_twins<Scheme>(lat_deg, mode, 20'000);
      EXPECT_EQ(r.first_difference, 0)
          << scheme << " at " << lat_deg << " deg, vertical mode " << static_cast<int>(mode);
      EXPECT_EQ(r.differing_outputs, 0) << scheme << " at " << lat_deg << " deg";
      EXPECT_FALSE(r.status) << scheme << " at " << lat_deg << " deg";
    }
  }
}

TEST(Q64WrapFlightTest, SaturationNeverChangesAResultThatFits) {
  expect_same_bits<sins::nav::SeedRates>("seed");
  expect_same_bits<sins::nav::CompensatedIncrements>("compensated");
  expect_same_bits<sins::nav::CompensatedRates>("compensated-rates");
}

// Where a value leaves its format, both presets raise the overflow status, and their states part:
// q64 holds the value at the format's bound, the wrap preset keeps its low bits.
TEST(Q64WrapFlightTest, AValueBeyondItsFormatSaturatesInQ64AndWrapsInTheOther) {
  const auto initial = sins::nav::initial_state<PresetQ64>(
      sins::test::initial_conditions<PresetQ64>(moving_start(45.0), 0.2));
  sins::nav::SeedNavigator<PresetQ64> q64;
  sins::nav::SeedNavigator<PresetQ64Wrap> wrap;
  const auto tau = sins::test::from_host<PresetQ64::time>(kTau);
  q64.initialize(initial, tau, sins::nav::VerticalMode::free);
  wrap.initialize(as_wrap(initial), as_wrap(tau), sins::nav::VerticalMode::free);
  // 2000 m/s^2: the trapezoid's sum of two samples leaves the acceleration format (|x| < 2048).
  const sins::nav::RateSample<PresetQ64> violent{
      sins::test::vec_from_host<PresetQ64::rate>({{0.0, 0.0, 0.0}}),
      sins::test::vec_from_host<PresetQ64::accel>({{2000.0, 0.0, 0.0}})};
  sins::clear_fixed_status();
  q64.step(violent);
  q64.step(violent);
  EXPECT_NE(q64.outputs().status & static_cast<std::uint32_t>(sins::FixedStatus::overflow), 0U);
  sins::clear_fixed_status();
  wrap.step(as_wrap(violent));
  wrap.step(as_wrap(violent));
  EXPECT_NE(wrap.outputs().status & static_cast<std::uint32_t>(sins::FixedStatus::overflow), 0U);
  // The sum 4000 m/s^2 saturates at 2048 in q64 and wraps to -96 in the other: after two steps
  // the velocities are metres per second apart (4.7 m/s).
  const double dv_mps = std::hypot(
      sins::to_double(q64.state().v_n_mps.v[0]) - sins::to_double(wrap.state().v_n_mps.v[0]),
      sins::to_double(q64.state().v_n_mps.v[1]) - sins::to_double(wrap.state().v_n_mps.v[1]),
      sins::to_double(q64.state().v_n_mps.v[2]) - sins::to_double(wrap.state().v_n_mps.v[2]));
  EXPECT_GT(dv_mps, 1.0);
}

}  // namespace
