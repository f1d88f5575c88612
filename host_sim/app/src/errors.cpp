#include "sins_sim/app/errors.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

namespace sins::sim::app {

namespace {

constexpr double kSemiMajorAxisM = 6378137.0;
constexpr double kFlattening = 1.0 / 298.257223563;
constexpr double kE2 = kFlattening * (2.0 - kFlattening);

double wrap_pi(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * std::numbers::pi);
}

}  // namespace

Eigen::Matrix3d enu_axes(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad);
  const double cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad);
  const double co = std::cos(lon_rad);
  Eigen::Matrix3d c_ge;
  c_ge << -so, -sl * co, cl * co, co, -sl * so, cl * so, 0.0, cl, sl;
  return c_ge;
}

Eigen::Vector3d geodetic_to_ecef(double lat_rad, double lon_rad, double height_m) {
  const double sl = std::sin(lat_rad);
  const double cl = std::cos(lat_rad);
  const double n = kSemiMajorAxisM / std::sqrt(1.0 - kE2 * sl * sl);
  return {(n + height_m) * cl * std::cos(lon_rad), (n + height_m) * cl * std::sin(lon_rad),
          (n * (1.0 - kE2) + height_m) * sl};
}

ErrorSample compare(const NavRecord& nav, const TruthState& truth) {
  ErrorSample e;
  e.t_s = nav.t_s;
  const Eigen::Matrix3d c_ge = enu_axes(truth.lat_rad, truth.lon_rad);
  const Eigen::Vector3d dp_e = geodetic_to_ecef(nav.lat_rad, nav.lon_rad, nav.height_m) -
                               geodetic_to_ecef(truth.lat_rad, truth.lon_rad, truth.height_m);
  const Eigen::Vector3d dp_g = c_ge.transpose() * dp_e;
  e.err_east_m = dp_g.x();
  e.err_north_m = dp_g.y();
  e.err_up_m = nav.height_m - truth.height_m;
  // Velocities in ECEF (the navigated C_NE V^N against the true C_GE V^G), resolved in the true
  // ENU axes: finite at the poles, where the navigated ENU velocity depends on an undefined
  // wander angle.
  const Eigen::Vector3d dv_g = c_ge.transpose() * (nav.v_e_mps - c_ge * truth.v_enu_mps);
  e.err_ve_mps = dv_g.x();
  e.err_vn_mps = dv_g.y();
  e.err_vu_mps = dv_g.z();
  e.err_heading_rad = wrap_pi(nav.heading_rad - truth.heading_rad);
  e.err_pitch_rad = nav.pitch_rad - truth.pitch_rad;
  e.err_roll_rad = wrap_pi(nav.roll_rad - truth.roll_rad);
  // The rotation angle of C_nav C_true^T, from its quaternion (accurate for small angles).
  const Eigen::Matrix3d delta = nav.c_be * truth.c_be.transpose();
  const Eigen::Quaterniond q(delta);
  e.attitude_rad = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
  return e;
}

ErrorFigures figures(const ErrorSample& e) {
  ErrorFigures f;
  f.horizontal_m = std::hypot(e.err_north_m, e.err_east_m);
  f.height_m = std::abs(e.err_up_m);
  f.velocity_mps = std::sqrt(e.err_vn_mps * e.err_vn_mps + e.err_ve_mps * e.err_ve_mps +
                             e.err_vu_mps * e.err_vu_mps);
  f.attitude_rad = e.attitude_rad;
  f.heading_rad = std::abs(e.err_heading_rad);
  f.pitch_rad = std::abs(e.err_pitch_rad);
  f.roll_rad = std::abs(e.err_roll_rad);
  return f;
}

void accumulate(RunReport& report, const ErrorSample& e) {
  const ErrorFigures f = figures(e);
  ErrorFigures& m = report.max;
  m.horizontal_m = std::max(m.horizontal_m, f.horizontal_m);
  m.height_m = std::max(m.height_m, f.height_m);
  m.velocity_mps = std::max(m.velocity_mps, f.velocity_mps);
  m.attitude_rad = std::max(m.attitude_rad, f.attitude_rad);
  m.heading_rad = std::max(m.heading_rad, f.heading_rad);
  m.pitch_rad = std::max(m.pitch_rad, f.pitch_rad);
  m.roll_rad = std::max(m.roll_rad, f.roll_rad);
  report.final = f;
}

namespace {

nlohmann::ordered_json figures_json(const ErrorFigures& f) {
  nlohmann::ordered_json j;
  j["horizontal_m"] = f.horizontal_m;
  j["height_m"] = f.height_m;
  j["velocity_mps"] = f.velocity_mps;
  j["attitude_rad"] = f.attitude_rad;
  j["heading_rad"] = f.heading_rad;
  j["pitch_rad"] = f.pitch_rad;
  j["roll_rad"] = f.roll_rad;
  return j;
}

}  // namespace

std::string report_json(const RunReport& report) {
  nlohmann::ordered_json j;
  j["scenario"] = report.scenario;
  j["preset"] = report.preset;
  j["scheme"] = report.scheme;
  j["imu_output"] = report.imu_output;
  j["height"] = report.height;
  j["steps"] = report.steps;
  j["duration_s"] = report.duration_s;
  j["status"] = report.status;
  j["max"] = figures_json(report.max);
  j["final"] = figures_json(report.final);
  return j.dump(2) + "\n";
}

std::string report_table(const RunReport& r) {
  std::string out = fmt::format(
      "scenario {}: preset {}, scheme {}, IMU {}, height {}, {} steps ({:.1f} s){}\n", r.scenario,
      r.preset, r.scheme, r.imu_output, r.height, r.steps, r.duration_s,
      r.status != 0U ? fmt::format(", fixed-point status 0x{:x} (saturated)", r.status) : "");
  out += fmt::format("  {:<16}{:>14}{:>14}\n", "error", "max", "final");
  const auto row = [&](const char* name, double max, double fin) {
    out += fmt::format("  {:<16}{:>14.4e}{:>14.4e}\n", name, max, fin);
  };
  row("horizontal (m)", r.max.horizontal_m, r.final.horizontal_m);
  row("height (m)", r.max.height_m, r.final.height_m);
  row("velocity (m/s)", r.max.velocity_mps, r.final.velocity_mps);
  row("attitude (rad)", r.max.attitude_rad, r.final.attitude_rad);
  row("heading (rad)", r.max.heading_rad, r.final.heading_rad);
  row("pitch (rad)", r.max.pitch_rad, r.final.pitch_rad);
  row("roll (rad)", r.max.roll_rad, r.final.roll_rad);
  return out;
}

std::string error_csv_header() {
  return "t_s,err_north_m,err_east_m,err_up_m,err_vn_mps,err_ve_mps,err_vu_mps,err_heading_rad,"
         "err_pitch_rad,err_roll_rad\n";
}

std::string error_csv_row(const ErrorSample& e) {
  return fmt::format("{:.6f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n",
                     e.t_s, e.err_north_m, e.err_east_m, e.err_up_m, e.err_vn_mps, e.err_ve_mps,
                     e.err_vu_mps, e.err_heading_rad, e.err_pitch_rad, e.err_roll_rad);
}

}  // namespace sins::sim::app
