// Gauss-Legendre rules and the quadrature of the exact signals into increments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sins_sim/gauss_legendre.hpp"
#include "sins_sim/trajectory.hpp"
#include "trajectory_test_support.hpp"

namespace sins::sim {
namespace {

using test::coning;
using test::hold;
using test::max_abs;

// The n-point rule integrates x^k exactly for k <= 2n - 1: int_{-1}^{1} x^k = 2/(k+1) (k even).
TEST(TrajectoryGaussLegendre, ExactForPolynomialsUpToDegree2nMinus1) {
  for (int n = 1; n <= 24; ++n) {
    const GaussLegendreRule rule = gauss_legendre_rule(n);
    ASSERT_EQ(rule.nodes.size(), static_cast<std::size_t>(n));
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        sum += rule.weights[i] * std::pow(rule.nodes[i], k);
      }
      const double exact = (k % 2 == 0) ? 2.0 / (k + 1.0) : 0.0;
      EXPECT_NEAR(sum, exact, 2e-15) << "n = " << n << ", k = " << k;
    }
    // Degree 2n is not integrated exactly, and the shortfall is the Gauss remainder
    // E = 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^2) for f = x^(2n) (f^(2n) = (2n)!).
    if (n <= 12) {
      double sum = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        sum += rule.weights[i] * std::pow(rule.nodes[i], 2 * n);
      }
      const double nd = n;
      const double remainder =
          std::exp((2.0 * nd + 1.0) * std::log(2.0) + 4.0 * std::lgamma(nd + 1.0) -
                   std::log(2.0 * nd + 1.0) - 2.0 * std::lgamma(2.0 * nd + 1.0));
      EXPECT_NEAR(2.0 / (2.0 * nd + 1.0) - sum, remainder, 1e-9 * remainder + 2e-15) << n;
    }
  }
}

// Closed forms: n = 2: +-1/sqrt(3), w = 1; n = 3: 0 (w 8/9), +-sqrt(3/5) (w 5/9).
TEST(TrajectoryGaussLegendre, MatchesClosedFormsForTwoAndThreeNodes) {
  const GaussLegendreRule r2 = gauss_legendre_rule(2);
  EXPECT_NEAR(r2.nodes[1], 1.0 / std::sqrt(3.0), 3e-16);
  EXPECT_EQ(r2.nodes[0], -r2.nodes[1]);
  EXPECT_NEAR(r2.weights[0], 1.0, 5e-16);
  const GaussLegendreRule r3 = gauss_legendre_rule(3);
  EXPECT_EQ(r3.nodes[1], 0.0);
  EXPECT_NEAR(r3.nodes[2], std::sqrt(0.6), 3e-16);
  EXPECT_NEAR(r3.weights[1], 8.0 / 9.0, 5e-16);
  EXPECT_NEAR(r3.weights[2], 5.0 / 9.0, 5e-16);
  EXPECT_THROW((void)gauss_legendre_rule(0), std::invalid_argument);
}

// On every motion kind, the default quadrature of each 1 ms sample agrees with twice as many
// nodes within 1e-15 rad and 1e-15 m/s (samples across the joins, the blends and the plateau).
TEST(TrajectoryIncrements, DefaultNodesAgreeWithTwiceAsManyOnEachKind) {
  for (const test::KindScenario& sc : test::kind_scenarios()) {
    const Trajectory traj(sc.start, sc.segments, sc.duration_s);
    double worst_dtheta = 0.0;
    double worst_dv = 0.0;
    int max_nodes = 0;
    const double tau = 1e-3;
    std::vector<double> times;
    for (double t = 0.0; t + tau <= sc.duration_s; t += 0.0371) {
      times.push_back(t);
    }
    for (double t_join : {sc.kind_start_s, sc.kind_start_s + sc.kind_duration_s}) {
      for (int k = -3; k <= 3; ++k) {
        times.push_back(t_join + k * 0.4e-3);
      }
    }
    for (double t0 : times) {
      const double t1 = t0 + tau;
      const int nodes = traj.default_nodes(t0, t1);
      max_nodes = std::max(max_nodes, nodes);
      const BodyIncrements a = traj.increments(t0, t1);
      const BodyIncrements b = traj.increments(t0, t1, 2 * nodes);
      worst_dtheta = std::max(worst_dtheta, max_abs(a.dtheta_b_rad - b.dtheta_b_rad));
      worst_dv = std::max(worst_dv, max_abs(a.dv_b_mps - b.dv_b_mps));
    }
    std::printf("  %-10s default nodes <= %d: |ddtheta| <= %.2e rad, |ddv| <= %.2e m/s\n", sc.name,
                max_nodes, worst_dtheta, worst_dv);
    EXPECT_LE(worst_dtheta, 1e-15) << sc.name;
    EXPECT_LE(worst_dv, 1e-15) << sc.name;
  }
}

// A long interval is split into panels: the increment over 0.5 s of coning equals the sum of its
// 1 ms increments (the two quadratures share no nodes).
TEST(TrajectoryIncrements, LongIntervalUsesPanelsAndAddsUp) {
  const test::KindScenario sc = test::kind_scenarios()[4];  // coning, 5 Hz
  const Trajectory traj(sc.start, sc.segments, sc.duration_s);
  const double t0 = 10.0;
  const BodyIncrements whole = traj.increments(t0, t0 + 0.5);
  Eigen::Vector3d dtheta = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  for (int k = 0; k < 500; ++k) {
    const BodyIncrements part = traj.increments(t0 + k * 1e-3, t0 + (k + 1) * 1e-3);
    dtheta += part.dtheta_b_rad;
    dv += part.dv_b_mps;
  }
  EXPECT_LE(max_abs(whole.dtheta_b_rad - dtheta), 1e-14);
  EXPECT_LE(max_abs(whole.dv_b_mps - dv), 1e-13);
  EXPECT_GT(max_abs(whole.dv_b_mps), 4.0);  // ~0.5 s of gravity: the comparison is not empty
}

// Classical coning on a carrier at rest at the north pole, level: omega_IB^B = C_BE^T u + the
// coning rate, so the increment is the PSINS closed-form coning increment plus the Earth rate
// seen through the cone, integrated here with 64 nodes from truth() attitudes (no signals).
TEST(TrajectoryIncrements, ConingIncrementMatchesPsinsClosedForm) {
  const double alpha = 1.0 * test::kDeg;
  const double omega = 2.0 * test::kPi * 10.0;
  const StartState s = test::start_state(90.0, 0.0, 0.0, 0.0, 0.0);
  const Trajectory traj(s, {hold(1.0), coning(10.0, 1.0, 10.0)}, 11.0);
  const GaussLegendreRule rule = gauss_legendre_rule(64);
  double worst = 0.0;
  for (double t0 : {4.0, 5.0123, 7.777}) {
    const double t1 = t0 + 1e-3;
    const double h = t1 - t0;  // the interval as represented (exact subtraction), not 1e-3
    const double tau = t0 - 1.0;
    // PSINS: dtheta = [-2 W h sin^2(a/2), -2 sin a sin(W h/2) sin W(t+h/2),
    //                  2 sin a sin(W h/2) cos W(t+h/2)].
    const double sa = std::sin(alpha);
    const double half = std::sin(omega * h / 2.0);
    Eigen::Vector3d cone(-2.0 * omega * h * std::pow(std::sin(alpha / 2.0), 2),
                         -2.0 * sa * half * std::sin(omega * (tau + h / 2.0)),
                         2.0 * sa * half * std::cos(omega * (tau + h / 2.0)));
    // Earth rate through the cone: int C_B0B^T C_B0E^T u dt (C from truth, no signals).
    Eigen::Vector3d earth = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double t = t0 + 0.5 * h * (1.0 + rule.nodes[i]);
      earth += 0.5 * h * rule.weights[i] *
               (traj.truth(t).c_be.transpose() * Eigen::Vector3d(0.0, 0.0, test::kU));
    }
    const BodyIncrements inc = traj.increments(t0, t1);
    worst = std::max(worst, max_abs(inc.dtheta_b_rad - (cone + earth)));
  }
  std::printf("  coning increment vs PSINS closed form: %.2e rad\n", worst);
  // Rounding of the closed form itself: sin(W (t + h/2)) at W t ~ 400 rad carries ~ulp(400) =
  // 6e-14 of absolute error, times 2 sin(a) sin(W h/2) ~ 1e-3.
  EXPECT_LE(worst, 2e-16);
}

}  // namespace
}  // namespace sins::sim
