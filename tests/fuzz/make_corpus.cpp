// Writes the seed corpus of fuzz_imu_stream (tests/fuzz/corpus/): small IMU frame v1 streams
// (docs/imu-frame.md) that start the fuzzer on every path of the parser, the codec and the binary32
// conversion. The output is the same on every run and every host.
//
//   fuzz_imu_make_corpus DIR    writes DIR/<name>.bin for every seed below
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "sins/proto/crc16.hpp"
#include "sins/proto/imu_frame.hpp"

namespace {

using sins::proto::encode_imu_frame;
using sins::proto::imu_frame_crc_offset;
using sins::proto::imu_frame_size;
using sins::proto::ImuFrame;

using Bytes = std::vector<std::uint8_t>;

// splitmix64: the same sequence everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15U;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9U;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBU;
    return z ^ (z >> 31U);
  }
  std::uint8_t byte() { return static_cast<std::uint8_t>(next() & 0xFFU); }
  std::uint32_t word() { return static_cast<std::uint32_t>(next() & 0xFFFFFFFFU); }

 private:
  std::uint64_t state_;
};

float from_bits(std::uint32_t bits) {
  return std::bit_cast<float>(bits);
}

// A sensor at rest, level: ACC_X reads +g, the gyros the Earth rate components.
ImuFrame rest_frame(std::uint8_t sequence, std::uint8_t status = 0U) {
  ImuFrame f{};
  f.sequence = sequence;
  f.status = status;
  f.fog[0] = 5.2e-5F;
  f.fog[1] = -1.3e-6F;
  f.fog[2] = 4.9e-5F;
  f.acc[0] = 9.80665F;
  f.acc[1] = -0.0123F;
  f.acc[2] = 0.0456F;
  f.temperature_centi_c = 2345;
  return f;
}

// The same sensor in increment mode at 1 kHz: radians and m/s per sample.
ImuFrame increment_frame(std::uint8_t sequence) {
  ImuFrame f = rest_frame(sequence, ImuFrame::status_increments);
  for (std::size_t k = 0; k < 3U; ++k) {
    f.fog[k] *= 1e-3F;
    f.acc[k] *= 1e-3F;
  }
  return f;
}

ImuFrame random_frame(Rng& rng, std::uint8_t sequence) {
  ImuFrame f{};
  f.sequence = sequence;
  f.status = static_cast<std::uint8_t>(rng.byte() & 0x0FU);
  for (std::size_t k = 0; k < 3U; ++k) {
    f.fog[k] = from_bits(rng.word());
    f.acc[k] = from_bits(rng.word());
  }
  f.temperature_centi_c = static_cast<std::int16_t>(static_cast<std::uint16_t>(rng.word()));
  return f;
}

Bytes encode(const ImuFrame& f) {
  std::uint8_t out[imu_frame_size];
  encode_imu_frame(f, out);
  return Bytes(std::begin(out), std::end(out));
}

void append(Bytes& to, const Bytes& from, std::size_t count = static_cast<std::size_t>(-1)) {
  const std::size_t n = count < from.size() ? count : from.size();
  to.insert(to.end(), from.begin(), from.begin() + static_cast<std::ptrdiff_t>(n));
}

void append_frame(Bytes& to, const ImuFrame& f) {
  append(to, encode(f));
}

void append_garbage(Bytes& to, Rng& rng, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    to.push_back(rng.byte());
  }
}

// Frames carrying the given binary32 patterns, six per frame (the last one padded with zeros).
Bytes value_frames(const std::vector<std::uint32_t>& patterns, std::uint8_t status) {
  Bytes out;
  std::uint8_t sequence = 0;
  for (std::size_t i = 0; i < patterns.size(); i += 6U) {
    ImuFrame f{};
    f.sequence = sequence++;
    f.status = status;
    for (std::size_t k = 0; k < 6U; ++k) {
      const std::uint32_t bits = i + k < patterns.size() ? patterns[i + k] : 0U;
      (k < 3U ? f.fog[k] : f.acc[k - 3U]) = from_bits(bits);
    }
    f.temperature_centi_c = static_cast<std::int16_t>(-4000 + 37 * static_cast<int>(i));
    append_frame(out, f);
  }
  return out;
}

// The binary32 pattern of (-1)^negative * 2^exponent, for a normal power of two.
std::uint32_t pow2_bits(int exponent, bool negative = false) {
  const auto field = static_cast<std::uint32_t>(exponent + 127);
  return (negative ? 0x80000000U : 0U) | (field << 23U);
}

struct Seed {
  std::string name;
  Bytes bytes;
};

std::vector<Seed> make_seeds() {
  std::vector<Seed> seeds;
  Rng rng(0x5EED1A5A5AULL);

  {  // Back-to-back frames in rate mode.
    Bytes s;
    for (std::uint8_t q = 0; q < 6U; ++q) {
      append_frame(s, rest_frame(q));
    }
    seeds.push_back({"clean_rates", s});
  }
  {  // Increment mode, the sequence counter wrapping from 255 to 0.
    Bytes s;
    for (unsigned q = 252; q < 260U; ++q) {
      append_frame(s, increment_frame(static_cast<std::uint8_t>(q & 0xFFU)));
    }
    seeds.push_back({"clean_increments_wrap", s});
  }
  {  // One frame, exactly 32 bytes; and the same frame without its last byte.
    const Bytes f = encode(rest_frame(7U, ImuFrame::status_sensor_fault));
    seeds.push_back({"one_frame", f});
    Bytes s;
    append(s, f, imu_frame_size - 1U);
    seeds.push_back({"short", s});
  }
  {  // A payload bit flipped, a CRC byte flipped, a sync byte flipped, between good frames.
    Bytes s;
    for (std::uint8_t q = 0; q < 6U; ++q) {
      Bytes f = encode(rest_frame(q));
      if (q == 1U) {
        f[9] ^= 0x10U;
      } else if (q == 2U) {
        f[imu_frame_crc_offset + 1U] ^= 0x01U;
      } else if (q == 3U) {
        f[0] ^= 0x01U;
      }
      append(s, f);
    }
    seeds.push_back({"corrupted", s});
  }
  {  // Garbage with sync pairs, a false sync right before a frame, A5 A5 5A, frames in between.
    Bytes s;
    append_garbage(s, rng, 7U);
    s.insert(s.end(), {0xA5U, 0x5AU, 0x01U, 0xA5U, 0x5AU, 0xA5U});
    append_garbage(s, rng, 9U);
    append_frame(s, rest_frame(40U));
    s.insert(s.end(), {0xA5U, 0x5AU});
    append_frame(s, rest_frame(41U));
    s.insert(s.end(), {0xA5U, 0xA5U});
    append_frame(s, rest_frame(42U));
    append_garbage(s, rng, 13U);
    s.insert(s.end(), {0x5AU, 0xA5U, 0x5AU, 0x5AU});
    append_frame(s, rest_frame(43U));
    append_frame(s, rest_frame(44U));
    seeds.push_back({"garbage_sync", s});
  }
  {  // Truncated frames: 20 bytes, the sync byte alone, and 31 bytes at the end of the stream.
    Bytes s;
    append_frame(s, rest_frame(0U));
    append(s, encode(rest_frame(1U)), 20U);
    append_frame(s, rest_frame(2U));
    append(s, encode(rest_frame(3U)), 1U);
    append_frame(s, rest_frame(4U));
    append(s, encode(rest_frame(5U)), imu_frame_size - 1U);
    seeds.push_back({"truncated", s});
  }
  {  // Sequence gaps: one lost, a repeat (255 lost), a jump, a step back, the wrap.
    Bytes s;
    for (const unsigned q : {10U, 11U, 13U, 13U, 200U, 199U, 255U, 0U}) {
      append_frame(s, rest_frame(static_cast<std::uint8_t>(q)));
    }
    seeds.push_back({"sequence_gaps", s});
  }
  {  // NaN, infinity, zeros, subnormals, the ends of the q64 ranges, ties and the LSBs.
    std::vector<std::uint32_t> p;
    // NaN: quiet, negative quiet, signalling, the largest signalling, a payload, all ones.
    p.insert(p.end(), {0x7FC00000U, 0xFFC00000U, 0x7F800001U, 0x7FBFFFFFU, 0x7FC0DEADU});
    p.insert(p.end(), {0xFFFFFFFFU});
    // Infinities, zeros, the smallest and largest subnormals, the smallest normal, FLT_MAX.
    p.insert(p.end(), {0x7F800000U, 0xFF800000U, 0x00000000U, 0x80000000U});
    p.insert(p.end(), {0x00000001U, 0x80000001U, 0x007FFFFFU, 0x807FFFFFU});
    p.insert(p.end(), {0x00800000U, 0x80800000U, 0x7F7FFFFFU, 0xFF7FFFFFU});
    // The ends of rate (2^8), accel and vel (2^11), angle (2^3): +-2^k and the next value inward.
    for (const int k : {8, 11, 3}) {
      p.insert(p.end(), {pow2_bits(k), pow2_bits(k, true), pow2_bits(k) - 1U});
      p.insert(p.end(), {pow2_bits(k, true) - 1U});
    }
    // For each format: 1 LSB; the ties 0.5, 1.5 and 2.5 LSB (to even: 0, 2, 2); -0.75 LSB (-1).
    for (const int f : {55, 52, 60}) {
      p.insert(p.end(), {pow2_bits(-f), pow2_bits(-f - 1), pow2_bits(-f) + 0x00400000U});
      p.insert(p.end(), {pow2_bits(1 - f) + 0x00200000U, pow2_bits(-f - 1, true) + 0x00400000U});
    }
    // 1 + 2^-23, the "exact from" values, and values beyond every format.
    p.insert(p.end(), {pow2_bits(0) + 1U, pow2_bits(-32), pow2_bits(-37), pow2_bits(-29)});
    p.insert(p.end(), {pow2_bits(62), pow2_bits(63), pow2_bits(64)});
    seeds.push_back({"special_values", value_frames(p, 0U)});
  }
  {  // Sync pairs inside the payload and in the sequence/status bytes.
    Bytes s;
    for (std::uint8_t q = 0; q < 4U; ++q) {
      ImuFrame f = rest_frame(q == 2U ? 0xA5U : q, q == 2U ? 0x5AU : 0U);
      f.fog[1] = from_bits(0x5AA55AA5U);
      f.acc[2] = from_bits(0xA55AA55AU);
      f.temperature_centi_c = static_cast<std::int16_t>(0x5AA5);
      append_frame(s, f);
    }
    seeds.push_back({"payload_syncs", s});
  }
  {  // Random bit patterns in every field.
    Bytes s;
    for (std::uint8_t q = 0; q < 12U; ++q) {
      append_frame(s, random_frame(rng, q));
    }
    seeds.push_back({"random_frames", s});
  }
  {  // Silence, line noise (all ones), runs of A5, and frames after each.
    Bytes s(64U, 0x00U);
    append_frame(s, rest_frame(0U));
    s.insert(s.end(), 48U, 0xFFU);
    append_frame(s, rest_frame(1U));
    s.insert(s.end(), 40U, 0xA5U);
    append_frame(s, rest_frame(2U));
    seeds.push_back({"silence_noise", s});
  }
  {  // A false frame: garbage that starts with the sync and happens to carry the right CRC, over
     // the first 22 bytes of a real frame, which it hides. The frames after it are found.
    const Bytes real = encode(rest_frame(20U));
    Bytes s = {0xA5U, 0x5AU};
    append_garbage(s, rng, 8U);
    append(s, real);  // the false window is s[0..32): its CRC bytes are real[20..22)
    const auto want = static_cast<std::uint16_t>(static_cast<unsigned>(s[imu_frame_crc_offset]) |
                                                 (static_cast<unsigned>(s[31]) << 8U));
    for (unsigned v = 0; v < 0x10000U; ++v) {
      s[8] = static_cast<std::uint8_t>(v & 0xFFU);
      s[9] = static_cast<std::uint8_t>(v >> 8U);
      if (sins::proto::crc16_ccitt_false_bitwise(s.data(), imu_frame_crc_offset) == want) {
        break;
      }
    }
    append_frame(s, rest_frame(21U));
    append_frame(s, rest_frame(22U));
    seeds.push_back({"false_frame", s});
  }
  return seeds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argc > 0 ? argv[0] : "fuzz_imu_make_corpus");
    return 2;
  }
  const std::string dir = argv[1];
  for (const Seed& seed : make_seeds()) {
    const std::string path = dir + "/" + seed.name + ".bin";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(seed.bytes.data()),
              static_cast<std::streamsize>(seed.bytes.size()));
    out.close();
    if (!out) {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
      return 1;
    }
    std::printf("%s: %zu bytes\n", path.c_str(), seed.bytes.size());
  }
  return 0;
}
