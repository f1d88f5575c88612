// The simulation backend: virtual time, and a UART whose received bytes come from a script at a
// line rate. Nothing waits for real time, so a test or a simulation runs the 1 ms cycle as fast as
// the host allows and gets the same result every time.
//
//   VirtualClock        the virtual time, in ns; only advance_to() and the tick move it
//   VirtualCycleCounter the virtual time as a 1 GHz cycle count, modulo 2^32
//   VirtualTick         wait() moves the virtual time to the next period boundary
//   ScriptedUart<N>     bytes handed to script() arrive at bytes_per_s from the given time on,
//                       into a receive ring of N bytes (overruns counted); stall() holds the
//                       line, as a late reader would see it; what is written is kept in sent()
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sins/platform/byte_ring.hpp"
#include "sins/platform/facade.hpp"

namespace sins::platform::sim {

struct VirtualClock {
  static std::uint64_t now_ns() { return now; }
  // Time never goes back: an earlier t is ignored.
  static void advance_to(std::uint64_t t_ns) { now = t_ns > now ? t_ns : now; }
  static void reset() { now = 0U; }
  static inline std::uint64_t now = 0U;
};

struct VirtualCycleCounter {
  static std::uint32_t cycles() { return static_cast<std::uint32_t>(VirtualClock::now); }
  static std::uint32_t cycles_per_second() { return 1000000000U; }
};

class VirtualTick {
 public:
  explicit VirtualTick(std::uint32_t period_ns = 1000000U)
      : period_ns_(period_ns), next_ns_(VirtualClock::now_ns() + period_ns) {}

  std::uint32_t wait() {
    const std::uint64_t now = VirtualClock::now_ns();
    std::uint32_t periods = 1U;
    if (now >= next_ns_) {
      // Late: every boundary passed since the last wait counts; no time passes.
      const std::uint64_t late = (now - next_ns_) / period_ns_;
      periods += static_cast<std::uint32_t>(late);
      next_ns_ += (late + 1U) * period_ns_;
      return periods;
    }
    VirtualClock::advance_to(next_ns_);
    next_ns_ += period_ns_;
    return periods;
  }
  [[nodiscard]] std::uint32_t period_ns() const { return period_ns_; }

 private:
  std::uint32_t period_ns_;
  std::uint64_t next_ns_;
};

template <std::size_t RxCapacity = 4096U>
class ScriptedUart {
 public:
  // The line delivers bytes_per_s (e.g. 921600 baud, 8N1: 92160 bytes/s).
  explicit ScriptedUart(std::uint64_t bytes_per_s) : bytes_per_s_(bytes_per_s) {}

  // Queues bytes to arrive back to back at the line rate, the first at start_ns or as soon as the
  // line is free.
  void script(const std::uint8_t* bytes, std::size_t n, std::uint64_t start_ns) {
    for (std::size_t k = 0; k < n; ++k) {
      line_free_ns_ = line_free_ns_ > start_ns ? line_free_ns_ : start_ns;
      line_free_ns_ += byte_time_ns();
      pending_.push_back({line_free_ns_, bytes[k]});
    }
  }
  // Nothing arrives in [from_ns, to_ns): the bytes due then arrive at to_ns, all at once.
  void stall(std::uint64_t from_ns, std::uint64_t to_ns) {
    for (std::size_t k = next_; k < pending_.size(); ++k) {
      if (pending_[k].at_ns >= from_ns && pending_[k].at_ns < to_ns) {
        pending_[k].at_ns = to_ns;
      }
    }
  }

  std::size_t read(std::uint8_t* out, std::size_t n) {
    deliver();
    return rx_.pop(out, n);
  }
  std::size_t write(const std::uint8_t* bytes, std::size_t n) {
    sent_.insert(sent_.end(), bytes, bytes + n);
    tx_bytes_ += static_cast<std::uint32_t>(n);
    return n;
  }
  UartCounters counters() const { return {rx_bytes_, tx_bytes_, rx_.overruns(), 0U}; }

  [[nodiscard]] const std::vector<std::uint8_t>& sent() const { return sent_; }
  // Bytes scripted but not yet arrived.
  [[nodiscard]] std::size_t in_flight() const { return pending_.size() - next_; }

 private:
  struct Arrival {
    std::uint64_t at_ns;
    std::uint8_t byte;
  };

  std::uint64_t byte_time_ns() const { return 1000000000U / bytes_per_s_; }

  // The bytes due by now enter the receive ring, as the receive interrupt would put them there.
  void deliver() {
    const std::uint64_t now = VirtualClock::now_ns();
    while (next_ < pending_.size() && pending_[next_].at_ns <= now) {
      if (rx_.push(pending_[next_].byte)) {
        ++rx_bytes_;
      }
      ++next_;
    }
  }

  std::uint64_t bytes_per_s_;
  std::uint64_t line_free_ns_ = 0U;
  std::vector<Arrival> pending_;
  std::size_t next_ = 0U;
  ByteRing<RxCapacity> rx_;
  std::vector<std::uint8_t> sent_;
  std::uint32_t rx_bytes_ = 0U;
  std::uint32_t tx_bytes_ = 0U;
};

struct Backend {
  using clock = VirtualClock;
  using cycle_counter = VirtualCycleCounter;
  using tick = VirtualTick;
  using uart = ScriptedUart<>;
};

static_assert(MonotonicClock<VirtualClock>);
static_assert(CycleCounter<VirtualCycleCounter>);
static_assert(PeriodicTick<VirtualTick>);
static_assert(Uart<ScriptedUart<>>);

}  // namespace sins::platform::sim
