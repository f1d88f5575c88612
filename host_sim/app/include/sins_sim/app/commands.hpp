// The subcommands of the `sins` tool (host_sim/tools/sins/main.cpp parses the command line).
//
//   sins simulate SCENARIO -o DIR                the IMU frame stream DIR/imu.bin, the truth
//                                                DIR/truth.csv and the start state
//                                                DIR/initial.txt
//   sins navigate FRAMES --scenario S -o DIR     the kernel's solution DIR/nav.csv
//   sins run SCENARIO                            both, compared with truth: a report, error
//                                                series, plots
//   sins table SCENARIO... --markdown F          the largest errors per scenario, preset and
//                                                scheme
//   sins navigate FRAMES --nav-frames ...        the on-board cycle offline: DIR/nav-frames.bin
//   sins rt --tty DEV --scenario S               the on-board cycle in real time on a serial port
//   sins imu-emulator --tty DEV --scenario S     a scenario's IMU frames in real time, with faults
//                                                (sins_sim/app/realtime.hpp)
//
// Each returns normally or throws std::exception with a message that names the input at fault
// and what to do; main() prints it and exits with status 1.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sins_sim/scenario.hpp"

namespace sins::sim::app {

// Command-line overrides of the scenario's [nav] table.
struct NavOverrides {
  std::optional<std::string> preset;
  std::optional<std::string> scheme;
  std::optional<std::string> height;
  std::optional<double> output_hz;
};

// The scenario's [nav] settings with the overrides applied; an unknown value names the flag and
// lists the valid ones.
[[nodiscard]] NavSettings apply_overrides(const Scenario& scenario, const NavOverrides& overrides);

struct SimulateOptions {
  std::filesystem::path scenario;
  std::filesystem::path output_dir;
  std::optional<std::string> imu_output;  // overrides [imu] output: "rates" or "increments"
  bool progress = true;
};

struct NavigateOptions {
  std::filesystem::path frames;
  std::filesystem::path scenario;
  std::filesystem::path output_dir;
  NavOverrides overrides;
  // Run the on-board cycle instead (sins/cycle/onboard.hpp) on any byte stream, faults included:
  // writes DIR/nav-frames.bin, one navigation output frame per navigation step, and
  // DIR/cycle-counts.json.
  bool nav_frames = false;
  bool progress = true;
};

struct RunOptions {
  std::filesystem::path scenario;
  NavOverrides overrides;
  std::optional<std::filesystem::path> report_json;
  std::optional<std::filesystem::path> errors_csv;
  std::optional<std::filesystem::path> plots_dir;
  bool progress = true;
};

// `sins table`: every scenario x preset x scheme, as the Markdown of docs/accuracy.md.
struct TableOptions {
  std::vector<std::filesystem::path> scenarios;
  std::filesystem::path markdown;
  bool progress = true;
};

// The scenario's whole IMU frame stream, encoded (IMU frame v1).
[[nodiscard]] std::vector<std::uint8_t> scenario_frame_bytes(const Scenario& s, bool progress);

void simulate_command(const SimulateOptions& options);
void navigate_command(const NavigateOptions& options);
// Prints the report table on stdout.
void run_command(const RunOptions& options);
void table_command(const TableOptions& options);

}  // namespace sins::sim::app
