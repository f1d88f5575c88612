// Vector and matrix products whose operands and result may be different scalar types.
//
// A fixed-point preset keeps each quantity family in its own format, so a direction-cosine matrix
// times a specific force, or a transport gain times a velocity, names its result format R. Sums of
// products go through sins::sum_of_products<R> and sins::difference_of_products<R> (traits.hpp):
// floating point rounds each product and sums in the order (p0 + p1) + p2, exactly the bits of the
// homogeneous operations in vec3.hpp and mat3.hpp; fixed point rounds the exact sum once.
#pragma once

#include "sins/math/mat3.hpp"
#include "sins/math/vec3.hpp"
#include "sins/scalar/traits.hpp"

namespace sins::math {

// v * s, each component rounded into R.
template <class R, class A, class B>
[[nodiscard]] constexpr Vec3<R> scale_as(const Vec3<A>& v, B s) {
  return {{sins::mul<R>(v.v[0], s), sins::mul<R>(v.v[1], s), sins::mul<R>(v.v[2], s)}};
}

// Component i of a x b in R, for when only one component is needed: (a_j b_k - a_k b_j) with
// j = i + 1, k = i + 2 (mod 3), the same bits as component i of cross_as (which spells its three
// components out, so that they need no index arithmetic).
template <class R, class A, class B>
[[nodiscard]] constexpr R cross_component_as(const Vec3<A>& a, const Vec3<B>& b, int i) {
  const int j = (i + 1) % 3;
  const int k = (i + 2) % 3;
  return sins::difference_of_products<R>(a.v[j], b.v[k], a.v[k], b.v[j]);
}

// a x b in R, same component formulas as cross() in vec3.hpp.
template <class R, class A, class B>
[[nodiscard]] constexpr Vec3<R> cross_as(const Vec3<A>& a, const Vec3<B>& b) {
  return {{sins::difference_of_products<R>(a.v[1], b.v[2], a.v[2], b.v[1]),
           sins::difference_of_products<R>(a.v[2], b.v[0], a.v[0], b.v[2]),
           sins::difference_of_products<R>(a.v[0], b.v[1], a.v[1], b.v[0])}};
}

// M * v in R: r_i = (M_i0*v0 + M_i1*v1) + M_i2*v2.
template <class R, class A, class B>
[[nodiscard]] constexpr Vec3<R> mat_vec(const Mat3<A>& m, const Vec3<B>& v) {
  Vec3<R> r{};
  for (int i = 0; i < 3; ++i) {
    r.v[i] = sins::sum_of_products<R>(m.m[i][0], v.v[0], m.m[i][1], v.v[1], m.m[i][2], v.v[2]);
  }
  return r;
}

}  // namespace sins::math
