// Navigation errors against truth, and their summary (the report of `sins run`).
//
// Every error is navigation minus truth. Position and velocity errors are ECEF differences
// resolved in the true local East-North-Up axes, so they stay finite at the poles; attitude_rad is
// the angle of the rotation C_BE,nav C_BE,true^T between the navigated and true body attitudes
// (also pole-safe). Heading, pitch and roll errors are the differences of the Euler angles,
// heading and roll wrapped to (-pi, pi]; within a few position errors of a pole, where heading is
// undefined, only attitude_rad is meaningful.
#pragma once

#include <string>
#include <vector>

#include "sins_sim/app/nav_driver.hpp"
#include "sins_sim/types.hpp"

namespace sins::sim::app {

struct ErrorSample {
  double t_s = 0.0;
  double err_north_m = 0.0;
  double err_east_m = 0.0;
  double err_up_m = 0.0;
  double err_vn_mps = 0.0;
  double err_ve_mps = 0.0;
  double err_vu_mps = 0.0;
  double err_heading_rad = 0.0;
  double err_pitch_rad = 0.0;
  double err_roll_rad = 0.0;
  double attitude_rad = 0.0;
};

// C_GE at (lat, lon): its columns are East, North and Up in ECEF.
[[nodiscard]] Eigen::Matrix3d enu_axes(double lat_rad, double lon_rad);

// ECEF position of a geodetic point on WGS-84 (m).
[[nodiscard]] Eigen::Vector3d geodetic_to_ecef(double lat_rad, double lon_rad, double height_m);

[[nodiscard]] ErrorSample compare(const NavRecord& nav, const TruthState& truth);

// The magnitudes the report summarises, of one sample or the largest over a run.
struct ErrorFigures {
  double horizontal_m = 0.0;
  double height_m = 0.0;
  double velocity_mps = 0.0;
  double attitude_rad = 0.0;
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
};

[[nodiscard]] ErrorFigures figures(const ErrorSample& e);

struct RunReport {
  std::string scenario;
  std::string preset;
  std::string scheme;
  std::string imu_output;
  std::string height;
  std::uint64_t steps = 0;
  double duration_s = 0.0;
  std::uint32_t status = 0;  // sins::FixedStatus bits of the last record
  ErrorFigures max;
  ErrorFigures final;
};

// Folds one sample into the report's max and final figures.
void accumulate(RunReport& report, const ErrorSample& e);

// The report as JSON text (keys: scenario, preset, scheme, imu_output, height, steps, duration_s,
// status, max and final objects with horizontal_m, height_m, velocity_mps, attitude_rad,
// heading_rad, pitch_rad, roll_rad).
[[nodiscard]] std::string report_json(const RunReport& report);

// The same numbers as a readable table.
[[nodiscard]] std::string report_table(const RunReport& report);

// The header and one row of the error-series CSV.
[[nodiscard]] std::string error_csv_header();
[[nodiscard]] std::string error_csv_row(const ErrorSample& e);

}  // namespace sins::sim::app
