#include "sins_sim/app/commands.hpp"

#include <fmt/format.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <unistd.h>

#include "sins_sim/app/errors.hpp"
#include "sins_sim/app/nav_driver.hpp"
#include "sins_sim/app/onboard.hpp"
#include "sins_sim/app/plots.hpp"
#include "sins_sim/app/realtime.hpp"
#include "sins_sim/sensor_model.hpp"
#include "sins_sim/trajectory.hpp"

namespace sins::sim::app {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegPerHourToRadPerS = kDegToRad / 3600.0;

// Progress on stderr, at most every two seconds, for runs that take longer than that.
class Progress {
 public:
  Progress(std::string what, std::uint64_t total, bool enabled)
      : what_(std::move(what)),
        total_(total),
        enabled_(enabled),
        last_(std::chrono::steady_clock::now()) {}

  void update(std::uint64_t done) {
    if (!enabled_ || (done & 1023U) != 0U) {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(2)) {
      return;
    }
    last_ = now;
    shown_ = true;
    // On a terminal the line is redrawn in place; in a log, one line per report.
    std::fprintf(stderr, tty_ ? "\r%s: %3.0f %%" : "%s: %3.0f %%\n", what_.c_str(),
                 100.0 * static_cast<double>(done) / static_cast<double>(total_));
    std::fflush(stderr);
  }

  ~Progress() {
    if (shown_) {
      std::fprintf(stderr, tty_ ? "\r%s: 100 %%\n" : "%s: 100 %%\n", what_.c_str());
    }
  }

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

 private:
  std::string what_;
  std::uint64_t total_;
  bool enabled_;
  bool tty_ = isatty(fileno(stderr)) != 0;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_;
};

std::uint64_t sample_count(const Scenario& s) {
  return static_cast<std::uint64_t>(std::llround(s.duration_s * s.rate_hz));
}

// Whole IMU samples per navigation output.
std::uint64_t output_stride(const Scenario& s, const NavSettings& nav) {
  const double ratio = s.rate_hz / nav.output_hz;
  const auto stride = static_cast<std::uint64_t>(std::llround(ratio));
  if (stride == 0 || std::abs(ratio - static_cast<double>(stride)) > 1e-9 * ratio) {
    throw std::invalid_argument(fmt::format(
        "{}: output rate {} Hz: the IMU rate {} Hz must be a whole multiple of it; choose e.g. "
        "100 Hz",
        s.source.string(), nav.output_hz, s.rate_hz));
  }
  return stride;
}

Trajectory make_trajectory(const Scenario& s) {
  try {
    return Trajectory(s.start, s.motions, s.duration_s);
  } catch (const TrajectoryError& e) {
    throw std::invalid_argument(fmt::format("{}: {}", s.source.string(), e.what()));
  }
}

SensorErrorConfig sensor_errors(const ImuSettings& imu, double rate_hz) {
  SensorErrorConfig c;
  c.gyro.bias_body_radps = imu.gyro_bias_body_dph * kDegPerHourToRadPerS;
  c.accel.bias_body_mps2 = imu.accel_bias_body_mps2;
  c.gyro.white_noise_sigma_radps = imu.gyro_noise_dps * kDegToRad;
  c.accel.white_noise_sigma_mps2 = imu.accel_noise_mps2;
  c.gyro.spikes_per_s = imu.spikes_per_s;
  c.accel.spikes_per_s = imu.spikes_per_s;
  c.gyro.spike_amplitude_radps = imu.spike_gyro_dps * kDegToRad;
  c.accel.spike_amplitude_mps2 = imu.spike_accel_mps2;
  if (imu.quantize) {
    // The LSBs are given in rate units; an increment counter's LSB is that times tau.
    if (imu.output == ImuOutputKind::rates) {
      c.gyro.lsb_rate_radps = imu.gyro_lsb_dps * kDegToRad;
      c.accel.lsb_rate_mps2 = imu.accel_lsb_mps2;
    } else {
      c.gyro.lsb_increment_rad = imu.gyro_lsb_dps * kDegToRad / rate_hz;
      c.accel.lsb_increment_mps = imu.accel_lsb_mps2 / rate_hz;
    }
  }
  return c;
}

ImuOutput sensor_output(ImuOutputKind kind) {
  return kind == ImuOutputKind::rates ? ImuOutput::rates : ImuOutput::increments;
}

// The frames of a scenario, one per sample: frame m carries the sample at t_m = m tau (rates) or
// the increment over (t_{m-1}, t_m] (increments).
class FrameSource {
 public:
  FrameSource(const Scenario& s, const Trajectory& trajectory)
      : trajectory_(trajectory),
        model_(sensor_errors(s.imu, s.rate_hz), sensor_output(s.imu.output), s.rate_hz, s.seed),
        increments_(s.imu.output == ImuOutputKind::increments),
        tau_s_(1.0 / s.rate_hz) {}

  sins::proto::ImuFrame frame(std::uint64_t m) {
    const double t1 = static_cast<double>(m) * tau_s_;
    if (increments_) {
      const double t0 = static_cast<double>(m - 1) * tau_s_;
      BodyIncrementKinematics body;
      body.over_interval = trajectory_.increments(t0, t1);
      body.omega_begin_b_radps = trajectory_.signals(t0).omega_ib_b_radps;
      body.omega_end_b_radps = trajectory_.signals(t1).omega_ib_b_radps;
      return model_.next_frame(body);
    }
    BodyKinematics body;
    body.at_t = trajectory_.signals(t1);
    body.omega_dot_b_radps2 = trajectory_.omega_dot_ib_b(t1);
    return model_.next_frame(body);
  }

 private:
  const Trajectory& trajectory_;
  SensorModel model_;
  bool increments_;
  double tau_s_;
};

NavDriverConfig driver_config(const Scenario& s, const NavSettings& nav) {
  NavDriverConfig c;
  c.preset = nav.preset;
  c.scheme = nav.scheme;
  c.height = nav.height;
  c.input = s.imu.output;
  c.rate_hz = s.rate_hz;
  c.damping_time_s = nav.damping_time_s;
  return c;
}

void ensure_directory(const std::filesystem::path& dir, const char* what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("{} {}: cannot create the directory ({}); choose a "
                    "writable place",
                    what, dir.string(), ec.message()));
  }
}

std::ofstream open_output(const std::filesystem::path& file, std::ios::openmode mode = {}) {
  std::ofstream out(file, std::ios::out | std::ios::trunc | mode);
  if (!out) {
    throw std::runtime_error(fmt::format(
        "{}: cannot open for writing; check the directory and its permissions", file.string()));
  }
  return out;
}

void close_output(std::ofstream& out, const std::filesystem::path& file) {
  out.close();
  if (!out) {
    throw std::runtime_error(fmt::format(
        "{}: writing failed (disk full?); nothing was lost but this file", file.string()));
  }
}

std::string truth_csv_header() {
  return "t_s,lat_deg,lon_deg,height_m,ve_mps,vn_mps,vu_mps,heading_deg,pitch_deg,roll_deg\n";
}

std::string truth_csv_row(const TruthState& t) {
  return fmt::format(
      "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
      "{:.17g}\n",
      t.t_s, t.lat_rad * kRadToDeg, t.lon_rad * kRadToDeg, t.height_m, t.v_enu_mps.x(),
      t.v_enu_mps.y(), t.v_enu_mps.z(), t.heading_rad * kRadToDeg, t.pitch_rad * kRadToDeg,
      t.roll_rad * kRadToDeg);
}

std::string nav_csv_header() {
  return "t_s,lat_deg,lon_deg,height_m,ve_mps,vn_mps,vu_mps,heading_deg,pitch_deg,roll_deg,"
         "status\n";
}

std::string nav_csv_row(const NavRecord& r) {
  return fmt::format(
      "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", r.t_s,
      r.lat_rad * kRadToDeg, r.lon_rad * kRadToDeg, r.height_m, r.v_enu_mps.x(), r.v_enu_mps.y(),
      r.v_enu_mps.z(), r.heading_rad * kRadToDeg, r.pitch_rad * kRadToDeg, r.roll_rad * kRadToDeg,
      r.status);
}

sins::proto::ImuFrame decode_or_throw(const std::uint8_t (&bytes)[32], std::uint64_t m,
                                      const std::filesystem::path& source) {
  sins::proto::ImuFrame frame{};
  const auto check = sins::proto::decode_imu_frame(bytes, frame);
  if (check != sins::proto::FrameCheck::ok) {
    throw std::runtime_error(fmt::format(
        "{}: frame {} (bytes {}..{}): {}; the stream is not an IMU frame v1 stream "
        "(docs/imu-frame.md) or is damaged",
        source.string(), m, (m - 1) * 32, m * 32 - 1,
        check == sins::proto::FrameCheck::bad_sync ? "no sync bytes A5 5A" : "CRC mismatch"));
  }
  return frame;
}

}  // namespace

NavSettings apply_overrides(const Scenario& scenario, const NavOverrides& o) {
  NavSettings nav = scenario.nav;
  if (o.preset) {
    const auto p = nav_preset_from_string(*o.preset);
    if (!p) {
      throw std::invalid_argument(
          fmt::format("--preset {}: unknown preset; use f32, f64 or q64", *o.preset));
    }
    nav.preset = *p;
  }
  if (o.scheme) {
    const auto s = nav_scheme_from_string(*o.scheme);
    if (!s) {
      throw std::invalid_argument(
          fmt::format("--scheme {}: unknown scheme; use seed or compensated", *o.scheme));
    }
    nav.scheme = *s;
  }
  if (o.height) {
    const auto h = height_mode_from_string(*o.height);
    if (!h) {
      throw std::invalid_argument(
          fmt::format("--height {}: unknown height mode; use free, fixed or damped", *o.height));
    }
    nav.height = *h;
  }
  if (o.output_hz) {
    if (!(*o.output_hz > 0.0) || !std::isfinite(*o.output_hz)) {
      throw std::invalid_argument(
          fmt::format("--output-hz {}: must be a positive rate in Hz", *o.output_hz));
    }
    nav.output_hz = *o.output_hz;
  }
  return nav;
}

// The start state as binary64 bit patterns, for a program that reads the frame stream with the
// kernel alone (the golden runner, tests/golden/runner): no decimal parsing, no rounding.
std::string initial_state_text(const Scenario& s, const TruthState& t0) {
  const auto bits = [](double x) {
    return fmt::format("{:016x}", std::bit_cast<std::uint64_t>(x));
  };
  std::string out = fmt::format(
      "# Start state of {} (written by `sins simulate`): binary64 bit patterns in hexadecimal.\n",
      s.name);
  const std::pair<const char*, double> fields[] = {
      {"lat_rad", t0.lat_rad},
      {"lon_rad", t0.lon_rad},
      {"h_m", t0.height_m},
      {"v_east_mps", t0.v_enu_mps.x()},
      {"v_north_mps", t0.v_enu_mps.y()},
      {"v_up_mps", t0.v_enu_mps.z()},
      {"heading_rad", t0.heading_rad},
      {"pitch_rad", t0.pitch_rad},
      {"roll_rad", t0.roll_rad},
      {"rate_hz", s.rate_hz},
  };
  for (const auto& [name, value] : fields) {
    out += fmt::format("{} {}\n", name, bits(value));
  }
  const char* vertical = s.nav.height == HeightMode::fixed  ? "fixed"
                         : s.nav.height == HeightMode::free ? "free"
                                                            : "damped";
  out += fmt::format("vertical {}\n", vertical);
  return out;
}

void simulate_command(const SimulateOptions& options) {
  Scenario s = load_scenario(options.scenario);
  if (options.imu_output) {
    const auto kind = imu_output_from_string(*options.imu_output);
    if (!kind) {
      throw std::invalid_argument(fmt::format(
          "--imu-output {}: expected \"rates\" or \"increments\"", *options.imu_output));
    }
    s.imu.output = *kind;
  }
  const Trajectory trajectory = make_trajectory(s);
  ensure_directory(options.output_dir, "-o");
  const auto imu_path = options.output_dir / "imu.bin";
  const auto truth_path = options.output_dir / "truth.csv";
  const auto initial_path = options.output_dir / "initial.txt";
  {
    std::ofstream initial = open_output(initial_path);
    initial << initial_state_text(s, trajectory.truth(0.0));
    close_output(initial, initial_path);
  }
  std::ofstream imu = open_output(imu_path, std::ios::binary);
  std::ofstream truth = open_output(truth_path);
  truth << truth_csv_header() << truth_csv_row(trajectory.truth(0.0));
  FrameSource source(s, trajectory);
  const std::uint64_t n = sample_count(s);
  Progress progress("simulate " + s.name, n, options.progress);
  for (std::uint64_t m = 1; m <= n; ++m) {
    write_imu_frame(source.frame(m), imu);
    truth << truth_csv_row(trajectory.truth(static_cast<double>(m) / s.rate_hz));
    progress.update(m);
  }
  close_output(imu, imu_path);
  close_output(truth, truth_path);
}

OnboardSetup onboard_setup(const Scenario& s, const NavSettings& nav) {
  OnboardSetup o;
  o.preset = nav.preset;
  o.scheme = nav.scheme;
  o.input = s.imu.output;
  o.height = nav.height;
  o.rate_hz = s.rate_hz;
  o.initial = make_trajectory(s).truth(0.0);
  o.scenario_name = s.name;
  return o;
}

std::vector<std::uint8_t> scenario_frame_bytes(const Scenario& s, bool show_progress) {
  const Trajectory trajectory = make_trajectory(s);
  FrameSource source(s, trajectory);
  const std::uint64_t n = sample_count(s);
  std::vector<std::uint8_t> bytes;
  bytes.reserve(n * sins::proto::imu_frame_size);
  Progress progress("simulate " + s.name, n, show_progress);
  for (std::uint64_t m = 1; m <= n; ++m) {
    std::uint8_t frame[sins::proto::imu_frame_size];
    sins::proto::encode_imu_frame(source.frame(m), frame);
    bytes.insert(bytes.end(), frame, frame + sins::proto::imu_frame_size);
    progress.update(m);
  }
  return bytes;
}

void navigate_command(const NavigateOptions& options) {
  const Scenario s = load_scenario(options.scenario);
  const NavSettings nav = apply_overrides(s, options.overrides);
  if (options.nav_frames) {
    navigate_cycle(options, onboard_setup(s, nav));
    return;
  }
  const std::uint64_t stride = output_stride(s, nav);
  const Trajectory trajectory = make_trajectory(s);
  std::ifstream in(options.frames, std::ios::binary);
  if (!in) {
    throw std::runtime_error(
        fmt::format("{}: cannot open the frame stream; give the imu.bin written by `sins simulate`",
                    options.frames.string()));
  }
  const auto size = std::filesystem::file_size(options.frames);
  if (size % 32U != 0U) {
    throw std::runtime_error(fmt::format(
        "{}: {} bytes is not a whole number of 32-byte frames; the stream is truncated or not "
        "an IMU frame v1 stream",
        options.frames.string(), size));
  }
  const std::uint64_t n = size / 32U;
  ensure_directory(options.output_dir, "-o");
  const auto nav_path = options.output_dir / "nav.csv";
  std::ofstream out = open_output(nav_path);
  NavDriver driver(driver_config(s, nav), trajectory.truth(0.0));
  out << nav_csv_header() << nav_csv_row(driver.record(0.0));
  Progress progress("navigate " + s.name, n, options.progress);
  for (std::uint64_t m = 1; m <= n; ++m) {
    std::uint8_t bytes[32];
    in.read(reinterpret_cast<char*>(bytes), 32);
    const double t = static_cast<double>(m) / s.rate_hz;
    if (nav.height == HeightMode::damped) {
      driver.set_external_height(trajectory.truth(t).height_m);
    }
    driver.step(decode_or_throw(bytes, m, options.frames), m);
    if (m % stride == 0U) {
      out << nav_csv_row(driver.record(t));
    }
    progress.update(m);
  }
  close_output(out, nav_path);
}

namespace {

// Every frame of a scenario, in memory.
std::vector<sins::proto::ImuFrame> simulate_frames(const Scenario& s, const Trajectory& trajectory,
                                                   bool show_progress) {
  FrameSource source(s, trajectory);
  const std::uint64_t n = sample_count(s);
  std::vector<sins::proto::ImuFrame> frames;
  frames.reserve(n);
  Progress progress("simulate " + s.name, n, show_progress);
  for (std::uint64_t m = 1; m <= n; ++m) {
    frames.push_back(source.frame(m));
    progress.update(m);
  }
  return frames;
}

// Navigates the frames (each encoded to its 32 bytes and decoded, as on board) and compares the
// solution with truth at the output rate and at the last step.
RunReport navigate_and_compare(const Scenario& s, const NavSettings& nav,
                               const Trajectory& trajectory,
                               const std::vector<sins::proto::ImuFrame>& frames,
                               std::vector<ErrorSample>* series, bool show_progress) {
  const std::uint64_t stride = output_stride(s, nav);
  NavDriver driver(driver_config(s, nav), trajectory.truth(0.0));
  RunReport report;
  report.scenario = s.name;
  report.preset = std::string(to_string(nav.preset));
  report.scheme = std::string(to_string(nav.scheme));
  report.imu_output = std::string(to_string(s.imu.output));
  report.height = std::string(to_string(nav.height));
  const auto record = [&](const ErrorSample& e) {
    accumulate(report, e);
    if (series != nullptr) {
      series->push_back(e);
    }
  };
  record(compare(driver.record(0.0), trajectory.truth(0.0)));
  const std::uint64_t n = frames.size();
  Progress progress(fmt::format("navigate {} ({} {})", s.name, report.preset, report.scheme), n,
                    show_progress);
  for (std::uint64_t m = 1; m <= n; ++m) {
    std::uint8_t bytes[32];
    sins::proto::encode_imu_frame(frames[m - 1], bytes);
    const double t = static_cast<double>(m) / s.rate_hz;
    if (nav.height == HeightMode::damped) {
      driver.set_external_height(trajectory.truth(t).height_m);
    }
    driver.step(decode_or_throw(bytes, m, "the simulated stream"), m);
    if (m % stride == 0U || m == n) {
      const NavRecord r = driver.record(t);
      report.status = r.status;
      record(compare(r, trajectory.truth(t)));
    }
    progress.update(m);
  }
  report.steps = n;
  report.duration_s = static_cast<double>(n) / s.rate_hz;
  return report;
}

}  // namespace

void run_command(const RunOptions& options) {
  const Scenario s = load_scenario(options.scenario);
  const NavSettings nav = apply_overrides(s, options.overrides);
  (void)output_stride(s, nav);  // a bad output rate is reported before the simulation runs
  // Output places are made (or refused) before the run, not after it.
  for (const auto& file : {options.report_json, options.errors_csv}) {
    if (file && file->has_parent_path()) {
      ensure_directory(file->parent_path(), "the directory of");
    }
  }
  if (options.plots_dir) {
    ensure_directory(*options.plots_dir, "--plots");
  }
  const Trajectory trajectory = make_trajectory(s);
  const auto frames = simulate_frames(s, trajectory, options.progress);
  std::vector<ErrorSample> series;
  const RunReport report =
      navigate_and_compare(s, nav, trajectory, frames, &series, options.progress);

  if (options.report_json) {
    std::ofstream out = open_output(*options.report_json);
    out << report_json(report);
    close_output(out, *options.report_json);
  }
  std::optional<std::filesystem::path> errors_csv = options.errors_csv;
  if (options.plots_dir && !errors_csv) {
    errors_csv = *options.plots_dir / "errors.csv";
  }
  if (errors_csv) {
    std::ofstream out = open_output(*errors_csv);
    out << error_csv_header();
    for (const ErrorSample& e : series) {
      out << error_csv_row(e);
    }
    close_output(out, *errors_csv);
  }
  std::fputs(report_table(report).c_str(), stdout);
  if (options.plots_dir) {
    const auto written = plot_errors(*errors_csv, *options.plots_dir, report);
    for (const auto& file : written) {
      std::printf("plot: %s\n", file.string().c_str());
    }
  }
}

void table_command(const TableOptions& options) {
  std::string md =
      "# Navigation accuracy per scenario, preset and scheme\n\n"
      "Generated by `cmake --build --preset test --target accuracy-doc` (`sins table`) from the\n"
      "scenarios in `examples/`: each scenario is simulated once (its trajectory, its IMU errors\n"
      "and noise, seeded), and the same frame stream is navigated by every preset and scheme. The\n"
      "figures are the largest errors against truth over the run, sampled at the scenario's\n"
      "output rate (docs/scenario-files.md). The seed scheme takes rate samples only.\n\n"
      "| scenario | IMU | preset | scheme | horizontal (m) | height (m) | velocity (m/s) | "
      "attitude (rad) | heading (rad) | status |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& file : options.scenarios) {
    const Scenario s = load_scenario(file);
    const Trajectory trajectory = make_trajectory(s);
    const auto frames = simulate_frames(s, trajectory, options.progress);
    for (const NavPreset preset : {NavPreset::f32, NavPreset::f64, NavPreset::q64}) {
      for (const NavScheme scheme : {NavScheme::seed, NavScheme::compensated}) {
        if (scheme == NavScheme::seed && s.imu.output == ImuOutputKind::increments) {
          continue;
        }
        NavSettings nav = s.nav;
        nav.preset = preset;
        nav.scheme = scheme;
        const RunReport r =
            navigate_and_compare(s, nav, trajectory, frames, nullptr, options.progress);
        md +=
            fmt::format("| {} | {} | {} | {} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {} |\n",
                        r.scenario, r.imu_output, r.preset, r.scheme, r.max.horizontal_m,
                        r.max.height_m, r.max.velocity_mps, r.max.attitude_rad, r.max.heading_rad,
                        r.status == 0U ? "ok" : "saturated");
        std::printf("%s",
                    fmt::format("{} {} {}: horizontal {:.3e} m, attitude {:.3e} rad\n", r.scenario,
                                r.preset, r.scheme, r.max.horizontal_m, r.max.attitude_rad)
                        .c_str());
      }
    }
  }
  md +=
      "\nReading the table: `attitude` is the angle between the navigated and the true body "
      "attitude and\nstays meaningful at a pole, where heading is undefined (polar_crossing). "
      "`f32` adds its per-step\nC_NE and height increments with their rounding carried "
      "(compensated summation), so that\nits position moves with its velocity at any speed; "
      "its larger errors are those of binary32\nattitude and velocity arithmetic. `status` is "
      "`saturated` when a fixed-point value saturated\nduring the run.\n";
  std::ofstream out = open_output(options.markdown);
  out << md;
  close_output(out, options.markdown);
}

}  // namespace sins::sim::app
