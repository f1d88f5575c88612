// Scenario files: one TOML file describes a simulated run of `sins` -- the carrier's start and
// motion, the IMU's output and errors, and the navigator's configuration. docs/scenario-files.md
// lists every key with its unit, default and allowed values, and shows the error messages.
//
// Reading a file either yields a complete, checked Scenario or throws ScenarioError; a Scenario
// never carries a value that the file did not give or that is not the documented default.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sins_sim/types.hpp"

namespace sins::sim {

// Thrown for every problem with a scenario file. The message has the form
//   <file>:<line>:<column>: <key path>: <what was found and what is expected>
// e.g. "examples/sar.toml:14:1: motion[2].rate_dps: expected a number (deg/s), got a string".
// Key paths are dotted and index arrays from 0 (motion[2] is the third [[motion]] table). A file
// that cannot be read has no line: "<file>: cannot open ...".
class ScenarioError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

// What the IMU delivers per sample ([imu] output).
enum class ImuOutputKind {
  rates,       // "rates": samples of omega_IB^B and f^B at t_m
  increments,  // "increments": integrals over (t_{m-1}, t_m]
};

// The navigator's scalar types ([nav] preset): the kernel's PresetF32, PresetF64, PresetQ64.
enum class NavPreset { f32, f64, q64 };

// The body-motion scheme ([nav] scheme): the seed's trapezoid (rate samples only) or coning and
// sculling compensation (rate or increment samples).
enum class NavScheme { seed, compensated };

// The vertical channel ([nav] height): the kernel's sins::nav::VerticalMode.
enum class HeightMode { free, fixed, damped };

// The IMU's output and error figures ([imu]). Noise and spike figures are per sample at the
// scenario's rate_hz and stated in rate units for both outputs (an increment sample carries
// figure * tau, tau = 1 / rate_hz).
struct ImuSettings {
  ImuOutputKind output = ImuOutputKind::rates;
  Eigen::Vector3d gyro_bias_body_dph = Eigen::Vector3d::Zero();    // constant, body axes, deg/h
  Eigen::Vector3d accel_bias_body_mps2 = Eigen::Vector3d::Zero();  // constant, body axes, m/s^2
  double gyro_noise_dps = 0.0;    // white noise sigma per sample, deg/s
  double accel_noise_mps2 = 0.0;  // white noise sigma per sample, m/s^2
  double spikes_per_s = 0.0;      // Poisson rate of spikes, per axis of each triad, 1/s
  double spike_gyro_dps = 0.05;   // spike amplitude (sign random), deg/s
  double spike_accel_mps2 = 0.1;  // spike amplitude (sign random), m/s^2
  bool quantize = false;          // quantise the outputs to the LSBs below
  double gyro_lsb_dps = 1e-4;     // gyro LSB in rate units, deg/s (used when quantize)
  double accel_lsb_mps2 = 1e-4;   // accelerometer LSB in rate units, m/s^2 (used when quantize)
};

// The navigator ([nav]).
struct NavSettings {
  NavPreset preset = NavPreset::f64;
  NavScheme scheme = NavScheme::seed;
  HeightMode height = HeightMode::fixed;
  double output_hz = 100.0;       // navigation output rate; rate_hz is a whole multiple of it
  double damping_time_s = 100.0;  // height = "damped": time constant T of the vertical loop, s
};

// Where something was written in the file (1-based; 0 = unknown).
struct SourceLocation {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

struct Scenario {
  std::string name;              // `name`, or the file stem
  std::filesystem::path source;  // the file (or the source name given to parse_scenario)
  double duration_s = 0.0;       // length of the run, s
  double rate_hz = 1000.0;       // IMU sample rate, Hz
  std::uint64_t seed = 1;        // seed of the sensor model's random numbers
  StartState start;
  std::vector<MotionSegment> motions;  // flown in order; after the last one the carrier holds
  ImuSettings imu;
  NavSettings nav;
  // Where each [[motion]] table starts in the file, index for index with `motions`.
  std::vector<SourceLocation> motion_locations;
};

// Reads and checks a scenario file. Throws ScenarioError when the file cannot be read, is not
// valid TOML, or breaks a rule of docs/scenario-files.md.
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& file);

// Parses and checks scenario text; source_name stands for the file in messages, in
// Scenario::source and (its stem) as the default name.
[[nodiscard]] Scenario parse_scenario(std::string_view toml_text, const std::string& source_name);

// "<file>:<line>:<column>: motion[<index>] (<kind>)": the origin of one motion segment, to prefix
// messages about it found later (e.g. a trajectory's limits). Throws std::out_of_range when
// index >= scenario.motions.size().
[[nodiscard]] std::string motion_origin(const Scenario& scenario, std::size_t index);

// The names used in scenario files.
[[nodiscard]] std::string_view to_string(MotionKind kind);
[[nodiscard]] std::string_view to_string(ImuOutputKind output);
[[nodiscard]] std::string_view to_string(NavPreset preset);
[[nodiscard]] std::string_view to_string(NavScheme scheme);
[[nodiscard]] std::string_view to_string(HeightMode height);

// The inverse of to_string (exact, case-sensitive match), e.g. for command-line overrides;
// std::nullopt for any other text.
[[nodiscard]] std::optional<MotionKind> motion_kind_from_string(std::string_view text);
[[nodiscard]] std::optional<ImuOutputKind> imu_output_from_string(std::string_view text);
[[nodiscard]] std::optional<NavPreset> nav_preset_from_string(std::string_view text);
[[nodiscard]] std::optional<NavScheme> nav_scheme_from_string(std::string_view text);
[[nodiscard]] std::optional<HeightMode> height_mode_from_string(std::string_view text);

}  // namespace sins::sim
