// The UART byte ring (sins/platform/byte_ring.hpp): order, capacity, overruns, and a producer
// thread against a consumer thread.
#include <gtest/gtest.h>

#include <cstdint>
#include <thread>
#include <vector>

#include "sins/platform/byte_ring.hpp"

namespace {

using sins::platform::ByteRing;

TEST(ByteRing, BytesComeOutInOrderAcrossTheWrap) {
  ByteRing<8> ring;
  std::uint8_t next_in = 0;
  std::uint8_t next_out = 0;
  for (int round = 0; round < 100; ++round) {
    const int n = 1 + round % 8;
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(ring.push(next_in++));
    }
    EXPECT_EQ(ring.size(), static_cast<std::size_t>(n));
    std::uint8_t out[8];
    ASSERT_EQ(ring.pop(out, 8), static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      ASSERT_EQ(out[k], next_out++);
    }
  }
  EXPECT_EQ(ring.overruns(), 0U);
}

TEST(ByteRing, AFullRingDropsTheNewestByteAndCountsIt) {
  ByteRing<4> ring;
  for (std::uint8_t b = 1; b <= 4; ++b) {
    ASSERT_TRUE(ring.push(b));
  }
  EXPECT_FALSE(ring.push(5));
  EXPECT_FALSE(ring.push(6));
  EXPECT_EQ(ring.overruns(), 2U);
  std::uint8_t out[4];
  ASSERT_EQ(ring.pop(out, 2), 2U);  // a partial read
  EXPECT_EQ(out[0], 1U);
  EXPECT_EQ(out[1], 2U);
  EXPECT_TRUE(ring.push(7));
  ASSERT_EQ(ring.pop(out, 4), 3U);
  EXPECT_EQ(out[0], 3U);
  EXPECT_EQ(out[1], 4U);
  EXPECT_EQ(out[2], 7U);
  EXPECT_EQ(ring.pop(out, 4), 0U);
}

// A producer thread pushes a counting pattern, retrying when the ring is full, while the consumer
// drains it: every byte arrives once and in order.
TEST(ByteRing, AProducerAndAConsumerThreadLoseNothingWhenTheConsumerKeepsUp) {
  ByteRing<256> ring;
  constexpr int kBytes = 50'000;
  std::thread producer([&] {
    for (int i = 0; i < kBytes; ++i) {
      while (!ring.push(static_cast<std::uint8_t>(i * 7))) {
        std::this_thread::yield();
      }
    }
  });
  std::vector<std::uint8_t> received;
  received.reserve(kBytes);
  std::uint8_t chunk[16];
  while (received.size() < static_cast<std::size_t>(kBytes)) {
    const std::size_t n = ring.pop(chunk, sizeof(chunk));
    received.insert(received.end(), chunk, chunk + n);
  }
  producer.join();
  for (int i = 0; i < kBytes; ++i) {
    ASSERT_EQ(received[static_cast<std::size_t>(i)], static_cast<std::uint8_t>(i * 7)) << i;
  }
  EXPECT_EQ(ring.size(), 0U);
}

}  // namespace
