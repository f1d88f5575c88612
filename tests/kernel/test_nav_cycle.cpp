// The 1 ms cycle (sins/cycle/nav_cycle.hpp): frames in, one navigation output frame out. The
// solution depends on the byte stream only: any split of the bytes into cycles, lost frames held,
// faulty frames held, garbage skipped, each counted and flagged.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "nav_test_support.hpp"
#include "sins/cycle/nav_cycle.hpp"
#include "sins/cycle/onboard.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"
#include "sins/proto/nav_frame.hpp"

namespace {

using sins::cycle::NavCycle;
using sins::proto::ImuFrame;
using sins::proto::NavFrame;

using sins::test::from_host;

// A carrier standing still at 55.75 deg: the sensor-axis signals of the seed's unit (Earth rate
// and gravity, with a slow wobble so that consecutive samples differ), frame m at t = m ms.
ImuFrame stationary_frame(int m) {
  ImuFrame f{};
  f.sequence = static_cast<std::uint8_t>(m & 0xFF);
  f.status = 0U;
  const double wobble = 1e-4 * std::sin(2.0 * 3.14159265358979 * 0.5 * m * 1e-3);
  // Sensor axes of the seed's unit: FOG_X = -w_y, FOG_Y = -w_z, FOG_Z = w_x; ACC_X = f_y,
  // ACC_Y = f_z, ACC_Z = -f_x (body x east, y north, z up here).
  const double w_north = 7.292115e-5 * std::cos(0.973);
  const double w_up = 7.292115e-5 * std::sin(0.973);
  f.fog[0] = static_cast<float>(-w_north);
  f.fog[1] = static_cast<float>(-w_up + wobble);
  f.fog[2] = static_cast<float>(wobble);
  f.acc[0] = 0.0F;
  f.acc[1] = 9.8156F;
  f.acc[2] = 0.0F;
  return f;
}

std::vector<std::uint8_t> stream_of(const std::vector<ImuFrame>& frames) {
  std::vector<std::uint8_t> bytes;
  for (const ImuFrame& f : frames) {
    std::uint8_t b[32];
    sins::proto::encode_imu_frame(f, b);
    bytes.insert(bytes.end(), b, b + 32);
  }
  return bytes;
}

template <class P>
sins::cycle::CycleConfig<P> config() {
  sins::nav::InitialConditions<P> ic{};
  ic.lat_rad = from_host<typename P::angle>(0.973);
  ic.lon_rad = from_host<typename P::angle>(0.656);
  ic.h_m = from_host<typename P::height>(150.0);
  const auto tau = from_host<typename P::time>(0.001);
  return {sins::nav::initial_state<P>(ic), tau,   sins::nav::VerticalMode::fixed,
          sins::imu::seed_unit<P>(tau),    1000U, 4U};
}

// Runs the cycle on `bytes` split into chunks by `chunk` (a function of the cycle index), then on
// empty cycles until the backlog is worked off.
template <class Cycle, class Chunk>
std::vector<NavFrame> run_all(Cycle& cycle, const std::vector<std::uint8_t>& bytes, Chunk chunk) {
  std::vector<NavFrame> out;
  std::size_t at = 0;
  for (int k = 0; at < bytes.size() || cycle.backlog() > 0U; ++k) {
    const std::size_t n = std::min(bytes.size() - at, chunk(k));
    std::uint8_t frame[sins::proto::nav_frame_size];
    cycle.run(bytes.data() + at, n, frame);
    at += n;
    NavFrame decoded{};
    EXPECT_TRUE(sins::proto::decode_nav_frame(frame, decoded));
    out.push_back(decoded);
  }
  return out;
}

template <class P>
bool same_state(const sins::nav::NavState<P>& a, const sins::nav::NavState<P>& b) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (a.c_bn.m[i][j] != b.c_bn.m[i][j] || a.c_ne.m[i][j] != b.c_ne.m[i][j]) {
        return false;
      }
    }
    if (a.v_n_mps.v[i] != b.v_n_mps.v[i]) {
      return false;
    }
  }
  return a.h_m == b.h_m;
}

template <class P>
class NavCycleTest : public ::testing::Test {};
using Presets = ::testing::Types<sins::nav::PresetF32, sins::nav::PresetF64, sins::nav::PresetQ64>;
TYPED_TEST_SUITE(NavCycleTest, Presets);

// One frame per cycle: every cycle steps once, nothing is flagged, and the state is the state of
// the navigator fed the same samples directly.
TYPED_TEST(NavCycleTest, OneFramePerCycleStepsOnceAndMatchesTheNavigatorFedDirectly) {
  using P = TypeParam;
  std::vector<ImuFrame> frames;
  for (int m = 1; m <= 2000; ++m) {
    frames.push_back(stationary_frame(m));
  }
  NavCycle<P, sins::nav::SeedRates> cycle;
  cycle.initialize(config<P>());
  const auto outputs = run_all(cycle, stream_of(frames), [](int) { return std::size_t{32}; });
  ASSERT_EQ(outputs.size(), frames.size());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    ASSERT_EQ(outputs[k].samples, 1U) << k;
    ASSERT_EQ(outputs[k].status, 0U) << k;
    ASSERT_EQ(outputs[k].counter, static_cast<std::uint16_t>(k));
    ASSERT_EQ(outputs[k].imu_sequence, frames[k].sequence);
  }
  EXPECT_EQ(cycle.counts().samples_stepped, 2000U);
  EXPECT_EQ(cycle.link_counts().good_frames, 2000U);

  sins::nav::Navigator<P, sins::nav::SeedRates> direct;
  const auto c = config<P>();
  direct.initialize(c.initial, c.tau_s, c.vertical);
  sins::imu::Compensator<P> compensator(c.compensation);
  for (const ImuFrame& f : frames) {
    sins::imu::SensorSample<P> raw{};
    for (int i = 0; i < 3; ++i) {
      raw.gyro_radps.v[i] = from_host<typename P::rate>(static_cast<double>(f.fog[i]));
      raw.accel_mps2.v[i] = from_host<typename P::accel>(static_cast<double>(f.acc[i]));
    }
    direct.step(compensator.compensate(raw));
  }
  EXPECT_TRUE(same_state(cycle.navigator().state(), direct.state()));
  // The frame carries the frame outputs, converted bit-exactly.
  const auto out = direct.frame_outputs();
  EXPECT_EQ(std::bit_cast<std::uint64_t>(outputs.back().lat_rad),
            sins::proto::binary64_bits_of(out.lat_rad));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(outputs.back().heading_rad),
            sins::proto::binary32_bits_of(out.heading_rad));
}

// A frame's status bits stay with its own cycle: frames flagged saturated, one per cycle, then
// clean frames through the same queue slots (the queue holds 8) carry no flag.
TYPED_TEST(NavCycleTest, AFramesStatusDoesNotOutliveItsCycle) {
  using P = TypeParam;
  std::vector<ImuFrame> frames;
  for (int m = 1; m <= 40; ++m) {
    ImuFrame f = stationary_frame(m);
    if (m <= 3) {
      f.status = ImuFrame::status_gyro_saturated | ImuFrame::status_accel_saturated;
    }
    frames.push_back(f);
  }
  NavCycle<P, sins::nav::SeedRates> cycle;
  cycle.initialize(config<P>());
  const auto outputs = run_all(cycle, stream_of(frames), [](int) { return std::size_t{32}; });
  ASSERT_EQ(outputs.size(), frames.size());
  const std::uint16_t saturated =
      sins::proto::NavFrame::status_gyro_saturated | sins::proto::NavFrame::status_accel_saturated;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    EXPECT_EQ(outputs[k].status & saturated, k < 3U ? saturated : 0U) << k;
  }
}

// The bytes split at random into cycles (0 to 100 bytes each): the same final state bit for bit,
// and every cycle without a complete frame is flagged.
TYPED_TEST(NavCycleTest, TheSolutionDoesNotDependOnHowTheBytesArrive) {
  using P = TypeParam;
  std::vector<ImuFrame> frames;
  for (int m = 1; m <= 1500; ++m) {
    frames.push_back(stationary_frame(m));
  }
  const auto bytes = stream_of(frames);
  NavCycle<P, sins::nav::SeedRates> even;
  even.initialize(config<P>());
  run_all(even, bytes, [](int) { return std::size_t{32}; });
  NavCycle<P, sins::nav::SeedRates> ragged;
  ragged.initialize(config<P>());
  std::mt19937 rng(5U);
  const auto outputs = run_all(ragged, bytes, [&](int) { return std::size_t{rng() % 101U}; });
  EXPECT_TRUE(same_state(even.navigator().state(), ragged.navigator().state()));
  EXPECT_EQ(ragged.counts().samples_stepped, 1500U);
  std::uint32_t empty = 0;
  for (const NavFrame& f : outputs) {
    EXPECT_LE(f.samples, 4U);
    EXPECT_EQ(f.samples == 0U, (f.status & NavFrame::status_no_new_sample) != 0U);
    empty += f.samples == 0U ? 1U : 0U;
  }
  EXPECT_EQ(ragged.counts().empty_cycles, empty);
  EXPECT_GT(empty, 0U);
}

// Lost frames step on the held sample, a frame with a NaN too, garbage between frames is skipped:
// each counted and flagged, and the state is that of a clean stream with those samples replaced by
// the previous one.
TYPED_TEST(NavCycleTest, LostFaultyAndGarbledFramesAreHeldCountedAndFlagged) {
  using P = TypeParam;
  std::vector<ImuFrame> sent;
  std::vector<ImuFrame> as_navigated;  // what the navigation should see: held copies
  std::vector<std::uint8_t> bytes;
  const ImuFrame* last_good = nullptr;
  std::vector<ImuFrame> all;
  for (int m = 1; m <= 1200; ++m) {
    all.push_back(stationary_frame(m));
  }
  int lost = 0;
  int faulty = 0;
  for (int m = 1; m <= 1200; ++m) {
    ImuFrame f = all[static_cast<std::size_t>(m - 1)];
    const bool lose = m % 97 == 0 || m == 500 || m == 501;
    const bool nan = m % 131 == 0;
    if (nan) {
      f.fog[1] = std::bit_cast<float>(0x7FC00000U);
      ++faulty;
    }
    if (lose) {
      ++lost;
    } else {
      std::uint8_t b[32];
      sins::proto::encode_imu_frame(f, b);
      bytes.insert(bytes.end(), b, b + 32);
      if (m % 50 == 0) {
        const std::uint8_t garbage[] = {0xA5, 0x5A, 0x01, 0x02, 0xA5, 0x00, 0x5A};
        bytes.insert(bytes.end(), garbage, garbage + sizeof(garbage));
      }
    }
    if (!lose && !nan) {
      last_good = &all[static_cast<std::size_t>(m - 1)];
    }
    ImuFrame navigated = lose || nan ? *last_good : all[static_cast<std::size_t>(m - 1)];
    navigated.sequence = static_cast<std::uint8_t>(m & 0xFF);
    as_navigated.push_back(navigated);
  }
  NavCycle<P, sins::nav::SeedRates> cycle;
  cycle.initialize(config<P>());
  const auto outputs = run_all(cycle, bytes, [](int) { return std::size_t{32}; });
  EXPECT_EQ(cycle.counts().samples_stepped, 1200U);
  EXPECT_EQ(cycle.counts().samples_held, static_cast<std::uint32_t>(lost + faulty));
  EXPECT_EQ(cycle.counts().value_faults, static_cast<std::uint32_t>(faulty));
  EXPECT_EQ(cycle.link_counts().frames_lost, static_cast<std::uint32_t>(lost));
  bool held_flag = false;
  bool fault_flag = false;
  bool link_flag = false;
  for (const NavFrame& f : outputs) {
    held_flag = held_flag || (f.status & NavFrame::status_sample_held) != 0U;
    fault_flag = fault_flag || (f.status & NavFrame::status_value_fault) != 0U;
    link_flag = link_flag || (f.status & NavFrame::status_link_errors) != 0U;
  }
  EXPECT_TRUE(held_flag);
  EXPECT_TRUE(fault_flag);
  EXPECT_TRUE(link_flag);

  NavCycle<P, sins::nav::SeedRates> clean;
  clean.initialize(config<P>());
  run_all(clean, stream_of(as_navigated), [](int) { return std::size_t{32}; });
  EXPECT_TRUE(same_state(cycle.navigator().state(), clean.navigator().state()));
}

// The timing records with a clock that advances by a known amount per reading.
struct TickingClock {
  static inline std::uint32_t now = 0;
  static std::uint32_t cycles() { return now += 7U; }
};

TEST(NavCycleTiming, StagesHistogramAndOverrunsAreRecorded) {
  using P = sins::nav::PresetF64;
  NavCycle<P, sins::nav::SeedRates, sins::cycle::PassThrough, TickingClock> cycle;
  auto c = config<P>();
  c.budget_cycles = 45U;  // a cycle with one step reads the clock 8 times: 49 counts, an overrun
  cycle.initialize(c);
  std::vector<ImuFrame> frames{stationary_frame(1), stationary_frame(2)};
  const auto bytes = stream_of(frames);
  std::uint8_t out[sins::proto::nav_frame_size];
  cycle.run(bytes.data(), 32U, out);
  cycle.run(bytes.data(), 0U, out);  // nothing arrives: no step
  const auto& t = cycle.timing();
  EXPECT_EQ(t.cycles, 2U);
  EXPECT_EQ(t.last[static_cast<std::size_t>(sins::cycle::Stage::step)], 0U);
  EXPECT_EQ(t.max[static_cast<std::size_t>(sins::cycle::Stage::step)], 7U);
  EXPECT_EQ(t.max_cycle, 49U);
  EXPECT_EQ(t.last_cycle, 21U);
  EXPECT_EQ(t.overruns, 1U);
  std::uint32_t in_histogram = 0;
  for (const std::uint32_t h : t.histogram) {
    in_histogram += h;
  }
  EXPECT_EQ(in_histogram, 2U);
  EXPECT_EQ(t.histogram[6], 1U);  // 49 lies in [32, 64)
  EXPECT_EQ(t.histogram[5], 1U);  // 21 lies in [16, 32)
}

// The flown cycle filters the raw samples ahead of the compensation, three samples late. On clean
// data the filter passes every sample bit for bit, so after N steps the state equals that of a
// cycle without a filter after N steps, though it has taken in three more frames. With a spike, the
// filter puts the solution back onto the spike-free one, to within the interpolation's error.
TYPED_TEST(NavCycleTest, TheFlownCycleFiltersAheadOfTheCompensationThreeSamplesLate) {
  using P = TypeParam;
  using Onboard = sins::cycle::OnboardNavCycle<P, sins::nav::SeedRates>;
  std::vector<ImuFrame> frames;
  for (int m = 1; m <= 1500; ++m) {
    frames.push_back(stationary_frame(m));
  }
  auto cfg = config<P>();
  cfg.max_steps_per_cycle = sins::cycle::onboard_max_steps_per_cycle;
  const auto one_frame = [](int) { return std::size_t{32}; };

  Onboard flown;
  flown.initialize(cfg);
  const std::vector<NavFrame> flown_out = run_all(flown, stream_of(frames), one_frame);
  EXPECT_EQ(flown.counts().samples_stepped, 1500U - 3U);
  EXPECT_EQ(flown.counts().filter_fill, 3U);
  EXPECT_EQ(flown.counts().spikes_removed, 0U);
  std::vector<ImuFrame> first(frames.begin(), frames.end() - 3);
  NavCycle<P, sins::nav::SeedRates> plain;
  plain.initialize(cfg);
  (void)run_all(plain, stream_of(first), one_frame);
  EXPECT_TRUE(same_state(flown.navigator().state(), plain.navigator().state()));
  // The first three cycles fill the filter: no step, flagged.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(flown_out[static_cast<std::size_t>(k)].samples, 0U);
    EXPECT_NE(flown_out[static_cast<std::size_t>(k)].status & NavFrame::status_no_new_sample, 0U);
  }

  // A spike of 0.05 deg/s on one gyro axis, and of 0.1 m/s^2 on two accelerometer axes.
  std::vector<ImuFrame> spiked = frames;
  spiked[700].fog[1] += 8.73e-4F;
  spiked[900].acc[2] += 0.1F;
  spiked[1100].acc[1] -= 0.1F;
  Onboard filtered;
  filtered.initialize(cfg);
  const std::vector<NavFrame> filtered_out = run_all(filtered, stream_of(spiked), one_frame);
  EXPECT_EQ(filtered.counts().spikes_removed, 3U);
  int flagged = 0;
  for (const NavFrame& f : filtered_out) {
    flagged += (f.status & NavFrame::status_spike_removed) != 0U ? 1 : 0;
  }
  EXPECT_EQ(flagged, 3);
  NavCycle<P, sins::nav::SeedRates> unfiltered;
  unfiltered.initialize(cfg);
  std::vector<ImuFrame> spiked_first(spiked.begin(), spiked.end() - 3);
  const std::vector<NavFrame> unfiltered_out =
      run_all(unfiltered, stream_of(spiked_first), one_frame);
  // Velocity after the same 1497 steps: the spikes' effect, removed to a small fraction.
  const NavFrame& c = flown_out.back();
  const NavFrame& f = filtered_out.back();
  const NavFrame& u = unfiltered_out.back();
  const auto dv = [&c](const NavFrame& x) {
    return std::abs(static_cast<double>(x.v_north_mps) - static_cast<double>(c.v_north_mps)) +
           std::abs(static_cast<double>(x.v_east_mps) - static_cast<double>(c.v_east_mps));
  };
  const double unfiltered_v = dv(u);
  const double filtered_v = dv(f);
  EXPECT_GT(unfiltered_v, 5e-5);  // 0.1 m/s^2 for 1 ms, and the tilt of the gyro spike
  EXPECT_LT(filtered_v, 0.05 * unfiltered_v);
}

// The f64 and q64 frame outputs compute velocity and angles in binary32 (nav::frame_outputs):
// position bit for bit as outputs() rounded to binary64, the rest within a few binary32 rounding
// steps of outputs() rounded to binary32. Over random attitudes, positions up to the pole, wander
// angles and velocities, the largest differences are printed (wander and heading are left out at
// the pole, where they are not defined). The bounds: 2^-21 rad for the angles (two ulp at pi), and
// 2^-20 relative to the horizontal speed (at least 1 m/s) for the velocity, which the binary32
// errors of the wander angle and of its sincos also rotate.
template <class P>
void expect_frame_outputs_within_binary32_rounding(const char* name) {
  std::mt19937_64 rng(11U);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double pi = 3.141592653589793;
  double worst_angle = 0.0;
  double worst_velocity = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double lat = k % 10 == 0 ? pi / 2.0 * (k % 20 == 0 ? 1.0 : -1.0) : unit(rng) * pi / 2.0;
    const double lon = unit(rng) * pi;
    const double wander = unit(rng) * pi;
    const double h = 3000.0 * (1.0 + unit(rng));
    const double heading = unit(rng) * pi;
    const double pitch = unit(rng) * pi / 2.0 * 0.999;
    const double roll = unit(rng) * pi;
    const double speed = 300.0 * std::abs(unit(rng));
    const double v_east = speed * unit(rng);
    const double v_north = speed * unit(rng);
    const double v_up = 10.0 * unit(rng);
    sins::nav::InitialConditions<P> ic{};
    ic.lat_rad = from_host<typename P::angle>(lat);
    ic.lon_rad = from_host<typename P::angle>(lon);
    ic.wander_rad = from_host<typename P::angle>(wander);
    ic.h_m = from_host<typename P::height>(h);
    ic.heading_rad = from_host<typename P::angle>(heading);
    ic.pitch_rad = from_host<typename P::angle>(pitch);
    ic.roll_rad = from_host<typename P::angle>(roll);
    ic.v_east_mps = from_host<typename P::vel>(v_east);
    ic.v_north_mps = from_host<typename P::vel>(v_north);
    ic.v_up_mps = from_host<typename P::vel>(v_up);
    const sins::nav::NavState<P> state = sins::nav::initial_state<P>(ic);
    const auto exact = sins::nav::outputs<P>(state);
    const sins::nav::FrameOutputs frame = sins::nav::frame_outputs<P>(state);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(frame.lat_rad), sins::binary64_bits_of(exact.lat_rad));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(frame.lon_rad), sins::binary64_bits_of(exact.lon_rad));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(frame.h_m), sins::binary64_bits_of(exact.h_m));
    const auto single = [](auto x) { return static_cast<double>(sins::to_binary32(x)); };
    // Angles that wrap at +-pi compare modulo 2 pi.
    const auto angle_difference = [&](float a, auto b) {
      double d = std::abs(static_cast<double>(a) - single(b));
      return std::min(d, 2.0 * pi - d);
    };
    const bool at_pole = std::abs(std::abs(lat) - pi / 2.0) < 1e-12;
    const double d_angle =
        std::max({at_pole ? 0.0 : angle_difference(frame.wander_rad, exact.wander_rad),
                  at_pole ? 0.0 : angle_difference(frame.heading_rad, exact.heading_rad),
                  angle_difference(frame.pitch_rad, exact.pitch_rad),
                  angle_difference(frame.roll_rad, exact.roll_rad)});
    const double d_velocity =
        std::max({std::abs(static_cast<double>(frame.v_east_mps) - single(exact.v_east_mps)),
                  std::abs(static_cast<double>(frame.v_north_mps) - single(exact.v_north_mps)),
                  std::abs(static_cast<double>(frame.v_up_mps) - single(exact.v_up_mps))}) /
        std::max(std::hypot(v_east, v_north), 1.0);
    worst_angle = std::max(worst_angle, d_angle);
    worst_velocity = std::max(worst_velocity, d_velocity);
  }
  std::printf(
      "[ figures  ] %s frame outputs against outputs(): angles %.3e rad, velocity %.3e "
      "relative to the horizontal speed\n",
      name, worst_angle, worst_velocity);
  EXPECT_LE(worst_angle, std::ldexp(1.0, -21)) << name;
  EXPECT_LE(worst_velocity, std::ldexp(1.0, -20)) << name;
  EXPECT_GT(worst_angle, 0.0) << name;  // binary32 arithmetic does differ from P's rounded
}

TEST(FrameOutputs, F64VelocityAndAnglesAreWithinBinary32RoundingOfOutputs) {
  expect_frame_outputs_within_binary32_rounding<sins::nav::PresetF64>("f64");
}

TEST(FrameOutputs, Q64VelocityAndAnglesAreWithinBinary32RoundingOfOutputs) {
  expect_frame_outputs_within_binary32_rounding<sins::nav::PresetQ64>("q64");
}

// f32's frame outputs are outputs() itself.
TEST(FrameOutputs, F32AreOutputsThemselves) {
  using P = sins::nav::PresetF32;
  sins::nav::InitialConditions<P> ic{};
  ic.lat_rad = 0.973F;
  ic.lon_rad = -2.5F;
  ic.wander_rad = 0.3F;
  ic.h_m = 3000.0F;
  ic.heading_rad = 1.2F;
  ic.pitch_rad = -0.1F;
  ic.roll_rad = 0.05F;
  ic.v_east_mps = 150.0F;
  ic.v_north_mps = -40.0F;
  ic.v_up_mps = 2.0F;
  const sins::nav::NavState<P> state = sins::nav::initial_state<P>(ic);
  const auto exact = sins::nav::outputs<P>(state);
  const sins::nav::FrameOutputs frame = sins::nav::frame_outputs<P>(state);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(frame.lat_rad),
            std::bit_cast<std::uint64_t>(static_cast<double>(exact.lat_rad)));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(frame.heading_rad),
            std::bit_cast<std::uint32_t>(exact.heading_rad));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(frame.v_east_mps),
            std::bit_cast<std::uint32_t>(exact.v_east_mps));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(frame.roll_rad),
            std::bit_cast<std::uint32_t>(exact.roll_rad));
}

}  // namespace
