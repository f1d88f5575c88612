// Trajectory: validation, the piece grids, and the evaluation of truth and signals.
// The model is summarised in sins_sim/trajectory.hpp and described in docs/trajectory.md.
#include "sins_sim/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "earth.hpp"
#include "jet.hpp"
#include "sins_sim/gauss_legendre.hpp"

namespace sins::sim {

namespace {

using detail::Jet;
using detail::Mat3;
using detail::Vec3;
using Vec3d = detail::Vec3<double>;
using Mat3d = detail::Mat3<double>;
using J1 = Jet<1>;
using J2 = Jet<2>;

constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kRadPerDeg = kPi / 180.0;

// Input limits (docs/trajectory.md, "Inputs").
constexpr double kMaxBank_deg = 80.0;
constexpr double kMaxTurnRate_dps = 180.0;
constexpr double kMinHeight_m = -10'000.0;
constexpr double kMaxHeight_m = 100'000.0;
constexpr double kMaxAngleAmplitude_deg = 90.0;
constexpr double kTimeSlack_s = 1e-9;

// Grid steps. Planar pieces: theta changes by V/R ~ 3e-5 rad/s, so RK4's local error at 50 ms is
// far below rounding; the envelope is resolved by transition/64. Turns: RK4's local error per step
// is ~(sigma h)^5/120, 2.7e-16 rad at sigma h = 0.002 rad.
constexpr double kPlanarStep_s = 0.05;
constexpr double kTurnStep_s = 0.005;
constexpr double kTurnAnglePerStep_rad = 0.002;
constexpr double kStepsPerTransition = 64.0;
constexpr std::size_t kMaxTurnSteps = 4'000'000;

// Default quadrature: relative error bound and node range per panel.
constexpr double kQuadratureTolerance = 1e-17;
constexpr int kMinDefaultNodes = 3;
constexpr int kMaxDefaultNodes = 16;
constexpr int kCachedRules = 32;
// Effective angular frequency of the envelope (rad/s per 1/T): the 2n-th derivatives of the septic
// smoothstep are below (8/T)^(2n) for every n.
constexpr double kEnvelopeFrequencyPerInvT = 8.0;
// Slowest motion of a hold: transport and Earth rates, below 1e-3 rad/s.
constexpr double kHoldFrequency_radps = 1e-3;

// The kind as written in scenarios.
const char* kind_name(MotionKind kind) {
  switch (kind) {
    case MotionKind::hold:
      return "hold";
    case MotionKind::turn:
      return "turn";
    case MotionKind::climb:
      return "climb";
    case MotionKind::accelerate:
      return "accelerate";
    case MotionKind::coning:
      return "coning";
    case MotionKind::sculling:
      return "sculling";
    case MotionKind::wobble:
      return "wobble";
  }
  return "unknown";
}

// A number for a message: inputs with 10 significant digits, derived values with fewer.
std::string number(double x, int digits = 10) {
  std::ostringstream out;
  out << std::setprecision(digits) << x;
  return out.str();
}

// "<where>: <parameter> = <value>: <what is allowed>".
[[noreturn]] void reject(const std::string& where, const std::string& parameter, double value,
                         const std::string& allowed) {
  throw TrajectoryError(where + ": " + parameter + " = " + number(value) + ": " + allowed);
}

// Checks that reject() with the allowed range or sign.
void require_finite(const std::string& where, const std::string& parameter, double value) {
  if (!std::isfinite(value)) {
    reject(where, parameter, value, "must be a finite number");
  }
}

void require_range(const std::string& where, const std::string& parameter, double value, double low,
                   double high, const std::string& unit) {
  if (!std::isfinite(value) || value < low || value > high) {
    reject(where, parameter, value,
           "must be within [" + number(low) + ", " + number(high) + "] " + unit);
  }
}

void require_positive(const std::string& where, const std::string& parameter, double value,
                      const std::string& unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    reject(where, parameter, value, "must be a finite number > 0 " + unit);
  }
}

// One segment as flown: its kind, times, start values and rates in SI units.
struct Plan {
  MotionKind kind = MotionKind::hold;
  double t_start_s = 0.0;
  double duration_s = 0.0;
  double transition_s = 0.0;
  double speed0_mps = 0.0;
  double height0_m = 0.0;
  double turn_rate_radps = 0.0;
  double climb_rate_mps = 0.0;
  double accel_mps2 = 0.0;
  double bank_gravity_mps2 = 0.0;  // g in tan(bank) = V sigma / g
  double omega_radps = 0.0;        // oscillation angular frequency
  double cone_half_angle_rad = 0.0;
  double scull_angle_rad = 0.0;
  double scull_displacement_m = 0.0;
  double wobble_lateral_m = 0.0;
  double wobble_vertical_m = 0.0;
  double wobble_roll_rad = 0.0;
  double wobble_pitch_rad = 0.0;
  double wobble_yaw_rad = 0.0;
  double quadrature_rate_radps = 0.0;  // fastest motion component, for the default quadrature
};

// A stretch of time flown with one plan: either planar (closed form in the plane angle theta,
// origin n0, g0) or turning (grid of the state n, g).
struct Piece {
  std::size_t plan = 0;
  bool turning = false;
  double t_start_s = 0.0;
  double length_s = 0.0;
  double step_s = 0.0;
  std::size_t steps = 0;
  std::size_t offset = 0;  // first grid value in theta_ or turn_states_
  Vec3d n0;
  Vec3d g0;
};

// --- Profiles of one plan, as functions of tau = t - t_start (double or jet) ---

// Septic smoothstep S(x) = 35x^4 - 84x^5 + 70x^6 - 20x^7: S(0) = 0, S(1) = 1, and its first three
// derivatives vanish at both ends (C3 joins).
template <class J>
J rise(const J& x) {
  const J x2 = x * x;
  return (x2 * x2) * (35.0 + x * (-84.0 + x * (70.0 - 20.0 * x)));
}
// Its integral from 0: 7x^5 - 14x^6 + 10x^7 - 2.5x^8 (= 1/2 at x = 1).
template <class J>
J rise_integral(const J& x) {
  const J x2 = x * x;
  return (x2 * x2 * x) * (7.0 + x * (-14.0 + x * (10.0 - 2.5 * x)));
}

// Envelope E(tau): S(tau/T) on [0, T], 1 on [T, D - T], S((D - tau)/T) on [D - T, D], 0 outside.
template <class J>
J envelope(const Plan& plan, const J& tau) {
  const double t = detail::value(tau);
  const double big_t = plan.transition_s;
  const double d = plan.duration_s;
  if (t <= 0.0 || t >= d) {
    return J(0.0);
  }
  if (t < big_t) {
    return rise(tau * (1.0 / big_t));
  }
  if (t <= d - big_t) {
    return J(1.0);
  }
  return rise((d - tau) * (1.0 / big_t));
}

// Integral of E from 0 to tau: T I(tau/T); tau - T/2 on the plateau; D - T - T I((D - tau)/T).
template <class J>
J envelope_integral(const Plan& plan, const J& tau) {
  const double t = detail::value(tau);
  const double big_t = plan.transition_s;
  const double d = plan.duration_s;
  if (t <= 0.0) {
    return J(0.0);
  }
  if (t < big_t) {
    return big_t * rise_integral(tau * (1.0 / big_t));
  }
  if (t <= d - big_t) {
    return tau - 0.5 * big_t;
  }
  if (t < d) {
    return (d - big_t) - big_t * rise_integral((d - tau) * (1.0 / big_t));
  }
  return J(d - big_t);
}

// Horizontal speed V(tau): V0 + accel * int E.
template <class J>
J speed_mps(const Plan& plan, const J& tau) {
  if (plan.kind == MotionKind::accelerate) {
    return plan.speed0_mps + plan.accel_mps2 * envelope_integral(plan, tau);
  }
  return J(plan.speed0_mps);
}

// Height h(tau): h0 + rate * int E.
template <class J>
J height_m(const Plan& plan, const J& tau) {
  if (plan.kind == MotionKind::climb) {
    return plan.height0_m + plan.climb_rate_mps * envelope_integral(plan, tau);
  }
  return J(plan.height0_m);
}

// Turn rate sigma(tau) = rate * E, positive to the right.
template <class J>
J turn_rate_radps(const Plan& plan, const J& tau) {
  if (plan.kind == MotionKind::turn) {
    return plan.turn_rate_radps * envelope(plan, tau);
  }
  return J(0.0);
}

// Coordinated-turn bank: tan(bank) = V sigma / g (V is constant in a turn).
template <class J>
J bank_rad(const Plan& plan, const J& tau) {
  using std::atan;
  if (plan.kind == MotionKind::turn) {
    return atan(turn_rate_radps(plan, tau) * (plan.speed0_mps / plan.bank_gravity_mps2));
  }
  return J(0.0);
}

// Flight-path angle of a climb, atan(h'/V) (V is constant in a climb); zero when V = 0.
template <class J>
J flight_path_rad(const Plan& plan, const J& tau) {
  using std::atan;
  if (plan.kind == MotionKind::climb && plan.speed0_mps > 0.0) {
    return atan(envelope(plan, tau) * (plan.climb_rate_mps / plan.speed0_mps));
  }
  return J(0.0);
}

// Classical coning about body x (PSINS convention), C_B0B from the quaternion
// q = [cos(a/2), 0, sin(a/2) cos(W tau), sin(a/2) sin(W tau)] with a = half_angle E(tau):
// the body-to-reference DCM of q (q' = q (x) omega/2, omega in body axes).
template <class J>
Mat3<J> coning_rotation(const Plan& plan, const J& tau, const J& phase) {
  J sh;
  J ch;
  detail::sincos((0.5 * plan.cone_half_angle_rad) * envelope(plan, tau), &sh, &ch);
  J sw;
  J cw;
  detail::sincos(phase, &sw, &cw);
  const J q0 = ch;
  const J q2 = sh * cw;
  const J q3 = sh * sw;
  const J q00 = q0 * q0;
  const J q22 = q2 * q2;
  const J q33 = q3 * q3;
  Mat3<J> r;
  r.m[0][0] = q00 - q22 - q33;
  r.m[0][1] = -2.0 * (q0 * q3);
  r.m[0][2] = 2.0 * (q0 * q2);
  r.m[1][0] = 2.0 * (q0 * q3);
  r.m[1][1] = q00 + q22 - q33;
  r.m[1][2] = 2.0 * (q2 * q3);
  r.m[2][0] = -2.0 * (q0 * q2);
  r.m[2][1] = 2.0 * (q2 * q3);
  r.m[2][2] = q00 - q22 + q33;
  return r;
}

// A constant vector as jets.
template <class J>
Vec3<J> lift(const Vec3d& v) {
  return {J(v.x), J(v.y), J(v.z)};
}

// --- Base-motion right-hand sides ---

// Planar piece: n = cos(theta) n0 + sin(theta) g0, g = cos(theta) g0 - sin(theta) n0, and
// theta' = V / |A_h g| (the horizontal speed is V).
template <class J>
J plane_rate(const Plan& plan, const Piece& piece, const J& theta, const J& tau) {
  J s;
  J c;
  detail::sincos(theta, &s, &c);
  const Vec3<J> n0 = lift<J>(piece.n0);
  const Vec3<J> g0 = lift<J>(piece.g0);
  const Vec3<J> n = c * n0 + s * g0;
  const Vec3<J> g = c * g0 - s * n0;
  return speed_mps(plan, tau) / detail::norm(detail::horizontal_metric(n, height_m(plan, tau), g));
}

// Turning piece: n' = thetadot g, g' = sigma_g (g x n) - thetadot n, thetadot = V / |A_h g|.
// (n, g) stays orthonormal along the exact flow: (n.n)' = 0, (g.g)' = 0, (n.g)' = 0.
//
// The turn rate sigma is that of the physical forward direction d = A_h g / |A_h g| about the
// vertical. Turning g by dg = sigma_g (g x n) dt turns d by (A_h (g x n) . (d x n)) / |A_h g|
// sigma_g dt, and in the tangent plane J^T A J = det(A) A^-1 (J the quarter turn, A symmetric)
// makes that factor det(A_h) / |A_h g|^2 with det(A_h) = (M + h)(N + h). Hence
//   sigma_g = sigma |A_h g|^2 / ((M + h)(N + h)).
template <class J>
void turn_rhs(const Plan& plan, const Vec3<J>& n, const Vec3<J>& g, const J& tau, Vec3<J>* dn,
              Vec3<J>* dg) {
  using std::sqrt;
  const J h = height_m(plan, tau);
  const Vec3<J> ag = detail::horizontal_metric(n, h, g);
  const J ag2 = detail::dot(ag, ag);
  const J theta_dot = speed_mps(plan, tau) / sqrt(ag2);
  const J inv_w = 1.0 / sqrt(1.0 - detail::kE2 * (n.z * n.z));
  const J prime_vertical = detail::kSemiMajorAxis_m * inv_w;
  const J meridian = (detail::kSemiMajorAxis_m * detail::kOneMinusE2) * (inv_w * inv_w * inv_w);
  const J sigma_g = turn_rate_radps(plan, tau) * (ag2 / ((meridian + h) * (prime_vertical + h)));
  *dn = theta_dot * g;
  *dg = sigma_g * detail::cross(g, n) - theta_dot * n;
}

// One classical RK4 step of theta from tau over s.
double plane_rk4(const Plan& plan, const Piece& piece, double theta, double tau, double s) {
  const double k1 = plane_rate(plan, piece, theta, tau);
  const double k2 = plane_rate(plan, piece, theta + 0.5 * s * k1, tau + 0.5 * s);
  const double k3 = plane_rate(plan, piece, theta + 0.5 * s * k2, tau + 0.5 * s);
  const double k4 = plane_rate(plan, piece, theta + s * k3, tau + s);
  return theta + (s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Gram-Schmidt: n unit, g unit and orthogonal to n.
void orthonormalize(Vec3d* n, Vec3d* g) {
  *n = detail::normalized(*n);
  *g = detail::normalized(*g - detail::dot(*g, *n) * *n);
}

// One classical RK4 step of (n, g) from tau over s, then orthonormalisation (part of the
// definition of the turning state, applied identically on the grid and in every sub-step).
void turn_rk4(const Plan& plan, Vec3d* n, Vec3d* g, double tau, double s) {
  Vec3d dn1;
  Vec3d dg1;
  turn_rhs(plan, *n, *g, tau, &dn1, &dg1);
  Vec3d dn2;
  Vec3d dg2;
  turn_rhs(plan, *n + (0.5 * s) * dn1, *g + (0.5 * s) * dg1, tau + 0.5 * s, &dn2, &dg2);
  Vec3d dn3;
  Vec3d dg3;
  turn_rhs(plan, *n + (0.5 * s) * dn2, *g + (0.5 * s) * dg2, tau + 0.5 * s, &dn3, &dg3);
  Vec3d dn4;
  Vec3d dg4;
  turn_rhs(plan, *n + s * dn3, *g + s * dg3, tau + s, &dn4, &dg4);
  *n = *n + (s / 6.0) * (dn1 + 2.0 * dn2 + 2.0 * dn3 + dn4);
  *g = *g + (s / 6.0) * (dg1 + 2.0 * dg2 + 2.0 * dg3 + dg4);
  orthonormalize(n, g);
}

// Vectors of jets from their Taylor coefficients.
Vec3<J2> jet_vec(const Vec3d& c0, const Vec3d& c1, const Vec3d& c2) {
  Vec3<J2> r;
  r.x.c = {c0.x, c1.x, c2.x};
  r.y.c = {c0.y, c1.y, c2.y};
  r.z.c = {c0.z, c1.z, c2.z};
  return r;
}
Vec3<J1> jet_vec(const Vec3d& c0, const Vec3d& c1) {
  Vec3<J1> r;
  r.x.c = {c0.x, c1.x};
  r.y.c = {c0.y, c1.y};
  r.z.c = {c0.z, c1.z};
  return r;
}

// To the shared Eigen types.
Eigen::Vector3d to_eigen(const Vec3d& v) {
  return {v.x, v.y, v.z};
}
Eigen::Matrix3d to_eigen(const Mat3d& a) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r(i, j) = a.m[i][j];
    }
  }
  return r;
}

// Error-free transformations (Knuth's two-sum, fma two-product): a + b = s + e, a b = p + e.
void two_sum(double a, double b, double* s, double* e) {
  *s = a + b;
  const double bb = *s - a;
  *e = (a - (*s - bb)) + (b - bb);
}
void two_prod(double a, double b, double* p, double* e) {
  *p = a * b;
  *e = std::fma(a, b, -*p);
}

// The oscillation phase W tau reduced to [-pi, pi], from tau = tau_hi + tau_lo, in double-double
// before the final rounding. Without it the phase of a 10 Hz oscillation at tau = 600 s (3770 rad)
// carries ulp(3770) = 4.5e-13 rad of rounding, i.e. a time jitter of 7e-15 s, which shows in the
// specific force of a strong sculling motion at 1e-11 m/s^2.
double reduced_phase(double omega_radps, double tau_hi, double tau_lo) {
  constexpr double kTwoPiHi = 6.283185307179586232;    // 2 pi rounded to double
  constexpr double kTwoPiLo = 2.4492935982947064e-16;  // 2 pi - kTwoPiHi
  double p_hi = 0.0;
  double p_lo = 0.0;
  two_prod(omega_radps, tau_hi, &p_hi, &p_lo);
  p_lo += omega_radps * tau_lo;
  const double k = std::nearbyint(p_hi / kTwoPiHi);
  double q_hi = 0.0;
  double q_lo = 0.0;
  two_prod(k, kTwoPiHi, &q_hi, &q_lo);
  return (p_hi - q_hi) + ((p_lo - q_lo) - k * kTwoPiLo);
}

// Position, velocity and acceleration relative to E (ECEF axes), the attitude and its rate, and
// the geodetic normal and height of the position.
struct Kinematics {
  Vec3d p_m;
  Vec3d v_mps;
  Vec3d a_mps2;
  Mat3d c_be;
  Mat3d c_be_dot;
  Mat3d c_be_ddot;
  Vec3d n_geo;
  double h_geo_m = 0.0;
};

// Gauss-Legendre error bound for e^{i W t} over an interval of length L (x = W L), relative to
// L: (n!)^4 x^{2n} / ((2n + 1) ((2n)!)^3) (the classical remainder with f^(2n) = W^(2n)). The
// largest x that meets the tolerance with n nodes.
double quadrature_reach(int nodes) {
  const double n = static_cast<double>(nodes);
  const double log_bound = std::log(kQuadratureTolerance) + std::log(2.0 * n + 1.0) +
                           3.0 * std::lgamma(2.0 * n + 1.0) - 4.0 * std::lgamma(n + 1.0);
  return std::exp(log_bound / (2.0 * n));
}

}  // namespace

struct Trajectory::Impl {
  double duration_s = 0.0;
  double pitch0_rad = 0.0;
  double roll0_rad = 0.0;
  std::size_t segment_count = 0;  // input segments; plans beyond them are the final hold
  std::vector<Plan> plans;        // one per input segment, then the final hold if any
  std::vector<Piece> pieces;      // the flown part of the plans, in time order
  std::vector<double> piece_starts_s;
  std::vector<double> knots_s;  // joins and blend ends: where higher derivatives of signals jump
  std::vector<double> theta;    // planar grids
  std::vector<std::array<double, 6>> turn_states;  // turning grids (n, g)
  std::vector<GaussLegendreRule> rules;            // rules[n] for n = 1..kCachedRules
  std::array<double, kMaxDefaultNodes + 1> reach{};

  // At the time t_s + dt_s, carried without rounding the sum (dt_s is a small offset).
  [[nodiscard]] Kinematics evaluate(double t_s, double dt_s) const;
  [[nodiscard]] const Piece& locate(double t_s) const;
  void build_piece(std::size_t plan_index, double length_s, Vec3d* n, Vec3d* g);
  void quadrature_plan(double t0_s, double t1_s, int* panels, int* nodes) const;
  [[nodiscard]] BodyIncrements integrate(double t0_s, double t1_s,
                                         const GaussLegendreRule& rule) const;
  [[nodiscard]] BodyIncrements integrate_pieces(double t0_s, double t1_s,
                                                const GaussLegendreRule& rule) const;
  [[nodiscard]] BodySignals signals(double t_s, double dt_s) const;
};

// Flies plan_index for length_s from the state (n, g): chooses the grid step (kPlanarStep_s,
// transition/64, and for turns kTurnStep_s and kTurnAnglePerStep_rad / |rate|), integrates the
// grid with RK4, appends the piece and returns the end state in (n, g).
void Trajectory::Impl::build_piece(std::size_t plan_index, double length_s, Vec3d* n, Vec3d* g) {
  const Plan& plan = plans[plan_index];
  Piece piece;
  piece.plan = plan_index;
  piece.turning = plan.kind == MotionKind::turn;
  piece.t_start_s = plan.t_start_s;
  piece.length_s = length_s;
  orthonormalize(n, g);
  piece.n0 = *n;
  piece.g0 = *g;
  double max_step = kPlanarStep_s;
  if (plan.kind != MotionKind::hold) {
    max_step = std::min(max_step, plan.transition_s / kStepsPerTransition);
  }
  if (piece.turning) {
    max_step = std::min(max_step, kTurnStep_s);
    if (plan.turn_rate_radps != 0.0) {
      max_step = std::min(max_step, kTurnAnglePerStep_rad / std::abs(plan.turn_rate_radps));
    }
  }
  piece.steps = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length_s / max_step)));
  piece.step_s = length_s / static_cast<double>(piece.steps);
  if (piece.turning) {
    piece.offset = turn_states.size();
    Vec3d nk = *n;
    Vec3d gk = *g;
    turn_states.push_back({nk.x, nk.y, nk.z, gk.x, gk.y, gk.z});
    for (std::size_t k = 0; k < piece.steps; ++k) {
      turn_rk4(plan, &nk, &gk, static_cast<double>(k) * piece.step_s, piece.step_s);
      turn_states.push_back({nk.x, nk.y, nk.z, gk.x, gk.y, gk.z});
    }
    *n = nk;
    *g = gk;
  } else {
    piece.offset = theta.size();
    double theta_k = 0.0;
    theta.push_back(theta_k);
    for (std::size_t k = 0; k < piece.steps; ++k) {
      theta_k =
          plane_rk4(plan, piece, theta_k, static_cast<double>(k) * piece.step_s, piece.step_s);
      theta.push_back(theta_k);
    }
    const double c = std::cos(theta_k);
    const double s = std::sin(theta_k);
    *n = c * piece.n0 + s * piece.g0;
    *g = c * piece.g0 - s * piece.n0;
  }
  pieces.push_back(piece);
  piece_starts_s.push_back(piece.t_start_s);
}

// The piece flying at t (the last piece starting at or before t); t must lie in [0, duration]
// up to kTimeSlack_s.
const Piece& Trajectory::Impl::locate(double t_s) const {
  if (!(t_s >= -kTimeSlack_s && t_s <= duration_s + kTimeSlack_s)) {
    throw TrajectoryError("trajectory: t_s = " + number(t_s) + " s is outside the trajectory [0, " +
                          number(duration_s) + "] s");
  }
  const auto it = std::upper_bound(piece_starts_s.begin(), piece_starts_s.end(), t_s);
  const auto index = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, static_cast<std::ptrdiff_t>(it - piece_starts_s.begin()) - 1));
  return pieces[index];
}

// The kinematics at t = t_s + dt_s: the base state by one RK4 sub-step from the grid point
// before t, its Taylor jets from the ODE, then (all in Jet<2>) the track frame, the base body
// C_B0E = C_TE R_pitch R_roll, the oscillation offsets, p = r0(n) + h n (+ offset), and the
// geodetic point of p (exact from the base when there is no offset).
Kinematics Trajectory::Impl::evaluate(double t_s, double dt_s) const {
  const Piece& piece = locate(t_s + dt_s);
  const Plan& plan = plans[piece.plan];
  // tau = t - t_start exactly as tau_hi + tau_lo (the difference of two doubles is exact in
  // double-double); rel = tau rounded, for everything but the oscillation phase.
  double tau_hi = 0.0;
  double tau_lo = 0.0;
  two_sum(t_s, -piece.t_start_s, &tau_hi, &tau_lo);
  double tau_mid = 0.0;
  double tau_lo2 = 0.0;
  two_sum(tau_hi, dt_s, &tau_mid, &tau_lo2);
  tau_hi = tau_mid;
  tau_lo += tau_lo2;
  const double rel = tau_hi + tau_lo;  // tau: the piece starts with its plan
  std::size_t k = 0;
  if (rel > 0.0) {
    k = std::min(piece.steps - 1, static_cast<std::size_t>(rel / piece.step_s));
  }
  const double tau_k = static_cast<double>(k) * piece.step_s;
  const double s = rel - tau_k;

  // State and its first two time derivatives (Taylor coefficients) from the ODE.
  Vec3<J2> n;
  Vec3<J2> g;
  if (!piece.turning) {
    const double th0 = plane_rk4(plan, piece, theta[piece.offset + k], tau_k, s);
    const double th1 = plane_rate(plan, piece, th0, rel);
    J1 th_jet;
    th_jet.c = {th0, th1};
    const J1 rate_jet = plane_rate(plan, piece, th_jet, J1::variable(rel));
    J2 th;
    th.c = {th0, th1, 0.5 * rate_jet.c[1]};
    J2 sn;
    J2 cs;
    detail::sincos(th, &sn, &cs);
    const Vec3<J2> n0 = lift<J2>(piece.n0);
    const Vec3<J2> g0 = lift<J2>(piece.g0);
    n = cs * n0 + sn * g0;
    g = cs * g0 - sn * n0;
  } else {
    const std::array<double, 6>& x = turn_states[piece.offset + k];
    Vec3d n0{x[0], x[1], x[2]};
    Vec3d g0{x[3], x[4], x[5]};
    turn_rk4(plan, &n0, &g0, tau_k, s);
    Vec3d dn;
    Vec3d dg;
    turn_rhs(plan, n0, g0, rel, &dn, &dg);
    Vec3<J1> dn_jet;
    Vec3<J1> dg_jet;
    turn_rhs(plan, jet_vec(n0, dn), jet_vec(g0, dg), J1::variable(rel), &dn_jet, &dg_jet);
    n = jet_vec(n0, dn, 0.5 * detail::coeff(dn_jet, 1));
    g = jet_vec(g0, dg, 0.5 * detail::coeff(dg_jet, 1));
  }

  const J2 tau = J2::variable(rel);
  const J2 h = height_m(plan, tau);
  // Track frame T (forward d along the horizontal velocity, up n, right d x n) and base body B0.
  const Vec3<J2> d = detail::normalized(detail::horizontal_metric(n, h, g));
  const Vec3<J2> right = detail::cross(d, n);
  const Mat3<J2> c_te = Mat3<J2>::from_columns(d, n, right);
  const J2 pitch = pitch0_rad + flight_path_rad(plan, tau);
  const J2 roll = roll0_rad + bank_rad(plan, tau);
  const Mat3<J2> c_b0e = c_te * (detail::rot_z(pitch) * detail::rot_x(roll));
  Vec3<J2> p = detail::footpoint(n) + h * n;
  Mat3<J2> c_be = c_b0e;
  bool displaced = false;
  J2 phase;  // W tau, reduced
  if (plan.omega_radps > 0.0) {
    phase.c = {reduced_phase(plan.omega_radps, tau_hi, tau_lo), plan.omega_radps, 0.0};
  }
  switch (plan.kind) {
    case MotionKind::coning:
      c_be = c_b0e * coning_rotation(plan, tau, phase);
      break;
    case MotionKind::sculling: {
      const J2 e = envelope(plan, tau);
      const J2 sw = detail::sin(phase);
      c_be = c_b0e * detail::rot_x(plan.scull_angle_rad * (e * sw));
      p = p + (plan.scull_displacement_m * (e * sw)) * c_b0e.column(1);
      displaced = true;
      break;
    }
    case MotionKind::wobble: {
      const J2 e = envelope(plan, tau);
      J2 sw;
      J2 cw;
      detail::sincos(phase, &sw, &cw);
      const J2 es = e * sw;
      const J2 ec = e * cw;
      c_be =
          c_b0e *
          (detail::rot_y(-(plan.wobble_yaw_rad * es)) *
           (detail::rot_z(plan.wobble_pitch_rad * ec) * detail::rot_x(plan.wobble_roll_rad * es)));
      p = p + (plan.wobble_lateral_m * es) * right + (plan.wobble_vertical_m * ec) * n;
      displaced = true;
      break;
    }
    default:
      break;
  }

  Kinematics out;
  out.p_m = detail::coeff(p, 0);
  out.v_mps = detail::coeff(p, 1);
  out.a_mps2 = 2.0 * detail::coeff(p, 2);
  out.c_be = detail::coeff(c_be, 0);
  out.c_be_dot = detail::coeff(c_be, 1);
  out.c_be_ddot = detail::coeff(c_be, 2);
  for (auto& row : out.c_be_ddot.m) {
    for (double& x : row) {
      x *= 2.0;  // second derivative = 2 x Taylor coefficient 2
    }
  }
  const Vec3d n_base = detail::coeff(n, 0);
  if (displaced) {
    const detail::Geodetic geo =
        detail::geodetic_from_ecef(out.p_m, detail::geodetic_mu(n_base, h.c[0]));
    out.n_geo = geo.n;
    out.h_geo_m = geo.h_m;
  } else {
    out.n_geo = n_base;
    out.h_geo_m = h.c[0];
  }
  return out;
}

// omega_IB^B = C_BE^T u^E + vee(C_BE^T dC_BE/dt) and f^B = C_BE^T (p'' + 2 u x p' + g n_geo)
// (the inverse problem; header comment for the derivation).
BodySignals Trajectory::Impl::signals(double t_s, double dt_s) const {
  const Kinematics k = evaluate(t_s, dt_s);
  const Mat3d& c = k.c_be;
  const Mat3d& cd = k.c_be_dot;
  // W = C_BE^T dC_BE/dt = skew(omega_EB^B); its antisymmetric part removes rounding.
  Mat3d w;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      w.m[i][j] = c.m[0][i] * cd.m[0][j] + c.m[1][i] * cd.m[1][j] + c.m[2][i] * cd.m[2][j];
    }
  }
  const double u = detail::kEarthRate_radps;
  // omega_IB^B = C_BE^T (0, 0, u) + omega_EB^B.
  const Vec3d omega{u * c.m[2][0] + 0.5 * (w.m[2][1] - w.m[1][2]),
                    u * c.m[2][1] + 0.5 * (w.m[0][2] - w.m[2][0]),
                    u * c.m[2][2] + 0.5 * (w.m[1][0] - w.m[0][1])};
  // f^E = p'' + 2 u x p' - g_normal^E, g_normal^E = -g n_geo.
  const double gravity = detail::normal_gravity_mps2(k.n_geo.z, k.h_geo_m);
  const Vec3d f_e{k.a_mps2.x - 2.0 * u * k.v_mps.y + gravity * k.n_geo.x,
                  k.a_mps2.y + 2.0 * u * k.v_mps.x + gravity * k.n_geo.y,
                  k.a_mps2.z + gravity * k.n_geo.z};
  const Vec3d f_b{c.m[0][0] * f_e.x + c.m[1][0] * f_e.y + c.m[2][0] * f_e.z,
                  c.m[0][1] * f_e.x + c.m[1][1] * f_e.y + c.m[2][1] * f_e.z,
                  c.m[0][2] * f_e.x + c.m[1][2] * f_e.y + c.m[2][2] * f_e.z};
  BodySignals out;
  out.omega_ib_b_radps = to_eigen(omega);
  out.f_b_mps2 = to_eigen(f_b);
  return out;
}

// Default quadrature for [t0, t1]: x = W (t1 - t0) with W the fastest motion component of the
// pieces the interval touches; the fewest nodes n >= 3 whose reach (quadrature_reach) covers x,
// after splitting into equal panels if even 16 nodes do not.
void Trajectory::Impl::quadrature_plan(double t0_s, double t1_s, int* panels, int* nodes) const {
  const auto first = std::upper_bound(piece_starts_s.begin(), piece_starts_s.end(), t0_s);
  const auto last = std::upper_bound(piece_starts_s.begin(), piece_starts_s.end(), t1_s);
  const auto begin_index =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (first - piece_starts_s.begin()) - 1));
  const auto end_index = static_cast<std::size_t>(last - piece_starts_s.begin());
  double rate = 0.0;
  for (std::size_t i = begin_index; i < std::max(end_index, begin_index + 1); ++i) {
    rate = std::max(rate, plans[pieces[i].plan].quadrature_rate_radps);
  }
  const double x = rate * std::abs(t1_s - t0_s);
  *panels = 1;
  if (x > reach[kMaxDefaultNodes]) {
    *panels = static_cast<int>(std::ceil(x / reach[kMaxDefaultNodes]));
  }
  const double x_panel = x / static_cast<double>(*panels);
  *nodes = kMaxDefaultNodes;
  for (int n = kMinDefaultNodes; n <= kMaxDefaultNodes; ++n) {
    if (x_panel <= reach[static_cast<std::size_t>(n)]) {
      *nodes = n;
      break;
    }
  }
}

// One Gauss-Legendre rule on [t0, t1]: (t1 - t0)/2 sum w_i s(t0 + (t1 - t0)(1 + x_i)/2).
BodyIncrements Trajectory::Impl::integrate(double t0_s, double t1_s,
                                           const GaussLegendreRule& rule) const {
  // Nodes at t0 + half (1 + x_i): the offset from t0 keeps the node times exact to ~1e-19 s.
  const double half = 0.5 * (t1_s - t0_s);
  Eigen::Vector3d dtheta = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const BodySignals s = signals(t0_s, half * (1.0 + rule.nodes[i]));
    dtheta += rule.weights[i] * s.omega_ib_b_radps;
    dv += rule.weights[i] * s.f_b_mps2;
  }
  BodyIncrements out;
  out.dtheta_b_rad = half * dtheta;
  out.dv_b_mps = half * dv;
  return out;
}

// The signals are analytic between knots but only a few times differentiable across them (the
// envelope is C3), so each smooth stretch of [t0, t1] gets its own Gauss rule.
BodyIncrements Trajectory::Impl::integrate_pieces(double t0_s, double t1_s,
                                                  const GaussLegendreRule& rule) const {
  BodyIncrements out;
  double a = t0_s;
  for (auto it = std::upper_bound(knots_s.begin(), knots_s.end(), t0_s);
       it != knots_s.end() && *it < t1_s; ++it) {
    const BodyIncrements part = integrate(a, *it, rule);
    out.dtheta_b_rad += part.dtheta_b_rad;
    out.dv_b_mps += part.dv_b_mps;
    a = *it;
  }
  const BodyIncrements last = integrate(a, t1_s, rule);
  out.dtheta_b_rad += last.dtheta_b_rad;
  out.dv_b_mps += last.dv_b_mps;
  return out;
}

// --- Construction and validation ---

Trajectory::Trajectory(const StartState& start, std::vector<MotionSegment> segments,
                       double duration_s) {
  auto impl = std::make_shared<Impl>();
  const std::string where_start = "start";
  require_range(where_start, "lat_deg", start.lat_deg, -90.0, 90.0, "deg");
  require_finite(where_start, "lon_deg", start.lon_deg);
  require_range(where_start, "height_m", start.height_m, kMinHeight_m, kMaxHeight_m, "m");
  require_finite(where_start, "heading_deg", start.heading_deg);
  require_range(where_start, "pitch_deg", start.pitch_deg, -90.0, 90.0, "deg");
  require_range(where_start, "roll_deg", start.roll_deg, -180.0, 180.0, "deg");
  if (!std::isfinite(start.speed_mps) || start.speed_mps < 0.0) {
    reject(where_start, "speed_mps", start.speed_mps, "must be a finite number >= 0 m/s");
  }
  require_positive("trajectory", "duration_s", duration_s, "s");
  impl->duration_s = duration_s;
  impl->pitch0_rad = start.pitch_deg * kRadPerDeg;
  impl->roll0_rad = start.roll_deg * kRadPerDeg;
  impl->segment_count = segments.size();

  // Start state: normal n, and g such that the horizontal velocity A_h g points along the heading.
  const double lat = start.lat_deg * kRadPerDeg;
  const double lon = start.lon_deg * kRadPerDeg;
  const double heading = start.heading_deg * kRadPerDeg;
  Vec3d n{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  const Vec3d east{-std::sin(lon), std::cos(lon), 0.0};
  const Vec3d north{-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)};
  const Vec3d forward = std::cos(heading) * north + std::sin(heading) * east;
  Vec3d g = detail::normalized(detail::inverse_horizontal_metric(n, start.height_m, forward));
  orthonormalize(&n, &g);

  double t = 0.0;
  double speed = start.speed_mps;
  double height = start.height_m;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const MotionSegment& seg = segments[i];
    const std::string where = "segments[" + std::to_string(i) + "] (" + kind_name(seg.kind) + ")";
    if (std::string(kind_name(seg.kind)) == "unknown") {
      throw TrajectoryError("segments[" + std::to_string(i) +
                            "]: kind = " + std::to_string(static_cast<int>(seg.kind)) +
                            " is not a motion kind (hold, turn, climb, accelerate, coning, "
                            "sculling, wobble)");
    }
    require_positive(where, "duration_s", seg.duration_s, "s");
    Plan plan;
    plan.kind = seg.kind;
    plan.t_start_s = t;
    plan.duration_s = seg.duration_s;
    plan.transition_s = std::min(2.0, 0.25 * seg.duration_s);
    plan.speed0_mps = speed;
    plan.height0_m = height;
    const double envelope_rate = kEnvelopeFrequencyPerInvT / plan.transition_s;
    const double plateau = seg.duration_s - plan.transition_s;  // integral of E
    switch (seg.kind) {
      case MotionKind::hold:
        plan.quadrature_rate_radps = kHoldFrequency_radps;
        break;
      case MotionKind::turn: {
        require_range(where, "rate_dps", seg.rate_dps, -kMaxTurnRate_dps, kMaxTurnRate_dps,
                      "deg/s");
        plan.turn_rate_radps = seg.rate_dps * kRadPerDeg;
        plan.bank_gravity_mps2 = detail::normal_gravity_mps2(n.z, height);
        const double bank_deg =
            std::atan(speed * std::abs(plan.turn_rate_radps) / plan.bank_gravity_mps2) / kRadPerDeg;
        if (bank_deg > kMaxBank_deg) {
          reject(where, "rate_dps", seg.rate_dps,
                 "at " + number(speed) + " m/s needs a bank of " + number(bank_deg, 4) +
                     " deg; the coordinated bank atan(V rate / g) must not exceed " +
                     number(kMaxBank_deg) + " deg (lower the rate or the speed)");
        }
        const double flown_s = t < duration_s ? std::min(seg.duration_s, duration_s - t) : 0.0;
        const double steps_needed =
            flown_s * std::max({1.0 / kTurnStep_s, kStepsPerTransition / plan.transition_s,
                                std::abs(plan.turn_rate_radps) / kTurnAnglePerStep_rad});
        if (steps_needed > static_cast<double>(kMaxTurnSteps)) {
          reject(where, "duration_s", seg.duration_s,
                 "this turn needs " + number(std::ceil(steps_needed)) + " grid steps; at most " +
                     number(static_cast<double>(kMaxTurnSteps)) +
                     " are allowed (split the turn into shorter segments or lower the rate)");
        }
        plan.quadrature_rate_radps = std::abs(plan.turn_rate_radps) + envelope_rate;
        break;
      }
      case MotionKind::climb: {
        require_finite(where, "rate_mps", seg.rate_mps);
        plan.climb_rate_mps = seg.rate_mps;
        const double end = height + seg.rate_mps * plateau;
        if (end < kMinHeight_m || end > kMaxHeight_m) {
          reject(where, "rate_mps", seg.rate_mps,
                 "the climb would end at height " + number(end, 8) +
                     " m; heights must stay within [" + number(kMinHeight_m) + ", " +
                     number(kMaxHeight_m) + "] m");
        }
        plan.quadrature_rate_radps = envelope_rate;
        break;
      }
      case MotionKind::accelerate: {
        require_finite(where, "accel_mps2", seg.accel_mps2);
        plan.accel_mps2 = seg.accel_mps2;
        const double end = speed + seg.accel_mps2 * plateau;
        if (end < -1e-9) {
          reject(where, "accel_mps2", seg.accel_mps2,
                 "over " + number(seg.duration_s) + " s the speed would fall to " + number(end, 6) +
                     " m/s; the speed must stay >= 0 (the change is accel * (duration - T), T = " +
                     number(plan.transition_s) + " s)");
        }
        plan.quadrature_rate_radps = envelope_rate;
        break;
      }
      case MotionKind::coning: {
        if (!std::isfinite(seg.half_angle_deg) || seg.half_angle_deg < 0.0 ||
            seg.half_angle_deg >= 90.0) {
          reject(where, "half_angle_deg", seg.half_angle_deg, "must be within [0, 90) deg");
        }
        require_positive(where, "frequency_hz", seg.frequency_hz, "Hz");
        plan.cone_half_angle_rad = seg.half_angle_deg * kRadPerDeg;
        plan.omega_radps = 2.0 * kPi * seg.frequency_hz;
        plan.quadrature_rate_radps =
            (1.0 + plan.cone_half_angle_rad) * plan.omega_radps + envelope_rate;
        break;
      }
      case MotionKind::sculling: {
        require_range(where, "angle_deg", seg.angle_deg, -kMaxAngleAmplitude_deg,
                      kMaxAngleAmplitude_deg, "deg");
        require_finite(where, "displacement_m", seg.displacement_m);
        require_positive(where, "frequency_hz", seg.frequency_hz, "Hz");
        plan.scull_angle_rad = seg.angle_deg * kRadPerDeg;
        plan.scull_displacement_m = seg.displacement_m;
        plan.omega_radps = 2.0 * kPi * seg.frequency_hz;
        plan.quadrature_rate_radps =
            (1.0 + std::abs(plan.scull_angle_rad)) * plan.omega_radps + envelope_rate;
        break;
      }
      case MotionKind::wobble: {
        require_positive(where, "period_s", seg.period_s, "s");
        require_finite(where, "lateral_m", seg.lateral_m);
        require_finite(where, "vertical_m", seg.vertical_m);
        require_range(where, "roll_deg", seg.roll_deg, -kMaxAngleAmplitude_deg,
                      kMaxAngleAmplitude_deg, "deg");
        require_range(where, "pitch_deg", seg.pitch_deg, -kMaxAngleAmplitude_deg,
                      kMaxAngleAmplitude_deg, "deg");
        require_range(where, "yaw_deg", seg.yaw_deg, -kMaxAngleAmplitude_deg,
                      kMaxAngleAmplitude_deg, "deg");
        plan.wobble_lateral_m = seg.lateral_m;
        plan.wobble_vertical_m = seg.vertical_m;
        plan.wobble_roll_rad = seg.roll_deg * kRadPerDeg;
        plan.wobble_pitch_rad = seg.pitch_deg * kRadPerDeg;
        plan.wobble_yaw_rad = seg.yaw_deg * kRadPerDeg;
        plan.omega_radps = 2.0 * kPi / seg.period_s;
        const double amplitude =
            std::max({std::abs(plan.wobble_roll_rad), std::abs(plan.wobble_pitch_rad),
                      std::abs(plan.wobble_yaw_rad)});
        plan.quadrature_rate_radps = (1.0 + amplitude) * plan.omega_radps + envelope_rate;
        break;
      }
    }
    impl->plans.push_back(plan);
    if (seg.kind != MotionKind::hold) {
      for (double knot :
           {t, t + plan.transition_s, t + seg.duration_s - plan.transition_s, t + seg.duration_s}) {
        if (knot > 0.0 && knot < duration_s) {
          impl->knots_s.push_back(knot);
        }
      }
    }
    if (t < duration_s) {
      impl->build_piece(impl->plans.size() - 1, std::min(seg.duration_s, duration_s - t), &n, &g);
    }
    t += seg.duration_s;
    speed = detail::value(speed_mps(plan, plan.duration_s));
    height = detail::value(height_m(plan, plan.duration_s));
  }
  if (t < duration_s) {
    Plan hold;
    hold.kind = MotionKind::hold;
    hold.t_start_s = t;
    hold.duration_s = duration_s - t;
    hold.transition_s = 0.0;
    hold.speed0_mps = speed;
    hold.height0_m = height;
    hold.quadrature_rate_radps = kHoldFrequency_radps;
    impl->plans.push_back(hold);
    impl->build_piece(impl->plans.size() - 1, hold.duration_s, &n, &g);
  }
  std::sort(impl->knots_s.begin(), impl->knots_s.end());
  impl->knots_s.erase(std::unique(impl->knots_s.begin(), impl->knots_s.end()), impl->knots_s.end());
  impl->rules.resize(kCachedRules + 1);
  for (int i = 1; i <= kCachedRules; ++i) {
    impl->rules[static_cast<std::size_t>(i)] = gauss_legendre_rule(i);
  }
  for (int i = 1; i <= kMaxDefaultNodes; ++i) {
    impl->reach[static_cast<std::size_t>(i)] = quadrature_reach(i);
  }
  impl_ = std::move(impl);
}

double Trajectory::duration_s() const {
  return impl_->duration_s;
}

TruthState Trajectory::truth(double t_s) const {
  const Kinematics k = impl_->evaluate(t_s, 0.0);
  const Vec3d& n = k.n_geo;
  const double rho = std::hypot(n.x, n.y);
  TruthState out;
  out.t_s = t_s;
  out.lat_rad = std::atan2(n.z, rho);
  out.lon_rad = std::atan2(n.y, n.x);
  out.height_m = k.h_geo_m;
  // Geographic axes at the geodetic point (at the pole itself, lon = 0).
  const double cos_lon = rho > 0.0 ? n.x / rho : 1.0;
  const double sin_lon = rho > 0.0 ? n.y / rho : 0.0;
  const Vec3d east{-sin_lon, cos_lon, 0.0};
  const Vec3d north{-n.z * cos_lon, -n.z * sin_lon, rho};
  out.v_enu_mps = {detail::dot(east, k.v_mps), detail::dot(north, k.v_mps),
                   detail::dot(n, k.v_mps)};
  // C_BG = C_GE^T C_BE: rows east, north, up applied to the body axes.
  Mat3d c_bg;
  for (int j = 0; j < 3; ++j) {
    const Vec3d axis = k.c_be.column(j);
    c_bg.m[0][j] = detail::dot(east, axis);
    c_bg.m[1][j] = detail::dot(north, axis);
    c_bg.m[2][j] = detail::dot(n, axis);
  }
  out.heading_rad = std::atan2(c_bg.m[0][0], c_bg.m[1][0]);
  out.pitch_rad = std::atan2(c_bg.m[2][0], std::hypot(c_bg.m[0][0], c_bg.m[1][0]));
  out.roll_rad = std::atan2(-c_bg.m[2][2], c_bg.m[2][1]);
  out.c_be = to_eigen(k.c_be);
  out.p_e_m = to_eigen(k.p_m);
  return out;
}

BodySignals Trajectory::signals(double t_s) const {
  return impl_->signals(t_s, 0.0);
}

Eigen::Vector3d Trajectory::omega_dot_ib_b(double t_s) const {
  const Kinematics k = impl_->evaluate(t_s, 0.0);
  const Mat3d& c = k.c_be;
  const Mat3d& cd = k.c_be_dot;
  const Mat3d& cdd = k.c_be_ddot;
  // W = C^T C'': its antisymmetric part is skew(d/dt omega_EB^B).
  Mat3d w;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      w.m[i][j] = c.m[0][i] * cdd.m[0][j] + c.m[1][i] * cdd.m[1][j] + c.m[2][i] * cdd.m[2][j];
    }
  }
  const double u = detail::kEarthRate_radps;
  return {u * cd.m[2][0] + 0.5 * (w.m[2][1] - w.m[1][2]),
          u * cd.m[2][1] + 0.5 * (w.m[0][2] - w.m[2][0]),
          u * cd.m[2][2] + 0.5 * (w.m[1][0] - w.m[0][1])};
}

BodyIncrements Trajectory::increments(double t0_s, double t1_s) const {
  if (!(t1_s >= t0_s)) {
    throw TrajectoryError("increments: t1_s = " + number(t1_s) +
                          " s must not precede t0_s = " + number(t0_s) + " s");
  }
  int panels = 1;
  int nodes = kMinDefaultNodes;
  impl_->quadrature_plan(t0_s, t1_s, &panels, &nodes);
  const GaussLegendreRule& rule = impl_->rules[static_cast<std::size_t>(nodes)];
  if (panels == 1) {
    return impl_->integrate_pieces(t0_s, t1_s, rule);
  }
  BodyIncrements out;
  const double width = (t1_s - t0_s) / static_cast<double>(panels);
  for (int i = 0; i < panels; ++i) {
    const double a = t0_s + width * static_cast<double>(i);
    const double b = (i + 1 == panels) ? t1_s : t0_s + width * static_cast<double>(i + 1);
    const BodyIncrements part = impl_->integrate_pieces(a, b, rule);
    out.dtheta_b_rad += part.dtheta_b_rad;
    out.dv_b_mps += part.dv_b_mps;
  }
  return out;
}

BodyIncrements Trajectory::increments(double t0_s, double t1_s, int nodes) const {
  if (!(t1_s >= t0_s)) {
    throw TrajectoryError("increments: t1_s = " + number(t1_s) +
                          " s must not precede t0_s = " + number(t0_s) + " s");
  }
  if (nodes < 1 || nodes > 1024) {
    throw TrajectoryError("increments: nodes = " + std::to_string(nodes) +
                          " must be within [1, 1024]");
  }
  if (nodes <= kCachedRules) {
    return impl_->integrate_pieces(t0_s, t1_s, impl_->rules[static_cast<std::size_t>(nodes)]);
  }
  return impl_->integrate_pieces(t0_s, t1_s, gauss_legendre_rule(nodes));
}

int Trajectory::default_nodes(double t0_s, double t1_s) const {
  int panels = 1;
  int nodes = kMinDefaultNodes;
  impl_->quadrature_plan(t0_s, t1_s, &panels, &nodes);
  return nodes;
}

double Trajectory::segment_start_s(std::size_t segment) const {
  if (segment >= impl_->segment_count) {
    throw TrajectoryError("segment_start_s: segment = " + std::to_string(segment) +
                          " is not a segment of this trajectory");
  }
  return impl_->plans[segment].t_start_s;
}

double Trajectory::transition_s(std::size_t segment) const {
  if (segment >= impl_->segment_count) {
    throw TrajectoryError("transition_s: segment = " + std::to_string(segment) +
                          " is not a segment of this trajectory");
  }
  return impl_->plans[segment].transition_s;
}

}  // namespace sins::sim
