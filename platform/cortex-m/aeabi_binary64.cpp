// binary64 addition, subtraction and conversions to binary64 for Cortex-M targets without a
// double-precision FPU, replacing the run-time library's (libgcc's _arm_addsubdf3.o), which rounds
// some subtractions wrongly (sins/platform/soft_binary64.hpp). Every symbol of that object is
// defined here, so the linker never pulls it in and no definition is duplicated. The run-time ABI
// (Arm RTABI32) passes doubles in core registers, hence pcs("aapcs") also under the hard-float ABI.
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

[[gnu::pcs("aapcs"), gnu::used]] double __aeabi_dadd(double a, double b) noexcept {
  return to_double(sb::add(bits_of(a), bits_of(b)));
}
[[gnu::pcs("aapcs"), gnu::used]] double __aeabi_dsub(double a, double b) noexcept {
  return to_double(sb::subtract(bits_of(a), bits_of(b)));
}
// Reverse subtraction: b - a.
[[gnu::pcs("aapcs"), gnu::used]] double __aeabi_drsub(double a, double b) noexcept {
  return to_double(sb::subtract(bits_of(b), bits_of(a)));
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
[[gnu::pcs("aapcs"), gnu::alias("__aeabi_ul2d")]] double __floatundidf(unsigned long long u) noexcept;

}  // extern "C"
