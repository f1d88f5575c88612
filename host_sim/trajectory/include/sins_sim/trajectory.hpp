// Analytic carrier trajectories on the WGS-84 Earth and their exact inertial signals (the inverse
// navigation problem). docs/trajectory.md describes the model in full; this is the summary.
//
// Frames (docs/seed-algorithm.md): E = ECEF, G = East-North-Up, B = body (x forward, y up,
// z right); C_XY maps X vectors into Y.
//
// Base motion. The horizontal state is pole-safe: the unit ellipsoid normal n of the footpoint and
// a unit tangent g in the same "normal space". The footpoint is r0(n) = N (n_x, n_y, (1-e^2) n_z)
// and the carrier sits at p = r0(n) + h n. The normal moves along g and g turns about n:
//   n' = thetadot g,   g' = sigma_g (g x n) - thetadot n,   thetadot = V / |A_h g|,
// where A_h = d r0/dn + h maps normal rates to horizontal velocity (so the horizontal speed is
// exactly V). The body's forward axis is the direction of the horizontal velocity,
// d = A_h g / |A_h g| (no crab), up is n, right is d x n. sigma_g = sigma |A_h g|^2 /
// ((M + h)(N + h)) makes d turn about the vertical at exactly the turn rate sigma (positive
// right) relative to the motion with sigma = 0.
//   - With sigma = 0 the footpoint stays in the plane through the Earth's centre with normal
//     D^-1 (n x g), D = diag(1, 1, 1 - e^2): a great ellipse, which may cross a pole. Such pieces
//     (hold, climb, accelerate and the base of the oscillations) are evaluated in closed form in
//     the plane angle theta, n = cos(theta) n0 + sin(theta) g0, with theta(t) from thetadot.
//   - Turns integrate the ODE above with RK4 on an internal grid built at construction
//     (step <= 5 ms, <= transition/64 and <= 0.002 rad of turn); any t is reached by one RK4
//     sub-step from the grid point before it.
//   In both cases the time derivatives of the state come from the ODE itself, through Taylor
//   jets (forward-mode automatic differentiation of order 2), never from finite differences.
//
// Segment kinds (each starts where the previous ended; after the last segment, or past the sum
// of durations, the carrier holds). Every rate or amplitude is shaped by the envelope E(tau):
// a septic smoothstep 0 -> 1 over the transition T = min(2 s, duration/4), the plateau, and the
// mirror 1 -> 0 over the last T. E is C3 (its 4th derivative jumps at the four knots of a
// segment), so across every knot position, velocity, attitude, body rate and specific force are
// continuous; the weakest case, the displacements of sculling and wobble, still leaves the
// specific force C1 (docs/trajectory.md lists the order per quantity).
//   hold       sigma = 0, V and h constant. Pitch and roll stay at the start values.
//   turn       sigma = rate E, bank = atan(V sigma / g), g = normal gravity at the segment start.
//              The heading changes by rate (duration - T) plus the (small) heading change of
//              the great ellipse itself. At V = 0 the carrier yaws on the spot.
//   climb      h' = rate E; pitch adds the flight-path angle atan(h'/V) (none when V = 0).
//              The height changes by rate (duration - T).
//   accelerate V' = accel E; the speed changes by accel (duration - T).
//   coning     about body x: C_B0B from q = [cos(a/2), 0, sin(a/2) cos(W tau),
//              sin(a/2) sin(W tau)], a = half_angle E, W = 2 pi frequency (the PSINS convention;
//              on the plateau omega_B0B^B = [-2W sin^2(a/2), -W sin a sin W tau, W sin a cos W
//              tau]).
//   sculling   in phase: roll about body x by angle E sin(W tau) and displacement
//              displacement E sin(W tau) along the base body's y (up) axis.
//   wobble     W = 2 pi / period: displacement lateral E sin(W tau) to the right and vertical
//              E cos(W tau) up (track axes), and the attitude offset
//              C_B0B = R_yaw(yaw E sin) R_pitch(pitch E cos) R_roll(roll E sin).
// B0 is the base body: the track frame turned by the pitch and roll of the base motion.
//
// Signals: omega_IB^B = C_BE^T u^E + omega_EB^B with skew(omega_EB^B) = C_BE^T dC_BE/dt (and its
// rate: skew(d/dt omega_EB^B) is the antisymmetric part of C_BE^T C_BE'', since C_BE'^T C_BE' is
// symmetric), and
//   f^E = p'' + 2 u x p' - g_normal^E(p),
// because the inertial acceleration is p'' + 2 u x p' + u x (u x p) and normal gravity already
// contains the centrifugal term: g_normal = G - u x (u x p) (G = gravitation). g_normal^E = -g n_p
// with the kernel's normal-gravity series evaluated at the geodetic latitude and height of p.
//
// Time: the oscillation phase W tau is formed and reduced modulo 2 pi in double-double, and the
// quadrature places its nodes as offsets from t0, so that neither the rounding of a large phase
// nor that of a node time (ulp(600 s) = 1.1e-13 s) shows in the increments.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

#include "sins_sim/types.hpp"

namespace sins::sim {

// Thrown for impossible inputs. The message names the input (start field, or segment index and
// kind, and the parameter), the value, and what is allowed.
class TrajectoryError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

class Trajectory {
 public:
  // Validates every input (also segments beyond duration_s) and precomputes the turn grids.
  Trajectory(const StartState& start, std::vector<MotionSegment> segments, double duration_s);

  [[nodiscard]] double duration_s() const;

  // The truth at any t in [0, duration] (1 ns of slack at both ends).
  [[nodiscard]] TruthState truth(double t_s) const;

  // The exact omega_IB^B and f^B at t (Earth rate, transport rate and gravity included).
  [[nodiscard]] BodySignals signals(double t_s) const;

  // The exact angular acceleration d/dt omega_IB^B at t (the accelerometers' size effect needs
  // it): C_BE'^T u^E + vee(C_BE^T C_BE''), from the second-order jets of C_BE.
  [[nodiscard]] Eigen::Vector3d omega_dot_ib_b(double t_s) const;

  // Integrals of omega_IB^B and f^B over [t0, t1] by Gauss-Legendre quadrature. [t0, t1] is first
  // split at the knots inside it (segment joins and blend ends, where higher derivatives of the
  // signals jump), and each smooth piece gets its own rule. The default uses default_nodes(t0, t1)
  // nodes per piece (and equal panels when the interval is long against the fastest motion in
  // it); the explicit form uses `nodes` nodes per piece and no panels.
  [[nodiscard]] BodyIncrements increments(double t0_s, double t1_s) const;
  [[nodiscard]] BodyIncrements increments(double t0_s, double t1_s, int nodes) const;

  // The node count per panel of the default quadrature: the fewest (at least 3) whose error bound
  // for the fastest motion component in [t0, t1] is below 1e-17 of the increment.
  [[nodiscard]] int default_nodes(double t0_s, double t1_s) const;

  // Start time and blend time T = min(2 s, duration/4) of segment i (as given to the constructor).
  [[nodiscard]] double segment_start_s(std::size_t segment) const;
  [[nodiscard]] double transition_s(std::size_t segment) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace sins::sim
