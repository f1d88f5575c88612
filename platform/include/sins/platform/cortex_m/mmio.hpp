// Memory-mapped registers, the NVIC and PRIMASK of an Armv7-M core, for the cortex_m backend.
// References: ARM DDI 0403E (Armv7-M Architecture Reference Manual), B3.4 (NVIC), B1.4 (PRIMASK),
// B1.5 (WFI). Bare-metal Cortex-M only: the functions use Thumb-2 system instructions.
#pragma once

#include <cstdint>

namespace sins::platform::cortex_m {

// A 32-bit device register.
[[nodiscard]] inline volatile std::uint32_t& reg32(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

// The NVIC's enable, disable and priority registers (ARM DDI 0403E B3.4): one bit per external
// interrupt, 32 per word; NVIC_IPRn holds one priority byte per interrupt.
namespace nvic {
inline constexpr std::uintptr_t iser_address = 0xE000E100U;  // set-enable
inline constexpr std::uintptr_t icer_address = 0xE000E180U;  // clear-enable
inline constexpr std::uintptr_t icpr_address = 0xE000E280U;  // clear-pending
inline constexpr std::uintptr_t ipr_address = 0xE000E400U;   // priority, a byte each

inline void enable(unsigned irq) {
  reg32(iser_address + 4U * (irq / 32U)) = 1U << (irq % 32U);
}

// Takes effect before the next instruction: "dsb; isb" after the write, as ARM DDI 0403E B3.4
// advises, so the interrupt cannot be taken after disable() returns.
inline void disable(unsigned irq) {
  reg32(icer_address + 4U * (irq / 32U)) = 1U << (irq % 32U);
  asm volatile("dsb\n\tisb" ::: "memory");
}

inline void clear_pending(unsigned irq) {
  reg32(icpr_address + 4U * (irq / 32U)) = 1U << (irq % 32U);
}

inline void set_priority(unsigned irq, std::uint8_t priority) {
  *reinterpret_cast<volatile std::uint8_t*>(ipr_address + irq) = priority;
}
}  // namespace nvic

// PRIMASK: all configurable-priority exceptions masked while an IrqLock lives (ARM DDI 0403E
// B1.4). Restores the previous state, so locks nest.
class IrqLock {
 public:
  IrqLock() { asm volatile("mrs %0, primask\n\tcpsid i" : "=r"(primask_)::"memory"); }
  ~IrqLock() { asm volatile("msr primask, %0" ::"r"(primask_) : "memory"); }
  IrqLock(const IrqLock&) = delete;
  IrqLock& operator=(const IrqLock&) = delete;

 private:
  std::uint32_t primask_ = 0U;
};

inline void disable_interrupts() {
  asm volatile("cpsid i" ::: "memory");
}

inline void enable_interrupts() {
  asm volatile("cpsie i" ::: "memory");
}

// Sleeps until an exception is pending. A pending interrupt wakes the core even while PRIMASK
// masks it (ARM DDI 0403E B1.5, WFI wake-up), so "cpsid i; test; wfi; cpsie i" cannot miss a
// wake-up.
inline void wait_for_interrupt() {
  asm volatile("dsb\n\twfi" ::: "memory");
}

}  // namespace sins::platform::cortex_m
