// The IMU outlier filter (sins/imu/outlier_filter.hpp) on every preset: clean data with strong
// motion passes bit for bit; spikes of the seed's amplitude are removed on every axis at every
// position, also consecutive and simultaneous ones; the flag and count outputs.
//
// The noise is the seed's largest figure (gyro 0.0016 deg/s, accelerometer 0.0035 m/s^2 per 1 kHz
// sample, the design point of the default thresholds) for clean data and single spikes, and the
// example scenarios' figures (0.0013 deg/s, 0.003 m/s^2) for two or more spikes close together.
// A spike is "removed" when its sample is flagged and the output lies within the threshold T (1.5 T
// next to another spike) of the spike-free input; every other sample must keep its bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "nav_test_support.hpp"
#include "sins/imu/outlier_filter.hpp"
#include "sins/nav/preset.hpp"

namespace {

using sins::nav::PresetF32;
using sins::nav::PresetF64;
using sins::nav::PresetQ64;
using sins::test::from_host;
using sins::test::kDegToRad;
using sins::test::kPi;
using sins::test::to_host;

constexpr double kTau = 0.001;
// White noise per sample: the seed's largest figures (the thresholds' design point), and the
// figures of the example scenarios and the simulator.
constexpr double kGyroSigmaMax = 0.0016 * kDegToRad;  // rad/s
constexpr double kAccelSigmaMax = 0.0035;             // m/s^2
constexpr double kGyroSigmaSim = 0.0013 * kDegToRad;
constexpr double kAccelSigmaSim = 0.003;
constexpr double kGyroSpike = 0.05 * kDegToRad;  // rad/s, the seed's amplitude
constexpr double kAccelSpike = 0.1;              // m/s^2
constexpr int kDelay = 3;

// Axis i of a six-axis sample: 0-2 gyro x, y, z; 3-5 accelerometer x, y, z.
struct HostSample {
  double v[6];
};

std::string axis_name(int i) {
  static const char* const names[6] = {"gyro x",  "gyro y",  "gyro z",
                                       "accel x", "accel y", "accel z"};
  return names[i];
}

// Normal deviates from a fixed engine (Box-Muller), the same on every run.
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : engine_(seed) {}
  double next() {
    const double u1 = (static_cast<double>(engine_() >> 11U) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11U) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

// A trend whose slope changes by +-slope_step every 0.25 s: steps of the angular acceleration
// (gyro) or of the jerk (accelerometer).
double kinked_trend(double t, double slope_step) {
  double value = 0.0;
  double slope = 0.0;
  const double knot = 0.25;
  const int knots = static_cast<int>(t / knot);
  for (int k = 0; k < knots; ++k) {
    value += slope * knot;
    slope += (k % 3 == 1 ? -2.0 : 1.0) * slope_step;
  }
  return value + slope * (t - knots * knot);
}

// Strong, realistic motion at t: 10 Hz coning of half-angle 1 deg (body rates of 1.1 rad/s), a
// 20 Hz oscillation of 0.3 rad/s, and rate trends with steps of 0.2 rad/s^2 in the angular
// acceleration; specific force with gravity, 5 and 20 Hz oscillations and steps of 20 m/s^3 in the
// jerk. Each is well inside the filter's motion envelope (docs/outlier-filter.md).
HostSample motion(double t) {
  const double cone = 1.0 * kDegToRad;
  const double omega = 2.0 * kPi * 10.0;
  HostSample s{};
  s.v[0] = omega * (1.0 - std::cos(cone)) + 0.3 * std::sin(2.0 * kPi * 20.0 * t + 0.4) +
           kinked_trend(t, 0.2);
  s.v[1] = -omega * std::sin(cone) * std::sin(omega * t) + kinked_trend(t + 0.1, 0.2);
  s.v[2] = omega * std::sin(cone) * std::cos(omega * t) - kinked_trend(t + 0.2, 0.2);
  s.v[3] = 2.0 * std::sin(2.0 * kPi * 5.0 * t) + kinked_trend(t, 20.0);
  s.v[4] = 1.0 * std::sin(2.0 * kPi * 20.0 * t + 1.0) - kinked_trend(t + 0.05, 20.0);
  s.v[5] = -9.80665 + 0.5 * std::cos(2.0 * kPi * 3.0 * t) + kinked_trend(t + 0.15, 20.0);
  return s;
}

// Samples m = 0..n-1 of the motion with white noise: rate samples, or increments over
// (t_{m-1}, t_m] by Simpson's rule (the motion is smooth within one interval) with noise sigma tau.
enum class NoiseLevel { seed_max, simulator };

std::vector<HostSample> noisy_stream(int n, bool increments, std::uint64_t seed,
                                     NoiseLevel level = NoiseLevel::seed_max) {
  const double gyro_sigma = level == NoiseLevel::seed_max ? kGyroSigmaMax : kGyroSigmaSim;
  const double accel_sigma = level == NoiseLevel::seed_max ? kAccelSigmaMax : kAccelSigmaSim;
  Noise noise(seed);
  std::vector<HostSample> out(static_cast<std::size_t>(n));
  for (int m = 0; m < n; ++m) {
    const double t = m * kTau;
    HostSample s{};
    if (increments) {
      const HostSample a = motion(t - kTau);
      const HostSample mid = motion(t - 0.5 * kTau);
      const HostSample b = motion(t);
      for (int i = 0; i < 6; ++i) {
        s.v[i] = kTau / 6.0 * (a.v[i] + 4.0 * mid.v[i] + b.v[i]);
      }
    } else {
      s = motion(t);
    }
    const double k = increments ? kTau : 1.0;
    for (int i = 0; i < 6; ++i) {
      s.v[i] += k * (i < 3 ? gyro_sigma : accel_sigma) * noise.next();
    }
    out[static_cast<std::size_t>(m)] = s;
  }
  return out;
}

using sins::test::same_bits;

// The filter for preset P on rate samples (RateSample) or increments (IncrementSample), with the
// conversions between host samples and the preset's sample form.
template <class P, bool Increments>
struct Form {
  using Sample =
      std::conditional_t<Increments, sins::nav::IncrementSample<P>, sins::nav::RateSample<P>>;
  using Filter = sins::imu::OutlierFilter<P, Sample>;
  using Gyro = std::conditional_t<Increments, typename P::angle, typename P::rate>;
  using Accel = std::conditional_t<Increments, typename P::vel, typename P::accel>;

  static Filter make() {
    if constexpr (Increments) {
      return Filter(
          sins::imu::seed_increment_outlier_thresholds<P>(from_host<typename P::time>(kTau)));
    } else {
      return Filter(sins::imu::seed_rate_outlier_thresholds<P>());
    }
  }
  // T per axis, in host units.
  static double threshold(int axis) {
    if constexpr (Increments) {
      const auto t =
          sins::imu::seed_increment_outlier_thresholds<P>(from_host<typename P::time>(kTau));
      return axis < 3 ? to_host(t.gyro_rad) : to_host(t.accel_mps);
    } else {
      const auto t = sins::imu::seed_rate_outlier_thresholds<P>();
      return axis < 3 ? to_host(t.gyro_radps) : to_host(t.accel_mps2);
    }
  }
  static double spike(int axis) {
    return (Increments ? kTau : 1.0) * (axis < 3 ? kGyroSpike : kAccelSpike);
  }
  static sins::math::Vec3<Gyro>& gyro(Sample& s) {
    if constexpr (Increments) {
      return s.dtheta_b_rad;
    } else {
      return s.omega_ib_b_radps;
    }
  }
  static const sins::math::Vec3<Gyro>& gyro(const Sample& s) {
    if constexpr (Increments) {
      return s.dtheta_b_rad;
    } else {
      return s.omega_ib_b_radps;
    }
  }
  static sins::math::Vec3<Accel>& accel(Sample& s) {
    if constexpr (Increments) {
      return s.dv_b_mps;
    } else {
      return s.f_b_mps2;
    }
  }
  static const sins::math::Vec3<Accel>& accel(const Sample& s) {
    if constexpr (Increments) {
      return s.dv_b_mps;
    } else {
      return s.f_b_mps2;
    }
  }
  static Sample to_preset(const HostSample& h) {
    Sample s{};
    for (int k = 0; k < 3; ++k) {
      gyro(s).v[k] = from_host<Gyro>(h.v[k]);
      accel(s).v[k] = from_host<Accel>(h.v[3 + k]);
    }
    return s;
  }
  static double value(const Sample& s, int axis) {
    return axis < 3 ? to_host(gyro(s).v[axis]) : to_host(accel(s).v[axis - 3]);
  }
  static bool same_axis(const Sample& a, const Sample& b, int axis) {
    return axis < 3 ? same_bits(gyro(a).v[axis], gyro(b).v[axis])
                    : same_bits(accel(a).v[axis - 3], accel(b).v[axis - 3]);
  }
};

// One output per input sample m (the outputs of calls m + delay), and the final counts.
template <class F>
struct Run {
  std::vector<typename F::Sample> out;
  std::vector<std::uint8_t> replaced;
  sins::imu::OutlierCounts counts{};
};

// Filters `in`; the output of call m + delay is sample m, so the last delay_samples inputs only
// complete the window of the ones before and have no output here. Also checks the validity flag:
// false exactly for the first delay_samples calls.
template <class F>
Run<F> run_filter(const std::vector<typename F::Sample>& in) {
  auto filter = F::make();
  Run<F> r;
  for (std::size_t call = 0; call < in.size(); ++call) {
    const auto o = filter.filter(in[call]);
    EXPECT_EQ(o.valid, call >= static_cast<std::size_t>(kDelay)) << "call " << call;
    if (call >= static_cast<std::size_t>(kDelay)) {
      r.out.push_back(o.sample);
      r.replaced.push_back(o.replaced);
    }
  }
  r.counts = filter.counts();
  return r;
}

template <class F>
std::vector<typename F::Sample> to_preset(const std::vector<HostSample>& h) {
  std::vector<typename F::Sample> out;
  out.reserve(h.size());
  for (const auto& s : h) {
    out.push_back(F::to_preset(s));
  }
  return out;
}

std::uint32_t count_of(const sins::imu::OutlierCounts& c, int axis) {
  return axis < 3 ? c.gyro[axis] : c.accel[axis - 3];
}

struct Spike {
  int axis;
  int sample;
  double sign;
};

// The largest |error| / T of the replaced samples checked so far (printed by the tests).
double g_worst_error_over_threshold = 0.0;

void print_worst(const char* what) {
  std::printf("[ figures  ] %s: largest |replaced - clean| = %.2f T\n", what,
              g_worst_error_over_threshold);
  g_worst_error_over_threshold = 0.0;
}

// Injects spikes (axis, sample, sign) into `clean` and checks the documented outcome: every spiked
// sample flagged and within tolerance x T of the clean input, every other sample and axis
// bit-exact, the counts equal to the spikes per axis. The result names the first failure.
template <class F>
::testing::AssertionResult spikes_are_removed(const std::vector<HostSample>& clean_host,
                                              const std::vector<typename F::Sample>& clean,
                                              const std::vector<Spike>& spikes,
                                              const std::string& what,
                                              double tolerance_over_threshold = 1.0) {
  std::vector<HostSample> spiky_host = clean_host;
  std::vector<std::vector<bool>> spiked(6, std::vector<bool>(clean_host.size(), false));
  std::uint32_t per_axis[6] = {0, 0, 0, 0, 0, 0};
  for (const auto& s : spikes) {
    spiky_host[static_cast<std::size_t>(s.sample)].v[s.axis] += s.sign * F::spike(s.axis);
    spiked[static_cast<std::size_t>(s.axis)][static_cast<std::size_t>(s.sample)] = true;
    ++per_axis[s.axis];
  }
  std::vector<typename F::Sample> spiky = clean;
  for (const auto& s : spikes) {
    spiky[static_cast<std::size_t>(s.sample)] =
        F::to_preset(spiky_host[static_cast<std::size_t>(s.sample)]);
  }
  const Run<F> r = run_filter<F>(spiky);
  for (std::size_t m = 0; m < r.out.size(); ++m) {
    for (int axis = 0; axis < 6; ++axis) {
      const bool flagged =
          ((static_cast<unsigned>(r.replaced[m]) >> static_cast<unsigned>(axis)) & 1U) != 0U;
      if (spiked[static_cast<std::size_t>(axis)][m]) {
        const double error = F::value(r.out[m], axis) - F::value(clean[m], axis);
        g_worst_error_over_threshold =
            std::max(g_worst_error_over_threshold, std::abs(error) / F::threshold(axis));
        if (!flagged || !(std::abs(error) <= tolerance_over_threshold * F::threshold(axis))) {
          return ::testing::AssertionFailure()
                 << what << ": spike on " << axis_name(axis) << " at sample " << m
                 << (flagged ? " replaced" : " not flagged") << ", error " << error
                 << " (T = " << F::threshold(axis) << ")";
        }
      } else if (flagged || !F::same_axis(r.out[m], clean[m], axis)) {
        return ::testing::AssertionFailure()
               << what << ": clean sample " << m << " of " << axis_name(axis) << " changed by "
               << F::value(r.out[m], axis) - F::value(clean[m], axis);
      }
    }
  }
  for (int axis = 0; axis < 6; ++axis) {
    if (count_of(r.counts, axis) != per_axis[axis]) {
      return ::testing::AssertionFailure()
             << what << ": count of " << axis_name(axis) << " is " << count_of(r.counts, axis)
             << ", expected " << per_axis[axis];
    }
  }
  return ::testing::AssertionSuccess();
}

template <class P>
class OutlierFilterTest : public ::testing::Test {};

using Presets = ::testing::Types<PresetF32, PresetF64, PresetQ64>;
TYPED_TEST_SUITE(OutlierFilterTest, Presets);

TYPED_TEST(OutlierFilterTest, DelayIsThreeSamples) {
  using F = Form<TypeParam, false>;
  EXPECT_EQ(F::Filter::delay_samples, kDelay);
  const auto host = noisy_stream(20, false, 1U);
  const auto in = to_preset<F>(host);
  auto filter = F::make();
  for (std::size_t call = 0; call < in.size(); ++call) {
    const auto o = filter.filter(in[call]);
    ASSERT_EQ(o.valid, call >= 3U);
    if (o.valid) {
      for (int axis = 0; axis < 6; ++axis) {
        ASSERT_TRUE(F::same_axis(o.sample, in[call - 3U], axis)) << call;
      }
    }
  }
}

TYPED_TEST(OutlierFilterTest, CleanStrongMotionPassesBitExactly) {
  using F = Form<TypeParam, false>;
  const int n = 20000;  // 20 s
  const auto host = noisy_stream(n, false, 2U);
  const auto in = to_preset<F>(host);
  const Run<F> r = run_filter<F>(in);
  ASSERT_EQ(r.out.size(), in.size() - kDelay);
  int changed = 0;
  for (std::size_t m = 0; m < r.out.size(); ++m) {
    EXPECT_EQ(r.replaced[m], 0U) << "sample " << m;
    for (int axis = 0; axis < 6; ++axis) {
      changed += F::same_axis(r.out[m], in[m], axis) ? 0 : 1;
    }
  }
  EXPECT_EQ(changed, 0);
  for (int axis = 0; axis < 6; ++axis) {
    EXPECT_EQ(count_of(r.counts, axis), 0U) << axis_name(axis);
  }
}

TYPED_TEST(OutlierFilterTest, CleanStrongMotionIncrementsPassBitExactly) {
  using F = Form<TypeParam, true>;
  const auto host = noisy_stream(20000, true, 3U);
  const auto in = to_preset<F>(host);
  const Run<F> r = run_filter<F>(in);
  int changed = 0;
  for (std::size_t m = 0; m < r.out.size(); ++m) {
    for (int axis = 0; axis < 6; ++axis) {
      changed += F::same_axis(r.out[m], in[m], axis) && r.replaced[m] == 0U ? 0 : 1;
    }
  }
  EXPECT_EQ(changed, 0);
}

// Every axis, both signs, every sample position from the first tested one (sample 3) on, in the
// strong motion above.
template <class F, bool Increments>
void check_single_spikes(int positions, std::uint64_t seed) {
  g_worst_error_over_threshold = 0.0;
  const int first = 3;
  const int n = first + positions + 8;
  const auto host = noisy_stream(n, Increments, seed);
  const auto clean = to_preset<F>(host);
  int checked = 0;
  for (int axis = 0; axis < 6; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      for (int m = first; m < first + positions; ++m) {
        const std::string what = "single spike " + std::to_string(sign > 0.0 ? 1 : -1) + " on " +
                                 axis_name(axis) + " at " + std::to_string(m);
        ASSERT_TRUE(spikes_are_removed<F>(host, clean, {{axis, m, sign}}, what));
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 2 * positions);
  print_worst(Increments ? "single increment spikes" : "single spikes");
}

TYPED_TEST(OutlierFilterTest, SingleSpikeOnEveryAxisAtEveryPositionIsRemoved) {
  check_single_spikes<Form<TypeParam, false>, false>(250, 4U);
}

TYPED_TEST(OutlierFilterTest, SingleIncrementSpikeOnEveryAxisAtEveryPositionIsRemoved) {
  check_single_spikes<Form<TypeParam, true>, true>(120, 5U);
}

// Two spikes on one axis 1 to 4 samples apart, with equal and opposite signs, at many places in
// the motion. Next to another spike a replacement may come from the noisier predictions b or c
// (the median), so it is checked against 1.5 T. Asserted at the simulator's noise (the figures of
// the example scenarios); at the seed's largest noise, where the spikes are only 3.3 and 3.0 T,
// the same patterns run and the number that is not clean is printed (docs/outlier-filter.md,
// "Limits").
template <class F>
int pair_failures(NoiseLevel level, bool assert_each) {
  const int n = 400;
  const auto host = noisy_stream(n, false, 6U, level);
  const auto clean = to_preset<F>(host);
  int failures = 0;
  for (int axis = 0; axis < 6; ++axis) {
    for (int start = 10; start < 370; start += 7) {
      for (int gap = 1; gap <= 4; ++gap) {
        for (const double second : {1.0, -1.0}) {
          const std::string what = axis_name(axis) + " pair at " + std::to_string(start) + " gap " +
                                   std::to_string(gap) + " signs +" + (second > 0.0 ? "+" : "-");
          const auto result = spikes_are_removed<F>(
              host, clean, {{axis, start, 1.0}, {axis, start + gap, second}}, what, 1.5);
          if (assert_each) {
            EXPECT_TRUE(result);
          }
          failures += result ? 0 : 1;
        }
      }
    }
  }
  return failures;
}

constexpr int kPairPatterns = 6 * 52 * 4 * 2;

TYPED_TEST(OutlierFilterTest, ConsecutiveSpikesOnOneAxisAreRemoved) {
  using F = Form<TypeParam, false>;
  g_worst_error_over_threshold = 0.0;
  EXPECT_EQ(pair_failures<F>(NoiseLevel::simulator, true), 0);
  print_worst("pairs, simulator noise");
  const int at_seed_max = pair_failures<F>(NoiseLevel::seed_max, false);
  std::printf("[ figures  ] pairs at the seed's largest noise: %d of %d patterns not clean\n",
              at_seed_max, kPairPatterns);
  g_worst_error_over_threshold = 0.0;
}

// Spikes at the same sample on all six axes (every sign pattern): each axis sees a single spike.
// Then each axis also gets a second spike one to three samples later. Simulator noise, as above.
TYPED_TEST(OutlierFilterTest, SimultaneousSpikesOnAllAxesAreRemoved) {
  using F = Form<TypeParam, false>;
  const int n = 300;
  const auto host = noisy_stream(n, false, 7U, NoiseLevel::simulator);
  const auto clean = to_preset<F>(host);
  for (int start = 5; start < 280; start += 13) {
    for (unsigned pattern = 0U; pattern < 64U; ++pattern) {
      std::vector<Spike> spikes;
      for (int axis = 0; axis < 6; ++axis) {
        spikes.push_back(
            {axis, start,
             ((static_cast<unsigned>(pattern) >> static_cast<unsigned>(axis)) & 1U) != 0U ? 1.0
                                                                                          : -1.0});
      }
      ASSERT_TRUE(spikes_are_removed<F>(
          host, clean, spikes,
          "all axes at " + std::to_string(start) + " pattern " + std::to_string(pattern)));
      for (int axis = 0; axis < 6; ++axis) {
        spikes.push_back(
            {axis, start + 1 + (axis % 3),
             ((static_cast<unsigned>(pattern) >> static_cast<unsigned>(axis)) & 1U) != 0U ? -1.0
                                                                                          : 1.0});
      }
      ASSERT_TRUE(spikes_are_removed<F>(
          host, clean, spikes,
          "all axes in pairs at " + std::to_string(start) + " pattern " + std::to_string(pattern),
          1.5));
    }
  }
  print_worst("simultaneous");
}

// Three spikes on consecutive samples of one axis exceed the design (the window holds one clean
// prediction for at most two): the filter need not remove all three, but the damage stays local.
// Every other axis, and this axis except from one sample before the burst to three after it, is
// bit-exact; the figures print how many burst samples were removed and how many clean neighbours
// changed. Simulator noise.
TYPED_TEST(OutlierFilterTest, BurstOfThreeSpikesStaysLocal) {
  using F = Form<TypeParam, false>;
  const int n = 400;
  const auto host = noisy_stream(n, false, 11U, NoiseLevel::simulator);
  const auto clean = to_preset<F>(host);
  int bursts = 0;
  int removed = 0;
  int neighbours_changed = 0;
  for (int axis = 0; axis < 6; ++axis) {
    for (int start = 10; start < 370; start += 11) {
      for (unsigned signs = 0U; signs < 8U; ++signs) {
        auto spiky_host = host;
        for (int j = 0; j < 3; ++j) {
          spiky_host[static_cast<std::size_t>(start + j)].v[axis] +=
              (((signs >> j) & 1U) != 0U ? 1.0 : -1.0) * F::spike(axis);
        }
        const Run<F> r = run_filter<F>(to_preset<F>(spiky_host));
        ++bursts;
        for (std::size_t m = 0; m < r.out.size(); ++m) {
          const auto sm = static_cast<int>(m);
          for (int a = 0; a < 6; ++a) {
            const bool exact = F::same_axis(r.out[m], clean[m], a);
            if (a == axis && sm >= start && sm < start + 3) {
              removed +=
                  std::abs(F::value(r.out[m], a) - F::value(clean[m], a)) <= 1.5 * F::threshold(a)
                      ? 1
                      : 0;
            } else if (a == axis && sm >= start - 1 && sm < start + 6) {
              neighbours_changed += exact ? 0 : 1;
            } else {
              ASSERT_TRUE(exact) << axis_name(axis) << " burst at " << start << " signs " << signs
                                 << ": sample " << m << " of " << axis_name(a) << " changed";
            }
          }
        }
      }
    }
  }
  std::printf(
      "[ figures  ] bursts of three: %d bursts, %d of %d spikes removed (within 1.5 T), %d of %d "
      "clean neighbours (one before, three after) changed\n",
      bursts, removed, 3 * bursts, neighbours_changed, 4 * bursts);
}

// The flag bits name the replaced axes of each output, and the counts add up per axis.
TYPED_TEST(OutlierFilterTest, FlagsAndCountsReportTheReplacedSamples) {
  using F = Form<TypeParam, false>;
  const auto host = noisy_stream(3000, false, 8U);
  auto spiky_host = host;
  // Spikes: gyro y at 100, 500, 501; accel x at 100; accel z at 2000, 2003, 2990.
  const Spike spikes[] = {{1, 100, 1.0},  {1, 500, -1.0}, {1, 501, -1.0}, {3, 100, -1.0},
                          {5, 2000, 1.0}, {5, 2003, 1.0}, {5, 2990, -1.0}};
  for (const auto& s : spikes) {
    spiky_host[static_cast<std::size_t>(s.sample)].v[s.axis] += s.sign * F::spike(s.axis);
  }
  const Run<F> r = run_filter<F>(to_preset<F>(spiky_host));
  for (std::size_t m = 0; m < r.replaced.size(); ++m) {
    std::uint8_t expected = 0U;
    for (const auto& s : spikes) {
      expected = static_cast<std::uint8_t>(
          expected | (static_cast<std::size_t>(s.sample) == m ? 1U << s.axis : 0U));
    }
    EXPECT_EQ(r.replaced[m], expected) << "sample " << m;
  }
  EXPECT_EQ(r.counts.gyro[0], 0U);
  EXPECT_EQ(r.counts.gyro[1], 3U);
  EXPECT_EQ(r.counts.gyro[2], 0U);
  EXPECT_EQ(r.counts.accel[0], 1U);
  EXPECT_EQ(r.counts.accel[1], 0U);
  EXPECT_EQ(r.counts.accel[2], 3U);
  using Out = typename F::Filter::output_type;
  EXPECT_EQ(Out::gyro_bits, 0x07U);
  EXPECT_EQ(Out::accel_bits, 0x38U);
}

// The first three samples are not tested (no cleaned history before them yet): a spike there
// passes unchanged, and from four samples after it the output is bit-exact again.
TYPED_TEST(OutlierFilterTest, SpikeBeforeTheFirstTestedSamplePassesAndTheFilterRecovers) {
  using F = Form<TypeParam, false>;
  const auto host = noisy_stream(40, false, 9U);
  const auto clean = to_preset<F>(host);
  for (int axis = 0; axis < 6; ++axis) {
    for (int m = 0; m < 3; ++m) {
      auto spiky_host = host;
      spiky_host[static_cast<std::size_t>(m)].v[axis] += F::spike(axis);
      const auto spiky = to_preset<F>(spiky_host);
      const Run<F> r = run_filter<F>(spiky);
      EXPECT_TRUE(F::same_axis(r.out[static_cast<std::size_t>(m)],
                               spiky[static_cast<std::size_t>(m)], axis));
      EXPECT_EQ(r.replaced[static_cast<std::size_t>(m)], 0U);
      for (std::size_t k = static_cast<std::size_t>(m) + 4U; k < r.out.size(); ++k) {
        for (int a = 0; a < 6; ++a) {
          EXPECT_TRUE(F::same_axis(r.out[k], clean[k], a))
              << axis_name(axis) << " spike at " << m << ", output " << k << " " << axis_name(a);
        }
      }
    }
  }
}

// The raw sensor-axis forms run the same filter: the same numbers give the same bits.
TYPED_TEST(OutlierFilterTest, SensorFormsFilterLikeTheBodyForms) {
  using P = TypeParam;
  using F = Form<P, false>;
  auto host = noisy_stream(500, false, 10U);
  host[100].v[0] += kGyroSpike;
  host[250].v[4] -= kAccelSpike;
  const auto body = to_preset<F>(host);
  const Run<F> r = run_filter<F>(body);
  sins::imu::SensorRateOutlierFilter<P> raw(sins::imu::seed_rate_outlier_thresholds<P>());
  for (std::size_t call = 0; call < body.size(); ++call) {
    const sins::imu::SensorSample<P> in{body[call].omega_ib_b_radps, body[call].f_b_mps2};
    const auto o = raw.filter(in);
    if (call >= 3U) {
      const std::size_t m = call - 3U;
      ASSERT_EQ(o.replaced, r.replaced[m]) << m;
      for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(same_bits(o.sample.gyro_radps.v[k], r.out[m].omega_ib_b_radps.v[k])) << m;
        ASSERT_TRUE(same_bits(o.sample.accel_mps2.v[k], r.out[m].f_b_mps2.v[k])) << m;
      }
    }
  }
  EXPECT_EQ(raw.counts().gyro[0], 1U);
  EXPECT_EQ(raw.counts().accel[1], 1U);
}

// The thresholds are the documented figures in every preset.
TYPED_TEST(OutlierFilterTest, SeedThresholds) {
  using P = TypeParam;
  const auto rate = sins::imu::seed_rate_outlier_thresholds<P>();
  EXPECT_NEAR(to_host(rate.gyro_radps), 7.0 * std::sqrt(1.855) * 0.0016 * kDegToRad, 1e-8);
  EXPECT_NEAR(to_host(rate.accel_mps2), 7.0 * std::sqrt(1.855) * 0.0035, 1e-6);
  EXPECT_LT(to_host(rate.gyro_radps), 0.5 * kGyroSpike);
  EXPECT_LT(to_host(rate.accel_mps2), 0.5 * kAccelSpike);
  const auto inc =
      sins::imu::seed_increment_outlier_thresholds<P>(from_host<typename P::time>(kTau));
  EXPECT_NEAR(to_host(inc.gyro_rad), to_host(rate.gyro_radps) * kTau, 1e-12);
  EXPECT_NEAR(to_host(inc.accel_mps), to_host(rate.accel_mps2) * kTau, 1e-9);
}

}  // namespace
