// The on-board cycle on the host, offline and in real time (docs/realtime.md):
//
//   sins navigate FRAMES --scenario S -o DIR --nav-frames
//       the cycle on a recorded byte stream, faults and all: DIR/nav-frames.bin holds one
//       navigation output frame per navigation step, DIR/cycle-counts.json the link and cycle
//       counters
//   sins rt --tty DEV --scenario S [--baud B] [--output F] [--stats F]
//       the cycle every 1 ms on a serial port (or a pty): IMU frames in, navigation frames out on
//       the same port (and to F), a status line each second, a summary with the cycle times
//   sins imu-emulator --tty DEV | --pty --scenario S [--faults SPEC]
//       the scenario's IMU frames at 1 kHz in real time, with the faults of SPEC injected
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sins_sim/app/commands.hpp"
#include "sins_sim/app/onboard.hpp"
#include "sins_sim/scenario.hpp"

namespace sins::sim::app {

// The scenario's on-board setup with the [nav] overrides applied.
[[nodiscard]] OnboardSetup onboard_setup(const Scenario& s, const NavSettings& nav);

// `sins navigate --nav-frames`.
void navigate_cycle(const NavigateOptions& options, OnboardSetup setup);

struct RtOptions {
  std::string tty;
  std::uint32_t baud = 921600;
  std::filesystem::path scenario;
  NavOverrides overrides;
  std::optional<std::filesystem::path> output;  // every cycle's navigation frame
  std::optional<std::filesystem::path> stats;   // JSON summary: counters and cycle times
  double duration_s = 0.0;                      // 0: until interrupted (or idle, below)
  double idle_exit_s = 0.0;  // > 0: stop once no byte arrived for this long after the first
  bool status = true;        // the live status line on stderr
};

struct EmulatorOptions {
  std::optional<std::string> tty;                 // a serial device, or:
  std::optional<std::filesystem::path> pty_link;  // --pty: make a pty pair, write its path here
  std::uint32_t baud = 921600;
  std::filesystem::path scenario;
  std::string faults;       // "corrupt=R,drop=R,garbage=R,garbage-bytes=N,seed=S" (R per second)
  double duration_s = 0.0;  // 0: the whole scenario
  std::optional<std::filesystem::path> record;     // the exact bytes sent
  std::optional<std::filesystem::path> fault_log;  // JSON: the faults injected
  bool status = true;
};

void rt_command(const RtOptions& options);
void imu_emulator_command(const EmulatorOptions& options);

}  // namespace sins::sim::app
