// Sensor pre-processing: the seed's axes, calibration inversion, and the size effect.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "nav_test_support.hpp"
#include "sins/imu/compensation.hpp"
#include "sins/nav/preset.hpp"

namespace {

using sins::math::Mat3;
using sins::math::Vec3;
using sins::nav::PresetF64;
using sins::nav::PresetQ64;

TEST(ImuAxes, SeedMappingSendsEachSensorAxisWhereTheSeedSays) {
  using D = double;
  const Mat3<D> g = sins::imu::seed_gyro_to_body<D>();
  const Mat3<D> a = sins::imu::seed_accel_to_body<D>();
  // omega_x = FOG_Z, omega_y = -FOG_X, omega_z = -FOG_Y
  const Vec3<D> v{{1.0, 2.0, 3.0}};
  EXPECT_TRUE((g * v == Vec3<D>{{3.0, -1.0, -2.0}}));
  // a_x = -ACC_Z, a_y = ACC_X, a_z = ACC_Y
  EXPECT_TRUE((a * v == Vec3<D>{{-3.0, 1.0, 2.0}}));
  // The gyros lie along the case axes: a rotation (determinant +1). The accelerometers' sensitive
  // axes point opposite to the case axes, a left-handed triad: the map is a reflection (-1).
  const auto det = [](const Mat3<D>& m) {
    return sins::math::dot(sins::math::row(m, 0),
                           sins::math::cross(sins::math::row(m, 1), sins::math::row(m, 2)));
  };
  EXPECT_EQ(det(g), 1.0);
  EXPECT_EQ(det(a), -1.0);
}

// The test motion: body rate omega(t) = w0 + w1 t (constant angular acceleration w1), specific
// force f0 at the reference point, the seed's axes and accelerometer positions.
struct LinearRateMotion {
  Mat3<double> gyro_to_body = sins::imu::seed_gyro_to_body<double>();
  Mat3<double> acc_to_body = sins::imu::seed_accel_to_body<double>();
  Vec3<double> r[3] = {sins::imu::SeedAccelerometerPositions<double>::body_x,
                       sins::imu::SeedAccelerometerPositions<double>::body_y,
                       sins::imu::SeedAccelerometerPositions<double>::body_z};
  Vec3<double> w0{{0.5, -1.0, 2.0}};
  Vec3<double> w1{{20.0, 10.0, -30.0}};  // rad/s^2
  Vec3<double> f0{{1.0, 9.8, -0.5}};
};

// Truth: body rate omega(t) = w0 + w1 t (constant angular acceleration), specific force f0 at the
// reference point. Each accelerometer senses its component at its own position; the sensor model
// adds scale/misalignment and bias. The compensator must return omega and f0.
template <class P>
void check_compensation(double tolerance_rate, double tolerance_accel) {
  using sins::test::from_host;
  using sins::test::to_host;
  const double tau = 0.001;
  auto params = sins::imu::seed_unit<P>(from_host<typename P::time>(tau));
  // Scale/misalignment S and bias per triad, and M = (I + S)^-1 computed on the host.
  const Mat3<double> s_gyro{{{1e-4, 2e-5, -1e-5}, {-3e-5, -2e-4, 4e-5}, {1e-5, 5e-5, 3e-4}}};
  const Mat3<double> s_acc{{{-2e-4, 1e-5, 3e-5}, {2e-5, 1e-4, -4e-5}, {-1e-5, 2e-5, 2e-4}}};
  const auto invert = [](const Mat3<double>& s) {
    // (I + S)^-1 = I - S + S^2 - S^3 + ..., to double precision for |S| ~ 1e-4.
    const Mat3<double> i = sins::math::identity<double>();
    Mat3<double> term = i;
    Mat3<double> sum = i;
    for (int k = 0; k < 6; ++k) {
      term = -(term * s);
      sum = sum + term;
    }
    return sum;
  };
  const Mat3<double> m_gyro = invert(s_gyro);
  const Mat3<double> m_acc = invert(s_acc);
  const Vec3<double> b_gyro{{1e-5, -2e-5, 3e-6}};
  const Vec3<double> b_acc{{0.044, -0.0003, 0.0098}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      params.gyro.inverse_scale.m[i][j] = from_host<typename P::dcm>(m_gyro.m[i][j]);
      params.accel.inverse_scale.m[i][j] = from_host<typename P::dcm>(m_acc.m[i][j]);
    }
  }
  params.gyro.bias = sins::test::vec_from_host<typename P::rate>(b_gyro);
  params.accel.bias = sins::test::vec_from_host<typename P::accel>(b_acc);
  sins::imu::Compensator<P> comp(params);

  const LinearRateMotion motion;
  const Mat3<double>& gyro_to_body = motion.gyro_to_body;
  const Mat3<double>& acc_to_body = motion.acc_to_body;
  const auto& r = motion.r;
  const Vec3<double>& w0 = motion.w0;
  const Vec3<double>& w1 = motion.w1;
  const Vec3<double>& f0 = motion.f0;
  for (int m = 0; m < 50; ++m) {
    const double t = m * tau;
    const Vec3<double> omega = w0 + t * w1;
    Vec3<double> f_body{};
    for (int k = 0; k < 3; ++k) {
      const Vec3<double> at_sensor = (f0 + sins::math::cross(w1, r[k])) +
                                     sins::math::cross(omega, sins::math::cross(omega, r[k]));
      f_body.v[k] = at_sensor.v[k];
    }
    // Body -> sensor axes (the matrices are orthonormal), then the sensor error model.
    const Vec3<double> gyro_true = sins::math::transpose_mul(gyro_to_body, omega);
    const Vec3<double> acc_true = sins::math::transpose_mul(acc_to_body, f_body);
    const Vec3<double> gyro_raw = (gyro_true + s_gyro * gyro_true) + b_gyro;
    const Vec3<double> acc_raw = (acc_true + s_acc * acc_true) + b_acc;
    const auto out = comp.compensate({sins::test::vec_from_host<typename P::rate>(gyro_raw),
                                      sins::test::vec_from_host<typename P::accel>(acc_raw)});
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(to_host(out.omega_ib_b_radps.v[k]), omega.v[k], tolerance_rate) << "m=" << m;
      if (m > 2) {  // from the fourth sample on, omega_dot is known
        EXPECT_NEAR(to_host(out.f_b_mps2.v[k]), f0.v[k], tolerance_accel)
            << "m=" << m << " k=" << k;
      }
    }
  }
}

TEST(ImuCompensation, RecoversRateAndReferencePointForceF64) {
  check_compensation<PresetF64>(1e-12, 1e-9);
}

TEST(ImuCompensation, RecoversRateAndReferencePointForceQ64) {
  check_compensation<PresetQ64>(1e-12, 1e-9);
}

// Increments of the same motion: omega(t) = w0 + w1 t, so Delta theta = w0 tau + w1 (t1^2 - t0^2)/2
// and the lever-arm integrals in closed form:
//   int (w1 x r) dt = tau w1 x r,
//   int omega x (omega x r) dt = int (omega . r) omega - |omega|^2 r dt, with omega linear in t
// (integrated exactly by Simpson's rule, the integrand being quadratic).
template <class P>
void check_increment_compensation(double tolerance_angle, double tolerance_dv) {
  using sins::math::cross;
  using sins::test::from_host;
  using sins::test::to_host;
  const double tau = 0.001;
  auto params = sins::imu::seed_unit<P>(from_host<typename P::time>(tau));
  const Vec3<double> b_gyro{{1e-5, -2e-5, 3e-6}};
  const Vec3<double> b_acc{{0.044, -0.0003, 0.0098}};
  params.gyro.bias = sins::test::vec_from_host<typename P::rate>(b_gyro);
  params.accel.bias = sins::test::vec_from_host<typename P::accel>(b_acc);
  sins::imu::Compensator<P> comp(params);
  const LinearRateMotion motion;
  const Mat3<double>& gyro_to_body = motion.gyro_to_body;
  const Mat3<double>& acc_to_body = motion.acc_to_body;
  const auto& r = motion.r;
  const Vec3<double>& w0 = motion.w0;
  const Vec3<double>& w1 = motion.w1;
  const Vec3<double>& f0 = motion.f0;
  const auto omega_at = [&](double t) { return w0 + t * w1; };
  const auto centripetal = [&](double t, const Vec3<double>& rk) {
    const Vec3<double> w = omega_at(t);
    return cross(w, cross(w, rk));
  };
  double worst_dv = 0.0;
  for (int m = 1; m <= 50; ++m) {
    const double t0 = (m - 1) * tau;
    const double t1 = m * tau;
    const Vec3<double> dtheta = tau * w0 + (0.5 * (t1 * t1 - t0 * t0)) * w1;
    Vec3<double> dv_body{};
    for (int k = 0; k < 3; ++k) {
      const Vec3<double> simpson =
          (tau / 6.0) * ((centripetal(t0, r[k]) + 4.0 * centripetal(0.5 * (t0 + t1), r[k])) +
                         centripetal(t1, r[k]));
      dv_body.v[k] = (tau * f0 + tau * cross(w1, r[k]) + simpson).v[k];
    }
    const Vec3<double> gyro_raw = sins::math::transpose_mul(gyro_to_body, dtheta) + tau * b_gyro;
    const Vec3<double> acc_raw = sins::math::transpose_mul(acc_to_body, dv_body) + tau * b_acc;
    const auto out = comp.compensate_increments(
        sins::imu::SensorIncrements<P>{sins::test::vec_from_host<typename P::angle>(gyro_raw),
                                       sins::test::vec_from_host<typename P::vel>(acc_raw)});
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(to_host(out.dtheta_b_rad.v[k]), dtheta.v[k], tolerance_angle) << "m=" << m;
      if (m > 3) {  // from the fourth increment on, the change of rate is known
        const double error = std::abs(to_host(out.dv_b_mps.v[k]) - tau * f0.v[k]);
        worst_dv = std::max(worst_dv, error);
        EXPECT_LT(error, tolerance_dv) << "m=" << m << " k=" << k;
      }
    }
  }
  // Uncompensated, the lever-arm terms would be ~tau |omega|^2 |r| ~ 2e-4 m/s per increment.
  std::printf("[ figures  ] size effect on increments: worst residual %.3e m/s per increment\n",
              worst_dv);
}

TEST(ImuCompensation, IncrementsRecoverReferencePointVelocityIncrementF64) {
  check_increment_compensation<PresetF64>(1e-15, 1e-14);
}

TEST(ImuCompensation, IncrementsRecoverReferencePointVelocityIncrementQ64) {
  check_increment_compensation<PresetQ64>(1e-15, 1e-14);
}

TEST(ImuCompensation, SizeEffectIsLargeEnoughToMatter) {
  // Without the size-effect terms, the same signals would be off by the lever-arm acceleration:
  // |omega x (omega x r)| ~ |omega|^2 |r| ~ 5 * 0.04 = 0.2 m/s^2, far above the 1e-9 tolerance.
  const Vec3<double> r = sins::imu::SeedAccelerometerPositions<double>::body_y;
  const Vec3<double> omega{{0.5, -1.0, 2.0}};
  const double centripetal = sins::math::cross(omega, sins::math::cross(omega, r)).v[1];
  EXPECT_GT(std::abs(centripetal), 1e-3);
}

}  // namespace
