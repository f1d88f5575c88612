// binary64 addition, subtraction and conversions to binary64 for Cortex-M targets without a
// double-precision FPU, replacing the run-time library's (libgcc's _arm_addsubdf3.o), which rounds
// some subtractions wrongly (sins/platform/soft_binary64.hpp). Every symbol of that object is
// defined here, so the linker never pulls it in and no definition is duplicated. The run-time ABI
// (Arm RTABI32) passes doubles in core registers, hence pcs("aapcs") also under the hard-float ABI.
//
// The addition itself is Thumb-2 assembly for two normal operands below the largest binades (the
// common case on the cycle's path) and for zeros, the same algorithm as
// sins::platform::soft_binary64::add (see there), and hands every other operand pair to that C++
// function, which the host tests against its FPU. The firmware test
// sins_soft_binary64_check compares the two on the target for every operand class.
//
// The multiplication and the division keep the library's (correctly rounded) routines and put a
// shorter path for the common operands in front of them (__wrap___aeabi_dmul and
// __wrap___aeabi_ddiv below); the firmware tests sins_binary64_mul_check and
// sins_binary64_div_check compare each pair on the target.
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

// a + b, a in r1:r0 and b in r3:r2 (high:low words), the sum in r1:r0; soft_binary64::add's
// result for every operand pair. Two normal operands are ordered by their exponents, and each
// order has its own copy of the paths (the assembler macro sins_dadd_paths), so no operands are
// exchanged: r4 holds the larger exponent e, r5 the difference d, lr the sign of the result, r12
// the opposite-signs flag (bit 31). For d = 0 the order of the significands is not known: a sum
// does not need it, and a negative difference is negated. The significands (implicit bit at bit 20
// of the high word) are aligned with the bits of the smaller shifted out kept in a guard word r6:
// exactly for d < 32, with the rest ORed into its bit 0 beyond (rounding to odd, which keeps the
// final rounding correct). For d >= 55 the sum rounds to the larger. Opposite signs with d <= 1
// give an exact difference, normalised by counting leading zeros (a subnormal result included); for
// d >= 2 the difference loses at most one bit position. Rounding to nearest even reads the guard
// word: its bit 31 is the round bit, a guard word of exactly 2^31 is a tie. Two zeros, and a zero
// and a normal operand, are answered here too; every other pair goes to sins_binary64_add_general.
[[gnu::naked, gnu::pcs("aapcs"), gnu::used]] double __aeabi_dadd(double /*a*/,
                                                                 double /*b*/) noexcept {
  asm volatile(R"(
    @ sh:sl (the smaller significand) shifted right by d (r5) < 32, the bits shifted out in the
    @ guard word r6 (a register shift by 32 gives 0, so d = 0 leaves r6 = 0).
    .macro sins_dadd_align_near sh, sl
      rsb    r7, r5, #32
      lsl    r6, \sl, r7
      lsr    \sl, \sl, r5
      lsl    r7, \sh, r7
      orr    \sl, \sl, r7
      lsr    \sh, \sh, r5
    .endm
    @ The same for 32 <= d < 55: the bits out in r6, the rest below it ORed into its bit 0.
    .macro sins_dadd_align_far sh, sl
      sub    r7, r5, #32
      rsb    r8, r7, #32
      lsl    r6, \sh, r8
      lsr    \sh, \sh, r7
      lsl    r8, \sl, r8
      lsr    \sl, \sl, r7
      orr    r6, r6, \sl
      mov    \sl, \sh
      movs   \sh, #0
      cmp    r8, #0
      it     ne
      orrne  r6, r6, #1
    .endm
    @ Round to nearest even by the guard word r6 (C: its bit 31, the round bit; Z: exactly 2^31,
    @ a tie, which rounds up iff the significand is odd) and put the exponent e - 1 (r4) into the
    @ high word, where the implicit bit adds 1 and a rounding carry out of the significand one
    @ more.
    .macro sins_dadd_round
      cmp    r6, #0x80000000
      it     eq
      lsrseq r7, r0, #1
      adcs   r0, r0, #0
      adc    r1, r1, r4, lsl #20
    .endm
    @ Everything after the operands are ordered, the larger in bh:bl and the smaller in sh:sl;
    @ the sum or difference is formed in r1:r0 either way. n prefixes the local labels of the
    @ copy. The smaller operand below a quarter ulp of the larger (d >= 55): the sum is the
    @ larger, which the caller's code after the copy returns. An exact cancellation (d <= 1)
    @ continues at the shared normalisation, label 74.
    .macro sins_dadd_paths bh, bl, sh, sl, n
      cmp    r5, #55
      bhs    \n\()99f
      and    lr, \bh, #0x80000000
      eors   r12, r1, r3          @ N: opposite signs (bfc and orr leave the flags)
      bfc    r1, #20, #12
      orr    r1, r1, #0x100000
      bfc    r3, #20, #12
      orr    r3, r3, #0x100000
      bmi    \n\()50f
      @ Same signs: the smaller shifted right by d.
      cmp    r5, #32
      bhs    \n\()31f
      sins_dadd_align_near \sh, \sl
      @ A carry into bit 21 goes back by one bit, the bit out ORed into the guard.
    \n\()20:
      adds   r0, \bl, \sl
      adc    r1, \bh, \sh
      tst    r1, #0x200000
      beq    \n\()60f
      and    r7, r6, #1
      lsrs   r1, r1, #1
      rrxs   r0, r0
      rrx    r6, r6
      orr    r6, r6, r7
      add    r4, r4, #1
      @ Round. No sum overflows: both exponent fields are at most 2041.
    \n\()60:
      sins_dadd_round
      orr    r1, r1, lr
      pop    {r4, r5, r6, r7, r8, pc}
    \n\()31:                      @ same signs, 32 <= d < 55
      sins_dadd_align_far \sh, \sl
      b      \n\()20b
      @ Opposite signs.
    \n\()50:
      cmp    r5, #2
      blo    \n\()70f             @ d <= 1: a cancellation
      cmp    r5, #32
      bhs    \n\()51f
      sins_dadd_align_near \sh, \sl
      @ d >= 2: (larger, 0) - (smaller, guard), then at most one bit to the left.
    \n\()52:
      rsbs   r6, r6, #0
      sbcs   r0, \bl, \sl
      sbc    r1, \bh, \sh
      tst    r1, #0x100000
      bne    \n\()65f
      adds   r6, r6, r6
      adcs   r0, r0, r0
      adc    r1, r1, r1
      sub    r4, r4, #1
      @ Round; a difference cannot overflow.
    \n\()65:
      sins_dadd_round
      orr    r1, r1, lr
      pop    {r4, r5, r6, r7, r8, pc}
    \n\()51:                      @ opposite signs, 32 <= d < 55: as for same signs
      sins_dadd_align_far \sh, \sl
      b      \n\()52b
      @ Opposite signs, d <= 1: the difference is exact. For d = 1 one shift left folds the
      @ guard (at most its bit 31) into the significand.
    \n\()70:
      cbnz   r5, \n\()71f
      @ d = 0: no guard, and always a loss of at least one bit. The operands were ordered by
      @ their exponents only, so the difference may be negative: then it is negated, and the
      @ result takes the other operand's sign.
      movs   r6, #0
      subs   r0, \bl, \sl
      sbcs   r1, \bh, \sh
      bpl    74f
      rsbs   r0, r0, #0
      sbc    r1, r1, r1, lsl #1
      eor    lr, lr, #0x80000000
      b      74f
    \n\()71:                      @ d = 1 (so e >= 2)
      lsls   r6, \sl, #31
      lsrs   \sh, \sh, #1
      rrx    \sl, \sl
      rsbs   r6, r6, #0
      sbcs   r0, \bl, \sl
      sbc    r1, \bh, \sh
      tst    r1, #0x100000
      bne    \n\()65b
      adds   r6, r6, r6
      adcs   r0, r0, r0
      adc    r1, r1, r1
      sub    r4, r4, #1
      tst    r1, #0x100000
      bne    \n\()65b
      b      74f
    \n\()99:
    .endm

      push   {r4, r5, r6, r7, r8, lr}
      @ Both exponent fields in 1..2041 (a bound the compare takes as an immediate; the largest
      @ binades go the general way), else the zero shortcuts or the general routine.
      ubfx   r4, r1, #20, #11
      ubfx   r5, r3, #20, #11
      sub    r4, r4, #1
      sub    r5, r5, #1
      cmp    r4, #2040
      it     ls
      cmpls  r5, #2040
      bhi    90f
      @ ea >= eb, else the copy for ea < eb. From here on r4 holds e - 1.
      subs   r5, r4, r5           @ d = ea - eb, e = ea
      blo    2f
      sins_dadd_paths r1, r0, r3, r2, 1
      pop    {r4, r5, r6, r7, r8, pc}   @ d >= 55: a
    2:
      rsb    r5, r5, #0           @ d = eb - ea
      add    r4, r4, r5           @ e = eb
      sins_dadd_paths r3, r2, r1, r0, 2
      mov    r0, r2               @ d >= 55: b
      mov    r1, r3
      pop    {r4, r5, r6, r7, r8, pc}
      @ The exact difference of a cancellation in r1:r0: the leading one goes back to bit 20 of
      @ the high word, at most down to e = 1, where the result is subnormal (exponent field 0).
    74:
      orrs   r7, r0, r1
      beq    80f
      clz    r7, r1
      cmp    r1, #0
      bne    72f
      clz    r7, r0
      add    r7, r7, #32
    72:
      sub    r7, r7, #11
      cmp    r7, r4
      it     gt
      movgt  r7, r4
      sub    r4, r4, r7
      cmp    r7, #32
      bhs    73f
      rsb    r8, r7, #32
      lsl    r1, r1, r7
      lsr    r8, r0, r8           @ shift 0: a register shift by 32 gives 0
      orr    r1, r1, r8
      lsl    r0, r0, r7
      b      76f
    73:
      sub    r7, r7, #32
      lsl    r1, r0, r7
      movs   r0, #0
    76:
      sins_dadd_round
      orr    r1, r1, lr
      pop    {r4, r5, r6, r7, r8, pc}
    80:                           @ exact cancellation: +0
      movs   r0, #0
      movs   r1, #0
      pop    {r4, r5, r6, r7, r8, pc}
      @ Not both normal: x + (+-0) = x and (+-0) + x = x for a normal x, and a sum of two zeros
      @ is -0 only when both are -0 (round to nearest); the rest in C++.
    90:
      cmp    r4, #2040
      bhi    91f
      orrs   r6, r2, r3, lsl #1
      bne    92f
      pop    {r4, r5, r6, r7, r8, pc}
    91:
      orrs   r6, r0, r1, lsl #1
      bne    92f                  @ a is not a zero
      cmp    r5, #2040
      bls    93f                  @ a zero plus a normal b: b
      orrs   r6, r2, r3, lsl #1
      bne    92f
      and    r1, r1, r3           @ two zeros (r0 is 0): negative only when both are
      and    r1, r1, #0x80000000
      pop    {r4, r5, r6, r7, r8, pc}
    93:
      mov    r0, r2
      mov    r1, r3
      pop    {r4, r5, r6, r7, r8, pc}
    92:
      pop    {r4, r5, r6, r7, r8, lr}
      b      sins_binary64_add_general
    .purgem sins_dadd_paths
    .purgem sins_dadd_round
    .purgem sins_dadd_align_far
    .purgem sins_dadd_align_near
  )");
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

// a * b, a in r1:r0 and b in r3:r2, the product in r1:r0, bit for bit the run-time library's
// __aeabi_dmul (correctly rounded, to nearest even), which the linker renames __real___aeabi_dmul
// (--wrap=__aeabi_dmul, platform/CMakeLists.txt): every call the compiler emits comes here. The
// assembly takes two normal operands whose product is normal and cannot overflow (the sum s of
// the biased exponents in 1024..3064), and a zero times a finite operand; everything else goes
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
      // Both exponent fields in 1..2041 (bounds the compares take as immediates; the largest
      // binades go to the library), else the zero shortcut or the library.
      "ubfx   r4, r1, #20, #11\n"
      "ubfx   r5, r3, #20, #11\n"
      "sub    r6, r4, #1\n"
      "sub    lr, r5, #1\n"
      "cmp    r6, #2040\n"
      "it     ls\n"
      "cmpls  lr, #2040\n"
      "bhi    8f\n"
      // A normal product that cannot overflow, even after rounding: s in 1024..3064 (3067 would
      // do).
      "add    r4, r4, r5\n"
      "sub    r6, r4, #1024\n"
      "cmp    r6, #2040\n"
      "bhi    9f\n"
      // Sign and exponent fields of both added: bit 11 is the sign of the product, bits 0-10
      // its exponent e - 1 for P >= 2^116 (s - 1023 in 1..2041, no carry into bit 11), and the
      // carry of two negative signs in bit 12 is shifted out below.
      "lsr    r4, r1, #20\n"
      "add    r4, r4, r3, lsr #20\n"
      "subw   r4, r4, #1023\n"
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
      "add    r1, r12, r4, lsl #20\n"  // the implicit bit adds 1 to e - 1
      "lsls   r6, r6, #1\n"            // C: the round bit; Z: no sticky bit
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

// a / b, bit for bit the run-time library's __aeabi_ddiv (correctly rounded, to nearest even),
// which the linker renames __real___aeabi_ddiv (--wrap=__aeabi_ddiv, platform/CMakeLists.txt):
// two normal operands with a normal quotient take soft_binary64::divide_normal (a reciprocal by
// multiplications, about a quarter of the library's instructions), every other pair the library.
// The firmware test sins_binary64_div_check compares the two on the target.
[[gnu::pcs("aapcs")]] double __real___aeabi_ddiv(double a, double b) noexcept;

[[gnu::pcs("aapcs"), gnu::used]] double __wrap___aeabi_ddiv(double a, double b) noexcept {
  std::uint64_t quotient = 0;
  if (sb::divide_normal(bits_of(a), bits_of(b), quotient)) {
    return to_double(quotient);
  }
  return __real___aeabi_ddiv(a, b);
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
