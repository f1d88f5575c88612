// Navigation output frame v1: the solution of one cycle, 64 bytes (docs/nav-frame.md).
//
//   bytes  0-1   sync 0xA5 0x4E
//   bytes  2-3   output counter, uint16, modulo 65536 (one per cycle)
//   bytes  4-5   status bits (NavFrame::status_*), uint16
//   byte   6     sequence counter of the newest IMU frame used
//   byte   7     IMU samples the navigation stepped over in this cycle (arrived or held)
//   bytes  8-31  latitude, longitude (rad) and ellipsoidal height (m), binary64
//   bytes 32-59  V east, north, up (m/s), heading, pitch, roll, wander angle (rad), binary32
//   bytes 60-61  reserved, 0
//   bytes 62-63  CRC-16/CCITT-FALSE of bytes 0-61
// Every multi-byte field is little-endian.
//
// The values are converted from each preset's scalars bit-exactly: float and double by the IEEE
// conversions, fixed point by integer arithmetic only (fixed_to_binary64_bits and
// fixed_to_binary32_bits in sins/scalar/ieee_bits.hpp, rounded to nearest even), so that the
// frame's bytes are the same on every target for the same solution.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "sins/proto/crc16.hpp"
#include "sins/scalar/ieee_bits.hpp"

namespace sins::proto {

inline constexpr std::size_t nav_frame_size = 64;
inline constexpr std::uint8_t nav_frame_sync0 = 0xA5U;
inline constexpr std::uint8_t nav_frame_sync1 = 0x4EU;
inline constexpr std::size_t nav_frame_crc_offset = 62;

// One navigation output, as carried by the frame.
struct NavFrame {
  // Status bits (bytes 4-5).
  static constexpr std::uint16_t status_fixed_overflow = 0x0001U;   // a fixed-point value saturated
  static constexpr std::uint16_t status_gyro_saturated = 0x0002U;   // an IMU frame said so
  static constexpr std::uint16_t status_accel_saturated = 0x0004U;  // an IMU frame said so
  static constexpr std::uint16_t status_sensor_fault = 0x0008U;     // an IMU frame said so
  static constexpr std::uint16_t status_sample_held = 0x0010U;      // a lost sample was replaced
  static constexpr std::uint16_t status_value_fault = 0x0020U;      // NaN, inf or out of range
  static constexpr std::uint16_t status_spike_removed = 0x0040U;    // the outlier filter acted
  static constexpr std::uint16_t status_no_new_sample = 0x0080U;    // nothing arrived this cycle
  static constexpr std::uint16_t status_link_errors = 0x0100U;      // CRC errors or resyncs

  std::uint16_t counter;
  std::uint16_t status;
  std::uint8_t imu_sequence;
  std::uint8_t samples;
  double lat_rad;
  double lon_rad;
  double h_m;
  float v_east_mps;
  float v_north_mps;
  float v_up_mps;
  float heading_rad;
  float pitch_rad;
  float roll_rad;
  float wander_rad;
};

namespace detail {

[[nodiscard]] constexpr std::uint64_t get_le(const std::uint8_t (&in)[nav_frame_size],
                                             std::size_t at, std::size_t bytes) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < bytes; ++k) {
    v |= static_cast<std::uint64_t>(in[at + k]) << (8U * k);
  }
  return v;
}

}  // namespace detail

// The scalar-to-IEEE conversions of the frame's fields (sins/scalar/ieee_bits.hpp), by their
// names in this namespace too.
using sins::binary32_bits_of;
using sins::binary64_bits_of;
using sins::fixed_to_binary32_bits;
using sins::fixed_to_binary64_bits;

// The 64 frame bytes, CRC included. All bytes are written. The frame goes out as 16 little-endian
// words (bytes 4k to 4k + 3 in word k): each is stored with store_le32 (the bytes of the layout
// above on any host byte order) and enters the CRC as it is, four bytes per step
// (crc16_ccitt_false_swapped_word).
constexpr void encode_nav_frame(const NavFrame& f, std::uint8_t (&out)[nav_frame_size]) {
  std::uint32_t s = crc16_ccitt_false_swapped_init;
  std::size_t at = 0;
  const auto put = [&](std::uint32_t word) {
    store_le32(&out[at], word);
    s = crc16_ccitt_false_swapped_word(s, word);
    at += 4U;
  };
  put(static_cast<std::uint32_t>(nav_frame_sync0) |
      (static_cast<std::uint32_t>(nav_frame_sync1) << 8U) |
      (static_cast<std::uint32_t>(f.counter) << 16U));
  put(static_cast<std::uint32_t>(f.status) | (static_cast<std::uint32_t>(f.imu_sequence) << 16U) |
      (static_cast<std::uint32_t>(f.samples) << 24U));
  const double doubles[3] = {f.lat_rad, f.lon_rad, f.h_m};
  for (const double x : doubles) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    put(static_cast<std::uint32_t>(bits & 0xFFFFFFFFU));
    put(static_cast<std::uint32_t>(bits >> 32U));
  }
  const float singles[7] = {f.v_east_mps, f.v_north_mps, f.v_up_mps,  f.heading_rad,
                            f.pitch_rad,  f.roll_rad,    f.wander_rad};
  for (const float x : singles) {
    put(std::bit_cast<std::uint32_t>(x));
  }
  // The reserved bytes 60-61 (zero) end the CRC's bytes; the CRC goes into 62-63.
  static_assert(nav_frame_crc_offset == 62U, "the CRC is the last half word");
  s = crc16_ccitt_false_swapped_byte(crc16_ccitt_false_swapped_byte(s, 0U), 0U);
  store_le32(&out[60], crc16_swap(s) << 16U);
}

// Frame bytes back to values; false (and `out` untouched) on a wrong sync or CRC.
[[nodiscard]] constexpr bool decode_nav_frame(const std::uint8_t (&in)[nav_frame_size],
                                              NavFrame& out) {
  if (in[0] != nav_frame_sync0 || in[1] != nav_frame_sync1 ||
      crc16_ccitt_false(in, nav_frame_crc_offset) !=
          static_cast<std::uint16_t>(detail::get_le(in, nav_frame_crc_offset, 2U))) {
    return false;
  }
  out.counter = static_cast<std::uint16_t>(detail::get_le(in, 2U, 2U));
  out.status = static_cast<std::uint16_t>(detail::get_le(in, 4U, 2U));
  out.imu_sequence = in[6];
  out.samples = in[7];
  out.lat_rad = std::bit_cast<double>(detail::get_le(in, 8U, 8U));
  out.lon_rad = std::bit_cast<double>(detail::get_le(in, 16U, 8U));
  out.h_m = std::bit_cast<double>(detail::get_le(in, 24U, 8U));
  float* singles[7] = {&out.v_east_mps, &out.v_north_mps, &out.v_up_mps,  &out.heading_rad,
                       &out.pitch_rad,  &out.roll_rad,    &out.wander_rad};
  for (std::size_t k = 0; k < 7U; ++k) {
    *singles[k] =
        std::bit_cast<float>(static_cast<std::uint32_t>(detail::get_le(in, 32U + 4U * k, 4U)));
  }
  return true;
}

}  // namespace sins::proto
