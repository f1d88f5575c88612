// Gauss-Legendre rules by Golub-Welsch plus Newton polishing (see the header).
#include "sins_sim/gauss_legendre.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sins::sim {

namespace {

// P_n(x) and P_n'(x) from (k + 1) P_{k+1} = (2k + 1) x P_k - k P_{k-1} and
// P_n' = n (x P_n - P_{n-1}) / (x^2 - 1) (|x| < 1 here).
void legendre(int n, double x, double* p_n, double* dp_n) {
  double p_prev = 1.0;
  double p = x;
  for (int k = 1; k < n; ++k) {
    const double kd = static_cast<double>(k);
    const double p_next = ((2.0 * kd + 1.0) * x * p - kd * p_prev) / (kd + 1.0);
    p_prev = p;
    p = p_next;
  }
  *p_n = p;
  *dp_n = static_cast<double>(n) * (x * p - p_prev) / (x * x - 1.0);
}

}  // namespace

GaussLegendreRule gauss_legendre_rule(int nodes) {
  if (nodes < 1 || nodes > 1024) {
    throw std::invalid_argument("Gauss-Legendre rule: nodes = " + std::to_string(nodes) +
                                " is outside the supported range 1..1024");
  }
  const auto n = static_cast<Eigen::Index>(nodes);
  GaussLegendreRule rule;
  rule.nodes.resize(static_cast<std::size_t>(nodes));
  rule.weights.resize(static_cast<std::size_t>(nodes));
  if (nodes == 1) {
    rule.nodes[0] = 0.0;
    rule.weights[0] = 2.0;
    return rule;
  }
  // Jacobi matrix of the Legendre polynomials: zero diagonal, beta_k = k / sqrt(4 k^2 - 1).
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd sub_diagonal(n - 1);
  for (Eigen::Index k = 1; k < n; ++k) {
    const double kd = static_cast<double>(k);
    sub_diagonal(k - 1) = kd / std::sqrt(4.0 * kd * kd - 1.0);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
  solver.computeFromTridiagonal(diagonal, sub_diagonal, Eigen::ComputeEigenvectors);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("Gauss-Legendre rule: the Jacobi eigenproblem did not converge for " +
                             std::to_string(nodes) + " nodes");
  }
  std::vector<double> x(static_cast<std::size_t>(nodes));
  for (Eigen::Index i = 0; i < n; ++i) {
    x[static_cast<std::size_t>(i)] = solver.eigenvalues()(i);  // ascending
  }
  // Newton polishing on P_n, then w = 2 / ((1 - x^2) P_n'(x)^2).
  for (std::size_t i = 0; i < x.size(); ++i) {
    double xi = x[i];
    for (int iteration = 0; iteration < 3; ++iteration) {
      double p = 0.0;
      double dp = 0.0;
      legendre(nodes, xi, &p, &dp);
      xi -= p / dp;
    }
    x[i] = xi;
  }
  // Enforce the exact symmetry x_i = -x_{n-1-i}, w_i = w_{n-1-i}.
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t j = x.size() - 1 - i;
    const double xi = 0.5 * (x[i] - x[j]);
    double p = 0.0;
    double dp = 0.0;
    legendre(nodes, xi, &p, &dp);
    rule.nodes[i] = (i == j) ? 0.0 : xi;
    rule.weights[i] = 2.0 / ((1.0 - xi * xi) * dp * dp);
  }
  for (std::size_t i = 0; i < x.size() / 2; ++i) {
    const std::size_t j = x.size() - 1 - i;
    const double w = 0.5 * (rule.weights[i] + rule.weights[j]);
    rule.weights[i] = w;
    rule.weights[j] = w;
  }
  return rule;
}

}  // namespace sins::sim
