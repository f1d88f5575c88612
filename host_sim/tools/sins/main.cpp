// `sins`: the host-side tool. Simulates a scenario (the inverse problem and the sensor model),
// navigates a frame stream with the kernel, or does both and reports the errors against truth.
// See host_sim/app/include/sins_sim/app/commands.hpp and docs/scenario-files.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "sins_sim/app/commands.hpp"
#include "sins_sim/app/realtime.hpp"

namespace {

void add_nav_overrides(CLI::App& cmd, sins::sim::app::NavOverrides& o) {
  cmd.add_option_function<std::string>(
         "--preset", [&o](const std::string& v) { o.preset = v; },
         "scalar preset: f32, f64 or q64 (overrides [nav] preset)")
      ->type_name("P");
  cmd.add_option_function<std::string>(
         "--scheme", [&o](const std::string& v) { o.scheme = v; },
         "body-motion scheme: seed or compensated (overrides [nav] scheme)")
      ->type_name("S");
  cmd.add_option_function<std::string>(
         "--height", [&o](const std::string& v) { o.height = v; },
         "vertical channel: free, fixed or damped (overrides [nav] height)")
      ->type_name("MODE");
  cmd.add_option_function<double>(
         "--output-hz", [&o](double v) { o.output_hz = v; },
         "navigation output rate in Hz (overrides [nav] output_hz, default 100)")
      ->type_name("HZ");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sins: strapdown inertial navigation -- simulate, navigate, compare with truth"};
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");

  sins::sim::app::SimulateOptions simulate;
  CLI::App* sim = app.add_subcommand(
      "simulate",
      "write the IMU frame stream DIR/imu.bin, the truth DIR/truth.csv and the start state "
      "DIR/initial.txt");
  sim->add_option("scenario", simulate.scenario, "scenario file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  sim->add_option("-o,--output", simulate.output_dir, "output directory")->required();
  sim->add_option_function<std::string>(
         "--imu-output", [&simulate](const std::string& v) { simulate.imu_output = v; },
         "override [imu] output: rates or increments")
      ->type_name("KIND");

  sins::sim::app::NavigateOptions navigate;
  CLI::App* nav =
      app.add_subcommand("navigate", "navigate a frame stream with the kernel; writes DIR/nav.csv");
  nav->add_option("frames", navigate.frames, "IMU frame v1 stream (imu.bin)")
      ->required()
      ->check(CLI::ExistingFile);
  nav->add_option("--scenario", navigate.scenario,
                  "scenario file: the initial state and the [nav] settings")
      ->required()
      ->check(CLI::ExistingFile);
  nav->add_option("-o,--output", navigate.output_dir, "output directory")->required();
  add_nav_overrides(*nav, navigate.overrides);
  nav->add_flag("--nav-frames", navigate.nav_frames,
                "run the on-board cycle on the byte stream (faults allowed) and write "
                "DIR/nav-frames.bin, one navigation output frame per step, and "
                "DIR/cycle-counts.json");

  sins::sim::app::RunOptions run;
  CLI::App* runc = app.add_subcommand(
      "run", "simulate and navigate a scenario, and report the errors against truth");
  runc->add_option("scenario", run.scenario, "scenario file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  add_nav_overrides(*runc, run.overrides);
  runc->add_option_function<std::string>(
          "--report", [&run](const std::string& v) { run.report_json = v; },
          "write the error report as JSON to FILE")
      ->type_name("FILE.json");
  runc->add_option_function<std::string>(
          "--errors", [&run](const std::string& v) { run.errors_csv = v; },
          "write the error series as CSV to FILE (default DIR/errors.csv with --plots)")
      ->type_name("FILE.csv");
  runc->add_option_function<std::string>(
          "--plots", [&run](const std::string& v) { run.plots_dir = v; },
          "write PNG plots of the errors against time to DIR (gnuplot)")
      ->type_name("DIR");

  sins::sim::app::TableOptions table;
  CLI::App* tab = app.add_subcommand(
      "table", "run every scenario with every preset and scheme; write a Markdown table");
  tab->add_option("scenarios", table.scenarios, "scenario files (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  tab->add_option("--markdown", table.markdown, "the Markdown file to write")->required();

  sins::sim::app::RtOptions rt;
  CLI::App* rtc = app.add_subcommand(
      "rt",
      "run the on-board cycle every 1 ms on a serial port: IMU frames in, navigation frames out");
  rtc->add_option("--tty", rt.tty, "serial device or pty (e.g. /dev/ttyUSB0, /dev/pts/3)")
      ->required();
  rtc->add_option("--baud", rt.baud, "line rate in baud (default 921600)");
  rtc->add_option("--scenario", rt.scenario, "scenario file: the initial state and [nav]")
      ->required()
      ->check(CLI::ExistingFile);
  add_nav_overrides(*rtc, rt.overrides);
  rtc->add_option_function<std::string>(
         "--output", [&rt](const std::string& v) { rt.output = v; },
         "also write every cycle's navigation frame to FILE")
      ->type_name("FILE");
  rtc->add_option_function<std::string>(
         "--stats", [&rt](const std::string& v) { rt.stats = v; },
         "write the counters and cycle times as JSON to FILE at the end")
      ->type_name("FILE.json");
  rtc->add_option("--duration", rt.duration_s, "stop after this many seconds (default: never)")
      ->check(CLI::NonNegativeNumber);
  rtc->add_option("--idle-exit", rt.idle_exit_s,
                  "stop once no byte arrived for this many seconds after the first")
      ->check(CLI::NonNegativeNumber);

  sins::sim::app::EmulatorOptions emu;
  CLI::App* emc = app.add_subcommand(
      "imu-emulator", "stream a scenario's IMU frames at 1 kHz in real time, with faults");
  emc->add_option_function<std::string>(
         "--tty", [&emu](const std::string& v) { emu.tty = v; }, "serial device to write to")
      ->type_name("DEV");
  emc->add_option_function<std::string>(
         "--pty", [&emu](const std::string& v) { emu.pty_link = v; },
         "make a pty pair, write the path of its far end to FILE, and stream once a receiver "
         "opened it")
      ->type_name("FILE");
  emc->add_option("--baud", emu.baud, "line rate in baud (default 921600)");
  emc->add_option("--scenario", emu.scenario, "scenario file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  emc->add_option("--faults", emu.faults,
                  "faults per second, e.g. corrupt=5,drop=5,garbage=2[,garbage-bytes=64][,seed=1]");
  emc->add_option("--duration", emu.duration_s, "stream only the first SECONDS of the scenario")
      ->check(CLI::NonNegativeNumber);
  emc->add_option_function<std::string>(
         "--record", [&emu](const std::string& v) { emu.record = v; },
         "write the exact bytes sent to FILE")
      ->type_name("FILE");
  emc->add_option_function<std::string>(
         "--fault-log", [&emu](const std::string& v) { emu.fault_log = v; },
         "write the faults injected, and the counts a receiver must see, as JSON to FILE")
      ->type_name("FILE.json");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*sim) {
      simulate.progress = !quiet;
      sins::sim::app::simulate_command(simulate);
    } else if (*nav) {
      navigate.progress = !quiet;
      sins::sim::app::navigate_command(navigate);
    } else if (*runc) {
      run.progress = !quiet;
      sins::sim::app::run_command(run);
    } else if (*rtc) {
      rt.status = !quiet;
      sins::sim::app::rt_command(rt);
    } else if (*emc) {
      emu.status = !quiet;
      sins::sim::app::imu_emulator_command(emu);
    } else if (*tab) {
      table.progress = !quiet;
      sins::sim::app::table_command(table);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sins: %s\n", e.what());
    return 1;
  }
  return 0;
}
