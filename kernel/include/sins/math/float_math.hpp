// Deterministic binary32/binary64 elementary functions for sins::math.
//
// Every function is built from + − × ÷, integer operations, std::bit_cast and (optionally) the
// IEEE-754 square-root instruction. No libm, no fused multiply-add (the kernel is compiled with
// -ffp-contract=off) and no excess precision (FLT_EVAL_METHOD must be 0), so a given input gives
// the same bits on x86-64, AArch64, Cortex-M4F/M7 and 32-bit PowerPC. The float overloads compute
// in float only: a single-precision FPU is enough for them.
//
// Error figures are maxima measured against MPFR (256-bit reference) by host_sim/accuracy and
// listed in docs/math-accuracy.md. "ulp" is the unit in the last place of the true result.
// Every NaN produced by these functions is the canonical positive quiet NaN (0x7FC00000 and
// 0x7FF8000000000000); input NaN payloads are not propagated. Round-to-nearest-even is assumed.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sins/math/common.hpp"

#if defined(__FLT_EVAL_METHOD__) && (__FLT_EVAL_METHOD__ == 1 || __FLT_EVAL_METHOD__ == 2)
#error "sins::math needs FLT_EVAL_METHOD == 0 (no x87 excess precision); build with SSE2/VFP math"
#endif

// Hardware square root: used at run time where the target has a correctly rounded sqrt instruction.
// Define SINS_SOFT_SQRT to force the integer implementation everywhere.
#if !defined(SINS_SOFT_SQRT) && defined(__x86_64__) && defined(__SSE2__)
#define SINS_MATH_HW_SQRT_F32 1
#define SINS_MATH_HW_SQRT_F64 1
#elif !defined(SINS_SOFT_SQRT) && defined(__aarch64__)
#define SINS_MATH_HW_SQRT_F32 1
#define SINS_MATH_HW_SQRT_F64 1
#elif !defined(SINS_SOFT_SQRT) && defined(__arm__) && defined(__ARM_FP)
#if (__ARM_FP & 4)
#define SINS_MATH_HW_SQRT_F32 1
#endif
#if (__ARM_FP & 8)
#define SINS_MATH_HW_SQRT_F64 1
#endif
#endif
#ifndef SINS_MATH_HW_SQRT_F32
#define SINS_MATH_HW_SQRT_F32 0
#endif
#ifndef SINS_MATH_HW_SQRT_F64
#define SINS_MATH_HW_SQRT_F64 0
#endif

namespace sins::math {

namespace detail {

static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "sins::math needs IEEE-754 binary32 and binary64");

// Layout of an IEEE-754 binary format.
template <class T>
struct IeeeFormat;

template <>
struct IeeeFormat<float> {
  using Bits = std::uint32_t;
  static constexpr int kMantissaBits = 23;  // stored fraction bits
  static constexpr int kExponentBits = 8;
  static constexpr int kBias = 127;
  static constexpr Bits kQuietNan = 0x7FC0'0000u;
  // Veltkamp splitter 2^12 + 1: splits a 24-bit significand into two 12-bit halves.
  static constexpr float kSplitter = 4097.0f;
};

template <>
struct IeeeFormat<double> {
  using Bits = std::uint64_t;
  static constexpr int kMantissaBits = 52;
  static constexpr int kExponentBits = 11;
  static constexpr int kBias = 1023;
  static constexpr Bits kQuietNan = 0x7FF8'0000'0000'0000u;
  // Veltkamp splitter 2^27 + 1: splits a 53-bit significand into 26 + 27 bits.
  static constexpr double kSplitter = 134217729.0;
};

template <class T>
using BitsOf = typename IeeeFormat<T>::Bits;

template <class T>
inline constexpr BitsOf<T> kSignMask = BitsOf<T>{1} << (sizeof(T) * 8 - 1);

template <class T>
inline constexpr BitsOf<T> kMantissaMask = (BitsOf<T>{1} << IeeeFormat<T>::kMantissaBits) - 1u;

template <class T>
inline constexpr BitsOf<T> kExponentMask = ~(kSignMask<T> | kMantissaMask<T>);

template <class T>
[[nodiscard]] constexpr BitsOf<T> to_bits(T x) {
  return std::bit_cast<BitsOf<T>>(x);
}

template <class T>
[[nodiscard]] constexpr T from_bits(BitsOf<T> b) {
  return std::bit_cast<T>(b);
}

// The one NaN every sins::math function returns.
template <class T>
[[nodiscard]] constexpr T canonical_nan() {
  return from_bits<T>(IeeeFormat<T>::kQuietNan);
}

template <class T>
[[nodiscard]] constexpr bool is_nan(T x) {
  return (to_bits(x) & ~kSignMask<T>) > kExponentMask<T>;
}

template <class T>
[[nodiscard]] constexpr bool is_inf(T x) {
  return (to_bits(x) & ~kSignMask<T>) == kExponentMask<T>;
}

template <class T>
[[nodiscard]] constexpr bool sign_bit(T x) {
  return (to_bits(x) & kSignMask<T>) != 0u;
}

// |x| with the sign bit of `sign`.
template <class T>
[[nodiscard]] constexpr T copy_sign(T magnitude, bool negative) {
  const BitsOf<T> b = to_bits(magnitude) & ~kSignMask<T>;
  return from_bits<T>(negative ? (b | kSignMask<T>) : b);
}

// 2^n for n in [1 − bias, bias] (normal range).
template <class T>
[[nodiscard]] constexpr T pow2(int n) {
  return from_bits<T>(static_cast<BitsOf<T>>(n + IeeeFormat<T>::kBias)
                      << IeeeFormat<T>::kMantissaBits);
}

// x·2^n, exact whenever the result is normal or the scaling is upwards. Steps stay in range.
template <class T>
[[nodiscard]] constexpr T scale_pow2(T x, int n) {
  constexpr int kStep = IeeeFormat<T>::kBias - 1;
  while (n > kStep) {
    x *= pow2<T>(kStep);
    n -= kStep;
  }
  while (n < -kStep) {
    x *= pow2<T>(-kStep);
    n += kStep;
  }
  return x * pow2<T>(n);
}

// floor(log2|x|) for finite nonzero x, subnormals included.
template <class T>
[[nodiscard]] constexpr int exponent_of(T x) {
  using F = IeeeFormat<T>;
  const BitsOf<T> b = to_bits(x) & ~kSignMask<T>;
  const int biased = static_cast<int>(b >> F::kMantissaBits);
  if (biased != 0) {
    return biased - F::kBias;
  }
  // Subnormal: value = m·2^(1 − bias − M); the leading one of m sits at bit (width−1−clz).
  const int lead = static_cast<int>(sizeof(T) * 8) - 1 - std::countl_zero(b);
  return lead + 1 - F::kBias - F::kMantissaBits;
}

// Round to the nearest integer (ties to even) for |v| < 2^(M−1), by adding and removing 1.5·2^M:
// the addition discards the fraction bits with round-to-nearest-even.
template <class T>
[[nodiscard]] constexpr T round_to_integer(T v) {
  constexpr T kShifter = T(1.5) * pow2<T>(IeeeFormat<T>::kMantissaBits);
  return (v + kShifter) - kShifter;
}

// ---------------------------------------------------------------------------------------------
// Error-free transformations (Knuth two-sum, Dekker fast-two-sum, Veltkamp split, Dekker product).
// A DoubleWord {hi, lo} represents hi + lo with |lo| ≤ ulp(hi)/2 after renormalisation.

template <class T>
struct DoubleWord {
  T hi;
  T lo;
};

// a + b = s + e exactly (Knuth), any magnitudes.
template <class T>
[[nodiscard]] constexpr DoubleWord<T> two_sum(T a, T b) {
  const T s = a + b;
  const T b_virtual = s - a;
  const T a_virtual = s - b_virtual;
  return {s, (a - a_virtual) + (b - b_virtual)};
}

// a + b = s + e exactly, valid when |a| ≥ |b| or a == 0 (Dekker).
template <class T>
[[nodiscard]] constexpr DoubleWord<T> fast_two_sum(T a, T b) {
  const T s = a + b;
  return {s, b - (s - a)};
}

// a = hi + lo with hi, lo of half precision (Veltkamp). Needs |a| < max/splitter.
template <class T>
[[nodiscard]] constexpr DoubleWord<T> split(T a) {
  const T c = IeeeFormat<T>::kSplitter * a;
  const T hi = c - (c - a);
  return {hi, a - hi};
}

// a·b = p + e exactly when no underflow/overflow occurs (Dekker), without FMA.
template <class T>
[[nodiscard]] constexpr DoubleWord<T> two_prod(T a, T b) {
  const T p = a * b;
  const DoubleWord<T> as = split(a);
  const DoubleWord<T> bs = split(b);
  const T e = (((as.hi * bs.hi - p) + as.hi * bs.lo) + as.lo * bs.hi) + as.lo * bs.lo;
  return {p, e};
}

// (n.hi + n.lo)/(d.hi + d.lo) as a double-word, relative error ≈ 2^-2p·few.
// q = n.hi/d.hi; residual n − q·d computed with an exact product; second quotient digit from it.
template <class T>
[[nodiscard]] constexpr DoubleWord<T> dw_div(DoubleWord<T> n, DoubleWord<T> d) {
  const T q = n.hi / d.hi;
  const DoubleWord<T> p = two_prod(q, d.hi);
  const T residual = (((n.hi - p.hi) - p.lo) + n.lo) - q * d.lo;
  return fast_two_sum(q, residual / d.hi);
}

// (a.hi + a.lo) + (b.hi + b.lo) as a renormalised double-word.
template <class T>
[[nodiscard]] constexpr DoubleWord<T> dw_add(DoubleWord<T> a, DoubleWord<T> b) {
  const DoubleWord<T> s = two_sum(a.hi, b.hi);
  return fast_two_sum(s.hi, s.lo + (a.lo + b.lo));
}

// ---------------------------------------------------------------------------------------------
// Square root.

// An integer square root and its remainder: root = floor(sqrt(N)), remainder = N − root².
template <class U>
struct IntegerRoot {
  U root;
  U remainder;
};

// floor(sqrt(a)) for a < 2^28 by the digit recurrence on 32-bit words (see sqrt_soft_impl):
// 14 pairs of bits, a remainder of at most 2^15.
[[nodiscard]] constexpr IntegerRoot<std::uint32_t> integer_sqrt_28(std::uint32_t a) {
  std::uint32_t root = 0;
  std::uint32_t remainder = 0;
  for (int i = 13; i >= 0; --i) {
    remainder = (remainder << 2U) | ((a >> static_cast<unsigned>(2 * i)) & 3U);
    const std::uint32_t trial = (root << 2U) | 1U;
    root <<= 1U;
    if (trial <= remainder) {
      remainder -= trial;
      root |= 1U;
    }
  }
  return {root, remainder};
}

// floor(sqrt(m·2^54)) and its remainder for m ∈ [2^52, 2^54), the binary64 case of the recurrence
// in sqrt_soft_impl, by two steps of the Karatsuba square root (Zimmermann 1999, "Karatsuba Square
// Root", INRIA RR-3805): for N = A·β² + a1·β + a0 with A ≥ β²/4 and 0 ≤ a1, a0 < β, and
// s' = floor(sqrt(A)), r' = A − s'²,
//   (q, u) = quotient and remainder of (r'·β + a1) by 2s',
//   s = s'·β + q,  r = u·β + a0 − q²,  and if r < 0: s ← s − 1, r ← r + 2s + 1 (once),
// gives s = floor(sqrt(N)) and r = N − s². First β = 2^13 with A = m >> 26 ∈ [2^26, 2^28), whose
// root integer_sqrt_28 takes: floor(sqrt(m)) in [2^26, 2^27). Then β = 2^27 with A = m and
// a1 = a0 = 0: the 54-bit root. The quotients are a 32-bit and a 64-by-32-bit division.
[[nodiscard]] constexpr IntegerRoot<std::uint64_t> integer_sqrt_binary64(std::uint64_t m) {
  const auto top = integer_sqrt_28(static_cast<std::uint32_t>(m >> 26U));
  const auto low = static_cast<std::uint32_t>(m & 0x3FFFFFFU);
  const std::uint32_t dividend = (top.remainder << 13U) | (low >> 13U);
  const std::uint32_t divisor = top.root << 1U;
  const std::uint32_t q1 = dividend / divisor;
  const std::uint32_t u1 = dividend % divisor;
  std::uint64_t s1 = (static_cast<std::uint64_t>(top.root) << 13U) + q1;
  std::int64_t r1 =
      static_cast<std::int64_t>((static_cast<std::uint64_t>(u1) << 13U) | (low & 0x1FFFU)) -
      static_cast<std::int64_t>(static_cast<std::uint64_t>(q1) * q1);
  if (r1 < 0) {
    s1 -= 1U;
    r1 += static_cast<std::int64_t>(2U * s1 + 1U);
  }
  const std::uint64_t dividend2 = static_cast<std::uint64_t>(r1) << 27U;
  const auto divisor2 = static_cast<std::uint32_t>(s1 << 1U);
  const std::uint64_t q0 = dividend2 / divisor2;
  const std::uint64_t u0 = dividend2 % divisor2;
  std::uint64_t s0 = (s1 << 27U) + q0;
  std::int64_t r0 = static_cast<std::int64_t>(u0 << 27U) - static_cast<std::int64_t>(q0 * q0);
  if (r0 < 0) {
    s0 -= 1U;
    r0 += static_cast<std::int64_t>(2U * s0 + 1U);
  }
  return {s0, static_cast<std::uint64_t>(r0)};
}

// Correctly rounded sqrt in integer arithmetic only (round to nearest, ties to even).
// x = (m/2^M)·2^e with m ∈ [2^M, 2^(M+2)) after making e even; sqrt(x) = sqrt(m/2^M)·2^(e/2).
// q = floor(sqrt(m·2^(M+2))) ∈ [2^(M+1), 2^(M+2)) is found by the digit recurrence
//   q_{i+1} = 2q_i + b,  b = 1 iff 4q_i + 1 ≤ 4R_i + d,  R_{i+1} = 4R_i + d − b(4q_i + 1),
// where d is the next pair of bits of m·2^(M+2) and R_i = N_i − q_i² ≤ 2q_i is the remainder;
// binary64 takes the same q and R from integer_sqrt_binary64 (two divisions instead of 54 steps).
// The last bit of q is the rounding bit and R ≠ 0 the sticky bit (an exact tie cannot occur).
// ±0 → ±0, +inf → +inf, x < 0 or NaN → canonical quiet NaN. Subnormal inputs are normalised first.
template <class T>
[[nodiscard]] constexpr T sqrt_soft_impl(T x) {
  using F = IeeeFormat<T>;
  using Bits = BitsOf<T>;
  constexpr int kM = F::kMantissaBits;
  const Bits ix = to_bits(x);
  if ((ix & ~kSignMask<T>) == 0u) {
    return x;  // ±0
  }
  if ((ix & kSignMask<T>) != 0u || is_nan(x)) {
    return canonical_nan<T>();
  }
  if (ix == kExponentMask<T>) {
    return x;  // +inf
  }
  int biased = static_cast<int>(ix >> kM);
  Bits m = ix & kMantissaMask<T>;
  if (biased == 0) {
    const int shift = std::countl_zero(m) - F::kExponentBits;
    m <<= shift;
    biased = 1 - shift;
  } else {
    m |= Bits{1} << kM;
  }
  int e = biased - F::kBias;  // x = (m/2^M)·2^e
  if ((e & 1) != 0) {
    m <<= 1;
    e -= 1;
  }
  const int half_e = e / 2;  // exact: e is even
  Bits q = 0;
  Bits rem = 0;
  if constexpr (kM == 52) {
    const IntegerRoot<std::uint64_t> root = integer_sqrt_binary64(m);
    q = root.root;
    rem = root.remainder;
  } else {
    for (int i = kM + 1; i >= 0; --i) {
      // Bits 2i+1 and 2i of m·2^(M+2) are bits p+1 and p of m, p = 2i − M − 2.
      const int p = 2 * i - kM - 2;
      Bits d = 0;
      if (p >= 0) {
        d = (m >> p) & 3u;
      } else if (p == -1) {
        d = (m << 1) & 3u;
      }
      rem = (rem << 2) | d;
      const Bits trial = (q << 2) | 1u;
      q <<= 1;
      if (trial <= rem) {
        rem -= trial;
        q |= 1u;
      }
    }
  }
  const bool round_bit = (q & 1u) != 0u;
  Bits mant = q >> 1;  // M+1 bits including the implicit one
  if (round_bit && (rem != 0u || (mant & 1u) != 0u)) {
    ++mant;  // a carry into bit M+1 correctly bumps the exponent
  }
  // The implicit bit of `mant` adds one to the exponent field, hence bias − 1.
  return from_bits<T>((static_cast<Bits>(half_e + F::kBias - 1) << kM) + mant);
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// abs: clear the sign bit. abs(−0) = +0, abs(±inf) = +inf, NaN stays NaN (payload kept). Exact.
// The compiler's built-in is that bit operation (IEEE 754 abs: no rounding, no exception, no
// library call), usable in constant expressions; it lets the compiler keep the value in a
// floating-point register (VABS on the Cortex-M4F, a mask on x86-64) instead of moving it to an
// integer register and back.
[[nodiscard]] constexpr float abs(float x) {
  return __builtin_fabsf(x);
}
[[nodiscard]] constexpr double abs(double x) {
  return __builtin_fabs(x);
}

namespace detail {

// Software path, usable in constant expressions. Correctly rounded (0.5 ulp).
[[nodiscard]] constexpr float sqrt_soft(float x) {
  return sqrt_soft_impl(x);
}
[[nodiscard]] constexpr double sqrt_soft(double x) {
  return sqrt_soft_impl(x);
}

// Hardware path: the IEEE sqrt instruction, correctly rounded in round-to-nearest. NaN and x < 0
// are answered before the instruction so that every target returns the same canonical NaN.
// Only declared where the target has the instruction (SINS_MATH_HW_SQRT_F32/F64 == 1).
#if SINS_MATH_HW_SQRT_F32
[[nodiscard]] inline float sqrt_hw(float x) {
  if (!(x >= 0.0f)) {
    return canonical_nan<float>();
  }
  float r;
#if defined(__x86_64__)
  __asm__("sqrtss %1, %0" : "=x"(r) : "x"(x));
#elif defined(__aarch64__)
  __asm__("fsqrt %s0, %s1" : "=w"(r) : "w"(x));
#else
  __asm__("vsqrt.f32 %0, %1" : "=t"(r) : "t"(x));
#endif
  return r;
}
#endif

#if SINS_MATH_HW_SQRT_F64
[[nodiscard]] inline double sqrt_hw(double x) {
  if (!(x >= 0.0)) {
    return canonical_nan<double>();
  }
  double r;
#if defined(__x86_64__)
  __asm__("sqrtsd %1, %0" : "=x"(r) : "x"(x));
#elif defined(__aarch64__)
  __asm__("fsqrt %d0, %d1" : "=w"(r) : "w"(x));
#else
  __asm__("vsqrt.f64 %P0, %P1" : "=w"(r) : "w"(x));
#endif
  return r;
}
#endif

}  // namespace detail

// sqrt(x), correctly rounded (0.5 ulp): hardware instruction at run time where available,
// integer digit recurrence in constant evaluation and on targets without one. Both give identical
// bits. sqrt(±0) = ±0, sqrt(+inf) = +inf, sqrt(x < 0) = sqrt(NaN) = canonical NaN.
[[nodiscard]] constexpr float sqrt(float x) {
#if SINS_MATH_HW_SQRT_F32
  if (!std::is_constant_evaluated()) {
    return detail::sqrt_hw(x);
  }
#endif
  return detail::sqrt_soft(x);
}
[[nodiscard]] constexpr double sqrt(double x) {
#if SINS_MATH_HW_SQRT_F64
  if (!std::is_constant_evaluated()) {
    return detail::sqrt_hw(x);
  }
#endif
  return detail::sqrt_soft(x);
}

// sqrt(x^2 + y^2) as (x x + y y) then the correctly rounded sqrt. The floating exponent keeps the
// relative precision of small arguments; no scaling is done (arguments beyond 1e150 for double
// or 1e18 for float overflow the squares).
[[nodiscard]] constexpr float hypot(float x, float y) {
  return sqrt(x * x + y * y);
}
[[nodiscard]] constexpr double hypot(double x, double y) {
  return sqrt(x * x + y * y);
}

// rsqrt(x) = 1/sqrt(x): two correctly rounded operations. Each adds ≤ 2^-p relative error, so the
// result is within 2^(1-p) relative, ≤ 2 ulp (measured max 1.49 ulp).
// rsqrt(±0) = ±inf, rsqrt(+inf) = +0, rsqrt(x < 0) = rsqrt(NaN) = canonical NaN.
[[nodiscard]] constexpr float rsqrt(float x) {
  if (!(x >= 0.0f)) {
    return detail::canonical_nan<float>();
  }
  return 1.0f / sqrt(x);
}
[[nodiscard]] constexpr double rsqrt(double x) {
  if (!(x >= 0.0)) {
    return detail::canonical_nan<double>();
  }
  return 1.0 / sqrt(x);
}

// ---------------------------------------------------------------------------------------------
// Trigonometry constants. Coefficients are Taylor coefficients ±1/n! and ±1/n rounded to nearest;
// π-related values are split into a head and a tail (value = hi + lo to 2p bits).

namespace detail {

template <class T>
struct TrigConstants;

template <>
struct TrigConstants<double> {
  static constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  // π/2 = kPio2Part[0] + … + kPio2Part[3] + O(2^-160); parts 0..2 have ≤ 32 significant bits, so
  // k·part is exact for |k| ≤ 2^20.
  static constexpr double kPio2Part[4] = {0x1.921fb544p+0, 0x1.0b4611a6p-34, 0x1.3198a2ep-69,
                                          0x1.b839a252049c1p-104};
  static constexpr int kExactParts = 3;
  // Cody–Waite reduction is accurate for |x| ≤ 2^20·π/2 ≈ 1.647e6 (|k| ≤ 2^20).
  static constexpr double kReductionLimit = 0x1.921fb54442d18p+20;
  static constexpr double kPio2Hi = 0x1.921fb54442d18p+0;
  static constexpr double kPio2Lo = 0x1.1a62633145c07p-54;
  static constexpr double kPiHi = 0x1.921fb54442d18p+1;
  static constexpr double kPiLo = 0x1.1a62633145c07p-53;
  static constexpr double kPio4 = 0x1.921fb54442d18p-1;
  static constexpr double kThreePio4 = 0x1.2d97c7f3321d2p+1;
  // |x| below this: sin x = x, cos x = 1, asin x = x, atan x = x after rounding (x²/6 < 2^-55).
  static constexpr double kTiny = 0x1p-27;
  // sin r = r + r·z·(S[0] + z·S[1] + …), z = r², S[i] = (−1)^(i+1)/(2i+3)!, terms up to r^17:
  // truncation ≤ (π/4)^19/19! < 2^-62 relative to sin r.
  static constexpr double kSin[8] = {
      -0x1.5555555555555p-3,  0x1.1111111111111p-7,  -0x1.a01a01a01a01ap-13, 0x1.71de3a556c734p-19,
      -0x1.ae64567f544e4p-26, 0x1.6124613a86d09p-33, -0x1.ae7f3e733b81fp-41, 0x1.952c77030ad4ap-49};
  // cos r = 1 − z/2 + z²·(C[0] + z·C[1] + …), C[i] = (−1)^i/(2i+4)!, terms up to r^16:
  // truncation ≤ (π/4)^18/18! < 2^-58.
  static constexpr double kCos[7] = {
      0x1.5555555555555p-5,  -0x1.6c16c16c16c17p-10, 0x1.a01a01a01a01ap-16, -0x1.27e4fb7789f5cp-22,
      0x1.1eed8eff8d898p-29, -0x1.93974a8c07c9dp-37, 0x1.ae7f3e733b81fp-45};
  // atan u = u + u·z·(A[0] + z·A[1] + …), A[i] = (−1)^(i+1)/(2i+3), terms up to u^15; used for
  // |u| ≤ 1/16: truncation ≤ 2^-68/17 relative.
  static constexpr double kAtan[7] = {
      -0x1.5555555555555p-2, 0x1.999999999999ap-3, -0x1.2492492492492p-3, 0x1.c71c71c71c71cp-4,
      -0x1.745d1745d1746p-4, 0x1.3b13b13b13b14p-4, -0x1.1111111111111p-4};
  // atan(j/8), j = 0..8, as head + tail.
  static constexpr double kAtanTableHi[9] = {0.0,
                                             0x1.fd5ba9aac2f6ep-4,
                                             0x1.f5b75f92c80ddp-3,
                                             0x1.6f61941e4def1p-2,
                                             0x1.dac670561bb4fp-2,
                                             0x1.1e00babdefeb4p-1,
                                             0x1.4978fa3269ee1p-1,
                                             0x1.700a7c5784634p-1,
                                             0x1.921fb54442d18p-1};
  static constexpr double kAtanTableLo[9] = {0.0,
                                             -0x1.cd37686760c17p-59,
                                             0x1.8ab6e3cf7afbdp-57,
                                             -0x1.c63aae6f6e918p-56,
                                             0x1.a2b7f222f65e2p-56,
                                             -0x1.928df287a668fp-58,
                                             0x1.2419a87f2a458p-56,
                                             -0x1.8c34d25aadef6p-56,
                                             0x1.1a62633145c07p-55};
  // atan(j/128), j = 0..128, as head + tail (both rounded to nearest; test_float_math checks
  // every entry against MPFR), and the series atan u = u + u·z·(A[0] + z·A[1] + z²·A[2]) for
  // |u| ≤ 1/256 + 2^-50: truncation ≤ u^9/9 < 2^-67 relative.
  static constexpr double kAtan128Hi[129] = {// j = 0, 1, ..., 128
                                             0.0,
                                             0x1.fffd555bbba97p-8,
                                             0x1.fff555bbb729bp-7,
                                             0x1.7fee0184a5c36p-6,
                                             0x1.ffd55bba97625p-6,
                                             0x1.3fd65f169c9d9p-5,
                                             0x1.7fb818430da2ap-5,
                                             0x1.bf8ddf139c444p-5,
                                             0x1.ff55bb72cfdeap-5,
                                             0x1.1f86dbf082d59p-4,
                                             0x1.3f59f0e7c559dp-4,
                                             0x1.5f2324fd2d7b2p-4,
                                             0x1.7ee182602f10fp-4,
                                             0x1.9e94153cfdcf1p-4,
                                             0x1.be39ebe6f07c3p-4,
                                             0x1.ddd21701eba6ep-4,
                                             0x1.fd5ba9aac2f6ep-4,
                                             0x1.0e6adccf40882p-3,
                                             0x1.1e1fafb043727p-3,
                                             0x1.2dcbdb2fba1ffp-3,
                                             0x1.3d6eee8c6626cp-3,
                                             0x1.4d087a9da4f17p-3,
                                             0x1.5c9811e3ec26ap-3,
                                             0x1.6c1d4898933d9p-3,
                                             0x1.7b97b4bce5b02p-3,
                                             0x1.8b06ee2879c29p-3,
                                             0x1.9a6a8e96c8626p-3,
                                             0x1.a9c231b403279p-3,
                                             0x1.b90d7529260a2p-3,
                                             0x1.c84bf8a742e6ep-3,
                                             0x1.d77d5df205736p-3,
                                             0x1.e6a148e96ec4dp-3,
                                             0x1.f5b75f92c80ddp-3,
                                             0x1.025fa510665b6p-2,
                                             0x1.09dc597d86362p-2,
                                             0x1.1151a362431cap-2,
                                             0x1.18bf5a30bf178p-2,
                                             0x1.2025567e47c96p-2,
                                             0x1.278372057ef46p-2,
                                             0x1.2ed987a823cfep-2,
                                             0x1.362773707ebccp-2,
                                             0x1.3d6d129271134p-2,
                                             0x1.44aa436c2af0ap-2,
                                             0x1.4bdee586890e7p-2,
                                             0x1.530ad9951cd4ap-2,
                                             0x1.5a2e0175e0f4ep-2,
                                             0x1.614840309cfe2p-2,
                                             0x1.685979f5fa6fep-2,
                                             0x1.6f61941e4def1p-2,
                                             0x1.7660752817502p-2,
                                             0x1.7d5604b63b3f7p-2,
                                             0x1.84422b8df95d7p-2,
                                             0x1.8b24d394a1b25p-2,
                                             0x1.91fde7cd0c662p-2,
                                             0x1.98cd5454d6b18p-2,
                                             0x1.9f93066168002p-2,
                                             0x1.a64eec3cc23fdp-2,
                                             0x1.ad00f5422058bp-2,
                                             0x1.b3a911da65c6cp-2,
                                             0x1.ba473378624a5p-2,
                                             0x1.c0db4c94ec9fp-2,
                                             0x1.c76550aad71f9p-2,
                                             0x1.cde53432c1351p-2,
                                             0x1.d45aec9ec862bp-2,
                                             0x1.dac670561bb4fp-2,
                                             0x1.e127b6b0744bp-2,
                                             0x1.e77eb7f175a34p-2,
                                             0x1.edcb6d43f8435p-2,
                                             0x1.f40dd0b541418p-2,
                                             0x1.fa45dd3029259p-2,
                                             0x1.0039c73c1a40cp-1,
                                             0x1.034b709250488p-1,
                                             0x1.0657e94db30dp-1,
                                             0x1.095f30861a59p-1,
                                             0x1.0c6145b5b43dap-1,
                                             0x1.0f5e28b67e295p-1,
                                             0x1.1255d9bfbd2a9p-1,
                                             0x1.154859637646ap-1,
                                             0x1.1835a88be7c13p-1,
                                             0x1.1b1dc87904285p-1,
                                             0x1.1e00babdefeb4p-1,
                                             0x1.20de813e823b2p-1,
                                             0x1.23b71e2cc9e6ap-1,
                                             0x1.268a940696da6p-1,
                                             0x1.2958e59308e31p-1,
                                             0x1.2c2215e024466p-1,
                                             0x1.2ee628406cbcap-1,
                                             0x1.31a52048874bep-1,
                                             0x1.345f01cce37bbp-1,
                                             0x1.3713d0df6c504p-1,
                                             0x1.39c391cd4171ap-1,
                                             0x1.3c6e491c78dc5p-1,
                                             0x1.3f13fb89e96f4p-1,
                                             0x1.41b4ae06fea41p-1,
                                             0x1.445065b795b56p-1,
                                             0x1.46e727efe4716p-1,
                                             0x1.4978fa3269ee1p-1,
                                             0x1.4c05e22de94e5p-1,
                                             0x1.4e8de5bb6ec04p-1,
                                             0x1.51110adc5ed81p-1,
                                             0x1.538f57b89061fp-1,
                                             0x1.5608d29c70c34p-1,
                                             0x1.587d81f732fbbp-1,
                                             0x1.5aed6c5909517p-1,
                                             0x1.5d58987169b18p-1,
                                             0x1.5fbf0d0d5cc4ap-1,
                                             0x1.6220d115d7b8ep-1,
                                             0x1.647deb8e20b9p-1,
                                             0x1.66d663923e087p-1,
                                             0x1.692a40556fb6ap-1,
                                             0x1.6b798920b3d99p-1,
                                             0x1.6dc44551553afp-1,
                                             0x1.700a7c5784634p-1,
                                             0x1.724c35b4fae7bp-1,
                                             0x1.748978fba8e0fp-1,
                                             0x1.76c24dcc6c6cp-1,
                                             0x1.78f6bbd5d315ep-1,
                                             0x1.7b26cad2e50fep-1,
                                             0x1.7d528289fa093p-1,
                                             0x1.7f79eacb97898p-1,
                                             0x1.819d0b7158a4dp-1,
                                             0x1.83bbec5cdee22p-1,
                                             0x1.85d69576cc2c5p-1,
                                             0x1.87ed0eadc5a2ap-1,
                                             0x1.89ff5ff57f1f8p-1,
                                             0x1.8c0d9145cf49dp-1,
                                             0x1.8e17aa99cc05ep-1,
                                             0x1.901db3eeef187p-1,
                                             0x1.921fb54442d18p-1};
  static constexpr double kAtan128Lo[129] = {// j = 0, 1, ..., 128
                                             0.0,
                                             0x1.68062351fbbe6p-63,
                                             -0x1.220c39d4dff5p-61,
                                             -0x1.43189fc0a354bp-60,
                                             -0x1.5ec431444912cp-60,
                                             0x1.7230a716461b5p-61,
                                             -0x1.86ef8f794f105p-63,
                                             -0x1.89fe34b2a7fa8p-59,
                                             -0x1.c934d86d23f1dp-60,
                                             -0x1.095dc7732ef81p-59,
                                             0x1.ac4ce285df847p-58,
                                             0x1.8a8da4401318ep-58,
                                             -0x1.cfb654c0c3d98p-58,
                                             0x1.a332e1d69c47ep-58,
                                             0x1.f7b8f29a05987p-58,
                                             0x1.94effcd76fe58p-58,
                                             -0x1.cd37686760c17p-59,
                                             -0x1.d71a31bb98d0dp-57,
                                             -0x1.b485914dacf8cp-59,
                                             0x1.8f28705561534p-58,
                                             0x1.61a3b0ce9281bp-57,
                                             0x1.1f323f1adf158p-57,
                                             -0x1.054ab2c010f3dp-58,
                                             -0x1.2954a7603c427p-58,
                                             0x1.347b0b4f881cap-58,
                                             -0x1.118cd30308c4fp-57,
                                             0x1.cf601e7b4348ep-59,
                                             0x1.0e8bbe89cca85p-57,
                                             0x1.17b10d2e0e5abp-61,
                                             -0x1.95bdd0682ea26p-58,
                                             0x1.c648d1534597ep-57,
                                             0x1.866b22029f765p-57,
                                             0x1.8ab6e3cf7afbdp-57,
                                             -0x1.672df6832fa48p-56,
                                             0x1.62e47390cb865p-56,
                                             -0x1.4dc8dc9077b9fp-56,
                                             0x1.30ca4748b1bf9p-57,
                                             -0x1.1832328f4290ep-57,
                                             -0x1.077cdd36dfc81p-56,
                                             0x1.b91258ea012cap-57,
                                             -0x1.963a544b672d8p-57,
                                             0x1.137ca41cc958ap-56,
                                             -0x1.5d5e43c55b3bap-56,
                                             -0x1.e4dc77c22a757p-57,
                                             -0x1.2566480884082p-57,
                                             0x1.13b7a8f82e457p-56,
                                             -0x1.a725715711fp-56,
                                             -0x1.257814d1ada9cp-59,
                                             -0x1.c63aae6f6e918p-56,
                                             -0x1.dd11791cc76p-59,
                                             0x1.69c885c2b249ap-56,
                                             0x1.d76a0299b41b6p-56,
                                             0x1.b6d0ba3748fa8p-56,
                                             0x1.1074188054b53p-56,
                                             0x1.9e6c988fd0a77p-56,
                                             -0x1.c827047c9439ap-56,
                                             -0x1.24dec1b50b7ffp-56,
                                             0x1.fc4c33891d2e8p-56,
                                             0x1.ae187b1ca504p-56,
                                             0x1.519a1b46e4affp-56,
                                             -0x1.cc1ce70934c34p-56,
                                             -0x1.74b8bff7043e4p-56,
                                             -0x1.a2cfa4418f1adp-56,
                                             0x1.89421163ef92dp-57,
                                             0x1.a2b7f222f65e2p-56,
                                             -0x1.2b0986398d4abp-58,
                                             0x1.0e53dc1bf3435p-56,
                                             -0x1.fc976330884e4p-58,
                                             -0x1.a3992dc382a23p-57,
                                             -0x1.ca563dc28d8b5p-56,
                                             -0x1.b32c949c9d593p-55,
                                             0x1.8f9b38d85541p-56,
                                             -0x1.d5b495f6349e6p-56,
                                             -0x1.121b20a15a9f3p-56,
                                             0x1.974fa13b5404fp-58,
                                             0x1.311b17ec990dp-65,
                                             -0x1.2bdaee1c0ee35p-58,
                                             -0x1.4ba7c548bf3c3p-55,
                                             0x1.c621cec00c301p-55,
                                             -0x1.21e8c8aef8f29p-57,
                                             -0x1.928df287a668fp-58,
                                             -0x1.791d753ebb744p-55,
                                             0x1.c421c9f38224ep-57,
                                             0x1.d1348a04c73ccp-58,
                                             -0x1.09e73b0c6c087p-56,
                                             -0x1.4b810da3a4be1p-59,
                                             0x1.c5d5e9ff0cf8dp-55,
                                             0x1.40cab87a7ac24p-55,
                                             0x1.1021137c71102p-55,
                                             -0x1.4f789e031606dp-58,
                                             -0x1.2304331d8bf46p-55,
                                             -0x1.e145094fd0ba7p-55,
                                             0x1.ecf8b492644fp-56,
                                             0x1.3d60a53277652p-57,
                                             -0x1.f76d0163f79c8p-56,
                                             -0x1.39b9b1b844cc9p-57,
                                             0x1.2419a87f2a458p-56,
                                             -0x1.c0ac1f09f2edfp-55,
                                             0x1.4a33dbeb3796cp-55,
                                             0x1.23dcd6832a63ep-56,
                                             -0x1.1bb74abda520cp-55,
                                             0x1.9939cf0de8088p-55,
                                             -0x1.5e5c9d8c5a95p-56,
                                             0x1.7312f714a9436p-55,
                                             0x1.0028e4bc5e7cap-57,
                                             -0x1.b4cfd000b7158p-58,
                                             -0x1.2b785350ee8c1p-57,
                                             -0x1.eca04023a51cfp-58,
                                             -0x1.6ea6febe8bbbap-56,
                                             0x1.d94b95a8ea2ccp-55,
                                             -0x1.a80386188c50ep-55,
                                             -0x1.bf8863573828ep-58,
                                             -0x1.8c34d25aadef6p-56,
                                             0x1.948b32db3499bp-58,
                                             0x1.7b2a6165884a1p-59,
                                             0x1.1952551adc83dp-55,
                                             0x1.406a08980374p-55,
                                             -0x1.ce80df30411fbp-55,
                                             0x1.560821e2f3aa9p-55,
                                             0x1.fd5ca80ead221p-55,
                                             -0x1.bf76229d3b917p-56,
                                             0x1.3107104ffc6c3p-57,
                                             0x1.6b66e7fc8b8c3p-57,
                                             0x1.0af5ad957f4bcp-56,
                                             -0x1.55b9a5e177a1bp-55,
                                             0x1.bea4076dc4333p-55,
                                             -0x1.ec182ab042f61p-56,
                                             0x1.68665e5603c8fp-55,
                                             0x1.1a62633145c07p-55};
  static constexpr double kAtanShort[3] = {-0x1.5555555555555p-2, 0x1.999999999999ap-3,
                                           -0x1.2492492492492p-3};
  // Exponent gap beyond which atan2 uses atan(t) = t (t < 2^-60).
  static constexpr int kAtanDirectGap = 60;
};

template <>
struct TrigConstants<float> {
  static constexpr float kTwoOverPi = 0x1.45f306p-1f;
  // π/2 = kPio2Part[0] + … + kPio2Part[4] + O(2^-82); parts 0..3 have ≤ 12 significant bits, so
  // k·part is exact for |k| ≤ 2^12.
  static constexpr float kPio2Part[5] = {0x1.922p+0f, -0x1.2aep-18f, -0x1.deap-31f, 0x1.184p-44f,
                                         0x1.a62634p-58f};
  static constexpr int kExactParts = 4;
  // Cody–Waite reduction is accurate for |x| ≤ 2^12·π/2 ≈ 6434 rad (|k| ≤ 2^12).
  static constexpr float kReductionLimit = 0x1.921fb6p+12f;
  static constexpr float kPio2Hi = 0x1.921fb6p+0f;
  static constexpr float kPio2Lo = -0x1.777a5cp-25f;
  static constexpr float kPiHi = 0x1.921fb6p+1f;
  static constexpr float kPiLo = -0x1.777a5cp-24f;
  static constexpr float kPio4 = 0x1.921fb6p-1f;
  static constexpr float kThreePio4 = 0x1.2d97c8p+1f;
  static constexpr float kTiny = 0x1p-12f;
  // Terms up to r^11: truncation ≤ (π/4)^13/13! < 2^-34.
  static constexpr float kSin[5] = {-0x1.555556p-3f, 0x1.111112p-7f, -0x1.a01a02p-13f,
                                    0x1.71de3ap-19f, -0x1.ae6456p-26f};
  // Terms up to r^12: truncation ≤ (π/4)^14/14! < 2^-41.
  static constexpr float kCos[5] = {0x1.555556p-5f, -0x1.6c16c2p-10f, 0x1.a01a02p-16f,
                                    -0x1.27e4fcp-22f, 0x1.1eed8ep-29f};
  // Terms up to u^9, |u| ≤ 1/16: truncation ≤ 2^-40/11.
  static constexpr float kAtan[4] = {-0x1.555556p-2f, 0x1.99999ap-3f, -0x1.24924ap-3f,
                                     0x1.c71c72p-4f};
  static constexpr float kAtanTableHi[9] = {0.0f,           0x1.fd5baap-4f, 0x1.f5b760p-3f,
                                            0x1.6f6194p-2f, 0x1.dac670p-2f, 0x1.1e00bap-1f,
                                            0x1.4978fap-1f, 0x1.700a7cp-1f, 0x1.921fb6p-1f};
  static constexpr float kAtanTableLo[9] = {0.0f,
                                            -0x1.54f424p-30f,
                                            -0x1.b4dfc8p-29f,
                                            0x1.e4def0p-30f,
                                            0x1.586ed4p-28f,
                                            0x1.7bdfd6p-26f,
                                            0x1.934f70p-28f,
                                            0x1.5e118cp-27f,
                                            -0x1.777a5cp-26f};
  // atan(j/128) as head + tail, and atan u = u + u·z·A[0] for |u| ≤ 1/256 + 2^-21: truncation
  // ≤ u^5/5 < 2^-34 relative.
  static constexpr float kAtan128Hi[129] = {
      // j = 0, 1, ..., 128
      0.0f,           0x1.fffd56p-8f, 0x1.fff556p-7f, 0x1.7fee02p-6f, 0x1.ffd55cp-6f,
      0x1.3fd66p-5f,  0x1.7fb818p-5f, 0x1.bf8dep-5f,  0x1.ff55bcp-5f, 0x1.1f86dcp-4f,
      0x1.3f59fp-4f,  0x1.5f2324p-4f, 0x1.7ee182p-4f, 0x1.9e9416p-4f, 0x1.be39ecp-4f,
      0x1.ddd218p-4f, 0x1.fd5baap-4f, 0x1.0e6adcp-3f, 0x1.1e1fbp-3f,  0x1.2dcbdcp-3f,
      0x1.3d6eeep-3f, 0x1.4d087ap-3f, 0x1.5c9812p-3f, 0x1.6c1d48p-3f, 0x1.7b97b4p-3f,
      0x1.8b06eep-3f, 0x1.9a6a8ep-3f, 0x1.a9c232p-3f, 0x1.b90d76p-3f, 0x1.c84bf8p-3f,
      0x1.d77d5ep-3f, 0x1.e6a148p-3f, 0x1.f5b76p-3f,  0x1.025fa6p-2f, 0x1.09dc5ap-2f,
      0x1.1151a4p-2f, 0x1.18bf5ap-2f, 0x1.202556p-2f, 0x1.278372p-2f, 0x1.2ed988p-2f,
      0x1.362774p-2f, 0x1.3d6d12p-2f, 0x1.44aa44p-2f, 0x1.4bdee6p-2f, 0x1.530adap-2f,
      0x1.5a2e02p-2f, 0x1.61484p-2f,  0x1.68597ap-2f, 0x1.6f6194p-2f, 0x1.766076p-2f,
      0x1.7d5604p-2f, 0x1.84422cp-2f, 0x1.8b24d4p-2f, 0x1.91fde8p-2f, 0x1.98cd54p-2f,
      0x1.9f9306p-2f, 0x1.a64eecp-2f, 0x1.ad00f6p-2f, 0x1.b3a912p-2f, 0x1.ba4734p-2f,
      0x1.c0db4cp-2f, 0x1.c7655p-2f,  0x1.cde534p-2f, 0x1.d45aecp-2f, 0x1.dac67p-2f,
      0x1.e127b6p-2f, 0x1.e77eb8p-2f, 0x1.edcb6ep-2f, 0x1.f40ddp-2f,  0x1.fa45dep-2f,
      0x1.0039c8p-1f, 0x1.034b7p-1f,  0x1.0657eap-1f, 0x1.095f3p-1f,  0x1.0c6146p-1f,
      0x1.0f5e28p-1f, 0x1.1255dap-1f, 0x1.15485ap-1f, 0x1.1835a8p-1f, 0x1.1b1dc8p-1f,
      0x1.1e00bap-1f, 0x1.20de82p-1f, 0x1.23b71ep-1f, 0x1.268a94p-1f, 0x1.2958e6p-1f,
      0x1.2c2216p-1f, 0x1.2ee628p-1f, 0x1.31a52p-1f,  0x1.345f02p-1f, 0x1.3713dp-1f,
      0x1.39c392p-1f, 0x1.3c6e4ap-1f, 0x1.3f13fcp-1f, 0x1.41b4aep-1f, 0x1.445066p-1f,
      0x1.46e728p-1f, 0x1.4978fap-1f, 0x1.4c05e2p-1f, 0x1.4e8de6p-1f, 0x1.51110ap-1f,
      0x1.538f58p-1f, 0x1.5608d2p-1f, 0x1.587d82p-1f, 0x1.5aed6cp-1f, 0x1.5d5898p-1f,
      0x1.5fbf0ep-1f, 0x1.6220d2p-1f, 0x1.647decp-1f, 0x1.66d664p-1f, 0x1.692a4p-1f,
      0x1.6b798ap-1f, 0x1.6dc446p-1f, 0x1.700a7cp-1f, 0x1.724c36p-1f, 0x1.748978p-1f,
      0x1.76c24ep-1f, 0x1.78f6bcp-1f, 0x1.7b26cap-1f, 0x1.7d5282p-1f, 0x1.7f79eap-1f,
      0x1.819d0cp-1f, 0x1.83bbecp-1f, 0x1.85d696p-1f, 0x1.87ed0ep-1f, 0x1.89ff6p-1f,
      0x1.8c0d92p-1f, 0x1.8e17aap-1f, 0x1.901db4p-1f, 0x1.921fb6p-1f};
  static constexpr float kAtan128Lo[129] = {// j = 0, 1, ..., 128
                                            0.0f,
                                            -0x1.4888aep-33f,
                                            -0x1.11235ap-33f,
                                            -0x1.ed68f2p-32f,
                                            -0x1.15a276p-32f,
                                            -0x1.d2c6c4p-30f,
                                            0x1.0c368ap-31f,
                                            -0x1.d8c778p-30f,
                                            -0x1.1a6042p-30f,
                                            -0x1.efa54ep-33f,
                                            0x1.cf8ab4p-29f,
                                            0x1.fa5af6p-29f,
                                            0x1.80bc44p-30f,
                                            -0x1.860462p-29f,
                                            -0x1.90f83cp-32f,
                                            -0x1.fc28b2p-29f,
                                            -0x1.54f424p-30f,
                                            0x1.9e811p-28f,
                                            -0x1.3ef236p-29f,
                                            -0x1.a08bcp-28f,
                                            0x1.18cc4ep-28f,
                                            0x1.3b49e2p-28f,
                                            -0x1.c13d96p-31f,
                                            0x1.31267cp-28f,
                                            0x1.79cb6p-28f,
                                            0x1.43ce14p-30f,
                                            0x1.2d90c4p-28f,
                                            -0x1.2ff362p-29f,
                                            -0x1.adb3ecp-28f,
                                            0x1.4e85cep-28f,
                                            -0x1.bf5194p-32f,
                                            0x1.d2dd8ap-28f,
                                            -0x1.b4dfc8p-29f,
                                            -0x1.df334ap-27f,
                                            -0x1.04f394p-27f,
                                            -0x1.3b79c6p-27f,
                                            0x1.85f8bcp-29f,
                                            0x1.f91f26p-28f,
                                            0x1.5fbd16p-32f,
                                            -0x1.5f70cp-28f,
                                            -0x1.1f0286p-27f,
                                            0x1.24e226p-27f,
                                            -0x1.27aa1ep-27f,
                                            -0x1.e5dbc6p-28f,
                                            -0x1.ab8caep-28f,
                                            -0x1.143e16p-27f,
                                            0x1.84e7fp-29f,
                                            -0x1.40b204p-31f,
                                            0x1.e4defp-30f,
                                            -0x1.afd16p-27f,
                                            0x1.6c767ep-27f,
                                            -0x1.c81a8ap-28f,
                                            -0x1.ad7936p-28f,
                                            -0x1.979ccep-29f,
                                            0x1.535ac6p-28f,
                                            0x1.85ap-28f,
                                            0x1.e611fep-29f,
                                            -0x1.7bbf4ep-27f,
                                            -0x1.2cd1cap-29f,
                                            -0x1.0f3b6cp-27f,
                                            0x1.29d93ep-27f,
                                            0x1.55ae4p-27f,
                                            0x1.9609a8p-29f,
                                            0x1.3d90c6p-27f,
                                            0x1.586ed4p-28f,
                                            0x1.60e896p-27f,
                                            -0x1.d14b98p-31f,
                                            -0x1.780f7ap-27f,
                                            0x1.6a8282p-27f,
                                            -0x1.9fadb4p-27f,
                                            -0x1.87cb7ep-26f,
                                            0x1.24a092p-26f,
                                            -0x1.6499e6p-26f,
                                            0x1.0c34b2p-26f,
                                            -0x1.292f0ap-27f,
                                            0x1.6cfc52p-26f,
                                            -0x1.010b56p-27f,
                                            -0x1.391372p-26f,
                                            0x1.17cf82p-26f,
                                            0x1.e410a2p-27f,
                                            0x1.7bdfd6p-26f,
                                            -0x1.82fb8ap-26f,
                                            0x1.664f36p-28f,
                                            0x1.a5b698p-31f,
                                            -0x1.b3dc74p-27f,
                                            -0x1.fdbb9ap-29f,
                                            0x1.01b2f2p-27f,
                                            0x1.221d3p-27f,
                                            -0x1.98e422p-28f,
                                            0x1.bed8ap-26f,
                                            -0x1.95f474p-28f,
                                            -0x1.c70e48p-26f,
                                            -0x1.d85a42p-27f,
                                            0x1.bfa904p-31f,
                                            -0x1.21a92ap-27f,
                                            -0x1.01b8eap-29f,
                                            0x1.934f7p-28f,
                                            0x1.6f4a72p-28f,
                                            -0x1.1244fep-27f,
                                            0x1.b8bdbp-26f,
                                            -0x1.1dbe78p-27f,
                                            0x1.38e186p-26f,
                                            -0x1.19a08ap-30f,
                                            0x1.642546p-27f,
                                            0x1.c5a6c6p-27f,
                                            -0x1.e54676p-26f,
                                            -0x1.d4508ep-26f,
                                            -0x1.c77d1cp-27f,
                                            -0x1.b707dep-27f,
                                            0x1.55bedap-27f,
                                            -0x1.be984cp-26f,
                                            -0x1.5d558ap-26f,
                                            0x1.5e118cp-27f,
                                            -0x1.2c1462p-27f,
                                            0x1.f751c2p-26f,
                                            -0x1.9c9cap-28f,
                                            -0x1.51675p-28f,
                                            0x1.a5ca2p-26f,
                                            0x1.13f412p-26f,
                                            0x1.972f14p-26f,
                                            -0x1.1d4eb6p-26f,
                                            0x1.737b88p-27f,
                                            -0x1.1267a8p-26f,
                                            0x1.5b8b46p-26f,
                                            -0x1.501c1p-30f,
                                            -0x1.74616cp-26f,
                                            0x1.33980cp-26f,
                                            -0x1.110e78p-29f,
                                            -0x1.777a5cp-26f};
  static constexpr float kAtanShort[1] = {-0x1.555556p-2f};
  static constexpr int kAtanDirectGap = 30;
};

// Horner evaluation c[0] + z·(c[1] + z·(… + z·c[N−1])).
template <class T, std::size_t N>
[[nodiscard]] constexpr T horner(const T (&c)[N], T z) {
  T acc = c[N - 1];
  for (std::size_t i = N - 1; i > 0; --i) {
    acc = c[i - 1] + z * acc;
  }
  return acc;
}

// x = k·π/2 + r, r = r.hi + r.lo, |r| ≤ π/4·(1 + 2^-20), quadrant = k mod 4.
template <class T>
struct ReducedAngle {
  DoubleWord<T> r;
  unsigned quadrant;
};

// Cody–Waite reduction for |x| ≤ kReductionLimit. k = round(x·2/π); x − k·P0 is exact (both are
// multiples of ulp(x − k·P0) and |x − k·P0| < 1), the next parts are subtracted with two-sum so
// that the cancellation near multiples of π/2 loses nothing: the tail is accurate to ≈ 2^-150
// (double) / 2^-70 (float) absolute, far below the smallest |r| of an in-domain argument.
template <class T>
[[nodiscard]] constexpr ReducedAngle<T> reduce_cody_waite(T x) {
  using C = TrigConstants<T>;
  const T k = round_to_integer(x * C::kTwoOverPi);
  T hi = x - k * C::kPio2Part[0];
  T lo = T(0);
  for (int i = 1; i < C::kExactParts; ++i) {
    const DoubleWord<T> s = two_sum(hi, -(k * C::kPio2Part[i]));
    hi = s.hi;
    lo += s.lo;
  }
  lo -= k * C::kPio2Part[C::kExactParts];
  const DoubleWord<T> r = fast_two_sum(hi, lo);
  const auto k_int = static_cast<std::int32_t>(k);
  return {r, static_cast<unsigned>(k_int) & 3u};
}

// Exact remainder for |x| beyond the Cody–Waite domain: x = q·P + x', 0 ≤ x' < P, P = fl(π/2),
// computed by binary long division of the significands (at most ~1100 steps for double).
// x' is exact; relative to the true π/2 the angle is off by q·(π/2 − P) (≈ 6e-17·q rad for
// double, 4e-8·q for float), so results there are finite and in [−1, 1] but lose accuracy.
template <class T>
[[nodiscard]] constexpr ReducedAngle<T> reduce_exact_mod_pio2(T x_abs) {
  using F = IeeeFormat<T>;
  using Bits = BitsOf<T>;
  using C = TrigConstants<T>;
  constexpr int kM = F::kMantissaBits;
  const Bits implicit = Bits{1} << kM;
  const Bits p_mant = (to_bits(C::kPio2Hi) & kMantissaMask<T>) | implicit;  // P = p_mant·2^-M
  Bits x_mant = (to_bits(x_abs) & kMantissaMask<T>) | implicit;  // x = x_mant·2^(ex−M)
  const int steps = exponent_of(x_abs);                          // ≥ 1: x > P·2^12 here
  unsigned q = 0;
  if (x_mant >= p_mant) {
    x_mant -= p_mant;
    q = 1;
  }
  for (int i = 0; i < steps; ++i) {
    x_mant <<= 1;
    q <<= 1;
    if (x_mant >= p_mant) {
      x_mant -= p_mant;
      q |= 1u;
    }
    q &= 3u;
  }
  const T reduced = static_cast<T>(x_mant) * pow2<T>(-kM);  // exact: x_mant < 2^(M+1)
  ReducedAngle<T> inner = reduce_cody_waite(reduced);
  inner.quadrant = (inner.quadrant + q) & 3u;
  return inner;
}

// sin(r.hi + r.lo) ≈ sin(r.hi) + r.lo·cos(r.hi), with sin(h) = h + h·z·S(z), cos(h) ≈ 1 − z/2.
// The head h is added last, so the error is ≈ 0.5 ulp + 2^-3·(poly error) for |r| ≤ π/4.
template <class T>
[[nodiscard]] constexpr T sin_kernel(DoubleWord<T> r) {
  using C = TrigConstants<T>;
  const T z = r.hi * r.hi;
  const T tail = r.hi * (z * horner(C::kSin, z)) + r.lo * (T(1) - T(0.5) * z);
  return r.hi + tail;
}

// cos(r.hi + r.lo) ≈ cos(r.hi) − r.lo·sin(r.hi) ≈ cos(h) − r.lo·h.
// 1 − h²/2 is formed exactly: h² = p + e (two_prod), w = 1 − p/2 with its rounding error e1
// recovered by fast-two-sum; the small terms are then added to w. Error ≈ 0.5 ulp + small.
template <class T>
[[nodiscard]] constexpr T cos_kernel(DoubleWord<T> r) {
  using C = TrigConstants<T>;
  const DoubleWord<T> sq = two_prod(r.hi, r.hi);
  const T half_z = T(0.5) * sq.hi;
  const DoubleWord<T> w = fast_two_sum(T(1), -half_z);
  const T z = sq.hi;
  const T tail = (w.lo - T(0.5) * sq.lo) + (z * z * horner(C::kCos, z) - r.lo * r.hi);
  return w.hi + tail;
}

template <class T>
[[nodiscard]] constexpr ReducedAngle<T> reduce_angle(T x) {
  using C = TrigConstants<T>;
  const T x_abs = abs(x);
  if (x_abs <= C::kReductionLimit) {
    return reduce_cody_waite(x);
  }
  ReducedAngle<T> red = reduce_exact_mod_pio2(x_abs);
  if (sign_bit(x)) {
    // x = −(q·P + r) = (−q)·P − r.
    red.r = {-red.r.hi, -red.r.lo};
    red.quadrant = (4u - red.quadrant) & 3u;
  }
  return red;
}

// sin and cos from one reduction; each component is computed exactly as sin_impl/cos_impl do.
template <class T>
[[nodiscard]] constexpr T sin_impl(T x) {
  if (is_nan(x) || is_inf(x)) {
    return canonical_nan<T>();
  }
  if (abs(x) < TrigConstants<T>::kTiny) {
    return x;  // sin x = x(1 − x²/6 + …) rounds to x; keeps sin(−0) = −0
  }
  const ReducedAngle<T> red = reduce_angle(x);
  switch (red.quadrant) {
    case 0:
      return sin_kernel(red.r);
    case 1:
      return cos_kernel(red.r);
    case 2:
      return -sin_kernel(red.r);
    default:
      return -cos_kernel(red.r);
  }
}

template <class T>
[[nodiscard]] constexpr T cos_impl(T x) {
  if (is_nan(x) || is_inf(x)) {
    return canonical_nan<T>();
  }
  if (abs(x) < TrigConstants<T>::kTiny) {
    return T(1);
  }
  const ReducedAngle<T> red = reduce_angle(x);
  switch (red.quadrant) {
    case 0:
      return cos_kernel(red.r);
    case 1:
      return -sin_kernel(red.r);
    case 2:
      return -cos_kernel(red.r);
    default:
      return sin_kernel(red.r);
  }
}

template <class T>
[[nodiscard]] constexpr SinCos<T> sincos_impl(T x) {
  if (is_nan(x) || is_inf(x)) {
    return {canonical_nan<T>(), canonical_nan<T>()};
  }
  if (abs(x) < TrigConstants<T>::kTiny) {
    return {x, T(1)};
  }
  const ReducedAngle<T> red = reduce_angle(x);
  const T s = sin_kernel(red.r);
  const T c = cos_kernel(red.r);
  switch (red.quadrant) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

// atan(t) for 0 ≤ t ≤ 1 + 2^-4, t = t.hi + t.lo, returned as a double-word.
// With c = j/8, j = round(8t): atan t = atan c + atan u, u = (t − c)/(1 + t·c), |u| ≤ 1/16.
// t − c is exact (Sterbenz, c/2 ≤ t ≤ 2c for j ≥ 1), 1 + t·c is formed with an exact product and
// u by a double-word division, so u carries ≈ 2p bits; atan u = u + u·z·A(z). Relative error of
// the double-word result ≈ 2^-(p+4).
template <class T>
[[nodiscard]] constexpr DoubleWord<T> atan_dw(DoubleWord<T> t) {
  using C = TrigConstants<T>;
  const int j = static_cast<int>(T(8) * t.hi + T(0.5));
  DoubleWord<T> u = t;
  if (j != 0) {
    const T c = static_cast<T>(j) * T(0.125);
    const DoubleWord<T> num = two_sum(t.hi - c, t.lo);
    const DoubleWord<T> tc = two_prod(t.hi, c);
    const DoubleWord<T> one_plus = two_sum(T(1), tc.hi);
    const DoubleWord<T> den = fast_two_sum(one_plus.hi, one_plus.lo + (tc.lo + t.lo * c));
    u = dw_div(num, den);
  }
  const T z = u.hi * u.hi;
  const T poly_tail = u.lo + u.hi * (z * horner(C::kAtan, z));
  const auto idx = static_cast<std::size_t>(j);
  const DoubleWord<T> head = two_sum(C::kAtanTableHi[idx], u.hi);
  return fast_two_sum(head.hi, head.lo + (C::kAtanTableLo[idx] + poly_tail));
}

// atan(small/big) for 0 < small ≤ big, big ∈ [1, 2) and small ≥ 2^-(gap+1), as a double-word.
// t = small/big rounded; j = round(128 t).
// - j ≥ 8 (t ≳ 0.0586): with c = j/128, atan t = atan c + atan u, u = (small − c·big)/(big +
//   c·small), |u| ≤ 1/256 + ε. big = h + l splits so that c·h and c·l are exact, and small − c·h
//   is exact (Sterbenz: 0.93 ≤ small/(c·h) ≤ 1.07), so the numerator is rounded once; u carries
//   ≤ 4·2^-p relative error, which is ≤ 0.27·2^-p relative to θ ≥ atan(7.5/128).
// - j < 8: t = t_hi + t_lo as a double-word (the exact residual small − t_hi·big, divided by
//   big), and the series of kAtan (|t| < 1/16) on it.
// Result error ≤ 0.3·2^-p relative before its final rounding (atan2: ≤ 0.8 ulp).
template <class T>
[[nodiscard]] constexpr DoubleWord<T> atan_of_ratio(T small, T big) {
  using C = TrigConstants<T>;
  const T t = small / big;
  const int j = static_cast<int>(T(128) * t + T(0.5));
  if (j < 8) {
    const DoubleWord<T> product = two_prod(t, big);
    const T residual = (small - product.hi) - product.lo;  // small − product.hi is exact
    const T t_lo = residual / big;
    const T z = t * t;
    return fast_two_sum(t, t_lo + t * (z * horner(C::kAtan, z)));
  }
  const T c = static_cast<T>(j) * T(0.0078125);
  const DoubleWord<T> big_parts = split(big);
  const T num = (small - c * big_parts.hi) - c * big_parts.lo;
  const T den = big + c * small;
  const T u = num / den;
  const T z = u * u;
  const T atan_u = u + u * (z * horner(C::kAtanShort, z));
  const auto idx = static_cast<std::size_t>(j);
  return fast_two_sum(C::kAtan128Hi[idx], C::kAtan128Lo[idx] + atan_u);
}

// a − b for double-words, renormalised.
template <class T>
[[nodiscard]] constexpr DoubleWord<T> dw_sub(DoubleWord<T> a, DoubleWord<T> b) {
  return dw_add(a, DoubleWord<T>{-b.hi, -b.lo});
}

// atan2(y, x) following C99 Annex F.9.1.4 for zeros, infinities and NaN.
// Finite nonzero case: a = |x|, b = |y|. If b ≤ a, θ = atan(b/a), else θ = π/2 − atan(a/b);
// x < 0 gives π − θ; the sign is that of y. Both operands are first scaled by the same power of
// two (exact); θ comes as a double-word from atan_of_ratio (≤ 0.3·2^-p relative error) and the
// quadrant's constant is added in double-word, so the result is within 0.8 ulp (one final
// rounding and that error; docs/math-accuracy.md gives the measured maximum).
template <class T>
[[nodiscard]] constexpr T atan2_impl(T y, T x) {
  using C = TrigConstants<T>;
  if (is_nan(x) || is_nan(y)) {
    return canonical_nan<T>();
  }
  const bool y_negative = sign_bit(y);
  const bool x_negative = sign_bit(x);
  const T a = abs(x);
  const T b = abs(y);
  DoubleWord<T> theta{T(0), T(0)};
  if (b == T(0)) {
    // atan2(±0, x): ±0 for x = +0 or x > 0, ±π for x = −0 or x < 0.
    return copy_sign(x_negative ? C::kPiHi : T(0), y_negative);
  }
  if (is_inf(a) && is_inf(b)) {
    return copy_sign(x_negative ? C::kThreePio4 : C::kPio4, y_negative);
  }
  if (a == T(0) || is_inf(b)) {
    return copy_sign(C::kPio2Hi, y_negative);
  }
  if (is_inf(a)) {
    return copy_sign(x_negative ? C::kPiHi : T(0), y_negative);
  }
  const bool swapped = b > a;
  const T big = swapped ? b : a;
  const T small = swapped ? a : b;
  const int e_big = exponent_of(big);
  const int e_small = exponent_of(small);
  if (e_big - e_small > C::kAtanDirectGap) {
    // t < 2^-gap: atan t = t to working precision; the quotient may be subnormal or zero.
    theta = {small / big, T(0)};
  } else {
    const T big_scaled = scale_pow2(big, -e_big);  // ∈ [1, 2), exact
    const T small_scaled = scale_pow2(small, -e_big);
    theta = atan_of_ratio(small_scaled, big_scaled);
  }
  // The quadrant: θ, π/2 − θ, π − θ or π/2 + θ, as one double-word sum K ± θ.
  if (swapped || x_negative) {
    const bool both = swapped && x_negative;
    const T k_hi = swapped ? C::kPio2Hi : C::kPiHi;
    const T k_lo = swapped ? C::kPio2Lo : C::kPiLo;
    const T sign = both ? T(1) : T(-1);
    const DoubleWord<T> head = two_sum(k_hi, sign * theta.hi);
    return copy_sign(head.hi + (head.lo + (k_lo + sign * theta.lo)), y_negative);
  }
  return copy_sign(theta.hi + theta.lo, y_negative);
}

// asin x = atan(x/√(1 − x²)). 1 − x² is formed exactly as a double-word (two_prod + two-sum) so
// that there is no cancellation near |x| = 1, and √ of it as a double-word (one Newton
// correction). For |x| ≤ 0.7, θ = atan(|x|/s); above, θ = π/2 − atan(s/|x|), both ratios ≤ 1.
// Error ≈ 0.5 ulp + small. |x| > 1 or NaN → canonical NaN; asin(±0) = ±0, asin(±1) = ±π/2.
template <class T>
[[nodiscard]] constexpr T asin_impl(T x) {
  using C = TrigConstants<T>;
  const T a = abs(x);
  if (!(a <= T(1))) {
    return canonical_nan<T>();
  }
  if (a < C::kTiny) {
    return x;  // asin x = x(1 + x²/6 + …) rounds to x
  }
  if (a == T(1)) {
    return copy_sign(C::kPio2Hi, sign_bit(x));
  }
  const DoubleWord<T> sq = two_prod(a, a);
  const DoubleWord<T> w0 = two_sum(T(1), -sq.hi);
  const DoubleWord<T> w = fast_two_sum(w0.hi, w0.lo - sq.lo);
  const T s_hi = sqrt(w.hi);
  const DoubleWord<T> s_sq = two_prod(s_hi, s_hi);
  const T s_lo = (((w.hi - s_sq.hi) - s_sq.lo) + w.lo) / (T(2) * s_hi);
  const DoubleWord<T> s = fast_two_sum(s_hi, s_lo);
  DoubleWord<T> theta{T(0), T(0)};
  if (a <= T(0.7)) {
    theta = atan_dw(dw_div(DoubleWord<T>{a, T(0)}, s));
  } else {
    theta =
        dw_sub(DoubleWord<T>{C::kPio2Hi, C::kPio2Lo}, atan_dw(dw_div(s, DoubleWord<T>{a, T(0)})));
  }
  return copy_sign(theta.hi + theta.lo, sign_bit(x));
}

// Rotation-vector coefficients (seed eq. 2, 9, 10: exp(φ̂) = I + (sin φ/φ)·φ̂ + ((1 − cos φ)/φ²)·φ̂²)
// as fixed-degree polynomials in u = φ² (no sqrt, no branch: constant cost per call).
//   sin φ/φ        = Σ (−1)^n u^n/(2n+1)!
//   (1 − cos φ)/φ² = Σ (−1)^n u^n/(2n+2)!
// Truncated after n = 8 (double) / n = 5 (float). Truncation error relative to the value is
// ≤ u^(N+1)/(2N+3)!·(1.2): < 2^-60 (double) / 2^-32 (float) for u ≤ 1, so the evaluation
// (≈ 0.5 ulp + Horner rounding) dominates up to |φ| = 1. Beyond, the truncation grows as
// u^(N+1): at |φ| = 2 it is ≈ 2^-42 (double), 2^-20 (float); the value stays finite for any
// finite u below ≈ 10^34 (double) / 10^6 (float) but is only meaningful for |φ| ≲ 1.5.
template <class T>
struct RotationCoefficients;

template <>
struct RotationCoefficients<double> {
  static constexpr double kSinc[9] = {1.0,
                                      -0x1.5555555555555p-3,
                                      0x1.1111111111111p-7,
                                      -0x1.a01a01a01a01ap-13,
                                      0x1.71de3a556c734p-19,
                                      -0x1.ae64567f544e4p-26,
                                      0x1.6124613a86d09p-33,
                                      -0x1.ae7f3e733b81fp-41,
                                      0x1.952c77030ad4ap-49};
  static constexpr double kCosc[9] = {0.5,
                                      -0x1.5555555555555p-5,
                                      0x1.6c16c16c16c17p-10,
                                      -0x1.a01a01a01a01ap-16,
                                      0x1.27e4fb7789f5cp-22,
                                      -0x1.1eed8eff8d898p-29,
                                      0x1.93974a8c07c9dp-37,
                                      -0x1.ae7f3e733b81fp-45,
                                      0x1.6827863b97d97p-53};
};

template <>
struct RotationCoefficients<float> {
  static constexpr float kSinc[6] = {
      1.0f, -0x1.555556p-3f, 0x1.111112p-7f, -0x1.a01a02p-13f, 0x1.71de3ap-19f, -0x1.ae6456p-26f};
  static constexpr float kCosc[6] = {
      0.5f, -0x1.555556p-5f, 0x1.6c16c2p-10f, -0x1.a01a02p-16f, 0x1.27e4fcp-22f, -0x1.1eed8ep-29f};
};

}  // namespace detail

// sin x, cos x, {sin x, cos x}. Domain of full accuracy (≤ 1 ulp measured, see
// docs/math-accuracy.md): |x| ≤ 2^20·π/2 ≈ 1.65e6 rad (double), |x| ≤ 2^12·π/2 ≈ 6434 rad (float).
// Beyond it the argument is reduced exactly modulo fl(π/2): finite, in [−1, 1], absolute error
// ≈ |x|·4e-17 (double) / |x|·3e-8 (float). ±inf, NaN → canonical NaN. sin(±0) = ±0.
// sincos(x) returns bit-for-bit {sin(x), cos(x)}.
[[nodiscard]] constexpr float sin(float x) {
  return detail::sin_impl(x);
}
[[nodiscard]] constexpr double sin(double x) {
  return detail::sin_impl(x);
}
[[nodiscard]] constexpr float cos(float x) {
  return detail::cos_impl(x);
}
[[nodiscard]] constexpr double cos(double x) {
  return detail::cos_impl(x);
}
[[nodiscard]] constexpr SinCos<float> sincos(float x) {
  return detail::sincos_impl(x);
}
[[nodiscard]] constexpr SinCos<double> sincos(double x) {
  return detail::sincos_impl(x);
}

// atan2(y, x) ∈ [−π, π], all quadrants, C99 Annex F special values; ≤ 1 ulp.
[[nodiscard]] constexpr float atan2(float y, float x) {
  return detail::atan2_impl(y, x);
}
[[nodiscard]] constexpr double atan2(double y, double x) {
  return detail::atan2_impl(y, x);
}

// asin x for |x| ≤ 1 (else canonical NaN); ≤ 1 ulp, including near 0 and ±1.
[[nodiscard]] constexpr float asin(float x) {
  return detail::asin_impl(x);
}
[[nodiscard]] constexpr double asin(double x) {
  return detail::asin_impl(x);
}

// sin(x)/x as a function of x_sq = x² [rad²]; exactly 1 at x_sq = 0. ≤ 2 ulp for x_sq ≤ 1
// (see RotationCoefficients above for the growth beyond). Branch-free, constant cost.
[[nodiscard]] constexpr float sin_x_over_x(float x_sq) {
  return detail::horner(detail::RotationCoefficients<float>::kSinc, x_sq);
}
[[nodiscard]] constexpr double sin_x_over_x(double x_sq) {
  return detail::horner(detail::RotationCoefficients<double>::kSinc, x_sq);
}

// (1 − cos x)/x² as a function of x_sq = x² [rad²]; exactly 0.5 at x_sq = 0. ≤ 2 ulp for
// x_sq ≤ 1. Branch-free, constant cost.
[[nodiscard]] constexpr float one_minus_cos_x_over_x_sq(float x_sq) {
  return detail::horner(detail::RotationCoefficients<float>::kCosc, x_sq);
}
[[nodiscard]] constexpr double one_minus_cos_x_over_x_sq(double x_sq) {
  return detail::horner(detail::RotationCoefficients<double>::kCosc, x_sq);
}

}  // namespace sins::math
