// The stages of the on-board 1 ms navigation cycle (docs/nav-cycle.md) and the whole cycle, per
// preset and scheme, as latency distributions: cycle/<preset>/<scheme>/<stage>.
//
// Stages, each doing the work NavCycle::run does for it (sins/cycle/nav_cycle.hpp), with the
// flown cycle's settings (sins/cycle/onboard.hpp):
//   parse          one 32-byte IMU frame through the streaming parser, byte by byte, and its six
//                  binary32 values into the preset's formats (proto::from_binary32);
//   filter         SeedOutlierFilter on the raw sensor-axis sample;
//   compensate     imu::Compensator::compensate (rates) or compensate_increments (increments);
//   step           nav::Navigator::step;
//   outputs        nav::Navigator::frame_outputs, what the cycle sends (the navigator steps between
//   calls, outside the timing); output-frame   the proto::NavFrame filled from the outputs and
//   proto::encode_nav_frame; whole          OnboardNavCycle::run on one new frame per call (one
//   step per call); whole-2frames  OnboardNavCycle::run on two new frames per call (two steps per
//   call).
// Schemes: seed (SeedRates on rate frames), compensated (CompensatedIncrements on increment
// frames), compensated-rates (CompensatedRates on rate frames).
//
// Each benchmark runs 10^6 iterations, one cycle of its stage each, and times every iteration on
// its own with std::chrono::steady_clock (CLOCK_MONOTONIC). Besides the benchmark's own mean time
// per iteration it reports the counters p50_ns, p999_ns and max_ns: the median, the 99.9th
// percentile (nearest rank) and the largest of the timed regions, in nanoseconds; and mean_ns,
// their mean (the benchmark's own time also counts the work around the timed region, such as the
// step between two outputs calls). Nothing is subtracted: the timed regions include the clock
// reads, whose cost cycle/timer-overhead gives (an empty timed region).
//
// Inputs: a ring of IMU frames from a gentle motion at a constant rate: the carrier, pitched and
// rolled, turns at 0.012 rad/s about the local vertical, so each gyro sees part of the rate and
// each accelerometer part of gravity's reaction (9.8 m/s^2), constant in body axes, plus bounded
// noise at the seed sensor's level. Increment frames carry rate x 0.001 s. The sequence counter
// counts on across the ring (its length is a multiple of 256) and the noise stays far below the
// outlier filter's thresholds, so the ring repeats without a seam: the parser finds every frame,
// the filter replaces nothing and every sample period steps once. The stage benchmarks take their
// inputs from the preceding stages run over the ring at set-up, warm up their state outside the
// timing, and check after the loop that the data stayed ordinary (an error otherwise).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "sins/cycle/nav_cycle.hpp"
#include "sins/cycle/onboard.hpp"
#include "sins/imu/compensation.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/navigator.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"
#include "sins/nav/state.hpp"
#include "sins/proto/binary32.hpp"
#include "sins/proto/imu_frame.hpp"
#include "sins/proto/imu_parser.hpp"
#include "sins/proto/nav_frame.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins/scalar/traits.hpp"

namespace {

namespace cycle = sins::cycle;
namespace imu = sins::imu;
namespace nav = sins::nav;
namespace proto = sins::proto;

using Clock = std::chrono::steady_clock;

constexpr benchmark::IterationCount kCycles = 1000000;
// Frames in the input ring: a multiple of 256, the period of the IMU sequence counter.
constexpr std::size_t kRing = 1024;
// Navigation outputs in the ring of the output-frame stage.
constexpr std::size_t kOutputRing = 128;
constexpr double kTauS = 0.001;
// One-frame cycles before the whole-cycle timing: the outlier filter is armed after 7 samples and
// its output lags 3, and the Adams history is full two steps later.
constexpr std::size_t kWarmupCycles = 16;

template <class T>
T from_host(double x) {
  if constexpr (sins::is_fixed_v<T>) {
    return sins::from_double<T>(x);
  } else {
    return static_cast<T>(x);
  }
}

// --- latency statistics -----------------------------------------------------------------------

// The duration of every timed region of one benchmark run, and their order statistics.
class Latencies {
 public:
  explicit Latencies(const benchmark::State& state)
      : ns_(static_cast<std::size_t>(state.max_iterations), 0) {}

  void add(Clock::time_point t0, Clock::time_point t1) {
    ns_[n_++] = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
  }

  // p50_ns, p999_ns and max_ns as counters: the k-th smallest duration with k = ceil(q n); and
  // mean_ns, the mean of the timed regions alone (the benchmark's own time per iteration also
  // holds the loop, the recording and, for outputs, the step between the calls).
  void report(benchmark::State& state) {
    if (n_ == 0U) {
      return;
    }
    const auto begin = ns_.begin();
    const auto end = begin + static_cast<std::ptrdiff_t>(n_);
    const std::size_t i50 = rank_index(500U);
    const std::size_t i999 = rank_index(999U);
    std::nth_element(begin, begin + static_cast<std::ptrdiff_t>(i50), end);
    // Everything from i50 on is at least the median: the higher ranks are in that part.
    std::nth_element(begin + static_cast<std::ptrdiff_t>(i50),
                     begin + static_cast<std::ptrdiff_t>(i999), end);
    const std::int64_t max = *std::max_element(begin + static_cast<std::ptrdiff_t>(i999), end);
    std::int64_t sum = 0;
    for (auto it = begin; it != end; ++it) {
      sum += *it;
    }
    state.counters["mean_ns"] =
        benchmark::Counter(static_cast<double>(sum) / static_cast<double>(n_));
    state.counters["p50_ns"] = benchmark::Counter(static_cast<double>(ns_[i50]));
    state.counters["p999_ns"] = benchmark::Counter(static_cast<double>(ns_[i999]));
    state.counters["max_ns"] = benchmark::Counter(static_cast<double>(max));
  }

 private:
  // Index of the rank ceil(n per_mille / 1000).
  [[nodiscard]] std::size_t rank_index(std::size_t per_mille) const {
    return (n_ * per_mille + 999U) / 1000U - 1U;
  }

  std::vector<std::int64_t> ns_;
  std::size_t n_ = 0;
};

// --- the input ring -----------------------------------------------------------------------------

// Bounded pseudo-random noise, uniform in [-1, 1).
class Noise {
 public:
  double next() {
    state_ ^= state_ << 13U;
    state_ ^= state_ >> 7U;
    state_ ^= state_ << 17U;
    return static_cast<double>(state_ >> 11U) * 0x1p-52 - 1.0;
  }

 private:
  std::uint64_t state_ = 0x9E3779B97F4A7C15ULL;
};

// The motion: heading rate about the local vertical, the body's pitch and roll, gravity.
constexpr double kTurnRateRadps = 0.012;
constexpr double kPitchRad = 0.1;
constexpr double kRollRad = -0.2;
constexpr double kGravityMps2 = 9.8;
// Noise amplitudes (uniform, so |noise| <= amplitude): sigma 2.3e-5 rad/s and 2.9e-3 m/s^2, the
// seed sensor's. The filter's residuals are at most 2.5 times the amplitude, well below its
// thresholds (2.66e-4 rad/s, 0.0334 m/s^2), so no sample of the ring is replaced.
constexpr double kGyroNoiseRadps = 4.0e-5;
constexpr double kAccelNoiseMps2 = 5.0e-3;

// kRing consecutive IMU frames of the motion, rates or increments, sequence 0, 1, ... (mod 256).
std::vector<std::uint8_t> make_frames(bool increments) {
  // Up in body axes (x forward, y up, z right), the third row of C_BG (nav/state.hpp).
  const double up_b[3] = {std::sin(kPitchRad), std::cos(kRollRad) * std::cos(kPitchRad),
                          -std::sin(kRollRad) * std::cos(kPitchRad)};
  double omega_b[3];
  double f_b[3];
  for (std::size_t k = 0; k < 3U; ++k) {
    omega_b[k] = kTurnRateRadps * up_b[k];
    f_b[k] = kGravityMps2 * up_b[k];
  }
  // Body to sensor axes, the inverse of the seed's permutation (imu/compensation.hpp).
  const double omega_s[3] = {-omega_b[1], -omega_b[2], omega_b[0]};
  const double f_s[3] = {f_b[1], f_b[2], -f_b[0]};
  const double scale = increments ? kTauS : 1.0;

  std::vector<std::uint8_t> bytes(kRing * proto::imu_frame_size);
  Noise noise;
  for (std::size_t i = 0; i < kRing; ++i) {
    proto::ImuFrame f{};
    f.sequence = static_cast<std::uint8_t>(i & 0xFFU);
    f.status = increments ? proto::ImuFrame::status_increments : std::uint8_t{0U};
    for (std::size_t k = 0; k < 3U; ++k) {
      f.fog[k] = static_cast<float>((omega_s[k] + kGyroNoiseRadps * noise.next()) * scale);
      f.acc[k] = static_cast<float>((f_s[k] + kAccelNoiseMps2 * noise.next()) * scale);
    }
    f.temperature_centi_c = 2500;
    std::uint8_t frame[proto::imu_frame_size];
    proto::encode_imu_frame(f, frame);
    std::copy(std::begin(frame), std::end(frame),
              bytes.begin() + static_cast<std::ptrdiff_t>(i * proto::imu_frame_size));
  }
  return bytes;
}

// The types of the cycle for preset P and scheme Scheme.
template <class P, template <class> class Scheme>
struct CycleTypes {
  using cycle_type = cycle::OnboardNavCycle<P, Scheme>;
  using navigator_type = typename cycle_type::navigator_type;
  using sample_type = typename cycle_type::sample_type;
  static constexpr bool increments = cycle_type::increments;
  using raw_type = std::conditional_t<increments, imu::SensorIncrements<P>, imu::SensorSample<P>>;
};

// A frame's six values into the preset's formats, as NavCycle converts them: each once, false if
// any is a fault.
template <class P, bool Increments, class Raw>
bool convert(const proto::ImuFrame& f, Raw& out) {
  using G = std::conditional_t<Increments, typename P::angle, typename P::rate>;
  using A = std::conditional_t<Increments, typename P::vel, typename P::accel>;
  bool ok = true;
  for (int k = 0; k < 3; ++k) {
    const proto::Binary32Value<G> g = proto::from_binary32<G>(f.fog[k]);
    const proto::Binary32Value<A> a = proto::from_binary32<A>(f.acc[k]);
    if constexpr (Increments) {
      out.gyro_rad.v[k] = g.value;
      out.accel_mps.v[k] = a.value;
    } else {
      out.gyro_radps.v[k] = g.value;
      out.accel_mps2.v[k] = a.value;
    }
    ok = ok && g.ok() && a.ok();
  }
  return ok;
}

// The flown cycle's set-up: 45 deg N at 1000 m, 100 m/s north-east, the motion's attitude.
template <class P>
cycle::CycleConfig<P> bench_config() {
  using A = typename P::angle;
  using V = typename P::vel;
  nav::InitialConditions<P> ic{};
  ic.lat_rad = from_host<A>(0.7853981633974483);
  ic.lon_rad = from_host<A>(0.5);
  ic.wander_rad = A{};
  ic.h_m = from_host<typename P::height>(1000.0);
  ic.v_east_mps = from_host<V>(70.7);
  ic.v_north_mps = from_host<V>(70.7);
  ic.v_up_mps = V{};
  ic.heading_rad = from_host<A>(0.3);
  ic.pitch_rad = from_host<A>(kPitchRad);
  ic.roll_rad = from_host<A>(kRollRad);
  return cycle::onboard_cycle_config<P>(
      nav::initial_state<P>(ic), from_host<typename P::time>(kTauS), nav::VerticalMode::fixed);
}

// The ring and what each stage takes in, from the preceding stages run over it.
template <class P, template <class> class Scheme>
struct Inputs {
  using T = CycleTypes<P, Scheme>;

  cycle::CycleConfig<P> config = bench_config<P>();
  std::vector<std::uint8_t> bytes = make_frames(T::increments);
  std::vector<typename T::raw_type> raw;             // parsed and converted, sensor axes
  std::vector<typename T::sample_type> compensated;  // body axes, the Compensator's output
  std::vector<nav::FrameOutputs> outputs;            // after consecutive steps
  bool ordinary = true;

  Inputs() {
    // Parse and convert. (The filter gives clean samples out with their input bits, so these
    // are also what the compensation takes in.)
    proto::ImuFrameParser parser;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      proto::ImuFrame frame{};
      if (parser.push(bytes[i], frame)) {
        typename T::raw_type r{};
        ordinary = ordinary && convert<P, T::increments>(frame, r);
        raw.push_back(r);
      }
    }
    ordinary = ordinary && raw.size() == kRing;
    // Compensate: the second lap, whose history is the first lap's end.
    imu::Compensator<P> compensator(config.compensation);
    for (int lap = 0; lap < 2; ++lap) {
      for (const auto& r : raw) {
        const typename T::sample_type s = compensate(compensator, r);
        if (lap == 1) {
          compensated.push_back(s);
        }
      }
    }
    // Navigate one lap, then keep the outputs of the next kOutputRing steps.
    typename T::navigator_type navigator;
    navigator.initialize(config.initial, config.tau_s, config.vertical);
    for (std::size_t i = 0; i < kRing + kOutputRing; ++i) {
      navigator.step(compensated[i % kRing]);
      if (i >= kRing) {
        outputs.push_back(navigator.frame_outputs());
        ordinary = ordinary && outputs.back().status == 0U;
      }
    }
  }

  static typename T::sample_type compensate(imu::Compensator<P>& c, const typename T::raw_type& r) {
    if constexpr (T::increments) {
      return c.compensate_increments(r);
    } else {
      return c.compensate(r);
    }
  }

  [[nodiscard]] const std::uint8_t* frame(std::size_t i) const {
    return bytes.data() + (i % kRing) * proto::imu_frame_size;
  }
};

// --- benchmarks -------------------------------------------------------------------------------

// Two clock reads with nothing between them.
void BM_timer_overhead(benchmark::State& state) {
  Latencies latencies(state);
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    const Clock::time_point t1 = Clock::now();
    latencies.add(t0, t1);
  }
  latencies.report(state);
}

template <class P, template <class> class Scheme>
void BM_parse(benchmark::State& state) {
  using T = CycleTypes<P, Scheme>;
  const Inputs<P, Scheme> in;
  proto::ImuFrameParser parser;
  benchmark::DoNotOptimize(in.bytes.data());
  benchmark::DoNotOptimize(&parser);
  std::size_t k = 0;
  // The first frame: the parser is then in sync, as it is in flight.
  for (std::size_t i = 0; i < proto::imu_frame_size; ++i) {
    proto::ImuFrame frame{};
    static_cast<void>(parser.push(in.frame(k)[i], frame));
  }
  ++k;
  std::uint32_t usable_frames = 0U;
  Latencies latencies(state);
  for (auto _ : state) {
    const std::uint8_t* bytes = in.frame(k);
    const Clock::time_point t0 = Clock::now();
    typename T::raw_type raw{};
    bool usable = false;
    for (std::size_t i = 0; i < proto::imu_frame_size; ++i) {
      proto::ImuFrame frame{};
      if (parser.push(bytes[i], frame)) {
        const bool frame_increments = (frame.status & proto::ImuFrame::status_increments) != 0U;
        usable = frame_increments == T::increments && convert<P, T::increments>(frame, raw);
      }
    }
    benchmark::DoNotOptimize(raw);
    benchmark::DoNotOptimize(usable);
    const Clock::time_point t1 = Clock::now();
    latencies.add(t0, t1);
    usable_frames += usable ? 1U : 0U;
    ++k;
  }
  latencies.report(state);
  const proto::ImuParserCounters& c = parser.counters();
  if (!in.ordinary || usable_frames != static_cast<std::uint64_t>(state.iterations()) ||
      c.crc_errors != 0U || c.frames_lost != 0U || c.resyncs != 0U) {
    state.SkipWithError("the parser did not find every frame usable");
  }
}

template <class P, template <class> class Scheme>
void BM_filter(benchmark::State& state) {
  using T = CycleTypes<P, Scheme>;
  const Inputs<P, Scheme> in;
  cycle::SeedOutlierFilter<typename T::raw_type> filter(in.config.tau_s);
  benchmark::DoNotOptimize(in.raw.data());
  benchmark::DoNotOptimize(&filter);
  // One lap: the filter is armed and its delay line full.
  for (const auto& r : in.raw) {
    benchmark::DoNotOptimize(filter.filter(r));
  }
  std::size_t k = 0;
  std::uint32_t not_clean = 0U;
  Latencies latencies(state);
  for (auto _ : state) {
    const typename T::raw_type* raw = &in.raw[k % kRing];
    const Clock::time_point t0 = Clock::now();
    const auto out = filter.filter(*raw);
    benchmark::DoNotOptimize(out);
    const Clock::time_point t1 = Clock::now();
    latencies.add(t0, t1);
    not_clean += (out.replaced != 0U || !out.valid) ? 1U : 0U;
    ++k;
  }
  latencies.report(state);
  if (!in.ordinary || not_clean != 0U) {
    state.SkipWithError("the filter replaced a sample or gave none");
  }
}

template <class P, template <class> class Scheme>
void BM_compensate(benchmark::State& state) {
  using T = CycleTypes<P, Scheme>;
  const Inputs<P, Scheme> in;
  imu::Compensator<P> compensator(in.config.compensation);
  benchmark::DoNotOptimize(in.raw.data());
  benchmark::DoNotOptimize(&compensator);
  for (const auto& r : in.raw) {
    benchmark::DoNotOptimize(Inputs<P, Scheme>::compensate(compensator, r));
  }
  std::size_t k = 0;
  Latencies latencies(state);
  for (auto _ : state) {
    const typename T::raw_type* raw = &in.raw[k % kRing];
    const Clock::time_point t0 = Clock::now();
    const typename T::sample_type sample = Inputs<P, Scheme>::compensate(compensator, *raw);
    benchmark::DoNotOptimize(sample);
    const Clock::time_point t1 = Clock::now();
    latencies.add(t0, t1);
    ++k;
  }
  latencies.report(state);
  if (!in.ordinary) {
    state.SkipWithError("the input ring is not ordinary data");
  }
}

// The navigator initialized and stepped once over the ring, so that the timed steps start from
// an ordinary state with the Adams history full.
template <class P, template <class> class Scheme>
void warm_up(typename CycleTypes<P, Scheme>::navigator_type& navigator,
             const Inputs<P, Scheme>& in) {
  navigator.initialize(in.config.initial, in.config.tau_s, in.config.vertical);
  benchmark::DoNotOptimize(in.compensated.data());
  benchmark::DoNotOptimize(&navigator);
  for (const auto& s : in.compensated) {
    navigator.step(s);
  }
}

template <class P, template <class> class Scheme>
void BM_step(benchmark::State& state) {
  using T = CycleTypes<P, Scheme>;
  const Inputs<P, Scheme> in;
  typename T::navigator_type navigator;
  warm_up<P, Scheme>(navigator, in);
  std::size_t k = 0;
  Latencies latencies(state);
  for (auto _ : state) {
    const typename T::sample_type* sample = &in.compensated[k % kRing];
    const Clock::time_point t0 = Clock::now();
    navigator.step(*sample);
    benchmark::ClobberMemory();
    const Clock::time_point t1 = Clock::now();
    latencies.add(t0, t1);
    ++k;
  }
  latencies.report(state);
  if (!in.ordinary || navigator.outputs().status != 0U) {
    state.SkipWithError("a fixed-point value saturated");
  }
}

template <class P, template <class> class Scheme>
void BM_outputs(benchmark::State& state) {
  using T = CycleTypes<P, Scheme>;
  const Inputs<P, Scheme> in;
  typename T::navigator_type navigator;
  warm_up<P, Scheme>(navigator, in);
  std::size_t k = 0;
  std::uint32_t status = 0U;
  Latencies latencies(state);
  for (auto _ : state) {
    // One step between calls, as in the cycle; not timed.
    navigator.step(in.compensated[k % kRing]);
    const Clock::time_point t0 = Clock::now();
    const nav::FrameOutputs out = navigator.frame_outputs();
    benchmark::DoNotOptimize(out);
    const Clock::time_point t1 = Clock::now();
    latencies.add(t0, t1);
    status |= out.status;
    ++k;
  }
  latencies.report(state);
  if (!in.ordinary || status != 0U) {
    state.SkipWithError("a fixed-point value saturated");
  }
}

template <class P, template <class> class Scheme>
void BM_output_frame(benchmark::State& state) {
  const Inputs<P, Scheme> in;
  benchmark::DoNotOptimize(in.outputs.data());
  std::uint8_t frame_out[proto::nav_frame_size];
  std::uint16_t output_counter = 0U;
  std::size_t k = 0;
  Latencies latencies(state);
  for (auto _ : state) {
    const nav::FrameOutputs* outputs = &in.outputs[k % kOutputRing];
    const auto imu_sequence = static_cast<std::uint8_t>(k & 0xFFU);
    const Clock::time_point t0 = Clock::now();
    const nav::FrameOutputs& out = *outputs;
    std::uint16_t status = 0U;
    if (out.status != 0U) {
      status |= proto::NavFrame::status_fixed_overflow;
    }
    const proto::NavFrame frame =
        cycle::nav_frame_of(out, output_counter++, status, imu_sequence, 1U);
    proto::encode_nav_frame(frame, frame_out);
    benchmark::DoNotOptimize(frame_out);
    const Clock::time_point t1 = Clock::now();
    latencies.add(t0, t1);
    ++k;
  }
  latencies.report(state);
  if (!in.ordinary) {
    state.SkipWithError("a fixed-point value saturated");
  }
}

// OnboardNavCycle::run on FramesPerCall new frames per call.
template <class P, template <class> class Scheme, std::size_t FramesPerCall>
void BM_whole(benchmark::State& state) {
  using T = CycleTypes<P, Scheme>;
  static_assert(kRing % FramesPerCall == 0U, "calls must not straddle the end of the ring");
  const Inputs<P, Scheme> in;
  typename T::cycle_type nav_cycle;
  nav_cycle.initialize(in.config);
  benchmark::DoNotOptimize(in.bytes.data());
  benchmark::DoNotOptimize(&nav_cycle);
  std::uint8_t frame_out[proto::nav_frame_size];
  std::size_t k = 0;
  for (; k < kWarmupCycles; ++k) {
    static_cast<void>(nav_cycle.run(in.frame(k), proto::imu_frame_size, frame_out));
  }
  const std::uint32_t stepped_before = nav_cycle.counts().samples_stepped;
  std::uint64_t stepped = 0U;
  std::uint64_t short_cycles = 0U;
  Latencies latencies(state);
  for (auto _ : state) {
    const std::uint8_t* bytes = in.frame(k);
    const Clock::time_point t0 = Clock::now();
    const std::uint8_t steps =
        nav_cycle.run(bytes, FramesPerCall * proto::imu_frame_size, frame_out);
    benchmark::DoNotOptimize(steps);
    benchmark::DoNotOptimize(frame_out);
    const Clock::time_point t1 = Clock::now();
    latencies.add(t0, t1);
    stepped += steps;
    short_cycles += steps != FramesPerCall ? 1U : 0U;
    k += FramesPerCall;
  }
  latencies.report(state);
  const cycle::CycleCounts& counts = nav_cycle.counts();
  const proto::ImuParserCounters& link = nav_cycle.link_counts();
  const auto iterations = static_cast<std::uint64_t>(state.iterations());
  if (!in.ordinary || short_cycles != 0U || stepped != iterations * FramesPerCall ||
      counts.samples_stepped - stepped_before != static_cast<std::uint32_t>(stepped) ||
      counts.samples_held != 0U || counts.spikes_removed != 0U || counts.value_faults != 0U ||
      counts.sensor_faults != 0U || link.crc_errors != 0U || link.frames_lost != 0U ||
      nav_cycle.backlog() != 0U) {
    state.SkipWithError("a cycle did not step every frame on ordinary data");
  }
}

// --- registration -------------------------------------------------------------------------------

template <class P, template <class> class Scheme>
void register_scheme(const char* scheme) {
  const std::string prefix = std::string("cycle/") + P::name + "/" + scheme + "/";
  const auto add = [&prefix](const char* stage, void (*fn)(benchmark::State&)) {
    benchmark::RegisterBenchmark((prefix + stage).c_str(), fn)->Iterations(kCycles)->Repetitions(1);
  };
  add("parse", &BM_parse<P, Scheme>);
  add("filter", &BM_filter<P, Scheme>);
  add("compensate", &BM_compensate<P, Scheme>);
  add("step", &BM_step<P, Scheme>);
  add("outputs", &BM_outputs<P, Scheme>);
  add("output-frame", &BM_output_frame<P, Scheme>);
  add("whole", &BM_whole<P, Scheme, 1U>);
  add("whole-2frames", &BM_whole<P, Scheme, 2U>);
}

template <class P>
void register_preset() {
  register_scheme<P, nav::SeedRates>("seed");
  register_scheme<P, nav::CompensatedIncrements>("compensated");
  register_scheme<P, nav::CompensatedRates>("compensated-rates");
}

[[maybe_unused]] const bool registered = [] {
  benchmark::RegisterBenchmark("cycle/timer-overhead", &BM_timer_overhead)
      ->Iterations(kCycles)
      ->Repetitions(1);
  register_preset<nav::PresetF32>();
  register_preset<nav::PresetF64>();
  register_preset<nav::PresetQ64>();
  return true;
}();

}  // namespace
