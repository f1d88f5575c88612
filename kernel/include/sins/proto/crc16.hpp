// CRC-16/CCITT-FALSE, the check word of the IMU frame (docs/imu-frame.md).
//
// Parameters (the Rocksoft model): width 16, polynomial 0x1021 (x^16 + x^12 + x^5 + 1), initial
// value 0xFFFF, input and output not reflected (bytes enter most significant bit first), final
// XOR 0x0000. Check value: the CRC of the nine ASCII bytes "123456789" is 0x29B1.
//
// Two forms give the same bits:
//   crc16_ccitt_false_bitwise  8 shift/XOR steps per byte, no table;
//   crc16_ccitt_false          one lookup in a 256-entry table per byte. The table (512 bytes of
//                              read-only data) is computed at compile time from the bitwise form.
// docs/imu-frame.md gives the instruction counts of both on the Cortex-M4F.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sins::proto {

// Initial register value of CRC-16/CCITT-FALSE.
inline constexpr std::uint16_t crc16_ccitt_false_init = 0xFFFFU;

// One byte into the CRC register, bit by bit (non-reflected, MSB first):
//   crc <- crc XOR (byte << 8); then 8 times: crc <- (crc << 1) XOR (0x1021 if the bit shifted out
//   was 1), all modulo 2^16. This is polynomial division of the message by 0x11021 over GF(2).
[[nodiscard]] constexpr std::uint16_t crc16_ccitt_false_update_bitwise(std::uint16_t crc,
                                                                       std::uint8_t byte) {
  std::uint32_t r = static_cast<std::uint32_t>(crc) ^ (static_cast<std::uint32_t>(byte) << 8U);
  for (int bit = 0; bit < 8; ++bit) {
    // 0x1021 when bit 15 is set, 0 otherwise, without a branch.
    const std::uint32_t feedback = 0x1021U & (0U - ((r >> 15U) & 1U));
    r = ((r << 1U) ^ feedback) & 0xFFFFU;
  }
  return static_cast<std::uint16_t>(r);
}

// CRC-16/CCITT-FALSE of data[0..n), table-free: 8 steps of crc16_ccitt_false_update_bitwise per
// byte. The reference form; crc16_ccitt_false below gives the same value with one lookup per byte.
[[nodiscard]] constexpr std::uint16_t crc16_ccitt_false_bitwise(const std::uint8_t* data,
                                                                std::size_t n) {
  std::uint16_t crc = crc16_ccitt_false_init;
  for (std::size_t i = 0; i < n; ++i) {
    crc = crc16_ccitt_false_update_bitwise(crc, data[i]);
  }
  return crc;
}

// The 256-entry table: entry b is the register after shifting the byte b through a zero register,
//   table[b] = crc16_ccitt_false_update_bitwise(0, b).
// Because the CRC is linear over GF(2), one byte then updates the register as
//   crc <- (crc << 8) XOR table[(crc >> 8) XOR byte]            (mod 2^16).
struct Crc16Table {
  std::uint16_t entry[256];
};

[[nodiscard]] constexpr Crc16Table make_crc16_ccitt_false_table() {
  Crc16Table t{};
  for (std::size_t b = 0; b < 256U; ++b) {
    t.entry[b] = crc16_ccitt_false_update_bitwise(0U, static_cast<std::uint8_t>(b));
  }
  return t;
}

inline constexpr Crc16Table crc16_ccitt_false_table = make_crc16_ccitt_false_table();

// One byte into the CRC register by table lookup (the identity above).
[[nodiscard]] constexpr std::uint16_t crc16_ccitt_false_update(std::uint16_t crc,
                                                               std::uint8_t byte) {
  const std::size_t index = static_cast<std::size_t>((static_cast<unsigned>(crc) >> 8U) ^ byte);
  const unsigned shifted = (static_cast<unsigned>(crc) << 8U) & 0xFFFFU;
  return static_cast<std::uint16_t>(shifted ^ crc16_ccitt_false_table.entry[index]);
}

// CRC-16/CCITT-FALSE of data[0..n): register 0xFFFF, one table step per byte, no final XOR.
[[nodiscard]] constexpr std::uint16_t crc16_ccitt_false(const std::uint8_t* data, std::size_t n) {
  std::uint16_t crc = crc16_ccitt_false_init;
  for (std::size_t i = 0; i < n; ++i) {
    crc = crc16_ccitt_false_update(crc, data[i]);
  }
  return crc;
}

}  // namespace sins::proto
