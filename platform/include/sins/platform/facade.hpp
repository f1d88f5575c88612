// The platform facade: the services the 1 ms cycle needs from its target, as compile-time
// interfaces (concepts). A backend is a set of types that satisfy them; the build picks one backend
// per target (sins/platform/backend.hpp), and code written against the concepts is instantiated
// with it, so the cycle makes no virtual calls.
//
// Backends:
//   posix     sins/platform/posix/   host: CLOCK_MONOTONIC, clock_nanosleep deadlines, termios
//                                    serial ports and ptys
//   cortex_m  sins/platform/cortex_m/ bare metal: SysTick, DWT CYCCNT, the CMSDK UART (mps2-an386)
//   sim       sins/platform/sim/     virtual time and a scripted byte source (tests, simulation)
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>

namespace sins::platform {

// A monotonic clock: nanoseconds since an arbitrary origin, never decreasing.
template <class C>
concept MonotonicClock = requires {
  { C::now_ns() } -> std::same_as<std::uint64_t>;
};

// A free-running cycle counter, modulo 2^32, and its rate. It also satisfies
// sins::cycle::CycleClock, so the cycle's timing records can read it directly.
template <class C>
concept CycleCounter = requires {
  { C::cycles() } -> std::same_as<std::uint32_t>;
  { C::cycles_per_second() } -> std::same_as<std::uint32_t>;
};

// A periodic tick. wait() returns at the next period boundary (an absolute deadline: the periods
// do not drift with the time spent between calls) and says how many periods have ended since the
// previous wait() returned: 1 on time, k > 1 when k - 1 ticks were missed. After missed ticks the
// next deadline is still on the original grid, so a late cycle is followed by prompt ones.
template <class T>
concept PeriodicTick = requires(T& t) {
  { t.wait() } -> std::same_as<std::uint32_t>;
  { t.period_ns() } -> std::same_as<std::uint32_t>;
};

// What a UART counted since it was opened.
struct UartCounters {
  std::uint32_t rx_bytes;     // bytes received into the receive ring
  std::uint32_t tx_bytes;     // bytes taken into the transmit ring
  std::uint32_t rx_overruns;  // received bytes lost: the receive ring (or the device) was full
  std::uint32_t tx_overruns;  // bytes not sent: the transmit ring was full
};

// A UART behind interrupt-style rings: read() and write() never block. read() takes up to n
// received bytes (oldest first) and returns how many; write() queues up to n bytes for sending
// and returns how many it took (the rest count as transmit overruns).
template <class U>
concept Uart = requires(U& u, std::uint8_t* in, const std::uint8_t* out, std::size_t n) {
  { u.read(in, n) } -> std::same_as<std::size_t>;
  { u.write(out, n) } -> std::same_as<std::size_t>;
  { u.counters() } -> std::same_as<UartCounters>;
};

}  // namespace sins::platform
