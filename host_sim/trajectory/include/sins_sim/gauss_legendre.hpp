// Gauss-Legendre quadrature rules on [-1, 1], computed (not tabulated).
//
// The nodes are the eigenvalues of the symmetric tridiagonal Jacobi matrix of the Legendre
// polynomials (off-diagonal beta_k = k / sqrt(4 k^2 - 1), k = 1..n-1) and the weights 2 v_0^2 from
// the first components of its normalised eigenvectors (Golub & Welsch, Math. Comp. 23, 1969). Each
// node is then polished by Newton's method on P_n (three-term recurrence) and the weight recomputed
// as w = 2 / ((1 - x^2) P_n'(x)^2), which brings both to the rounding level of double.
#pragma once

#include <vector>

namespace sins::sim {

struct GaussLegendreRule {
  std::vector<double> nodes;    // ascending, in (-1, 1), symmetric about 0
  std::vector<double> weights;  // positive, summing to 2
};

// The n-point rule, exact for polynomials of degree <= 2n - 1. Throws std::invalid_argument for
// n < 1 or n > 1024.
GaussLegendreRule gauss_legendre_rule(int nodes);

}  // namespace sins::sim
