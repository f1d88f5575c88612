// Navigation output frames (docs/nav-frame.md) indexed by navigation step.
//
// A cycle's frame carries the solution after the steps of that cycle, and its `samples` byte says
// how many there were (0, 1 or 2), which depends on when the bytes arrived. The solution after
// step N depends on the byte stream alone (docs/nav-cycle.md). So two runs of the same stream are
// compared by N: NavStepWalker adds up `samples` and gives each frame the step count N it ends
// with, and the navigation payload (the IMU sequence counter, byte 6, and the solution, bytes
// 8-59) must be equal at equal N. Frames with samples = 0 repeat the previous solution.
//
// Kernel-only and freestanding, for the host tests and the bare-metal checkers alike.
#pragma once

#include <cstddef>
#include <cstdint>

#include "sins/proto/nav_frame.hpp"

namespace sins_test {

inline constexpr std::size_t nav_payload_offset = 8U;
inline constexpr std::size_t nav_payload_end = 60U;
// Byte 6 and bytes 8-59.
inline constexpr std::size_t nav_payload_size = 1U + (nav_payload_end - nav_payload_offset);

struct NavStep {
  std::uint64_t step;  // navigation steps since the start, after this frame's
  std::uint8_t samples;
  std::uint8_t payload[nav_payload_size];
};

class NavStepWalker {
 public:
  // Takes the next 64-byte frame; false if it is not a valid nav frame (sync or CRC).
  constexpr bool next(const std::uint8_t (&frame)[sins::proto::nav_frame_size], NavStep& out) {
    sins::proto::NavFrame decoded{};
    if (!sins::proto::decode_nav_frame(frame, decoded)) {
      return false;
    }
    step_ += decoded.samples;
    out.step = step_;
    out.samples = decoded.samples;
    out.payload[0] = frame[6];
    for (std::size_t k = nav_payload_offset; k < nav_payload_end; ++k) {
      out.payload[1U + k - nav_payload_offset] = frame[k];
    }
    return true;
  }
  [[nodiscard]] constexpr std::uint64_t steps() const { return step_; }

 private:
  std::uint64_t step_ = 0U;
};

}  // namespace sins_test
