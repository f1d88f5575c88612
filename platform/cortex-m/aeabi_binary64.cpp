// binary64 addition, subtraction and conversions to binary64 for Cortex-M targets without a
// double-precision FPU, replacing the run-time library's (libgcc's _arm_addsubdf3.o), which rounds
// some subtractions wrongly (sins/platform/soft_binary64.hpp). Every symbol of that object is
// defined here, so the linker never pulls it in and no definition is duplicated. The run-time ABI
// (Arm RTABI32) passes doubles in core registers, hence pcs("aapcs") also under the hard-float ABI.
//
// The addition itself is Thumb-2 assembly for two normal operands (the common case on the cycle's
// path), the same algorithm as sins::platform::soft_binary64::add (see there), and hands every
// other operand pair to that C++ function, which the host tests against its FPU. The firmware test
// sins_soft_binary64_check compares the two on the target for every operand class.
//
// The multiplication keeps the library's (correctly rounded) routine and puts a shorter path for
// the common operands in front of it (__wrap___aeabi_dmul below); the firmware test
// sins_binary64_mul_check compares the two on the target.
#include <bit>
#include <cstdint>

#include "sins/platform/soft_binary64.hpp"

namespace sb = sins::platform::soft_binary64;

namespace {
double to_double(std::uint64_t bits) {
  return std::bit_cast<double>(bits);
}
std::uint64_t bits_of(double x) {
  return std::bit_cast<std::uint64_t>(x);
}
}  // namespace

extern "C" {

// a + b for the operands the assembly below does not take: zeros, subnormals, infinities, NaN.
[[gnu::pcs("aapcs"), gnu::used]] double sins_binary64_add_general(double a, double b) noexcept {
  return to_double(sb::add(bits_of(a), bits_of(b)));
}

// Pieces of __aeabi_dadd that both sign paths take, each path its own copy so that neither
// branches back into the other.
// b (r3:r2) shifted right by d (r5) < 32, the bits shifted out in the guard word r6 (a register
// shift by 32 gives 0, so d = 0 leaves r6 = 0).
#define SINS_DADD_ALIGN_NEAR \
  "rsb    r7, r5, #32\n"     \
  "lsl    r6, r2, r7\n"      \
  "lsr    r2, r2, r5\n"      \
  "lsl    r7, r3, r7\n"      \
  "orr    r2, r2, r7\n"      \
  "lsr    r3, r3, r5\n"
// The same for 32 <= d < 55: the bits out in r6, the rest below it ORed into its bit 0.
#define SINS_DADD_ALIGN_FAR \
  "sub    r7, r5, #32\n"    \
  "rsb    r8, r7, #32\n"    \
  "lsl    r6, r3, r8\n"     \
  "lsr    r3, r3, r7\n"     \
  "lsl    r8, r2, r8\n"     \
  "lsr    r2, r2, r7\n"     \
  "orr    r6, r6, r2\n"     \
  "mov    r2, r3\n"         \
  "movs   r3, #0\n"         \
  "cmp    r8, #0\n"         \
  "it     ne\n"             \
  "orrne  r6, r6, #1\n"
// Round to nearest even by the guard word r6 (C: its bit 31, the round bit; Z: exactly 2^31, a
// tie, which rounds up iff the significand is odd) and put the exponent e - 1 (r4 holds e) into
// the high word, where the implicit bit adds 1 and a rounding carry out of the significand one
// more.
#define SINS_DADD_ROUND      \
  "sub    r4, r4, #1\n"      \
  "cmp    r6, #0x80000000\n" \
  "it     eq\n"              \
  "lsrseq r7, r0, #1\n"      \
  "adcs   r0, r0, #0\n"      \
  "adc    r1, r1, r4, lsl #20\n"

// a + b, a in r1:r0 and b in r3:r2 (high:low words), the sum in r1:r0; soft_binary64::add's
// result for every operand pair. Two normal operands with |a| >= |b| after an exchange: r4 holds
// the exponent e of a, r5 the difference d, lr the sign of the result, r12 the opposite-signs flag
// (bit 31). The significands (implicit bit at bit 20 of the high word) are aligned with the bits
// of b shifted out kept in a guard word r6: exactly for d < 32, with the rest ORed into its bit 0
// beyond (rounding to odd, which keeps the final rounding correct). For d >= 55 the sum rounds to
// a. Opposite signs with d <= 1 give an exact difference, normalised by counting leading zeros (a
// subnormal result included); for d >= 2 the difference loses at most one bit position. Rounding to
// nearest even reads the guard word: its bit 31 is the round bit, a guard word of exactly 2^31 is a
// tie.
[[gnu::naked, gnu::pcs("aapcs"), gnu::used]] double __aeabi_dadd(double /*a*/,
                                                                 double /*b*/) noexcept {
  asm volatile(
      "push   {r4, r5, r6, r7, r8, lr}\n"
      // Both exponent fields in 1..2046, else the zero shortcuts or the general routine.
      "ubfx   r4, r1, #20, #11\n"
      "ubfx   r5, r3, #20, #11\n"
      "sub    r6, r4, #1\n"
      "sub    r7, r5, #1\n"
      "movw   r12, #2045\n"
      "cmp    r6, r12\n"
      "it     ls\n"
      "cmpls  r7, r12\n"
      "bhi    90f\n"
      // |a| >= |b| (magnitudes order as their bit patterns), else exchange a and b; d = ea - eb
      // first, then for an exchange e = ea - d and -d.
      "bic    r6, r1, #0x80000000\n"
      "bic    r7, r3, #0x80000000\n"
      "subs   r5, r4, r5\n"
      "cmp    r0, r2\n"
      "sbcs   r6, r6, r7\n"
      "bcs    1f\n"
      "mov    r6, r0\n"
      "mov    r0, r2\n"
      "mov    r2, r6\n"
      "mov    r6, r1\n"
      "mov    r1, r3\n"
      "mov    r3, r6\n"
      "sub    r4, r4, r5\n"
      "rsb    r5, r5, #0\n"
      "1:\n"
      "cmp    r5, #55\n"
      "bhs    99f\n"  // b below a quarter ulp of a: the sum is a
      "and    lr, r1, #0x80000000\n"
      "eors   r12, r1, r3\n"  // N: opposite signs (bfc and orr leave the flags)
      "bfc    r1, #20, #12\n"
      "orr    r1, r1, #0x100000\n"
      "bfc    r3, #20, #12\n"
      "orr    r3, r3, #0x100000\n"
      "bmi    50f\n"
      // Same signs. b shifted right by d, the bits shifted out in r6.
      "cmp    r5, #32\n"
      "bhs    31f\n" SINS_DADD_ALIGN_NEAR
      // A carry into bit 21 goes back by one bit, the bit out ORed into the guard.
      "20:\n"
      "adds   r0, r0, r2\n"
      "adc    r1, r1, r3\n"
      "tst    r1, #0x200000\n"
      "beq    60f\n"
      "and    r7, r6, #1\n"
      "lsrs   r1, r1, #1\n"
      "rrxs   r0, r0\n"
      "rrx    r6, r6\n"
      "orr    r6, r6, r7\n"
      "add    r4, r4, #1\n"
      // Round; only a sum can overflow.
      "60:\n" SINS_DADD_ROUND
      "cmn    r1, #0x100000\n"  // negative iff the exponent field reached 0x7FF
      "bmi    85f\n"
      "orr    r1, r1, lr\n"
      "pop    {r4, r5, r6, r7, r8, pc}\n"
      "85:\n"  // overflow: infinity with the sign
      "movs   r0, #0\n"
      "movs   r1, #0\n"
      "movt   r1, #0x7FF0\n"
      "orr    r1, r1, lr\n"
      "99:\n"
      "pop    {r4, r5, r6, r7, r8, pc}\n"
      // Same signs, 32 <= d < 55: b >> d, the bits out in r6, the rest ORed into its bit 0.
      "31:\n" SINS_DADD_ALIGN_FAR
      "b      20b\n"
      // Opposite signs.
      "50:\n"
      "cmp    r5, #2\n"
      "blo    70f\n"  // d <= 1: a cancellation
      "cmp    r5, #32\n"
      "bhs    51f\n" SINS_DADD_ALIGN_NEAR
      // d >= 2: (a, 0) - (b, guard), then at most one bit to the left.
      "52:\n"
      "rsbs   r6, r6, #0\n"
      "sbcs   r0, r0, r2\n"
      "sbc    r1, r1, r3\n"
      "tst    r1, #0x100000\n"
      "bne    65f\n"
      "adds   r6, r6, r6\n"
      "adcs   r0, r0, r0\n"
      "adc    r1, r1, r1\n"
      "sub    r4, r4, #1\n"
      // Round; a difference cannot overflow.
      "65:\n" SINS_DADD_ROUND
      "orr    r1, r1, lr\n"
      "pop    {r4, r5, r6, r7, r8, pc}\n"
      "51:\n"  // opposite signs, 32 <= d < 55: as for same signs
      SINS_DADD_ALIGN_FAR
      "b      52b\n"
      // Opposite signs, d <= 1: the difference is exact. For d = 1 one shift left folds the guard
      // (at most its bit 31) into the significand; then the leading one goes back to bit 20 of
      // the high word, at most down to e = 1, where the result is subnormal (exponent field 0).
      "70:\n"
      "cbnz   r5, 71f\n"
      "subs   r0, r0, r2\n"  // d = 0: no guard, and always a loss of at least one bit
      "sbc    r1, r1, r3\n"
      "movs   r6, #0\n"
      "b      74f\n"
      "71:\n"  // d = 1 (so e >= 2)
      "lsls   r6, r2, #31\n"
      "lsrs   r3, r3, #1\n"
      "rrx    r2, r2\n"
      "rsbs   r6, r6, #0\n"
      "sbcs   r0, r0, r2\n"
      "sbc    r1, r1, r3\n"
      "tst    r1, #0x100000\n"
      "bne    65b\n"
      "adds   r6, r6, r6\n"
      "adcs   r0, r0, r0\n"
      "adc    r1, r1, r1\n"
      "sub    r4, r4, #1\n"
      "tst    r1, #0x100000\n"
      "bne    65b\n"
      "74:\n"
      "orrs   r7, r0, r1\n"
      "beq    80f\n"
      "clz    r7, r1\n"
      "cmp    r1, #0\n"
      "bne    72f\n"
      "clz    r7, r0\n"
      "add    r7, r7, #32\n"
      "72:\n"
      "sub    r7, r7, #11\n"
      "cmp    r7, r4\n"
      "it     ge\n"
      "subge  r7, r4, #1\n"
      "sub    r4, r4, r7\n"
      "cmp    r7, #32\n"
      "bhs    73f\n"
      "rsb    r8, r7, #32\n"
      "lsl    r1, r1, r7\n"
      "lsr    r8, r0, r8\n"  // shift 0: a register shift by 32 gives 0
      "orr    r1, r1, r8\n"
      "lsl    r0, r0, r7\n"
      "b      65b\n"
      "73:\n"
      "sub    r7, r7, #32\n"
      "lsl    r1, r0, r7\n"
      "movs   r0, #0\n"
      "b      65b\n"
      "80:\n"  // exact cancellation: +0
      "movs   r0, #0\n"
      "movs   r1, #0\n"
      "pop    {r4, r5, r6, r7, r8, pc}\n"
      // Not both normal: x + (+-0) = x and (+-0) + x = x for a normal x; the rest in C++.
      "90:\n"
      "cmp    r6, r12\n"
      "bhi    91f\n"
      "orrs   r6, r2, r3, lsl #1\n"
      "bne    92f\n"
      "pop    {r4, r5, r6, r7, r8, pc}\n"
      "91:\n"
      "cmp    r7, r12\n"
      "bhi    92f\n"
      "orrs   r6, r0, r1, lsl #1\n"
      "bne    92f\n"
      "mov    r0, r2\n"
      "mov    r1, r3\n"
      "pop    {r4, r5, r6, r7, r8, pc}\n"
      "92:\n"
      "pop    {r4, r5, r6, r7, r8, lr}\n"
      "b      sins_binary64_add_general\n");
}

#undef SINS_DADD_ALIGN_NEAR
#undef SINS_DADD_ALIGN_FAR
#undef SINS_DADD_ROUND

// a - b = a + (-b), and the reverse subtraction b - a = b + (-a): a sign flip (and for the
// reverse one an exchange of the operands), then the addition.
[[gnu::naked, gnu::pcs("aapcs"), gnu::used]] double __aeabi_dsub(double /*a*/,
                                                                 double /*b*/) noexcept {
  asm volatile(
      "eor    r3, r3, #0x80000000\n"
      "b      __aeabi_dadd\n");
}
[[gnu::naked, gnu::pcs("aapcs"), gnu::used]] double __aeabi_drsub(double /*a*/,
                                                                  double /*b*/) noexcept {
  asm volatile(
      "mov    r12, r0\n"
      "mov    r0, r2\n"
      "mov    r2, r12\n"
      "mov    r12, r1\n"
      "mov    r1, r3\n"
      "eor    r3, r12, #0x80000000\n"
      "b      __aeabi_dadd\n");
}
[[gnu::pcs("aapcs"), gnu::used]] double __aeabi_f2d(float f) noexcept {
  return to_double(sb::from_binary32(std::bit_cast<std::uint32_t>(f)));
}
[[gnu::pcs("aapcs"), gnu::used]] double __aeabi_i2d(int i) noexcept {
  return to_double(sb::from_int64(i));
}
[[gnu::pcs("aapcs"), gnu::used]] double __aeabi_ui2d(unsigned u) noexcept {
  return to_double(sb::from_uint64(u));
}
[[gnu::pcs("aapcs"), gnu::used]] double __aeabi_l2d(long long i) noexcept {
  return to_double(sb::from_int64(i));
}
[[gnu::pcs("aapcs"), gnu::used]] double __aeabi_ul2d(unsigned long long u) noexcept {
  return to_double(sb::from_uint64(u));
}

// a * b, a in r1:r0 and b in r3:r2, the product in r1:r0, bit for bit the run-time library's
// __aeabi_dmul (correctly rounded, to nearest even), which the linker renames __real___aeabi_dmul
// (--wrap=__aeabi_dmul, platform/CMakeLists.txt): every call the compiler emits comes here. The
// assembly takes two normal operands whose product is normal and cannot overflow (the sum s of
// the biased exponents in 1024..3067), and a zero times a finite operand; everything else goes
// to the library. The significands with their implicit bits, ma and mb in [2^52, 2^53), are
// multiplied as ma 2^11 (a 64-bit word pair) by mb with UMULL and UMAAL (as in
// sins::detail::signed_wide_mul), giving P in [2^115, 2^117) in r12:r0:r6:r5. Below 2^116 it is
// shifted left by one bit. Then r12:r0 is the 53-bit significand, bit 31 of r6 the round bit and
// the rest of r6 and r5 the sticky bits; the biased exponent is s - 1022, one less after the
// shift. Round to nearest even; a rounding carry out of the significand goes into the exponent.
[[gnu::naked, gnu::pcs("aapcs"), gnu::used]] double __wrap___aeabi_dmul(double /*a*/,
                                                                        double /*b*/) noexcept {
  asm volatile(
      "push   {r4, r5, r6, lr}\n"
      // Both exponent fields in 1..2046, else the zero shortcut or the library.
      "ubfx   r4, r1, #20, #11\n"
      "ubfx   r5, r3, #20, #11\n"
      "sub    r6, r4, #1\n"
      "sub    lr, r5, #1\n"
      "movw   r12, #2045\n"
      "cmp    r6, r12\n"
      "it     ls\n"
      "cmpls  lr, r12\n"
      "bhi    8f\n"
      // A normal product that cannot overflow, even after rounding: s in 1024..3067.
      "add    r4, r4, r5\n"
      "sub    r6, r4, #1024\n"
      "movw   r12, #2043\n"
      "cmp    r6, r12\n"
      "bhi    9f\n"
      "eor    lr, r1, r3\n"
      "and    lr, lr, #0x80000000\n"  // the sign of the product
      // ma 2^11 in r1:r0 (the shift drops a's exponent and sign), mb in r3:r2.
      "orr    r1, r1, #0x00100000\n"
      "lsl    r1, r1, #11\n"
      "orr    r1, r1, r0, lsr #21\n"
      "lsl    r0, r0, #11\n"
      "ubfx   r3, r3, #0, #20\n"
      "orr    r3, r3, #0x00100000\n"
      "umull  r5, r6, r0, r2\n"
      "umull  r0, r12, r0, r3\n"
      "umaal  r6, r0, r1, r2\n"
      "umaal  r0, r12, r1, r3\n"  // P = r12:r0:r6:r5
      "subw   r4, r4, #1023\n"    // e - 1 for P >= 2^116
      "tst    r12, #0x00100000\n"
      "bne    1f\n"
      "adds   r6, r6, r6\n"
      "adcs   r0, r0, r0\n"
      "adc    r12, r12, r12\n"
      "sub    r4, r4, #1\n"
      "1:\n"
      // The lowest word into the sticky bits: its low 11 bits are zero (ma 2^11), so it is not
      // zero iff it is not zero shifted right by 11, which leaves r6's round bit alone.
      "orr    r6, r6, r5, lsr #11\n"
      "add    r1, lr, r4, lsl #20\n"
      "add    r1, r1, r12\n"  // the implicit bit adds 1 to e - 1
      "lsls   r6, r6, #1\n"   // C: the round bit; Z: no sticky bit
      "bcc    3f\n"
      "bne    2f\n"
      "tst    r0, #1\n"  // a tie: to even
      "beq    3f\n"
      "2:\n"
      "adds   r0, r0, #1\n"
      "adc    r1, r1, #0\n"
      "3:\n"
      "pop    {r4, r5, r6, pc}\n"
      // Not both normal. Neither infinite nor NaN, and one of them zero: a zero of the sign of
      // the product.
      "8:\n"
      "movw   r12, #2047\n"
      "cmp    r4, r12\n"
      "it     ne\n"
      "cmpne  r5, r12\n"
      "beq    9f\n"
      "orrs   r6, r0, r1, lsl #1\n"
      "it     ne\n"
      "orrsne r6, r2, r3, lsl #1\n"
      "bne    9f\n"
      "eor    r1, r1, r3\n"
      "and    r1, r1, #0x80000000\n"
      "movs   r0, #0\n"
      "pop    {r4, r5, r6, pc}\n"
      "9:\n"
      "pop    {r4, r5, r6, lr}\n"
      "b.w    __real___aeabi_dmul\n");
}

// The GNU names of the same functions.
[[gnu::pcs("aapcs"), gnu::alias("__aeabi_dadd")]] double __adddf3(double a, double b) noexcept;
[[gnu::pcs("aapcs"), gnu::alias("__aeabi_dsub")]] double __subdf3(double a, double b) noexcept;
[[gnu::pcs("aapcs"), gnu::alias("__aeabi_f2d")]] double __extendsfdf2(float f) noexcept;
[[gnu::pcs("aapcs"), gnu::alias("__aeabi_i2d")]] double __floatsidf(int i) noexcept;
[[gnu::pcs("aapcs"), gnu::alias("__aeabi_ui2d")]] double __floatunsidf(unsigned u) noexcept;
[[gnu::pcs("aapcs"), gnu::alias("__aeabi_l2d")]] double __floatdidf(long long i) noexcept;
[[gnu::pcs("aapcs"), gnu::alias("__aeabi_ul2d")]] double __floatundidf(
    unsigned long long u) noexcept;

}  // extern "C"
