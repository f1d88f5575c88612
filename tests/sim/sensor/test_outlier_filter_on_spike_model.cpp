// The kernel's outlier filter (sins/imu/outlier_filter.hpp) on the simulator's spike model
// (sins_sim/sensor_model.hpp), for the example scenarios and every preset.
//
// Each scenario's frames are made twice from the same trajectory, sensor configuration and seed:
// once with the spikes on (at 5 per second per axis, ten times the examples' rate, to get thousands
// of spikes) and once with them off. The sensor model draws every error source from its own
// random stream, so the two streams carry the same noise realisation and differ exactly at the
// injected spikes (checked). Both streams are decoded into the preset (binary32 to P, as the
// parser does) and filtered, in the two places the filter can sit:
//   raw          sensor-axis samples, filter ahead of the Compensator (seed_unit)
//   compensated  body-axis samples, filter after the Compensator
// and measured against the spike-free stream at the same place:
//   injected       samples (per axis) where the two streams differ because of a spike on that axis
//   removed        of those, flagged and within the filter's threshold T of the spike-free sample
//   clean changed  samples whose input equals the spike-free one bit for bit, but whose output
//                  does not (or that were flagged)
//   false alarms   flags on the spike-free stream itself
// After the Compensator the size effect spreads each gyro spike into the specific force of the
// next samples ("collateral": inputs that differ without a spike on their own axis); the figures
// count them and how far the filter left them from the spike-free stream.
//
// The first ten samples of a run are the filter's start (it tests from the fourth sample on, see
// the header) and are left out of the figures.
#include <gtest/gtest.h>

#include "sins_test/scalars.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "sins/imu/compensation.hpp"
#include "sins/imu/outlier_filter.hpp"
#include "sins/nav/preset.hpp"
#include "sins/proto/binary32.hpp"
#include "sins/proto/imu_frame.hpp"
#include "sins_sim/scenario.hpp"
#include "sins_sim/sensor_model.hpp"
#include "sins_sim/trajectory.hpp"

namespace {

using sins::nav::PresetF32;
using sins::nav::PresetF64;
using sins::nav::PresetQ64;
using sins::proto::ImuFrame;
using sins::sim::ImuOutput;
using sins::sim::Scenario;
using sins::sim::SensorErrorConfig;
using sins::sim::SensorModel;
using sins::sim::Trajectory;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kDegPerHourToRadPerS = kDegToRad / 3600.0;
constexpr std::size_t kStartSamples = 10;

Scenario example(const char* name) {
  return sins::sim::load_scenario(std::string(SINS_EXAMPLES_DIR) + "/" + name + ".toml");
}

// The scenario's sensor errors, as `sins run` builds them (host_sim/app/src/commands.cpp).
SensorErrorConfig sensor_errors(const Scenario& s) {
  SensorErrorConfig c;
  c.gyro.bias_body_radps = s.imu.gyro_bias_body_dph * kDegPerHourToRadPerS;
  c.accel.bias_body_mps2 = s.imu.accel_bias_body_mps2;
  c.gyro.white_noise_sigma_radps = s.imu.gyro_noise_dps * kDegToRad;
  c.accel.white_noise_sigma_mps2 = s.imu.accel_noise_mps2;
  c.gyro.spikes_per_s = s.imu.spikes_per_s;
  c.accel.spikes_per_s = s.imu.spikes_per_s;
  c.gyro.spike_amplitude_radps = s.imu.spike_gyro_dps * kDegToRad;
  c.accel.spike_amplitude_mps2 = s.imu.spike_accel_mps2;
  return c;
}

// The frames of samples first..last (t_m = m tau) with and without spikes, and where the spikes
// are (per sensor axis: 0-2 FOG_X..Z, 3-5 ACC_X..Z).
struct Streams {
  std::string name;
  bool increments = false;
  double tau_s = 0.0;
  std::vector<ImuFrame> spiky;
  std::vector<ImuFrame> clean;
  std::vector<std::uint8_t> spike_axes;  // bit i: sensor axis i carries a spike
  // Largest ||modelled_spiky - modelled_clean| - k A| over the spiked axes, relative to k A: zero
  // when the two runs share their noise realisation.
  double spike_mismatch = 0.0;
};

Streams make_streams(const Scenario& s, const std::string& name, std::uint64_t first,
                     std::uint64_t last, bool increments) {
  const Trajectory trajectory(s.start, s.motions, s.duration_s);
  SensorErrorConfig spiky_errors = sensor_errors(s);
  SensorErrorConfig clean_errors = spiky_errors;
  clean_errors.gyro.enabled.spikes = false;
  clean_errors.accel.enabled.spikes = false;
  const ImuOutput output = increments ? ImuOutput::increments : ImuOutput::rates;
  SensorModel spiky(spiky_errors, output, s.rate_hz, s.seed);
  SensorModel clean(clean_errors, output, s.rate_hz, s.seed);
  Streams st;
  st.name = name;
  st.increments = increments;
  st.tau_s = 1.0 / s.rate_hz;
  for (std::uint64_t m = first; m <= last; ++m) {
    const double t1 = static_cast<double>(m) * st.tau_s;
    sins::sim::SensorSample a;
    sins::sim::SensorSample b;
    if (increments) {
      const double t0 = static_cast<double>(m - 1) * st.tau_s;
      sins::sim::BodyIncrementKinematics body;
      body.over_interval = trajectory.increments(t0, t1);
      body.omega_begin_b_radps = trajectory.signals(t0).omega_ib_b_radps;
      body.omega_end_b_radps = trajectory.signals(t1).omega_ib_b_radps;
      a = spiky.next(body);
      b = clean.next(body);
    } else {
      sins::sim::BodyKinematics body;
      body.at_t = trajectory.signals(t1);
      body.omega_dot_b_radps2 = trajectory.omega_dot_ib_b(t1);
      a = spiky.next(body);
      b = clean.next(body);
    }
    const double k = increments ? st.tau_s : 1.0;
    const double amplitude[2] = {k * spiky_errors.gyro.spike_amplitude_radps,
                                 k * spiky_errors.accel.spike_amplitude_mps2};
    for (int i = 0; i < 3; ++i) {
      const double dg = std::abs(a.modelled.gyro(i) - b.modelled.gyro(i));
      const double da = std::abs(a.modelled.accel(i) - b.modelled.accel(i));
      if (dg != 0.0) {
        st.spike_mismatch = std::max(st.spike_mismatch, std::abs(dg - amplitude[0]) / amplitude[0]);
      }
      if (da != 0.0) {
        st.spike_mismatch = std::max(st.spike_mismatch, std::abs(da - amplitude[1]) / amplitude[1]);
      }
    }
    std::uint8_t axes = 0U;
    for (int i = 0; i < 3; ++i) {
      axes = static_cast<std::uint8_t>(axes |
                                       (a.modelled.gyro(i) != b.modelled.gyro(i) ? 1U << i : 0U));
      axes = static_cast<std::uint8_t>(axes |
                                       (a.modelled.accel(i) != b.modelled.accel(i) ? 8U << i : 0U));
    }
    st.spiky.push_back(a.frame);
    st.clean.push_back(b.frame);
    st.spike_axes.push_back(axes);
  }
  return st;
}

// The noise realisation is the same with and without spikes: the modelled values differ only at
// the spikes, and there by exactly the spike amplitude (to rounding). In the frames, rate samples
// are rounded to binary32 on their own, so every other sample is bit-identical; increments carry
// their binary32 rounding into the next sample (sensor_model.hpp), so a spike can move the
// following increments by the rounding of the previous one.
void check_same_noise(const Scenario& s, const Streams& st) {
  EXPECT_LT(st.spike_mismatch, 1e-9) << st.name;
  std::size_t spikes = 0;
  std::size_t carried = 0;
  for (std::size_t m = 0; m < st.spiky.size(); ++m) {
    for (int i = 0; i < 6; ++i) {
      const auto value = [i](const ImuFrame& f) { return i < 3 ? f.fog[i] : f.acc[i - 3]; };
      const float a = value(st.spiky[m]);
      const float b = value(st.clean[m]);
      if (((static_cast<unsigned>(st.spike_axes[m]) >> static_cast<unsigned>(i)) & 1U) != 0U) {
        ++spikes;
      } else if (st.increments) {
        // Each frame is within half an ulp of its carried value; the carries within half an ulp
        // of the previous frames: 2^-23 of the largest magnitude involved, twice.
        float largest = std::max(std::abs(a), std::abs(b));
        if (m > 0) {
          largest = std::max(
              {largest, std::abs(value(st.spiky[m - 1])), std::abs(value(st.clean[m - 1]))});
        }
        const double d = std::abs(static_cast<double>(a) - static_cast<double>(b));
        ASSERT_LE(d, std::ldexp(static_cast<double>(largest), -22))
            << st.name << " sample " << m << " axis " << i;
        carried += d > 0.0 ? 1U : 0U;
      } else {
        ASSERT_EQ(std::bit_cast<std::uint32_t>(a), std::bit_cast<std::uint32_t>(b))
            << st.name << " sample " << m << " axis " << i;
      }
    }
  }
  if (s.imu.spikes_per_s > 0.0) {
    EXPECT_GT(spikes, 0U);
  }
  std::printf(
      "[ figures  ] %s %s: %zu spikes; spiky and spike-free modelled values differ by the "
      "spike to %.1e relative; %zu other frame values moved by the binary32 carry\n",
      st.name.c_str(), st.increments ? "increments" : "rates", spikes, st.spike_mismatch, carried);
}

using sins::test::from_host;
using sins::test::same_bits;

template <class T>
double host(T x) {
  return sins::test::to_host(x);
}

template <class T>
sins::math::Vec3<T> decode(const float (&v)[3]) {
  sins::math::Vec3<T> out{};
  for (int k = 0; k < 3; ++k) {
    const auto c = sins::proto::from_binary32<T>(v[k]);
    EXPECT_TRUE(c.ok());
    out.v[k] = c.value;
  }
  return out;
}

// Six axes of a sample form: gyro then accelerometer.
template <class S>
struct Axes;
template <class P>
struct Axes<sins::imu::SensorSample<P>> {
  static constexpr auto gyro = &sins::imu::SensorSample<P>::gyro_radps;
  static constexpr auto accel = &sins::imu::SensorSample<P>::accel_mps2;
};
template <class P>
struct Axes<sins::imu::SensorIncrements<P>> {
  static constexpr auto gyro = &sins::imu::SensorIncrements<P>::gyro_rad;
  static constexpr auto accel = &sins::imu::SensorIncrements<P>::accel_mps;
};
template <class P>
struct Axes<sins::nav::RateSample<P>> {
  static constexpr auto gyro = &sins::nav::RateSample<P>::omega_ib_b_radps;
  static constexpr auto accel = &sins::nav::RateSample<P>::f_b_mps2;
};
template <class P>
struct Axes<sins::nav::IncrementSample<P>> {
  static constexpr auto gyro = &sins::nav::IncrementSample<P>::dtheta_b_rad;
  static constexpr auto accel = &sins::nav::IncrementSample<P>::dv_b_mps;
};

template <class S>
double axis_value(const S& s, int i) {
  return i < 3 ? host((s.*Axes<S>::gyro).v[i]) : host((s.*Axes<S>::accel).v[i - 3]);
}
template <class S>
bool same_axis(const S& a, const S& b, int i) {
  return i < 3 ? same_bits((a.*Axes<S>::gyro).v[i], (b.*Axes<S>::gyro).v[i])
               : same_bits((a.*Axes<S>::accel).v[i - 3], (b.*Axes<S>::accel).v[i - 3]);
}

// The sensor axis whose spike lands on body axis i after the seed's axes (compensation.hpp):
// omega_x = FOG_Z, omega_y = -FOG_X, omega_z = -FOG_Y; a_x = -ACC_Z, a_y = ACC_X, a_z = ACC_Y.
constexpr int kSensorAxisOfBodyAxis[6] = {2, 0, 1, 5, 3, 4};

// The figures of one triad (0 gyro, 1 accelerometer) at one place in the chain.
struct Figures {
  std::size_t injected = 0;
  std::size_t removed = 0;
  std::size_t clean_inputs = 0;
  std::size_t clean_changed = 0;
  std::size_t false_alarms = 0;  // on the spike-free stream
  std::size_t collateral = 0;    // inputs that differ without a spike on their own axis
  std::size_t collateral_flagged = 0;
  double worst_removed_over_threshold = 0.0;
  double collateral_before = 0.0;  // largest |input - spike-free| of a collateral sample
  double collateral_after = 0.0;   // largest |output - spike-free| of a collateral sample
};

// Filters `spiky` and `clean` (inputs at one place in the chain) with filter F and measures the
// outputs against `clean`. `own_spike(m, i)` says whether axis i of sample m carries its own spike.
template <class F, class S, class OwnSpike>
std::vector<Figures> measure(const typename F::thresholds_type& thresholds,
                             const std::vector<S>& spiky, const std::vector<S>& clean,
                             OwnSpike own_spike) {
  using Traits = sins::imu::OutlierSampleTraits<S>;
  const double threshold[2] = {host(thresholds.*Traits::gyro_threshold),
                               host(thresholds.*Traits::accel_threshold)};
  F on_spiky(thresholds);
  F on_clean(thresholds);
  std::vector<Figures> triads(2);
  const std::size_t n = spiky.size();
  constexpr std::size_t d = F::delay_samples;
  for (std::size_t call = 0; call < n; ++call) {
    const auto a = on_spiky.filter(spiky[call]);
    const auto b = on_clean.filter(clean[call]);
    if (call < d + kStartSamples) {
      continue;
    }
    const std::size_t m = call - d;
    for (int i = 0; i < 6; ++i) {
      Figures& f = triads[i < 3 ? 0U : 1U];
      const double limit = threshold[i < 3 ? 0 : 1];
      const bool flagged =
          ((static_cast<unsigned>(a.replaced) >> static_cast<unsigned>(i)) & 1U) != 0U;
      f.false_alarms +=
          ((static_cast<unsigned>(b.replaced) >> static_cast<unsigned>(i)) & 1U) != 0U ? 1U : 0U;
      const double error = axis_value(a.sample, i) - axis_value(clean[m], i);
      if (same_axis(spiky[m], clean[m], i)) {
        ++f.clean_inputs;
        f.clean_changed += flagged || !same_axis(a.sample, clean[m], i) ? 1U : 0U;
      } else if (own_spike(m, i)) {
        ++f.injected;
        f.removed += flagged && std::abs(error) <= limit ? 1U : 0U;
        f.worst_removed_over_threshold =
            std::max(f.worst_removed_over_threshold, std::abs(error) / limit);
      } else {
        ++f.collateral;
        f.collateral_flagged += flagged ? 1U : 0U;
        f.collateral_after = std::max(f.collateral_after, std::abs(error));
        f.collateral_before = std::max(f.collateral_before,
                                       std::abs(axis_value(spiky[m], i) - axis_value(clean[m], i)));
      }
    }
  }
  return triads;
}

// One line per triad: "[ figures  ] <scenario> <form> <preset> <place> <triad>: ...".
void print(const Streams& st, const char* preset, const char* place,
           const std::vector<Figures>& triads) {
  static const char* const names[2] = {"gyro", "accel"};
  for (std::size_t t = 0; t < 2; ++t) {
    const Figures& f = triads[t];
    const double percent =
        f.injected > 0 ? 100.0 * static_cast<double>(f.removed) / static_cast<double>(f.injected)
                       : 100.0;
    std::printf(
        "[ figures  ] %s %s %s %s %s: spikes injected %zu, removed %zu (%.2f %%), clean samples "
        "changed %zu of %zu, false alarms without spikes %zu, largest |replaced - spike-free| "
        "%.2f T",
        st.name.c_str(), st.increments ? "increments" : "rates", preset, place, names[t],
        f.injected, f.removed, percent, f.clean_changed, f.clean_inputs, f.false_alarms,
        f.worst_removed_over_threshold);
    if (f.collateral > 0) {
      std::printf(
          "; %zu collateral samples (size effect or binary32 carry), %zu flagged, off by up "
          "to %.3g before and %.3g after the filter",
          f.collateral, f.collateral_flagged, f.collateral_before, f.collateral_after);
    }
    std::printf("\n");
  }
}

// The requirement: >= 99 % of the injected spikes removed and no clean sample changed; and no
// flag at all on the spike-free stream.
void expect_requirement(const Streams& st, const char* preset, const char* place, const Figures& f,
                        const char* triad) {
  EXPECT_GE(static_cast<double>(f.removed), 0.99 * static_cast<double>(f.injected))
      << st.name << " " << preset << " " << place << " " << triad;
  EXPECT_EQ(f.clean_changed, 0U) << st.name << " " << preset << " " << place << " " << triad;
  EXPECT_EQ(f.false_alarms, 0U) << st.name << " " << preset << " " << place << " " << triad;
}

// Raw: both triads meet the requirement. Compensated: the gyros do (the compensation only permutes
// their axes); the accelerometers carry the size effect's differentiated gyro noise and spikes,
// which the figures show (docs/outlier-filter.md, "Where in the chain").
void expect_place(const Streams& st, const char* preset, const char* place,
                  const std::vector<Figures>& triads, bool accel_too) {
  expect_requirement(st, preset, place, triads[0], "gyro");
  if (accel_too) {
    expect_requirement(st, preset, place, triads[1], "accel");
  }
}

template <class P>
void run_rates(const Streams& st, const char* preset) {
  using Raw = sins::imu::SensorSample<P>;
  std::vector<Raw> spiky;
  std::vector<Raw> clean;
  for (std::size_t m = 0; m < st.spiky.size(); ++m) {
    spiky.push_back(
        {decode<typename P::rate>(st.spiky[m].fog), decode<typename P::accel>(st.spiky[m].acc)});
    clean.push_back(
        {decode<typename P::rate>(st.clean[m].fog), decode<typename P::accel>(st.clean[m].acc)});
  }
  const auto thresholds = sins::imu::seed_rate_outlier_thresholds<P>();
  const auto own_raw = [&](std::size_t m, int i) {
    return ((static_cast<unsigned>(st.spike_axes[m]) >> static_cast<unsigned>(i)) & 1U) != 0U;
  };
  const auto raw =
      measure<sins::imu::SensorRateOutlierFilter<P>>(thresholds, spiky, clean, own_raw);
  print(st, preset, "raw", raw);
  expect_place(st, preset, "raw", raw, true);

  const auto params = sins::imu::seed_unit<P>(from_host<typename P::time>(st.tau_s));
  sins::imu::Compensator<P> comp_spiky(params);
  sins::imu::Compensator<P> comp_clean(params);
  std::vector<sins::nav::RateSample<P>> body_spiky;
  std::vector<sins::nav::RateSample<P>> body_clean;
  for (std::size_t m = 0; m < spiky.size(); ++m) {
    body_spiky.push_back(comp_spiky.compensate(spiky[m]));
    body_clean.push_back(comp_clean.compensate(clean[m]));
  }
  const auto own_body = [&](std::size_t m, int i) {
    return ((static_cast<unsigned>(st.spike_axes[m]) >>
             static_cast<unsigned>(kSensorAxisOfBodyAxis[i])) &
            1U) != 0U;
  };
  const auto body =
      measure<sins::imu::RateOutlierFilter<P>>(thresholds, body_spiky, body_clean, own_body);
  print(st, preset, "compensated", body);
  expect_place(st, preset, "compensated", body, false);

  // What the navigation sees with the filter ahead of the Compensator: the compensated filtered
  // stream against the compensated spike-free one (sample m of the filter output is input m).
  sins::imu::SensorRateOutlierFilter<P> filter(thresholds);
  sins::imu::Compensator<P> comp_filtered(params);
  sins::imu::Compensator<P> comp_reference(params);
  double worst_after[2] = {0.0, 0.0};
  double worst_before[2] = {0.0, 0.0};
  for (std::size_t call = 0; call < spiky.size(); ++call) {
    const auto o = filter.filter(spiky[call]);
    if (!o.valid) {
      continue;
    }
    const std::size_t m = call - sins::imu::SensorRateOutlierFilter<P>::delay_samples;
    const auto nav_in = comp_filtered.compensate(o.sample);
    const auto reference = comp_reference.compensate(clean[m]);
    if (m < kStartSamples) {
      continue;
    }
    for (int i = 0; i < 6; ++i) {
      const int t = i < 3 ? 0 : 1;
      worst_after[t] =
          std::max(worst_after[t], std::abs(axis_value(nav_in, i) - axis_value(reference, i)));
      worst_before[t] = std::max(
          worst_before[t], std::abs(axis_value(body_spiky[m], i) - axis_value(body_clean[m], i)));
    }
  }
  std::printf(
      "[ figures  ] %s rates %s raw, then compensated (the navigation's input): largest difference "
      "to the spike-free stream: omega %.3g rad/s (unfiltered %.3g), f %.3g m/s^2 (unfiltered "
      "%.3g)\n",
      st.name.c_str(), preset, worst_after[0], worst_before[0], worst_after[1], worst_before[1]);
  EXPECT_LE(worst_after[0], host(thresholds.gyro_radps)) << st.name << " " << preset;
  EXPECT_LE(worst_after[1], host(thresholds.accel_mps2)) << st.name << " " << preset;
}

template <class P>
void run_increments(const Streams& st, const char* preset) {
  using Raw = sins::imu::SensorIncrements<P>;
  std::vector<Raw> spiky;
  std::vector<Raw> clean;
  for (std::size_t m = 0; m < st.spiky.size(); ++m) {
    spiky.push_back(
        {decode<typename P::angle>(st.spiky[m].fog), decode<typename P::vel>(st.spiky[m].acc)});
    clean.push_back(
        {decode<typename P::angle>(st.clean[m].fog), decode<typename P::vel>(st.clean[m].acc)});
  }
  const auto tau = from_host<typename P::time>(st.tau_s);
  const auto thresholds = sins::imu::seed_increment_outlier_thresholds<P>(tau);
  const auto own_raw = [&](std::size_t m, int i) {
    return ((static_cast<unsigned>(st.spike_axes[m]) >> static_cast<unsigned>(i)) & 1U) != 0U;
  };
  const auto raw =
      measure<sins::imu::SensorIncrementOutlierFilter<P>>(thresholds, spiky, clean, own_raw);
  print(st, preset, "raw", raw);
  expect_place(st, preset, "raw", raw, true);

  const auto params = sins::imu::seed_unit<P>(tau);
  sins::imu::Compensator<P> comp_spiky(params);
  sins::imu::Compensator<P> comp_clean(params);
  std::vector<sins::nav::IncrementSample<P>> body_spiky;
  std::vector<sins::nav::IncrementSample<P>> body_clean;
  for (std::size_t m = 0; m < spiky.size(); ++m) {
    body_spiky.push_back(comp_spiky.compensate_increments(spiky[m]));
    body_clean.push_back(comp_clean.compensate_increments(clean[m]));
  }
  const auto own_body = [&](std::size_t m, int i) {
    return ((static_cast<unsigned>(st.spike_axes[m]) >>
             static_cast<unsigned>(kSensorAxisOfBodyAxis[i])) &
            1U) != 0U;
  };
  const auto body =
      measure<sins::imu::IncrementOutlierFilter<P>>(thresholds, body_spiky, body_clean, own_body);
  print(st, preset, "compensated", body);
  expect_place(st, preset, "compensated", body, false);
}

void run_all_presets(const Streams& st) {
  if (st.increments) {
    run_increments<PresetF32>(st, "f32");
    run_increments<PresetF64>(st, "f64");
    run_increments<PresetQ64>(st, "q64");
  } else {
    run_rates<PresetF32>(st, "f32");
    run_rates<PresetF64>(st, "f64");
    run_rates<PresetQ64>(st, "q64");
  }
}

constexpr double kTestSpikesPerS = 5.0;

// The laboratory case: standing still, the seed's noise, spikes at 5/s per axis, 3 minutes.
TEST(OutlierFilterOnSpikeModel, StationaryLab) {
  Scenario s = example("stationary_lab");
  ASSERT_GT(s.imu.spikes_per_s, 0.0);
  s.imu.spikes_per_s = kTestSpikesPerS;
  const Streams st = make_streams(s, "stationary_lab", 1, 180000, false);
  check_same_noise(s, st);
  run_all_presets(st);
}

// The SAR flight from 200 s to 380 s: wobble, the 3 deg/s turn (240-302 s) and wobble again. Seed
// 2: both example files use seed 1, which would repeat the laboratory case's noise and spikes.
TEST(OutlierFilterOnSpikeModel, SarFlightWobbleAndTurn) {
  Scenario s = example("sar_flight");
  ASSERT_GT(s.imu.spikes_per_s, 0.0);
  s.imu.spikes_per_s = kTestSpikesPerS;
  s.seed = 2;
  const Streams st = make_streams(s, "sar_flight", 200001, 380000, false);
  check_same_noise(s, st);
  run_all_presets(st);
}

// The same flight as increments (a rate-integrating sensor's output), 60 s around the turn's start.
TEST(OutlierFilterOnSpikeModel, SarFlightIncrements) {
  Scenario s = example("sar_flight");
  s.imu.spikes_per_s = kTestSpikesPerS;
  s.seed = 3;
  s.imu.output = sins::sim::ImuOutputKind::increments;
  const Streams st = make_streams(s, "sar_flight", 220001, 280000, true);
  check_same_noise(s, st);
  run_all_presets(st);
}

// 10 Hz coning of 1 deg with the seed's noise and no spikes, as rates and as increments (the
// scenario's own output): the filter changes nothing.
TEST(OutlierFilterOnSpikeModel, ConingWithNoiseIsNotChanged) {
  Scenario s = example("coning");
  s.imu.gyro_noise_dps = 0.0013;
  s.imu.accel_noise_mps2 = 0.003;
  s.imu.spikes_per_s = 0.0;
  const auto n = static_cast<std::uint64_t>(std::llround(s.duration_s * s.rate_hz));
  for (const bool increments : {false, true}) {
    const Streams st = make_streams(s, "coning", 1, n, increments);
    check_same_noise(s, st);
    run_all_presets(st);
  }
}

}  // namespace
