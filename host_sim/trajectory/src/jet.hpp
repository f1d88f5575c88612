// Truncated Taylor series in time ("jets") and small 3-vectors and 3x3 matrices over any scalar.
//
// A Jet<K> holds the Taylor coefficients c[k] = x^(k)(t) / k! of a quantity x at one instant,
// k = 0..K. Arithmetic and the elementary functions below propagate them exactly (up to rounding):
// this is forward-mode automatic differentiation of order K, so every velocity, acceleration and
// angular rate of the trajectory is an exact derivative of the positions and attitudes it reports,
// never a finite difference.
//
// Recurrences (standard Taylor arithmetic, e.g. Griewank & Walther, "Evaluating Derivatives",
// ch. 13): with a = sum a_k t^k, b = sum b_k t^k,
//   (a b)_k = sum_{j<=k} a_j b_{k-j}
//   (a / b)_k = (a_k - sum_{j=1..k} b_j (a/b)_{k-j}) / b_0
//   sqrt:  r_k = (a_k - sum_{j=1..k-1} r_j r_{k-j}) / (2 r_0)
//   sin/cos (s, c of a):  s_k = (1/k) sum_{j=1..k} j a_j c_{k-j},  c_k = -(1/k) sum j a_j s_{k-j}
//   atan:  y' (1 + a^2) = a'  =>  y_{k} = (k a_k - sum_{j=1..k-1} j y_j b_{k-j}) / (k b_0),
//          b = 1 + a^2.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace sins::sim::detail {

template <int K>
struct Jet {
  static_assert(K >= 0, "a jet has at least its value");
  static constexpr std::size_t order = static_cast<std::size_t>(K);
  std::array<double, order + 1> c{};

  Jet() = default;
  // A constant: its time derivatives are zero.
  Jet(double value) { c[0] = value; }  // NOLINT(google-explicit-constructor): constants mix in
  // The independent variable t at value t0: t = t0 + 1 * (t - t0).
  static Jet variable(double value) {
    Jet j(value);
    if constexpr (K >= 1) {
      j.c[1] = 1.0;
    }
    return j;
  }
  // The k-th time derivative: k! c[k].
  [[nodiscard]] double derivative(int k) const {
    double factorial = 1.0;
    for (int i = 2; i <= k; ++i) {
      factorial *= static_cast<double>(i);
    }
    return factorial * c[static_cast<std::size_t>(k)];
  }
};

inline double value(double x) {
  return x;
}
template <int K>
double value(const Jet<K>& x) {
  return x.c[0];
}

template <int K>
Jet<K> operator+(const Jet<K>& a, const Jet<K>& b) {
  Jet<K> r;
  for (std::size_t k = 0; k <= Jet<K>::order; ++k) {
    r.c[k] = a.c[k] + b.c[k];
  }
  return r;
}
template <int K>
Jet<K> operator-(const Jet<K>& a, const Jet<K>& b) {
  Jet<K> r;
  for (std::size_t k = 0; k <= Jet<K>::order; ++k) {
    r.c[k] = a.c[k] - b.c[k];
  }
  return r;
}
template <int K>
Jet<K> operator-(const Jet<K>& a) {
  Jet<K> r;
  for (std::size_t k = 0; k <= Jet<K>::order; ++k) {
    r.c[k] = -a.c[k];
  }
  return r;
}
template <int K>
Jet<K> operator+(const Jet<K>& a, double b) {
  Jet<K> r = a;
  r.c[0] += b;
  return r;
}
template <int K>
Jet<K> operator+(double a, const Jet<K>& b) {
  return b + a;
}
template <int K>
Jet<K> operator-(const Jet<K>& a, double b) {
  Jet<K> r = a;
  r.c[0] -= b;
  return r;
}
template <int K>
Jet<K> operator-(double a, const Jet<K>& b) {
  Jet<K> r = -b;
  r.c[0] += a;
  return r;
}
template <int K>
Jet<K> operator*(const Jet<K>& a, double b) {
  Jet<K> r;
  for (std::size_t k = 0; k <= Jet<K>::order; ++k) {
    r.c[k] = a.c[k] * b;
  }
  return r;
}
template <int K>
Jet<K> operator*(double a, const Jet<K>& b) {
  return b * a;
}
template <int K>
Jet<K> operator/(const Jet<K>& a, double b) {
  Jet<K> r;
  for (std::size_t k = 0; k <= Jet<K>::order; ++k) {
    r.c[k] = a.c[k] / b;
  }
  return r;
}
// Cauchy product.
template <int K>
Jet<K> operator*(const Jet<K>& a, const Jet<K>& b) {
  Jet<K> r;
  for (std::size_t k = 0; k <= Jet<K>::order; ++k) {
    double sum = 0.0;
    for (std::size_t j = 0; j <= k; ++j) {
      sum += a.c[j] * b.c[k - j];
    }
    r.c[k] = sum;
  }
  return r;
}
template <int K>
Jet<K> operator/(const Jet<K>& a, const Jet<K>& b) {
  Jet<K> r;
  for (std::size_t k = 0; k <= Jet<K>::order; ++k) {
    double sum = a.c[k];
    for (std::size_t j = 1; j <= k; ++j) {
      sum -= b.c[j] * r.c[k - j];
    }
    r.c[k] = sum / b.c[0];
  }
  return r;
}
template <int K>
Jet<K> operator/(double a, const Jet<K>& b) {
  return Jet<K>(a) / b;
}
template <int K>
Jet<K>& operator+=(Jet<K>& a, const Jet<K>& b) {
  a = a + b;
  return a;
}
template <int K>
Jet<K>& operator-=(Jet<K>& a, const Jet<K>& b) {
  a = a - b;
  return a;
}

template <int K>
Jet<K> sqrt(const Jet<K>& a) {
  Jet<K> r;
  r.c[0] = std::sqrt(a.c[0]);
  for (std::size_t k = 1; k <= Jet<K>::order; ++k) {
    double sum = a.c[k];
    for (std::size_t j = 1; j < k; ++j) {
      sum -= r.c[j] * r.c[k - j];
    }
    r.c[k] = sum / (2.0 * r.c[0]);
  }
  return r;
}

// sin and cos of one argument together.
template <int K>
void sincos(const Jet<K>& a, Jet<K>* s, Jet<K>* c) {
  s->c[0] = std::sin(a.c[0]);
  c->c[0] = std::cos(a.c[0]);
  for (std::size_t k = 1; k <= Jet<K>::order; ++k) {
    double ss = 0.0;
    double cc = 0.0;
    for (std::size_t j = 1; j <= k; ++j) {
      const double ja = static_cast<double>(j) * a.c[j];
      ss += ja * c->c[k - j];
      cc -= ja * s->c[k - j];
    }
    s->c[k] = ss / static_cast<double>(k);
    c->c[k] = cc / static_cast<double>(k);
  }
}
inline void sincos(double a, double* s, double* c) {
  *s = std::sin(a);
  *c = std::cos(a);
}
template <int K>
Jet<K> sin(const Jet<K>& a) {
  Jet<K> s;
  Jet<K> c;
  sincos(a, &s, &c);
  return s;
}
template <int K>
Jet<K> cos(const Jet<K>& a) {
  Jet<K> s;
  Jet<K> c;
  sincos(a, &s, &c);
  return c;
}

template <int K>
Jet<K> atan(const Jet<K>& a) {
  const Jet<K> b = 1.0 + a * a;
  Jet<K> y;
  y.c[0] = std::atan(a.c[0]);
  for (std::size_t k = 1; k <= Jet<K>::order; ++k) {
    double sum = static_cast<double>(k) * a.c[k];
    for (std::size_t j = 1; j < k; ++j) {
      sum -= static_cast<double>(j) * y.c[j] * b.c[k - j];
    }
    y.c[k] = sum / (static_cast<double>(k) * b.c[0]);
  }
  return y;
}

// 3-vectors and row-major 3x3 matrices over double or a jet.
template <class T>
struct Vec3 {
  T x{};
  T y{};
  T z{};
};

template <class T>
Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T, class S>
Vec3<T> operator*(const S& s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T norm(const Vec3<T>& a) {
  using std::sqrt;
  return sqrt(dot(a, a));
}
template <class T>
Vec3<T> normalized(const Vec3<T>& a) {
  const T inv = 1.0 / norm(a);
  return inv * a;
}

template <class T>
struct Mat3 {
  T m[3][3]{};
  static Mat3 identity() {
    Mat3 r;
    r.m[0][0] = 1.0;
    r.m[1][1] = 1.0;
    r.m[2][2] = 1.0;
    return r;
  }
  // The matrix whose columns are a, b, c.
  static Mat3 from_columns(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c) {
    Mat3 r;
    r.m[0][0] = a.x;
    r.m[1][0] = a.y;
    r.m[2][0] = a.z;
    r.m[0][1] = b.x;
    r.m[1][1] = b.y;
    r.m[2][1] = b.z;
    r.m[0][2] = c.x;
    r.m[1][2] = c.y;
    r.m[2][2] = c.z;
    return r;
  }
  [[nodiscard]] Vec3<T> column(int j) const { return {m[0][j], m[1][j], m[2][j]}; }
};

template <class T>
Mat3<T> operator*(const Mat3<T>& a, const Mat3<T>& b) {
  Mat3<T> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    }
  }
  return r;
}
template <class T>
Vec3<T> operator*(const Mat3<T>& a, const Vec3<T>& v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
          a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

// Elementary rotations of the body about its own axes (B: x forward, y up, z right), as the matrix
// that maps rotated-frame vectors into the frame before the rotation (right-hand rule):
//   rot_x(a): roll by a, right wing down positive (z goes to -y sin a);
//   rot_y(a): about up; a heading change of +psi (to the right) is rot_y(-psi);
//   rot_z(a): pitch by a, nose up positive (x goes to +y sin a).
template <class T>
Mat3<T> rot_x(const T& a) {
  T s;
  T c;
  sincos(a, &s, &c);
  Mat3<T> r;
  r.m[0][0] = 1.0;
  r.m[1][1] = c;
  r.m[1][2] = -s;
  r.m[2][1] = s;
  r.m[2][2] = c;
  return r;
}
template <class T>
Mat3<T> rot_y(const T& a) {
  T s;
  T c;
  sincos(a, &s, &c);
  Mat3<T> r;
  r.m[1][1] = 1.0;
  r.m[0][0] = c;
  r.m[0][2] = s;
  r.m[2][0] = -s;
  r.m[2][2] = c;
  return r;
}
template <class T>
Mat3<T> rot_z(const T& a) {
  T s;
  T c;
  sincos(a, &s, &c);
  Mat3<T> r;
  r.m[2][2] = 1.0;
  r.m[0][0] = c;
  r.m[0][1] = -s;
  r.m[1][0] = s;
  r.m[1][1] = c;
  return r;
}

// Taylor coefficient k of every entry (a plain double vector/matrix).
template <int K>
Vec3<double> coeff(const Vec3<Jet<K>>& v, int k) {
  return {v.x.c[static_cast<std::size_t>(k)], v.y.c[static_cast<std::size_t>(k)],
          v.z.c[static_cast<std::size_t>(k)]};
}
template <int K>
Mat3<double> coeff(const Mat3<Jet<K>>& a, int k) {
  Mat3<double> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = a.m[i][j].c[static_cast<std::size_t>(k)];
    }
  }
  return r;
}

}  // namespace sins::sim::detail
