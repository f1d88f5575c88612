// Streaming parser for IMU frame v1 (docs/imu-frame.md, "Streaming parser").
//
// Bytes arrive one at a time from the line, with no frame boundaries. The parser keeps the last 32
// bytes (the window) and, at every byte, asks whether the window is a frame:
//   1. it begins after the end of the last accepted frame (accepted frames do not overlap);
//   2. its bytes 0-1 are the sync 0xA5 0x5A;
//   3. the CRC-16/CCITT-FALSE of its bytes 0-29 equals its bytes 30-31 (little-endian).
// The CRC of window bytes 0-29 is kept as a sliding-window CRC (crc16_ccitt_false_slide): one byte
// enters it and one leaves it per pushed byte, so every byte offset is checked without a rescan.
// The result is the same as that of a parser that hunts for the sync, collects 32 bytes, and after
// a rejected frame rescans the rejected bytes from the second one on: the accepted frames are
// always the earliest valid, non-overlapping 32-byte windows of the stream. In particular a frame
// whose sync lies inside a rejected window (garbage, a truncated frame, a corrupted frame) is found
// at its own last byte.
//
// push_some() takes the bytes in runs (a whole frame in one call when the previous frame has just
// been accepted and 32 bytes are at hand), with the same result as push(byte) on each (see
// there).
//
// Bound: push(byte) has no loop over buffered bytes. It performs one window step (two table
// lookups, two ring reads, two ring writes) and at most one window check (four ring reads, three
// compares); when the window is a frame it also reads the 28 payload bytes into the ImuFrame.
// That is the worst case for every byte, whatever came before: no work is deferred, and a frame
// is reported by the push of its own last byte. docs/timing.md gives the measured instructions
// of the cycle's decode stage on the Cortex-M4F and on x86-64 (a frame, and 64 bytes of noise,
// sync words and failed frames). No allocation, no blocking; under 100 bytes of state and 512
// bytes of read-only table (the window table, besides the CRC's tables in crc16.hpp).
//
// Counters (ImuParserCounters) count modulo 2^32. The sequence counters apply the rule of
// docs/imu-frame.md: between consecutive accepted frames a counter jump of k + 1 (mod 256) means k
// frames were lost, so a repeated counter reads as 255 lost frames.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

#include "sins/proto/crc16.hpp"
#include "sins/proto/imu_frame.hpp"

namespace sins::proto {

// Event counts since construction or reset().
struct ImuParserCounters {
  std::uint32_t good_frames;    // frames accepted (sync and CRC matched) and returned
  std::uint32_t crc_errors;     // candidate windows with the sync but a CRC that does not match
  std::uint32_t resyncs;        // times the frame expected right after an accepted one was not
                                // there, and the parser went back to hunting
  std::uint32_t sequence_gaps;  // accepted frames whose counter is not the previous one plus 1
  std::uint32_t frames_lost;    // sum over the gaps of (jump - 1) mod 256
  std::uint32_t bytes_dropped;  // bytes that can no longer belong to any frame: outside every
                                // accepted frame and older than the 32-byte window
};

// The window table of the IMU frame's CRC: the window is bytes 0-29 of a frame.
inline constexpr Crc16Table imu_frame_crc_window_table =
    make_crc16_ccitt_false_window_table(imu_frame_crc_offset);

class ImuFrameParser {
 public:
  constexpr ImuFrameParser() = default;

  // Feeds one byte. Returns true when this byte completed a valid frame; the frame is then in
  // `out`. `out` is written only then.
  constexpr bool push(std::uint8_t byte, ImuFrame& out) {
    window_step(byte);
    since_frame_ = since_frame_ < kSinceFrameCap ? static_cast<std::uint8_t>(since_frame_ + 1U)
                                                 : kSinceFrameCap;
    if (since_frame_ > imu_frame_size) {
      ++counters_.bytes_dropped;  // the byte that just left the window belongs to no frame
    }
    if (since_frame_ < imu_frame_size) {
      return false;  // the window still overlaps the last accepted frame
    }
    return check_window(out);
  }

  // Feeds the first bytes of bytes[0..n), n >= 1, up to the end of the first frame they complete:
  // returns the number of bytes taken; `complete` tells whether they completed a valid frame,
  // which is then in `out`. The state, counters and frames are exactly those of push(byte) on the
  // same bytes, taken in runs:
  //   - the window was just emptied by an accepted frame (or nothing has arrived yet) and 32
  //     bytes are there: they are the next window. The first 31 are checked by nothing and drop
  //     nothing, so only the check at the 32nd remains, and the sliding CRC register then holds
  //     the CRC of window bytes 0-29, computed here directly: one CRC pass of 30 table steps;
  //   - the window still overlaps the last accepted frame: the bytes up to the first window that
  //     does not are window steps only, and that window is checked;
  //   - otherwise (hunting) every byte is a window step, drops the byte that leaves the window,
  //     and is checked, until one completes a frame.
  constexpr std::size_t push_some(const std::uint8_t* bytes, std::size_t n, ImuFrame& out,
                                  bool& complete) {
    if (since_frame_ == 0U && n >= imu_frame_size) {
      // The ring restarts at index 0: only the order of its bytes matters.
      head_ = 0U;
      for (std::size_t k = 0; k < imu_frame_size; ++k) {
        ring_[k] = bytes[k];
        ring_[k + imu_frame_size] = bytes[k];
      }
      crc_ = crc16_ccitt_false(bytes, imu_frame_crc_offset);
      since_frame_ = static_cast<std::uint8_t>(imu_frame_size);
      complete = check_window(out);
      return imu_frame_size;
    }
    if (since_frame_ < imu_frame_size) {
      const std::size_t to_window = imu_frame_size - since_frame_;
      const std::size_t taken = n < to_window ? n : to_window;
      for (std::size_t k = 0; k < taken; ++k) {
        window_step(bytes[k]);
      }
      since_frame_ = static_cast<std::uint8_t>(since_frame_ + taken);
      complete = since_frame_ == imu_frame_size && check_window(out);
      return taken;
    }
    // Hunting. The window's CRC register and ring index stay in locals, and only a window that
    // begins with the sync is checked: any other is no frame, and, with since_frame_ at its cap,
    // was not due either, so its check would change nothing. Every byte is dropped as it is
    // pushed.
    std::uint16_t crc = crc_;
    std::size_t head = head_;
    since_frame_ = kSinceFrameCap;
    std::size_t k = 0;
    bool accepted = false;
    while (k < n && !accepted) {
      const std::uint8_t byte = bytes[k];
      ++k;
      crc = crc16_ccitt_false_slide(crc, ring_[head + imu_frame_size - 2U], ring_[head],
                                    imu_frame_crc_window_table);
      ring_[head] = byte;
      ring_[head + imu_frame_size] = byte;
      head = (head + 1U) & (imu_frame_size - 1U);
      if (ring_[head] == imu_frame_sync0 && ring_[head + 1U] == imu_frame_sync1) {
        accepted = check_window_at(head, crc, out);
      }
    }
    crc_ = crc;
    head_ = static_cast<std::uint8_t>(head);
    counters_.bytes_dropped += static_cast<std::uint32_t>(k);
    complete = accepted;
    return k;
  }

  // Feeds n bytes; calls sink(const ImuFrame&) for each frame completed, in order. Returns the
  // number of frames. The work is at most n times the per-byte bound.
  template <class Sink>
  constexpr std::size_t push(const std::uint8_t* bytes, std::size_t n, Sink&& sink) {
    std::size_t frames = 0;
    ImuFrame frame{};
    for (std::size_t i = 0; i < n;) {
      bool complete = false;
      i += push_some(bytes + i, n - i, frame, complete);
      if (complete) {
        ++frames;
        sink(static_cast<const ImuFrame&>(frame));
      }
    }
    return frames;
  }

  [[nodiscard]] constexpr const ImuParserCounters& counters() const { return counters_; }

  // In sync: true from an accepted frame until the window where the next frame was due is not one.
  [[nodiscard]] constexpr bool locked() const { return locked_; }

  // Back to the state after construction: no bytes, no sequence history, counters zero.
  constexpr void reset() { *this = ImuFrameParser{}; }

 private:
  // since_frame_ counts bytes since the last accepted frame, saturating just above one frame.
  static constexpr auto kSinceFrameCap = static_cast<std::uint8_t>(imu_frame_size + 1U);

  // The window moves by one byte: `byte` enters the ring at head_, the byte 32 back leaves it.
  // The CRC register covers window bytes 0-29, i.e. the stream bytes 31 to 2 back from `byte`.
  constexpr void window_step(std::uint8_t byte) {
    const std::uint8_t leaving = ring_[head_];
    const std::uint8_t entering_crc = ring_[head_ + imu_frame_size - 2U];
    crc_ = crc16_ccitt_false_slide(crc_, entering_crc, leaving, imu_frame_crc_window_table);
    ring_[head_] = byte;
    ring_[head_ + imu_frame_size] = byte;
    // Now the oldest byte of the window: frame byte 0.
    head_ = static_cast<std::uint8_t>((head_ + 1U) & (imu_frame_size - 1U));
  }

  // Whether the window, which no longer overlaps the last accepted frame, is a frame: sync and
  // CRC. Accepts it (and returns true) or counts why not.
  constexpr bool check_window(ImuFrame& out) { return check_window_at(head_, crc_, out); }

  // check_window for the window that begins at ring index `head` and whose bytes 0-29 have the CRC
  // `crc` (the hunt keeps both in locals; head_ and crc_ are set when it ends).
  constexpr bool check_window_at(std::size_t head, std::uint16_t crc, ImuFrame& out) {
    const std::uint8_t* window = &ring_[head];
    const bool expected_here = locked_ && since_frame_ == imu_frame_size;
    const bool sync = window[0] == imu_frame_sync0 && window[1] == imu_frame_sync1;
    const auto stored_crc = static_cast<std::uint16_t>(
        static_cast<unsigned>(window[imu_frame_crc_offset]) |
        (static_cast<unsigned>(window[imu_frame_crc_offset + 1U]) << 8U));
    if (!sync || crc != stored_crc) {
      if (sync) {
        ++counters_.crc_errors;
      }
      if (expected_here) {
        ++counters_.resyncs;
        locked_ = false;
      }
      return false;
    }
    accept(window, out);
    return true;
  }

  // The window (its 32 bytes from `window` on) is a frame: decode it (the field layout of
  // decode_imu_frame) and update the counts.
  constexpr void accept(const std::uint8_t* window, ImuFrame& out) {
    out.sequence = window[2];
    out.status = window[3];
    for (std::size_t k = 0; k < 3U; ++k) {
      out.fog[k] = std::bit_cast<float>(load_le32(window + 4U + 4U * k));
      out.acc[k] = std::bit_cast<float>(load_le32(window + 16U + 4U * k));
    }
    out.temperature_centi_c = std::bit_cast<std::int16_t>(static_cast<std::uint16_t>(
        static_cast<unsigned>(window[28]) | (static_cast<unsigned>(window[29]) << 8U)));

    ++counters_.good_frames;
    if (have_sequence_) {
      // (sequence - previous - 1) mod 256: the frames missing between the two.
      const auto missing = static_cast<std::uint8_t>(static_cast<unsigned>(out.sequence) -
                                                     static_cast<unsigned>(last_sequence_) - 1U);
      counters_.sequence_gaps += missing != 0U ? 1U : 0U;
      counters_.frames_lost += static_cast<std::uint32_t>(missing);
    }
    have_sequence_ = true;
    last_sequence_ = out.sequence;
    locked_ = true;
    since_frame_ = 0U;
  }

  static_assert((imu_frame_size & (imu_frame_size - 1U)) == 0U,
                "the ring index needs a power of 2");

  // The last 32 bytes; before the first bytes arrive the stream is taken to be zeros, which is
  // what the initial CRC register assumes.
  // Each byte is kept twice, at i and i + 32, so that the window is ring_[head_ .. head_ + 31]
  // without a wrap.
  std::uint8_t ring_[2U * imu_frame_size] = {};
  // CRC-16/CCITT-FALSE of window bytes 0-29.
  std::uint16_t crc_ = crc16_ccitt_false_of_zeros(imu_frame_crc_offset);
  std::uint8_t head_ = 0;  // ring index of the oldest byte
  std::uint8_t since_frame_ = 0;
  std::uint8_t last_sequence_ = 0;
  bool have_sequence_ = false;
  bool locked_ = false;
  ImuParserCounters counters_ = {};
};

}  // namespace sins::proto
