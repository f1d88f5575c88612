// The 1 ms navigation cycle (docs/nav-cycle.md): the bytes the UART received since the last cycle
// in, one navigation output frame out. The stages, in order:
//   1. decode     the streaming parser finds the IMU frames (sins/proto/imu_parser.hpp); their
//                 binary32 values are checked against the preset's formats
//                 (sins/proto/binary32.hpp);
//   2. filter     the outlier filter on the raw sensor-axis samples, in binary32 (a template
//                 parameter; PassThrough has none; sins/cycle/onboard.hpp has the seed's);
//   3. compensate the sample into the preset's formats, calibration, sensor-to-body axes, size
//                 effect (sins/imu/compensation.hpp);
//   4. step       one navigation step per IMU sample period (sins/nav/navigator.hpp);
//   5. output     the navigation output frame (sins/proto/nav_frame.hpp);
//   6. timing     cycles per stage, their maxima, a histogram of whole cycles, overruns.
//
// The navigation follows the IMU's own clock, not the cycle's: every sample period gets exactly
// one step. A sample that arrives steps with its own values. A sample that was lost (a jump in the
// IMU sequence counter) or that carries a fault (NaN, infinity, a value beyond the sensor range,
// the sensor-fault bit) steps with the last good sample held, and the output is flagged. Hence the
// solution depends on the byte stream alone, not on how its bytes were split between cycles or
// when they arrived: offline processing of the same bytes gives the same bits. A cycle steps over
// at most max_steps_per_cycle samples; a longer backlog (after a burst of lost frames) is worked
// off in the next cycles.
//
// The filter runs ahead of the compensation because the size effect differentiates the gyro
// rates: after it, a gyro spike is spread over four samples of the specific force, which a
// single-sample test cannot remove cleanly (docs/outlier-filter.md, "Where in the chain"). It
// takes the frame's binary32 values for every preset, the sensor's own format, and the sample
// goes into the preset's formats after it. A filter with a delay of d samples steps the navigation
// on the sample of d periods before: the first d sample periods are not stepped, and the solution
// lags the newest frame by d periods.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sins/imu/compensation.hpp"
#include "sins/nav/navigator.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/state.hpp"
#include "sins/proto/binary32.hpp"
#include "sins/proto/imu_frame.hpp"
#include "sins/proto/imu_parser.hpp"
#include "sins/proto/nav_frame.hpp"
#include "sins/scalar/fixed.hpp"

namespace sins::cycle {

// The cycle counter the timing records read: a type with a static cycles() returning a free-running
// count (the platform's cycle counter, e.g. DWT CYCCNT; a fake one in tests). NoClock reads 0.
template <class C>
concept CycleClock = requires {
  { C::cycles() } -> std::same_as<std::uint32_t>;
};

struct NoClock {
  static constexpr std::uint32_t cycles() { return 0U; }
};

// The outlier-filter stage for the raw sample type S: imu::SensorSample or imu::SensorIncrements
// of nav::PresetF32, the frame's binary32 values.
// A filter is constructible from the sample period tau_s and has filter(s) returning {sample,
// valid, replaced}: the sample to step on, whether it exists yet (false while a delayed filter
// fills), and a nonzero `replaced` when it removed a spike. PassThrough leaves every sample as it
// is.
template <class S>
struct PassThrough {
  struct Result {
    S sample;
    bool valid;
    std::uint8_t replaced;
  };
  constexpr PassThrough() = default;
  template <class T>
  constexpr explicit PassThrough(T /*tau_s*/) {}
  constexpr Result filter(const S& s) { return {s, true, 0U}; }
};

// The navigation output frame of a solution (docs/nav-frame.md): the header fields as given, the
// values as nav::frame_outputs gives them (binary64 position, binary32 velocity and angles).
[[nodiscard]] constexpr proto::NavFrame nav_frame_of(const nav::FrameOutputs& out,
                                                     std::uint16_t counter, std::uint16_t status,
                                                     std::uint8_t imu_sequence,
                                                     std::uint8_t samples) {
  return {.counter = counter,
          .status = status,
          .imu_sequence = imu_sequence,
          .samples = samples,
          .lat_rad = out.lat_rad,
          .lon_rad = out.lon_rad,
          .h_m = out.h_m,
          .v_east_mps = out.v_east_mps,
          .v_north_mps = out.v_north_mps,
          .v_up_mps = out.v_up_mps,
          .heading_rad = out.heading_rad,
          .pitch_rad = out.pitch_rad,
          .roll_rad = out.roll_rad,
          .wander_rad = out.wander_rad};
}

enum class Stage : std::uint8_t { decode, filter, compensate, step, output, count };
inline constexpr std::size_t stage_count = static_cast<std::size_t>(Stage::count);

// Timing records, in counts of the cycle clock.
struct CycleTiming {
  std::uint32_t last[stage_count];  // the latest cycle, per stage
  std::uint32_t max[stage_count];   // the largest per stage since initialize()
  std::uint32_t last_cycle;         // the latest whole cycle
  std::uint32_t max_cycle;          // the largest whole cycle
  // Whole cycles by duration: bucket k holds durations d with 2^(k-1) <= d < 2^k (bucket 0: d = 0),
  // the last bucket everything from 2^(histogram_buckets - 2) on.
  static constexpr std::size_t histogram_buckets = 24;
  std::uint32_t histogram[histogram_buckets];
  std::uint32_t overruns;  // cycles longer than the budget
  std::uint32_t cycles;    // cycles run
};

// What the cycle counted since initialize() (besides the parser's own counters).
struct CycleCounts {
  std::uint32_t samples_stepped;  // navigation steps
  std::uint32_t samples_held;     // steps on the held sample: lost or faulty samples
  std::uint32_t value_faults;     // frames with a NaN, an infinity or a value beyond range
  std::uint32_t sensor_faults;    // frames with the sensor-fault bit
  std::uint32_t spikes_removed;   // samples the outlier filter replaced
  std::uint32_t filter_fill;      // sample periods spent filling the filter's delay: not stepped
  std::uint32_t samples_skipped;  // lost or faulty before the first good sample: not stepped
  std::uint32_t empty_cycles;     // cycles in which no sample arrived
};

// Set-up of a cycle.
template <class P>
struct CycleConfig {
  nav::NavState<P> initial;
  typename P::time tau_s;
  nav::VerticalMode vertical;
  imu::CompensationParameters<P> compensation;
  std::uint32_t budget_cycles;  // an overrun is a cycle longer than this (0: none is checked)
  std::uint8_t max_steps_per_cycle;
};

template <class P, template <class> class Scheme, template <class> class Filter = PassThrough,
          CycleClock Clock = NoClock>
class NavCycle {
 public:
  using navigator_type = nav::Navigator<P, Scheme>;
  using sample_type = typename navigator_type::sample_type;
  static constexpr bool increments = std::is_same_v<sample_type, nav::IncrementSample<P>>;

  constexpr void initialize(const CycleConfig<P>& config) {
    navigator_.initialize(config.initial, config.tau_s, config.vertical);
    compensator_ = imu::Compensator<P>(config.compensation);
    filter_ = Filter<raw_type>(std::bit_cast<float>(proto::binary32_bits_of(config.tau_s)));
    parser_.reset();
    budget_cycles_ = config.budget_cycles;
    max_steps_ = config.max_steps_per_cycle;
    timing_ = {};
    counts_ = {};
    frames_lost_seen_ = 0U;
    has_last_sample_ = false;
    last_raw_ = {};
    last_imu_sequence_ = 0U;
    pending_first_ = 0U;
    pending_count_ = 0U;
    output_counter_ = 0U;
  }

  // One cycle on the bytes received since the last one; writes the navigation output frame.
  // Returns the number of samples stepped over.
  constexpr std::uint8_t run(const std::uint8_t* bytes, std::size_t n,
                             std::uint8_t (&frame_out)[proto::nav_frame_size]) {
    const std::uint32_t t0 = Clock::cycles();
    std::uint16_t status = 0U;

    // 1. Decode: every complete frame joins the queue, a sequence gap adds held samples first.
    const proto::ImuParserCounters before = parser_.counters();
    for (std::size_t i = 0; i < n;) {
      bool complete = false;
      i += parser_.push_some(bytes + i, n - i, decoded_, complete);
      if (complete) {
        take_frame(decoded_, status);
      }
    }
    const proto::ImuParserCounters& after = parser_.counters();
    if (after.crc_errors != before.crc_errors || after.resyncs != before.resyncs) {
      status |= proto::NavFrame::status_link_errors;
    }
    const std::uint32_t t1 = Clock::cycles();

    // 2-4. Filter, compensate and step, at most max_steps_ sample periods this cycle.
    std::uint32_t filter_cycles = 0U;
    std::uint32_t compensate_cycles = 0U;
    std::uint32_t step_cycles = 0U;
    std::uint8_t stepped = 0U;
    for (std::uint8_t period = 0U; period < max_steps_ && pending_count_ > 0U; ++period) {
      const std::uint32_t s0 = Clock::cycles();
      Pending& p = pending_[pending_first_];
      // The lost samples before this frame step first, on the held sample.
      const bool held = p.held_before > 0U || !p.usable;
      if (p.held_before > 0U) {
        --p.held_before;
      } else {
        if (p.usable) {
          last_raw_ = p.raw;
          has_last_sample_ = true;
        }
        last_imu_sequence_ = p.sequence;
        status |= p.status;
        pop_pending();
      }
      if (held && !has_last_sample_) {
        ++counts_.samples_skipped;  // nothing to hold before the first good sample
        continue;
      }
      // A held sample is the last good raw sample again, filtered and compensated like any other.
      const auto filtered = filter_sample(last_raw_);
      if (filtered.replaced != 0U) {
        ++counts_.spikes_removed;
        status |= proto::NavFrame::status_spike_removed;
      }
      if (held) {
        ++counts_.samples_held;
        status |= proto::NavFrame::status_sample_held;
      }
      const std::uint32_t s1 = Clock::cycles();
      filter_cycles += s1 - s0;
      if (!filtered.valid) {
        ++counts_.filter_fill;
        continue;
      }
      const sample_type sample = compensate(in_preset(filtered.sample));
      const std::uint32_t s2 = Clock::cycles();
      step_navigator(sample);
      ++counts_.samples_stepped;
      ++stepped;
      const std::uint32_t s3 = Clock::cycles();
      compensate_cycles += s2 - s1;
      step_cycles += s3 - s2;
    }
    if (stepped == 0U) {
      ++counts_.empty_cycles;
      status |= proto::NavFrame::status_no_new_sample;
    }
    const std::uint32_t t2 = Clock::cycles();

    // 5. The output frame.
    const nav::FrameOutputs out = navigator_.frame_outputs();
    if (out.status != 0U) {
      status |= proto::NavFrame::status_fixed_overflow;
    }
    const proto::NavFrame frame =
        nav_frame_of(out, output_counter_++, status, last_imu_sequence_, stepped);
    proto::encode_nav_frame(frame, frame_out);
    const std::uint32_t t3 = Clock::cycles();

    // 6. Timing.
    record(Stage::decode, t1 - t0);
    record(Stage::compensate, compensate_cycles);
    record(Stage::filter, filter_cycles);
    record(Stage::step, step_cycles);
    record(Stage::output, t3 - t2);
    record_cycle(t3 - t0);
    return stepped;
  }

  [[nodiscard]] constexpr const navigator_type& navigator() const { return navigator_; }
  [[nodiscard]] constexpr const proto::ImuParserCounters& link_counts() const {
    return parser_.counters();
  }
  [[nodiscard]] constexpr const CycleCounts& counts() const { return counts_; }
  [[nodiscard]] constexpr const CycleTiming& timing() const { return timing_; }
  // Samples waiting for a step (a backlog after lost frames or a burst of arrivals).
  [[nodiscard]] constexpr std::uint32_t backlog() const {
    std::uint32_t n = 0U;
    for (std::size_t k = 0; k < pending_count_; ++k) {
      n += 1U + pending_[(pending_first_ + k) % kQueue].held_before;
    }
    return n;
  }

 private:
  // The frame's values as they came, binary32 (gyro and accelerometer triads, sensor axes): the
  // filter works on them whatever the preset, and they go into the preset's formats after it
  // (docs/nav-cycle.md, "Stages").
  using raw_preset = nav::PresetF32;
  using raw_type = std::conditional_t<increments, imu::SensorIncrements<raw_preset>,
                                      imu::SensorSample<raw_preset>>;
  // The same in the preset's formats, which the compensation takes.
  using preset_raw_type =
      std::conditional_t<increments, imu::SensorIncrements<P>, imu::SensorSample<P>>;

  // A decoded frame waiting for its step: its values, or unusable.
  struct Pending {
    raw_type raw;
    std::uint32_t held_before;  // lost samples between the previous frame and this one
    std::uint8_t sequence;
    std::uint16_t status;
    bool usable;
  };
  // A ring of frames: pending_first_ is the oldest.
  static constexpr std::size_t kQueue = 8;
  static_assert((kQueue & (kQueue - 1U)) == 0U, "the ring index needs a power of 2");

  constexpr void take_frame(const proto::ImuFrame& frame, std::uint16_t& status) {
    // Lost frames (the parser's gap count grew) become held samples ahead of this one.
    const std::uint32_t lost = parser_.counters().frames_lost - frames_lost_seen_;
    frames_lost_seen_ = parser_.counters().frames_lost;
    if (pending_count_ == kQueue) {
      // The queue is full: its oldest frame is given up and steps as a held sample.
      const std::uint32_t given_up = pending_[pending_first_].held_before + 1U;
      status |= pending_[pending_first_].status | proto::NavFrame::status_sample_held;
      pop_pending();
      pending_[pending_first_].held_before += given_up;
    }
    // The frame is written in its place in the queue (no copy); an unusable frame's values are
    // never read.
    Pending& p = pending_[(pending_first_ + pending_count_) % kQueue];
    ++pending_count_;
    p.held_before = lost;
    p.sequence = frame.sequence;
    p.status = 0U;
    p.usable = true;
    if ((frame.status & proto::ImuFrame::status_gyro_saturated) != 0U) {
      p.status |= proto::NavFrame::status_gyro_saturated;
    }
    if ((frame.status & proto::ImuFrame::status_accel_saturated) != 0U) {
      p.status |= proto::NavFrame::status_accel_saturated;
    }
    if ((frame.status & proto::ImuFrame::status_sensor_fault) != 0U) {
      p.status |= proto::NavFrame::status_sensor_fault;
      ++counts_.sensor_faults;
      p.usable = false;
    }
    const bool frame_increments = (frame.status & proto::ImuFrame::status_increments) != 0U;
    if (frame_increments != increments || !convert(frame, p.raw)) {
      p.status |= proto::NavFrame::status_value_fault;
      ++counts_.value_faults;
      p.usable = false;
    }
  }

  constexpr void pop_pending() {
    pending_first_ = (pending_first_ + 1U) % kQueue;
    --pending_count_;
  }

  using gyro_type = std::conditional_t<increments, typename P::angle, typename P::rate>;
  using accel_type = std::conditional_t<increments, typename P::vel, typename P::accel>;

  // The frame's six values; false if any is a fault in the preset (NaN, infinity, beyond its
  // format), which the conversion in_preset() then never meets.
  [[nodiscard]] static constexpr bool convert(const proto::ImuFrame& f, raw_type& out) {
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      if constexpr (increments) {
        out.gyro_rad.v[k] = f.fog[k];
        out.accel_mps.v[k] = f.acc[k];
      } else {
        out.gyro_radps.v[k] = f.fog[k];
        out.accel_mps2.v[k] = f.acc[k];
      }
      ok = ok && proto::from_binary32<gyro_type>(f.fog[k]).ok() &&
           proto::from_binary32<accel_type>(f.acc[k]).ok();
    }
    return ok;
  }

  // One filtered value into the preset's format T (proto::from_binary32: exact for f32 and f64,
  // rounded once for fixed point). The frame's values fit (convert() checked them); a value the
  // filter put in their place is an extrapolation from its neighbours and may not, near the
  // format's limits: it saturates then, and raises the overflow status, as the fixed-point
  // arithmetic does.
  template <class T>
  [[nodiscard]] static constexpr T in_preset_value(float x) {
    const proto::Binary32Value<T> v = proto::from_binary32<T>(x);
    if constexpr (is_fixed_v<T>) {
      if (!v.ok()) {
        sins::detail::raise_fixed_status(FixedStatus::overflow);
        using S = typename T::storage_type;
        return T::from_raw(x < 0.0F ? std::numeric_limits<S>::min()
                                    : std::numeric_limits<S>::max());
      }
    }
    return v.value;
  }

  // A filtered sample into the preset's formats.
  [[nodiscard]] static constexpr preset_raw_type in_preset(const raw_type& raw) {
    preset_raw_type out{};
    for (int k = 0; k < 3; ++k) {
      if constexpr (increments) {
        out.gyro_rad.v[k] = in_preset_value<gyro_type>(raw.gyro_rad.v[k]);
        out.accel_mps.v[k] = in_preset_value<accel_type>(raw.accel_mps.v[k]);
      } else {
        out.gyro_radps.v[k] = in_preset_value<gyro_type>(raw.gyro_radps.v[k]);
        out.accel_mps2.v[k] = in_preset_value<accel_type>(raw.accel_mps2.v[k]);
      }
    }
    return out;
  }

  // The filter, compensation and step stages are compiled once each rather than into run(), so
  // that their cost does not depend on what the compiler makes of the code around them: the
  // counts of docs/timing.md then hold in every program that runs the cycle.
  [[gnu::noinline]] constexpr auto filter_sample(const raw_type& raw) {
    return filter_.filter(raw);
  }

  [[gnu::noinline]] constexpr void step_navigator(const sample_type& sample) {
    navigator_.step(sample);
  }

  [[gnu::noinline, nodiscard]] constexpr sample_type compensate(const preset_raw_type& raw) {
    if constexpr (increments) {
      return compensator_.compensate_increments(raw);
    } else {
      return compensator_.compensate(raw);
    }
  }

  constexpr void record(Stage s, std::uint32_t d) {
    const auto i = static_cast<std::size_t>(s);
    timing_.last[i] = d;
    timing_.max[i] = d > timing_.max[i] ? d : timing_.max[i];
  }

  constexpr void record_cycle(std::uint32_t d) {
    timing_.last_cycle = d;
    timing_.max_cycle = d > timing_.max_cycle ? d : timing_.max_cycle;
    // The bit width of d is its bucket (0 for d = 0), the last bucket holding the rest.
    const auto width = static_cast<std::size_t>(std::bit_width(d));
    const std::size_t bucket =
        width < CycleTiming::histogram_buckets - 1U ? width : CycleTiming::histogram_buckets - 1U;
    ++timing_.histogram[bucket];
    timing_.overruns += budget_cycles_ != 0U && d > budget_cycles_ ? 1U : 0U;
    ++timing_.cycles;
  }

  navigator_type navigator_{};
  imu::Compensator<P> compensator_{imu::seed_unit<P>(lit<typename P::time>("0.001"))};
  Filter<raw_type> filter_{0.001F};
  proto::ImuFrameParser parser_{};
  Pending pending_[kQueue]{};
  // The frame push_some completed last: written by it, read only right after (a member, so that no
  // cycle zeroes a frame first).
  proto::ImuFrame decoded_{};
  std::size_t pending_first_ = 0;
  std::size_t pending_count_ = 0;
  std::uint32_t frames_lost_seen_ = 0;
  raw_type last_raw_{};
  bool has_last_sample_ = false;
  std::uint8_t last_imu_sequence_ = 0;
  std::uint16_t output_counter_ = 0;
  std::uint32_t budget_cycles_ = 0;
  std::uint8_t max_steps_ = 2;
  CycleTiming timing_{};
  CycleCounts counts_{};
};

}  // namespace sins::cycle
