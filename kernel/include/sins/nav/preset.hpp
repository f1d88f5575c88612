// Scalar presets: which scalar type holds each family of navigation quantities.
//
// The navigation code is written once against a preset P and names the family of every value it
// computes (P::dcm, P::rate, ...). For f32 and f64 every family is the same floating type. For q64
// each family has its own 64-bit fixed-point format, chosen by the range/resolution analysis in
// docs/fixed-point-formats.md, and a product names its result format (sins::mul<R>(a, b)).
#pragma once

#include <cstdint>

#include "sins/scalar/fixed.hpp"

namespace sins::nav {

// How the navigator keeps C_BN and C_NE orthonormal: a first-order correction on a fixed schedule,
// the same work every step (navigator.hpp has the reasons for each preset's choice).
enum class Orthonormalization : std::uint8_t {
  every_step,         // both matrices, every step
  matrices_in_turn,   // one matrix per step, C_BN and C_NE alternately: each every 2 steps
  row_pairs_in_turn,  // two rows of one matrix per step (math::orthonormalize_row_pair)
};

// One floating type for every family.
template <class Float>
struct FloatPreset {
  using dcm = Float;     // direction cosines, rotation-vector coefficients, dimensionless ratios
  using angle = Float;   // rad: rotation vectors per step, output angles
  using rate = Float;    // rad/s: body and frame rates
  using accel = Float;   // m/s^2: specific force, gravity, Coriolis terms
  using vel = Float;     // m/s: velocity and velocity increments
  using height = Float;  // m: ellipsoidal height
  using time = Float;    // s: the step tau
};

// orthonormalization: the re-orthonormalisation schedule.
struct PresetF32 : FloatPreset<float> {
  static constexpr const char* name = "f32";
  static constexpr Orthonormalization orthonormalization = Orthonormalization::every_step;
};

struct PresetF64 : FloatPreset<double> {
  static constexpr const char* name = "f64";
  static constexpr Orthonormalization orthonormalization = Orthonormalization::matrices_in_turn;
};

// 64-bit fixed point, saturating. Formats Qi.f (i integer bits besides the sign, f fraction bits);
// docs/fixed-point-formats.md gives the range and resolution reasoning for each.
struct PresetQ64 {
  static constexpr const char* name = "q64";
  static constexpr Orthonormalization orthonormalization = Orthonormalization::row_pairs_in_turn;
  using dcm = Fixed<std::int64_t, 60>;     // Q3.60: |x| < 8, LSB 8.7e-19
  using angle = Fixed<std::int64_t, 60>;   // Q3.60: |x| < 8 rad, LSB 8.7e-19 rad
  using rate = Fixed<std::int64_t, 55>;    // Q8.55: |x| < 256 rad/s, LSB 2.8e-17 rad/s
  using accel = Fixed<std::int64_t, 52>;   // Q11.52: |x| < 2048 m/s^2, LSB 2.2e-16 m/s^2
  using vel = Fixed<std::int64_t, 52>;     // Q11.52: |x| < 2048 m/s, LSB 2.2e-16 m/s
  using height = Fixed<std::int64_t, 45>;  // Q18.45: |x| < 262 km, LSB 2.8e-14 m
  using time = Fixed<std::int64_t, 60>;    // Q3.60: LSB 8.7e-19 s
};

// PresetQ64's formats with the wrap policy: a result that leaves its format keeps its low bits
// instead of saturating (and still raises FixedStatus::overflow). Not a navigation preset: a
// wrapped value is far from the true one, where a saturated one is at the format's bound. It
// exists to measure what saturation costs (sins_bench step/q64-wrap/<scheme>) and to test that it
// never changes a result that fits (tests/kernel/test_nav_q64_wrap.cpp).
struct PresetQ64Wrap {
  static constexpr const char* name = "q64-wrap";
  static constexpr Orthonormalization orthonormalization = PresetQ64::orthonormalization;
  using dcm = Fixed<std::int64_t, 60, wrap>;
  using angle = Fixed<std::int64_t, 60, wrap>;
  using rate = Fixed<std::int64_t, 55, wrap>;
  using accel = Fixed<std::int64_t, 52, wrap>;
  using vel = Fixed<std::int64_t, 52, wrap>;
  using height = Fixed<std::int64_t, 45, wrap>;
  using time = Fixed<std::int64_t, 60, wrap>;
};

}  // namespace sins::nav
