// One real-time cycle on a platform backend: wait for the 1 ms tick, take the bytes the UART
// received, run the navigation cycle on them and send its output frame.
//
//   RealTimeCycle<Cycle> rt;
//   for (;;) { const auto r = rt.once(nav_cycle, tick, uart); ... }
//
// `Cycle` is a sins::cycle::NavCycle (or anything with its run()). At most max_bytes_per_cycle
// bytes are taken per cycle; the rest wait in the UART's receive ring. The default, two frames,
// matches a cycle that steps over at most two samples: a backlog (after a late cycle) is worked off
// at one extra frame per cycle, and the cycle's own queue never fills, so no frame is given up.
#pragma once

#include <cstddef>
#include <cstdint>

#include "sins/platform/facade.hpp"
#include "sins/proto/imu_frame.hpp"
#include "sins/proto/nav_frame.hpp"

namespace sins::platform {

struct RealTimeCycleResult {
  std::uint8_t frame[proto::nav_frame_size];  // the navigation output frame of this cycle
  std::uint32_t ticks;                        // tick periods since the last cycle (1: on time)
  std::uint32_t bytes_in;                     // bytes taken from the UART
  std::uint32_t bytes_out;                    // bytes of the frame the UART took
  std::uint8_t stepped;                       // navigation steps in this cycle
};

template <class Cycle, std::size_t MaxBytesPerCycle = 2U * proto::imu_frame_size>
class RealTimeCycle {
 public:
  static constexpr std::size_t max_bytes_per_cycle = MaxBytesPerCycle;
  static constexpr std::uint32_t backlog_limit = 2U;

  template <PeriodicTick Tick, Uart Port>
  RealTimeCycleResult once(Cycle& cycle, Tick& tick, Port& uart) {
    RealTimeCycleResult r{};
    r.ticks = tick.wait();
    const std::size_t n =
        cycle.backlog() < backlog_limit ? uart.read(bytes_, max_bytes_per_cycle) : 0U;
    r.bytes_in = static_cast<std::uint32_t>(n);
    r.stepped = cycle.run(bytes_, n, r.frame);
    r.bytes_out = static_cast<std::uint32_t>(uart.write(r.frame, proto::nav_frame_size));
    return r;
  }

 private:
  std::uint8_t bytes_[max_bytes_per_cycle] = {};
};

}  // namespace sins::platform
