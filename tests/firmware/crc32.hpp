// CRC-32/ISO-HDLC (the zlib and Ethernet CRC: polynomial 0x04C11DB7 reflected, initial value and
// final XOR all ones) of a step's navigation payload in the committed references. Check value:
// the CRC of the ASCII digits "123456789" is 0xCBF43926. Table built at compile time; no library.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace sins_test {

namespace detail {

constexpr std::array<std::uint32_t, 256> make_crc32_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::size_t i = 0; i < 256U; ++i) {
    auto c = static_cast<std::uint32_t>(i);
    for (int bit = 0; bit < 8; ++bit) {
      c = (c & 1U) != 0U ? (c >> 1U) ^ 0xEDB88320U : c >> 1U;
    }
    table[i] = c;
  }
  return table;
}

inline constexpr std::array<std::uint32_t, 256> kCrc32Table = make_crc32_table();

}  // namespace detail

[[nodiscard]] constexpr std::uint32_t crc32_iso_hdlc(const std::uint8_t* bytes, std::size_t n) {
  std::uint32_t state = 0xFFFFFFFFU;
  for (std::size_t i = 0; i < n; ++i) {
    state = detail::kCrc32Table[(state ^ bytes[i]) & 0xFFU] ^ (state >> 8U);
  }
  return ~state;
}

static_assert(
    [] {
      const std::uint8_t digits[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
      return crc32_iso_hdlc(digits, sizeof(digits));
    }() == 0xCBF43926U,
    "CRC-32/ISO-HDLC check value");

}  // namespace sins_test
