// The facade's CycleCounter for the cortex_m backend: the DWT cycle counter CYCCNT where the core
// has one, else a count built from SysTick.
//
// DWT (ARM DDI 0403E C1.8): DEMCR.TRCENA (C1.6) powers the DWT; DWT_CTRL.NOCYCCNT (bit 25) set
// means no cycle counter; DWT_CTRL.CYCCNTENA (bit 0) starts CYCCNT, which counts core clock cycles
// modulo 2^32. The Cortex-M4 of the MPS2 AN386 has it (its DWT is an implementation option).
//
// qemu-system-arm 7.2 models no DWT: the PPB addresses 0xE0001000.. are an unimplemented region
// that reads as 0 and ignores writes (privileged accesses do not fault). So DWT_CTRL reads 0,
// which claims a cycle counter (NOCYCCNT clear), but CYCCNT stays 0 after it is enabled. start()
// therefore also checks that CYCCNT advances; if it does not, cycles() is the SysTick count
//   ticks * cycles_per_tick + (cycles_per_tick - 1 - SYST_CVR)
// in the same unit (core cycles, 25 MHz), modulo 2^32. Under qemu, SysTick runs on the virtual
// clock: without -icount that is host time, with -icount shift=0 one instruction per nanosecond,
// so a SysTick count then stands for 40 instructions.
#pragma once

#include <cstdint>

#include "sins/platform/cortex_m/mmio.hpp"
#include "sins/platform/cortex_m/systick.hpp"
#include "sins/platform/facade.hpp"

namespace sins::platform::cortex_m {

class CoreCycleCounter {
 public:
  static constexpr std::uintptr_t demcr_address = 0xE000EDFCU;       // DEMCR
  static constexpr std::uintptr_t dwt_ctrl_address = 0xE0001000U;    // DWT_CTRL
  static constexpr std::uintptr_t dwt_cyccnt_address = 0xE0001004U;  // DWT_CYCCNT
  static constexpr std::uint32_t demcr_trcena = 1U << 24U;
  static constexpr std::uint32_t dwt_ctrl_cyccntena = 1U << 0U;
  static constexpr std::uint32_t dwt_ctrl_nocyccnt = 1U << 25U;

  enum class Source : std::uint8_t { dwt_cyccnt, systick };

  // Enables CYCCNT and checks that it counts; otherwise falls back to SysTick, which must be
  // started first (SysTickTimer::start()). Returns the source in use.
  static Source start() {
    source_ = Source::systick;
    reg32(demcr_address) = reg32(demcr_address) | demcr_trcena;
    asm volatile("dsb\n\tisb" ::: "memory");
    if ((reg32(dwt_ctrl_address) & dwt_ctrl_nocyccnt) != 0U) {
      return source_;
    }
    reg32(dwt_cyccnt_address) = 0U;
    reg32(dwt_ctrl_address) = reg32(dwt_ctrl_address) | dwt_ctrl_cyccntena;
    const std::uint32_t first = reg32(dwt_cyccnt_address);
    for (int k = 0; k < 64; ++k) {
      asm volatile("nop");
    }
    if (reg32(dwt_cyccnt_address) != first) {
      source_ = Source::dwt_cyccnt;
    }
    return source_;
  }

  [[nodiscard]] static Source source() { return source_; }

  // Core clock cycles, modulo 2^32.
  [[nodiscard]] static std::uint32_t cycles() {
    if (source_ == Source::dwt_cyccnt) {
      return reg32(dwt_cyccnt_address);
    }
    const SysTickTimer::Now n = SysTickTimer::now();
    return static_cast<std::uint32_t>(n.ticks) * SysTickTimer::cycles_per_tick + n.cycles_into_tick;
  }

  [[nodiscard]] static constexpr std::uint32_t cycles_per_second() { return core_clock_hz; }

 private:
  static inline Source source_ = Source::systick;
};

static_assert(CycleCounter<CoreCycleCounter>);

}  // namespace sins::platform::cortex_m
