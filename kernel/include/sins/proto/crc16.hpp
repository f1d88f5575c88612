// CRC-16/CCITT-FALSE, the check word of the IMU frame (docs/imu-frame.md).
//
// Parameters (the Rocksoft model): width 16, polynomial 0x1021 (x^16 + x^12 + x^5 + 1), initial
// value 0xFFFF, input and output not reflected (bytes enter most significant bit first), final
// XOR 0x0000. Check value: the CRC of the nine ASCII bytes "123456789" is 0x29B1.
//
// Three forms give the same bits:
//   crc16_ccitt_false_bitwise  8 shift/XOR steps per byte, no table;
//   crc16_ccitt_false_update   one lookup in a 256-entry table per byte (512 bytes of read-only
//                              data, computed at compile time from the bitwise form);
//   crc16_ccitt_false          four bytes per step, read as one little-endian word, with four
//                              lookups in four byte-swapped tables (2 KiB; "slicing by four"),
//                              and the bytes that do not fill a word one lookup each.
// docs/imu-frame.md gives the instruction counts of the forms on the Cortex-M4F.
//
// crc16_ccitt_false_slide keeps the CRC of the last n bytes of a stream (a sliding window) with one
// step per byte: the byte entering the window is shifted in, the byte leaving it is cancelled by a
// second 256-entry table that depends on n (make_crc16_ccitt_false_window_table).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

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

// Four stream bytes p[0..3] as the little-endian word p[0] | p[1] << 8 | p[2] << 16 | p[3] << 24,
// on any host byte order. A little-endian target reads it with one (possibly unaligned) load.
[[nodiscard]] constexpr std::uint32_t load_le32(const std::uint8_t* p) {
  if constexpr (std::endian::native == std::endian::little) {
    if (!std::is_constant_evaluated()) {
      std::uint32_t w = 0;
      __builtin_memcpy(&w, p, sizeof w);
      return w;
    }
  }
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8U) |
         (static_cast<std::uint32_t>(p[2]) << 16U) | (static_cast<std::uint32_t>(p[3]) << 24U);
}

// The word w as the four stream bytes p[0..3], least significant first (the inverse of
// load_le32), on any host byte order.
constexpr void store_le32(std::uint8_t* p, std::uint32_t w) {
  if constexpr (std::endian::native == std::endian::little) {
    if (!std::is_constant_evaluated()) {
      __builtin_memcpy(p, &w, sizeof w);
      return;
    }
  }
  for (unsigned k = 0; k < 4U; ++k) {
    p[k] = static_cast<std::uint8_t>((w >> (8U * k)) & 0xFFU);
  }
}

// Slicing by four. Let T_k[b] be the register after the byte b and then k zero bytes have gone
// through a zero register (T_0 is crc16_ccitt_false_table). A register c and the stream bytes m0
// m1 m2 m3 give the same register as the bytes m0 ^ (c >> 8), m1 ^ (c & 0xFF), m2, m3 through a
// zero register (the 16-bit register is XORed onto the first two message bytes), and, by
// linearity, that is the XOR of each byte's own contribution:
//   c <- T_3[m0 ^ (c >> 8)] ^ T_2[m1 ^ (c & 0xFF)] ^ T_1[m2] ^ T_0[m3].
// The register is kept byte-swapped, s = (c >> 8) | ((c & 0xFF) << 8), and so are the tables,
// S_k[b] = swap(T_k[b]): with the four bytes read as the little-endian word
// w = m0 | m1 << 8 | m2 << 16 | m3 << 24, the step is
//   s <- S_3[(w ^ s) & 0xFF] ^ S_2[((w ^ s) >> 8) & 0xFF] ^ S_1[(w >> 16) & 0xFF] ^ S_0[w >> 24],
// and one byte b is c <- (c << 8) ^ T_0[(c >> 8) ^ b], i.e. s <- (s >> 8) ^ S_0[(s ^ b) & 0xFF].
struct Crc16SwappedTable {
  std::uint16_t entry[256];
};

[[nodiscard]] constexpr std::uint32_t crc16_swap(std::uint32_t c) {
  return ((c >> 8U) & 0xFFU) | ((c & 0xFFU) << 8U);
}

// S_k, k = 0..3.
[[nodiscard]] constexpr Crc16SwappedTable make_crc16_ccitt_false_swapped_table(std::size_t k) {
  Crc16SwappedTable t{};
  for (std::size_t b = 0; b < 256U; ++b) {
    std::uint16_t crc = crc16_ccitt_false_table.entry[b];
    for (std::size_t i = 0; i < k; ++i) {
      crc = crc16_ccitt_false_update(crc, 0U);
    }
    t.entry[b] = static_cast<std::uint16_t>(crc16_swap(crc));
  }
  return t;
}

inline constexpr Crc16SwappedTable crc16_ccitt_false_swapped0 =
    make_crc16_ccitt_false_swapped_table(0U);
inline constexpr Crc16SwappedTable crc16_ccitt_false_swapped1 =
    make_crc16_ccitt_false_swapped_table(1U);
inline constexpr Crc16SwappedTable crc16_ccitt_false_swapped2 =
    make_crc16_ccitt_false_swapped_table(2U);
inline constexpr Crc16SwappedTable crc16_ccitt_false_swapped3 =
    make_crc16_ccitt_false_swapped_table(3U);

// The byte-swapped register of the initial value (0xFFFF is its own swap).
inline constexpr std::uint32_t crc16_ccitt_false_swapped_init = crc16_ccitt_false_init;

// Four stream bytes, the little-endian word w, into the byte-swapped register s (16 bits).
[[nodiscard]] constexpr std::uint32_t crc16_ccitt_false_swapped_word(std::uint32_t s,
                                                                     std::uint32_t w) {
  const std::uint32_t x = w ^ s;
  return static_cast<std::uint32_t>(crc16_ccitt_false_swapped3.entry[x & 0xFFU] ^
                                    crc16_ccitt_false_swapped2.entry[(x >> 8U) & 0xFFU]) ^
         static_cast<std::uint32_t>(crc16_ccitt_false_swapped1.entry[(x >> 16U) & 0xFFU] ^
                                    crc16_ccitt_false_swapped0.entry[x >> 24U]);
}

// One stream byte into the byte-swapped register s (16 bits).
[[nodiscard]] constexpr std::uint32_t crc16_ccitt_false_swapped_byte(std::uint32_t s,
                                                                     std::uint8_t byte) {
  return (s >> 8U) ^ crc16_ccitt_false_swapped0.entry[(s ^ byte) & 0xFFU];
}

// CRC-16/CCITT-FALSE of data[0..n): register 0xFFFF, no final XOR. Whole words by slicing by four
// (one load_le32 each), the rest byte by byte, on the byte-swapped register.
[[nodiscard]] constexpr std::uint16_t crc16_ccitt_false(const std::uint8_t* data, std::size_t n) {
  std::uint32_t s = crc16_ccitt_false_swapped_init;
  std::size_t i = 0;
  for (; i + 4U <= n; i += 4U) {
    s = crc16_ccitt_false_swapped_word(s, load_le32(data + i));
  }
  for (; i < n; ++i) {
    s = crc16_ccitt_false_swapped_byte(s, data[i]);
  }
  return static_cast<std::uint16_t>(crc16_swap(s));
}

// CRC-16/CCITT-FALSE of n zero bytes.
[[nodiscard]] constexpr std::uint16_t crc16_ccitt_false_of_zeros(std::size_t n) {
  std::uint16_t crc = crc16_ccitt_false_init;
  for (std::size_t i = 0; i < n; ++i) {
    crc = crc16_ccitt_false_update(crc, 0U);
  }
  return crc;
}

// Sliding window of n bytes. Write the register step as crc <- Z(crc) XOR E(byte), with Z the step
// of a zero byte and E(b) the step of b from a zero register; both are linear over GF(2). The CRC
// of the window m_1..m_n is then
//   R = Z^n(0xFFFF) XOR sum_j Z^(n-j)(E(m_j)).
// Shifting m_(n+1) in gives Z(R) XOR E(m_(n+1)), which still holds m_1 as Z^n(E(m_1)) and the
// initial value as Z^(n+1)(0xFFFF) instead of Z^n(0xFFFF). Both are cancelled by one XOR:
//   R' = crc16_ccitt_false_update(R, m_(n+1)) XOR table[m_1],
//   table[b] = Z^n(E(b)) XOR Z^(n+1)(0xFFFF) XOR Z^n(0xFFFF)
//            = CRC(b followed by n zero bytes) XOR CRC(n zero bytes).
// A stream is taken to be preceded by zero bytes, so the window starts as CRC(n zero bytes).
[[nodiscard]] constexpr Crc16Table make_crc16_ccitt_false_window_table(std::size_t window_bytes) {
  const std::uint16_t zeros = crc16_ccitt_false_of_zeros(window_bytes);
  Crc16Table t{};
  for (std::size_t b = 0; b < 256U; ++b) {
    std::uint16_t crc =
        crc16_ccitt_false_update(crc16_ccitt_false_init, static_cast<std::uint8_t>(b));
    for (std::size_t i = 0; i < window_bytes; ++i) {
      crc = crc16_ccitt_false_update(crc, 0U);
    }
    t.entry[b] = static_cast<std::uint16_t>(crc ^ zeros);
  }
  return t;
}

// The CRC of a window after one byte enters it and its oldest byte leaves it. `window_table` is
// make_crc16_ccitt_false_window_table(n) for the window length n. Two lookups, no loop.
[[nodiscard]] constexpr std::uint16_t crc16_ccitt_false_slide(std::uint16_t crc,
                                                              std::uint8_t entering,
                                                              std::uint8_t leaving,
                                                              const Crc16Table& window_table) {
  return static_cast<std::uint16_t>(crc16_ccitt_false_update(crc, entering) ^
                                    window_table.entry[leaving]);
}

}  // namespace sins::proto
