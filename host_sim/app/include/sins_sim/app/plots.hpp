// PNG plots of a run's errors against time, drawn by gnuplot (Debian gnuplot-nox), in the manner
// of the seed's figures 7-9: position errors (north, east, up), velocity errors and attitude
// errors (heading, pitch, roll).
#pragma once

#include <filesystem>
#include <vector>

#include "sins_sim/app/errors.hpp"

namespace sins::sim::app {

// Writes DIR/plots.gp and runs gnuplot on it over the error series `errors_csv` (the CSV of
// error_csv_header()); returns the PNG files written. Throws std::runtime_error when gnuplot
// cannot be run or fails, saying how to install it.
std::vector<std::filesystem::path> plot_errors(const std::filesystem::path& errors_csv,
                                               const std::filesystem::path& dir,
                                               const RunReport& report);

}  // namespace sins::sim::app
