// The posix backend's periodic tick: absolute CLOCK_MONOTONIC deadlines on a fixed grid.
//
// The grid starts at construction (or at start()): boundaries at origin + k * period. wait()
// counts the boundaries passed since the one its previous return served. If none, it sleeps with
// clock_nanosleep(TIMER_ABSTIME) until the next one (restarting after a signal) and returns 1 (or
// more, if the thread woke up later than a whole period). If some, the caller is late: it returns
// at once with their number, without sleeping, and the next deadline is still on the grid.
#pragma once

#include <time.h>

#include <cerrno>
#include <cstdint>
#include <stdexcept>

#include "sins/platform/posix/clock.hpp"

namespace sins::platform::posix {

class PeriodicTick {
 public:
  // Throws std::invalid_argument for a zero period.
  explicit PeriodicTick(std::uint32_t period_ns = 1'000'000U) : period_ns_(period_ns) {
    if (period_ns == 0U) {
      throw std::invalid_argument("PeriodicTick: the period must be at least 1 ns");
    }
    start();
  }

  // Restarts the grid now: the next boundary is one period from now.
  void start() {
    origin_ns_ = MonotonicClock::now_ns();
    served_ = 0U;
  }

  // Waits for the next boundary; returns the periods since the previous return (1: on time).
  std::uint32_t wait() {
    std::uint64_t now = MonotonicClock::now_ns();
    const std::uint64_t next = origin_ns_ + (served_ + 1U) * period_ns_;
    if (now < next) {
      sleep_until(next);
      now = MonotonicClock::now_ns();
      if (now < next) {
        now = next;  // clock_nanosleep failed for a reason other than a signal
      }
    }
    const std::uint64_t boundary = (now - origin_ns_) / period_ns_;
    const std::uint64_t periods = boundary - served_;
    served_ = boundary;
    return periods > UINT32_MAX ? UINT32_MAX : static_cast<std::uint32_t>(periods);
  }

  [[nodiscard]] std::uint32_t period_ns() const { return period_ns_; }

 private:
  static void sleep_until(std::uint64_t deadline_ns) {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000U);
    ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000U);
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }

  std::uint32_t period_ns_;
  std::uint64_t origin_ns_ = 0U;
  std::uint64_t served_ = 0U;  // the boundary (index on the grid) the previous return served
};

}  // namespace sins::platform::posix
