// A single-producer, single-consumer byte ring for a UART: the receive interrupt (or the thread
// reading a serial device) pushes, the 1 ms cycle pops, and neither ever blocks.
//
// Capacity is a power of two N. The producer owns `head_`, the consumer owns `tail_`; each reads
// the other's index once per call, so on a single core with an interrupt as the producer, or with
// the indices as std::atomic on a host, no lock is needed. Indices run freely modulo 2^32 and are
// masked on access; the ring holds head - tail bytes (at most N). A push into a full ring drops the
// byte and counts an overrun: the newest byte is lost rather than the oldest, so what was already
// received is never overwritten while the consumer reads it.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace sins::platform {

template <std::size_t N>
class ByteRing {
  static_assert(N >= 2U && (N & (N - 1U)) == 0U, "the capacity must be a power of two");

 public:
  static constexpr std::size_t capacity = N;

  // Producer side. False (and an overrun counted) if the ring is full.
  bool push(std::uint8_t byte) {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    const std::uint32_t tail = tail_.load(std::memory_order_acquire);
    if (head - tail == N) {
      overruns_.fetch_add(1U, std::memory_order_relaxed);
      return false;
    }
    buf_[head & kMask] = byte;
    head_.store(head + 1U, std::memory_order_release);
    return true;
  }

  // Consumer side: up to n bytes into out, oldest first; returns how many.
  std::size_t pop(std::uint8_t* out, std::size_t n) {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    const std::uint32_t head = head_.load(std::memory_order_acquire);
    const std::uint32_t available = head - tail;
    const std::size_t count = n < available ? n : available;
    for (std::size_t k = 0; k < count; ++k) {
      out[k] = buf_[(tail + static_cast<std::uint32_t>(k)) & kMask];
    }
    tail_.store(tail + static_cast<std::uint32_t>(count), std::memory_order_release);
    return count;
  }

  [[nodiscard]] std::size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }

  // Bytes dropped because the ring was full, since construction.
  [[nodiscard]] std::uint32_t overruns() const { return overruns_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint32_t kMask = static_cast<std::uint32_t>(N - 1U);
  std::uint8_t buf_[N] = {};
  std::atomic<std::uint32_t> head_{0U};
  std::atomic<std::uint32_t> tail_{0U};
  std::atomic<std::uint32_t> overruns_{0U};
};

}  // namespace sins::platform
