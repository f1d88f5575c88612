// The sensor's axes and accelerometer positions, and the exact (error-free) sensor readings of a
// body motion: the body-to-sensor axes mapping and the accelerometer size effect.
//
// Axes (docs/seed-algorithm.md, "Frames"; docs/imu-frame.md): the case axes X, Y, Z (S) are body
// -y, -z, +x. The gyros FOG_X/Y/Z measure rotation about +X, +Y, +Z; the accelerometers ACC_X/Y/Z
// measure specific force along -X, -Y, -Z. The kernel's sensor-to-body matrices
// (sins::imu::seed_gyro_to_body, seed_accel_to_body) are
//   a_x = -ACC_Z, a_y = ACC_X, a_z = ACC_Y;   omega_x = FOG_Z, omega_y = -FOG_X, omega_z = -FOG_Y,
// and the matrices here are their inverses (= transposes: signed permutations).
#pragma once

#include <Eigen/Core>

#include "sins_sim/types.hpp"

namespace sins::sim {

// C_BS for the gyros: (FOG_X, FOG_Y, FOG_Z) = C_BS omega^B, i.e.
//   FOG_X = -omega_y, FOG_Y = -omega_z, FOG_Z = omega_x.
[[nodiscard]] Eigen::Matrix3d gyro_body_to_sensor();

// C_BS for the accelerometers: (ACC_X, ACC_Y, ACC_Z) = C_BS f^B, i.e.
//   ACC_X = f_y, ACC_Y = f_z, ACC_Z = -f_x.
// Row i is the sensitive axis e_i of accelerometer i in body axes.
[[nodiscard]] Eigen::Matrix3d accel_body_to_sensor();

// Position of each accelerometer in body axes (m), relative to the body origin (the reference
// point of the navigation solution), indexed by the sensor axis it measures.
struct AccelerometerPositions {
  Eigen::Vector3d acc_x_b_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_y_b_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_z_b_m = Eigen::Vector3d::Zero();
};

// The seed's positions, taken from the kernel (sins::imu::SeedAccelerometerPositions):
// ACC_X (-27.97, -5.55, 29.75) mm, ACC_Y (6.03, 0, 21.58) mm, ACC_Z (-19.63, 0, -4.31) mm.
[[nodiscard]] AccelerometerPositions seed_accelerometer_positions();

// Exact body quantities of rate sample m: the signals at t_m and the body angular acceleration
// omega_dot_IB^B at t_m (rad/s^2), which the size effect needs.
struct BodyKinematics {
  BodySignals at_t;
  Eigen::Vector3d omega_dot_b_radps2 = Eigen::Vector3d::Zero();
};

// Exact body quantities of increment sample m: the increments over (t_{m-1}, t_m] and
// omega_IB^B at both ends of the interval (rad/s), which the size effect needs.
struct BodyIncrementKinematics {
  BodyIncrements over_interval;
  Eigen::Vector3d omega_begin_b_radps = Eigen::Vector3d::Zero();  // at t_{m-1}
  Eigen::Vector3d omega_end_b_radps = Eigen::Vector3d::Zero();    // at t_m
};

// Error-free readings in sensor axes: FOG_X/Y/Z and ACC_X/Y/Z, in rad/s and m/s^2 for a rate
// sample, rad and m/s for an increment sample.
struct SensorTriads {
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
};

// Specific force sensed at position r_b_m (body axes) of a rigid body whose reference point has
// specific force f0_b_mps2:
//   f(r) = f0 + omega_dot x r + omega x (omega x r)
// (acceleration of a point fixed in a rotating body; gravitation is taken as uniform over r).
[[nodiscard]] Eigen::Vector3d specific_force_at(const Eigen::Vector3d& f0_b_mps2,
                                                const Eigen::Vector3d& omega_b_radps,
                                                const Eigen::Vector3d& omega_dot_b_radps2,
                                                const Eigen::Vector3d& r_b_m);

// Exact rate readings: gyro = C_BS_gyro omega^B; accelerometer i reads e_i . f(r_i) (size effect)
// or e_i . f0 when with_size_effect is false.
[[nodiscard]] SensorTriads exact_sensor_rates(const BodyKinematics& body,
                                              const AccelerometerPositions& positions,
                                              bool with_size_effect);

// Exact increment readings over an interval of tau_s seconds: gyro = C_BS_gyro dtheta^B, and
// accelerometer i reads the integral of e_i . f(r_i) over the interval,
//   e_i . (dv0 + (omega_end - omega_begin) x r_i + int omega x (omega x r_i) dt).
// The tangential term is exact (the integral of omega_dot). The centripetal integral is taken by
// Simpson's rule, tau/6 (g(omega_begin) + 4 g(omega_mid) + g(omega_end)), g(w) = w x (w x r),
// with the mid-interval rate from the three known quantities,
//   omega_mid = (3/2) dtheta/tau - (omega_begin + omega_end)/4,
// which is the true mid-interval rate when omega is at most cubic in t (dtheta must be the integral
// of omega, as BodyIncrements defines it). The error per sample is O(tau^5): Simpson's remainder
// tau^5 |omega_ddot|^2 |r| / 480 for omega quadratic in t, and about
// tau^5 |omega| |omega^(4)| |r| / 1440 from a quartic term. Measured at 1 kHz with the seed's
// positions and a 10 Hz oscillation of 0.1 rad/s amplitude: 9e-15 m/s per sample.
[[nodiscard]] SensorTriads exact_sensor_increments(const BodyIncrementKinematics& body,
                                                   double tau_s,
                                                   const AccelerometerPositions& positions,
                                                   bool with_size_effect);

}  // namespace sins::sim
