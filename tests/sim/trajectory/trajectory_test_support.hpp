// Test-side utilities for the trajectory tests: scenario builders and independent reference
// formulas (geodesy with trigonometry, normal gravity with m derived from GM, finite differences).
// Nothing here reuses the library's internals.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "sins_sim/trajectory.hpp"

namespace sins::sim::test {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;
inline constexpr double kA = 6378137.0;
inline constexpr double kF = 1.0 / 298.257223563;
inline constexpr double kE2 = kF * (2.0 - kF);
inline constexpr double kU = 7.292115e-5;
inline constexpr double kGM = 3.986004418e14;

inline StartState start_state(double lat_deg, double lon_deg, double height_m, double heading_deg,
                              double speed_mps, double pitch_deg = 0.0, double roll_deg = 0.0) {
  StartState s;
  s.lat_deg = lat_deg;
  s.lon_deg = lon_deg;
  s.height_m = height_m;
  s.heading_deg = heading_deg;
  s.speed_mps = speed_mps;
  s.pitch_deg = pitch_deg;
  s.roll_deg = roll_deg;
  return s;
}

inline MotionSegment hold(double duration_s) {
  MotionSegment m;
  m.kind = MotionKind::hold;
  m.duration_s = duration_s;
  return m;
}
inline MotionSegment turn(double duration_s, double rate_dps) {
  MotionSegment m = hold(duration_s);
  m.kind = MotionKind::turn;
  m.rate_dps = rate_dps;
  return m;
}
inline MotionSegment climb(double duration_s, double rate_mps) {
  MotionSegment m = hold(duration_s);
  m.kind = MotionKind::climb;
  m.rate_mps = rate_mps;
  return m;
}
inline MotionSegment accelerate(double duration_s, double accel_mps2) {
  MotionSegment m = hold(duration_s);
  m.kind = MotionKind::accelerate;
  m.accel_mps2 = accel_mps2;
  return m;
}
inline MotionSegment coning(double duration_s, double half_angle_deg, double frequency_hz) {
  MotionSegment m = hold(duration_s);
  m.kind = MotionKind::coning;
  m.half_angle_deg = half_angle_deg;
  m.frequency_hz = frequency_hz;
  return m;
}
inline MotionSegment sculling(double duration_s, double angle_deg, double displacement_m,
                              double frequency_hz) {
  MotionSegment m = hold(duration_s);
  m.kind = MotionKind::sculling;
  m.angle_deg = angle_deg;
  m.displacement_m = displacement_m;
  m.frequency_hz = frequency_hz;
  return m;
}
inline MotionSegment wobble(double duration_s, double lateral_m, double vertical_m, double roll_deg,
                            double pitch_deg, double yaw_deg, double period_s) {
  MotionSegment m = hold(duration_s);
  m.kind = MotionKind::wobble;
  m.lateral_m = lateral_m;
  m.vertical_m = vertical_m;
  m.roll_deg = roll_deg;
  m.pitch_deg = pitch_deg;
  m.yaw_deg = yaw_deg;
  m.period_s = period_s;
  return m;
}

// One scenario per motion kind: 3 s of hold, 20 s of the kind, then hold to 26 s.
struct KindScenario {
  const char* name;
  StartState start;
  std::vector<MotionSegment> segments;
  double duration_s;
  double kind_start_s;
  double kind_duration_s;
};
inline std::vector<KindScenario> kind_scenarios() {
  const StartState s = start_state(45.0, 10.0, 3000.0, 30.0, 200.0, 2.0, 1.0);
  const StartState slow = start_state(45.0, 10.0, 3000.0, 30.0, 150.0);
  return {
      {"hold", s, {hold(3.0), hold(20.0)}, 26.0, 3.0, 20.0},
      {"turn", slow, {hold(3.0), turn(20.0, 6.0)}, 26.0, 3.0, 20.0},
      {"climb", s, {hold(3.0), climb(20.0, 15.0)}, 26.0, 3.0, 20.0},
      {"accelerate", s, {hold(3.0), accelerate(20.0, 3.0)}, 26.0, 3.0, 20.0},
      {"coning", s, {hold(3.0), coning(20.0, 2.0, 5.0)}, 26.0, 3.0, 20.0},
      {"sculling", s, {hold(3.0), sculling(20.0, 1.0, 0.05, 5.0)}, 26.0, 3.0, 20.0},
      {"wobble", s, {hold(3.0), wobble(20.0, 2.0, 1.0, 3.0, 2.0, 1.0, 4.0)}, 26.0, 3.0, 20.0},
  };
}

// Geodetic -> ECEF with trigonometry (the textbook formula).
inline Eigen::Vector3d ecef_from_geodetic(double lat_rad, double lon_rad, double h_m) {
  const double s = std::sin(lat_rad);
  const double n = kA / std::sqrt(1.0 - kE2 * s * s);
  return {(n + h_m) * std::cos(lat_rad) * std::cos(lon_rad),
          (n + h_m) * std::cos(lat_rad) * std::sin(lon_rad), (n * (1.0 - kE2) + h_m) * s};
}

// Unit up vector (ellipsoid normal) and the ENU -> ECEF matrix C_GE (columns East, North, Up).
inline Eigen::Matrix3d c_ge(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad);
  const double cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad);
  const double co = std::cos(lon_rad);
  Eigen::Matrix3d c;
  c.col(0) << -so, co, 0.0;
  c.col(1) << -sl * co, -sl * so, cl;
  c.col(2) << cl * co, cl * so, sl;
  return c;
}

// WGS-84 normal gravity (Somigliana with the second-order height series), m = u^2 a^2 b / GM
// derived here from GM rather than taken from the kernel.
inline double normal_gravity(double lat_rad, double h_m) {
  const double b = kA * (1.0 - kF);
  const double m = kU * kU * kA * kA * b / kGM;
  const double s2 = std::sin(lat_rad) * std::sin(lat_rad);
  const double g0 = 9.7803253359 * (1.0 + 0.00193185265241 * s2) / std::sqrt(1.0 - kE2 * s2);
  return g0 * (1.0 - 2.0 * h_m / kA * (1.0 + kF + m - 2.0 * kF * s2) + 3.0 * h_m * h_m / (kA * kA));
}

// ECEF velocity from a truth state.
inline Eigen::Vector3d v_ecef(const TruthState& s) {
  return c_ge(s.lat_rad, s.lon_rad) * s.v_enu_mps;
}

// Vector of the antisymmetric part of a matrix: vee((W - W^T)/2).
inline Eigen::Vector3d vee(const Eigen::Matrix3d& w) {
  return 0.5 * Eigen::Vector3d(w(2, 1) - w(1, 2), w(0, 2) - w(2, 0), w(1, 0) - w(0, 1));
}

// Five-point central first derivative of a sampled function, with its truncation estimated from
// the same stencil at twice the step: e(h) ~ |D(2h) - D(h)| / 15 (the error is O(h^4)).
// (Evaluated into the sample type: no expression template outlives its operands.)
template <class F>
auto five_point(const F& f, double t, double h) {
  using R = std::decay_t<decltype(f(t))>;
  const R a = f(t - 2.0 * h);
  const R b = f(t - h);
  const R c = f(t + h);
  const R d = f(t + 2.0 * h);
  const R r = (a - 8.0 * b + 8.0 * c - d) / (12.0 * h);
  return r;
}
template <class F>
auto five_point_second(const F& f, double t, double h) {
  using R = std::decay_t<decltype(f(t))>;
  const R a = f(t - 2.0 * h);
  const R b = f(t - h);
  const R m = f(t);
  const R c = f(t + h);
  const R d = f(t + 2.0 * h);
  const R r = (-a + 16.0 * b - 30.0 * m + 16.0 * c - d) / (12.0 * h * h);
  return r;
}

// Largest absolute component.
inline double max_abs(const Eigen::Vector3d& v) {
  return v.cwiseAbs().maxCoeff();
}

}  // namespace sins::sim::test
