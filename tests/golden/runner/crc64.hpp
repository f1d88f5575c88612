// CRC-64/XZ (ECMA-182 polynomial, reflected, initial value and final XOR all ones), the checksum
// of the golden output streams. Check value: CRC of the ASCII digits "123456789" is
// 0x995DC9BBDF1939FA. Table-driven, the table built at compile time; no library, so the same code
// runs on the host, under qemu-user and on the Cortex-M4.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace sins::golden {

namespace detail {

inline constexpr std::uint64_t kCrc64ReflectedPolynomial = 0xC96C5795D7870F42ULL;

constexpr std::array<std::uint64_t, 256> make_crc64_table() {
  std::array<std::uint64_t, 256> table{};
  for (std::size_t i = 0; i < 256U; ++i) {
    auto c = static_cast<std::uint64_t>(i);
    for (int bit = 0; bit < 8; ++bit) {
      c = (c & 1U) != 0U ? (c >> 1U) ^ kCrc64ReflectedPolynomial : c >> 1U;
    }
    table[i] = c;
  }
  return table;
}

inline constexpr std::array<std::uint64_t, 256> kCrc64Table = make_crc64_table();

}  // namespace detail

class Crc64 {
 public:
  constexpr void update(const std::uint8_t* bytes, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      state_ = detail::kCrc64Table[(state_ ^ bytes[i]) & 0xFFU] ^ (state_ >> 8U);
    }
  }

  [[nodiscard]] constexpr std::uint64_t value() const { return ~state_; }

 private:
  std::uint64_t state_ = ~std::uint64_t{0};
};

[[nodiscard]] constexpr std::uint64_t crc64_xz(const std::uint8_t* bytes, std::size_t n) {
  Crc64 crc;
  crc.update(bytes, n);
  return crc.value();
}

// The check value of the CRC-64/XZ catalogue entry.
static_assert(
    [] {
      const std::uint8_t digits[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
      return crc64_xz(digits, sizeof(digits));
    }() == 0x995DC9BBDF1939FAULL,
    "CRC-64/XZ check value");

}  // namespace sins::golden
