// The cost of the on-board navigation cycle (sins::cycle::OnboardNavCycle) on adversarial inputs,
// counted in instructions. One harness for every target: the host counts with callgrind
// (bench/cycle_cost/host_main.cpp), the Cortex-M4F firmware with SysTick under qemu -icount
// (firmware/cycle_cost/main.cpp). docs/timing.md has the method and the results.
//
// A case is a motion (the constant sample every frame carries, the start latitude and velocity)
// and an arrival (what the measured cycle receives). Each case starts from a fresh cycle, runs
// warm-up cycles of one frame each until the outlier filter is armed and the Adams history full,
// then runs its measured cycle(s), and prints one line per measured cycle:
//
//   cycle PRESET SCHEME MOTION ARRIVAL bytes=N steps=S decode=.. filter=.. compensate=.. step=..
//         output=.. whole=..
//
// Stage counts are NavCycle's own timing records (one counter read each, included); `whole` is
// counted around NavCycle::run() and includes the timing records' upkeep. After the cases, one
// line per scheme gives the worst whole cycle and the case that produces it, and the range of
// the step stage per navigation step (over every cycle that stepped):
//
//   worst PRESET SCHEME whole=.. case=MOTION/ARRIVAL step_min=.. step_max=.. budget=.. ok|over
//         ceiling=.. ok|over
//   noise PRESET SCHEME decode_min=.. decode_max=.. ok|uneven
//   step PRESET SCHEME constant|operand-dependent ok|varies
//
// (noise: the decode stage on the 64-byte arrivals without a frame: garbage, sync storm, failed
// CRCs; step: whether the step must cost the same on every case, Budget::constant_step).
//
// The harness checks that each arrival did what it names (steps taken, CRC errors counted, the
// spike replaced in the measured cycle, the saturating motion saturating a fixed-point preset) and
// returns nonzero otherwise, when the worst cycle exceeds the ceiling, when one of those 64-byte
// arrivals costs more than twice another (a parser that rescans would), or when a step that must
// cost the same on every case does not.
#pragma once

#include <cstddef>
#include <cstdint>

#include "golden_case.hpp"
#include "sins/cycle/onboard.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/seed_scheme.hpp"
#include "sins/nav/state.hpp"
#include "sins/proto/imu_frame.hpp"
#include "sins/proto/nav_frame.hpp"

namespace sins::cost {

// What a counter must give the harness: the NavCycle clock (a static cycles()), a hook before
// every cycle, hooks just before and after each measured cycle (where an instruction trace can
// find it: firmware/cycle_cost/main.cpp), and the conversion of a sum of `intervals` counter
// differences into instructions.
template <class M>
concept InstructionMeter = cycle::CycleClock<M> && requires(std::uint32_t raw) {
  M::begin_cycle();
  M::begin_measured();
  M::end_measured();
  { M::instructions(raw, raw) } -> std::same_as<std::uint32_t>;
};

// The constant sample of a motion, the sensor's axes, and the start state. Increment frames carry
// rate x 1 ms, or the given increments when they are nonzero.
struct Motion {
  const char* name;
  double lat_deg;
  double v_east_mps;
  double v_north_mps;
  float gyro_radps[3];
  float accel_mps2[3];
  float gyro_increment_rad[3];
  float accel_increment_mps[3];
};

// Zero motion; the largest rates and accelerations of a tactical IMU (±10 rad/s, ±16 g) at
// 250 m/s; the pole and the equator at rest (Earth rate and gravity on the sensor); values just
// inside the q64 formats (rates below 256 rad/s, specific force below 2048 m/s^2; increments of
// those rates over 1 ms, and of 2047 m/s, just below the velocity format; speed 2000 m/s), which
// saturate its products.
inline constexpr Motion motions[] = {
    {"zero", 45.0, 0.0, 0.0, {0.0F, 0.0F, 0.0F}, {0.0F, 0.0F, 0.0F}, {}, {}},
    {"max-rates", 45.0, 250.0, 0.0, {10.0F, -10.0F, 10.0F}, {156.9F, -156.9F, 156.9F}, {}, {}},
    {"pole", 90.0, 0.0, 0.0, {0.0F, 0.0F, 7.292115e-5F}, {0.0F, 0.0F, 9.832F}, {}, {}},
    {"equator", 0.0, 0.0, 0.0, {0.0F, 7.292115e-5F, 0.0F}, {0.0F, 0.0F, 9.780F}, {}, {}},
    {"saturating",
     45.0,
     2000.0,
     -2000.0,
     {255.0F, -255.0F, 255.0F},
     {2047.0F, -2047.0F, 2047.0F},
     {0.255F, -0.255F, 0.255F},
     {2047.0F, -2047.0F, 2047.0F}},
};

// What the measured cycle receives after the warm-up.
enum class Arrival : std::uint8_t {
  frames_0,          // nothing: no step, the output frame repeats the solution
  frames_1,          // one frame: one step
  frames_2,          // two frames (the most one cycle reads): two steps
  crc_failed,        // two frames whose CRC fails: no step
  crc_failed_frame,  // a frame whose CRC fails, then a good one: two steps (one held)
  garbage,           // 64 bytes of noise without a frame: no step
  sync_storm,        // 64 bytes of sync words (0xA5 0x5A ...): a frame start at every other byte
  spike,             // one frame, the one the filter replaces a spike in three frames before
  lost_frames,       // two frames after a gap of three: two steps (held samples), backlog left
  backlog,           // the cycle after lost_frames, nothing new: two held-sample steps
};

struct ArrivalInfo {
  Arrival arrival;
  const char* name;
};

inline constexpr ArrivalInfo arrivals[] = {
    {Arrival::frames_0, "frames-0"},
    {Arrival::frames_1, "frames-1"},
    {Arrival::frames_2, "frames-2"},
    {Arrival::crc_failed, "crc-failed"},
    {Arrival::crc_failed_frame, "crc-failed+frame"},
    {Arrival::garbage, "garbage"},
    {Arrival::sync_storm, "sync-storm"},
    {Arrival::spike, "spike"},
    {Arrival::lost_frames, "lost-frames"},
    {Arrival::backlog, "backlog"},
};

// The budgets of the whole cycle on the Cortex-M4F, in instructions (docs/timing.md), and the
// ceiling the tests hold each preset to: the budget once it is met, until then the worst case
// measured, a little rounded up, so that the cost can only come down.
// `constant_step`: the navigation step must cost the same on every case (everywhere except the
// Cortex-M4F's software binary64, whose routines take operand-dependent paths).
struct Budget {
  const char* preset;
  std::uint32_t whole_cycle;
  std::uint32_t ceiling;
  bool constant_step = true;
};
inline constexpr Budget m4_budgets[] = {
    {"f32", 5000U, 7400U}, {"f64", 80000U, 80000U, false}, {"q64", 20000U, 50000U}};

// Warm-up cycles of one frame: the filter is armed after 7 samples, its output lags 3, and the
// Adams scheme has its history two steps later.
inline constexpr int warmup_cycles = 16;
// The spike's size on gyro X: far above the filter's threshold (2.7e-4 rad/s), within range.
inline constexpr float spike_radps = 0.05F;

// One stage's count per cycle, as printed.
struct CycleCost {
  std::uint32_t bytes;
  std::uint32_t steps;
  std::uint32_t stage[cycle::stage_count];
  std::uint32_t whole;
};

template <class P, template <class> class Scheme, InstructionMeter Meter>
class CostRun {
 public:
  using Cycle = cycle::OnboardNavCycle<P, Scheme, Meter>;
  using Sample = typename Cycle::sample_type;
  static constexpr bool increments = Cycle::increments;

  CostRun(const char* preset, const char* scheme, Budget budget)
      : preset_(preset), scheme_(scheme), budget_(budget) {}

  // Every motion with every arrival. Returns 0, or 1 after a failed check (printed).
  int run_all() {
    int rc = 0;
    for (const Motion& m : motions) {
      for (const ArrivalInfo& a : arrivals) {
        rc |= run_case(m, a);
      }
    }
    golden::Line line;
    line.text("worst ").text(preset_).text(" ").text(scheme_).text(" whole=").number(worst_);
    line.text(" case=").text(worst_motion_).text("/").text(worst_arrival_);
    line.text(" step_min=").number(step_min_).text(" step_max=").number(step_max_);
    line.text(" budget=").number(budget_.whole_cycle);
    line.text(worst_ > budget_.whole_cycle ? " over" : " ok");
    const bool over = worst_ > budget_.ceiling;
    line.text(" ceiling=").number(budget_.ceiling).text(over ? " over" : " ok").emit();
    // 64 bytes without a frame cost about the same whatever they hold: no window is rescanned
    // (imu_parser.hpp), however dense the false syncs.
    const bool rescans = noise_decode_max_ > 2U * noise_decode_min_;
    line.text("noise ").text(preset_).text(" ").text(scheme_).text(" decode_min=");
    line.number(noise_decode_min_).text(" decode_max=").number(noise_decode_max_);
    line.text(rescans ? " uneven" : " ok").emit();
    const bool uneven_step = budget_.constant_step && step_min_ != step_max_;
    line.text("step ").text(preset_).text(" ").text(scheme_);
    line.text(budget_.constant_step ? " constant" : " operand-dependent");
    line.text(uneven_step ? " varies" : " ok").emit();
    return rc | (over ? 1 : 0) | (rescans ? 1 : 0) | (uneven_step ? 1 : 0);
  }

 private:
  // The next frame of the motion, with a spike on gyro X if asked.
  void next_frame(const Motion& m, std::uint8_t (&out)[proto::imu_frame_size], bool spike) {
    proto::ImuFrame f{};
    f.sequence = sequence_++;
    f.status = increments ? proto::ImuFrame::status_increments : 0U;
    const float tau = increments ? 0.001F : 1.0F;
    const bool given = m.gyro_increment_rad[0] != 0.0F;
    for (int k = 0; k < 3; ++k) {
      f.fog[k] = increments && given ? m.gyro_increment_rad[k] : m.gyro_radps[k] * tau;
      f.acc[k] = increments && given ? m.accel_increment_mps[k] : m.accel_mps2[k] * tau;
    }
    if (spike) {
      f.fog[0] = f.fog[0] + spike_radps * tau;
    }
    f.temperature_centi_c = 2500;
    proto::encode_imu_frame(f, out);
  }

  void append_frame(const Motion& m, bool spike = false) {
    std::uint8_t frame[proto::imu_frame_size];
    next_frame(m, frame, spike);
    for (std::uint8_t b : frame) {
      bytes_[n_++] = b;
    }
  }

  void initialize(const Motion& m) {
    constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
    golden::InitialState init{};
    init.lat_rad = m.lat_deg * kDegToRad;
    init.lon_rad = 0.5;
    init.h_m = 1000.0;
    init.v_east_mps = m.v_east_mps;
    init.v_north_mps = m.v_north_mps;
    init.heading_rad = 0.3;
    init.rate_hz = 1000.0;
    init.vertical = nav::VerticalMode::fixed;
    const nav::InitialConditions<P> ic = golden::initial_conditions<P>(init);
    cycle_.initialize(cycle::onboard_cycle_config<P>(
        nav::initial_state<P>(ic), golden::to_scalar<typename P::time>(0.001), init.vertical));
    sequence_ = 0U;
  }

  CycleCost run_cycle(bool measured = false) {
    std::uint8_t frame_out[proto::nav_frame_size];
    Meter::begin_cycle();
    if (measured) {
      Meter::begin_measured();
    }
    const std::uint32_t t0 = Meter::cycles();
    const std::uint8_t steps = cycle_.run(bytes_, n_, frame_out);
    const std::uint32_t t1 = Meter::cycles();
    proto::NavFrame frame{};
    last_frame_status_ = proto::decode_nav_frame(frame_out, frame) ? frame.status : 0xFFFFU;
    if (measured) {
      Meter::end_measured();
    }
    CycleCost c{};
    c.bytes = static_cast<std::uint32_t>(n_);
    c.steps = steps;
    const cycle::CycleTiming& t = cycle_.timing();
    for (std::size_t k = 0; k < cycle::stage_count; ++k) {
      // The filter, compensate and step stages add one counter difference per sample period.
      const bool per_period = k == static_cast<std::size_t>(cycle::Stage::filter) ||
                              k == static_cast<std::size_t>(cycle::Stage::compensate) ||
                              k == static_cast<std::size_t>(cycle::Stage::step);
      c.stage[k] = Meter::instructions(t.last[k], per_period ? 2U : 1U);
    }
    c.whole = Meter::instructions(t1 - t0, 1U);
    n_ = 0U;
    return c;
  }

  int fail(const Motion& m, const ArrivalInfo& a, const char* what) {
    golden::Line err;
    err.text("cycle_cost ").text(preset_).text(" ").text(scheme_).text(" ").text(m.name);
    err.text("/").text(a.name).text(": ").text(what);
    err.emit_error();
    return 1;
  }

  void print(const Motion& m, const ArrivalInfo& a, const CycleCost& c) {
    static constexpr const char* kStage[] = {"decode", "filter", "compensate", "step", "output"};
    golden::Line line;
    line.text("cycle ").text(preset_).text(" ").text(scheme_).text(" ").text(m.name).text(" ");
    line.text(a.name).text(" bytes=").number(c.bytes).text(" steps=").number(c.steps);
    for (std::size_t k = 0; k < cycle::stage_count; ++k) {
      line.text(" ").text(kStage[k]).text("=").number(c.stage[k]);
    }
    line.text(" whole=").number(c.whole).emit();
    if (a.arrival == Arrival::garbage || a.arrival == Arrival::sync_storm ||
        a.arrival == Arrival::crc_failed) {
      const std::uint32_t decode = c.stage[static_cast<std::size_t>(cycle::Stage::decode)];
      noise_decode_min_ = decode < noise_decode_min_ ? decode : noise_decode_min_;
      noise_decode_max_ = decode > noise_decode_max_ ? decode : noise_decode_max_;
    }
    if (c.whole > worst_) {
      worst_ = c.whole;
      worst_motion_ = m.name;
      worst_arrival_ = a.name;
    }
    // Per navigation step: a two-step cycle counts both (an odd count spreads min and max).
    if (c.steps != 0U) {
      const std::uint32_t step = c.stage[static_cast<std::size_t>(cycle::Stage::step)];
      const std::uint32_t low = step / c.steps;
      const std::uint32_t high = (step + c.steps - 1U) / c.steps;
      step_min_ = low < step_min_ ? low : step_min_;
      step_max_ = high > step_max_ ? high : step_max_;
    }
  }

  int run_case(const Motion& m, const ArrivalInfo& a) {
    initialize(m);
    for (int k = 0; k < warmup_cycles; ++k) {
      append_frame(m);
      static_cast<void>(run_cycle());
    }
    const proto::ImuParserCounters link = cycle_.link_counts();
    std::uint32_t spikes_before = cycle_.counts().spikes_removed;
    std::uint32_t expect_steps = 0U;
    switch (a.arrival) {
      case Arrival::frames_0:
        break;
      case Arrival::frames_1:
        append_frame(m);
        expect_steps = 1U;
        break;
      case Arrival::frames_2:
        append_frame(m);
        append_frame(m);
        expect_steps = 2U;
        break;
      case Arrival::crc_failed:
      case Arrival::crc_failed_frame:
        append_frame(m);
        bytes_[proto::imu_frame_crc_offset] ^= 0x01U;
        append_frame(m);
        if (a.arrival == Arrival::crc_failed) {
          bytes_[proto::imu_frame_size + proto::imu_frame_crc_offset] ^= 0x01U;
        } else {
          expect_steps = 2U;  // the failed frame is a lost one: a held sample, then the good one
        }
        break;
      case Arrival::garbage: {
        std::uint64_t state = 0x5151A5A5DEADBEEFULL;
        for (std::size_t k = 0; k < 2U * proto::imu_frame_size; ++k) {
          state = state * 6364136223846793005ULL + 1442695040888963407ULL;
          const auto b = static_cast<std::uint8_t>(state >> 56U);
          bytes_[n_++] = b == proto::imu_frame_sync0 ? 0U : b;
        }
        break;
      }
      case Arrival::sync_storm:
        for (std::size_t k = 0; k < 2U * proto::imu_frame_size; ++k) {
          bytes_[n_++] = (k % 2U) == 0U ? proto::imu_frame_sync0 : proto::imu_frame_sync1;
        }
        break;
      case Arrival::spike: {
        // The spike goes in; the filter replaces it when it leaves the delay line, three frames
        // on. The measured cycle is that one.
        append_frame(m, true);
        static_cast<void>(run_cycle());
        for (int k = 0; k < 2; ++k) {
          append_frame(m);
          static_cast<void>(run_cycle());
        }
        spikes_before = cycle_.counts().spikes_removed;
        append_frame(m);
        expect_steps = 1U;
        break;
      }
      case Arrival::lost_frames:
      case Arrival::backlog:
        sequence_ = static_cast<std::uint8_t>(sequence_ + 3U);
        append_frame(m);
        append_frame(m);
        expect_steps = 2U;
        if (a.arrival == Arrival::backlog) {
          static_cast<void>(run_cycle());
        }
        break;
    }
    const CycleCost c = run_cycle(true);
    print(m, a, c);
    if (c.steps != expect_steps) {
      return fail(m, a, "the measured cycle did not step as many samples as the case says");
    }
    const proto::ImuParserCounters& link_after = cycle_.link_counts();
    const cycle::CycleCounts& after = cycle_.counts();
    if ((a.arrival == Arrival::crc_failed || a.arrival == Arrival::crc_failed_frame) &&
        link_after.crc_errors == link.crc_errors) {
      return fail(m, a, "no CRC error was counted");
    }
    if (a.arrival == Arrival::spike && after.spikes_removed == spikes_before) {
      return fail(m, a, "the filter did not replace the spike in the measured cycle");
    }
    if (is_fixed_v<typename P::dcm> && golden::equal_text(m.name, "saturating") &&
        (last_frame_status_ & proto::NavFrame::status_fixed_overflow) == 0U) {
      return fail(m, a, "the saturating motion did not saturate the fixed-point formats");
    }
    if ((a.arrival == Arrival::garbage || a.arrival == Arrival::sync_storm) &&
        link_after.good_frames != link.good_frames) {
      return fail(m, a, "the noise was taken for a frame");
    }
    return 0;
  }

  const char* preset_;
  const char* scheme_;
  Budget budget_;
  Cycle cycle_{};
  std::uint8_t bytes_[4U * proto::imu_frame_size]{};
  std::size_t n_ = 0U;
  std::uint8_t sequence_ = 0U;
  std::uint32_t worst_ = 0U;
  const char* worst_motion_ = "";
  const char* worst_arrival_ = "";
  std::uint32_t step_min_ = 0xFFFFFFFFU;
  std::uint32_t noise_decode_min_ = 0xFFFFFFFFU;
  std::uint32_t noise_decode_max_ = 0U;
  std::uint16_t last_frame_status_ = 0U;
  std::uint32_t step_max_ = 0U;
};

}  // namespace sins::cost
