// Tests of the reference mechanization (host_sim/reference) against closed-form motion: a carrier
// at rest (also at the pole), a flight along the equator, a rotation in place, classical coning,
// sculling and a step of the body rate. Every input is built here from its closed form, with the
// WGS-84 forward formulas written out in this file.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "sins_sim/reference_mechanization.hpp"

namespace {

using sins::sim::BodyIncrements;
using sins::sim::BodySignals;
using sins::sim::ReferenceMechanization;
using sins::sim::TruthState;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// WGS-84, forward direction only (geodetic -> ECEF, gravity from latitude and height).
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);
constexpr double kU = 7.292115e-5;
constexpr double kGm = 3.986004418e14;

// p = ((N + h) cos(lat) cos(lon), (N + h) cos(lat) sin(lon), (N (1 - e^2) + h) sin(lat)),
// N = a / sqrt(1 - e^2 sin^2(lat)).
Eigen::Vector3d ecef_from_geodetic(double lat, double lon, double h) {
  const double n = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kE2) + h) * std::sin(lat)};
}

// Normal gravity magnitude, with m computed from GM here (docs/seed-algorithm.md, Earth model).
double gravity_magnitude(double lat, double h) {
  const double s = std::sin(lat);
  const double b = kA * (1.0 - kF);
  const double m = kU * kU * kA * kA * b / kGm;
  const double g0 = 9.7803253359 * (1.0 + 0.00193185265241 * s * s) / std::sqrt(1.0 - kE2 * s * s);
  return g0 * (1.0 - 2.0 * h / kA * (1.0 + kF + m - 2.0 * kF * s * s) + 3.0 * h * h / (kA * kA));
}

// C_GE (ENU -> ECEF): columns East, North, Up.
Eigen::Matrix3d c_ge(double lat, double lon) {
  Eigen::Matrix3d c;
  c.col(0) << -std::sin(lon), std::cos(lon), 0.0;
  c.col(1) << -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat);
  c.col(2) << std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat);
  return c;
}

// C_BG for heading psi, pitch theta, roll gamma: the level body at heading psi has the axes
// x = (sin psi, cos psi, 0), y = Up, z = (cos psi, -sin psi, 0) in ENU; it is then pitched about
// its z axis (nose up) and rolled about its x axis (right wing down).
Eigen::Matrix3d c_bg(double heading, double pitch, double roll) {
  Eigen::Matrix3d level;
  level.col(0) << std::sin(heading), std::cos(heading), 0.0;
  level.col(1) << 0.0, 0.0, 1.0;
  level.col(2) << std::cos(heading), -std::sin(heading), 0.0;
  return level * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

TruthState truth_at(double lat, double lon, double h, const Eigen::Matrix3d& c_be,
                    const Eigen::Vector3d& v_enu) {
  TruthState t;
  t.lat_rad = lat;
  t.lon_rad = lon;
  t.height_m = h;
  t.p_e_m = ecef_from_geodetic(lat, lon, h);
  t.c_be = c_be;
  t.v_enu_mps = v_enu;
  return t;
}

// Angle of the rotation C_true^T C_est.
double attitude_error_rad(const Eigen::Matrix3d& c_true, const Eigen::Quaterniond& q_est) {
  const Eigen::Quaterniond d = Eigen::Quaterniond(c_true).conjugate() * q_est;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

// R_z(angle) = exp(angle e_z^).
Eigen::Matrix3d rot_z(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// The truth of a closed-form motion in ECEF, and its exact body signals.
struct EcefTruth {
  Eigen::Vector3d p_e_m;
  Eigen::Vector3d v_e_mps;
  Eigen::Matrix3d c_be;
};

struct Motion {
  TruthState initial;
  std::function<BodySignals(double t)> rates;                       // at t
  std::function<BodyIncrements(double t0, double tau)> increments;  // over (t0, t0 + tau]
  std::function<EcefTruth(double t)> truth;
};

struct Errors {
  double position_m = 0.0;
  double velocity_mps = 0.0;
  double attitude_rad = 0.0;
};

enum class Input { rates, increments };

// Runs `steps` steps of tau from t = 0; primes `prime` samples from before t = 0 when asked.
// Returns the largest errors at every `check_every`-th step and at the end.
Errors run(const Motion& motion, Input input, double tau, long steps, long check_every,
           int prime = 0) {
  ReferenceMechanization ref(motion.initial, tau);
  for (int k = prime - 1; k >= 0; --k) {
    const double t = -static_cast<double>(k) * tau;
    if (input == Input::rates) {
      ref.prime_rates(motion.rates(t));
    } else {
      ref.prime_increments(motion.increments(-static_cast<double>(k + 1) * tau, tau));
    }
  }
  Errors e;
  for (long m = 1; m <= steps; ++m) {
    const double t = static_cast<double>(m) * tau;
    if (input == Input::rates) {
      ref.step_rates(motion.rates(t));
    } else {
      ref.step_increments(motion.increments(static_cast<double>(m - 1) * tau, tau));
    }
    if (m % check_every == 0 || m == steps) {
      const auto s = ref.state();
      const EcefTruth truth = motion.truth(s.t_s);
      e.position_m = std::max(e.position_m, (s.p_e_m - truth.p_e_m).norm());
      e.velocity_mps = std::max(e.velocity_mps, (s.v_e_mps - truth.v_e_mps).norm());
      e.attitude_rad = std::max(e.attitude_rad, attitude_error_rad(truth.c_be, s.q_be));
    }
  }
  return e;
}

void print(const char* name, const Errors& e) {
  std::printf("%-44s position %.3e m, velocity %.3e m/s, attitude %.3e rad\n", name, e.position_m,
              e.velocity_mps, e.attitude_rad);
}

// At rest at (lat, lon, h), level, heading psi: omega^B = C_BE^T u^E, f^B = -C_BE^T g^E.
Motion stationary(double lat, double lon, double h, double heading) {
  Motion m;
  const Eigen::Matrix3d c_be = c_ge(lat, lon) * c_bg(heading, 0.0, 0.0);
  m.initial = truth_at(lat, lon, h, c_be, Eigen::Vector3d::Zero());
  const Eigen::Vector3d omega_b = c_be.transpose() * Eigen::Vector3d(0.0, 0.0, kU);
  const Eigen::Vector3d f_b =
      c_be.transpose() * (gravity_magnitude(lat, h) * c_ge(lat, lon).col(2));
  const Eigen::Vector3d p0 = m.initial.p_e_m;
  m.rates = [=](double) { return BodySignals{omega_b, f_b}; };
  m.increments = [=](double, double tau) { return BodyIncrements{tau * omega_b, tau * f_b}; };
  m.truth = [=](double) { return EcefTruth{p0, Eigen::Vector3d::Zero(), c_be}; };
  return m;
}

// Level flight east along the equator at height h and speed V, heading 90 deg: a circle of radius
// r = a + h at the inertial rate W = u + V/r about the polar axis. Body x = East, y = Up,
// z = South, so omega^B = (0, 0, -W); the specific force is along Up,
// f = g(0, h) + u^2 r - W^2 r (normal gravity holds the centrifugal term u^2 r).
Motion equator_flight(double h, double speed, double lon0) {
  Motion m;
  const double r = kA + h;
  const double rate = speed / r;
  const double w = kU + rate;
  m.initial = truth_at(0.0, lon0, h, c_ge(0.0, lon0) * c_bg(90.0 * kDeg, 0.0, 0.0),
                       Eigen::Vector3d(speed, 0.0, 0.0));
  const Eigen::Vector3d omega_b(0.0, 0.0, -w);
  const Eigen::Vector3d f_b(0.0, gravity_magnitude(0.0, h) + kU * kU * r - w * w * r, 0.0);
  m.rates = [=](double) { return BodySignals{omega_b, f_b}; };
  m.increments = [=](double, double tau) { return BodyIncrements{tau * omega_b, tau * f_b}; };
  m.truth = [=](double t) {
    const double lon = lon0 + rate * t;
    const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
    const Eigen::Vector3d up(std::cos(lon), std::sin(lon), 0.0);
    EcefTruth truth{r * up, speed * east, Eigen::Matrix3d::Zero()};
    truth.c_be.col(0) = east;
    truth.c_be.col(1) = up;
    truth.c_be.col(2) = Eigen::Vector3d(0.0, 0.0, -1.0);
    return truth;
  };
  // Start exactly on the closed form (the forward formula rounds differently at the 1e-9 m level).
  m.initial.p_e_m = m.truth(0.0).p_e_m;
  m.initial.c_be = m.truth(0.0).c_be;
  return m;
}

// Rotation in place at rate w about the fixed body axis n: C_BE(t) = C0 R(t), R(t) = exp(n^ w t).
// omega^B = w n + R^T C0^T u^E, f^B = -R^T C0^T g^E; the increments use
// int_t1^t2 R^T dt = tau I - (2/w) sin(w t_mid) sin(w tau/2) n^
//                    + (tau - (2/w) cos(w t_mid) sin(w tau/2)) n^2.
Motion rotation_in_place(double lat, double lon, double h, const Eigen::Vector3d& axis, double w) {
  Motion m;
  const Eigen::Vector3d n = axis.normalized();
  const Eigen::Matrix3d c0 = c_ge(lat, lon) * c_bg(20.0 * kDeg, 5.0 * kDeg, -3.0 * kDeg);
  m.initial = truth_at(lat, lon, h, c0, Eigen::Vector3d::Zero());
  const Eigen::Vector3d u_b0 = c0.transpose() * Eigen::Vector3d(0.0, 0.0, kU);
  const Eigen::Vector3d f_b0 = c0.transpose() * (gravity_magnitude(lat, h) * c_ge(lat, lon).col(2));
  Eigen::Matrix3d n_hat;
  n_hat << 0.0, -n.z(), n.y(), n.z(), 0.0, -n.x(), -n.y(), n.x(), 0.0;
  const auto r_of = [=](double t) { return Eigen::AngleAxisd(w * t, n).toRotationMatrix(); };
  m.rates = [=](double t) {
    const Eigen::Matrix3d rt = r_of(t).transpose();
    return BodySignals{w * n + rt * u_b0, rt * f_b0};
  };
  m.increments = [=](double t1, double tau) {
    const double mid = t1 + 0.5 * tau;
    const double sh = std::sin(0.5 * w * tau);
    const Eigen::Matrix3d integral = tau * Eigen::Matrix3d::Identity() -
                                     (2.0 / w) * std::sin(w * mid) * sh * n_hat +
                                     (tau - (2.0 / w) * std::cos(w * mid) * sh) * n_hat * n_hat;
    return BodyIncrements{tau * w * n + integral * u_b0, integral * f_b0};
  };
  const Eigen::Vector3d p0 = m.initial.p_e_m;
  m.truth = [=](double t) { return EcefTruth{p0, Eigen::Vector3d::Zero(), c0 * r_of(t)}; };
  return m;
}

// At rest until t_start, then the rotation in place above: the body rate steps by w n at
// t_start, a sample time.
Motion rotation_starting_at(double t_start, double lat, double lon, double h,
                            const Eigen::Vector3d& axis, double w) {
  Motion m = rotation_in_place(lat, lon, h, axis, w);
  const Motion moving = m;
  const Eigen::Matrix3d c0 = m.initial.c_be;
  const Eigen::Vector3d omega_b = c0.transpose() * Eigen::Vector3d(0.0, 0.0, kU);
  const Eigen::Vector3d f_b = c0.transpose() * (gravity_magnitude(lat, h) * c_ge(lat, lon).col(2));
  m.rates = [=](double t) {
    return t < t_start ? BodySignals{omega_b, f_b} : moving.rates(t - t_start);
  };
  m.increments = [=](double t0, double tau) {
    return t0 < t_start ? BodyIncrements{tau * omega_b, tau * f_b}
                        : moving.increments(t0 - t_start, tau);
  };
  m.truth = [=](double t) { return moving.truth(std::max(0.0, t - t_start)); };
  return m;
}

// Classical coning (docs/reference-formulas.md): q_BR(t) = [cos(a/2), 0, sin(a/2) cos(Wt),
// sin(a/2) sin(Wt)] against an inertial frame R that is ECEF at t = 0, so C_BE(t) =
// R_z(-u t) C(q(t)). omega(t) = [-2W sin^2(a/2), -W sin(a) sin(Wt), W sin(a) cos(Wt)] and the
// exact increments are those of the formula sheet. The specific force is zero (free fall): only
// the attitude is checked.
struct Coning {
  double half_angle;
  double frequency_radps;

  Eigen::Quaterniond q(double t) const {
    return Eigen::Quaterniond(std::cos(0.5 * half_angle), 0.0,
                              std::sin(0.5 * half_angle) * std::cos(frequency_radps * t),
                              std::sin(0.5 * half_angle) * std::sin(frequency_radps * t));
  }
  Eigen::Vector3d omega(double t) const {
    const double w = frequency_radps;
    const double s = std::sin(0.5 * half_angle);
    return {-2.0 * w * s * s, -w * std::sin(half_angle) * std::sin(w * t),
            w * std::sin(half_angle) * std::cos(w * t)};
  }
  Eigen::Vector3d dtheta(double t, double h) const {
    const double w = frequency_radps;
    const double s = std::sin(0.5 * half_angle);
    const double k = 2.0 * std::sin(half_angle) * std::sin(0.5 * w * h);
    return {-2.0 * w * h * s * s, -k * std::sin(w * (t + 0.5 * h)),
            k * std::cos(w * (t + 0.5 * h))};
  }
  // Uncompensated coning drift per update T: 2 sin^2(a/2) (W T - sin W T).
  double uncompensated_drift_per_step(double tau) const {
    const double s = std::sin(0.5 * half_angle);
    const double wt = frequency_radps * tau;
    return 2.0 * s * s * (wt - std::sin(wt));
  }

  Motion motion() const {
    Motion m;
    const Coning c = *this;
    m.initial = truth_at(0.0, 0.0, 0.0, q(0.0).toRotationMatrix(), Eigen::Vector3d::Zero());
    m.rates = [c](double t) { return BodySignals{c.omega(t), Eigen::Vector3d::Zero()}; };
    m.increments = [c](double t0, double tau) {
      return BodyIncrements{c.dtheta(t0, tau), Eigen::Vector3d::Zero()};
    };
    m.truth = [c](double t) {
      return EcefTruth{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                       rot_z(-kU * t) * c.q(t).toRotationMatrix()};
    };
    return m;
  }
};

// Increments by five-point Gauss-Legendre quadrature of the exact signals over (t0, t0 + tau]:
// exact to degree 9, so for signals at 10 Hz sampled at 1 kHz the quadrature error is far below
// double rounding.
BodyIncrements increments_by_quadrature(const std::function<BodySignals(double)>& rates, double t0,
                                        double tau) {
  const double r = std::sqrt(10.0 / 7.0);
  const double x[5] = {-std::sqrt(5.0 + 2.0 * r) / 3.0, -std::sqrt(5.0 - 2.0 * r) / 3.0, 0.0,
                       std::sqrt(5.0 - 2.0 * r) / 3.0, std::sqrt(5.0 + 2.0 * r) / 3.0};
  const double s70 = std::sqrt(70.0);
  const double w[5] = {(322.0 - 13.0 * s70) / 900.0, (322.0 + 13.0 * s70) / 900.0, 128.0 / 225.0,
                       (322.0 + 13.0 * s70) / 900.0, (322.0 - 13.0 * s70) / 900.0};
  BodyIncrements inc;
  for (int i = 0; i < 5; ++i) {
    const BodySignals b = rates(t0 + 0.5 * tau * (1.0 + x[i]));
    inc.dtheta_b_rad += (0.5 * tau * w[i]) * b.omega_ib_b_radps;
    inc.dv_b_mps += (0.5 * tau * w[i]) * b.f_b_mps2;
  }
  return inc;
}

// Sculling at (lat, lon, h0), heading 45 deg: the body oscillates in roll, C_BE = C0 R_x(A_e sin
// Wt), and along the local vertical, p = p0 + A_p sin(Wt) Up (a vertical line is a line of constant
// latitude and longitude, so the normal gravity is g(lat, h0 + A_p sin Wt) along -Up). From
// dv/dt = C_BE f - 2 u x v + g: f^B = C_BE^T (a + 2 u x v - g);
// omega^B = (A_e W cos Wt, 0, 0) + C_BE^T u^E.
Motion sculling(double lat, double lon, double h0, double angle_amplitude,
                double displacement_amplitude, double frequency_radps) {
  Motion m;
  const Eigen::Matrix3d c0 = c_ge(lat, lon) * c_bg(45.0 * kDeg, 0.0, 0.0);
  m.initial = truth_at(lat, lon, h0, c0, Eigen::Vector3d::Zero());
  m.initial.v_enu_mps = Eigen::Vector3d(0.0, 0.0, displacement_amplitude * frequency_radps);
  const Eigen::Vector3d up = c_ge(lat, lon).col(2);
  const Eigen::Vector3d p0 = m.initial.p_e_m;
  const auto truth = [=](double t) {
    const double wt = frequency_radps * t;
    return EcefTruth{
        p0 + displacement_amplitude * std::sin(wt) * up,
        displacement_amplitude * frequency_radps * std::cos(wt) * up,
        c0 * Eigen::AngleAxisd(angle_amplitude * std::sin(wt), Eigen::Vector3d::UnitX())
                 .toRotationMatrix()};
  };
  m.truth = truth;
  m.rates = [=](double t) {
    const double wt = frequency_radps * t;
    const EcefTruth x = truth(t);
    const Eigen::Vector3d a =
        -displacement_amplitude * frequency_radps * frequency_radps * std::sin(wt) * up;
    const Eigen::Vector3d u_cross_v(-kU * x.v_e_mps.y(), kU * x.v_e_mps.x(), 0.0);
    const Eigen::Vector3d g =
        -gravity_magnitude(lat, h0 + displacement_amplitude * std::sin(wt)) * up;
    return BodySignals{Eigen::Vector3d(angle_amplitude * frequency_radps * std::cos(wt), 0.0, 0.0) +
                           x.c_be.transpose() * Eigen::Vector3d(0.0, 0.0, kU),
                       x.c_be.transpose() * (a + 2.0 * u_cross_v - g)};
  };
  const auto rates = m.rates;
  m.increments = [rates](double t0, double tau) {
    return increments_by_quadrature(rates, t0, tau);
  };
  return m;
}

// ---------------------------------------------------------------------------------------------
// Earth model of the reference against the forward formulas.

TEST(ReferenceEarth, GeodeticInverseMatchesForwardIncludingPoles) {
  const double lats[] = {0.0,         1e-9,           30.0 * kDeg, 45.0 * kDeg,  60.0 * kDeg,
                         89.0 * kDeg, 89.9999 * kDeg, 90.0 * kDeg, -90.0 * kDeg, -37.5 * kDeg};
  const double lons[] = {0.0, 25.0 * kDeg, -170.0 * kDeg, 179.9 * kDeg};
  const double heights[] = {-400.0, 0.0, 100.0, 12000.0, 400000.0};
  double worst_lat = 0.0;
  double worst_h = 0.0;
  double worst_up = 0.0;
  for (double lat : lats) {
    for (double lon : lons) {
      for (double h : heights) {
        const auto g = sins::sim::reference_geodetic_from_ecef(ecef_from_geodetic(lat, lon, h));
        worst_lat = std::max(worst_lat, std::abs(g.lat_rad - lat));
        worst_h = std::max(worst_h, std::abs(g.height_m - h));
        worst_up = std::max(worst_up, (g.up_e - c_ge(lat, lon).col(2)).norm());
        if (std::abs(lat) < 89.0 * kDeg) {
          EXPECT_NEAR(g.lon_rad, lon, 1e-15) << "lat " << lat << " lon " << lon << " h " << h;
        }
      }
    }
  }
  std::printf("geodetic inverse: worst |dlat| %.3g rad, |dh| %.3g m, |dup| %.3g\n", worst_lat,
              worst_h, worst_up);
  EXPECT_LT(worst_lat, 1e-15);
  EXPECT_LT(worst_h, 5e-9);
  EXPECT_LT(worst_up, 1e-15);
}

TEST(ReferenceEarth, NormalGravityAlongMinusTheEllipsoidNormal) {
  for (double lat : {0.0, 30.0 * kDeg, 60.0 * kDeg, 90.0 * kDeg, -75.0 * kDeg}) {
    for (double h : {0.0, 100.0, 10000.0}) {
      const double lon = 40.0 * kDeg;
      const Eigen::Vector3d g =
          sins::sim::reference_normal_gravity_e(ecef_from_geodetic(lat, lon, h));
      const Eigen::Vector3d expected = -gravity_magnitude(lat, h) * c_ge(lat, lon).col(2);
      EXPECT_LT((g - expected).norm(), 2e-14) << "lat " << lat / kDeg << " h " << h;
    }
  }
  // The closed-form value at the equator, sea level: gamma_e.
  EXPECT_NEAR(sins::sim::reference_normal_gravity_e({kA, 0.0, 0.0}).x(), -9.7803253359, 1e-15);
}

TEST(ReferenceMechanization, AsTruthReturnsTheInitialState) {
  const double lat = -33.0 * kDeg;
  const double lon = 151.0 * kDeg;
  const double h = 850.0;
  const Eigen::Matrix3d c_be = c_ge(lat, lon) * c_bg(123.0 * kDeg, 10.0 * kDeg, -20.0 * kDeg);
  const Eigen::Vector3d v_enu(-12.0, 180.0, 3.5);
  TruthState initial = truth_at(lat, lon, h, c_be, v_enu);
  initial.t_s = 42.0;
  const ReferenceMechanization ref(initial, 1e-3);
  const TruthState t = ref.as_truth();
  EXPECT_DOUBLE_EQ(t.t_s, 42.0);
  EXPECT_NEAR(t.lat_rad, lat, 1e-15);
  EXPECT_NEAR(t.lon_rad, lon, 1e-15);
  EXPECT_NEAR(t.height_m, h, 5e-9);
  EXPECT_LT((t.v_enu_mps - v_enu).norm(), 1e-12);
  EXPECT_NEAR(t.heading_rad, 123.0 * kDeg, 1e-14);
  EXPECT_NEAR(t.pitch_rad, 10.0 * kDeg, 1e-14);
  EXPECT_NEAR(t.roll_rad, -20.0 * kDeg, 1e-14);
  EXPECT_LT((t.c_be - c_be).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((t.p_e_m - initial.p_e_m).norm(), 1e-9);
}

TEST(ReferenceMechanization, RejectsBadInputsWithAMessage) {
  const TruthState initial = truth_at(0.0, 0.0, 0.0, c_ge(0.0, 0.0), Eigen::Vector3d::Zero());
  EXPECT_THROW(ReferenceMechanization(initial, 0.0), std::invalid_argument);
  EXPECT_THROW(ReferenceMechanization(initial, std::nan("")), std::invalid_argument);
  TruthState skewed = initial;
  skewed.c_be(0, 1) += 1e-3;
  EXPECT_THROW(ReferenceMechanization(skewed, 1e-3), std::invalid_argument);
  ReferenceMechanization ref(initial, 1e-3);
  ref.step_rates(BodySignals{});
  EXPECT_THROW(ref.step_increments(BodyIncrements{}), std::logic_error);
  EXPECT_THROW(ref.prime_rates(BodySignals{}), std::logic_error);
}

// ---------------------------------------------------------------------------------------------
// Closed-form motion.

// The sanitizer build (SINS_SANITIZE) looks for memory and undefined-behaviour errors, not for
// figures, and runs about 10x slower: there the 1 h run is cut to 10 min and the 10 min runs to
// 2 min (the bounds hold for the shorter runs too).
#if defined(__SANITIZE_ADDRESS__)
constexpr long kOneHourSteps = 600000;
constexpr long kTenMinuteSteps = 120000;
#else
constexpr long kOneHourSteps = 3600000;
constexpr long kTenMinuteSteps = 600000;
#endif

// At rest at 60 deg N, 100 m, level, heading 30 deg, for 1 h at 1 kHz. Only double rounding
// moves the solution; the free-inertial vertical channel amplifies it (e^(t/tau_v), about 270x at
// 1 h), so the height sets the floor.
TEST(ReferenceStationary, RateSamplesOneHourAt1kHz) {
  const Motion st = stationary(60.0 * kDeg, 25.0 * kDeg, 100.0, 30.0 * kDeg);
  ReferenceMechanization ref(st.initial, 1e-3);
  const BodySignals sample = st.rates(0.0);
  for (long m = 0; m < kOneHourSteps; ++m) {
    ref.step_rates(sample);
  }
  const auto s = ref.state();
  const Eigen::Vector3d dp = s.p_e_m - st.initial.p_e_m;
  const Eigen::Vector3d up = c_ge(60.0 * kDeg, 25.0 * kDeg).col(2);
  const double vertical = std::abs(dp.dot(up));
  const double horizontal = (dp - dp.dot(up) * up).norm();
  const double attitude = attitude_error_rad(st.initial.c_be, s.q_be);
  std::printf(
      "stationary %.0f s, rates: horizontal %.3e m, vertical %.3e m, velocity %.3e m/s, "
      "attitude %.3e rad\n",
      s.t_s, horizontal, vertical, s.v_e_mps.norm(), attitude);
  EXPECT_NEAR(s.t_s, static_cast<double>(kOneHourSteps) * 1e-3, 1e-9);
  EXPECT_LT(horizontal, 1e-8);
  EXPECT_LT(vertical, 1e-6);
  EXPECT_LT(s.v_e_mps.norm(), 1e-9);
  EXPECT_LT(attitude, 1e-14);
}

TEST(ReferenceStationary, IncrementsTenMinutesAndAtThePole) {
  const Motion st = stationary(60.0 * kDeg, 25.0 * kDeg, 100.0, 30.0 * kDeg);
  const Errors e = run(st, Input::increments, 1e-3, kTenMinuteSteps, 10000);
  char label[64];
  std::snprintf(label, sizeof label, "stationary %ld s, increments", kTenMinuteSteps / 1000);
  print(label, e);
  EXPECT_LT(e.position_m, 1e-8);
  EXPECT_LT(e.velocity_mps, 1e-10);
  EXPECT_LT(e.attitude_rad, 1e-14);

  // The ECEF formulation has no polar singularity.
  const Motion pole = stationary(90.0 * kDeg, 0.0, 100.0, 30.0 * kDeg);
  const Errors ep = run(pole, Input::rates, 1e-3, 120000, 1000);
  print("stationary at the pole 2 min, rates", ep);
  EXPECT_LT(ep.position_m, 1e-8);
  EXPECT_LT(ep.velocity_mps, 1e-10);
  EXPECT_LT(ep.attitude_rad, 1e-14);
}

// 250 m/s east along the equator at 3000 m for 10 min at 1 kHz (150 km of arc).
TEST(ReferenceEquatorFlight, TenMinutesAt1kHz) {
  const Motion eq = equator_flight(3000.0, 250.0, 10.0 * kDeg);
  for (Input input : {Input::rates, Input::increments}) {
    const Errors e = run(eq, input, 1e-3, kTenMinuteSteps, 10000);
    char label[64];
    std::snprintf(label, sizeof label, "equator %ld s, %s", kTenMinuteSteps / 1000,
                  input == Input::rates ? "rates" : "increments");
    print(label, e);
    EXPECT_LT(e.position_m, 1e-8);
    EXPECT_LT(e.velocity_mps, 1e-10);
    EXPECT_LT(e.attitude_rad, 1e-14);
  }
  // The truth form of the final state.
  ReferenceMechanization ref(eq.initial, 1e-3);
  for (long m = 0; m < 60000; ++m) {
    ref.step_rates(eq.rates(0.0));
  }
  const TruthState t = ref.as_truth();
  EXPECT_NEAR(t.lat_rad, 0.0, 1e-15);
  EXPECT_NEAR(t.lon_rad, 10.0 * kDeg + 250.0 / (kA + 3000.0) * 60.0, 1e-15);
  EXPECT_NEAR(t.height_m, 3000.0, 1e-8);
  EXPECT_LT((t.v_enu_mps - Eigen::Vector3d(250.0, 0.0, 0.0)).norm(), 1e-10);
  EXPECT_NEAR(t.heading_rad, 90.0 * kDeg, 1e-14);
  EXPECT_NEAR(t.pitch_rad, 0.0, 1e-14);
  EXPECT_NEAR(t.roll_rad, 0.0, 1e-14);
}

// At 1 kHz the equator flight is at the rounding floor; long steps expose the truncation of the
// translational integration: halving tau must divide the error by about 2^4.
TEST(ReferenceEquatorFlight, FourthOrderInTheStep) {
  const Motion eq = equator_flight(3000.0, 250.0, 10.0 * kDeg);
  double previous = 0.0;
  for (double tau : {40.0, 20.0, 10.0, 5.0}) {
    const Errors e = run(eq, Input::rates, tau, std::lround(600.0 / tau), 1);
    std::printf("equator 10 min, tau %4.0f s: position %.3e m", tau, e.position_m);
    if (previous > 0.0) {
      std::printf(", ratio %.2f", previous / e.position_m);
      EXPECT_GT(previous / e.position_m, 14.0) << "tau " << tau;
    }
    std::printf("\n");
    previous = e.position_m;
  }
}

// Constant rate 1 rad/s relative to the Earth about a tilted body axis, in place, 60 s at 1 kHz.
TEST(ReferenceRotationInPlace, OneRadianPerSecondSixtySeconds) {
  const Motion rot = rotation_in_place(45.0 * kDeg, -70.0 * kDeg, 500.0, {0.3, 1.0, -0.2}, 1.0);
  for (Input input : {Input::rates, Input::increments}) {
    const Errors e = run(rot, input, 1e-3, 60000, 1000, 5);
    print(input == Input::rates ? "rotation 60 s, rates" : "rotation 60 s, increments", e);
    EXPECT_LT(e.position_m, 1e-9);
    EXPECT_LT(e.velocity_mps, 1e-10);
    EXPECT_LT(e.attitude_rad, 1e-12);
  }
}

TEST(ReferenceConing, ClosedFormIsConsistent) {
  const Coning c{1.0 * kDeg, 2.0 * kPi * 10.0};
  for (double t : {0.0, 0.0123, 0.31, 7.7}) {
    // omega = 2 (q* dq/dt)_v, by a central difference.
    const double h = 1e-6;
    const Eigen::Quaterniond qt = c.q(t);
    const Eigen::Quaterniond dq(
        Eigen::Vector4d((c.q(t + h).coeffs() - c.q(t - h).coeffs()) / (2.0 * h)));
    const Eigen::Vector3d omega = 2.0 * (qt.conjugate() * dq).vec();
    EXPECT_LT((omega - c.omega(t)).norm(), 1e-7) << "t " << t;
    const BodyIncrements inc = increments_by_quadrature(
        [&c](double x) {
          return BodySignals{c.omega(x), Eigen::Vector3d::Zero()};
        },
        t, 1e-3);
    EXPECT_LT((inc.dtheta_b_rad - c.dtheta(t, 1e-3)).norm(), 1e-16) << "t " << t;
  }
}

// 1 deg half-cone angle at 10 Hz, 60 s at 1 kHz, with primed history (docs/reference-formulas.md):
// the uncompensated drift is 60000 x 2 sin^2(a/2)(W T - sin W T) = 3.78e-4 rad.
TEST(ReferenceConing, OneDegreeTenHertzSixtySeconds) {
  const Coning c{1.0 * kDeg, 2.0 * kPi * 10.0};
  const double tau = 1e-3;
  const double uncompensated = 60000.0 * c.uncompensated_drift_per_step(tau);
  // Residual of the kernel's best increment form (one sample plus previous), a^2 W (WT)^4 / 60.
  const double wt = c.frequency_radps * tau;
  const double one_plus_previous =
      60.0 * c.half_angle * c.half_angle * c.frequency_radps * wt * wt * wt * wt / 60.0;
  const double incr = run(c.motion(), Input::increments, tau, 60000, 1000, 5).attitude_rad;
  const double incr_unprimed = run(c.motion(), Input::increments, tau, 60000, 1000).attitude_rad;
  const double rates = run(c.motion(), Input::rates, tau, 60000, 1000, 5).attitude_rad;
  std::printf("coning 60 s: uncompensated %.3e rad, one-plus-previous theory %.3e rad\n",
              uncompensated, one_plus_previous);
  std::printf("  increments %.3e rad (%.0fx), unprimed %.3e rad; rates %.3e rad (%.0fx)\n", incr,
              uncompensated / incr, incr_unprimed, rates, uncompensated / rates);
  EXPECT_GT(uncompensated, 3.7e-4);
  EXPECT_LT(uncompensated, 3.8e-4);
  EXPECT_LT(incr, uncompensated / 1e5);
  EXPECT_LT(incr, one_plus_previous / 100.0);
  EXPECT_LT(incr_unprimed, uncompensated / 1e4);
  EXPECT_LT(rates, uncompensated / 1e5);
}

// Without primed samples the first rate step holds the newest sample over the whole step: a
// one-off attitude error of |d omega/dt| tau^2 / 2 = W^2 sin(a) tau^2 / 2 for coning.
TEST(ReferenceConing, UnprimedRateStartUpCostsOneFirstOrderStep) {
  const Coning c{1.0 * kDeg, 2.0 * kPi * 10.0};
  const double tau = 1e-3;
  const double expected =
      c.frequency_radps * c.frequency_radps * std::sin(c.half_angle) * tau * tau / 2.0;
  const double e = run(c.motion(), Input::rates, tau, 60000, 1000).attitude_rad;
  std::printf("coning 60 s, rates without priming: %.3e rad (first step |omega'| tau^2/2 = %.3e)\n",
              e, expected);
  EXPECT_NEAR(e, expected, 0.02 * expected);
}

// Doubling tau on coning: the error grows by about 2^6, beyond the guaranteed fourth order: for
// this small oscillation the error of the five-sample fit dominates the omitted Magnus term.
TEST(ReferenceConing, ErrorOrderInTheStep) {
  const Coning c{1.0 * kDeg, 2.0 * kPi * 10.0};
  for (Input input : {Input::rates, Input::increments}) {
    const double e1 = run(c.motion(), input, 1e-3, 60000, 1000, 5).attitude_rad;
    const double e2 = run(c.motion(), input, 2e-3, 30000, 500, 5).attitude_rad;
    std::printf("coning 60 s, %s: tau 1 ms %.3e rad, 2 ms %.3e rad, ratio %.1f\n",
                input == Input::rates ? "rates" : "increments", e1, e2, e2 / e1);
    EXPECT_GT(e2 / e1, 32.0);
  }
}

// Sculling: roll oscillation 0.5 deg and vertical oscillation 5 mm, in phase, at 10 Hz; 60 s at
// 1 kHz. The uncompensated sculling error (docs/reference-formulas.md) is
// 1/2 A_e A_p W (W T - sin W T) / T = 5.7e-5 m/s^2, 3.4e-3 m/s in 60 s.
TEST(ReferenceSculling, HalfDegreeFiveMillimetresTenHertz) {
  const double ae = 0.5 * kDeg;
  const double ap = 0.005;
  const double w = 2.0 * kPi * 10.0;
  const double tau = 1e-3;
  const double uncompensated = 60.0 * 0.5 * ae * ap * w * (w * tau - std::sin(w * tau)) / tau;
  const Motion sc = sculling(30.0 * kDeg, 100.0 * kDeg, 2000.0, ae, ap, w);
  const Errors rates = run(sc, Input::rates, tau, 60000, 100, 5);
  const Errors incr = run(sc, Input::increments, tau, 60000, 100, 5);
  const Errors rates2 = run(sc, Input::rates, 2.0 * tau, 30000, 50, 5);
  const Errors incr2 = run(sc, Input::increments, 2.0 * tau, 30000, 50, 5);
  std::printf("sculling 60 s: uncompensated velocity error %.3e m/s\n", uncompensated);
  print("  rates, 1 ms", rates);
  print("  rates, 2 ms", rates2);
  print("  increments, 1 ms", incr);
  print("  increments, 2 ms", incr2);
  EXPECT_LT(rates.velocity_mps, uncompensated / 1e4);
  EXPECT_LT(incr.velocity_mps, uncompensated / 1e5);
  EXPECT_LT(rates.position_m, 1e-5);
  EXPECT_LT(incr.position_m, 1e-6);
  EXPECT_LT(rates.attitude_rad, 1e-11);
  EXPECT_LT(incr.attitude_rad, 1e-12);
  EXPECT_GT(rates2.velocity_mps / rates.velocity_mps, 16.0);
  EXPECT_GT(incr2.velocity_mps / incr.velocity_mps, 32.0);
}

// A step J = 0.2 rad/s of the body rate about a tilted axis, at a sample time, 10 s at 1 kHz.
// Increments hold the exact integral over every step, so only the shape of the fitted motion in
// the few steps after the jump is wrong (a small sculling-like error). Rate samples cannot tell
// where between two samples the rate changed: the sample at the jump (its right limit) enters the
// fit as if the rate had been changing over the step before, a one-off attitude error J tau / 2.
TEST(ReferenceRateStep, IncrementsStayNearlyExactAcrossARateStep) {
  const double tau = 1e-3;
  const double jump = 0.2;
  const Motion m =
      rotation_starting_at(0.5, 45.0 * kDeg, -70.0 * kDeg, 500.0, {0.3, 1.0, -0.2}, jump);
  const Errors incr = run(m, Input::increments, tau, 10000, 10, 5);
  const Errors rates = run(m, Input::rates, tau, 10000, 10, 5);
  print("rate step 10 s, increments", incr);
  print("rate step 10 s, rates", rates);
  EXPECT_LT(incr.attitude_rad, 1e-12);
  EXPECT_LT(incr.velocity_mps, 2e-7);
  EXPECT_LT(incr.position_m, 2e-6);
  EXPECT_NEAR(rates.attitude_rad, 0.5 * jump * tau, 0.02 * 0.5 * jump * tau);
}

}  // namespace
