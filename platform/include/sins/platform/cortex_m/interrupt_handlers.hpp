// The cortex_m backend's exception handlers, under the names the vector table of
// platform/cortex-m/startup.cpp gives them (weak there, falling back on its Default_Handler).
// Include this in exactly one translation unit of a program that uses the backend: the
// definitions are not inline, so a second copy is a link error rather than a silent choice.
#pragma once

#include "sins/platform/cortex_m/backend.hpp"

extern "C" void SysTick_Handler() {
  sins::platform::cortex_m::SysTickTimer::on_interrupt();
}

extern "C" void UART0RX_IRQHandler() {
  sins::platform::cortex_m::Backend::uart::on_rx_interrupt();
}

extern "C" void UART0TX_IRQHandler() {
  sins::platform::cortex_m::Backend::uart::on_tx_interrupt();
}
