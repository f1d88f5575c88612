// IMU frame v1 (sins/proto/imu_frame.hpp) and its CRC-16/CCITT-FALSE (sins/proto/crc16.hpp).
//
// Floats are compared by their bit patterns: the codec must move bits, not values.
#include <gtest/gtest.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "sins/proto/crc16.hpp"
#include "sins/proto/imu_frame.hpp"

namespace {

using sins::proto::crc16_ccitt_false;
using sins::proto::crc16_ccitt_false_bitwise;
using sins::proto::decode_imu_frame;
using sins::proto::encode_imu_frame;
using sins::proto::FrameCheck;
using sins::proto::imu_frame_size;
using sins::proto::ImuFrame;

using Bytes = std::uint8_t[imu_frame_size];

constexpr std::uint8_t check_message[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};

// The catalogued check value of CRC-16/CCITT-FALSE, at compile time and at run time, both forms.
static_assert(crc16_ccitt_false(check_message, 9) == 0x29B1U);
static_assert(crc16_ccitt_false_bitwise(check_message, 9) == 0x29B1U);

TEST(Crc16CcittFalse, CheckValueOf123456789Is29B1) {
  const std::vector<std::uint8_t> msg(std::begin(check_message), std::end(check_message));
  EXPECT_EQ(crc16_ccitt_false(msg.data(), msg.size()), 0x29B1U);
  EXPECT_EQ(crc16_ccitt_false_bitwise(msg.data(), msg.size()), 0x29B1U);
  // The empty message leaves the initial register.
  EXPECT_EQ(crc16_ccitt_false(msg.data(), 0), 0xFFFFU);
}

TEST(Crc16CcittFalse, TableAndBitwiseFormsAgree) {
  std::mt19937_64 rng(20240601U);
  std::vector<std::uint8_t> data(300);
  for (int trial = 0; trial < 2000; ++trial) {
    for (auto& b : data) {
      b = static_cast<std::uint8_t>(rng() & 0xFFU);
    }
    const std::size_t n = static_cast<std::size_t>(rng() % data.size());
    ASSERT_EQ(crc16_ccitt_false(data.data(), n), crc16_ccitt_false_bitwise(data.data(), n))
        << "n=" << n;
    // From every alignment: the words are read with possibly unaligned loads.
    const std::size_t offset = static_cast<std::size_t>(rng() % 4U);
    const std::size_t m = n < offset ? 0U : n - offset;
    ASSERT_EQ(crc16_ccitt_false(data.data() + offset, m),
              crc16_ccitt_false_bitwise(data.data() + offset, m))
        << "n=" << m << " offset=" << offset;
  }
  // Every table entry against the bitwise update from a zero register.
  for (unsigned b = 0; b < 256U; ++b) {
    EXPECT_EQ(sins::proto::crc16_ccitt_false_table.entry[b],
              sins::proto::crc16_ccitt_false_update_bitwise(0U, static_cast<std::uint8_t>(b)));
  }
}

// Each swapped table against the bitwise form: entry b of table k is the register after b and k
// zero bytes, byte-swapped; and one word step is four byte steps.
TEST(Crc16CcittFalse, SlicingByFourTablesAndStepsMatchTheBitwiseForm) {
  namespace p = sins::proto;
  const p::Crc16SwappedTable* tables[4] = {
      &p::crc16_ccitt_false_swapped0, &p::crc16_ccitt_false_swapped1,
      &p::crc16_ccitt_false_swapped2, &p::crc16_ccitt_false_swapped3};
  for (std::size_t k = 0; k < 4U; ++k) {
    for (unsigned b = 0; b < 256U; ++b) {
      std::uint16_t crc = p::crc16_ccitt_false_update_bitwise(0U, static_cast<std::uint8_t>(b));
      for (std::size_t i = 0; i < k; ++i) {
        crc = p::crc16_ccitt_false_update_bitwise(crc, 0U);
      }
      ASSERT_EQ(tables[k]->entry[b], static_cast<std::uint16_t>((crc >> 8U) | (crc << 8U)))
          << "table " << k << " entry " << b;
    }
  }
  std::mt19937_64 rng(20261215U);
  for (int trial = 0; trial < 100000; ++trial) {
    const auto crc = static_cast<std::uint16_t>(rng() & 0xFFFFU);
    const auto word = static_cast<std::uint32_t>(rng());
    std::uint16_t expected = crc;
    for (unsigned k = 0; k < 4U; ++k) {
      expected = p::crc16_ccitt_false_update_bitwise(
          expected, static_cast<std::uint8_t>((word >> (8U * k)) & 0xFFU));
    }
    ASSERT_EQ(p::crc16_swap(p::crc16_ccitt_false_swapped_word(p::crc16_swap(crc), word)), expected)
        << "crc " << crc << " word " << word;
    const auto byte = static_cast<std::uint8_t>(word & 0xFFU);
    ASSERT_EQ(p::crc16_swap(p::crc16_ccitt_false_swapped_byte(p::crc16_swap(crc), byte)),
              p::crc16_ccitt_false_update_bitwise(crc, byte));
  }
}

std::uint32_t bits(float x) {
  return std::bit_cast<std::uint32_t>(x);
}
float from_bits(std::uint32_t b) {
  return std::bit_cast<float>(b);
}

void expect_same_frame(const ImuFrame& a, const ImuFrame& b) {
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.status, b.status);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(bits(a.fog[k]), bits(b.fog[k])) << "fog " << k;
    EXPECT_EQ(bits(a.acc[k]), bits(b.acc[k])) << "acc " << k;
  }
  EXPECT_EQ(a.temperature_centi_c, b.temperature_centi_c);
}

ImuFrame random_frame(std::mt19937_64& rng) {
  ImuFrame f{};
  f.sequence = static_cast<std::uint8_t>(rng() & 0xFFU);
  f.status = static_cast<std::uint8_t>(rng() & 0xFFU);
  // Uniform bit patterns: every class of binary32 occurs (NaNs with payloads, infinities,
  // subnormals, both zeros), weighted by how many patterns it has.
  for (int k = 0; k < 3; ++k) {
    f.fog[k] = from_bits(static_cast<std::uint32_t>(rng()));
    f.acc[k] = from_bits(static_cast<std::uint32_t>(rng()));
  }
  f.temperature_centi_c = static_cast<std::int16_t>(static_cast<std::uint16_t>(rng() & 0xFFFFU));
  return f;
}

TEST(ImuFrame, RandomFramesRoundTripBitExact) {
  std::mt19937_64 rng(7U);
  for (int trial = 0; trial < 20000; ++trial) {
    const ImuFrame in = random_frame(rng);
    Bytes bytes{};
    encode_imu_frame(in, bytes);
    ImuFrame out{};
    ASSERT_EQ(decode_imu_frame(bytes, out), FrameCheck::ok) << "trial " << trial;
    expect_same_frame(in, out);
    // And back: the same 32 bytes.
    Bytes again{};
    encode_imu_frame(out, again);
    for (std::size_t i = 0; i < imu_frame_size; ++i) {
      ASSERT_EQ(bytes[i], again[i]) << "byte " << i;
    }
  }
}

TEST(ImuFrame, SpecialFloatPatternsRoundTripBitExact) {
  const std::uint32_t patterns[] = {
      0x80000000U,  // -0.0
      0x00000000U,  // +0.0
      0x00000001U,  // smallest subnormal
      0x807FFFFFU,  // largest negative subnormal
      0x00800000U,  // smallest normal
      0x7F7FFFFFU,  // largest finite
      0x7F800000U,  // +infinity
      0xFF800000U,  // -infinity
      0x7F800001U,  // signalling NaN, payload 1
      0x7FBFFFFFU,  // signalling NaN, all payload bits
      0x7FC12345U,  // quiet NaN with a payload
      0xFFFFFFFFU,  // negative quiet NaN, all payload bits
  };
  for (const std::uint32_t p : patterns) {
    ImuFrame in{};
    in.sequence = 0xFFU;
    in.status = ImuFrame::status_increments | ImuFrame::status_sensor_fault;
    for (int k = 0; k < 3; ++k) {
      in.fog[k] = from_bits(p);
      in.acc[k] = from_bits(p ^ static_cast<std::uint32_t>(k));
    }
    in.temperature_centi_c = -32768;
    Bytes bytes{};
    encode_imu_frame(in, bytes);
    // The pattern is on the wire least significant byte first.
    EXPECT_EQ(bytes[4], p & 0xFFU);
    EXPECT_EQ(bytes[7], p >> 24U);
    ImuFrame out{};
    ASSERT_EQ(decode_imu_frame(bytes, out), FrameCheck::ok);
    expect_same_frame(in, out);
  }
}

// A frame written out by hand. The float patterns are the IEEE-754 binary32 encodings
// (1.0 = 0x3F800000, -2.0 = 0xC0000000, 0.1 -> 0x3DCCCCCD, -0.0 = 0x80000000,
// 9.80665 -> 0x411CE80A, 3.0 = 0x40400000), -1234 is 0xFB2E as int16, and the CRC of bytes 0-29,
// 0x269A, was cross-checked with an independent implementation (Python's binascii.crc_hqx with the
// initial value 0xFFFF).
constexpr std::uint8_t literal_frame[imu_frame_size] = {
    0xA5, 0x5A,                                      // sync
    0x07,                                            // sequence 7
    0x05,                                            // gyro saturated | increments
    0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0,  // FOG_X = 1, FOG_Y = -2
    0xCD, 0xCC, 0xCC, 0x3D,                          // FOG_Z = 0.1f
    0x00, 0x00, 0x00, 0x80, 0x0A, 0xE8, 0x1C, 0x41,  // ACC_X = -0, ACC_Y = 9.80665f
    0x00, 0x00, 0x40, 0x40,                          // ACC_Z = 3
    0x2E, 0xFB,                                      // -12.34 degC
    0x9A, 0x26,                                      // CRC 0x269A, low byte first
};

constexpr ImuFrame literal_sample() {
  ImuFrame f{};
  f.sequence = 7;
  f.status = ImuFrame::status_gyro_saturated | ImuFrame::status_increments;
  f.fog[0] = 1.0F;
  f.fog[1] = -2.0F;
  f.fog[2] = 0.1F;
  f.acc[0] = -0.0F;
  f.acc[1] = 9.80665F;
  f.acc[2] = 3.0F;
  f.temperature_centi_c = -1234;
  return f;
}

// The codec works in constant expressions.
constexpr bool literal_frame_encodes_at_compile_time() {
  std::uint8_t out[imu_frame_size]{};
  encode_imu_frame(literal_sample(), out);
  for (std::size_t i = 0; i < imu_frame_size; ++i) {
    if (out[i] != literal_frame[i]) {
      return false;
    }
  }
  ImuFrame back{};
  return decode_imu_frame(out, back) == FrameCheck::ok && back.temperature_centi_c == -1234 &&
         std::bit_cast<std::uint32_t>(back.acc[0]) == 0x80000000U;
}
static_assert(literal_frame_encodes_at_compile_time());

TEST(ImuFrame, HandWrittenFrameBytesMatchLiterally) {
  Bytes bytes{};
  encode_imu_frame(literal_sample(), bytes);
  for (std::size_t i = 0; i < imu_frame_size; ++i) {
    EXPECT_EQ(bytes[i], literal_frame[i]) << "byte " << i;
  }
  ImuFrame out{};
  ASSERT_EQ(decode_imu_frame(literal_frame, out), FrameCheck::ok);
  expect_same_frame(out, literal_sample());
  EXPECT_EQ(bits(out.fog[2]), 0x3DCCCCCDU);
  EXPECT_EQ(bits(out.acc[1]), 0x411CE80AU);
}

TEST(ImuFrame, EveryFlippedBitIsRejected) {
  std::mt19937_64 rng(11U);
  for (int trial = 0; trial < 20; ++trial) {
    const ImuFrame in = random_frame(rng);
    Bytes good{};
    encode_imu_frame(in, good);
    for (std::size_t bit = 0; bit < 8U * imu_frame_size; ++bit) {
      Bytes bad{};
      for (std::size_t i = 0; i < imu_frame_size; ++i) {
        bad[i] = good[i];
      }
      bad[bit / 8U] = static_cast<std::uint8_t>(bad[bit / 8U] ^ (1U << (bit % 8U)));
      ImuFrame out = literal_sample();
      const FrameCheck check = decode_imu_frame(bad, out);
      // A flip in the sync bytes is seen as lost sync; anywhere else (header, payload, CRC) the
      // CRC no longer matches.
      const FrameCheck expected = bit < 16U ? FrameCheck::bad_sync : FrameCheck::bad_crc;
      ASSERT_EQ(check, expected) << "bit " << bit;
      // A rejected frame leaves the output untouched.
      expect_same_frame(out, literal_sample());
    }
  }
}

TEST(ImuFrame, EveryTwoBitErrorAfterTheSyncIsRejected) {
  // CRC-16/CCITT detects every 2-bit error in messages shorter than 32767 bits.
  Bytes good{};
  encode_imu_frame(literal_sample(), good);
  int rejected = 0;
  for (std::size_t a = 16; a < 8U * imu_frame_size; ++a) {
    for (std::size_t b = a + 1U; b < 8U * imu_frame_size; ++b) {
      Bytes bad{};
      for (std::size_t i = 0; i < imu_frame_size; ++i) {
        bad[i] = good[i];
      }
      bad[a / 8U] = static_cast<std::uint8_t>(bad[a / 8U] ^ (1U << (a % 8U)));
      bad[b / 8U] = static_cast<std::uint8_t>(bad[b / 8U] ^ (1U << (b % 8U)));
      ImuFrame out{};
      ASSERT_EQ(decode_imu_frame(bad, out), FrameCheck::bad_crc) << "bits " << a << ", " << b;
      ++rejected;
    }
  }
  EXPECT_EQ(rejected, 240 * 239 / 2);
}

TEST(ImuFrame, BadSyncIsDetectedEvenWithAMatchingCrc) {
  const std::uint8_t wrong_syncs[][2] = {{0x5A, 0xA5}, {0x00, 0x00}, {0xA5, 0x00}, {0xFF, 0x5A}};
  for (const auto& sync : wrong_syncs) {
    Bytes bytes{};
    encode_imu_frame(literal_sample(), bytes);
    bytes[0] = sync[0];
    bytes[1] = sync[1];
    // Recompute the CRC over the wrong sync: only the sync check can reject this frame.
    const std::uint16_t crc = crc16_ccitt_false(bytes, 30);
    bytes[30] = static_cast<std::uint8_t>(crc & 0xFFU);
    bytes[31] = static_cast<std::uint8_t>(crc >> 8U);
    ImuFrame out{};
    EXPECT_EQ(decode_imu_frame(bytes, out), FrameCheck::bad_sync);
  }
}

TEST(ImuFrame, StatusBitsAreTheDocumentedOnes) {
  EXPECT_EQ(ImuFrame::status_gyro_saturated, 1U << 0U);
  EXPECT_EQ(ImuFrame::status_accel_saturated, 1U << 1U);
  EXPECT_EQ(ImuFrame::status_increments, 1U << 2U);
  EXPECT_EQ(ImuFrame::status_sensor_fault, 1U << 3U);
  // The sequence and status bytes sit at offsets 2 and 3, the temperature at 28-29.
  ImuFrame in{};
  in.sequence = 0xC3;
  in.status = 0x9AU;  // includes reserved bits, passed through
  in.temperature_centi_c = 2500;
  Bytes bytes{};
  encode_imu_frame(in, bytes);
  EXPECT_EQ(bytes[2], 0xC3U);
  EXPECT_EQ(bytes[3], 0x9AU);
  EXPECT_EQ(bytes[28], 2500U & 0xFFU);
  EXPECT_EQ(bytes[29], 2500U >> 8U);
  ImuFrame out{};
  ASSERT_EQ(decode_imu_frame(bytes, out), FrameCheck::ok);
  EXPECT_EQ(out.status, 0x9AU);
}

}  // namespace
