// The facade's Uart on the CMSDK APB UART (Cortex-M System Design Kit TRM, ARM DDI 0479C, "APB
// UART"): UART0 of the mps2-an386 at 0x40004000, its receive interrupt on IRQ 0 and its transmit
// interrupt on IRQ 1 (qemu hw/arm/mps2.c: the AN385/AN386 UARTs, "TX irq is always one greater";
// the overrun interrupts of UARTs 0-2 are ORed onto IRQ 12, not used here).
//
// The device has a one-byte buffer each way. The receive interrupt moves each byte into a
// ByteRing that read() empties; write() fills a transmit ByteRing that the transmit interrupt
// (raised when the transmit buffer empties) drains.
//
// Flow control. The CMSDK UART has no RTS/CTS lines. Its analogue here: when the receive ring is
// full, the receive interrupt is masked in the NVIC; the byte in the device's buffer stays there,
// and a sender that waits for the buffer to empty (qemu's character back end does: it offers the
// next byte only when STATE.RXFULL is clear) holds the rest of its input, so no byte is lost.
// read() unmasks the interrupt once the ring is half empty. On hardware a sender that ignores it
// overruns the device buffer; STATE.RXOVERRUN is then counted in rx_overruns.
//
// The program must route the two interrupts to on_rx_interrupt() and on_tx_interrupt()
// (sins/platform/cortex_m/interrupt_handlers.hpp does) and call open() once.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "sins/platform/byte_ring.hpp"
#include "sins/platform/cortex_m/mmio.hpp"
#include "sins/platform/cortex_m/systick.hpp"
#include "sins/platform/facade.hpp"

namespace sins::platform::cortex_m {

// Registers (ARM DDI 0479C, APB UART register summary; qemu hw/char/cmsdk-apb-uart.c) and bits.
namespace cmsdk_uart_reg {
inline constexpr std::uintptr_t data = 0x000U;
inline constexpr std::uintptr_t state = 0x004U;
inline constexpr std::uintptr_t ctrl = 0x008U;
inline constexpr std::uintptr_t intstatus = 0x00CU;  // read: INTSTATUS, write 1 to clear: INTCLEAR
inline constexpr std::uintptr_t bauddiv = 0x010U;

inline constexpr std::uint32_t state_tx_full = 1U << 0U;
inline constexpr std::uint32_t state_rx_full = 1U << 1U;
inline constexpr std::uint32_t state_tx_overrun = 1U << 2U;
inline constexpr std::uint32_t state_rx_overrun = 1U << 3U;

inline constexpr std::uint32_t ctrl_tx_enable = 1U << 0U;
inline constexpr std::uint32_t ctrl_rx_enable = 1U << 1U;
inline constexpr std::uint32_t ctrl_tx_int_enable = 1U << 2U;
inline constexpr std::uint32_t ctrl_rx_int_enable = 1U << 3U;

inline constexpr std::uint32_t int_tx = 1U << 0U;
inline constexpr std::uint32_t int_rx = 1U << 1U;

// BAUDDIV must be at least 16 (ARM DDI 0479C): the fastest rate is PCLK / 16.
inline constexpr std::uint32_t min_bauddiv = 16U;
}  // namespace cmsdk_uart_reg

template <std::uintptr_t Base, unsigned RxIrq, unsigned TxIrq, std::size_t RxRingBytes,
          std::size_t TxRingBytes>
class CmsdkUart {
 public:
  static constexpr std::size_t rx_ring_bytes = RxRingBytes;
  static constexpr std::size_t tx_ring_bytes = TxRingBytes;
  // Flow control: the receive interrupt is masked at rx_hold_bytes, unmasked at rx_release_bytes.
  static constexpr std::size_t rx_hold_bytes = RxRingBytes;
  static constexpr std::size_t rx_release_bytes = RxRingBytes / 2U;

  // Enables receiver, transmitter and both interrupts at baud_per_s (PCLK = the core clock,
  // 25 MHz; the default, PCLK / 16 = 1.5625 Mbit/s, is the fastest the device allows: 156 kB/s
  // of 8N1, against the 32 kB/s of IMU frames in and the 64 kB/s of nav frames out).
  static void open(std::uint32_t baud_per_s = core_clock_hz / cmsdk_uart_reg::min_bauddiv,
                   std::uint8_t priority = 0U) {
    using namespace cmsdk_uart_reg;
    nvic::disable(RxIrq);
    nvic::disable(TxIrq);
    reg(ctrl) = 0U;
    std::uint32_t divider = core_clock_hz / baud_per_s;
    reg(bauddiv) = divider < min_bauddiv ? min_bauddiv : divider;
    reg(state) = state_rx_overrun | state_tx_overrun;  // write 1 to clear
    reg(intstatus) = int_rx | int_tx;
    rx_held_.store(false, std::memory_order_relaxed);
    nvic::clear_pending(RxIrq);
    nvic::clear_pending(TxIrq);
    nvic::set_priority(RxIrq, priority);
    nvic::set_priority(TxIrq, priority);
    reg(ctrl) = ctrl_tx_enable | ctrl_rx_enable | ctrl_tx_int_enable | ctrl_rx_int_enable;
    nvic::enable(RxIrq);
    nvic::enable(TxIrq);
  }

  // Up to n received bytes, oldest first. Releases the flow-control hold when the ring has room.
  static std::size_t read(std::uint8_t* out, std::size_t n) {
    const std::size_t got = rx_ring_.pop(out, n);
    if (rx_held_.load(std::memory_order_acquire) && rx_ring_.size() <= rx_release_bytes) {
      // The handler is masked while held, so nothing else writes rx_held_ now.
      rx_held_.store(false, std::memory_order_release);
      nvic::enable(RxIrq);
    }
    return got;
  }

  // Queues up to n bytes; what does not fit in the transmit ring counts as transmit overruns.
  static std::size_t write(const std::uint8_t* in, std::size_t n) {
    const std::size_t room = TxRingBytes - tx_ring_.size();
    const std::size_t taken = n < room ? n : room;
    for (std::size_t k = 0; k < taken; ++k) {
      static_cast<void>(tx_ring_.push(in[k]));
    }
    tx_bytes_.fetch_add(static_cast<std::uint32_t>(taken), std::memory_order_relaxed);
    tx_overruns_.fetch_add(static_cast<std::uint32_t>(n - taken), std::memory_order_relaxed);
    // Start the transmitter if it is idle; the transmit handler keeps it going. Masked, so that
    // only one of the two takes bytes from the ring at a time.
    nvic::disable(TxIrq);
    feed_transmitter();
    nvic::enable(TxIrq);
    return taken;
  }

  [[nodiscard]] static UartCounters counters() {
    return {rx_bytes_.load(std::memory_order_relaxed), tx_bytes_.load(std::memory_order_relaxed),
            rx_ring_.overruns() + rx_device_overruns_.load(std::memory_order_relaxed),
            tx_overruns_.load(std::memory_order_relaxed)};
  }

  // Bytes received and not yet read.
  [[nodiscard]] static std::size_t rx_pending() { return rx_ring_.size(); }
  // True while the receive interrupt is masked by the flow control.
  [[nodiscard]] static bool rx_held() { return rx_held_.load(std::memory_order_acquire); }
  // Times the flow control held the input since start.
  [[nodiscard]] static std::uint32_t rx_holds() {
    return rx_holds_.load(std::memory_order_relaxed);
  }
  // True when every byte written has left the device.
  [[nodiscard]] static bool tx_idle() {
    return tx_ring_.size() == 0U &&
           (reg(cmsdk_uart_reg::state) & cmsdk_uart_reg::state_tx_full) == 0U;
  }

  // The receive interrupt's work: one byte from the device into the ring.
  static void on_rx_interrupt() {
    using namespace cmsdk_uart_reg;
    // Clear first: a byte that arrives after the DATA read below raises the interrupt again.
    reg(intstatus) = int_rx;
    const std::uint32_t s = reg(state);
    if ((s & state_rx_overrun) != 0U) {
      reg(state) = state_rx_overrun;
      rx_device_overruns_.fetch_add(1U, std::memory_order_relaxed);
    }
    if ((s & state_rx_full) != 0U) {
      if (rx_ring_.push(static_cast<std::uint8_t>(reg(data) & 0xFFU))) {
        rx_bytes_.fetch_add(1U, std::memory_order_relaxed);
      }
    }
    if (rx_ring_.size() >= rx_hold_bytes) {
      rx_held_.store(true, std::memory_order_release);
      rx_holds_.fetch_add(1U, std::memory_order_relaxed);
      nvic::disable(RxIrq);
    }
  }

  // The transmit interrupt's work: the device's buffer emptied; give it the next byte.
  static void on_tx_interrupt() {
    reg(cmsdk_uart_reg::intstatus) = cmsdk_uart_reg::int_tx;
    feed_transmitter();
  }

 private:
  [[nodiscard]] static volatile std::uint32_t& reg(std::uintptr_t offset) {
    return reg32(Base + offset);
  }

  // Bytes from the ring into the device while it takes them (one at a time on hardware; qemu's
  // model sends each at once and takes the next).
  static void feed_transmitter() {
    while ((reg(cmsdk_uart_reg::state) & cmsdk_uart_reg::state_tx_full) == 0U) {
      std::uint8_t byte = 0U;
      if (tx_ring_.pop(&byte, 1U) == 0U) {
        return;
      }
      reg(cmsdk_uart_reg::data) = byte;
    }
  }

  static inline ByteRing<RxRingBytes> rx_ring_{};
  static inline ByteRing<TxRingBytes> tx_ring_{};
  static inline std::atomic<bool> rx_held_{false};
  static inline std::atomic<std::uint32_t> rx_holds_{0U};
  static inline std::atomic<std::uint32_t> rx_bytes_{0U};
  static inline std::atomic<std::uint32_t> tx_bytes_{0U};
  static inline std::atomic<std::uint32_t> rx_device_overruns_{0U};
  static inline std::atomic<std::uint32_t> tx_overruns_{0U};
};

// UART0 of the mps2-an386: 1 KiB received (32 IMU frames) and 512 bytes to send (8 nav frames).
inline constexpr std::uintptr_t mps2_uart0_base = 0x40004000U;
inline constexpr unsigned mps2_uart0_rx_irq = 0U;
inline constexpr unsigned mps2_uart0_tx_irq = 1U;
using CmsdkUart0 = CmsdkUart<mps2_uart0_base, mps2_uart0_rx_irq, mps2_uart0_tx_irq, 1024U, 512U>;

static_assert(Uart<CmsdkUart0>);

}  // namespace sins::platform::cortex_m
