// SensorModel (sins_sim/sensor_model.hpp): error sources, reproducibility, the frame stream.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sins/imu/compensation.hpp"
#include "sins/nav/preset.hpp"
#include "sins/proto/imu_frame.hpp"
#include "sins_sim/sensor_model.hpp"
#include "sins_test/errors.hpp"

namespace {

using sins::proto::ImuFrame;
using sins::sim::BodyIncrementKinematics;
using sins::sim::BodyKinematics;
using sins::sim::ImuOutput;
using sins::sim::SensorErrorConfig;
using sins::sim::SensorModel;

constexpr double rate_hz = 1000.0;
constexpr double tau = 1.0 / rate_hz;
constexpr double deg = std::numbers::pi / 180.0;
constexpr double deg_per_hour = deg / 3600.0;

// A level, stationary-looking body: Earth rate at 45 deg and gravity up (body y is up).
BodyKinematics level_body() {
  BodyKinematics b;
  b.at_t.omega_ib_b_radps = Eigen::Vector3d(5.156e-5, 5.156e-5, 0.0);
  b.at_t.f_b_mps2 = Eigen::Vector3d(0.0, 9.80665, 0.0);
  return b;
}

// A slowly turning body at sample m (exercises every axis).
BodyKinematics turning_body(int m) {
  const double t = m * tau;
  BodyKinematics b;
  b.at_t.omega_ib_b_radps =
      Eigen::Vector3d(0.1 * std::sin(2.0 * t), 0.3 + 0.05 * std::cos(3.0 * t), -0.02);
  b.omega_dot_b_radps2 = Eigen::Vector3d(0.2 * std::cos(2.0 * t), -0.15 * std::sin(3.0 * t), 0.0);
  b.at_t.f_b_mps2 = Eigen::Vector3d(1.0 + 0.5 * std::sin(t), 9.80665, -0.3 * std::cos(t));
  return b;
}

BodyIncrementKinematics turning_increment(int m) {
  const BodyKinematics b0 = turning_body(m - 1);
  const BodyKinematics b1 = turning_body(m);
  BodyIncrementKinematics inc;
  // Trapezoid increments: the model needs only a consistent exact input, not this exact motion.
  inc.over_interval.dtheta_b_rad =
      0.5 * tau * (b0.at_t.omega_ib_b_radps + b1.at_t.omega_ib_b_radps);
  inc.over_interval.dv_b_mps = 0.5 * tau * (b0.at_t.f_b_mps2 + b1.at_t.f_b_mps2);
  inc.omega_begin_b_radps = b0.at_t.omega_ib_b_radps;
  inc.omega_end_b_radps = b1.at_t.omega_ib_b_radps;
  return inc;
}

struct Stats {
  double n = 0.0;
  double sum = 0.0;
  double sum2 = 0.0;
  void add(double x) {
    n += 1.0;
    sum += x;
    sum2 += x * x;
  }
  double mean() const { return sum / n; }
  double sigma() const { return std::sqrt(sum2 / n - mean() * mean()); }
};

// Neumaier's compensated sum: a reference sum with an error near one rounding of the total.
struct CompensatedSum {
  double sum = 0.0;
  double carry = 0.0;
  void add(double x) {
    const double t = sum + x;
    carry += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + carry; }
};

SensorErrorConfig seed_noise() {
  SensorErrorConfig cfg;
  cfg.gyro.white_noise_sigma_radps = 0.0013 * deg;  // the seed's 0.001-0.0016 deg/s at 1 kHz
  cfg.accel.white_noise_sigma_mps2 = 0.003;         // the seed's 0.0025-0.0035 m/s^2
  return cfg;
}

TEST(SensorModel, WhiteNoiseSigmaPerSampleWithinTwoPercent) {
  const SensorErrorConfig cfg = seed_noise();
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 7U);
  Stats gyro[3];
  Stats accel[3];
  const int n = 100000;
  for (int m = 0; m < n; ++m) {
    const auto s = model.next(level_body());
    for (int i = 0; i < 3; ++i) {
      gyro[i].add(s.modelled.gyro(i) - s.exact.gyro(i));
      accel[i].add(s.modelled.accel(i) - s.exact.accel(i));
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double sg = cfg.gyro.white_noise_sigma_radps;
    const double sa = cfg.accel.white_noise_sigma_mps2;
    EXPECT_NEAR(gyro[i].sigma() / sg, 1.0, 0.02) << "FOG axis " << i;
    EXPECT_NEAR(accel[i].sigma() / sa, 1.0, 0.02) << "ACC axis " << i;
    EXPECT_LT(std::abs(gyro[i].mean()), 5.0 * sg / std::sqrt(n));
    EXPECT_LT(std::abs(accel[i].mean()), 5.0 * sa / std::sqrt(n));
  }
}

TEST(SensorModel, WhiteNoiseOnIncrementsIsSigmaTimesTau) {
  const SensorErrorConfig cfg = seed_noise();
  SensorModel model(cfg, ImuOutput::increments, rate_hz, 7U);
  Stats gyro[3];
  Stats accel[3];
  for (int m = 1; m <= 100000; ++m) {
    const auto s = model.next(turning_increment(m));
    for (int i = 0; i < 3; ++i) {
      gyro[i].add((s.modelled.gyro(i) - s.exact.gyro(i)) / tau);
      accel[i].add((s.modelled.accel(i) - s.exact.accel(i)) / tau);
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(gyro[i].sigma() / cfg.gyro.white_noise_sigma_radps, 1.0, 0.02) << i;
    EXPECT_NEAR(accel[i].sigma() / cfg.accel.white_noise_sigma_mps2, 1.0, 0.02) << i;
  }
}

// Every error source on, with figures of the seed's unit.
SensorErrorConfig everything_on() {
  SensorErrorConfig cfg = seed_noise();
  cfg.gyro.bias_body_radps = Eigen::Vector3d(-0.52034, -0.213434, 0.007713) * deg_per_hour;
  cfg.accel.bias_body_mps2 = Eigen::Vector3d(0.044248, -0.000294, 0.009820);
  cfg.gyro.scale_misalignment << 1e-4, 2e-5, -1e-5, -3e-5, -2e-4, 4e-5, 1e-5, 5e-5, 3e-4;
  cfg.accel.scale_misalignment << -2e-4, 1e-5, 3e-5, 2e-5, 1e-4, -4e-5, -1e-5, 2e-5, 2e-4;
  cfg.gyro.bias_instability_sigma_radps = 0.01 * deg_per_hour;
  cfg.gyro.bias_instability_correlation_s = 100.0;
  cfg.accel.bias_instability_sigma_mps2 = 1e-4;
  cfg.accel.bias_instability_correlation_s = 100.0;
  cfg.gyro.rate_random_walk_radps_per_sqrt_s = 1e-8;
  cfg.accel.accel_random_walk_mps2_per_sqrt_s = 1e-6;
  cfg.gyro.spikes_per_s = 2.0;
  cfg.gyro.spike_amplitude_radps = 0.01;
  cfg.accel.spikes_per_s = 2.0;
  cfg.accel.spike_amplitude_mps2 = 0.5;
  cfg.gyro.saturation_radps = 8.0;
  cfg.accel.saturation_mps2 = 150.0;
  cfg.gyro.lsb_rate_radps = std::ldexp(1.0, -30);
  cfg.accel.lsb_rate_mps2 = std::ldexp(1.0, -24);
  return cfg;
}

// Index of byte k of frame m in a byte stream.
std::size_t at(int m, int k) {
  return 32U * static_cast<std::size_t>(m) + static_cast<std::size_t>(k);
}

std::vector<std::uint8_t> stream_of(const SensorErrorConfig& cfg, std::uint64_t seed, int n) {
  SensorModel model(cfg, ImuOutput::rates, rate_hz, seed);
  std::vector<std::uint8_t> bytes;
  for (int m = 0; m < n; ++m) {
    sins::sim::append_imu_frame(model.next_frame(turning_body(m)), bytes);
  }
  return bytes;
}

TEST(SensorModel, SeededRunsAreReproducibleAndSeedsDiffer) {
  const SensorErrorConfig cfg = everything_on();
  const int n = 3000;
  const std::vector<std::uint8_t> a = stream_of(cfg, 42U, n);
  const std::vector<std::uint8_t> b = stream_of(cfg, 42U, n);
  const std::vector<std::uint8_t> c = stream_of(cfg, 43U, n);
  ASSERT_EQ(a.size(), 32U * n);
  EXPECT_EQ(a, b);
  int frames_differing = 0;
  for (int m = 0; m < n; ++m) {
    for (int k = 4; k < 28; ++k) {
      if (a[at(m, k)] != c[at(m, k)]) {
        ++frames_differing;
        break;
      }
    }
  }
  EXPECT_EQ(frames_differing, n);  // every frame's payload differs between the seeds
}

TEST(SensorModel, SwitchingSpikesOnLeavesTheNoiseRealisationUnchanged) {
  SensorErrorConfig quiet = seed_noise();
  SensorErrorConfig spiky = quiet;
  spiky.gyro.spikes_per_s = 50.0;
  spiky.gyro.spike_amplitude_radps = 0.05;
  SensorModel a(quiet, ImuOutput::rates, rate_hz, 3U);
  SensorModel b(spiky, ImuOutput::rates, rate_hz, 3U);
  int spiked = 0;
  for (int m = 0; m < 20000; ++m) {
    const auto sa = a.next(level_body());
    const auto sb = b.next(level_body());
    EXPECT_EQ(sa.modelled.accel, sb.modelled.accel);
    for (int i = 0; i < 3; ++i) {
      const double d = sb.modelled.gyro(i) - sa.modelled.gyro(i);
      if (d != 0.0) {
        ++spiked;
        ASSERT_NEAR(std::abs(d), 0.05, 1e-15);
      }
    }
  }
  EXPECT_GT(spiked, 0);
}

TEST(SensorModel, SpikeRateIsWithinStatisticalBounds) {
  SensorErrorConfig cfg;
  cfg.gyro.spikes_per_s = 20.0;
  cfg.gyro.spike_amplitude_radps = 0.1;
  cfg.accel.spikes_per_s = 5.0;
  cfg.accel.spike_amplitude_mps2 = 2.0;
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 11U);
  const int n = 100000;  // 100 s
  int gyro_spikes[3] = {0, 0, 0};
  int accel_spikes[3] = {0, 0, 0};
  int gyro_positive = 0;
  for (int m = 0; m < n; ++m) {
    const auto s = model.next(level_body());
    for (int i = 0; i < 3; ++i) {
      const double dg = s.modelled.gyro(i) - s.exact.gyro(i);
      const double da = s.modelled.accel(i) - s.exact.accel(i);
      if (dg != 0.0) {
        ASSERT_NEAR(std::abs(dg), 0.1, 1e-15);
        ++gyro_spikes[i];
        gyro_positive += dg > 0.0 ? 1 : 0;
      }
      if (da != 0.0) {
        ASSERT_NEAR(std::abs(da), 2.0, 1e-14);
        ++accel_spikes[i];
      }
    }
  }
  // Spiked samples per axis ~ Binomial(n, p), p = 1 - exp(-rate tau); allow 5 sigma.
  const auto check = [n](const int(&count)[3], double rate) {
    const double p = -std::expm1(-rate * tau);
    const double expected = n * p;
    const double sigma = std::sqrt(n * p * (1.0 - p));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(count[i], expected, 5.0 * sigma) << "rate " << rate << " axis " << i;
    }
  };
  check(gyro_spikes, 20.0);
  check(accel_spikes, 5.0);
  const int total = gyro_spikes[0] + gyro_spikes[1] + gyro_spikes[2];
  EXPECT_NEAR(gyro_positive, 0.5 * total, 5.0 * 0.5 * std::sqrt(total));  // signs balanced
}

TEST(SensorModel, SaturationClampsAndSetsTheStatusBit) {
  SensorErrorConfig cfg;
  cfg.size_effect = false;
  cfg.gyro.saturation_radps = 1.0;
  cfg.accel.saturation_mps2 = 50.0;
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 1U);
  BodyKinematics b = level_body();
  auto s = model.next(b);
  EXPECT_EQ(s.frame.status, 0U);
  b.at_t.omega_ib_b_radps = Eigen::Vector3d(2.0, 0.0, -0.5);  // FOG_Z = 2 > 1
  s = model.next(b);
  EXPECT_EQ(s.frame.status, ImuFrame::status_gyro_saturated);
  EXPECT_EQ(s.frame.fog[2], 1.0F);
  EXPECT_EQ(s.frame.fog[1], 0.5F);  // FOG_Y = -omega_z, inside the range
  b.at_t.omega_ib_b_radps = Eigen::Vector3d::Zero();
  b.at_t.f_b_mps2 = Eigen::Vector3d(0.0, -100.0, 0.0);  // ACC_X = -100 < -50
  s = model.next(b);
  EXPECT_EQ(s.frame.status, ImuFrame::status_accel_saturated);
  EXPECT_EQ(s.frame.acc[0], -50.0F);
  // Increments: the range applies to the mean rate, |d| <= L tau.
  SensorModel inc(cfg, ImuOutput::increments, rate_hz, 1U);
  BodyIncrementKinematics d;
  d.over_interval.dtheta_b_rad = Eigen::Vector3d(0.0, -3.0 * tau, 0.0);  // FOG_X = 3 tau
  const auto si = inc.next(d);
  EXPECT_EQ(si.frame.status, ImuFrame::status_gyro_saturated | ImuFrame::status_increments);
  EXPECT_EQ(si.modelled.gyro(0), tau);
}

TEST(SensorModel, QuantisedIncrementsDoNotAccumulateTheRoundingError) {
  SensorErrorConfig cfg;
  cfg.gyro.lsb_increment_rad = std::ldexp(1.0, -20);   // 9.5e-7 rad
  cfg.accel.lsb_increment_mps = std::ldexp(1.0, -16);  // 1.5e-5 m/s
  SensorModel model(cfg, ImuOutput::increments, rate_hz, 1U);
  CompensatedSum exact[6];
  double modelled[6] = {};
  double decoded[6] = {};
  for (int m = 1; m <= 100000; ++m) {
    const auto s = model.next(turning_increment(m));
    for (int i = 0; i < 3; ++i) {
      exact[i].add(s.exact.gyro(i));
      exact[3 + i].add(s.exact.accel(i));
      // Multiples of the LSB: these sums are exact in double.
      modelled[i] += s.modelled.gyro(i);
      modelled[3 + i] += s.modelled.accel(i);
      decoded[i] += static_cast<double>(s.frame.fog[i]);
      decoded[3 + i] += static_cast<double>(s.frame.acc[i]);
      ASSERT_EQ(std::fmod(s.modelled.gyro(i), cfg.gyro.lsb_increment_rad), 0.0);
      ASSERT_EQ(static_cast<double>(s.frame.fog[i]), s.modelled.gyro(i));  // exact in binary32
    }
  }
  for (int i = 0; i < 6; ++i) {
    const double lsb = i < 3 ? cfg.gyro.lsb_increment_rad : cfg.accel.lsb_increment_mps;
    EXPECT_LE(std::abs(modelled[i] - exact[i].value()), lsb) << "channel " << i;
    EXPECT_LE(std::abs(decoded[i] - exact[i].value()), lsb) << "channel " << i;
  }
  // A rate-style quantiser would lose 0.3 LSB on every sample of a constant 0.3-LSB increment;
  // the counter emits one LSB about every 3.3 samples instead.
  SensorModel constant(cfg, ImuOutput::increments, rate_hz, 1U);
  BodyIncrementKinematics tiny;
  tiny.over_interval.dtheta_b_rad = Eigen::Vector3d(0.0, 0.0, 0.3 * cfg.gyro.lsb_increment_rad);
  double sum_y = 0.0;  // FOG_Y = -dtheta_z
  for (int m = 0; m < 100000; ++m) {
    sum_y += constant.next(tiny).modelled.gyro(1);
  }
  EXPECT_LE(std::abs(sum_y - (-0.3 * cfg.gyro.lsb_increment_rad * 100000)),
            cfg.gyro.lsb_increment_rad);
}

TEST(SensorModel, QuantisedRatesRoundToTheNearestLsb) {
  SensorErrorConfig cfg = seed_noise();
  cfg.gyro.lsb_rate_radps = 1e-5;  // coarser than the noise, not a power of two
  cfg.accel.lsb_rate_mps2 = std::ldexp(1.0, -10);
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 5U);
  SensorErrorConfig noise_only = seed_noise();
  SensorModel twin(noise_only, ImuOutput::rates, rate_hz, 5U);
  for (int m = 0; m < 20000; ++m) {
    const auto s = model.next(turning_body(m));
    const auto t = twin.next(turning_body(m));
    for (int i = 0; i < 3; ++i) {
      const double k = std::nearbyint(t.modelled.gyro(i) / 1e-5);  // half to even
      ASSERT_EQ(s.modelled.gyro(i), k * 1e-5);
      ASSERT_LE(std::abs(s.modelled.gyro(i) - t.modelled.gyro(i)), 0.5e-5 * (1.0 + 1e-12));
      ASSERT_LE(std::abs(s.modelled.accel(i) - t.modelled.accel(i)), 0.5 * cfg.accel.lsb_rate_mps2);
    }
  }
}

TEST(SensorModel, RateFramesRoundTripThroughTheKernelDecoder) {
  SensorErrorConfig cfg = everything_on();
  cfg.first_sequence = 250;
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 9U);
  std::vector<std::uint8_t> bytes;
  std::vector<sins::sim::SensorSample> samples;
  const int n = 600;
  for (int m = 0; m < n; ++m) {
    samples.push_back(model.next(turning_body(m)));
    sins::sim::append_imu_frame(samples.back().frame, bytes);
  }
  ASSERT_EQ(bytes.size(), 32U * n);
  for (int m = 0; m < n; ++m) {
    std::uint8_t raw[32];
    for (int k = 0; k < 32; ++k) {
      raw[k] = bytes[at(m, k)];
    }
    ImuFrame f{};
    ASSERT_EQ(sins::proto::decode_imu_frame(raw, f), sins::proto::FrameCheck::ok) << m;
    EXPECT_EQ(f.sequence, (250 + m) % 256);
    EXPECT_EQ(f.status & ImuFrame::status_increments, 0U);
    EXPECT_EQ(f.temperature_centi_c, 2500);
    const auto& s = samples[static_cast<std::size_t>(m)];
    for (int i = 0; i < 3; ++i) {
      // The frame carries the modelled value rounded once to binary32.
      EXPECT_EQ(f.fog[i], static_cast<float>(s.modelled.gyro(i))) << m;
      EXPECT_EQ(f.acc[i], static_cast<float>(s.modelled.accel(i))) << m;
      EXPECT_LE(std::abs(f.acc[i] - s.modelled.accel(i)),
                0.5 * std::ldexp(1.0, std::ilogb(s.modelled.accel(i)) - 23));
    }
  }
  // The stream writer gives the same bytes.
  std::ostringstream os(std::ios::binary);
  for (const auto& s : samples) {
    sins::sim::write_imu_frame(s.frame, os);
  }
  const std::string written = os.str();
  ASSERT_EQ(written.size(), bytes.size());
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), written.begin(),
                         [](std::uint8_t a, char b) { return a == static_cast<std::uint8_t>(b); }));
}

TEST(SensorModel, IncrementFramesCarryTheBinary32Rounding) {
  const SensorErrorConfig cfg = seed_noise();
  SensorModel model(cfg, ImuOutput::increments, rate_hz, 9U);
  CompensatedSum modelled[3];
  CompensatedSum sent[3];
  double largest_step_error = 0.0;
  for (int m = 1; m <= 100000; ++m) {
    const auto s = model.next(turning_increment(m));
    ASSERT_EQ(s.frame.status, ImuFrame::status_increments);
    for (int i = 0; i < 3; ++i) {
      modelled[i].add(s.modelled.gyro(i));
      sent[i].add(static_cast<double>(s.frame.fog[i]));
      // Each frame differs from the modelled increment by at most this and the previous
      // sample's rounding: within 1e-7 relative (|increment| here is ~3e-4 rad).
      largest_step_error =
          std::max(largest_step_error, std::abs(s.frame.fog[i] - s.modelled.gyro(i)));
    }
  }
  EXPECT_LE(largest_step_error, 4e-11);
  for (int i = 0; i < 3; ++i) {
    // The sums agree within one binary32 rounding of one increment (not 10^5 of them).
    EXPECT_LE(std::abs(sent[i].value() - modelled[i].value()), 3e-11) << i;
  }
}

// The kernel's seed unit with the lever arms at zero: for models built with size_effect = false.
sins::imu::CompensationParameters<sins::nav::PresetF64> unit_without_size_effect() {
  auto params = sins::imu::seed_unit<sins::nav::PresetF64>(tau);
  for (int k = 0; k < 3; ++k) {
    params.lever_m[k] = {};
    params.lever_over_tau_mps[k] = {};
  }
  return params;
}

TEST(SensorModel, BodyAxisBiasComesBackInBodyAxesThroughTheKernel) {
  SensorErrorConfig cfg;
  cfg.size_effect = false;
  // The seed's calibration file (gyro in deg/h).
  const Eigen::Vector3d gyro_bias = Eigen::Vector3d(-0.52034, -0.213434, 0.007713) * deg_per_hour;
  const Eigen::Vector3d accel_bias(0.044248, -0.000294, 0.009820);
  cfg.gyro.bias_body_radps = gyro_bias;
  cfg.accel.bias_body_mps2 = accel_bias;
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 1U);
  sins::imu::Compensator<sins::nav::PresetF64> comp(unit_without_size_effect());
  const BodyKinematics b = level_body();
  for (int m = 0; m < 5; ++m) {
    const auto s = model.next(b);
    const auto out =
        comp.compensate({{{s.modelled.gyro(0), s.modelled.gyro(1), s.modelled.gyro(2)}},
                         {{s.modelled.accel(0), s.modelled.accel(1), s.modelled.accel(2)}}});
    for (int k = 0; k < 3; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      EXPECT_NEAR(out.omega_ib_b_radps.v[ku] - b.at_t.omega_ib_b_radps(k), gyro_bias(k), 1e-18);
      EXPECT_NEAR(out.f_b_mps2.v[ku] - b.at_t.f_b_mps2(k), accel_bias(k), 1e-14);
    }
  }
}

TEST(SensorModel, ScaleAndMisalignmentAreInvertedByTheKernelCalibration) {
  SensorErrorConfig cfg = everything_on();
  SensorErrorConfig only_s;
  only_s.size_effect = false;
  only_s.gyro.scale_misalignment = cfg.gyro.scale_misalignment;
  only_s.accel.scale_misalignment = cfg.accel.scale_misalignment;
  SensorModel model(only_s, ImuOutput::rates, rate_hz, 1U);
  auto params = unit_without_size_effect();
  const Eigen::Matrix3d mg =
      (Eigen::Matrix3d::Identity() + only_s.gyro.scale_misalignment).inverse();
  const Eigen::Matrix3d ma =
      (Eigen::Matrix3d::Identity() + only_s.accel.scale_misalignment).inverse();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      params.gyro.inverse_scale.m[i][j] = mg(i, j);
      params.accel.inverse_scale.m[i][j] = ma(i, j);
    }
  }
  sins::imu::Compensator<sins::nav::PresetF64> comp(params);
  for (int m = 0; m < 100; ++m) {
    const BodyKinematics b = turning_body(m);
    const auto s = model.next(b);
    EXPECT_LE((s.modelled.gyro - s.exact.gyro - only_s.gyro.scale_misalignment * s.exact.gyro)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-16);
    const auto out =
        comp.compensate({{{s.modelled.gyro(0), s.modelled.gyro(1), s.modelled.gyro(2)}},
                         {{s.modelled.accel(0), s.modelled.accel(1), s.modelled.accel(2)}}});
    for (int k = 0; k < 3; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      EXPECT_NEAR(out.omega_ib_b_radps.v[ku], b.at_t.omega_ib_b_radps(k), 1e-15);
      EXPECT_NEAR(out.f_b_mps2.v[ku], b.at_t.f_b_mps2(k), 1e-14);
    }
  }
}

TEST(SensorModel, GaussMarkovBiasHasItsSigmaAndCorrelation) {
  SensorErrorConfig cfg;
  cfg.gyro.bias_instability_sigma_radps = 1e-4;
  cfg.gyro.bias_instability_correlation_s = 0.01;  // 10 samples
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 21U);
  const int n = 100000;
  Stats st;
  double lag1 = 0.0;
  double prev = 0.0;
  for (int m = 0; m < n; ++m) {
    const auto s = model.next(level_body());
    const double b = s.modelled.gyro(0) - s.exact.gyro(0);
    st.add(b);
    if (m > 0) {
      lag1 += b * prev;
    }
    prev = b;
  }
  const double var = st.sigma() * st.sigma();
  EXPECT_NEAR(st.sigma() / 1e-4, 1.0, 0.05);  // ~5000 correlation times: sigma to ~1 %
  EXPECT_NEAR(lag1 / (n - 1) / var, std::exp(-0.1), 0.01);
}

TEST(SensorModel, RandomWalkStepsHaveSigmaKSqrtTau) {
  SensorErrorConfig cfg;
  cfg.accel.accel_random_walk_mps2_per_sqrt_s = 2e-4;
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 13U);
  Stats steps;
  double prev = 0.0;  // the walk starts at 0
  for (int m = 0; m < 100000; ++m) {
    const auto s = model.next(level_body());
    const double b = s.modelled.accel(1) - s.exact.accel(1);
    steps.add(b - prev);
    prev = b;
  }
  EXPECT_NEAR(steps.sigma() / (2e-4 * std::sqrt(tau)), 1.0, 0.02);
}

TEST(SensorModel, SwitchesTurnSourcesOff) {
  SensorErrorConfig cfg = everything_on();
  for (auto* on : {&cfg.gyro.enabled, &cfg.accel.enabled}) {
    *on = {false, false, false, false, false, false, false, false};
  }
  cfg.size_effect = false;
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 1U);
  for (int m = 0; m < 1000; ++m) {
    const auto s = model.next(turning_body(m));
    ASSERT_EQ(s.modelled.gyro, s.exact.gyro);
    ASSERT_EQ(s.modelled.accel, s.exact.accel);
  }
}

TEST(SensorModel, TemperatureAndSequenceFields) {
  SensorErrorConfig cfg;
  SensorModel model(cfg, ImuOutput::rates, rate_hz, 1U);
  EXPECT_EQ(model.next_frame(level_body()).temperature_centi_c, 2500);
  EXPECT_EQ(model.next_frame(level_body()).sequence, 1U);
  cfg.temperature_c = -12.345;
  SensorModel cold(cfg, ImuOutput::rates, rate_hz, 1U);
  EXPECT_EQ(cold.next_frame(level_body()).temperature_centi_c, -1235);
}

// The exception message must name the offending field.
template <class F>
std::string message_of(F&& make) {
  return sins_test::error_of<std::invalid_argument>(make);
}

TEST(SensorModel, RejectsInvalidConfigurationNamingTheField) {
  const auto make = [](SensorErrorConfig cfg, ImuOutput out = ImuOutput::rates,
                       double hz = 1000.0) {
    return [cfg, out, hz] { SensorModel m(cfg, out, hz, 1U); };
  };
  SensorErrorConfig cfg;
  EXPECT_NE(message_of(make(cfg, ImuOutput::rates, 0.0)).find("rate_hz"), std::string::npos);
  cfg.gyro.white_noise_sigma_radps = -1.0;
  EXPECT_NE(message_of(make(cfg)).find("gyro.white_noise_sigma_radps"), std::string::npos);
  cfg = {};
  cfg.accel.bias_instability_sigma_mps2 = 1e-4;  // no correlation time
  EXPECT_NE(message_of(make(cfg)).find("accel.bias_instability_correlation_s"), std::string::npos);
  cfg = {};
  cfg.gyro.lsb_increment_rad = 1e-6;  // for the other output kind
  EXPECT_NE(message_of(make(cfg)).find("gyro.lsb_rate_radps instead"), std::string::npos);
  cfg = {};
  cfg.accel.bias_body_mps2(1) = std::nan("");
  EXPECT_NE(message_of(make(cfg)).find("accel.bias_body_mps2"), std::string::npos);
  cfg = {};
  cfg.temperature_c = 400.0;
  EXPECT_NE(message_of(make(cfg)).find("temperature_c"), std::string::npos);
  cfg = {};
  SensorModel ok(cfg, ImuOutput::rates, 1000.0, 1U);
  EXPECT_THROW((void)ok.next(BodyIncrementKinematics{}), std::logic_error);
  BodyKinematics bad = level_body();
  bad.at_t.f_b_mps2(0) = INFINITY;
  EXPECT_NE(message_of([&] { (void)ok.next(bad); }).find("f_b_mps2"), std::string::npos);
}

}  // namespace
