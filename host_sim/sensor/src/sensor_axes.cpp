#include "sins_sim/sensor_axes.hpp"

#include <Eigen/Geometry>

#include "sins/imu/compensation.hpp"

namespace sins::sim {

namespace {

Eigen::Vector3d to_eigen(const sins::math::Vec3<double>& v) {
  return {v.v[0], v.v[1], v.v[2]};
}

// Row i of C_BS (the sensitive axis of accelerometer i) dotted with f at position i.
Eigen::Vector3d sensed_by_each_accelerometer(const Eigen::Matrix3d& c_bs,
                                             const Eigen::Vector3d (&f_at_position)[3]) {
  Eigen::Vector3d reading;
  for (int i = 0; i < 3; ++i) {
    reading(i) = c_bs.row(i).dot(f_at_position[i]);
  }
  return reading;
}

}  // namespace

Eigen::Matrix3d gyro_body_to_sensor() {
  Eigen::Matrix3d c;
  c << 0.0, -1.0, 0.0,  // FOG_X = -omega_y
      0.0, 0.0, -1.0,   // FOG_Y = -omega_z
      1.0, 0.0, 0.0;    // FOG_Z = omega_x
  return c;
}

Eigen::Matrix3d accel_body_to_sensor() {
  Eigen::Matrix3d c;
  c << 0.0, 1.0, 0.0,  // ACC_X = f_y
      0.0, 0.0, 1.0,   // ACC_Y = f_z
      -1.0, 0.0, 0.0;  // ACC_Z = -f_x
  return c;
}

AccelerometerPositions seed_accelerometer_positions() {
  // The kernel stores them by the body axis each accelerometer measures: body x by ACC_Z, body y
  // by ACC_X, body z by ACC_Y.
  using Seed = sins::imu::SeedAccelerometerPositions<double>;
  AccelerometerPositions p;
  p.acc_x_b_m = to_eigen(Seed::body_y);
  p.acc_y_b_m = to_eigen(Seed::body_z);
  p.acc_z_b_m = to_eigen(Seed::body_x);
  return p;
}

Eigen::Vector3d specific_force_at(const Eigen::Vector3d& f0_b_mps2,
                                  const Eigen::Vector3d& omega_b_radps,
                                  const Eigen::Vector3d& omega_dot_b_radps2,
                                  const Eigen::Vector3d& r_b_m) {
  return f0_b_mps2 + omega_dot_b_radps2.cross(r_b_m) +
         omega_b_radps.cross(omega_b_radps.cross(r_b_m));
}

SensorTriads exact_sensor_rates(const BodyKinematics& body, const AccelerometerPositions& positions,
                                bool with_size_effect) {
  SensorTriads out;
  out.gyro = gyro_body_to_sensor() * body.at_t.omega_ib_b_radps;
  const Eigen::Matrix3d c_bs = accel_body_to_sensor();
  if (!with_size_effect) {
    out.accel = c_bs * body.at_t.f_b_mps2;
    return out;
  }
  const Eigen::Vector3d* r[3] = {&positions.acc_x_b_m, &positions.acc_y_b_m, &positions.acc_z_b_m};
  Eigen::Vector3d f[3];
  for (int i = 0; i < 3; ++i) {
    f[i] = specific_force_at(body.at_t.f_b_mps2, body.at_t.omega_ib_b_radps,
                             body.omega_dot_b_radps2, *r[i]);
  }
  out.accel = sensed_by_each_accelerometer(c_bs, f);
  return out;
}

SensorTriads exact_sensor_increments(const BodyIncrementKinematics& body, double tau_s,
                                     const AccelerometerPositions& positions,
                                     bool with_size_effect) {
  SensorTriads out;
  out.gyro = gyro_body_to_sensor() * body.over_interval.dtheta_b_rad;
  const Eigen::Matrix3d c_bs = accel_body_to_sensor();
  if (!with_size_effect) {
    out.accel = c_bs * body.over_interval.dv_b_mps;
    return out;
  }
  const Eigen::Vector3d& w0 = body.omega_begin_b_radps;
  const Eigen::Vector3d& w1 = body.omega_end_b_radps;
  // Mid-interval rate: for omega = a + b t + c t^2 + d t^3 about the midpoint, the mean rate is
  // a + c h^2/3 and the mean of the end rates a + c h^2 (h = tau/2), so 3/2 mean - 1/2 end-mean =
  // a.
  const Eigen::Vector3d w_mid = (1.5 / tau_s) * body.over_interval.dtheta_b_rad - 0.25 * (w0 + w1);
  const Eigen::Vector3d d_omega = w1 - w0;
  const Eigen::Vector3d* r[3] = {&positions.acc_x_b_m, &positions.acc_y_b_m, &positions.acc_z_b_m};
  Eigen::Vector3d dv[3];
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& ri = *r[i];
    // int omega_dot x r dt = (omega_end - omega_begin) x r; Simpson for omega x (omega x r).
    const Eigen::Vector3d centripetal =
        (tau_s / 6.0) *
        (w0.cross(w0.cross(ri)) + 4.0 * w_mid.cross(w_mid.cross(ri)) + w1.cross(w1.cross(ri)));
    dv[i] = body.over_interval.dv_b_mps + d_omega.cross(ri) + centripetal;
  }
  out.accel = sensed_by_each_accelerometer(c_bs, dv);
  return out;
}

}  // namespace sins::sim
