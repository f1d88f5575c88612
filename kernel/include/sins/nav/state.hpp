// Navigation state, initial conditions and the outputs derived from the state on request.
//
// Frames and conventions: docs/seed-algorithm.md. C_XY maps vectors from X into Y. N is the
// wander-azimuth frame (x_N = cos(delta) E + sin(delta) N, z_N = Up), B the body frame (x forward,
// y up, z right), E the Earth-fixed frame.
#pragma once

#include "sins/math/fixed_math.hpp"
#include "sins/math/float_math.hpp"
#include "sins/math/mat3.hpp"
#include "sins/math/vec3.hpp"
#include "sins/scalar/ieee_bits.hpp"
#include "sins/scalar/traits.hpp"

#include <cstdint>
#include <type_traits>

namespace sins::nav {

// The integrated state: attitude C_BN, position C_NE, velocity V^N relative to the Earth, height H.
template <class P>
struct NavState {
  math::Mat3<typename P::dcm> c_bn;
  math::Mat3<typename P::dcm> c_ne;
  math::Vec3<typename P::vel> v_n_mps;
  typename P::height h_m;
};

// A navigation solution in geographic terms (docs/seed-algorithm.md, "State"). Angles in rad:
// latitude, longitude, wander angle delta, and true heading (clockwise from north), pitch (nose up)
// and roll (right wing down); velocity in ENU.
template <class P>
struct Geographic {
  typename P::angle lat_rad;
  typename P::angle lon_rad;
  typename P::angle wander_rad;
  typename P::height h_m;
  typename P::vel v_east_mps;
  typename P::vel v_north_mps;
  typename P::vel v_up_mps;
  typename P::angle heading_rad;
  typename P::angle pitch_rad;
  typename P::angle roll_rad;
};

// Where the navigation starts.
template <class P>
using InitialConditions = Geographic<P>;

// The navigation solution, with the fixed-point status.
template <class P>
struct NavOutputs : Geographic<P> {
  // sins::FixedStatus bits raised since the navigation started (overflow, divide_by_zero,
  // invalid): non-zero means some fixed-point value saturated and the solution is suspect.
  std::uint32_t status;
};

// C_NE from latitude, longitude and wander angle: C_NE = C_GE C_NG with the ENU axes of G
//   E = (-sin lon, cos lon, 0), N = (-sin lat cos lon, -sin lat sin lon, cos lat),
//   U = (cos lat cos lon, cos lat sin lon, sin lat)  (columns of C_GE),
// and C_NG = [[cos d, -sin d, 0], [sin d, cos d, 0], [0, 0, 1]].
template <class P>
[[nodiscard]] constexpr math::Mat3<typename P::dcm> position_matrix(typename P::angle lat_rad,
                                                                    typename P::angle lon_rad,
                                                                    typename P::angle wander_rad) {
  using D = typename P::dcm;
  const auto lat = math::sincos(lat_rad);
  const auto lon = math::sincos(lon_rad);
  const auto wan = math::sincos(wander_rad);
  const D sp = scalar_cast<D>(lat.sin);
  const D cp = scalar_cast<D>(lat.cos);
  const D sl = scalar_cast<D>(lon.sin);
  const D cl = scalar_cast<D>(lon.cos);
  const D sd = scalar_cast<D>(wan.sin);
  const D cd = scalar_cast<D>(wan.cos);
  const math::Mat3<D> c_ge{{{-sl, -sp * cl, cp * cl}, {cl, -sp * sl, cp * sl}, {D{}, cp, sp}}};
  const math::Mat3<D> c_ng{{{cd, -sd, D{}}, {sd, cd, D{}}, {D{}, D{}, lit<D>("1")}}};
  return c_ge * c_ng;
}

// C_BG from heading psi, pitch theta, roll gamma. Its columns are the body axes in ENU:
//   x_B = (cos th sin psi, cos th cos psi, sin th)
//   y_B = cos g (-sin th sin psi, -sin th cos psi, cos th) + sin g (cos psi, -sin psi, 0)
//   z_B = cos g (cos psi, -sin psi, 0) - sin g (-sin th sin psi, -sin th cos psi, cos th)
// (level heading frame, then pitch about z_B, then roll about x_B), so that the output formulas of
// docs/seed-algorithm.md give back psi, theta and gamma.
template <class P>
[[nodiscard]] constexpr math::Mat3<typename P::dcm> body_to_geographic(
    typename P::angle heading_rad, typename P::angle pitch_rad, typename P::angle roll_rad) {
  using D = typename P::dcm;
  const auto psi = math::sincos(heading_rad);
  const auto th = math::sincos(pitch_rad);
  const auto ga = math::sincos(roll_rad);
  const D s_psi = scalar_cast<D>(psi.sin);
  const D c_psi = scalar_cast<D>(psi.cos);
  const D s_th = scalar_cast<D>(th.sin);
  const D c_th = scalar_cast<D>(th.cos);
  const D s_ga = scalar_cast<D>(ga.sin);
  const D c_ga = scalar_cast<D>(ga.cos);
  const math::Vec3<D> x_b{{c_th * s_psi, c_th * c_psi, s_th}};
  const math::Vec3<D> up_pitched{{-s_th * s_psi, -s_th * c_psi, c_th}};
  const math::Vec3<D> right_level{{c_psi, -s_psi, D{}}};
  const math::Vec3<D> y_b = c_ga * up_pitched + s_ga * right_level;
  const math::Vec3<D> z_b = c_ga * right_level - s_ga * up_pitched;
  return {{{x_b.v[0], y_b.v[0], z_b.v[0]},
           {x_b.v[1], y_b.v[1], z_b.v[1]},
           {x_b.v[2], y_b.v[2], z_b.v[2]}}};
}

// The state at the initial conditions: C_BN = C_NG^T C_BG, V^N = C_NG^T V^G.
template <class P>
[[nodiscard]] constexpr NavState<P> initial_state(const InitialConditions<P>& ic) {
  using D = typename P::dcm;
  using V = typename P::vel;
  const auto wan = math::sincos(ic.wander_rad);
  const D sd = scalar_cast<D>(wan.sin);
  const D cd = scalar_cast<D>(wan.cos);
  const math::Mat3<D> c_gn{{{cd, sd, D{}}, {-sd, cd, D{}}, {D{}, D{}, lit<D>("1")}}};
  NavState<P> s{};
  s.c_ne = position_matrix<P>(ic.lat_rad, ic.lon_rad, ic.wander_rad);
  s.c_bn = c_gn * body_to_geographic<P>(ic.heading_rad, ic.pitch_rad, ic.roll_rad);
  // V1 = cos d V_E + sin d V_N, V2 = -sin d V_E + cos d V_N, V3 = V_U
  s.v_n_mps = {{sins::mul<V>(cd, ic.v_east_mps) + sins::mul<V>(sd, ic.v_north_mps),
                sins::mul<V>(cd, ic.v_north_mps) - sins::mul<V>(sd, ic.v_east_mps), ic.v_up_mps}};
  s.h_m = ic.h_m;
  return s;
}

// Geographic outputs from the state (docs/seed-algorithm.md, "State"); computed on request, never
// inside the step.
template <class P>
[[nodiscard]] constexpr NavOutputs<P> outputs(const NavState<P>& s) {
  using D = typename P::dcm;
  using A = typename P::angle;
  using V = typename P::vel;
  const auto& c = s.c_ne.m;
  NavOutputs<P> out{};
  const D horizontal = math::hypot(c[0][2], c[1][2]);  // cos(lat), precise near the poles
  out.lat_rad = math::atan2(scalar_cast<A>(c[2][2]), scalar_cast<A>(horizontal));
  out.lon_rad = math::atan2(scalar_cast<A>(c[1][2]), scalar_cast<A>(c[0][2]));
  out.wander_rad = math::atan2(scalar_cast<A>(c[2][0]), scalar_cast<A>(c[2][1]));
  out.h_m = s.h_m;

  const auto wan = math::sincos(out.wander_rad);
  const D sd = scalar_cast<D>(wan.sin);
  const D cd = scalar_cast<D>(wan.cos);
  const auto& v = s.v_n_mps.v;
  out.v_east_mps = sins::mul<V>(cd, v[0]) - sins::mul<V>(sd, v[1]);
  out.v_north_mps = sins::mul<V>(sd, v[0]) + sins::mul<V>(cd, v[1]);
  out.v_up_mps = v[2];

  // C_BG = C_NG C_BN; only its first column and third row are needed.
  const auto& b = s.c_bn.m;
  const D g00 = cd * b[0][0] - sd * b[1][0];
  const D g10 = sd * b[0][0] + cd * b[1][0];
  const D g20 = b[2][0];
  const D g21 = b[2][1];
  const D g22 = b[2][2];
  out.heading_rad = math::atan2(scalar_cast<A>(g00), scalar_cast<A>(g10));
  out.pitch_rad = math::atan2(scalar_cast<A>(g20), scalar_cast<A>(math::hypot(g00, g10)));
  out.roll_rad = math::atan2(scalar_cast<A>(-g22), scalar_cast<A>(g21));
  return out;
}

// The solution as the navigation frame carries it (docs/nav-frame.md): position in binary64,
// velocity and the four angles in binary32, and the fixed-point status (as NavOutputs).
struct FrameOutputs {
  double lat_rad;
  double lon_rad;
  double h_m;
  float v_east_mps;
  float v_north_mps;
  float v_up_mps;
  float heading_rad;
  float pitch_rad;
  float roll_rad;
  float wander_rad;
  std::uint32_t status;
};

// The outputs the navigation frame carries, each computed in the precision the frame carries it
// in. Latitude, longitude and height are binary64 in the frame: outputs()' values, rounded once
// to binary64. Velocity and the four angles are binary32 in the frame: for the f32 preset they
// are outputs()' own; for every other preset they are computed in binary32, from the state's
// elements rounded once to binary32 (to_binary32: the IEEE conversion of a double, integer
// arithmetic for fixed point), by the same formulas as outputs(). On a processor whose FPU is
// single precision that replaces software binary64 and 64-bit fixed-point arithmetic by the FPU,
// with the same bits on every target; the result is within a few binary32 ulp of outputs()
// rounded to binary32 (tests/kernel/test_nav_cycle.cpp). The status is left 0 (the navigator
// sets it).
template <class P>
[[nodiscard]] constexpr FrameOutputs frame_outputs(const NavState<P>& s) {
  constexpr bool binary32 = std::is_same_v<typename P::dcm, float> &&
                            std::is_same_v<typename P::angle, float> &&
                            std::is_same_v<typename P::vel, float>;
  FrameOutputs out{};
  if constexpr (binary32) {
    const NavOutputs<P> o = outputs<P>(s);
    out.lat_rad = to_binary64(o.lat_rad);
    out.lon_rad = to_binary64(o.lon_rad);
    out.h_m = to_binary64(o.h_m);
    out.v_east_mps = o.v_east_mps;
    out.v_north_mps = o.v_north_mps;
    out.v_up_mps = o.v_up_mps;
    out.heading_rad = o.heading_rad;
    out.pitch_rad = o.pitch_rad;
    out.roll_rad = o.roll_rad;
    out.wander_rad = o.wander_rad;
  } else {
    // Position: outputs()' formulas in P.
    using D = typename P::dcm;
    using A = typename P::angle;
    const auto& c = s.c_ne.m;
    const D horizontal = math::hypot(c[0][2], c[1][2]);  // cos(lat), precise near the poles
    out.lat_rad = to_binary64(math::atan2(scalar_cast<A>(c[2][2]), scalar_cast<A>(horizontal)));
    out.lon_rad = to_binary64(math::atan2(scalar_cast<A>(c[1][2]), scalar_cast<A>(c[0][2])));
    out.h_m = to_binary64(s.h_m);

    // Velocity and angles: outputs()' formulas in binary32.
    using F = float;
    const F wander = math::atan2(to_binary32(c[2][0]), to_binary32(c[2][1]));
    const auto wan = math::sincos(wander);
    const F sd = wan.sin;
    const F cd = wan.cos;
    const F v0 = to_binary32(s.v_n_mps.v[0]);
    const F v1 = to_binary32(s.v_n_mps.v[1]);
    out.wander_rad = wander;
    out.v_east_mps = cd * v0 - sd * v1;
    out.v_north_mps = sd * v0 + cd * v1;
    out.v_up_mps = to_binary32(s.v_n_mps.v[2]);

    // C_BG = C_NG C_BN; only its first column and third row are needed.
    const auto& b = s.c_bn.m;
    const F b00 = to_binary32(b[0][0]);
    const F b10 = to_binary32(b[1][0]);
    const F g00 = cd * b00 - sd * b10;
    const F g10 = sd * b00 + cd * b10;
    out.heading_rad = math::atan2(g00, g10);
    out.pitch_rad = math::atan2(to_binary32(b[2][0]), math::hypot(g00, g10));
    out.roll_rad = math::atan2(-to_binary32(b[2][2]), to_binary32(b[2][1]));
  }
  return out;
}

}  // namespace sins::nav
