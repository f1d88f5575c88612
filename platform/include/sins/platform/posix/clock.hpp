// The posix backend's clocks: CLOCK_MONOTONIC as the monotonic clock and as the cycle counter.
//
// On the host the "cycles" are the nanoseconds of CLOCK_MONOTONIC modulo 2^32 (1e9 per second, a
// wrap every 4.29 s), not the processor's cycle counter: rdtsc does not exist on aarch64 or ppc,
// and on a host with frequency scaling and preemption only the wall time spent in a cycle is a
// meaningful figure anyway.
#pragma once

#include <time.h>

#include <cstdint>

namespace sins::platform::posix {

struct MonotonicClock {
  // Nanoseconds since an arbitrary origin (usually the boot), never decreasing.
  static std::uint64_t now_ns() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000U +
           static_cast<std::uint64_t>(ts.tv_nsec);
  }
};

struct CycleCounter {
  // CLOCK_MONOTONIC nanoseconds modulo 2^32.
  static std::uint32_t cycles() { return static_cast<std::uint32_t>(MonotonicClock::now_ns()); }
  static std::uint32_t cycles_per_second() { return 1'000'000'000U; }
};

}  // namespace sins::platform::posix
