// Value types shared by the host simulator: the scenario's start and motion segments, the truth at
// one instant, and the exact IMU signals in body axes. Double precision throughout.
//
// Frames and conventions are those of docs/seed-algorithm.md: E is ECEF (WGS-84), G the local
// geographic frame (East, North, Up), B the carrier body (x forward, y up, z right). C_XY maps
// vectors given in X into Y (v_Y = C_XY v_X).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sins::sim {

// Where the carrier starts: geodetic position, attitude and level speed along the heading.
struct StartState {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height_m = 0.0;
  double heading_deg = 0.0;  // true, clockwise from north
  double pitch_deg = 0.0;    // nose up
  double roll_deg = 0.0;     // right wing down
  double speed_mps = 0.0;    // along the heading, level
};

enum class MotionKind { hold, turn, climb, accelerate, coning, sculling, wobble };

// One segment of carrier motion. Only the parameters of its kind are used.
struct MotionSegment {
  MotionKind kind = MotionKind::hold;
  double duration_s = 0.0;
  double rate_dps = 0.0;        // turn: turn rate, positive turns right
  double rate_mps = 0.0;        // climb: vertical rate
  double accel_mps2 = 0.0;      // accelerate: along-track acceleration
  double half_angle_deg = 0.0;  // coning: half-cone angle
  double frequency_hz = 0.0;    // coning, sculling
  double angle_deg = 0.0;       // sculling: angular amplitude
  double displacement_m = 0.0;  // sculling: linear amplitude
  double lateral_m = 0.0;       // wobble: amplitudes and period
  double vertical_m = 0.0;
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
  double period_s = 0.0;
};

// The truth at one instant.
struct TruthState {
  double t_s = 0.0;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double height_m = 0.0;
  Eigen::Vector3d v_enu_mps = Eigen::Vector3d::Zero();  // velocity relative to the Earth, in G
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  Eigen::Matrix3d c_be = Eigen::Matrix3d::Identity();  // body to ECEF: pole-safe attitude
  Eigen::Vector3d p_e_m = Eigen::Vector3d::Zero();     // ECEF position
};

// The exact inertial signals at one instant, in body axes: omega_IB^B and the specific force f^B.
struct BodySignals {
  Eigen::Vector3d omega_ib_b_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_b_mps2 = Eigen::Vector3d::Zero();
};

// The integrals of omega_IB^B and f^B over one sample interval, in body axes (what a FOG and an
// accelerometer counter deliver).
struct BodyIncrements {
  Eigen::Vector3d dtheta_b_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_b_mps = Eigen::Vector3d::Zero();
};

}  // namespace sins::sim
