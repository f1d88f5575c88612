// Independent reference strapdown mechanization (host side, double precision), the cross-check of
// the kernel's navigation errors. It shares no code with kernel/include/sins and uses a different
// formulation: the attitude is the unit quaternion q_BE (body to ECEF), the velocity and position
// are ECEF vectors, the body motion over a step is a polynomial fitted to the sample history and
// integrated with the fourth-order Magnus expansion, and the translational equations are
// integrated with the classical fourth-order Runge-Kutta method. host_sim/reference/README.md
// gives the equations, the start-up rule and the measured accuracy.
//
// Frames and conventions are those of docs/seed-algorithm.md: E is ECEF (WGS-84), G the local
// geographic frame (East, North, Up), B the carrier body (x forward, y up, z right). C_XY maps
// vectors given in X into Y (v_Y = C_XY v_X).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>

#include "sins_sim/types.hpp"

namespace sins::sim {

// The reference solution at t_s: ECEF position and velocity (relative to the Earth), and the
// attitude q_BE with C_BE = q_be.toRotationMatrix() (v_E = q_be v_B q_be*).
struct ReferenceState {
  double t_s = 0.0;
  Eigen::Vector3d p_e_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_e_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_be = Eigen::Quaterniond::Identity();
};

// Geodetic coordinates on the WGS-84 ellipsoid and the ellipsoid normal (local Up) in ECEF.
struct ReferenceGeodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double height_m = 0.0;
  Eigen::Vector3d up_e = Eigen::Vector3d::UnitZ();
};

// ECEF -> geodetic by Vermeille's closed form (J. Geodesy 76, 2002, 451-454), pole-safe; exact
// outside the ellipsoid's evolute (within about 43 km of the Earth's centre).
ReferenceGeodetic reference_geodetic_from_ecef(const Eigen::Vector3d& p_e_m);

// WGS-84 normal gravity (gravitation plus the centrifugal term of the Earth's rotation) in ECEF:
// g^E = -g(phi, H) up_e with g0 = gamma_e (1 + k s^2) / sqrt(1 - e^2 s^2) and
// g = g0 [1 - 2 (H/a)(1 + f + m - 2 f s^2) + 3 (H/a)^2], s = sin(phi).
Eigen::Vector3d reference_normal_gravity_e(const Eigen::Vector3d& p_e_m);

// The mechanization, stepped with one input form: rate samples or increments.
class ReferenceMechanization {
 public:
  // Samples kept for the polynomial fit of the body motion over one step.
  static constexpr std::size_t kStencil = 5;

  // Starts from a truth state: p_e_m, v_enu_mps (turned into ECEF with the state's lat_rad and
  // lon_rad) and c_be; t_s is the time of the first sample interval's start. tau_s is the sample
  // interval (s), positive and finite.
  explicit ReferenceMechanization(const TruthState& initial, double tau_s);

  // Rate samples before the first step, oldest first, the last one at t_0 (e.g. from alignment).
  // Without them the first steps use the shorter history they have (see README.md).
  void prime_rates(const BodySignals& sample);
  // Increments before the first step, oldest first, the last one over (t_{-1}, t_0].
  void prime_increments(const BodyIncrements& increment);

  // One step t_{m-1} -> t_m with the rate samples omega_IB^B(t_m), f^B(t_m).
  void step_rates(const BodySignals& sample_at_t_m);
  // One step t_{m-1} -> t_m with the increments of omega_IB^B and f^B over (t_{m-1}, t_m].
  void step_increments(const BodyIncrements& over_interval);

  ReferenceState state() const;
  // The state in the simulator's truth form: lat/lon/h, v_enu, heading/pitch/roll, c_be, p_e_m.
  TruthState as_truth() const;

 private:
  enum class InputForm : std::uint8_t { none, rates, increments };

  // A vector sum carried as a rounded value plus its rounding error (Knuth's two-sum), so that
  // 10^6 small increments of the position, velocity or attitude do not accumulate rounding.
  template <int N>
  struct CompensatedSum {
    Eigen::Matrix<double, N, 1> hi = Eigen::Matrix<double, N, 1>::Zero();
    Eigen::Matrix<double, N, 1> lo = Eigen::Matrix<double, N, 1>::Zero();
    void add(const Eigen::Matrix<double, N, 1>& increment);
    Eigen::Matrix<double, N, 1> value() const { return hi + lo; }
  };

  void use_form(InputForm form, const char* caller);
  void push_sample(const Eigen::Vector3d& rotation_per_step_rad,
                   const Eigen::Vector3d& specific_force_mps2);
  void advance();

  double tau_s_;
  double t0_s_;
  std::int64_t steps_ = 0;
  InputForm form_ = InputForm::none;

  // History, oldest first: rotation per step (tau omega for rates, dtheta for increments) and
  // specific force (f for rates, dv / tau for increments).
  std::array<Eigen::Vector3d, kStencil> rotation_history_{};
  std::array<Eigen::Vector3d, kStencil> force_history_{};
  std::size_t history_count_ = 0;

  CompensatedSum<3> p_e_m_;
  CompensatedSum<3> v_e_mps_;
  CompensatedSum<4> q_be_;  // (w, x, y, z)

  // The Earth's turn over half a step and over a step, C_E(t_{m-1})E(t), as quaternion offsets
  // from the identity (w - 1, x, y, z).
  Eigen::Vector4d earth_half_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d earth_full_ = Eigen::Vector4d::Zero();
};

}  // namespace sins::sim
