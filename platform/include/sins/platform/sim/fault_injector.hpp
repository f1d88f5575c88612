// Link faults for an IMU frame stream: corrupted bytes, dropped frames and garbage bursts, drawn
// at given rates from a seeded generator, so a faulty stream is reproducible. The simulation
// backend's UART and `sins imu-emulator` send its output.
//
// Every frame gets at most one fault, and a fault is followed by at least `clean_gap_frames`
// clean frames. Each fault then has exactly one effect on the streaming parser
// (sins/proto/imu_parser.hpp), and FaultLog predicts the parser's counters:
//   frames_lost   = sequence_gaps = dropped + corrupted
//   resyncs       = corrupted + garbage_bursts
//   bytes_dropped = 32 * corrupted + garbage_bytes
//   crc_errors   >= corrupted   (random garbage may hold a sync pair too: one more CRC error each)
//   good_frames   = frames_in - dropped - corrupted
// provided the stream starts with clean frames (no fault in the first `clean_gap_frames`).
#pragma once

#include <cstddef>
#include <cstdint>

#include "sins/proto/imu_frame.hpp"

namespace sins::platform::sim {

struct FaultPlan {
  double corrupt_per_s = 0.0;             // frames with one byte (2-31: past the sync) flipped
  double drop_per_s = 0.0;                // frames not sent
  double garbage_per_s = 0.0;             // bursts of random bytes sent ahead of a frame
  std::uint32_t garbage_max_bytes = 64U;  // burst lengths are uniform in 1..garbage_max_bytes
  double frame_rate_hz = 1000.0;
  std::uint64_t seed = 1U;
  std::uint32_t clean_gap_frames = 4U;
};

struct FaultLog {
  std::uint64_t frames_in;
  std::uint64_t frames_sent;  // intact or corrupted
  std::uint64_t frames_corrupted;
  std::uint64_t frames_dropped;
  std::uint64_t garbage_bursts;
  std::uint64_t garbage_bytes;
};

class FaultInjector {
 public:
  // Bytes apply() may write for one frame.
  static constexpr std::size_t max_output_bytes = 32U + 4096U;

  explicit FaultInjector(const FaultPlan& plan) : plan_(plan), state_(plan.seed) {
    if (plan_.garbage_max_bytes > max_output_bytes - proto::imu_frame_size) {
      plan_.garbage_max_bytes =
          static_cast<std::uint32_t>(max_output_bytes - proto::imu_frame_size);
    }
    const double per_frame = 1.0 / plan_.frame_rate_hz;
    corrupt_below_ = probability_threshold(plan_.corrupt_per_s * per_frame);
    drop_below_ = corrupt_below_ + probability_threshold(plan_.drop_per_s * per_frame);
    garbage_below_ = drop_below_ + probability_threshold(plan_.garbage_per_s * per_frame);
    quiet_ = plan_.clean_gap_frames;
  }

  // One frame in; the bytes to send in its place out (0 to max_output_bytes). Returns the count.
  std::size_t apply(const std::uint8_t (&frame)[proto::imu_frame_size], std::uint8_t* out) {
    ++log_.frames_in;
    const std::uint64_t draw = next() >> 11U;  // 53 bits
    std::size_t n = 0;
    if (quiet_ > 0U) {
      --quiet_;
    } else if (draw < corrupt_below_) {
      copy(frame, out);
      const std::uint64_t r = next();
      const std::size_t at = 2U + static_cast<std::size_t>(r % 30U);
      out[at] = static_cast<std::uint8_t>(out[at] ^ (1U + ((r >> 8U) % 255U)));
      ++log_.frames_corrupted;
      ++log_.frames_sent;
      quiet_ = plan_.clean_gap_frames;
      return proto::imu_frame_size;
    } else if (draw < drop_below_) {
      ++log_.frames_dropped;
      quiet_ = plan_.clean_gap_frames;
      return 0U;
    } else if (draw < garbage_below_) {
      const std::size_t len = 1U + static_cast<std::size_t>(next() % plan_.garbage_max_bytes);
      for (std::size_t k = 0; k < len; ++k) {
        out[k] = static_cast<std::uint8_t>(next() >> 56U);
      }
      n = len;
      ++log_.garbage_bursts;
      log_.garbage_bytes += len;
      quiet_ = plan_.clean_gap_frames;
    }
    copy(frame, out + n);
    ++log_.frames_sent;
    return n + proto::imu_frame_size;
  }

  [[nodiscard]] const FaultLog& log() const { return log_; }
  [[nodiscard]] const FaultPlan& plan() const { return plan_; }

 private:
  static std::uint64_t probability_threshold(double p) {
    if (!(p > 0.0)) {
      return 0U;
    }
    const double scaled = (p < 1.0 ? p : 1.0) * 9007199254740992.0;  // 2^53
    return static_cast<std::uint64_t>(scaled);
  }

  static void copy(const std::uint8_t (&frame)[proto::imu_frame_size], std::uint8_t* out) {
    for (std::size_t k = 0; k < proto::imu_frame_size; ++k) {
      out[k] = frame[k];
    }
  }

  // SplitMix64 (Steele, Lea, Flood 2014): a small, well-mixed, reproducible generator.
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }

  FaultPlan plan_;
  std::uint64_t state_;
  std::uint64_t corrupt_below_ = 0U;
  std::uint64_t drop_below_ = 0U;
  std::uint64_t garbage_below_ = 0U;
  std::uint32_t quiet_ = 0U;
  FaultLog log_{};
};

}  // namespace sins::platform::sim
