// The navigation output frame (sins/proto/nav_frame.hpp): the layout, the round trip, the CRC, and
// the integer conversions of fixed-point values into binary64 and binary32.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "sins/proto/nav_frame.hpp"
#include "sins/scalar/fixed.hpp"

namespace {

using sins::proto::NavFrame;

constexpr NavFrame example() {
  NavFrame f{};
  f.counter = 0x1234U;
  f.status = NavFrame::status_sample_held | NavFrame::status_link_errors;
  f.imu_sequence = 0xFEU;
  f.samples = 2U;
  f.lat_rad = 0.97302;
  f.lon_rad = -2.5;
  f.h_m = 3000.25;
  f.v_east_mps = 200.5F;
  f.v_north_mps = -0.0F;
  f.v_up_mps = 1.25F;
  f.heading_rad = 1.5707964F;
  f.pitch_rad = -0.01F;
  f.roll_rad = 0.02F;
  f.wander_rad = 3.0F;
  return f;
}

TEST(NavFrame, FieldsSitWhereTheLayoutSaysAndComeBackBitForBit) {
  std::uint8_t b[sins::proto::nav_frame_size];
  sins::proto::encode_nav_frame(example(), b);
  EXPECT_EQ(b[0], 0xA5U);
  EXPECT_EQ(b[1], 0x4EU);
  EXPECT_EQ(b[2], 0x34U);  // counter, low byte first
  EXPECT_EQ(b[3], 0x12U);
  EXPECT_EQ(b[4], 0x10U);  // status 0x0110
  EXPECT_EQ(b[5], 0x01U);
  EXPECT_EQ(b[6], 0xFEU);
  EXPECT_EQ(b[7], 2U);
  std::uint64_t lat = 0;
  for (int k = 0; k < 8; ++k) {
    lat |= static_cast<std::uint64_t>(b[8 + k]) << (8 * k);
  }
  EXPECT_EQ(lat, std::bit_cast<std::uint64_t>(0.97302));
  std::uint32_t v_north = 0;
  for (int k = 0; k < 4; ++k) {
    v_north |= static_cast<std::uint32_t>(b[36 + k]) << (8 * k);
  }
  EXPECT_EQ(v_north, 0x80000000U);  // -0.0 kept
  EXPECT_EQ(b[60], 0U);
  EXPECT_EQ(b[61], 0U);
  NavFrame back{};
  ASSERT_TRUE(sins::proto::decode_nav_frame(b, back));
  EXPECT_EQ(back.counter, 0x1234U);
  EXPECT_EQ(back.status, example().status);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.h_m), std::bit_cast<std::uint64_t>(3000.25));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(back.wander_rad), std::bit_cast<std::uint32_t>(3.0F));
  // Every single-bit error after the sync is caught by the CRC.
  for (std::size_t bit = 16; bit < 8U * sins::proto::nav_frame_size; ++bit) {
    std::uint8_t damaged[sins::proto::nav_frame_size];
    std::copy(b, b + sins::proto::nav_frame_size, damaged);
    damaged[bit / 8U] = static_cast<std::uint8_t>(damaged[bit / 8U] ^ (1U << (bit % 8U)));
    NavFrame untouched = example();
    EXPECT_FALSE(sins::proto::decode_nav_frame(damaged, untouched)) << bit;
  }
}

// The frame's bytes, put one by one from the layout with shifts and the bitwise CRC: the reference
// the encoder's word-at-a-time form must match.
std::array<std::uint8_t, sins::proto::nav_frame_size> reference_bytes(const NavFrame& f) {
  std::array<std::uint8_t, sins::proto::nav_frame_size> b{};
  const auto put = [&](std::size_t at, std::uint64_t v, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      b[at + k] = static_cast<std::uint8_t>((v >> (8U * k)) & 0xFFU);
    }
  };
  put(0, 0x4EA5U, 2);
  put(2, f.counter, 2);
  put(4, f.status, 2);
  put(6, f.imu_sequence, 1);
  put(7, f.samples, 1);
  put(8, std::bit_cast<std::uint64_t>(f.lat_rad), 8);
  put(16, std::bit_cast<std::uint64_t>(f.lon_rad), 8);
  put(24, std::bit_cast<std::uint64_t>(f.h_m), 8);
  const float singles[7] = {f.v_east_mps, f.v_north_mps, f.v_up_mps,  f.heading_rad,
                            f.pitch_rad,  f.roll_rad,    f.wander_rad};
  for (std::size_t k = 0; k < 7U; ++k) {
    put(32U + 4U * k, std::bit_cast<std::uint32_t>(singles[k]), 4);
  }
  put(62, sins::proto::crc16_ccitt_false_bitwise(b.data(), 62), 2);
  return b;
}

TEST(NavFrame, EncoderMatchesTheByteByByteLayoutOnRandomFrames) {
  std::mt19937_64 rng(20261215U);
  for (int trial = 0; trial < 20000; ++trial) {
    NavFrame f{};
    f.counter = static_cast<std::uint16_t>(rng());
    f.status = static_cast<std::uint16_t>(rng());
    f.imu_sequence = static_cast<std::uint8_t>(rng());
    f.samples = static_cast<std::uint8_t>(rng());
    f.lat_rad = std::bit_cast<double>(static_cast<std::uint64_t>(rng()));
    f.lon_rad = std::bit_cast<double>(static_cast<std::uint64_t>(rng()));
    f.h_m = std::bit_cast<double>(static_cast<std::uint64_t>(rng()));
    for (float* x : {&f.v_east_mps, &f.v_north_mps, &f.v_up_mps, &f.heading_rad, &f.pitch_rad,
                     &f.roll_rad, &f.wander_rad}) {
      *x = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    }
    std::uint8_t b[sins::proto::nav_frame_size];
    sins::proto::encode_nav_frame(f, b);
    const auto expected = reference_bytes(f);
    for (std::size_t k = 0; k < sins::proto::nav_frame_size; ++k) {
      ASSERT_EQ(b[k], expected[k]) << "trial " << trial << " byte " << k;
    }
  }
}

// The encoder in a constant expression (its byte-by-byte path) gives the same bytes.
constexpr std::array<std::uint8_t, sins::proto::nav_frame_size> constant_frame_bytes() {
  std::uint8_t b[sins::proto::nav_frame_size] = {};
  sins::proto::encode_nav_frame(example(), b);
  std::array<std::uint8_t, sins::proto::nav_frame_size> out{};
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = b[k];
  }
  return out;
}

TEST(NavFrame, EncoderInAConstantExpressionGivesTheRunTimeBytes) {
  constexpr auto at_compile_time = constant_frame_bytes();
  EXPECT_EQ(at_compile_time, reference_bytes(example()));
}

// Fixed point into binary64 and binary32 with integer arithmetic: against the host's rounding of
// the exact value (long double holds every 64-bit raw value exactly on x86-64, so the cast to float
// rounds once).
template <int F>
void expect_conversions_match(std::mt19937_64& rng) {
  using T = sins::Fixed<std::int64_t, F>;
  for (int i = 0; i < 200'000; ++i) {
    auto raw = static_cast<std::int64_t>(rng()) >> (rng() % 64U);
    if (i < 4) {
      raw = i == 0   ? std::numeric_limits<std::int64_t>::min()
            : i == 1 ? std::numeric_limits<std::int64_t>::max()
                     : (i == 2 ? 1 : -1);
    }
    const T x = T::from_raw(raw);
    const long double exact = std::ldexp(static_cast<long double>(raw), -F);
    ASSERT_EQ(sins::proto::fixed_to_binary64_bits(x),
              std::bit_cast<std::uint64_t>(static_cast<double>(exact)))
        << raw;
    ASSERT_EQ(sins::proto::fixed_to_binary32_bits(x),
              std::bit_cast<std::uint32_t>(static_cast<float>(exact)))
        << raw;
  }
}

TEST(NavFrame, FixedPointValuesConvertLikeTheHostRoundsTheExactValue) {
  static_assert(std::numeric_limits<long double>::digits >= 64, "needs x87 extended precision");
  std::mt19937_64 rng(0x5eed0014U);
  expect_conversions_match<45>(rng);
  expect_conversions_match<52>(rng);
  expect_conversions_match<55>(rng);
  expect_conversions_match<60>(rng);
  expect_conversions_match<0>(rng);
  EXPECT_EQ(sins::proto::fixed_to_binary64_bits(sins::Fixed<std::int64_t, 60>{}), 0U);
}

}  // namespace
