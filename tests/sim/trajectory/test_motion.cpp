// Motion semantics: the pole, joins, coning, and what each segment kind does to the carrier.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sins_sim/trajectory.hpp"
#include "trajectory_test_support.hpp"

namespace sins::sim {
namespace {

using test::kDeg;
using test::max_abs;

double wrap_pi(double a) {
  return std::remainder(a, 2.0 * test::kPi);
}

// Level flight due north from 89.95 deg N across the pole: the ground track stays in the
// meridian plane of lon 40 / -140 deg, height and speed stay constant, every output is finite,
// and after the pole the carrier flies due south on the opposite meridian.
TEST(TrajectoryMotion, HoldAcrossTheNorthPole) {
  const double lon0 = 40.0 * kDeg;
  const StartState s = test::start_state(89.95, 40.0, 5000.0, 0.0, 250.0);
  const Trajectory traj(s, {test::hold(200.0)}, 200.0);
  const Eigen::Vector3d plane_normal(-std::sin(lon0), std::cos(lon0), 0.0);
  double worst_plane = 0.0;
  double worst_height = 0.0;
  double worst_speed = 0.0;
  double t_pole = 0.0;
  double max_lat = -1.0;
  for (double t = 0.0; t <= 200.0; t += 0.05) {
    const TruthState x = traj.truth(t);
    const BodySignals sig = traj.signals(t);
    ASSERT_TRUE(x.p_e_m.allFinite() && x.c_be.allFinite() && x.v_enu_mps.allFinite()) << t;
    ASSERT_TRUE(std::isfinite(x.lat_rad) && std::isfinite(x.lon_rad) &&
                std::isfinite(x.heading_rad))
        << t;
    ASSERT_TRUE(sig.omega_ib_b_radps.allFinite() && sig.f_b_mps2.allFinite()) << t;
    const Eigen::Vector3d footpoint = test::ecef_from_geodetic(x.lat_rad, x.lon_rad, 0.0);
    worst_plane = std::max(worst_plane, std::abs(plane_normal.dot(footpoint)));
    worst_height = std::max(worst_height, std::abs(x.height_m - 5000.0));
    worst_speed = std::max(worst_speed, std::abs(x.v_enu_mps.norm() - 250.0));
    if (x.lat_rad > max_lat) {
      max_lat = x.lat_rad;
      t_pole = t;
    }
  }
  std::printf(
      "  pole crossing at t = %.2f s: off-plane <= %.1e m, |dh| <= %.1e m, "
      "|dV| <= %.1e m/s\n",
      t_pole, worst_plane, worst_height, worst_speed);
  EXPECT_LE(worst_plane, 1e-6);
  EXPECT_LE(worst_height, 1e-8);
  EXPECT_LE(worst_speed, 1e-10);
  EXPECT_GT(max_lat, 89.9999 * kDeg);
  // Distance to the pole along the meridian ~ 0.05 deg of arc at 5 km: crossing after ~22 s.
  EXPECT_GT(t_pole, 20.0);
  EXPECT_LT(t_pole, 25.0);
  const TruthState after = traj.truth(150.0);
  EXPECT_NEAR(wrap_pi(after.lon_rad - (lon0 - test::kPi)), 0.0, 1e-9);
  EXPECT_NEAR(wrap_pi(after.heading_rad - test::kPi), 0.0, 1e-9);
  EXPECT_LT(after.lat_rad, 89.95 * kDeg);

  // Continuity through the crossing: signals change by no more than their slope allows, and the
  // body rate stays at Earth-plus-transport size (no pole singularity in the attitude).
  for (double t = t_pole - 0.05; t <= t_pole + 0.05; t += 0.001) {
    const BodySignals a = traj.signals(t);
    const BodySignals b = traj.signals(t + 1e-6);
    // Earth rate turning in body axes at the transport rate: ~3e-9 rad/s^2, 3e-15 in 1 us.
    EXPECT_LE(max_abs(a.omega_ib_b_radps - b.omega_ib_b_radps), 1e-14) << t;
    EXPECT_LE(max_abs(a.f_b_mps2 - b.f_b_mps2), 1e-12) << t;
    EXPECT_LE(a.omega_ib_b_radps.norm(), 1.2e-4) << t;
    const TruthState xa = traj.truth(t);
    const TruthState xb = traj.truth(t + 1e-6);
    EXPECT_NEAR((xb.p_e_m - xa.p_e_m).norm(), 250.0 * 1e-6, 5e-9);
  }
}

// An oblique great ellipse that passes about 2 m from the pole: the geographic heading swings
// through 180 deg within a fraction of a second, but the body does not rotate: omega^B stays at
// Earth-plus-transport size and f^B stays continuous.
TEST(TrajectoryMotion, HoldPassingBesideThePoleHasNoSingularity) {
  const StartState s = test::start_state(89.99, 0.0, 1000.0, 0.002, 200.0);
  const Trajectory traj(s, {}, 20.0);
  double worst_rate = 0.0;
  double worst_jump = 0.0;
  double min_colat = 1.0;
  for (double t = 0.0; t < 19.999; t += 0.0005) {
    const BodySignals a = traj.signals(t);
    const BodySignals b = traj.signals(t + 0.0005);
    worst_rate = std::max(worst_rate, a.omega_ib_b_radps.norm());
    worst_jump = std::max(worst_jump, max_abs(a.f_b_mps2 - b.f_b_mps2));
    min_colat = std::min(min_colat, 0.5 * test::kPi - traj.truth(t).lat_rad);
  }
  std::printf("  closest approach %.2f m from the pole: |omega| <= %.2e rad/s\n", min_colat * 6.4e6,
              worst_rate);
  EXPECT_LT(min_colat * 6.36e6, 5.0);
  EXPECT_LE(worst_rate, 1.2e-4);
  EXPECT_LE(worst_jump, 1e-9);
}

// All seven kinds in sequence: position, velocity, attitude, body rate and specific force are
// continuous at every join (checked 10 ns either side).
TEST(TrajectoryMotion, ContinuousAtEveryJoin) {
  const StartState s = test::start_state(40.0, 20.0, 1000.0, 70.0, 160.0, 3.0, 2.0);
  const std::vector<MotionSegment> segments = {test::hold(5.0),
                                               test::turn(12.0, -4.0),
                                               test::climb(8.0, 12.0),
                                               test::accelerate(8.0, -2.5),
                                               test::coning(6.0, 1.5, 8.0),
                                               test::sculling(6.0, 2.0, 0.1, 4.0),
                                               test::wobble(10.0, 3.0, 1.5, 4.0, 2.0, 1.5, 2.5),
                                               test::turn(6.0, 10.0)};
  const Trajectory traj(s, segments, 70.0);
  double t_join = 0.0;
  const double d = 1e-8;
  for (std::size_t i = 0; i + 1 <= segments.size(); ++i) {
    t_join += segments[i].duration_s;
    EXPECT_DOUBLE_EQ(traj.segment_start_s(i) + segments[i].duration_s, t_join);
    const TruthState a = traj.truth(t_join - d);
    const TruthState b = traj.truth(t_join + d);
    const BodySignals sa = traj.signals(t_join - d);
    const BodySignals sb = traj.signals(t_join + d);
    const double speed = test::v_ecef(a).norm();
    EXPECT_LE((b.p_e_m - a.p_e_m).norm(), 2.0 * d * speed * 1.01 + 2e-9) << "join " << i;
    EXPECT_LE(max_abs(test::v_ecef(b) - test::v_ecef(a)), 2.0 * d * 20.0 + 1e-11) << "join " << i;
    EXPECT_LE((b.c_be - a.c_be).cwiseAbs().maxCoeff(), 2.0 * d * 1.0 + 1e-15) << "join " << i;
    EXPECT_LE(max_abs(sb.omega_ib_b_radps - sa.omega_ib_b_radps), 1e-11) << "join " << i;
    EXPECT_LE(max_abs(sb.f_b_mps2 - sa.f_b_mps2), 1e-10) << "join " << i;
  }
  // The bounds are sharp: inside the roll-in of the turn the body rate changes by far more than
  // the join bound in the same 20 ns (roll acceleration ~2 rad/s^2).
  const BodySignals x = traj.signals(5.5);
  const BodySignals y = traj.signals(5.5 + 2e-8);
  EXPECT_GT(max_abs(y.omega_ib_b_radps - x.omega_ib_b_radps), 1e-9);
}

// Classical coning: relative to the base motion (the same flight with a hold in its place),
// omega_B0B^B = omega_IB^B - C_B0B^T omega_IB0^B0 equals the PSINS rate
// [-2W sin^2(a/2), -W sin(a) sin(W tau), W sin(a) cos(W tau)] once the envelope has settled.
TEST(TrajectoryMotion, ConingRateMatchesClassicalConing) {
  const StartState s = test::start_state(30.0, 50.0, 800.0, 135.0, 120.0, 4.0, -2.0);
  const double alpha = 2.0 * kDeg;
  const double omega = 2.0 * test::kPi * 7.0;
  const Trajectory cone(s, {test::hold(2.0), test::coning(12.0, 2.0, 7.0)}, 16.0);
  const Trajectory base(s, {test::hold(2.0), test::hold(12.0)}, 16.0);
  EXPECT_DOUBLE_EQ(cone.transition_s(1), 2.0);
  double worst = 0.0;
  for (double t = 4.0; t <= 12.0; t += 0.0123) {
    const double tau = t - 2.0;
    const TruthState xc = cone.truth(t);
    const TruthState xb = base.truth(t);
    const Eigen::Matrix3d c_b0b = xb.c_be.transpose() * xc.c_be;
    const Eigen::Vector3d rel =
        cone.signals(t).omega_ib_b_radps - c_b0b.transpose() * base.signals(t).omega_ib_b_radps;
    const Eigen::Vector3d psins(-2.0 * omega * std::pow(std::sin(alpha / 2.0), 2),
                                -omega * std::sin(alpha) * std::sin(omega * tau),
                                omega * std::sin(alpha) * std::cos(omega * tau));
    worst = std::max(worst, max_abs(rel - psins));
    // The base body's x axis is the cone axis: the body x axis stays at alpha from it.
    EXPECT_NEAR(std::acos(std::clamp(c_b0b(0, 0), -1.0, 1.0)), alpha, 1e-9);
  }
  std::printf("  coning rate vs PSINS: %.1e rad/s\n", worst);
  EXPECT_LE(worst, 1e-13);
  // Same position as the base: coning is attitude only.
  EXPECT_LE((cone.truth(9.0).p_e_m - base.truth(9.0).p_e_m).norm(), 1e-9);
}

// Sculling and wobble offsets, relative to the base motion: the documented axes and phases.
TEST(TrajectoryMotion, ScullingAndWobbleOffsetsFollowTheirDefinitions) {
  const StartState s = test::start_state(-35.0, 140.0, 600.0, 250.0, 90.0, 1.0, 0.5);
  const Trajectory base(s, {test::hold(1.0), test::hold(20.0)}, 22.0);
  const Trajectory scull(s, {test::hold(1.0), test::sculling(20.0, 1.5, 0.2, 3.0)}, 22.0);
  const Trajectory wob(s, {test::hold(1.0), test::wobble(20.0, 4.0, 2.0, 3.0, 2.0, 1.0, 5.0)},
                       22.0);
  auto rx = [](double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix(); };
  auto ry = [](double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); };
  auto rz = [](double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); };
  for (double t = 4.0; t <= 18.0; t += 0.37) {
    const double tau = t - 1.0;
    const TruthState b = base.truth(t);
    // Sculling: roll about x by 1.5 deg sin(W tau); 0.2 m sin(W tau) along the base body's y.
    const double ws = 2.0 * test::kPi * 3.0 * tau;
    const TruthState x = scull.truth(t);
    EXPECT_LE((b.c_be.transpose() * x.c_be - rx(1.5 * kDeg * std::sin(ws))).cwiseAbs().maxCoeff(),
              1e-14);
    EXPECT_LE((x.p_e_m - b.p_e_m - 0.2 * std::sin(ws) * b.c_be.col(1)).norm(), 2e-9);
    // Wobble: yaw 1, pitch 2, roll 3 deg; 4 m lateral (right), 2 m vertical; period 5 s.
    const double ww = 2.0 * test::kPi / 5.0 * tau;
    const TruthState y = wob.truth(t);
    const Eigen::Matrix3d expected = ry(-1.0 * kDeg * std::sin(ww)) *
                                     rz(2.0 * kDeg * std::cos(ww)) * rx(3.0 * kDeg * std::sin(ww));
    EXPECT_LE((b.c_be.transpose() * y.c_be - expected).cwiseAbs().maxCoeff(), 1e-14);
    // Track axes of the base: up = ellipsoid normal, right = forward x up (level flight, the
    // base body is pitched 1 deg and rolled 0.5 deg, so take them from geodesy, not the body).
    const Eigen::Matrix3d g = test::c_ge(b.lat_rad, b.lon_rad);
    const Eigen::Vector3d up = g.col(2);
    const Eigen::Vector3d forward =
        std::sin(b.heading_rad) * g.col(0) + std::cos(b.heading_rad) * g.col(1);
    const Eigen::Vector3d right = forward.cross(up);
    const Eigen::Vector3d offset = 4.0 * std::sin(ww) * right + 2.0 * std::cos(ww) * up;
    EXPECT_LE((y.p_e_m - b.p_e_m - offset).norm(), 2e-9);
    // Height: the vertical offset plus the rise of a point displaced sideways from the normal,
    // lateral^2 / (2 R).
    const double lateral = 4.0 * std::sin(ww);
    EXPECT_NEAR(y.height_m - b.height_m, 2.0 * std::cos(ww) + lateral * lateral / (2.0 * 6.37e6),
                1e-7);
  }
}

// What the kinds do: start values, a right turn's heading change and bank, a climb's height and
// flight-path angle, an acceleration's speed change (each rate times duration - T).
TEST(TrajectoryMotion, SegmentKindsChangeWhatTheySay) {
  const StartState s = test::start_state(45.0, 7.0, 2000.0, 20.0, 150.0);
  const double g = test::normal_gravity(45.0 * kDeg, 2000.0);
  {
    const Trajectory traj(s, {test::turn(30.0, 3.0)}, 40.0);
    const TruthState x0 = traj.truth(0.0);
    EXPECT_NEAR(x0.heading_rad, 20.0 * kDeg, 1e-13);
    EXPECT_NEAR(x0.v_enu_mps.norm(), 150.0, 1e-11);
    EXPECT_NEAR(x0.lat_rad, 45.0 * kDeg, 1e-15);
    EXPECT_NEAR(x0.height_m, 2000.0, 1e-9);
    // Heading of the velocity equals the body heading (no crab).
    EXPECT_NEAR(std::atan2(x0.v_enu_mps.x(), x0.v_enu_mps.y()), x0.heading_rad, 1e-13);
    const TruthState mid = traj.truth(15.0);
    EXPECT_NEAR(std::atan2(mid.v_enu_mps.x(), mid.v_enu_mps.y()), mid.heading_rad, 1e-12);
    // Bank on the plateau: tan(bank) = V sigma / g (g at the segment start).
    EXPECT_NEAR(mid.roll_rad, std::atan(150.0 * 3.0 * kDeg / g), 2e-6);
    EXPECT_GT(mid.roll_rad, 0.3);  // right turn: right wing down
    // Heading change: 3 deg/s * (30 - 2) s = 84 deg, plus the great-ellipse drift (< 0.05 deg).
    const double change = wrap_pi(traj.truth(40.0).heading_rad - 20.0 * kDeg);
    EXPECT_NEAR(change, 84.0 * kDeg, 0.05 * kDeg);
    EXPECT_NEAR(traj.truth(40.0).roll_rad, 0.0, 1e-15);
  }
  {
    const Trajectory traj(s, {test::climb(20.0, 10.0)}, 25.0);
    EXPECT_NEAR(traj.truth(25.0).height_m, 2000.0 + 10.0 * 18.0, 1e-8);
    EXPECT_NEAR(traj.truth(10.0).pitch_rad, std::atan(10.0 / 150.0), 1e-12);
    EXPECT_NEAR(traj.truth(10.0).v_enu_mps.z(), 10.0, 1e-11);
    EXPECT_NEAR(traj.truth(25.0).pitch_rad, 0.0, 1e-15);
  }
  {
    const Trajectory traj(s, {test::accelerate(20.0, -2.0)}, 25.0);
    EXPECT_NEAR(traj.truth(25.0).v_enu_mps.norm(), 150.0 - 2.0 * 18.0, 1e-10);
    // On the plateau the along-track specific force is the acceleration (level, no pitch).
    EXPECT_NEAR(traj.signals(10.0).f_b_mps2.x(), -2.0, 2e-3);
  }
  {
    // Speed 0 and a turn: the carrier yaws on the spot, no bank.
    const Trajectory traj(test::start_state(10.0, 0.0, 0.0, 0.0, 0.0), {test::turn(10.0, 9.0)},
                          10.0);
    EXPECT_NEAR(wrap_pi(traj.truth(10.0).heading_rad), 9.0 * 8.0 * kDeg, 1e-9);
    EXPECT_NEAR(traj.truth(5.0).roll_rad, 0.0, 1e-15);
    EXPECT_LE((traj.truth(10.0).p_e_m - traj.truth(0.0).p_e_m).norm(), 1e-8);
  }
}

// Past the last segment, and when the trajectory ends inside a segment, the carrier holds /
// stops where the duration says; times outside [0, duration] are refused.
TEST(TrajectoryMotion, DurationAndHoldAfterTheLastSegment) {
  const StartState s = test::start_state(0.0, 0.0, 0.0, 90.0, 100.0);
  const Trajectory traj(s, {test::accelerate(10.0, 1.0)}, 30.0);
  EXPECT_DOUBLE_EQ(traj.duration_s(), 30.0);
  // 1 m/s^2 for 10 s with T = 2 s of blend at each end: +8 m/s.
  EXPECT_NEAR(traj.truth(20.0).v_enu_mps.norm(), 108.0, 1e-10);
  EXPECT_NEAR(traj.truth(30.0).v_enu_mps.norm(), 108.0, 1e-10);
  EXPECT_THROW((void)traj.truth(30.001), TrajectoryError);
  EXPECT_THROW((void)traj.signals(-0.001), TrajectoryError);
  const Trajectory cut(s, {test::accelerate(10.0, 1.0), test::turn(1e6, 1.0)}, 5.0);
  EXPECT_NEAR(cut.truth(5.0).v_enu_mps.norm(), traj.truth(5.0).v_enu_mps.norm(), 1e-12);
}

}  // namespace
}  // namespace sins::sim
