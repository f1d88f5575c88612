#include "sins_sim/app/plots.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sins::sim::app {

namespace {

// gnuplot's single-quoted string: a quote is doubled.
std::string quoted(const std::filesystem::path& p) {
  std::string out = "'";
  for (const char c : p.string()) {
    out += c;
    if (c == '\'') {
      out += '\'';
    }
  }
  return out + "'";
}

std::string shell_quoted(const std::filesystem::path& p) {
  std::string out = "'";
  for (const char c : p.string()) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

std::vector<std::filesystem::path> plot_errors(const std::filesystem::path& errors_csv,
                                               const std::filesystem::path& dir,
                                               const RunReport& report) {
  const std::filesystem::path position = dir / "position_errors.png";
  const std::filesystem::path velocity = dir / "velocity_errors.png";
  const std::filesystem::path attitude = dir / "attitude_errors.png";
  const std::filesystem::path script = dir / "plots.gp";
  const std::string title = fmt::format("{}: {} {}, IMU {}", report.scenario, report.preset,
                                        report.scheme, report.imu_output);
  {
    std::ofstream gp(script, std::ios::out | std::ios::trunc);
    if (!gp) {
      throw std::runtime_error(
          fmt::format("{}: cannot write the gnuplot script; check --plots", script.string()));
    }
    // Columns of the error CSV: 1 t_s, 2-4 north/east/up (m), 5-7 vn/ve/vu (m/s),
    // 8-10 heading/pitch/roll (rad).
    gp << "set datafile separator ','\n"
       << "set terminal pngcairo size 1000,600 noenhanced\n"
       << "set grid\n"
       << "set key outside right top\n"
       << "set xlabel 'time (s)'\n"
       << "set format y '%.2e'\n"
       << "data = " << quoted(errors_csv) << "\n"
       << "set output " << quoted(position) << "\n"
       << "set title " << quoted(title + ": position error") << "\n"
       << "set ylabel 'error (m)'\n"
       << "plot data using 1:2 skip 1 with lines title 'north', "
          "data using 1:3 skip 1 with lines title 'east', "
          "data using 1:4 skip 1 with lines title 'up'\n"
       << "set output " << quoted(velocity) << "\n"
       << "set title " << quoted(title + ": velocity error") << "\n"
       << "set ylabel 'error (m/s)'\n"
       << "plot data using 1:5 skip 1 with lines title 'north', "
          "data using 1:6 skip 1 with lines title 'east', "
          "data using 1:7 skip 1 with lines title 'up'\n"
       << "set output " << quoted(attitude) << "\n"
       << "set title " << quoted(title + ": attitude error") << "\n"
       << "set ylabel 'error (rad)'\n"
       << "plot data using 1:8 skip 1 with lines title 'heading', "
          "data using 1:9 skip 1 with lines title 'pitch', "
          "data using 1:10 skip 1 with lines title 'roll'\n"
       << "unset output\n";
    if (!gp) {
      throw std::runtime_error(
          fmt::format("{}: writing the gnuplot script failed", script.string()));
    }
  }
  const std::string command = "gnuplot " + shell_quoted(script);
  const int rc = std::system(command.c_str());
  if (rc != 0) {
    throw std::runtime_error(
        fmt::format("gnuplot failed (exit status {}) on {}; install it with `sudo apt-get install "
                    "gnuplot-nox`, or run without --plots",
                    rc, script.string()));
  }
  return {position, velocity, attitude};
}

}  // namespace sins::sim::app
