#include "sins_sim/app/realtime.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include "sins/platform/posix/backend.hpp"
#include "sins/platform/rt_cycle.hpp"
#include "sins/platform/sim/fault_injector.hpp"
#include "sins/proto/nav_frame.hpp"

namespace sins::sim::app {

namespace {

namespace posix = sins::platform::posix;
using Json = nlohmann::ordered_json;

std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error(fmt::format(
        "{}: cannot open the byte stream; give an IMU frame stream (imu.bin, or a --record "
        "file of `sins imu-emulator`)",
        path.string()));
  }
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (in.bad()) {
    throw std::runtime_error(fmt::format("{}: read error", path.string()));
  }
  return bytes;
}

void ensure_parent(const std::filesystem::path& file) {
  const auto dir = file.parent_path();
  if (dir.empty()) {
    return;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("{}: cannot create the directory ({})", dir.string(), ec.message()));
  }
}

std::ofstream open_binary(const std::filesystem::path& file) {
  ensure_parent(file);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error(fmt::format(
        "{}: cannot open for writing; check the directory and its permissions", file.string()));
  }
  return out;
}

void write_json(const std::filesystem::path& file, const Json& j) {
  ensure_parent(file);
  std::ofstream out(file, std::ios::trunc);
  out << j.dump(2) << '\n';
  out.close();
  if (!out) {
    throw std::runtime_error(fmt::format("{}: writing failed (disk full?)", file.string()));
  }
}

Json link_json(const sins::proto::ImuParserCounters& c) {
  return {{"good_frames", c.good_frames}, {"crc_errors", c.crc_errors},
          {"resyncs", c.resyncs},         {"sequence_gaps", c.sequence_gaps},
          {"frames_lost", c.frames_lost}, {"bytes_dropped", c.bytes_dropped}};
}

Json cycle_counts_json(const sins::cycle::CycleCounts& c) {
  return {{"samples_stepped", c.samples_stepped}, {"samples_held", c.samples_held},
          {"value_faults", c.value_faults},       {"sensor_faults", c.sensor_faults},
          {"spikes_removed", c.spikes_removed},   {"filter_fill", c.filter_fill},
          {"samples_skipped", c.samples_skipped}, {"empty_cycles", c.empty_cycles}};
}

const char* preset_name(NavPreset p) {
  return p == NavPreset::f32 ? "f32" : p == NavPreset::f64 ? "f64" : "q64";
}

const char* scheme_name(const OnboardSetup& s) {
  if (s.scheme == NavScheme::seed) {
    return "seed";
  }
  return s.input == ImuOutputKind::increments ? "compensated-increments" : "compensated-rates";
}

// Ends the real-time loops cleanly on SIGINT or SIGTERM.
std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int /*signal*/) {
  stop_requested.store(true);
}

class StopOnSignal {
 public:
  StopOnSignal() {
    stop_requested.store(false);
    struct sigaction sa {};
    sa.sa_handler = request_stop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// A status line on stderr: redrawn in place on a terminal, one line per report in a log.
class StatusLine {
 public:
  explicit StatusLine(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0) {}
  void show(const std::string& text) {
    if (!enabled_) {
      return;
    }
    std::fprintf(stderr, tty_ ? "\r%s   " : "%s\n", text.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  ~StatusLine() {
    if (enabled_ && shown_ && tty_) {
      std::fputc('\n', stderr);
    }
  }
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

 private:
  bool enabled_;
  bool tty_;
  bool shown_ = false;
};

double percentile_ns(std::vector<std::uint32_t> v, double q) {
  if (v.empty()) {
    return 0.0;
  }
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1U) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return static_cast<double>(v[k]);
}

// "corrupt=5,drop=5,garbage=2,garbage-bytes=64,seed=7": rates per second of each fault.
sins::platform::sim::FaultPlan parse_faults(const std::string& spec, double rate_hz) {
  sins::platform::sim::FaultPlan plan;
  plan.frame_rate_hz = rate_hz;
  std::string_view rest = spec;
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1U);
    if (item.empty()) {
      continue;
    }
    const auto eq = item.find('=');
    const std::string_view key = item.substr(0, eq);
    const std::string value(eq == std::string_view::npos ? std::string_view{}
                                                         : item.substr(eq + 1U));
    const auto bad = [&](const char* what) {
      return std::invalid_argument(fmt::format(
          "--faults {}: \"{}\": {}; write e.g. corrupt=5,drop=5,garbage=2 (faults per second), "
          "optionally garbage-bytes=N (burst length 1..N) and seed=S",
          spec, item, what));
    };
    if (eq == std::string_view::npos || value.empty()) {
      throw bad("expected NAME=VALUE");
    }
    double number = 0.0;
    std::size_t used = 0;
    try {
      number = std::stod(value, &used);
    } catch (const std::exception&) {
      throw bad("the value is not a number");
    }
    if (used != value.size() || !(number >= 0.0) || number > 1e6) {
      throw bad("the value must be a number between 0 and 1e6");
    }
    if (key == "corrupt") {
      plan.corrupt_per_s = number;
    } else if (key == "drop") {
      plan.drop_per_s = number;
    } else if (key == "garbage") {
      plan.garbage_per_s = number;
    } else if (key == "garbage-bytes") {
      if (number < 1.0 || number > 4096.0 ||
          number != static_cast<double>(static_cast<std::uint32_t>(number))) {
        throw bad("garbage-bytes must be a whole number from 1 to 4096");
      }
      plan.garbage_max_bytes = static_cast<std::uint32_t>(number);
    } else if (key == "seed") {
      plan.seed = static_cast<std::uint64_t>(number);
    } else {
      throw bad("unknown fault (corrupt, drop, garbage, garbage-bytes, seed)");
    }
  }
  const double per_frame =
      (plan.corrupt_per_s + plan.drop_per_s + plan.garbage_per_s) / plan.frame_rate_hz;
  if (per_frame * (1.0 + plan.clean_gap_frames) > 0.5) {
    throw std::invalid_argument(fmt::format(
        "--faults {}: {:.3g} faults per frame is too many to keep them apart (each fault is "
        "followed by {} clean frames); lower the rates",
        spec, per_frame, plan.clean_gap_frames));
  }
  return plan;
}

Json fault_log_json(const sins::platform::sim::FaultPlan& plan,
                    const sins::platform::sim::FaultLog& log) {
  const std::uint64_t corrupted = log.frames_corrupted;
  return {{"plan",
           {{"corrupt_per_s", plan.corrupt_per_s},
            {"drop_per_s", plan.drop_per_s},
            {"garbage_per_s", plan.garbage_per_s},
            {"garbage_max_bytes", plan.garbage_max_bytes},
            {"seed", plan.seed}}},
          {"injected",
           {{"frames_in", log.frames_in},
            {"frames_sent", log.frames_sent},
            {"frames_corrupted", corrupted},
            {"frames_dropped", log.frames_dropped},
            {"garbage_bursts", log.garbage_bursts},
            {"garbage_bytes", log.garbage_bytes}}},
          // What the receiver's parser must count (sins/platform/sim/fault_injector.hpp).
          {"expected_link",
           {{"good_frames", log.frames_in - log.frames_dropped - corrupted},
            {"crc_errors_at_least", corrupted},
            {"resyncs", corrupted + log.garbage_bursts},
            {"sequence_gaps", log.frames_dropped + corrupted},
            {"frames_lost", log.frames_dropped + corrupted},
            {"bytes_dropped", 32U * corrupted + log.garbage_bytes}}}};
}

}  // namespace

void navigate_cycle(const NavigateOptions& options, OnboardSetup setup) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(options.frames);
  std::error_code ec;
  std::filesystem::create_directories(options.output_dir, ec);
  if (ec) {
    throw std::runtime_error(fmt::format("-o {}: cannot create the directory ({})",
                                         options.output_dir.string(), ec.message()));
  }
  const auto frames_path = options.output_dir / "nav-frames.bin";
  const auto counts_path = options.output_dir / "cycle-counts.json";
  std::ofstream out = open_binary(frames_path);
  // One byte per cycle and one step at most: each step gets its own output frame, whatever the
  // faults (a cycle of one byte completes at most one IMU frame). The solution after each step
  // depends on the bytes alone, so these frames are what any real-time run must reproduce.
  setup.max_steps_per_cycle = 1U;
  with_onboard_cycle(setup, [&](auto& cycle) {
    std::uint8_t frame[sins::proto::nav_frame_size];
    std::uint64_t steps = 0;
    for (const std::uint8_t b : bytes) {
      if (cycle.run(&b, 1U, frame) != 0U) {
        out.write(reinterpret_cast<const char*>(frame), sizeof(frame));
        ++steps;
      }
    }
    // The samples still queued after the last byte (a gap's held samples) step too.
    while (cycle.backlog() > 0U) {
      if (cycle.run(nullptr, 0U, frame) != 0U) {
        out.write(reinterpret_cast<const char*>(frame), sizeof(frame));
        ++steps;
      }
    }
    out.close();
    if (!out) {
      throw std::runtime_error(
          fmt::format("{}: writing failed (disk full?)", frames_path.string()));
    }
    const Json j = {{"scenario", setup.scenario_name},
                    {"preset", preset_name(setup.preset)},
                    {"scheme", scheme_name(setup)},
                    {"bytes", bytes.size()},
                    {"steps", steps},
                    {"link", link_json(cycle.link_counts())},
                    {"cycle", cycle_counts_json(cycle.counts())}};
    write_json(counts_path, j);
    if (options.progress) {
      std::fprintf(stderr, "navigate %s (%s %s, on-board cycle): %llu bytes, %llu steps\n",
                   setup.scenario_name.c_str(), preset_name(setup.preset), scheme_name(setup),
                   static_cast<unsigned long long>(bytes.size()),
                   static_cast<unsigned long long>(steps));
    }
  });
}

void rt_command(const RtOptions& options) {
  const Scenario s = load_scenario(options.scenario);
  const OnboardSetup setup = onboard_setup(s, apply_overrides(s, options.overrides));
  check_onboard_setup(setup);
  posix::SerialPort port(options.tty, options.baud);
  std::optional<std::ofstream> out;
  if (options.output) {
    out = open_binary(*options.output);
  }
  const StopOnSignal stop_on_signal;
  StatusLine status(options.status);

  with_onboard_cycle<posix::CycleCounter>(setup, [&](auto& cycle) {
    using Cycle = std::remove_reference_t<decltype(cycle)>;
    sins::platform::RealTimeCycle<Cycle> rt;
    std::vector<std::uint32_t> cycle_ns;  // the cycle's own time, from its timing record
    cycle_ns.reserve(1U << 20U);
    posix::PeriodicTick tick(1'000'000U);
    tick.start();
    const std::uint64_t start_ns = posix::MonotonicClock::now_ns();
    std::uint64_t last_byte_ns = 0;
    bool any_byte = false;
    std::uint64_t late_ticks = 0;
    std::uint64_t cycles = 0;
    std::uint32_t good_at_last_status = 0;
    std::uint64_t last_status_ns = start_ns;
    std::uint64_t first_byte_ns = 0;
    while (!stop_requested.load()) {
      const sins::platform::RealTimeCycleResult r = rt.once(cycle, tick, port);
      ++cycles;
      late_ticks += r.ticks - 1U;
      cycle_ns.push_back(cycle.timing().last_cycle);
      if (out) {
        out->write(reinterpret_cast<const char*>(r.frame), sizeof(r.frame));
      }
      const std::uint64_t now = posix::MonotonicClock::now_ns();
      if (r.bytes_in > 0U) {
        if (!any_byte) {
          first_byte_ns = now;
        }
        any_byte = true;
        last_byte_ns = now;
      }
      if (now - last_status_ns >= 1'000'000'000U) {
        const auto& link = cycle.link_counts();
        const double dt = static_cast<double>(now - last_status_ns) * 1e-9;
        status.show(fmt::format(
            "rt {:.0f} s: {:.0f} frames/s, crc errors {}, resyncs {}, gaps {} ({} lost), "
            "held {}, spikes {}, max cycle {:.1f} us, late ticks {}",
            static_cast<double>(now - start_ns) * 1e-9,
            static_cast<double>(link.good_frames - good_at_last_status) / dt, link.crc_errors,
            link.resyncs, link.sequence_gaps, link.frames_lost, cycle.counts().samples_held,
            cycle.counts().spikes_removed, static_cast<double>(cycle.timing().max_cycle) * 1e-3,
            late_ticks));
        good_at_last_status = link.good_frames;
        last_status_ns = now;
      }
      if (options.duration_s > 0.0 &&
          static_cast<double>(now - start_ns) * 1e-9 >= options.duration_s) {
        break;
      }
      if (options.idle_exit_s > 0.0 && any_byte && cycle.backlog() == 0U &&
          static_cast<double>(now - last_byte_ns) * 1e-9 >= options.idle_exit_s) {
        break;
      }
    }
    const bool flushed = port.flush(std::chrono::seconds(2));
    if (out) {
      out->close();
      if (!*out) {
        throw std::runtime_error(
            fmt::format("{}: writing failed (disk full?)", options.output->string()));
      }
    }
    const auto& link = cycle.link_counts();
    const auto uart = port.counters();
    const double active_s =
        any_byte ? static_cast<double>(last_byte_ns - first_byte_ns) * 1e-9 : 0.0;
    const Json j = {
        {"scenario", setup.scenario_name},
        {"preset", preset_name(setup.preset)},
        {"scheme", scheme_name(setup)},
        {"tty", options.tty},
        {"cycles", cycles},
        {"late_ticks", late_ticks},
        {"frames_per_s", active_s > 0.0 ? static_cast<double>(link.good_frames) / active_s : 0.0},
        {"steps", cycle.counts().samples_stepped},
        {"link", link_json(link)},
        {"cycle", cycle_counts_json(cycle.counts())},
        {"uart",
         {{"rx_bytes", uart.rx_bytes},
          {"tx_bytes", uart.tx_bytes},
          {"rx_overruns", uart.rx_overruns},
          {"tx_overruns", uart.tx_overruns},
          {"tx_flushed", flushed},
          {"io_error", port.io_error()}}},
        {"cycle_time_ns",
         {{"p50", percentile_ns(cycle_ns, 0.5)},
          {"p99_9", percentile_ns(cycle_ns, 0.999)},
          {"max", cycle.timing().max_cycle}}}};
    if (options.stats) {
      write_json(*options.stats, j);
    }
    if (options.status) {
      std::fprintf(stderr,
                   "rt: %llu cycles, %u frames (%.1f frames/s), %u steps; crc errors %u, resyncs "
                   "%u, gaps %u (%u lost); cycle time p50 %.1f us, p99.9 %.1f us, max %.1f us; "
                   "late ticks %llu; uart rx overruns %u, tx overruns %u\n",
                   static_cast<unsigned long long>(cycles), link.good_frames,
                   active_s > 0.0 ? static_cast<double>(link.good_frames) / active_s : 0.0,
                   cycle.counts().samples_stepped, link.crc_errors, link.resyncs,
                   link.sequence_gaps, link.frames_lost, percentile_ns(cycle_ns, 0.5) * 1e-3,
                   percentile_ns(cycle_ns, 0.999) * 1e-3,
                   static_cast<double>(cycle.timing().max_cycle) * 1e-3,
                   static_cast<unsigned long long>(late_ticks), uart.rx_overruns, uart.tx_overruns);
      if (const std::string error = port.io_error(); !error.empty()) {
        std::fprintf(stderr, "rt: the serial port stopped: %s\n", error.c_str());
      }
    }
  });
}

namespace {

// A pty pair for the emulator: it writes to the master; a peer opens the slave's path. The slave
// is put in raw mode here and kept open, so nothing the peer has not yet configured is echoed or
// translated.
struct PtyPair {
  int master = -1;
  int slave = -1;
  std::string slave_path;
  PtyPair() {
    char name[256] = {};
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0) {
      throw std::runtime_error(fmt::format("--pty: openpty failed: {}", std::strerror(errno)));
    }
    slave_path = name;
    termios tio{};
    if (tcgetattr(slave, &tio) == 0) {
      cfmakeraw(&tio);
      tcsetattr(slave, TCSANOW, &tio);
    }
  }
  ~PtyPair() {
    if (slave >= 0) {
      close(slave);
    }
  }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;
};

}  // namespace

void imu_emulator_command(const EmulatorOptions& options) {
  if (options.tty.has_value() == options.pty_link.has_value()) {
    throw std::invalid_argument(
        "give either --tty DEV (a serial device) or --pty FILE (make a pty pair and write its "
        "path to FILE)");
  }
  Scenario s = load_scenario(options.scenario);
  if (options.duration_s > 0.0) {
    if (options.duration_s > s.duration_s) {
      throw std::invalid_argument(fmt::format(
          "--duration {}: longer than the scenario's duration_s = {}; shorten it or lengthen the "
          "scenario",
          options.duration_s, s.duration_s));
    }
    s.duration_s = options.duration_s;
  }
  const sins::platform::sim::FaultPlan plan = parse_faults(options.faults, s.rate_hz);
  const std::vector<std::uint8_t> frames = scenario_frame_bytes(s, false);
  const std::size_t n_frames = frames.size() / sins::proto::imu_frame_size;
  sins::platform::sim::FaultInjector injector(plan);

  std::optional<PtyPair> pty;
  std::optional<posix::SerialPort> port;
  if (options.pty_link) {
    pty.emplace();
    port.emplace(posix::AdoptFd{}, pty->master, "pty master of " + pty->slave_path);
    ensure_parent(*options.pty_link);
    std::ofstream link(*options.pty_link, std::ios::trunc);
    link << pty->slave_path << '\n';
    link.close();
    if (!link) {
      throw std::runtime_error(
          fmt::format("--pty {}: cannot write the pty's path", options.pty_link->string()));
    }
  } else {
    port.emplace(*options.tty, options.baud);
  }
  std::optional<std::ofstream> record;
  if (options.record) {
    record = open_binary(*options.record);
  }
  const StopOnSignal stop_on_signal;
  StatusLine status(options.status);
  posix::PeriodicTick tick(static_cast<std::uint32_t>(1e9 / s.rate_hz + 0.5));
  tick.start();
  std::uint8_t discard[4096];
  std::uint64_t peer_bytes = 0;

  // On a pty, streaming starts when the peer shows up: its first output byte.
  if (pty) {
    if (options.status) {
      std::fprintf(stderr, "imu-emulator: %s is ready; waiting for the receiver on it\n",
                   pty->slave_path.c_str());
    }
    const std::uint64_t t0 = posix::MonotonicClock::now_ns();
    while (peer_bytes == 0U && !stop_requested.load()) {
      tick.wait();
      peer_bytes += port->read(discard, sizeof(discard));
      if (posix::MonotonicClock::now_ns() - t0 > 60'000'000'000U) {
        throw std::runtime_error(fmt::format(
            "--pty: nobody opened {} within 60 s; start the receiver, e.g. `sins rt --tty {}`",
            pty->slave_path, pty->slave_path));
      }
    }
    tick.start();  // the stream starts on a fresh grid
  }

  std::uint8_t out[sins::platform::sim::FaultInjector::max_output_bytes];
  std::size_t next = 0;
  std::uint64_t late_ticks = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t last_status_ns = posix::MonotonicClock::now_ns();
  while (next < n_frames && !stop_requested.load()) {
    const std::uint32_t periods = tick.wait();
    late_ticks += periods - 1U;
    // One frame per period: after a late wake-up the missed frames go out at once, so the mean
    // rate stays exactly rate_hz.
    for (std::uint32_t p = 0; p < periods && next < n_frames; ++p, ++next) {
      std::uint8_t frame[sins::proto::imu_frame_size];
      std::memcpy(frame, frames.data() + next * sins::proto::imu_frame_size, sizeof(frame));
      const std::size_t n = injector.apply(frame, out);
      const std::size_t taken = port->write(out, n);
      bytes_sent += taken;
      if (record) {
        record->write(reinterpret_cast<const char*>(out), static_cast<std::streamsize>(taken));
      }
    }
    peer_bytes += port->read(discard, sizeof(discard));
    const std::uint64_t now = posix::MonotonicClock::now_ns();
    if (now - last_status_ns >= 1'000'000'000U) {
      const auto& log = injector.log();
      status.show(fmt::format(
          "imu-emulator: {} of {} frames, corrupted {}, dropped {}, garbage bursts {}, late "
          "ticks {}",
          next, n_frames, log.frames_corrupted, log.frames_dropped, log.garbage_bursts,
          late_ticks));
      last_status_ns = now;
    }
  }
  const bool flushed = port->flush(std::chrono::seconds(5));
  // On a pty, stay until the receiver has gone quiet (0.5 s without a byte), so that it never
  // sees the line hang up while it still works.
  if (pty) {
    std::uint32_t quiet_ticks = 0;
    const std::uint64_t t0 = posix::MonotonicClock::now_ns();
    while (quiet_ticks < 500U && !stop_requested.load() &&
           posix::MonotonicClock::now_ns() - t0 < 60'000'000'000ULL) {
      tick.wait();
      const std::size_t n = port->read(discard, sizeof(discard));
      peer_bytes += n;
      quiet_ticks = n == 0U ? quiet_ticks + 1U : 0U;
    }
  }
  if (record) {
    record->close();
    if (!*record) {
      throw std::runtime_error(
          fmt::format("{}: writing failed (disk full?)", options.record->string()));
    }
  }
  const auto uart = port->counters();
  Json j = fault_log_json(plan, injector.log());
  j["bytes_sent"] = bytes_sent;
  j["late_ticks"] = late_ticks;
  j["uart"] = {{"tx_bytes", uart.tx_bytes},
               {"tx_overruns", uart.tx_overruns},
               {"tx_flushed", flushed},
               {"rx_bytes", uart.rx_bytes},
               {"io_error", port->io_error()}};
  if (options.fault_log) {
    write_json(*options.fault_log, j);
  }
  if (options.status) {
    const auto& log = injector.log();
    std::fprintf(stderr,
                 "imu-emulator: %llu frames in, %llu sent (%llu corrupted), %llu dropped, %llu "
                 "garbage bursts (%llu bytes); late ticks %llu; tx overruns %u\n",
                 static_cast<unsigned long long>(log.frames_in),
                 static_cast<unsigned long long>(log.frames_sent),
                 static_cast<unsigned long long>(log.frames_corrupted),
                 static_cast<unsigned long long>(log.frames_dropped),
                 static_cast<unsigned long long>(log.garbage_bursts),
                 static_cast<unsigned long long>(log.garbage_bytes),
                 static_cast<unsigned long long>(late_ticks), uart.tx_overruns);
  }
  if (const std::string error = port->io_error(); !error.empty() && options.status) {
    std::fprintf(stderr, "imu-emulator: the serial port stopped: %s\n", error.c_str());
  }
  if (uart.tx_overruns != 0U || !flushed) {
    throw std::runtime_error(fmt::format(
        "{} bytes could not be sent (the line or the receiver is too slow); the stream is "
        "incomplete, and --record holds only what was sent",
        uart.tx_overruns));
  }
}

}  // namespace sins::sim::app
