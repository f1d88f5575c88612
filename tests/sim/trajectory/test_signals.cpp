// The exact signals against physics: rest on the Earth, independent numerical differentiation of
// the truth, and strapdown integration of the signals back into the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "sins_sim/trajectory.hpp"
#include "trajectory_test_support.hpp"

namespace sins::sim {
namespace {

using test::max_abs;

const Eigen::Vector3d kEarthRate(0.0, 0.0, test::kU);

// Gravity vector in ECEF at an ECEF point (test-side geodesy: latitude by fixed-point iteration
// phi = atan2(z + e^2 N sin(phi), rho), then the normal-gravity formula along minus the normal).
Eigen::Vector3d gravity_ecef(const Eigen::Vector3d& p) {
  const double rho = std::hypot(p.x(), p.y());
  const double lon = std::atan2(p.y(), p.x());
  double lat = std::atan2(p.z(), rho * (1.0 - test::kE2));
  double h = 0.0;
  for (int i = 0; i < 6; ++i) {  // the error shrinks by ~e^2 per iteration
    const double s = std::sin(lat);
    const double n = test::kA / std::sqrt(1.0 - test::kE2 * s * s);
    h = rho / std::cos(lat) - n;
    lat = std::atan2(p.z(), rho * (1.0 - test::kE2 * n / (n + h)));
  }
  return -test::normal_gravity(lat, h) * test::c_ge(lat, lon).col(2);
}

// At rest at latitude 60 deg, level: omega^B = C_BE^T u and f^B = (0, g, 0): the accelerometers
// feel only the normal-gravity reaction along body up.
TEST(TrajectorySignals, StationaryAtLatitude60) {
  const StartState s = test::start_state(60.0, 25.0, 350.0, 40.0, 0.0);
  const Trajectory traj(s, {}, 100.0);
  const double g = test::normal_gravity(60.0 * test::kDeg, 350.0);
  for (double t : {0.0, 13.7, 100.0}) {
    const TruthState truth = traj.truth(t);
    const BodySignals sig = traj.signals(t);
    const Eigen::Vector3d omega = truth.c_be.transpose() * kEarthRate;
    EXPECT_LE(max_abs(sig.omega_ib_b_radps - omega), 1e-19) << t;
    EXPECT_NEAR(sig.f_b_mps2.x(), 0.0, 2e-15);
    EXPECT_NEAR(sig.f_b_mps2.y(), g, 2e-15);
    EXPECT_NEAR(sig.f_b_mps2.z(), 0.0, 2e-15);
    EXPECT_NEAR(truth.lat_rad, 60.0 * test::kDeg, 1e-15);
    EXPECT_NEAR(truth.heading_rad, 40.0 * test::kDeg, 1e-14);
    EXPECT_NEAR(truth.height_m, 350.0, 1e-9);
  }
  // Earth rate in body axes, level with heading 40 deg: u (cos(phi) cos(psi), sin(phi),
  // -cos(phi) sin(psi)) (forward, up, right).
  const BodySignals sig = traj.signals(50.0);
  const double phi = 60.0 * test::kDeg;
  const double psi = 40.0 * test::kDeg;
  EXPECT_NEAR(sig.omega_ib_b_radps.x(), test::kU * std::cos(phi) * std::cos(psi), 1e-19);
  EXPECT_NEAR(sig.omega_ib_b_radps.y(), test::kU * std::sin(phi), 1e-19);
  EXPECT_NEAR(sig.omega_ib_b_radps.z(), -test::kU * std::cos(phi) * std::sin(psi), 1e-19);
}

// omega^B and f^B against central differences of truth(): omega from the five-point derivative
// of c_be, f from the five-point derivative of the truth velocity (and, more coarsely, from the
// second difference of p_e_m), with the test's own gravity. The tolerance is what the step
// predicts: the truncation estimated by repeating the stencil at twice the step, plus the
// rounding of the differenced quantity divided by the step.
TEST(TrajectorySignals, AgreeWithNumericalDifferentiationOfTruthOnEachKind) {
  const double eps = std::numeric_limits<double>::epsilon();
  for (const test::KindScenario& sc : test::kind_scenarios()) {
    const Trajectory traj(sc.start, sc.segments, sc.duration_s);
    const double t_in = sc.kind_start_s;
    const double t_out = sc.kind_start_s + sc.kind_duration_s;
    double worst_omega = 0.0;
    double worst_f = 0.0;
    double worst_v = 0.0;
    double worst_f_from_p = 0.0;
    for (double t : {0.7, t_in, t_in + 0.9, t_in + 1.7, 13.1, t_out - 1.3, t_out, t_out + 1.5}) {
      const TruthState truth = traj.truth(t);
      const BodySignals sig = traj.signals(t);
      const Eigen::Matrix3d c = truth.c_be;

      // Body rate from the attitude.
      auto omega_num = [&](double h) {
        const Eigen::Matrix3d c_dot =
            test::five_point([&](double x) { return Eigen::Matrix3d(traj.truth(x).c_be); }, t, h);
        return Eigen::Vector3d(test::vee(c.transpose() * c_dot) + c.transpose() * kEarthRate);
      };
      const double hc = 2e-4;
      const Eigen::Vector3d w1 = omega_num(hc);
      const Eigen::Vector3d w2 = omega_num(2.0 * hc);
      const double tol_omega = 3.0 * (max_abs(w2 - w1) / 15.0 + 8.0 * eps / hc);
      const double err_omega = max_abs(w1 - sig.omega_ib_b_radps);
      EXPECT_LE(err_omega, tol_omega) << sc.name << " t = " << t;
      worst_omega = std::max(worst_omega, err_omega);

      // Specific force from the truth velocity: f^E = v' + 2 u x v - g^E.
      auto f_num = [&](double h) {
        const Eigen::Vector3d a =
            test::five_point([&](double x) { return test::v_ecef(traj.truth(x)); }, t, h);
        const Eigen::Vector3d v = test::v_ecef(truth);
        const Eigen::Vector3d f_e = a + 2.0 * kEarthRate.cross(v) - gravity_ecef(truth.p_e_m);
        return Eigen::Vector3d(c.transpose() * f_e);
      };
      const double hv = 2e-4;
      const Eigen::Vector3d f1 = f_num(hv);
      const Eigen::Vector3d f2 = f_num(2.0 * hv);
      const double v_round = 16.0 * eps * std::max(1.0, truth.v_enu_mps.norm());
      const double tol_f = 3.0 * (max_abs(f2 - f1) / 15.0 + 2.0 * v_round / hv) + 1e-12;
      const double err_f = max_abs(f1 - sig.f_b_mps2);
      EXPECT_LE(err_f, tol_f) << sc.name << " t = " << t;
      worst_f = std::max(worst_f, err_f);

      // Velocity from the ECEF position, and specific force from its second difference.
      const double p_round = 8.0 * eps * truth.p_e_m.norm();
      auto p_at = [&](double x) { return Eigen::Vector3d(traj.truth(x).p_e_m); };
      const double hp = 1e-3;
      const Eigen::Vector3d v1 = test::five_point(p_at, t, hp);
      const Eigen::Vector3d v2 = test::five_point(p_at, t, 2.0 * hp);
      const double tol_v = 3.0 * (max_abs(v2 - v1) / 15.0 + 2.0 * p_round / hp);
      const double err_v = max_abs(v1 - test::v_ecef(truth));
      EXPECT_LE(err_v, tol_v) << sc.name << " t = " << t;
      worst_v = std::max(worst_v, err_v);

      auto f_from_p = [&](double h) {
        const Eigen::Vector3d a = test::five_point_second(p_at, t, h);
        const Eigen::Vector3d f_e =
            a + 2.0 * kEarthRate.cross(test::v_ecef(truth)) - gravity_ecef(truth.p_e_m);
        return Eigen::Vector3d(c.transpose() * f_e);
      };
      const double h2 = 0.01;
      const Eigen::Vector3d fp1 = f_from_p(h2);
      const Eigen::Vector3d fp2 = f_from_p(2.0 * h2);
      const double tol_fp = 3.0 * (max_abs(fp2 - fp1) / 15.0 + 6.0 * p_round / (h2 * h2));
      const double err_fp = max_abs(fp1 - sig.f_b_mps2);
      EXPECT_LE(err_fp, tol_fp) << sc.name << " t = " << t;
      worst_f_from_p = std::max(worst_f_from_p, err_fp);
    }
    std::printf(
        "  %-10s |omega - d/dt c_be| <= %.1e rad/s, |f - d/dt v| <= %.1e m/s^2, "
        "|v - d/dt p| <= %.1e m/s, |f - d2/dt2 p| <= %.1e m/s^2\n",
        sc.name, worst_omega, worst_f, worst_v, worst_f_from_p);
  }
}

// The exact angular acceleration against the five-point derivative of the exact body rate, on
// each kind (tolerance from the stencil at twice the step, plus rounding over the step).
TEST(TrajectorySignals, OmegaDotIsTheDerivativeOfOmega) {
  const double eps = std::numeric_limits<double>::epsilon();
  for (const test::KindScenario& sc : test::kind_scenarios()) {
    const Trajectory traj(sc.start, sc.segments, sc.duration_s);
    double worst = 0.0;
    for (double t : {0.7, sc.kind_start_s + 0.9, 13.1, sc.kind_start_s + sc.kind_duration_s - 1.3,
                     sc.kind_start_s + sc.kind_duration_s}) {
      auto w = [&](double x) { return Eigen::Vector3d(traj.signals(x).omega_ib_b_radps); };
      const double h = 2e-4;
      const Eigen::Vector3d d1 = test::five_point(w, t, h);
      const Eigen::Vector3d d2 = test::five_point(w, t, 2.0 * h);
      const double scale = std::max(1e-4, max_abs(w(t)));
      const double tol = 3.0 * (max_abs(d2 - d1) / 15.0 + 8.0 * eps * scale / h);
      const double err = max_abs(traj.omega_dot_ib_b(t) - d1);
      EXPECT_LE(err, tol) << sc.name << " t = " << t;
      worst = std::max(worst, err);
    }
    std::printf("  %-10s |omega_dot - d/dt omega| <= %.1e rad/s^2\n", sc.name, worst);
  }
}

// Strapdown integration of the signals (RK4 on C_BE, v^E and the displacement p^E - p^E(0), with
// exact signals at the stage times), in the test's own mechanisation.
struct State {
  Eigen::Matrix3d c;
  Eigen::Vector3d v;
  Eigen::Vector3d p;  // displacement from the start (keeps the sums free of 6e6 m rounding)
};
State integrate_strapdown(const Trajectory& traj, double step_s) {
  const TruthState t0 = traj.truth(0.0);
  const Eigen::Vector3d p0 = t0.p_e_m;
  auto skew = [](const Eigen::Vector3d& w) {
    Eigen::Matrix3d s;
    s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
    return s;
  };
  // C' = C skew(omega_IB - C^T u), v' = C f - 2 u x v + g(p), p' = v.
  auto rate = [&](const State& x, const BodySignals& s) {
    State d;
    d.c = x.c * skew(s.omega_ib_b_radps - x.c.transpose() * kEarthRate);
    d.v = x.c * s.f_b_mps2 - 2.0 * kEarthRate.cross(x.v) + gravity_ecef(p0 + x.p);
    d.p = x.v;
    return d;
  };
  auto add = [](const State& x, const State& d, double h) {
    return State{x.c + h * d.c, x.v + h * d.v, x.p + h * d.p};
  };
  State x{t0.c_be, test::v_ecef(t0), Eigen::Vector3d::Zero()};
  const auto steps = static_cast<long>(std::llround(traj.duration_s() / step_s));
  BodySignals s_begin = traj.signals(0.0);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * step_s;
    const BodySignals s_mid = traj.signals(t + 0.5 * step_s);
    const BodySignals s_end = traj.signals(t + step_s);
    const State k1 = rate(x, s_begin);
    const State k2 = rate(add(x, k1, 0.5 * step_s), s_mid);
    const State k3 = rate(add(x, k2, 0.5 * step_s), s_mid);
    const State k4 = rate(add(x, k3, step_s), s_end);
    x.c += (step_s / 6.0) * (k1.c + 2.0 * k2.c + 2.0 * k3.c + k4.c);
    x.v += (step_s / 6.0) * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    x.p += (step_s / 6.0) * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
    s_begin = s_end;
  }
  return x;
}

// Errors of an integrated state against the truth at the end of the trajectory.
struct StrapdownErrors {
  double attitude_rad;
  double velocity_mps;
  double position_m;
};
StrapdownErrors errors_at_end(const Trajectory& traj, const State& x) {
  const TruthState t0 = traj.truth(0.0);
  const TruthState t1 = traj.truth(traj.duration_s());
  const Eigen::Matrix3d d = t1.c_be.transpose() * x.c;
  return {max_abs(test::vee(d)), max_abs(x.v - test::v_ecef(t1)),
          max_abs(x.p - (t1.p_e_m - t0.p_e_m))};
}

// RK4 at step h and h/2, Richardson-extrapolated (x(h/2) + (x(h/2) - x(h))/15): the integrator's
// O(h^4) error cancels, and what remains measures the signals against the truth.
StrapdownErrors extrapolated_errors(const Trajectory& traj, double step_s, StrapdownErrors* coarse,
                                    StrapdownErrors* fine) {
  const State a = integrate_strapdown(traj, step_s);
  const State b = integrate_strapdown(traj, 0.5 * step_s);
  *coarse = errors_at_end(traj, a);
  *fine = errors_at_end(traj, b);
  const State x{b.c + (b.c - a.c) / 15.0, b.v + (b.v - a.v) / 15.0, b.p + (b.p - a.p) / 15.0};
  return errors_at_end(traj, x);
}

TEST(TrajectorySignals, StrapdownIntegrationReproducesTruthOnAllKinds) {
  const StartState s = test::start_state(52.0, -3.0, 2500.0, 300.0, 180.0, 1.5, -0.5);
  const Trajectory traj(
      s,
      {test::hold(3.0), test::turn(15.0, 5.0), test::climb(10.0, 10.0), test::accelerate(10.0, 2.0),
       test::coning(10.0, 1.0, 5.0), test::sculling(10.0, 1.0, 0.05, 5.0),
       test::wobble(12.0, 2.0, 1.0, 3.0, 2.0, 1.0, 4.0)},
      72.0);
  const StrapdownErrors e = errors_at_end(traj, integrate_strapdown(traj, 5e-4));
  std::printf(
      "  72 s, all kinds, RK4 at 0.5 ms: attitude %.1e rad, velocity %.1e m/s, "
      "position %.1e m\n",
      e.attitude_rad, e.velocity_mps, e.position_m);
  EXPECT_LE(e.attitude_rad, 1e-10);
  EXPECT_LE(e.velocity_mps, 1e-8);
  EXPECT_LE(e.position_m, 1e-7);
}

// Ten minutes of manoeuvring flight (turns, climb, acceleration) at 60 deg N: the signals
// integrated by RK4 (10 ms and 5 ms, extrapolated) land on the truth position to better than
// 1e-9 of the distance flown, and the truth velocity integrated by quadrature lands on the truth
// position.
TEST(TrajectorySignals, TenMinuteFlightIsConsistent) {
  const StartState s = test::start_state(60.0, 30.0, 5000.0, 10.0, 200.0);
  const Trajectory traj(
      s,
      {test::hold(60.0), test::turn(90.0, 2.0), test::climb(60.0, 5.0), test::accelerate(30.0, 1.5),
       test::turn(60.0, -3.0), test::hold(100.0), test::turn(120.0, 1.0)},
      600.0);
  StrapdownErrors coarse{};
  StrapdownErrors fine{};
  const StrapdownErrors e = extrapolated_errors(traj, 0.01, &coarse, &fine);
  const double distance_m = 600.0 * 220.0;
  std::printf(
      "  600 s manoeuvring: RK4 10 ms position error %.1e m, 5 ms %.1e m; extrapolated: "
      "attitude %.1e rad, velocity %.1e m/s, position %.1e m (%.1e of the distance)\n",
      coarse.position_m, fine.position_m, e.attitude_rad, e.velocity_mps, e.position_m,
      e.position_m / distance_m);
  EXPECT_GT(coarse.position_m / fine.position_m, 10.0);  // the integrator is in its h^4 regime
  EXPECT_LE(e.position_m, 1e-9 * distance_m);
  EXPECT_LE(e.attitude_rad, 1e-11);
  EXPECT_LE(e.velocity_mps, 1e-7);

  // Position against the integral of the truth velocity (8-node Gauss on 0.1 s panels, with the
  // classical table rather than the library's rules).
  const double nodes[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                           0.9602898564975363};
  const double weights[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                             0.1012285362903763};
  Eigen::Vector3d path = Eigen::Vector3d::Zero();
  const double panel = 0.1;
  for (int k = 0; k < 6000; ++k) {
    const double mid = (k + 0.5) * panel;
    for (int i = 0; i < 4; ++i) {
      for (double sign : {-1.0, 1.0}) {
        path += 0.5 * panel * weights[i] *
                test::v_ecef(traj.truth(mid + sign * 0.5 * panel * nodes[i]));
      }
    }
  }
  const double gap = max_abs(path - (traj.truth(600.0).p_e_m - traj.truth(0.0).p_e_m));
  std::printf("  600 s: |int v dt - (p(600) - p(0))| = %.1e m\n", gap);
  EXPECT_LE(gap, 1e-6);
}

// signals() cost (reported, not asserted): the trajectory feeds ~3-4 calls per 1 ms sample.
TEST(TrajectorySignals, ReportsEvaluationCost) {
  for (const test::KindScenario& sc : test::kind_scenarios()) {
    const Trajectory traj(sc.start, sc.segments, sc.duration_s);
    const int calls = 20000;
    double checksum = 0.0;
    const auto begin = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) {
      const BodySignals s = traj.signals(sc.kind_start_s + 5.0 + 1e-4 * i);
      checksum += s.f_b_mps2.y();
    }
    const auto end = std::chrono::steady_clock::now();
    const double us = std::chrono::duration<double, std::micro>(end - begin).count() / calls;
    std::printf("  %-10s signals(): %.2f us per call\n", sc.name, us);
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

}  // namespace
}  // namespace sins::sim
