// `sins`: the host-side tool. Simulates a scenario (the inverse problem and the sensor model),
// navigates a frame stream with the kernel, or does both and reports the errors against truth.
// See host_sim/app/include/sins_sim/app/commands.hpp and docs/scenario-files.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "sins_sim/app/commands.hpp"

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
