// The navigation firmware of the MPS2 AN386 (Cortex-M4F, qemu-system-arm -M mps2-an386): every
// 1 ms SysTick tick, the IMU bytes UART0 received go through the on-board cycle
// (sins::cycle::OnboardNavCycle, seed scheme on rate frames) and its 64-byte navigation frame goes
// out on UART0 (sins::platform::RealTimeCycle over the cortex_m backend). firmware/README.md.
//
//   sins_firmware_<preset> INITIAL_TXT --bytes N [--stall-every CYCLES --stall-ticks TICKS]
//                          [--idle-ticks TICKS]
//
// INITIAL_TXT is a scenario's start state (tests/golden/*/initial.txt), read over semihosting.
// The run ends with status 0 once N bytes have been read from the UART, every sample period they
// brought has been stepped and the last frame has left the UART; then a summary goes to standard
// output. Anything inconsistent ends it with status 1 and a message on standard error: a byte
// lost on receive, a frame cut short on transmit, more than N bytes, no byte for --idle-ticks
// ticks (default 5000) while some are still due.
//
// --stall-every C --stall-ticks T: after every C cycles the firmware sleeps T ticks before the
// next one, as a late cycle would: the UART's receive ring fills (and the flow control holds the
// input), the next tick wait reports T missed ticks, and the backlog is worked off afterwards.
//
// No heap, no exceptions: the cycle and every buffer are static.
#include <cstddef>
#include <cstdint>

#include "golden_case.hpp"
#include "golden_io.hpp"
#include "sins/cycle/onboard.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"
#include "sins/nav/state.hpp"
#include "sins/platform/cortex_m/backend.hpp"
#include "sins/platform/cortex_m/interrupt_handlers.hpp"
#include "sins/platform/rt_cycle.hpp"
#include "sins/proto/nav_frame.hpp"
#include "sins/scalar/fixed.hpp"

namespace {

#if defined(SINS_FIRMWARE_PRESET_F32)
using Preset = sins::nav::PresetF32;
constexpr const char* kPresetName = "f32";
#elif defined(SINS_FIRMWARE_PRESET_F64)
using Preset = sins::nav::PresetF64;
constexpr const char* kPresetName = "f64";
#elif defined(SINS_FIRMWARE_PRESET_Q64)
using Preset = sins::nav::PresetQ64;
constexpr const char* kPresetName = "q64";
#else
#error "define SINS_FIRMWARE_PRESET_F32, SINS_FIRMWARE_PRESET_F64 or SINS_FIRMWARE_PRESET_Q64"
#endif

namespace cm = sins::platform::cortex_m;
using Backend = cm::Backend;
using Cycle = sins::cycle::OnboardNavCycle<Preset, sins::nav::SeedRates, Backend::cycle_counter>;
using sins::golden::Line;

// One millisecond of core cycles: the cycle's budget (its timing counts the longer ones).
constexpr std::uint32_t kBudgetCycles = cm::core_clock_hz / 1000U;

int fail(const char* what, const char* detail = "") {
  Line err;
  err.text("sins_firmware_").text(kPresetName).text(": ").text(what).text(detail);
  err.emit_error();
  return 1;
}

// A decimal number; false if the text is not one or does not fit in 32 bits.
bool parse_count(const char* text, std::uint32_t& out) {
  std::uint64_t value = 0U;
  if (*text == '\0') {
    return false;
  }
  for (; *text != '\0'; ++text) {
    if (*text < '0' || *text > '9') {
      return false;
    }
    value = value * 10U + static_cast<std::uint64_t>(*text - '0');
    if (value > 0xFFFFFFFFULL) {
      return false;
    }
  }
  out = static_cast<std::uint32_t>(value);
  return true;
}

struct Options {
  const char* initial_path = nullptr;
  std::uint32_t bytes = 0U;
  bool bytes_given = false;
  std::uint32_t stall_every_cycles = 0U;
  std::uint32_t stall_ticks = 0U;
  std::uint32_t idle_ticks = 5000U;
};

// argv[0] is the program (run-qemu.sh passes the ELF's path first).
int parse_options(int argc, char** argv, Options& o) {
  for (int k = 1; k < argc; ++k) {
    const char* a = argv[k];
    std::uint32_t* value = nullptr;
    if (sins::golden::equal_text(a, "--bytes")) {
      value = &o.bytes;
      o.bytes_given = true;
    } else if (sins::golden::equal_text(a, "--stall-every")) {
      value = &o.stall_every_cycles;
    } else if (sins::golden::equal_text(a, "--stall-ticks")) {
      value = &o.stall_ticks;
    } else if (sins::golden::equal_text(a, "--idle-ticks")) {
      value = &o.idle_ticks;
    } else if (a[0] != '-' && o.initial_path == nullptr) {
      o.initial_path = a;
      continue;
    } else {
      return fail("unknown argument: ", a);
    }
    if (k + 1 == argc || !parse_count(argv[k + 1], *value)) {
      return fail("expected a whole number after ", a);
    }
    ++k;
  }
  if (o.initial_path == nullptr || !o.bytes_given) {
    return fail("usage: sins_firmware_PRESET INITIAL_TXT --bytes N ",
                "[--stall-every CYCLES --stall-ticks TICKS] [--idle-ticks TICKS]");
  }
  return 0;
}

char initial_text[4096];

int read_initial(const char* path, sins::golden::InitialState& init) {
  const int file = sins::golden::io::open_read(path);
  if (file < 0) {
    return fail("cannot open ", path);
  }
  const long n = sins::golden::io::read(file, reinterpret_cast<std::uint8_t*>(initial_text),
                                        sizeof(initial_text));
  sins::golden::io::close(file);
  if (n < 0 || static_cast<std::size_t>(n) == sizeof(initial_text)) {
    return fail("cannot read, or larger than 4 KiB: ", path);
  }
  const int bad_line = sins::golden::parse_initial(initial_text, static_cast<std::size_t>(n), init);
  if (bad_line != 0) {
    Line err;
    err.text("sins_firmware_").text(kPresetName).text(": ").text(path).text(" line ");
    err.number(static_cast<unsigned>(bad_line));
    err.text(": expected '<field> <16 hex digits>' or 'vertical fixed|free', each field once");
    err.emit_error();
    return 1;
  }
  if (!(init.rate_hz > 0.0)) {
    return fail(path, ": rate_hz must be positive");
  }
  return 0;
}

// The start state as the host's on-board cycle builds it (host_sim/app onboard.hpp): the
// scenario's binary64 values converted to the preset's scalars, wander angle 0.
sins::cycle::CycleConfig<Preset> cycle_config(const sins::golden::InitialState& init) {
  using sins::golden::to_scalar;
  using P = Preset;
  const sins::nav::InitialConditions<P> ic = sins::golden::initial_conditions<P>(init);
  const auto tau_s = to_scalar<typename P::time>(1.0 / init.rate_hz);
  return sins::cycle::onboard_cycle_config<P>(sins::nav::initial_state<P>(ic), tau_s, init.vertical,
                                              kBudgetCycles);
}

// Sleeps the given number of ticks outside the cycle (a late cycle).
void stall(std::uint32_t ticks) {
  const std::uint32_t start = cm::SysTickTimer::ticks();
  while (cm::SysTickTimer::ticks() - start < ticks) {
    cm::disable_interrupts();
    if (cm::SysTickTimer::ticks() - start < ticks) {
      cm::wait_for_interrupt();
    }
    cm::enable_interrupts();
  }
}

struct RunTotals {
  std::uint64_t cycles = 0U;
  std::uint64_t bytes_in = 0U;
  std::uint64_t steps = 0U;
  std::uint64_t ticks_missed = 0U;
  std::uint64_t stalls = 0U;
  std::uint32_t max_steps_per_cycle = 0U;
  std::uint32_t max_ticks = 0U;
  std::uint64_t cycle_counts = 0U;                            // sum of the whole cycles' counts
  std::uint64_t stage_counts[sins::cycle::stage_count] = {};  // sum of each stage's counts
};

const char* stage_name(sins::cycle::Stage s) {
  switch (s) {
    case sins::cycle::Stage::decode:
      return "decode";
    case sins::cycle::Stage::filter:
      return "filter";
    case sins::cycle::Stage::compensate:
      return "compensate";
    case sins::cycle::Stage::step:
      return "step";
    case sins::cycle::Stage::output:
      return "output";
    case sins::cycle::Stage::count:
      break;
  }
  return "?";
}

void report(const Cycle& cycle, const RunTotals& t, cm::CoreCycleCounter::Source source) {
  const Backend::uart uart;
  const sins::platform::UartCounters u = uart.counters();
  const sins::proto::ImuParserCounters& link = cycle.link_counts();
  const sins::cycle::CycleCounts& c = cycle.counts();
  const sins::cycle::CycleTiming& timing = cycle.timing();
  Line line;
  line.text("firmware ").text(kPresetName).text(" seed: ").number(t.bytes_in).text(" bytes, ");
  line.number(t.steps).text(" steps, ").number(t.cycles).text(" cycles");
  line.emit();
  line.text("ticks: missed ").number(t.ticks_missed).text(", most per wait ").number(t.max_ticks);
  line.text(", stalls ").number(t.stalls).text(", most steps per cycle ");
  line.number(t.max_steps_per_cycle).emit();
  line.text("uart: rx ").number(u.rx_bytes).text(" tx ").number(u.tx_bytes);
  line.text(" rx_overruns ").number(u.rx_overruns).text(" tx_overruns ").number(u.tx_overruns);
  line.text(" rx_holds ").number(uart.rx_holds()).emit();
  line.text("link: good ").number(link.good_frames).text(" crc_errors ").number(link.crc_errors);
  line.text(" resyncs ").number(link.resyncs).text(" frames_lost ").number(link.frames_lost);
  line.text(" bytes_dropped ").number(link.bytes_dropped).emit();
  line.text("cycle: stepped ").number(c.samples_stepped).text(" held ").number(c.samples_held);
  line.text(" spikes_removed ").number(c.spikes_removed).text(" filter_fill ");
  line.number(c.filter_fill).text(" skipped ").number(c.samples_skipped).text(" empty ");
  line.number(c.empty_cycles).emit();
  // The counts are core cycles at 25 MHz (40 ns each): DWT CYCCNT, or SysTick's count where
  // there is none. Under qemu -icount shift=0 one nanosecond is one instruction.
  const std::uint64_t ns = cm::SysTickTimer::ns_per_cycle;
  const auto mean_ns = [&](std::uint64_t counts, std::uint64_t n) {
    return n == 0U ? std::uint64_t{0} : counts * ns / n;
  };
  line.text("timing (")
      .text(source == cm::CoreCycleCounter::Source::dwt_cyccnt ? "DWT CYCCNT" : "SysTick");
  line.text(", ns): cycle mean ").number(mean_ns(t.cycle_counts, t.cycles));
  line.text(" max ").number(static_cast<std::uint64_t>(timing.max_cycle) * ns);
  line.text(", step stage per step mean ");
  line.number(mean_ns(t.stage_counts[static_cast<std::size_t>(sins::cycle::Stage::step)], t.steps));
  line.text(", cycles over 1 ms ").number(timing.overruns).emit();
  line.text("stages (ns per cycle, mean):");
  for (std::size_t k = 0; k < sins::cycle::stage_count; ++k) {
    line.text(" ").text(stage_name(static_cast<sins::cycle::Stage>(k))).text(" ");
    line.number(mean_ns(t.stage_counts[k], t.cycles));
  }
  line.emit();
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const int rc = parse_options(argc, argv, options); rc != 0) {
    return rc;
  }
  sins::golden::InitialState init;
  if (const int rc = read_initial(options.initial_path, init); rc != 0) {
    return rc;
  }
  sins::clear_fixed_status();
  // Static: the cycle is a few kilobytes, the real-time loop's buffers too.
  static Cycle cycle;
  cycle.initialize(cycle_config(init));
  static sins::platform::RealTimeCycle<Cycle> rt;

  const cm::CoreCycleCounter::Source source = Backend::start();
  Backend::tick tick;
  Backend::uart uart;

  RunTotals t;
  std::uint32_t idle_ticks = 0U;
  for (;;) {
    const sins::platform::RealTimeCycleResult r = rt.once(cycle, tick, uart);
    ++t.cycles;
    t.bytes_in += r.bytes_in;
    t.steps += r.stepped;
    t.ticks_missed += r.ticks - 1U;
    t.max_ticks = r.ticks > t.max_ticks ? r.ticks : t.max_ticks;
    t.max_steps_per_cycle = r.stepped > t.max_steps_per_cycle ? r.stepped : t.max_steps_per_cycle;
    t.cycle_counts += cycle.timing().last_cycle;
    for (std::size_t k = 0; k < sins::cycle::stage_count; ++k) {
      t.stage_counts[k] += cycle.timing().last[k];
    }

    if (r.bytes_out != sins::proto::nav_frame_size) {
      return fail("the transmit ring was full: a navigation frame was cut short");
    }
    const sins::platform::UartCounters u = uart.counters();
    if (u.rx_overruns != 0U) {
      return fail("received bytes were lost (receive overrun)");
    }
    if (t.bytes_in > options.bytes) {
      return fail("more bytes arrived than --bytes said");
    }
    if (t.bytes_in == options.bytes && uart.rx_pending() == 0U && cycle.backlog() == 0U) {
      break;
    }
    if (r.bytes_in == 0U && t.bytes_in < options.bytes) {
      idle_ticks += r.ticks;
      if (idle_ticks > options.idle_ticks) {
        Line err;
        err.text("sins_firmware_").text(kPresetName).text(": no byte for ").number(idle_ticks);
        err.text(" ticks after ").number(t.bytes_in).text(" of ").number(options.bytes);
        err.text(" bytes: the input ended early or UART0 is not connected");
        err.emit_error();
        return 1;
      }
    } else {
      idle_ticks = 0U;
    }
    if (options.stall_every_cycles != 0U && t.cycles % options.stall_every_cycles == 0U) {
      stall(options.stall_ticks);
      ++t.stalls;
    }
  }
  // The last frame leaves the UART.
  while (!uart.tx_idle()) {
    static_cast<void>(tick.wait());
  }
  report(cycle, t, source);
  return 0;
}
