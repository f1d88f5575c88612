// SysTick as the 1 ms time base of the cortex_m backend (ARM DDI 0403E B3.3, "The system timer,
// SysTick"): the timer counts the core clock down from SYST_RVR to 0, reloads, and pends the
// SysTick exception on each wrap. Its handler counts the wraps (ticks). On top of it:
//   SysTickTick    the facade's PeriodicTick: wait() sleeps (WFI) until the tick count passes the
//                  last one it returned, and returns the number of ticks since (>= 1);
//   SysTickClock   the facade's MonotonicClock: ticks and the current count give nanoseconds.
//
// The core clock of the mps2-an386 is SYSCLK, 25 MHz (qemu hw/arm/mps2.c, SYSCLK_FRQ; the AN386
// FPGA image runs its Cortex-M4 at 25 MHz too). SysTick counts it with CSR.CLKSOURCE = 1.
//
// The program must route the SysTick exception to SysTickTimer::on_interrupt()
// (sins/platform/cortex_m/interrupt_handlers.hpp does) and call SysTickTimer::start() once.
#pragma once

#include <cstdint>

#include "sins/platform/cortex_m/mmio.hpp"
#include "sins/platform/facade.hpp"

namespace sins::platform::cortex_m {

// The core clock of the mps2-an386 (qemu hw/arm/mps2.c: SYSCLK_FRQ).
inline constexpr std::uint32_t core_clock_hz = 25'000'000U;

class SysTickTimer {
 public:
  static constexpr std::uint32_t tick_period_ns = 1'000'000U;
  static constexpr std::uint32_t cycles_per_tick = core_clock_hz / 1000U;        // 25 000
  static constexpr std::uint32_t ns_per_cycle = 1'000'000'000U / core_clock_hz;  // 40
  static_assert(cycles_per_tick - 1U <= 0x00FFFFFFU, "SYST_RVR holds 24 bits");
  static_assert(ns_per_cycle * core_clock_hz == 1'000'000'000U, "whole nanoseconds per cycle");

  // Registers (ARM DDI 0403E B3.3) and the SysTick bits of the SCB (B3.2: ICSR, SHPR3).
  static constexpr std::uintptr_t csr_address = 0xE000E010U;    // SYST_CSR
  static constexpr std::uintptr_t rvr_address = 0xE000E014U;    // SYST_RVR
  static constexpr std::uintptr_t cvr_address = 0xE000E018U;    // SYST_CVR
  static constexpr std::uintptr_t icsr_address = 0xE000ED04U;   // ICSR
  static constexpr std::uintptr_t shpr3_address = 0xE000ED20U;  // SHPR3
  static constexpr std::uint32_t csr_enable = 1U << 0U;
  static constexpr std::uint32_t csr_tickint = 1U << 1U;
  static constexpr std::uint32_t csr_clksource_core = 1U << 2U;
  static constexpr std::uint32_t icsr_pendstset = 1U << 26U;

  // Starts the 1 ms tick: reload cycles_per_tick - 1, current value cleared, the exception at the
  // given priority (0 highest; the CPU implements the top bits only).
  static void start(std::uint8_t priority = 0U) {
    reg32(csr_address) = 0U;
    reg32(rvr_address) = cycles_per_tick - 1U;
    reg32(cvr_address) = 0U;  // any write clears the count and COUNTFLAG
    reg32(shpr3_address) =
        (reg32(shpr3_address) & 0x00FFFFFFU) | (static_cast<std::uint32_t>(priority) << 24U);
    reg32(csr_address) = csr_enable | csr_tickint | csr_clksource_core;
  }

  [[nodiscard]] static bool running() { return (reg32(csr_address) & csr_enable) != 0U; }

  // The SysTick exception handler's work.
  static void on_interrupt() {
    const std::uint32_t low = ticks_low_ + 1U;
    ticks_low_ = low;
    if (low == 0U) {
      ticks_high_ = ticks_high_ + 1U;
    }
  }

  // Ticks since start(), modulo 2^32 (one load: no lock needed).
  [[nodiscard]] static std::uint32_t ticks() { return ticks_low_; }

  // A consistent pair: whole ticks and the core cycles elapsed in the current one. Read with
  // interrupts masked; a wrap whose exception is still pending (ICSR.PENDSTSET) is counted here
  // and the count re-read after it. Valid while the handler is never held off for a whole tick.
  struct Now {
    std::uint64_t ticks;
    std::uint32_t cycles_into_tick;  // 0 .. cycles_per_tick - 1
  };
  [[nodiscard]] static Now now() {
    const IrqLock lock;
    std::uint64_t t = (static_cast<std::uint64_t>(ticks_high_) << 32U) | ticks_low_;
    std::uint32_t value = reg32(cvr_address);
    if ((reg32(icsr_address) & icsr_pendstset) != 0U) {
      value = reg32(cvr_address);  // after the wrap, whenever it happened
      ++t;
    }
    return {t, cycles_per_tick - 1U - value};
  }

 private:
  // Written by the handler only; two words, so that ticks() is a single load.
  static inline volatile std::uint32_t ticks_low_ = 0U;
  static inline volatile std::uint32_t ticks_high_ = 0U;
};

// The facade's MonotonicClock: nanoseconds since SysTickTimer::start(), at the core clock's
// resolution (40 ns).
struct SysTickClock {
  [[nodiscard]] static std::uint64_t now_ns() {
    const SysTickTimer::Now n = SysTickTimer::now();
    return n.ticks * SysTickTimer::tick_period_ns +
           static_cast<std::uint64_t>(n.cycles_into_tick) * SysTickTimer::ns_per_cycle;
  }
};

// The facade's PeriodicTick on the SysTick grid: the deadlines are the tick boundaries, so the
// period does not drift with the time spent between calls.
class SysTickTick {
 public:
  // The next wait() returns at the first tick boundary after construction.
  SysTickTick() : last_ticks_(SysTickTimer::ticks()) {}

  // Sleeps until the tick count differs from the one the last wait() returned (or construction
  // saw), then returns how many ticks have passed: 1 on time, k > 1 after k - 1 missed ticks.
  // Needs SysTickTimer started, or it sleeps until another interrupt.
  std::uint32_t wait() {
    for (;;) {
      disable_interrupts();
      if (SysTickTimer::ticks() != last_ticks_) {
        enable_interrupts();
        break;
      }
      wait_for_interrupt();  // wakes on the pending exception despite PRIMASK
      enable_interrupts();   // which is taken here
    }
    const std::uint32_t now = SysTickTimer::ticks();
    const std::uint32_t periods = now - last_ticks_;
    last_ticks_ = now;
    return periods;
  }

  [[nodiscard]] static constexpr std::uint32_t period_ns() { return SysTickTimer::tick_period_ns; }

 private:
  std::uint32_t last_ticks_;
};

static_assert(MonotonicClock<SysTickClock>);
static_assert(PeriodicTick<SysTickTick>);

}  // namespace sins::platform::cortex_m
