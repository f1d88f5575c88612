// The cortex_m backend of the platform facade (sins/platform/facade.hpp) for the Cortex-M4F of
// the Arm MPS2 AN386 (qemu-system-arm -M mps2-an386):
//   clock          SysTickClock      nanoseconds from the SysTick tick count and SYST_CVR
//   cycle_counter  CoreCycleCounter  DWT CYCCNT, or the SysTick count where there is none (qemu)
//   tick           SysTickTick       the 1 ms SysTick grid, WFI between ticks
//   uart           CmsdkUart0        CMSDK APB UART0, interrupt-driven rings, RX flow control
// Header-only, no heap, no exceptions. A program includes this, calls Backend::start() once, and
// includes sins/platform/cortex_m/interrupt_handlers.hpp in exactly one translation unit, which
// defines the SysTick and UART0 handlers that the vector table (platform/cortex-m/startup.cpp)
// names.
#pragma once

#include <cstdint>

#include "sins/platform/cortex_m/cmsdk_uart.hpp"
#include "sins/platform/cortex_m/dwt.hpp"
#include "sins/platform/cortex_m/systick.hpp"
#include "sins/platform/facade.hpp"

namespace sins::platform::cortex_m {

struct Backend {
  using clock = SysTickClock;
  using cycle_counter = CoreCycleCounter;
  using tick = SysTickTick;
  using uart = CmsdkUart0;

  // SysTick first (the cycle counter may fall back on it), then the cycle counter, then the UART.
  // Returns where the cycle counts come from.
  static CoreCycleCounter::Source start() {
    SysTickTimer::start();
    const CoreCycleCounter::Source source = CoreCycleCounter::start();
    CmsdkUart0::open();
    return source;
  }
};

static_assert(MonotonicClock<Backend::clock>);
static_assert(CycleCounter<Backend::cycle_counter>);
static_assert(PeriodicTick<Backend::tick>);
static_assert(Uart<Backend::uart>);

}  // namespace sins::platform::cortex_m
