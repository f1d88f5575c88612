// Reference strapdown mechanization in ECEF (see reference_mechanization.hpp and README.md).
#include "sins_sim/reference_mechanization.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sins::sim {
namespace {

// WGS-84 and its normal gravity (NIMA TR8350.2, ch. 3-4), written out for this file.
constexpr double kEquatorialRadius_m = 6378137.0;
constexpr double kFlattening = 1.0 / 298.257223563;
constexpr double kEccentricity2 = kFlattening * (2.0 - kFlattening);
constexpr double kEccentricity4 = kEccentricity2 * kEccentricity2;
constexpr double kEarthRate_radps = 7.292115e-5;
constexpr double kEquatorGravity_mps2 = 9.7803253359;
constexpr double kSomiglianaK = 0.00193185265241;
// 1 + f + m with m = u^2 a^2 b / GM.
constexpr double kOnePlusFPlusM = 1.00680259717158832602687302512359922596057429;

constexpr std::size_t kStencil = ReferenceMechanization::kStencil;
constexpr std::size_t kMaxNodes = kStencil + 1;

// The polynomial fit of the body motion over the step (t_{m-1}, t_m], in the step's own time
// x = (t - t_{m-1}) / tau, for a history of n samples (oldest first):
//   rotation per step  w(x) = tau omega(x) = sum_i a_i x^i,   a_i = sum_j coef(i, j) w_j;
//   specific force     f(x) = sum_j eval[X](j) f_j  at X = 0, 1/2, 1.
struct StencilTable {
  std::array<std::array<double, kStencil>, kStencil> coef{};
  std::array<std::array<double, kStencil>, 3> eval{};
};
using StencilTables = std::array<StencilTable, kStencil>;  // index n - 1

constexpr std::array<double, 3> kEvalPoints = {0.0, 0.5, 1.0};

// Coefficient of x^i in the Lagrange basis polynomial L_k(x) = prod_{l != k} (x - y_l)/(y_k - y_l)
// of the integer nodes y_0..y_{count-1}. The numerator's coefficients and the denominator are
// integers, exact in double, so every coefficient is rounded once.
std::array<std::array<double, kMaxNodes>, kMaxNodes> lagrange_monomials(
    const std::array<double, kMaxNodes>& nodes, std::size_t count) {
  std::array<std::array<double, kMaxNodes>, kMaxNodes> m{};
  for (std::size_t k = 0; k < count; ++k) {
    std::array<double, kMaxNodes + 1> num{};
    num[0] = 1.0;
    std::size_t degree = 0;
    double den = 1.0;
    for (std::size_t l = 0; l < count; ++l) {
      if (l == k) {
        continue;
      }
      // num(x) <- num(x) (x - y_l)
      for (std::size_t i = degree + 1; i > 0; --i) {
        num[i] = num[i - 1] - nodes[l] * num[i];
      }
      num[0] = -nodes[l] * num[0];
      ++degree;
      den *= nodes[k] - nodes[l];
    }
    for (std::size_t i = 0; i < count; ++i) {
      m[i][k] = num[i] / den;
    }
  }
  return m;
}

// L_k(X) = prod_{l != k} (X - y_l)/(y_k - y_l), exactly 0 or 1 at the nodes.
double lagrange_value(const std::array<double, kMaxNodes>& nodes, std::size_t count, std::size_t k,
                      double x) {
  double num = 1.0;
  double den = 1.0;
  for (std::size_t l = 0; l < count; ++l) {
    if (l != k) {
      num *= x - nodes[l];
      den *= nodes[k] - nodes[l];
    }
  }
  return num / den;
}

// Rate samples: n samples at x_j = j - (n - 2), the newest at x = 1 (t_m). The interpolating
// polynomial of degree n - 1 gives w(x) directly.
StencilTables make_rate_tables() {
  StencilTables tables{};
  for (std::size_t n = 1; n <= kStencil; ++n) {
    std::array<double, kMaxNodes> nodes{};
    for (std::size_t j = 0; j < n; ++j) {
      nodes[j] = static_cast<double>(j) - static_cast<double>(n) + 2.0;
    }
    const auto m = lagrange_monomials(nodes, n);
    StencilTable& t = tables[n - 1];
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        t.coef[i][j] = m[i][j];
      }
    }
    for (std::size_t e = 0; e < kEvalPoints.size(); ++e) {
      for (std::size_t j = 0; j < n; ++j) {
        t.eval[e][j] = lagrange_value(nodes, n, j, kEvalPoints[e]);
      }
    }
  }
  return tables;
}

// Increments: n increments, increment j over (x_j - 1, x_j], x_j = j - (n - 2). Their running sum
// Theta(x) (Theta(0) = 0 at t_{m-1}) is known at the n + 1 nodes y_k = k - (n - 1):
//   Theta(1) = d_{n-1},  Theta(y_k) = -(d_k + ... + d_{n-2}) for y_k <= 0.
// The interpolating polynomial of degree n of Theta is differentiated: w(x) = Theta'(x), so that
// w integrates exactly to every increment of the stencil. The same map turns dv / tau into f(x).
StencilTables make_increment_tables() {
  StencilTables tables{};
  for (std::size_t n = 1; n <= kStencil; ++n) {
    std::array<double, kMaxNodes> nodes{};
    for (std::size_t k = 0; k <= n; ++k) {
      nodes[k] = static_cast<double>(k) - static_cast<double>(n) + 1.0;
    }
    // S(k, j): node value Theta(y_k) from the increments d_j.
    std::array<std::array<double, kStencil>, kMaxNodes> sum{};
    sum[n][n - 1] = 1.0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      for (std::size_t j = k; j + 2 <= n; ++j) {
        sum[k][j] = -1.0;
      }
    }
    const auto m = lagrange_monomials(nodes, n + 1);
    StencilTable& t = tables[n - 1];
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        double c = 0.0;
        for (std::size_t k = 0; k <= n; ++k) {
          c += m[i + 1][k] * sum[k][j];
        }
        t.coef[i][j] = static_cast<double>(i + 1) * c;
      }
    }
    for (std::size_t e = 0; e < kEvalPoints.size(); ++e) {
      for (std::size_t j = 0; j < n; ++j) {
        double value = 0.0;
        double power = 1.0;
        for (std::size_t i = 0; i < n; ++i) {
          value += t.coef[i][j] * power;
          power *= kEvalPoints[e];
        }
        t.eval[e][j] = value;
      }
    }
  }
  return tables;
}

const StencilTables& rate_tables() {
  static const StencilTables tables = make_rate_tables();
  return tables;
}

const StencilTables& increment_tables() {
  static const StencilTables tables = make_increment_tables();
  return tables;
}

// Fourth-order Magnus expansion of C_B(t_{m-1})B(t) for w(x) = sum_i a_i x^i, over [0, X]:
//   phi(X) = theta(X) + 1/2 int_0^X theta(x) x w(x) dx,   theta(x) = int_0^x w,
// taken exactly for the polynomial:
//   theta(X)  = sum_i a_i X^(i+1)/(i+1),
//   1/2 int.. = sum_{i<j} (a_i x a_j) X^(i+j+2) (1/(i+1) - 1/(j+1)) / (2 (i+j+2)).
// The next Magnus term is O(tau^5) (Iserles and Norsett, Phil. Trans. R. Soc. A 357, 1999).
struct MagnusWeights {
  std::array<double, kStencil> theta{};
  std::array<std::array<double, kStencil>, kStencil> cross{};
};

MagnusWeights make_magnus_weights(double x_end) {
  MagnusWeights w{};
  for (std::size_t i = 0; i < kStencil; ++i) {
    w.theta[i] = std::pow(x_end, static_cast<double>(i + 1)) / static_cast<double>(i + 1);
    for (std::size_t j = i + 1; j < kStencil; ++j) {
      const double ii = static_cast<double>(i + 1);
      const double jj = static_cast<double>(j + 1);
      w.cross[i][j] = std::pow(x_end, ii + jj) * (1.0 / ii - 1.0 / jj) / (2.0 * (ii + jj));
    }
  }
  return w;
}

Eigen::Vector3d magnus_rotation_vector(const std::array<Eigen::Vector3d, kStencil>& a,
                                       std::size_t n, const MagnusWeights& w) {
  Eigen::Vector3d phi = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    phi += w.theta[i] * a[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      phi += w.cross[i][j] * a[i].cross(a[j]);
    }
  }
  return phi;
}

// Quaternions as (w, x, y, z). The per-step rotations are near the identity, so they are carried
// as their offset from it, q = 1 + d: adding q d to the state (rather than forming q (1 + d) and
// rounding every component of it) keeps the rotation from accumulating a rounding bias.
using Quat = Eigen::Vector4d;

// Hamilton product (a_w, a_v)(b_w, b_v) = (a_w b_w - a_v.b_v, a_w b_v + b_w a_v + a_v x b_v).
Quat hamilton(const Quat& a, const Quat& b) {
  const Eigen::Vector3d av = a.tail<3>();
  const Eigen::Vector3d bv = b.tail<3>();
  Quat r;
  r(0) = a(0) * b(0) - av.dot(bv);
  r.tail<3>() = a(0) * bv + b(0) * av + av.cross(bv);
  return r;
}

// v' = q v q* for a unit q: v' = v + 2 w (q_v x v) + 2 q_v x (q_v x v).
Eigen::Vector3d rotate(const Quat& q, const Eigen::Vector3d& v) {
  const Eigen::Vector3d qv = q.tail<3>();
  const Eigen::Vector3d t = 2.0 * qv.cross(v);
  return v + q(0) * t + qv.cross(t);
}

// exp(phi/2) - 1 = (cos(|phi|/2) - 1, sin(|phi|/2) phi/|phi|) with cos(x) - 1 = -2 sin^2(x/2);
// below |phi| = 1e-4 sin(x)/x is its Taylor series to x^4 (remainder < 1e-26).
Quat rotation_offset(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  const double half = 0.5 * angle;
  double sin_half_over_angle = 0.0;
  if (angle < 1e-4) {
    const double h2 = half * half;
    sin_half_over_angle = 0.5 * (1.0 - h2 / 6.0 + h2 * h2 / 120.0);
  } else {
    sin_half_over_angle = std::sin(half) / angle;
  }
  const double s = std::sin(0.5 * half);
  Quat d;
  d(0) = -2.0 * s * s;
  d.tail<3>() = sin_half_over_angle * phi;
  return d;
}

// The Earth's turn over dt seen from the earlier ECEF axes, C_E(t)E(t+dt) = R_z(-u dt), as the
// offset of q = [cos(u dt/2), 0, 0, -sin(u dt/2)] from the identity.
Quat earth_turn_offset(double dt_s) {
  const double half = 0.5 * kEarthRate_radps * dt_s;
  const double s = std::sin(0.5 * half);
  return Quat(-2.0 * s * s, 0.0, 0.0, -std::sin(half));
}

// (1 + e) q (1 + d) - q = e q + q d + e (q d).
Quat turned_offset(const Quat& e, const Quat& q, const Quat& d) {
  const Quat qd = hamilton(q, d);
  return hamilton(e, q) + qd + hamilton(e, qd);
}

// C_GE for ENU at (lat, lon): columns East, North, Up in ECEF.
Eigen::Matrix3d enu_to_ecef(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad);
  const double cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad);
  const double co = std::cos(lon_rad);
  Eigen::Matrix3d c;
  c << -so, -sl * co, cl * co,  //
      co, -sl * so, cl * so,    //
      0.0, cl, sl;
  return c;
}

// dv/dt in ECEF: C_BE f^B - 2 u x v + g^E(p); with u = (0, 0, u), -2 u x v = 2u (v_y, -v_x, 0).
Eigen::Vector3d ecef_acceleration(const Eigen::Vector3d& specific_force_e,
                                  const Eigen::Vector3d& p_e_m, const Eigen::Vector3d& v_e_mps) {
  const double two_u = 2.0 * kEarthRate_radps;
  const Eigen::Vector3d coriolis(two_u * v_e_mps.y(), -two_u * v_e_mps.x(), 0.0);
  return specific_force_e + coriolis + reference_normal_gravity_e(p_e_m);
}

// Knuth's two-sum: s + err = a + b exactly.
inline void two_sum(double a, double b, double& s, double& err) {
  s = a + b;
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  err = (a - a_virtual) + (b - b_virtual);
}

// The ellipsoid normal (Up) and the height of an ECEF point, by Vermeille (2002), with p, q, r, s,
// t, u, v, w, k, D of the paper. Up = (cos(lat) cos(lon), cos(lat) sin(lon), sin(lat)) with
// cos(lat) = D/sqrt(D^2 + z^2), sin(lat) = z/sqrt(D^2 + z^2) and D cos(lon) = k x / (k + e^2): no
// division by sqrt(x^2 + y^2), so the poles are regular points.
struct NormalAndHeight {
  Eigen::Vector3d up_e;
  double height_m;
  double d_m;  // Vermeille's D: tan(lat) = z / D
};

NormalAndHeight normal_and_height(const Eigen::Vector3d& p_e_m) {
  const double x = p_e_m.x();
  const double y = p_e_m.y();
  const double z = p_e_m.z();
  const double inv_a2 = 1.0 / (kEquatorialRadius_m * kEquatorialRadius_m);
  const double rho2 = x * x + y * y;
  const double p = rho2 * inv_a2;
  const double q = (1.0 - kEccentricity2) * z * z * inv_a2;
  const double r = (p + q - kEccentricity4) / 6.0;
  const double s = kEccentricity4 * p * q / (4.0 * r * r * r);
  const double t = std::cbrt(1.0 + s + std::sqrt(s * (2.0 + s)));
  const double u = r * (1.0 + t + 1.0 / t);
  const double v = std::sqrt(u * u + kEccentricity4 * q);
  const double w = kEccentricity2 * (u + v - q) / (2.0 * v);
  const double k = std::sqrt(u + v + w * w) - w;
  const double kk = k / (k + kEccentricity2);
  const double d = kk * std::sqrt(rho2);
  const double dz = std::sqrt(d * d + z * z);
  const double inv_dz = 1.0 / dz;
  return {Eigen::Vector3d(kk * x * inv_dz, kk * y * inv_dz, z * inv_dz),
          (k + kEccentricity2 - 1.0) / k * dz, d};
}

}  // namespace

ReferenceGeodetic reference_geodetic_from_ecef(const Eigen::Vector3d& p_e_m) {
  const NormalAndHeight nh = normal_and_height(p_e_m);
  ReferenceGeodetic g;
  g.lat_rad = std::atan2(p_e_m.z(), nh.d_m);
  g.lon_rad = std::atan2(p_e_m.y(), p_e_m.x());
  g.height_m = nh.height_m;
  g.up_e = nh.up_e;
  return g;
}

Eigen::Vector3d reference_normal_gravity_e(const Eigen::Vector3d& p_e_m) {
  const NormalAndHeight nh = normal_and_height(p_e_m);
  const double s2 = nh.up_e.z() * nh.up_e.z();
  const double g0 =
      kEquatorGravity_mps2 * (1.0 + kSomiglianaK * s2) / std::sqrt(1.0 - kEccentricity2 * s2);
  const double h_a = nh.height_m / kEquatorialRadius_m;
  const double g =
      g0 * (1.0 - 2.0 * h_a * (kOnePlusFPlusM - 2.0 * kFlattening * s2) + 3.0 * h_a * h_a);
  return -g * nh.up_e;
}

template <int N>
void ReferenceMechanization::CompensatedSum<N>::add(const Eigen::Matrix<double, N, 1>& increment) {
  for (int i = 0; i < N; ++i) {
    double s = 0.0;
    double err = 0.0;
    two_sum(hi(i), increment(i), s, err);
    double lo_sum = lo(i) + err;
    two_sum(s, lo_sum, hi(i), lo(i));
  }
}

ReferenceMechanization::ReferenceMechanization(const TruthState& initial, double tau_s)
    : tau_s_(tau_s), t0_s_(initial.t_s) {
  if (!(std::isfinite(tau_s) && tau_s > 0.0)) {
    std::ostringstream msg;
    msg << "ReferenceMechanization: tau_s = " << tau_s
        << " is not a positive finite sample interval; pass the IMU sample interval in seconds";
    throw std::invalid_argument(msg.str());
  }
  const double orthogonality =
      (initial.c_be.transpose() * initial.c_be - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(orthogonality < 1e-9) || !(initial.c_be.determinant() > 0.0)) {
    std::ostringstream msg;
    msg << "ReferenceMechanization: initial.c_be is not a rotation matrix (|C^T C - I| = "
        << orthogonality << "); pass the body-to-ECEF direction cosine matrix of the truth";
    throw std::invalid_argument(msg.str());
  }
  if (!initial.p_e_m.allFinite() || !initial.v_enu_mps.allFinite() ||
      !std::isfinite(initial.lat_rad) || !std::isfinite(initial.lon_rad)) {
    throw std::invalid_argument(
        "ReferenceMechanization: initial p_e_m, v_enu_mps, lat_rad or lon_rad is not finite; "
        "pass a complete truth state");
  }
  p_e_m_.hi = initial.p_e_m;
  v_e_mps_.hi = enu_to_ecef(initial.lat_rad, initial.lon_rad) * initial.v_enu_mps;
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(initial.c_be).normalized();
  q_be_.hi = Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z());
  earth_half_ = earth_turn_offset(0.5 * tau_s_);
  earth_full_ = earth_turn_offset(tau_s_);
}

void ReferenceMechanization::use_form(InputForm form, const char* caller) {
  if (form_ == InputForm::none) {
    form_ = form;
    return;
  }
  if (form_ != form) {
    throw std::logic_error(std::string("ReferenceMechanization::") + caller +
                           ": this instance already takes " +
                           (form_ == InputForm::rates ? "rate samples" : "increments") +
                           "; use one input form per instance");
  }
}

void ReferenceMechanization::push_sample(const Eigen::Vector3d& rotation_per_step_rad,
                                         const Eigen::Vector3d& specific_force_mps2) {
  if (history_count_ == kStencil) {
    for (std::size_t j = 1; j < kStencil; ++j) {
      rotation_history_[j - 1] = rotation_history_[j];
      force_history_[j - 1] = force_history_[j];
    }
    --history_count_;
  }
  rotation_history_[history_count_] = rotation_per_step_rad;
  force_history_[history_count_] = specific_force_mps2;
  ++history_count_;
}

void ReferenceMechanization::prime_rates(const BodySignals& sample) {
  if (steps_ != 0) {
    throw std::logic_error(
        "ReferenceMechanization::prime_rates: called after the first step; prime only before "
        "stepping");
  }
  use_form(InputForm::rates, "prime_rates");
  push_sample(tau_s_ * sample.omega_ib_b_radps, sample.f_b_mps2);
}

void ReferenceMechanization::prime_increments(const BodyIncrements& increment) {
  if (steps_ != 0) {
    throw std::logic_error(
        "ReferenceMechanization::prime_increments: called after the first step; prime only "
        "before stepping");
  }
  use_form(InputForm::increments, "prime_increments");
  push_sample(increment.dtheta_b_rad, increment.dv_b_mps / tau_s_);
}

void ReferenceMechanization::step_rates(const BodySignals& sample_at_t_m) {
  use_form(InputForm::rates, "step_rates");
  push_sample(tau_s_ * sample_at_t_m.omega_ib_b_radps, sample_at_t_m.f_b_mps2);
  advance();
}

void ReferenceMechanization::step_increments(const BodyIncrements& over_interval) {
  use_form(InputForm::increments, "step_increments");
  push_sample(over_interval.dtheta_b_rad, over_interval.dv_b_mps / tau_s_);
  advance();
}

// One step t_{m-1} -> t_m:
//   C_BE(t_{m-1} + X tau) = R_z(-u X tau) C_BE(t_{m-1}) exp(phi(X)^)   (exact split of the Earth's
//   rotation, Magnus for the body's), X = 1/2 and 1;
//   y = (p, v), dy/dt = (v, C_BE(t) f^B(t) - 2 u x v + g^E(p)) by classical RK4 with the specific
//   force term at t_{m-1}, t_{m-1/2}, t_m.
void ReferenceMechanization::advance() {
  static const MagnusWeights magnus_half = make_magnus_weights(0.5);
  static const MagnusWeights magnus_full = make_magnus_weights(1.0);
  const StencilTables& tables = form_ == InputForm::rates ? rate_tables() : increment_tables();
  const std::size_t n = history_count_;
  const StencilTable& table = tables[n - 1];

  std::array<Eigen::Vector3d, kStencil> a{};
  for (std::size_t i = 0; i < n; ++i) {
    a[i].setZero();
    for (std::size_t j = 0; j < n; ++j) {
      a[i] += table.coef[i][j] * rotation_history_[j];
    }
  }
  std::array<Eigen::Vector3d, 3> f_b{};
  for (std::size_t e = 0; e < 3; ++e) {
    f_b[e].setZero();
    for (std::size_t j = 0; j < n; ++j) {
      f_b[e] += table.eval[e][j] * force_history_[j];
    }
  }

  const Quat q0 = q_be_.hi;
  Quat q_half = q0 + turned_offset(earth_half_, q0,
                                   rotation_offset(magnus_rotation_vector(a, n, magnus_half)));
  q_half /= q_half.norm();
  const Quat full_offset =
      turned_offset(earth_full_, q0, rotation_offset(magnus_rotation_vector(a, n, magnus_full)));
  Quat q_full = q0 + full_offset;
  q_full /= q_full.norm();

  const Eigen::Vector3d sf0 = rotate(q0, f_b[0]);
  const Eigen::Vector3d sf_half = rotate(q_half, f_b[1]);
  const Eigen::Vector3d sf1 = rotate(q_full, f_b[2]);

  const double h = tau_s_;
  const Eigen::Vector3d p0 = p_e_m_.value();
  const Eigen::Vector3d v0 = v_e_mps_.value();
  const Eigen::Vector3d k1 = ecef_acceleration(sf0, p0, v0);
  const Eigen::Vector3d v2 = v0 + (0.5 * h) * k1;
  const Eigen::Vector3d k2 = ecef_acceleration(sf_half, p0 + (0.5 * h) * v0, v2);
  const Eigen::Vector3d v3 = v0 + (0.5 * h) * k2;
  const Eigen::Vector3d k3 = ecef_acceleration(sf_half, p0 + (0.5 * h) * v2, v3);
  const Eigen::Vector3d v4 = v0 + h * k3;
  const Eigen::Vector3d k4 = ecef_acceleration(sf1, p0 + h * v3, v4);

  // dv = h/6 (k1 + 2 k2 + 2 k3 + k4);  dp = h/6 (v0 + 2 v2 + 2 v3 + v4) = h v0 + h^2/6 (k1+k2+k3)
  v_e_mps_.add((h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  p_e_m_.add(h * v0 + (h * h / 6.0) * (k1 + k2 + k3));
  // q <- q + offset, then back onto the unit sphere by the scale 1 - (|q|^2 - 1)/2 (a scale does
  // not change the rotation, so the rounding of |q|^2 does not turn the attitude).
  q_be_.add(full_offset);
  const double norm_excess =
      (q_be_.hi.squaredNorm() - 1.0) + 2.0 * q_be_.hi.dot(q_be_.lo) + q_be_.lo.squaredNorm();
  q_be_.add(-0.5 * norm_excess * q_be_.hi);
  ++steps_;
}

ReferenceState ReferenceMechanization::state() const {
  ReferenceState s;
  s.t_s = t0_s_ + static_cast<double>(steps_) * tau_s_;
  s.p_e_m = p_e_m_.value();
  s.v_e_mps = v_e_mps_.value();
  const Quat q = q_be_.value();
  s.q_be = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
  return s;
}

// C_BG = C_EG C_BE; heading = atan2(C_BG[0][0], C_BG[1][0]),
// pitch = atan2(C_BG[2][0], sqrt(C_BG[0][0]^2 + C_BG[1][0]^2)), roll = atan2(-C_BG[2][2],
// C_BG[2][1]) (docs/seed-algorithm.md, "State").
TruthState ReferenceMechanization::as_truth() const {
  const ReferenceState s = state();
  const ReferenceGeodetic geo = reference_geodetic_from_ecef(s.p_e_m);
  const Eigen::Matrix3d c_ge = enu_to_ecef(geo.lat_rad, geo.lon_rad);
  const Eigen::Matrix3d c_be = s.q_be.toRotationMatrix();
  const Eigen::Matrix3d c_bg = c_ge.transpose() * c_be;
  TruthState t;
  t.t_s = s.t_s;
  t.lat_rad = geo.lat_rad;
  t.lon_rad = geo.lon_rad;
  t.height_m = geo.height_m;
  t.v_enu_mps = c_ge.transpose() * s.v_e_mps;
  t.heading_rad = std::atan2(c_bg(0, 0), c_bg(1, 0));
  t.pitch_rad =
      std::atan2(c_bg(2, 0), std::sqrt(c_bg(0, 0) * c_bg(0, 0) + c_bg(1, 0) * c_bg(1, 0)));
  t.roll_rad = std::atan2(-c_bg(2, 2), c_bg(2, 1));
  t.c_be = c_be;
  t.p_e_m = s.p_e_m;
  return t;
}

}  // namespace sins::sim
