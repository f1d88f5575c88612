// IMU frame v1: one 32-byte sensor sample, sent at 1 kHz (docs/imu-frame.md).
//
//   bytes  0-1   sync 0xA5 0x5A
//   byte   2     sequence counter, modulo 256
//   byte   3     status bits (ImuFrame::status_*)
//   bytes  4-15  FOG_X, FOG_Y, FOG_Z: IEEE-754 binary32, rad/s (rates) or rad (increments)
//   bytes 16-27  ACC_X, ACC_Y, ACC_Z: binary32, m/s^2 (rates) or m/s (increments)
//   bytes 28-29  temperature, int16, 0.01 degC
//   bytes 30-31  CRC-16/CCITT-FALSE of bytes 0-29 (crc16.hpp)
// Every multi-byte field is little-endian (least significant byte first).
//
// The codec moves bits only: a binary32 goes through std::bit_cast to its 32-bit pattern and is
// split into bytes by shifts, so the result does not depend on the host's byte order or struct
// layout, and no floating-point operation touches a value (NaN payloads, -0.0 and subnormals pass
// unchanged). Axes are the sensor's own (S, printed on the case); the kernel's compensation stage
// (sins/imu/compensation.hpp) takes them into body axes.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "sins/proto/crc16.hpp"

namespace sins::proto {

// The wire format is binary32; the codec needs float to be exactly that.
static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4U,
              "the IMU frame codec needs float to be IEEE-754 binary32");

inline constexpr std::size_t imu_frame_size = 32;
inline constexpr std::uint8_t imu_frame_sync0 = 0xA5U;
inline constexpr std::uint8_t imu_frame_sync1 = 0x5AU;
// The CRC covers bytes [0, imu_frame_crc_offset) and is stored at that offset.
inline constexpr std::size_t imu_frame_crc_offset = 30;

// One decoded frame, sensor axes (index 0, 1, 2 = X, Y, Z of the case).
struct ImuFrame {
  // Status bits (byte 3). Bits 4-7 are reserved: sent as 0, passed through by the decoder.
  static constexpr std::uint8_t status_gyro_saturated = 0x01U;   // a FOG output was clamped
  static constexpr std::uint8_t status_accel_saturated = 0x02U;  // an ACC output was clamped
  static constexpr std::uint8_t status_increments = 0x04U;       // 1: increments, 0: rates
  static constexpr std::uint8_t status_sensor_fault = 0x08U;     // the sensor reports a fault

  std::uint8_t sequence;             // frame counter, modulo 256
  std::uint8_t status;               // status_* bits
  float fog[3];                      // FOG_X, FOG_Y, FOG_Z: rad/s, or rad per sample
  float acc[3];                      // ACC_X, ACC_Y, ACC_Z: m/s^2, or m/s per sample
  std::int16_t temperature_centi_c;  // sensor temperature, 0.01 degC
};

// Result of decoding one frame.
enum class FrameCheck : std::uint8_t {
  ok,        // sync and CRC match; the frame was decoded
  bad_sync,  // bytes 0-1 are not 0xA5 0x5A
  bad_crc,   // sync matches, the CRC of bytes 0-29 differs from bytes 30-31
};

namespace detail {

// out[at], out[at+1] = the low and the high byte of v (little-endian).
constexpr void put_u16_le(std::uint8_t (&out)[imu_frame_size], std::size_t at, std::uint16_t v) {
  out[at] = static_cast<std::uint8_t>(v & 0xFFU);
  out[at + 1U] = static_cast<std::uint8_t>((static_cast<unsigned>(v) >> 8U) & 0xFFU);
}

// out[at..at+3] = the bytes of v, least significant first.
constexpr void put_u32_le(std::uint8_t (&out)[imu_frame_size], std::size_t at, std::uint32_t v) {
  for (std::size_t k = 0; k < 4U; ++k) {
    out[at + k] = static_cast<std::uint8_t>((v >> (8U * k)) & 0xFFU);
  }
}

// in[at] + 256 in[at+1].
[[nodiscard]] constexpr std::uint16_t get_u16_le(const std::uint8_t (&in)[imu_frame_size],
                                                 std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned>(in[at]) |
                                    (static_cast<unsigned>(in[at + 1U]) << 8U));
}

// sum over k of in[at+k] 256^k, k = 0..3.
[[nodiscard]] constexpr std::uint32_t get_u32_le(const std::uint8_t (&in)[imu_frame_size],
                                                 std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4U; ++k) {
    v |= static_cast<std::uint32_t>(in[at + k]) << (8U * k);
  }
  return v;
}

}  // namespace detail

// Frame bytes from a sample: sync, sequence, status, the six binary32 patterns and the int16
// temperature little-endian, then CRC-16/CCITT-FALSE of bytes 0-29 into bytes 30-31 (low byte
// first). All 32 bytes are written.
constexpr void encode_imu_frame(const ImuFrame& frame, std::uint8_t (&out)[imu_frame_size]) {
  out[0] = imu_frame_sync0;
  out[1] = imu_frame_sync1;
  out[2] = frame.sequence;
  out[3] = frame.status;
  for (std::size_t k = 0; k < 3U; ++k) {
    detail::put_u32_le(out, 4U + 4U * k, std::bit_cast<std::uint32_t>(frame.fog[k]));
    detail::put_u32_le(out, 16U + 4U * k, std::bit_cast<std::uint32_t>(frame.acc[k]));
  }
  detail::put_u16_le(out, 28U, std::bit_cast<std::uint16_t>(frame.temperature_centi_c));
  detail::put_u16_le(out, imu_frame_crc_offset, crc16_ccitt_false(out, imu_frame_crc_offset));
}

// Sample from frame bytes. Checks the sync bytes first (bad_sync), then the CRC of bytes 0-29
// against bytes 30-31 (bad_crc); `out` is written only when the result is ok. The reserved status
// bits are passed through as received. Constant work for an accepted frame.
[[nodiscard]] constexpr FrameCheck decode_imu_frame(const std::uint8_t (&in)[imu_frame_size],
                                                    ImuFrame& out) {
  if (in[0] != imu_frame_sync0 || in[1] != imu_frame_sync1) {
    return FrameCheck::bad_sync;
  }
  if (crc16_ccitt_false(in, imu_frame_crc_offset) != detail::get_u16_le(in, imu_frame_crc_offset)) {
    return FrameCheck::bad_crc;
  }
  out.sequence = in[2];
  out.status = in[3];
  for (std::size_t k = 0; k < 3U; ++k) {
    out.fog[k] = std::bit_cast<float>(detail::get_u32_le(in, 4U + 4U * k));
    out.acc[k] = std::bit_cast<float>(detail::get_u32_le(in, 16U + 4U * k));
  }
  out.temperature_centi_c = std::bit_cast<std::int16_t>(detail::get_u16_le(in, 28U));
  return FrameCheck::ok;
}

}  // namespace sins::proto
