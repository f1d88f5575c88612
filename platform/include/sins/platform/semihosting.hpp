// ARM semihosting (Arm "Semihosting for AArch32 and AArch64", version 3): a BKPT 0xAB with the
// operation in r0 and its parameter block in r1 asks the debugger or emulator (qemu-system-arm
// -semihosting-config enable=on) to do the I/O on the host. Bare-metal Cortex-M only.
#pragma once

#include <cstdint>

namespace sins::platform::semihosting {

// Operations.
inline constexpr std::uint32_t sys_open = 0x01U;
inline constexpr std::uint32_t sys_close = 0x02U;
inline constexpr std::uint32_t sys_write = 0x05U;
inline constexpr std::uint32_t sys_read = 0x06U;
inline constexpr std::uint32_t sys_get_cmdline = 0x15U;
inline constexpr std::uint32_t sys_exit = 0x18U;
inline constexpr std::uint32_t sys_exit_extended = 0x20U;

// SYS_OPEN modes (fopen's "rb", "w", "a"); ":tt" opened "w" is standard output, "a" standard error.
inline constexpr std::uintptr_t mode_read_binary = 1U;
inline constexpr std::uintptr_t mode_write = 4U;
inline constexpr std::uintptr_t mode_append = 8U;
// What SYS_OPEN returns on failure.
inline constexpr std::uint32_t failed = 0xFFFFFFFFU;
// SYS_EXIT reasons.
inline constexpr std::uintptr_t application_exit = 0x20026U;
inline constexpr std::uintptr_t run_time_error_unknown = 0x20023U;

// One call: operation in r0, parameter block in r1, result in r0.
inline std::uint32_t call(std::uint32_t op, const void* block) {
  std::uint32_t result = 0;
  asm volatile(
      "mov r0, %1\n\t"
      "mov r1, %2\n\t"
      "bkpt 0xab\n\t"
      "mov %0, r0"
      : "=r"(result)
      : "r"(op), "r"(block)
      : "r0", "r1", "memory");
  return result;
}

}  // namespace sins::platform::semihosting
