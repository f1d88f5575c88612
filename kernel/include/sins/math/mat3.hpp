// 3x3 matrices for every kernel scalar (float, double, sins::Fixed): direction cosine matrices,
// skew-symmetric cross-product matrices, outer products.
//
// Mat3<T> is a public aggregate holding T m[3][3] in row-major order (m[row][column]):
// trivially copyable when T is, no constructors, no heap, no virtual functions, usable in constant
// expressions. Mat3<double>{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}} builds one; Mat3<T>{} is zero.
//
// Evaluation order (the same bits on every compiler; -ffp-contract=off):
//   element-wise ops   each element on its own, one rounding per element;
//   A * v              r_i  = (A_i0*v0 + A_i1*v1) + A_i2*v2
//   A * B              C_ij = (A_i0*B_0j + A_i1*B_1j) + A_i2*B_2j
//   transpose_mul(A,B) C_ij = (A_0i*B_0j + A_1i*B_1j) + A_2i*B_2j      (A^T B)
//   mul_transpose(A,B) C_ij = (A_i0*B_j0 + A_i1*B_j1) + A_i2*B_j2      (A B^T)
//   transpose_mul(A,v) r_i  = (A_0i*v0 + A_1i*v1) + A_2i*v2            (A^T v)
// all through detail::sum_of_products (vec3.hpp). The transpose products read the elements of A
// or B in transposed order instead of forming a transposed copy, and give exactly the bits of
// transpose(A) * B, A * transpose(B) and transpose(A) * v.
#pragma once

#include <concepts>
#include <cstddef>
#include <type_traits>

#include "sins/math/common.hpp"
#include "sins/math/vec3.hpp"
#include "sins/scalar/traits.hpp"

namespace sins::math {

template <Scalar T>
struct Mat3 {
  using value_type = T;

  T m[3][3];

  // Element (row, column); no range check.
  [[nodiscard]] constexpr T& operator()(std::size_t row, std::size_t col) { return m[row][col]; }
  [[nodiscard]] constexpr const T& operator()(std::size_t row, std::size_t col) const {
    return m[row][col];
  }
};

namespace detail {

// The matrix whose element (i, j) is f(i, j), elements produced row by row. For floating-point
// elements always inlined, so that a matrix function (a product, say) holds the arithmetic of its
// nine elements itself instead of handing f to a separately compiled copy of this one: faster on
// x86-64 (bench/sins_bench, step) and fewer instructions on the Cortex-M4F. For fixed-point
// elements, whose arithmetic is long, inlining only adds code, and it is left to the compiler.
template <Scalar T, class F>
requires std::is_floating_point_v<T>
[[nodiscard, gnu::always_inline]] constexpr Mat3<T> generate_mat3(F f) {
  return {{{f(0U, 0U), f(0U, 1U), f(0U, 2U)},
           {f(1U, 0U), f(1U, 1U), f(1U, 2U)},
           {f(2U, 0U), f(2U, 1U), f(2U, 2U)}}};
}

template <Scalar T, class F>
requires(!std::is_floating_point_v<T>) [[nodiscard]] constexpr Mat3<T> generate_mat3(F f) {
  return {{{f(0U, 0U), f(0U, 1U), f(0U, 2U)},
           {f(1U, 0U), f(1U, 1U), f(1U, 2U)},
           {f(2U, 0U), f(2U, 1U), f(2U, 2U)}}};
}

}  // namespace detail

// sum += increment element by element, the rounding of each element's sum carried in residual
// (add_compensated, common.hpp). Worked on copies, so that the compiler keeps the nine sums in
// registers instead of storing and reloading each element of the caller's matrices.
template <std::floating_point T>
[[gnu::always_inline]] constexpr void add_compensated(Mat3<T>& sum, const Mat3<T>& increment,
                                                      Mat3<T>& residual) {
  Mat3<T> s = sum;
  Mat3<T> r = residual;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      add_compensated(s.m[i][j], increment.m[i][j], r.m[i][j]);
    }
  }
  sum = s;
  residual = r;
}

// A == B: every element compares equal.
template <Scalar T>
[[nodiscard]] constexpr bool operator==(const Mat3<T>& a, const Mat3<T>& b) {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      if (!(a.m[i][j] == b.m[i][j])) {
        return false;
      }
    }
  }
  return true;
}

// The identity matrix I.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> identity() {
  constexpr T one = lit<T>("1");
  constexpr T zero{};
  return {{{one, zero, zero}, {zero, one, zero}, {zero, zero, one}}};
}

// The matrix with rows r0, r1, r2.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> from_rows(const Vec3<T>& r0, const Vec3<T>& r1, const Vec3<T>& r2) {
  return {{{r0.v[0], r0.v[1], r0.v[2]}, {r1.v[0], r1.v[1], r1.v[2]}, {r2.v[0], r2.v[1], r2.v[2]}}};
}

// Row i of A.
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> row(const Mat3<T>& a, std::size_t i) {
  return {{a.m[i][0], a.m[i][1], a.m[i][2]}};
}

// Column j of A.
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> column(const Mat3<T>& a, std::size_t j) {
  return {{a.m[0][j], a.m[1][j], a.m[2][j]}};
}

// A + B, element-wise.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> operator+(const Mat3<T>& a, const Mat3<T>& b) {
  return detail::generate_mat3<T>(
      [&](std::size_t i, std::size_t j) { return a.m[i][j] + b.m[i][j]; });
}

// A - B, element-wise.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> operator-(const Mat3<T>& a, const Mat3<T>& b) {
  return detail::generate_mat3<T>(
      [&](std::size_t i, std::size_t j) { return a.m[i][j] - b.m[i][j]; });
}

// -A, element-wise.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> operator-(const Mat3<T>& a) {
  return detail::generate_mat3<T>([&](std::size_t i, std::size_t j) { return -a.m[i][j]; });
}

// s * A: each element s * A_ij, rounded once.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> operator*(T s, const Mat3<T>& a) {
  return detail::generate_mat3<T>([&](std::size_t i, std::size_t j) { return s * a.m[i][j]; });
}

// A * s, the same products as s * A.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> operator*(const Mat3<T>& a, T s) {
  return s * a;
}

// A^T: (A^T)_ij = A_ji (exact).
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> transpose(const Mat3<T>& a) {
  return detail::generate_mat3<T>([&](std::size_t i, std::size_t j) { return a.m[j][i]; });
}

// A v: r_i = (A_i0*v0 + A_i1*v1) + A_i2*v2.
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> operator*(const Mat3<T>& a, const Vec3<T>& v) {
  return {{detail::sum_of_products(a.m[0][0], v.v[0], a.m[0][1], v.v[1], a.m[0][2], v.v[2]),
           detail::sum_of_products(a.m[1][0], v.v[0], a.m[1][1], v.v[1], a.m[1][2], v.v[2]),
           detail::sum_of_products(a.m[2][0], v.v[0], a.m[2][1], v.v[1], a.m[2][2], v.v[2])}};
}

// A^T v: r_i = (A_0i*v0 + A_1i*v1) + A_2i*v2, without forming A^T.
template <Scalar T>
[[nodiscard]] constexpr Vec3<T> transpose_mul(const Mat3<T>& a, const Vec3<T>& v) {
  return {{detail::sum_of_products(a.m[0][0], v.v[0], a.m[1][0], v.v[1], a.m[2][0], v.v[2]),
           detail::sum_of_products(a.m[0][1], v.v[0], a.m[1][1], v.v[1], a.m[2][1], v.v[2]),
           detail::sum_of_products(a.m[0][2], v.v[0], a.m[1][2], v.v[1], a.m[2][2], v.v[2])}};
}

namespace detail {
#if defined(__x86_64__) && defined(__SSE2__)
// x86-64: A B with SSE2 vectors, the same operations in the same order as the scalar form,
// (A_i0 B_0j + A_i1 B_1j) + A_i2 B_2j, one lane per column j, so the same bits, in fewer
// instructions than the compiler's own vectorisation of the scalar form. binary64: columns 0 and
// 1 as one pair, column 2 on its own; binary32: a row of B in one vector of four (the fourth lane
// zero, its result unused).
using DoublePair = double __attribute__((vector_size(16)));
using FloatQuad = float __attribute__((vector_size(16)));

[[nodiscard, gnu::always_inline]] inline Mat3<double> mat_mul_lanes(const Mat3<double>& a,
                                                                    const Mat3<double>& b) {
  DoublePair b_row[3];
  for (std::size_t k = 0; k < 3; ++k) {
    __builtin_memcpy(&b_row[k], &b.m[k][0], sizeof(DoublePair));
  }
  Mat3<double> c;
  for (std::size_t i = 0; i < 3; ++i) {
    const DoublePair a0 = {a.m[i][0], a.m[i][0]};
    const DoublePair a1 = {a.m[i][1], a.m[i][1]};
    const DoublePair a2 = {a.m[i][2], a.m[i][2]};
    const DoublePair c01 = (a0 * b_row[0] + a1 * b_row[1]) + a2 * b_row[2];
    __builtin_memcpy(&c.m[i][0], &c01, sizeof(DoublePair));
    c.m[i][2] = (a.m[i][0] * b.m[0][2] + a.m[i][1] * b.m[1][2]) + a.m[i][2] * b.m[2][2];
  }
  return c;
}

[[nodiscard, gnu::always_inline]] inline Mat3<float> mat_mul_lanes(const Mat3<float>& a,
                                                                   const Mat3<float>& b) {
  FloatQuad b_row[3];
  for (std::size_t k = 0; k < 3; ++k) {
    b_row[k] = FloatQuad{b.m[k][0], b.m[k][1], b.m[k][2], 0.0F};
  }
  Mat3<float> c;
  for (std::size_t i = 0; i < 3; ++i) {
    const FloatQuad a0 = {a.m[i][0], a.m[i][0], a.m[i][0], a.m[i][0]};
    const FloatQuad a1 = {a.m[i][1], a.m[i][1], a.m[i][1], a.m[i][1]};
    const FloatQuad a2 = {a.m[i][2], a.m[i][2], a.m[i][2], a.m[i][2]};
    const FloatQuad c_row = (a0 * b_row[0] + a1 * b_row[1]) + a2 * b_row[2];
    c.m[i][0] = c_row[0];
    c.m[i][1] = c_row[1];
    c.m[i][2] = c_row[2];
  }
  return c;
}
#endif
}  // namespace detail

// A B: C_ij = (A_i0*B_0j + A_i1*B_1j) + A_i2*B_2j.
#if defined(__x86_64__) && defined(__SSE2__)
// x86-64, binary32 and binary64: the product in SSE2 lanes (detail::mat_mul_lanes), always
// inlined, so that the navigation step holds its products itself instead of calling one copy
// and passing each result through memory (bench/sins_bench, step: f64/seed 88-92 -> 78 ns).
template <Scalar T>
requires std::is_floating_point_v<T>
[[nodiscard, gnu::always_inline]] constexpr Mat3<T> operator*(const Mat3<T>& a, const Mat3<T>& b) {
  if (!std::is_constant_evaluated()) {
    return detail::mat_mul_lanes(a, b);
  }
  return detail::generate_mat3<T>([&](std::size_t i, std::size_t j) {
    return detail::sum_of_products(a.m[i][0], b.m[0][j], a.m[i][1], b.m[1][j], a.m[i][2],
                                   b.m[2][j]);
  });
}
#endif

template <Scalar T>
[[nodiscard]] constexpr Mat3<T> operator*(const Mat3<T>& a, const Mat3<T>& b) {
  return detail::generate_mat3<T>([&](std::size_t i, std::size_t j) {
    return detail::sum_of_products(a.m[i][0], b.m[0][j], a.m[i][1], b.m[1][j], a.m[i][2],
                                   b.m[2][j]);
  });
}

// The rounding residuals of the nine elements of a product with error feedback.
struct ProductResidual {
  RoundingResidual element[3][3];
};

// A B with each element's rounding carried to the next call (sins::sum_of_products_with_feedback):
// for a matrix multiplied step after step by a nearly constant factor, whose roundings would
// otherwise repeat. Fixed point only; floating point gives A B as written and leaves the
// residuals alone.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> mul_with_feedback(const Mat3<T>& a, const Mat3<T>& b,
                                                  ProductResidual& residual) {
  if constexpr (is_fixed_v<T>) {
    // The element function always inlined, so that each of the nine has its indices as constants
    // (the q64 step on x86-64, bench/cycle_cost: 7 928 instructions, 8 100 with a loop).
    return detail::generate_mat3<T>([&](std::size_t i,
                                        std::size_t j) __attribute__((always_inline)) {
      return sins::sum_of_products_with_feedback<T>(a.m[i][0], b.m[0][j], a.m[i][1], b.m[1][j],
                                                    a.m[i][2], b.m[2][j], residual.element[i][j]);
    });
  } else {
    (void)residual;
    return a * b;
  }
}

// A^T B: C_ij = (A_0i*B_0j + A_1i*B_1j) + A_2i*B_2j, without forming A^T.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> transpose_mul(const Mat3<T>& a, const Mat3<T>& b) {
  return detail::generate_mat3<T>([&](std::size_t i, std::size_t j) {
    return detail::sum_of_products(a.m[0][i], b.m[0][j], a.m[1][i], b.m[1][j], a.m[2][i],
                                   b.m[2][j]);
  });
}

// A B^T: C_ij = (A_i0*B_j0 + A_i1*B_j1) + A_i2*B_j2 (row i of A dot row j of B), without
// forming B^T. For A == B the result is exactly symmetric, because the products commute.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> mul_transpose(const Mat3<T>& a, const Mat3<T>& b) {
  return detail::generate_mat3<T>([&](std::size_t i, std::size_t j) {
    return detail::sum_of_products(a.m[i][0], b.m[j][0], a.m[i][1], b.m[j][1], a.m[i][2],
                                   b.m[j][2]);
  });
}

// The cross-product matrix of v, skew(v) w = v x w:
//   skew(v) = [[0, -v2, v1], [v2, 0, -v0], [-v1, v0, 0]].
// See cross() in vec3.hpp for when skew(v) * w and cross(v, w) have identical bits.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> skew(const Vec3<T>& v) {
  constexpr T zero{};
  return {{{zero, -v.v[2], v.v[1]}, {v.v[2], zero, -v.v[0]}, {-v.v[1], v.v[0], zero}}};
}

// The outer product a b^T: element (i, j) is a_i * b_j.
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> outer(const Vec3<T>& a, const Vec3<T>& b) {
  return detail::generate_mat3<T>([&](std::size_t i, std::size_t j) { return a.v[i] * b.v[j]; });
}

// One first-order re-orthonormalisation step of a near-orthonormal direction cosine matrix:
//
//   C' = C - 1/2 (C C^T - I) C
//
// Derivation. Any non-singular C factors (polar decomposition) as C = (I + E) R with R orthonormal
// and E symmetric; E is the orthogonality/normality error and R is the attitude it is the
// closest orthonormal matrix to. Then C C^T = (I + E)^2 = I + 2E + E^2 and
//   C' = (I - 1/2 (2E + E^2)) (I + E) R = (I - 3/2 E^2 - 1/2 E^3) R,
// so the step keeps R and leaves the symmetric error E' = -3/2 E^2 + O(E^3): quadratic
// convergence. In terms of the residual e = |C C^T - I| ~ 2|E|, one step takes e to about
// 3/4 e^2 (e = 1e-3 gives 7.5e-7). A rotation error (a skew-symmetric error of R) is not
// observable from C C^T and is left alone. This is the first-order form of the iterative
// orthogonalisation in Bar-Itzhack & Fegley, "Orthogonalization techniques of a direction cosine
// matrix", IEEE Trans. AES-5(5), 1969, and of Bjorck & Bowie, SIAM J. Numer. Anal. 8(2), 1971
// (C (I + 1/2 (I - C^T C)) is the same matrix, since (C C^T) C = C (C^T C)); see also Savage,
// Strapdown Analytics, 2nd ed., sect. 7.1.1.3.
//
// Evaluation: H = 1/2 (C C^T - I) (exactly symmetric; the halving folded into the rounding of
// each row product, detail::half_sum_of_products), then C'_ij = C_ij - (H C)_ij. For floating
// point this is bit for bit C - 1/2 (R C) with R = C C^T - I, since halving is exact.
// Straight-line code: no branches, the same operations on every call. An exactly orthonormal C
// whose products are exact (identity, signed permutations) gives H = 0 and is returned unchanged.
//
// orthonormality_correction(C) is H C, which orthonormalize_step subtracts; it is for a caller that
// subtracts it with its rounding carried (math::add_compensated).
template <Scalar T>
[[nodiscard]] constexpr Mat3<T> orthonormality_correction(const Mat3<T>& c) {
  constexpr T half = lit<T>("0.5");
  // 1/2 (C C^T - I) is symmetric: its six distinct elements are the halved row dot products, and
  // the lower triangle is mirrored.
  const auto half_row_dot = [&](std::size_t i, std::size_t j) {
    return detail::half_sum_of_products(c.m[i][0], c.m[j][0], c.m[i][1], c.m[j][1], c.m[i][2],
                                        c.m[j][2]);
  };
  const T h01 = half_row_dot(0U, 1U);
  const T h02 = half_row_dot(0U, 2U);
  const T h12 = half_row_dot(1U, 2U);
  const Mat3<T> half_residual{{{half_row_dot(0U, 0U) - half, h01, h02},
                               {h01, half_row_dot(1U, 1U) - half, h12},
                               {h02, h12, half_row_dot(2U, 2U) - half}}};
  return half_residual * c;
}

template <Scalar T>
[[nodiscard]] constexpr Mat3<T> orthonormalize_step(const Mat3<T>& c) {
  const Mat3<T> correction = orthonormality_correction(c);
  return detail::generate_mat3<T>(
      [&](std::size_t i, std::size_t j) { return c.m[i][j] - correction.m[i][j]; });
}

// The first-order correction of orthonormalize_step restricted to rows i and j = i + 1 (mod 3),
// written into C, the third row left as it is:
//
//   [r_i' r_j'] = [r_i r_j] - B [r_i r_j],   B = 1/2 [[e_ii, e_ij], [e_ij, e_jj]],
//   e_pq = r_p . r_q - delta_pq.
//
// B is the block of H = 1/2 (C C^T - I) on rows i and j; being symmetric, it stretches those
// rows back to unit length and orthogonality without rotating them (to first order), as
// orthonormalize_step does for the whole matrix: e_ii, e_jj and e_ij go to second order in the
// errors, and the errors of the pair with the third row change at second order only. Visited in
// turn, the pairs (0, 1), (1, 2), (2, 0) correct the whole matrix. (A correction of one row alone,
// r_i - sum_j h_ij r_j, is not symmetric: it rotates the matrix by a quarter of each
// orthogonality error it removes, and on the 10-minute parallel flight of
// tests/kernel/test_nav_seed.cpp those rotations of C_NE moved q64's position by 1e-7 m.)
// Fixed point forms each element as one exactly summed pair of products, rounded once:
// r_ik' = (1 - b_ii) r_ik - b_ij r_jk; floating point, whose 1 - b_ii would round to 1, as
// r_ik - (b_ii r_ik + b_ij r_jk). The pair is an index at run time, and every pair takes the same
// instructions (constant cost).
template <Scalar T>
constexpr void orthonormalize_row_pair(Mat3<T>& c, std::size_t i) {
  const std::size_t j = i == 2U ? 0U : i + 1U;
  const auto half_row_dot = [&](std::size_t p, std::size_t q) {
    return detail::half_sum_of_products(c.m[p][0], c.m[q][0], c.m[p][1], c.m[q][1], c.m[p][2],
                                        c.m[q][2]);
  };
  constexpr T half = lit<T>("0.5");
  const T b_ii = half_row_dot(i, i) - half;
  const T b_ij = half_row_dot(i, j);
  const T b_jj = half_row_dot(j, j) - half;
  for (std::size_t k = 0; k < 3; ++k) {
    const T c_ik = c.m[i][k];
    const T c_jk = c.m[j][k];
    if constexpr (is_fixed_v<T>) {
      constexpr T one = lit<T>("1");
      c.m[i][k] = sins::difference_of_products<T>(one - b_ii, c_ik, b_ij, c_jk);
      c.m[j][k] = sins::difference_of_products<T>(one - b_jj, c_jk, b_ij, c_ik);
    } else {
      c.m[i][k] = c_ik - (b_ii * c_ik + b_ij * c_jk);
      c.m[j][k] = c_jk - (b_ij * c_ik + b_jj * c_jk);
    }
  }
}

}  // namespace sins::math
