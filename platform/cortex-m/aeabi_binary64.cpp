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

// a + b, a in r1:r0 and b in r3:r2 (high:low words), the sum in r1:r0. Registers: r4 and r5 the
// biased exponents, then r4 the result's exponent e and r5 the exponent difference d; lr the sign
// of the result; r12 the opposite-signs flag (bit 31). The significands are 64-bit pairs with the
// implicit bit at bit 62 and 10 bits below the 53 of the result, as in soft_binary64::add.
[[gnu::naked, gnu::pcs("aapcs"), gnu::used]] double __aeabi_dadd(double /*a*/,
                                                                 double /*b*/) noexcept {
  asm volatile(
      "push   {r4, r5, r6, r7, lr}\n"
      // Both exponent fields in 1..2046, else the general routine.
      "ubfx   r4, r1, #20, #11\n"
      "ubfx   r5, r3, #20, #11\n"
      "sub    r6, r4, #1\n"
      "sub    r7, r5, #1\n"
      "movw   r12, #2045\n"
      "cmp    r6, r12\n"
      "it     ls\n"
      "cmpls  r7, r12\n"
      "bhi    90f\n"
      // |a| >= |b| (magnitudes order as their bit patterns), else swap a and b.
      "bic    r6, r1, #0x80000000\n"
      "bic    r7, r3, #0x80000000\n"
      "cmp    r0, r2\n"
      "sbcs   r6, r6, r7\n"
      "bcs    1f\n"
      "mov    r6, r0\n"
      "mov    r0, r2\n"
      "mov    r2, r6\n"
      "mov    r6, r1\n"
      "mov    r1, r3\n"
      "mov    r3, r6\n"
      "mov    r6, r4\n"
      "mov    r4, r5\n"
      "mov    r5, r6\n"
      "1:\n"
      "and    lr, r1, #0x80000000\n"
      "eor    r12, r1, r3\n"
      // s = (fraction | 2^52) << 10 for both.
      "lsls   r1, r1, #12\n"
      "lsrs   r1, r1, #2\n"
      "orr    r1, r1, #0x40000000\n"
      "orr    r1, r1, r0, lsr #22\n"
      "lsls   r0, r0, #10\n"
      "lsls   r3, r3, #12\n"
      "lsrs   r3, r3, #2\n"
      "orr    r3, r3, #0x40000000\n"
      "orr    r3, r3, r2, lsr #22\n"
      "lsls   r2, r2, #10\n"
      // b's significand shifted right by d with the bits shifted out ORed into bit 0.
      "subs   r5, r4, r5\n"
      "beq    3f\n"
      "cmp    r5, #32\n"
      "bhs    2f\n"
      "rsb    r6, r5, #32\n"
      "lsl    r7, r2, r6\n"
      "lsr    r2, r2, r5\n"
      "lsl    r6, r3, r6\n"
      "orr    r2, r2, r6\n"
      "lsr    r3, r3, r5\n"
      "cmp    r7, #0\n"
      "it     ne\n"
      "orrne  r2, r2, #1\n"
      "b      3f\n"
      "2:\n"
      "cmp    r5, #63\n"
      "bhs    25f\n"
      "sub    r6, r5, #32\n"
      "rsb    r7, r5, #64\n"
      "lsl    r7, r3, r7\n"  // a register shift by 32 gives 0 (d == 32)
      "orr    r7, r7, r2\n"
      "lsr    r2, r3, r6\n"
      "movs   r3, #0\n"
      "cmp    r7, #0\n"
      "it     ne\n"
      "orrne  r2, r2, #1\n"
      "b      3f\n"
      "25:\n"
      "movs   r2, #1\n"
      "movs   r3, #0\n"
      "3:\n"
      "cmp    r12, #0\n"
      "blt    4f\n"
      // Same signs: the sum is below 2^64; a carry into bit 63 goes back with jamming.
      "adds   r0, r0, r2\n"
      "adc    r1, r1, r3\n"
      "cmp    r1, #0\n"
      "bge    6f\n"
      "and    r6, r0, #1\n"
      "lsrs   r0, r0, #1\n"
      "orr    r0, r0, r1, lsl #31\n"
      "orr    r0, r0, r6\n"
      "lsrs   r1, r1, #1\n"
      "adds   r4, r4, #1\n"
      "b      6f\n"
      // Opposite signs: the leading one back to bit 62, at most down to exponent 1 (subnormal).
      "4:\n"
      "subs   r0, r0, r2\n"
      "sbc    r1, r1, r3\n"
      "orrs   r6, r0, r1\n"
      "beq    80f\n"
      "clz    r6, r1\n"
      "cmp    r1, #0\n"
      "bne    5f\n"
      "clz    r6, r0\n"
      "adds   r6, r6, #32\n"
      "5:\n"
      "subs   r6, r6, #1\n"
      "cmp    r6, r4\n"
      "it     ge\n"
      "subge  r6, r4, #1\n"
      "subs   r4, r4, r6\n"
      "cmp    r6, #32\n"
      "bhs    55f\n"
      "rsb    r7, r6, #32\n"
      "lsl    r1, r1, r6\n"
      "lsr    r7, r0, r7\n"  // shift 0: a register shift by 32 gives 0
      "orr    r1, r1, r7\n"
      "lsl    r0, r0, r6\n"
      "b      6f\n"
      "55:\n"
      "sub    r6, r6, #32\n"
      "lsl    r1, r0, r6\n"
      "movs   r0, #0\n"
      // Round to nearest even at bit 10, then ((e - 1) << 52) + m, overflowing to infinity.
      "6:\n"
      "ubfx   r6, r0, #0, #10\n"
      "adds   r0, r0, #0x200\n"
      "adc    r1, r1, #0\n"
      "lsrs   r0, r0, #10\n"
      "orr    r0, r0, r1, lsl #22\n"
      "lsrs   r1, r1, #10\n"
      "cmp    r6, #0x200\n"
      "it     eq\n"
      "biceq  r0, r0, #1\n"
      "subs   r4, r4, #1\n"
      "add    r1, r1, r4, lsl #20\n"
      "lsrs   r6, r1, #20\n"
      "movw   r12, #2047\n"
      "cmp    r6, r12\n"
      "bhs    85f\n"
      "orr    r1, r1, lr\n"
      "pop    {r4, r5, r6, r7, pc}\n"
      "80:\n"  // exact cancellation: +0
      "movs   r0, #0\n"
      "movs   r1, #0\n"
      "pop    {r4, r5, r6, r7, pc}\n"
      "85:\n"  // infinity with the sign
      "movs   r0, #0\n"
      "movs   r1, #0\n"
      "movt   r1, #0x7FF0\n"
      "orr    r1, r1, lr\n"
      "pop    {r4, r5, r6, r7, pc}\n"
      // Not both normal: x + (+-0) = x and (+-0) + x = x for a normal x; the rest in C++.
      "90:\n"
      "cmp    r6, r12\n"
      "bhi    91f\n"
      "orrs   r6, r2, r3, lsl #1\n"
      "bne    92f\n"
      "pop    {r4, r5, r6, r7, pc}\n"
      "91:\n"
      "cmp    r7, r12\n"
      "bhi    92f\n"
      "orrs   r6, r0, r1, lsl #1\n"
      "bne    92f\n"
      "mov    r0, r2\n"
      "mov    r1, r3\n"
      "pop    {r4, r5, r6, r7, pc}\n"
      "92:\n"
      "pop    {r4, r5, r6, r7, lr}\n"
      "b      sins_binary64_add_general\n");
}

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
