// Sensor axes, accelerometer positions and the size effect (sins_sim/sensor_axes.hpp), checked
// against the kernel's compensation stage (sins/imu/compensation.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sins/imu/compensation.hpp"
#include "sins/nav/preset.hpp"
#include "sins_sim/sensor_axes.hpp"
#include "sins_sim/sensor_model.hpp"

namespace {

using sins::nav::PresetF64;
using sins::sim::AccelerometerPositions;
using sins::sim::BodyIncrementKinematics;
using sins::sim::BodyKinematics;

Eigen::Matrix3d to_eigen(const sins::math::Mat3<double>& m) {
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      e(i, j) = m.m[i][j];
    }
  }
  return e;
}

sins::math::Vec3<double> to_kernel(const Eigen::Vector3d& v) {
  return {{v(0), v(1), v(2)}};
}
Eigen::Vector3d to_eigen(const sins::math::Vec3<double>& v) {
  return {v.v[0], v.v[1], v.v[2]};
}

TEST(SensorAxes, BodyToSensorMatricesInvertTheKernelSeedMapping) {
  const Eigen::Matrix3d gyro_s_to_b = to_eigen(sins::imu::seed_gyro_to_body<double>());
  const Eigen::Matrix3d accel_s_to_b = to_eigen(sins::imu::seed_accel_to_body<double>());
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  // Signed permutations: the products are exact.
  EXPECT_EQ(sins::sim::gyro_body_to_sensor() * gyro_s_to_b, identity);
  EXPECT_EQ(gyro_s_to_b * sins::sim::gyro_body_to_sensor(), identity);
  EXPECT_EQ(sins::sim::accel_body_to_sensor() * accel_s_to_b, identity);
  EXPECT_EQ(accel_s_to_b * sins::sim::accel_body_to_sensor(), identity);
  // Component by component: FOG_X = -w_y, FOG_Y = -w_z, FOG_Z = w_x; ACC_X = f_y, ACC_Y = f_z,
  // ACC_Z = -f_x.
  const Eigen::Vector3d body(1.0, 2.0, 3.0);
  EXPECT_EQ(sins::sim::gyro_body_to_sensor() * body, Eigen::Vector3d(-2.0, -3.0, 1.0));
  EXPECT_EQ(sins::sim::accel_body_to_sensor() * body, Eigen::Vector3d(2.0, 3.0, -1.0));
}

TEST(SensorAxes, SeedPositionsAreTheSeedsMillimetres) {
  const AccelerometerPositions p = sins::sim::seed_accelerometer_positions();
  EXPECT_EQ(p.acc_x_b_m, Eigen::Vector3d(-0.02797, -0.00555, 0.02975));
  EXPECT_EQ(p.acc_y_b_m, Eigen::Vector3d(0.00603, 0.0, 0.02158));
  EXPECT_EQ(p.acc_z_b_m, Eigen::Vector3d(-0.01963, 0.0, -0.00431));
}

TEST(SizeEffect, CentripetalTermOfAYawRateHasTheHandComputedValue) {
  // Rotation at 2 rad/s about body y (up), no other motion. ACC_Z measures -f_x at
  // r = (-19.63, 0, -4.31) mm: f = w x (w x r) = -w^2 (r_x, 0, r_z), so
  // ACC_Z = -(-4 * -0.01963) = -0.07852 m/s^2. ACC_X measures f_y: the y component of the
  // centripetal acceleration of a rotation about y is 0. ACC_Y measures f_z at r_z = 21.58 mm:
  // -4 * 0.02158 = -0.08632 m/s^2.
  BodyKinematics body;
  body.at_t.omega_ib_b_radps = Eigen::Vector3d(0.0, 2.0, 0.0);
  const auto s =
      sins::sim::exact_sensor_rates(body, sins::sim::seed_accelerometer_positions(), true);
  EXPECT_NEAR(s.accel(2), -0.07852, 1e-15);
  EXPECT_NEAR(s.accel(0), 0.0, 1e-15);
  EXPECT_NEAR(s.accel(1), -0.08632, 1e-15);
  EXPECT_EQ(s.gyro, Eigen::Vector3d(-2.0, 0.0, 0.0));  // FOG_X = -w_y
}

// omega(t) = w0 + w1 t (constant angular acceleration w1), f0 constant at the body origin: the
// kernel's backward difference (omega_m - omega_{m-1})/tau is then the exact omega_dot, so the
// kernel's size-effect removal must give back f0 to rounding.
TEST(SizeEffect, KernelCompensatorRemovesTheSimulatedSizeEffect) {
  const double rate_hz = 1000.0;
  const double tau = 1.0 / rate_hz;
  sins::sim::SensorErrorConfig cfg;  // no errors; size effect at the seed positions
  sins::sim::SensorModel model(cfg, sins::sim::ImuOutput::rates, rate_hz, 1U);
  sins::imu::Compensator<PresetF64> comp(sins::imu::seed_unit<PresetF64>(tau));
  const Eigen::Vector3d w0(0.5, -1.0, 2.0);
  const Eigen::Vector3d w1(20.0, 10.0, -30.0);  // rad/s^2
  const Eigen::Vector3d f0(1.0, 9.8, -0.5);
  double largest_size_effect = 0.0;
  double worst_f = 0.0;
  double worst_omega = 0.0;
  for (int m = 0; m < 200; ++m) {
    BodyKinematics body;
    body.at_t.omega_ib_b_radps = w0 + (m * tau) * w1;
    body.at_t.f_b_mps2 = f0;
    body.omega_dot_b_radps2 = w1;
    const auto sample = model.next(body);
    const Eigen::Vector3d at_origin = sins::sim::accel_body_to_sensor() * f0;
    largest_size_effect =
        std::max(largest_size_effect, (sample.modelled.accel - at_origin).cwiseAbs().maxCoeff());
    const auto out =
        comp.compensate({to_kernel(sample.modelled.gyro), to_kernel(sample.modelled.accel)});
    worst_omega =
        std::max(worst_omega, (to_eigen(out.omega_ib_b_radps) - body.at_t.omega_ib_b_radps).norm());
    if (m > 2) {  // the kernel fits omega_dot through its last four samples
      worst_f = std::max(worst_f, (to_eigen(out.f_b_mps2) - f0).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_GT(largest_size_effect, 0.1);  // the effect is large: ~0.2 m/s^2 here
  EXPECT_LE(worst_f, 1e-12);
  EXPECT_LE(worst_omega, 1e-15);
}

// Reference for the increment form: the rate-form reading integrated over the interval by
// 5-point Gauss-Legendre quadrature (exact for polynomials of degree 9).
struct Motion {
  Eigen::Vector3d a, b, c, d;  // omega(t) = a + b t + c t^2 + d t^3
  Eigen::Vector3d f0, f1;      // f(t) = f0 + f1 t at the body origin
  Eigen::Vector3d omega(double t) const { return a + t * (b + t * (c + t * d)); }
  Eigen::Vector3d omega_dot(double t) const { return b + t * (2.0 * c + 3.0 * t * d); }
  Eigen::Vector3d theta(double t) const {
    return t * (a + t * (b / 2.0 + t * (c / 3.0 + t * d / 4.0)));
  }
};

Eigen::Vector3d quadrature_of_rate_form(const Motion& mo, double t0, double t1) {
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                       0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                       0.4786286704993665, 0.2369268850561891};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 5; ++k) {
    const double t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * x[k];
    BodyKinematics body;
    body.at_t.omega_ib_b_radps = mo.omega(t);
    body.at_t.f_b_mps2 = mo.f0 + t * mo.f1;
    body.omega_dot_b_radps2 = mo.omega_dot(t);
    sum +=
        w[k] *
        sins::sim::exact_sensor_rates(body, sins::sim::seed_accelerometer_positions(), true).accel;
  }
  return 0.5 * (t1 - t0) * sum;
}

BodyIncrementKinematics increments_of(const Motion& mo, double t0, double t1) {
  BodyIncrementKinematics inc;
  inc.over_interval.dtheta_b_rad = mo.theta(t1) - mo.theta(t0);
  inc.over_interval.dv_b_mps = (t1 - t0) * mo.f0 + 0.5 * (t1 * t1 - t0 * t0) * mo.f1;
  inc.omega_begin_b_radps = mo.omega(t0);
  inc.omega_end_b_radps = mo.omega(t1);
  return inc;
}

TEST(SizeEffect, IncrementFormIsTheIntegralOfTheRateForm) {
  // A long interval (50 ms) so that Simpson's remainder is visible above rounding.
  const double t0 = 0.3;
  const double t1 = 0.35;
  const double tau = t1 - t0;
  Motion mo;
  mo.a = Eigen::Vector3d(0.5, -1.0, 2.0);
  mo.b = Eigen::Vector3d(3.0, 1.0, -2.0);
  mo.c = Eigen::Vector3d::Zero();
  mo.d = Eigen::Vector3d::Zero();
  mo.f0 = Eigen::Vector3d(1.0, 9.8, -0.5);
  mo.f1 = Eigen::Vector3d(0.2, -0.1, 0.3);
  const auto positions = sins::sim::seed_accelerometer_positions();
  // omega linear in t: the centripetal integrand is quadratic and Simpson's rule is exact.
  {
    const Eigen::Vector3d got =
        sins::sim::exact_sensor_increments(increments_of(mo, t0, t1), tau, positions, true).accel;
    EXPECT_LE((got - quadrature_of_rate_form(mo, t0, t1)).cwiseAbs().maxCoeff(), 1e-15);
  }
  // omega quadratic, omega = ... + c t^2: the midpoint rate is still exact; Simpson's remainder
  // is S - I = tau^5/2880 g'''' with g'''' = 24 c x (c x r), read by each accelerometer.
  mo.c = Eigen::Vector3d(40.0, -20.0, 10.0);
  {
    const Eigen::Vector3d got =
        sins::sim::exact_sensor_increments(increments_of(mo, t0, t1), tau, positions, true).accel;
    const Eigen::Vector3d* r[3] = {&positions.acc_x_b_m, &positions.acc_y_b_m,
                                   &positions.acc_z_b_m};
    const Eigen::Matrix3d c_bs = sins::sim::accel_body_to_sensor();
    Eigen::Vector3d remainder;
    for (int i = 0; i < 3; ++i) {
      remainder(i) = std::pow(tau, 5) / 120.0 * c_bs.row(i).dot(mo.c.cross(mo.c.cross(*r[i])));
    }
    const Eigen::Vector3d err = got - quadrature_of_rate_form(mo, t0, t1);
    EXPECT_GT(remainder.cwiseAbs().maxCoeff(), 1e-9);  // visible at this tau
    EXPECT_LE((err - remainder).cwiseAbs().maxCoeff(), 1e-14);
  }
  // At 1 kHz, with flight-like quadratic and cubic terms, the increment form matches the
  // integral to rounding (the remainder, ~tau^5/2880 |g''''|, is near 1e-19 m/s here).
  mo.c = Eigen::Vector3d(1.0, -0.5, 0.3);
  mo.d = Eigen::Vector3d(-2.0, 1.0, 1.5);
  {
    const double s0 = 0.3;
    const double s1 = 0.301;
    const Eigen::Vector3d got =
        sins::sim::exact_sensor_increments(increments_of(mo, s0, s1), s1 - s0, positions, true)
            .accel;
    EXPECT_LE((got - quadrature_of_rate_form(mo, s0, s1)).cwiseAbs().maxCoeff(), 1e-16);
  }
}

TEST(SizeEffect, OffMeansEveryAccelerometerAtTheOrigin) {
  BodyKinematics body;
  body.at_t.omega_ib_b_radps = Eigen::Vector3d(1.0, 2.0, 3.0);
  body.at_t.f_b_mps2 = Eigen::Vector3d(0.1, 9.8, -0.2);
  body.omega_dot_b_radps2 = Eigen::Vector3d(5.0, -5.0, 5.0);
  const auto s =
      sins::sim::exact_sensor_rates(body, sins::sim::seed_accelerometer_positions(), false);
  EXPECT_EQ(s.accel, sins::sim::accel_body_to_sensor() * body.at_t.f_b_mps2);
}

}  // namespace
