// libFuzzer target for IMU frame v1 (docs/imu-frame.md): the streaming parser
// (sins/proto/imu_parser.hpp), the frame codec (sins/proto/imu_frame.hpp) and the conversion of the
// binary32 fields into the presets' scalars (sins/proto/binary32.hpp).
//
// The input is a byte stream as it arrives on the line. It is checked twice: as it is, and as a
// copy in which every sync pair that starts a 32-byte window (left to right, the windows not
// overlapping) is followed by the correct CRC in bytes 30-31, so that arbitrary payloads, sequence
// jumps and frames next to garbage reach the accepting paths. For each stream:
//   - a reference model decodes the 32-byte window that ends at every byte with decode_imu_frame
//     and applies the rules of "Streaming parser" (which windows are checked, the counters, the
//     lock). After every byte, push(byte) must agree with it: the return value, the frame bit for
//     bit, every counter and locked(); a push that returns false leaves `out` untouched;
//   - the batch push, in chunks whose lengths come from the input (empty chunks included), gives
//     the same frames, the same count per chunk and the same counters at every chunk boundary;
//     after reset() the parser is as new and gives the same result again;
//   - counters are consistent: good_frames is the number of frames returned, and every byte is in
//     an accepted frame, counted as dropped, or among the last 32 bytes;
//   - every 32-byte window is classified by decode_imu_frame as the sync and a table-free CRC say;
//     every window that decodes re-encodes to its own 32 bytes, which decode to the same bits, and
//     was accepted by the parser or overlaps a frame the parser accepted;
//   - the six binary32 fields of every decoded window, and the 32-bit word at every byte offset of
//     the input, convert into float, double and the q64 families (PresetQ64::rate, accel, angle,
//     vel), with and without a limit, with the faults and values of "Values into the presets".
// A violated invariant prints the failed check and aborts.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "sins/nav/preset.hpp"
#include "sins/proto/binary32.hpp"
#include "sins/proto/crc16.hpp"
#include "sins/proto/imu_frame.hpp"
#include "sins/proto/imu_parser.hpp"
#include "sins/scalar/fixed.hpp"

namespace {

[[noreturn]] void fuzz_fail(const char* check, int line) {
  std::fprintf(stderr, "fuzz_imu_stream.cpp:%d: invariant violated: %s\n", line, check);
  std::abort();
}

#define SINS_FUZZ_CHECK(cond)     \
  do {                            \
    if (!(cond)) {                \
      fuzz_fail(#cond, __LINE__); \
    }                             \
  } while (false)

using sins::proto::Binary32Fault;
using sins::proto::decode_imu_frame;
using sins::proto::encode_imu_frame;
using sins::proto::FrameCheck;
using sins::proto::from_binary32_bits;
using sins::proto::imu_frame_crc_offset;
using sins::proto::imu_frame_size;
using sins::proto::imu_frame_sync0;
using sins::proto::imu_frame_sync1;
using sins::proto::ImuFrame;
using sins::proto::ImuFrameParser;
using sins::proto::ImuParserCounters;

using Q64 = sins::nav::PresetQ64;

// ---------------------------------------------------------------------------------------------
// Frames and counters, compared field by field (the struct has padding).

std::uint32_t field_bits(const ImuFrame& f, std::size_t k) {
  return std::bit_cast<std::uint32_t>(k < 3U ? f.fog[k] : f.acc[k - 3U]);
}

bool same_bits3(const float (&a)[3], const float (&b)[3]) {
  return std::bit_cast<std::uint32_t>(a[0]) == std::bit_cast<std::uint32_t>(b[0]) &&
         std::bit_cast<std::uint32_t>(a[1]) == std::bit_cast<std::uint32_t>(b[1]) &&
         std::bit_cast<std::uint32_t>(a[2]) == std::bit_cast<std::uint32_t>(b[2]);
}

bool same_frame(const ImuFrame& a, const ImuFrame& b) {
  return a.sequence == b.sequence && a.status == b.status &&
         a.temperature_centi_c == b.temperature_centi_c && same_bits3(a.fog, b.fog) &&
         same_bits3(a.acc, b.acc);
}

bool same_counters(const ImuParserCounters& a, const ImuParserCounters& b) {
  return a.good_frames == b.good_frames && a.crc_errors == b.crc_errors && a.resyncs == b.resyncs &&
         a.sequence_gaps == b.sequence_gaps && a.frames_lost == b.frames_lost &&
         a.bytes_dropped == b.bytes_dropped;
}

// What `out` holds before a push or a decode: a frame no stream in this test decodes to by chance
// alone (NaN payloads that differ per field), so an unwanted write shows.
ImuFrame sentinel_frame() {
  ImuFrame f{};
  f.sequence = 0xC3U;
  f.status = 0x3CU;
  for (std::size_t k = 0; k < 3U; ++k) {
    f.fog[k] = std::bit_cast<float>(static_cast<std::uint32_t>(0x7FA1DEA0U + k));
    f.acc[k] = std::bit_cast<float>(static_cast<std::uint32_t>(0xFFA1DEB0U + k));
  }
  f.temperature_centi_c = -12345;
  return f;
}

std::uint32_t load_u32_le(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8U) |
         (static_cast<std::uint32_t>(p[2]) << 16U) | (static_cast<std::uint32_t>(p[3]) << 24U);
}

// ---------------------------------------------------------------------------------------------
// binary32 conversion.

// The fault of a pattern whose exponent field is 255, none otherwise.
Binary32Fault non_finite_fault(std::uint32_t bits) {
  if ((bits & 0x7F800000U) != 0x7F800000U) {
    return Binary32Fault::none;
  }
  return (bits & 0x007FFFFFU) != 0U ? Binary32Fault::not_a_number : Binary32Fault::infinite;
}

template <class T>
bool same_bits(T a, T b) {
  if constexpr (sizeof(T) == 4U) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
  } else {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  }
}

// float or double: the same value (the same bits, -0 and subnormals included) or a fault with +0.
template <class T>
void check_floating(std::uint32_t bits, std::uint32_t limit_bits) {
  const float x = std::bit_cast<float>(bits);
  const Binary32Fault expected = non_finite_fault(bits);
  const auto r = from_binary32_bits<T>(bits);
  SINS_FUZZ_CHECK(r.fault == expected);
  SINS_FUZZ_CHECK(r.ok() == (expected == Binary32Fault::none));
  if (expected != Binary32Fault::none) {
    SINS_FUZZ_CHECK(same_bits(r.value, T{0}));
  } else {
    SINS_FUZZ_CHECK(std::isfinite(r.value));
    SINS_FUZZ_CHECK(same_bits(r.value, static_cast<T>(x)));
    if constexpr (sizeof(T) == 4U) {
      SINS_FUZZ_CHECK(std::bit_cast<std::uint32_t>(r.value) == bits);
    } else {
      SINS_FUZZ_CHECK(same_bits(static_cast<float>(r.value), x));  // the widening is exact
    }
  }

  // With a limit: NaN and infinity first, then |x| > |limit|. A NaN limit has no meaning here.
  const float limit_f = std::bit_cast<float>(limit_bits);
  if (std::isnan(limit_f)) {
    return;
  }
  const auto limit = static_cast<T>(limit_f);
  const auto rl = from_binary32_bits<T>(bits, limit);
  Binary32Fault expected_l = expected;
  if (expected == Binary32Fault::none && std::fabs(static_cast<T>(x)) > std::fabs(limit)) {
    expected_l = Binary32Fault::above_limit;
  }
  SINS_FUZZ_CHECK(rl.fault == expected_l);
  if (expected_l != Binary32Fault::none) {
    SINS_FUZZ_CHECK(same_bits(rl.value, T{0}));
  } else {
    SINS_FUZZ_CHECK(same_bits(rl.value, r.value));
  }
}

// |x| > |limit_raw| * 2^-F, compared exactly; x is finite and |x| < 2^63 * 2^-F. long double holds
// both sides exactly where its significand has 64 bits; elsewhere the answer is not known and the
// result is `unknown`.
enum class Above : std::uint8_t { no, yes, unknown };

template <int F>
Above exceeds(double x, std::int64_t limit_raw) {
  if constexpr (std::numeric_limits<long double>::digits >= 64) {
    const long double scaled = std::ldexp(std::fabs(static_cast<long double>(x)), F);
    const long double limit = std::fabs(static_cast<long double>(limit_raw));
    return scaled > limit ? Above::yes : Above::no;
  } else {
    (void)x;
    (void)limit_raw;
    return Above::unknown;
  }
}

// Fixed point: the value rounded once to nearest even (as sins::from_double rounds the exact
// double), out_of_range exactly when it does not fit, the status word neither raised nor cleared.
template <class T>
void check_fixed(std::uint32_t bits, std::int64_t limit_raw) {
  using S = typename T::storage_type;
  constexpr int kFrac = T::frac_bits;
  const double x = static_cast<double>(std::bit_cast<float>(bits));  // exact

  // The rounded value fits when -2^(digits-F) <= x < 2^(digits-F): a binary32 within a half LSB
  // below 2^(digits-F) would need more than 24 significant bits, so x itself decides.
  const double bound = std::ldexp(1.0, std::numeric_limits<S>::digits - kFrac);
  Binary32Fault expected = non_finite_fault(bits);
  if (expected == Binary32Fault::none && (x >= bound || x < -bound)) {
    expected = Binary32Fault::out_of_range;
  }

  sins::clear_fixed_status();
  const auto r = from_binary32_bits<T>(bits);
  SINS_FUZZ_CHECK(sins::fixed_status() == 0U);
  SINS_FUZZ_CHECK(r.fault == expected);
  SINS_FUZZ_CHECK(r.ok() == (expected == Binary32Fault::none));
  if (expected != Binary32Fault::none) {
    SINS_FUZZ_CHECK(r.value.raw() == 0);
  } else {
    const T reference = sins::from_double<T>(x);
    SINS_FUZZ_CHECK(sins::fixed_status() == 0U);  // in range: no overflow in the reference either
    SINS_FUZZ_CHECK(r.value == reference);
    SINS_FUZZ_CHECK(x >= 0.0 ? r.value.raw() >= 0 : r.value.raw() <= 0);
  }

  // A flag raised before stays raised, and nothing is added.
  sins::detail::raise_fixed_status(sins::FixedStatus::divide_by_zero);
  const auto again = from_binary32_bits<T>(bits);
  SINS_FUZZ_CHECK(sins::fixed_status() ==
                  static_cast<std::uint32_t>(sins::FixedStatus::divide_by_zero));
  SINS_FUZZ_CHECK(again.fault == r.fault && again.value == r.value);
  sins::clear_fixed_status();

  // With a limit: NaN, infinity and out_of_range first, then |x| > |limit| before rounding.
  const T limit = T::from_raw(static_cast<S>(limit_raw));
  const auto rl = from_binary32_bits<T>(bits, limit);
  SINS_FUZZ_CHECK(sins::fixed_status() == 0U);
  if (expected != Binary32Fault::none) {
    SINS_FUZZ_CHECK(rl.fault == expected);
    SINS_FUZZ_CHECK(rl.value.raw() == 0);
    return;
  }
  switch (exceeds<kFrac>(x, limit_raw)) {
    case Above::yes:
      SINS_FUZZ_CHECK(rl.fault == Binary32Fault::above_limit);
      break;
    case Above::no:
      SINS_FUZZ_CHECK(rl.fault == Binary32Fault::none);
      break;
    case Above::unknown:
      SINS_FUZZ_CHECK(rl.fault == Binary32Fault::none || rl.fault == Binary32Fault::above_limit);
      break;
  }
  if (rl.fault == Binary32Fault::none) {
    SINS_FUZZ_CHECK(rl.value == r.value);
  } else {
    SINS_FUZZ_CHECK(rl.value.raw() == 0);
  }
}

// A limit raw value of any magnitude from two words of the input.
std::int64_t limit_raw_from(std::uint32_t a, std::uint32_t b) {
  const auto raw = static_cast<std::int64_t>((static_cast<std::uint64_t>(a) << 32U) | b);
  return raw >> (b & 63U);
}

// Every target for one pattern; the limits come from the following words of the same source.
void check_binary32(std::uint32_t bits, std::uint32_t next, std::uint32_t after) {
  check_floating<float>(bits, next);
  check_floating<double>(bits, next);
  const std::int64_t limit = limit_raw_from(next, after);
  check_fixed<Q64::rate>(bits, limit);
  check_fixed<Q64::accel>(bits, limit);
  check_fixed<Q64::angle>(bits, limit);
  check_fixed<Q64::vel>(bits, limit);
}

void check_frame_values(const ImuFrame& f) {
  for (std::size_t k = 0; k < 6U; ++k) {
    check_binary32(field_bits(f, k), field_bits(f, (k + 1U) % 6U), field_bits(f, (k + 2U) % 6U));
  }
}

// ---------------------------------------------------------------------------------------------
// Reference model of the streaming parser.

// The state after the push of one byte.
struct Step {
  bool frame = false;  // this byte completed a frame
  ImuFrame value{};    // that frame
  ImuParserCounters counters{};
  bool locked = false;
};

// docs/imu-frame.md, "Streaming parser": the window that ends at a byte is checked when it starts
// at or after the end of the last accepted frame; it is a frame when decode_imu_frame says ok; a
// window with the sync that is not a frame is a CRC error; when the window right after an accepted
// frame is not a frame, sync is lost. A byte is dropped when it leaves the window (32 bytes after
// it arrived) and is in no accepted frame.
std::vector<Step> reference_steps(const std::vector<std::uint8_t>& s) {
  const std::size_t n = s.size();
  std::vector<Step> steps(n);
  std::vector<bool> in_frame(n, false);
  ImuParserCounters c{};
  bool locked = false;
  bool have_sequence = false;
  std::uint8_t last_sequence = 0;
  std::size_t last_end = 0;  // one past the last accepted frame; 0 before the first
  for (std::size_t j = 0; j < n; ++j) {
    Step& step = steps[j];
    const std::size_t end = j + 1U;
    if (j >= imu_frame_size && !in_frame[j - imu_frame_size]) {
      ++c.bytes_dropped;
    }
    if (end - last_end >= imu_frame_size) {
      std::uint8_t window[imu_frame_size];
      std::copy_n(s.begin() + static_cast<std::ptrdiff_t>(end - imu_frame_size), imu_frame_size,
                  window);
      ImuFrame f = sentinel_frame();
      const FrameCheck check = decode_imu_frame(window, f);
      const bool due = locked && end - last_end == imu_frame_size;
      if (check == FrameCheck::ok) {
        ++c.good_frames;
        if (have_sequence) {
          const auto missing = static_cast<std::uint8_t>(f.sequence - last_sequence - 1);
          c.sequence_gaps += missing != 0U ? 1U : 0U;
          c.frames_lost += missing;
        }
        have_sequence = true;
        last_sequence = f.sequence;
        locked = true;
        last_end = end;
        std::fill(in_frame.begin() + static_cast<std::ptrdiff_t>(end - imu_frame_size),
                  in_frame.begin() + static_cast<std::ptrdiff_t>(end), true);
        step.frame = true;
        step.value = f;
      } else {
        if (check == FrameCheck::bad_crc) {
          ++c.crc_errors;
        }
        if (due) {
          ++c.resyncs;
          locked = false;
        }
      }
    }
    step.counters = c;
    step.locked = locked;
  }
  return steps;
}

// ---------------------------------------------------------------------------------------------
// Chunk lengths for the batch push: splitmix64 seeded from the input.

class ChunkLengths {
 public:
  explicit ChunkLengths(const std::vector<std::uint8_t>& s) {
    std::uint64_t h = 0xCBF29CE484222325U;  // FNV-1a
    for (const std::uint8_t b : s) {
      h = (h ^ b) * 0x100000001B3U;
    }
    state_ = h;
  }

  // 0 to 3 bytes one time in two, up to 80 bytes otherwise, now and then all that is left.
  std::size_t next(std::size_t left) {
    const std::uint64_t r = step();
    std::size_t len = 0;
    switch (r & 7U) {
      case 0:
      case 1:
      case 2:
      case 3:
        len = static_cast<std::size_t>((r >> 8U) & 3U);
        break;
      case 7:
        len = left;
        break;
      default:
        len = static_cast<std::size_t>((r >> 8U) % 81U);
        break;
    }
    return std::min(len, left);
  }

 private:
  std::uint64_t step() {
    state_ += 0x9E3779B97F4A7C15U;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9U;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBU;
    return z ^ (z >> 31U);
  }

  std::uint64_t state_ = 0;
};

// ---------------------------------------------------------------------------------------------
// One stream.

void check_stream(const std::vector<std::uint8_t>& s) {
  const std::size_t n = s.size();
  const std::vector<Step> ref = reference_steps(s);
  std::vector<ImuFrame> ref_frames;
  std::vector<std::size_t> ref_starts;  // stream index of each accepted frame's byte 0
  for (std::size_t j = 0; j < n; ++j) {
    if (ref[j].frame) {
      ref_frames.push_back(ref[j].value);
      ref_starts.push_back(j + 1U - imu_frame_size);
    }
  }
  const ImuParserCounters final_counters = n == 0U ? ImuParserCounters{} : ref[n - 1U].counters;

  // Counter consistency of the model itself (docs/imu-frame.md, "Counters").
  SINS_FUZZ_CHECK(final_counters.good_frames == ref_frames.size());
  {
    const std::size_t accounted =
        imu_frame_size * ref_frames.size() + static_cast<std::size_t>(final_counters.bytes_dropped);
    SINS_FUZZ_CHECK(accounted <= n && n - accounted <= imu_frame_size);
    SINS_FUZZ_CHECK(final_counters.resyncs <= final_counters.good_frames);
    SINS_FUZZ_CHECK(final_counters.sequence_gaps <= final_counters.frames_lost);
    SINS_FUZZ_CHECK(final_counters.frames_lost <= 255U * final_counters.sequence_gaps);
    SINS_FUZZ_CHECK(final_counters.good_frames == 0U ||
                    final_counters.sequence_gaps < final_counters.good_frames);
  }

  // Byte by byte.
  const ImuFrame sentinel = sentinel_frame();
  {
    ImuFrameParser parser;
    SINS_FUZZ_CHECK(!parser.locked());
    SINS_FUZZ_CHECK(same_counters(parser.counters(), ImuParserCounters{}));
    std::size_t returned = 0;
    for (std::size_t j = 0; j < n; ++j) {
      ImuFrame out = sentinel;
      const bool got = parser.push(s[j], out);
      SINS_FUZZ_CHECK(got == ref[j].frame);
      SINS_FUZZ_CHECK(same_frame(out, got ? ref[j].value : sentinel));
      SINS_FUZZ_CHECK(same_counters(parser.counters(), ref[j].counters));
      SINS_FUZZ_CHECK(parser.locked() == ref[j].locked);
      returned += got ? 1U : 0U;
      SINS_FUZZ_CHECK(parser.counters().good_frames == returned);
    }
  }

  // In chunks, then again after reset().
  {
    ImuFrameParser parser;
    ChunkLengths lengths(s);
    std::vector<ImuFrame> got;
    std::size_t pos = 0;
    std::size_t empty_pushes = 0;
    while (pos < n || empty_pushes == 0U) {
      const std::size_t len = lengths.next(n - pos);
      empty_pushes += len == 0U ? 1U : 0U;
      if (len == 0U && empty_pushes > 2U * n + 4U) {
        break;  // enough empty pushes; the rest goes in one call below
      }
      std::size_t sunk = 0;
      const std::size_t frames = parser.push(s.data() + pos, len, [&](const ImuFrame& f) {
        got.push_back(f);
        ++sunk;
      });
      SINS_FUZZ_CHECK(frames == sunk);
      std::size_t expected_frames = 0;
      for (std::size_t j = pos; j < pos + len; ++j) {
        expected_frames += ref[j].frame ? 1U : 0U;
      }
      SINS_FUZZ_CHECK(frames == expected_frames);
      pos += len;
      const ImuParserCounters& at = pos == 0U ? ImuParserCounters{} : ref[pos - 1U].counters;
      SINS_FUZZ_CHECK(same_counters(parser.counters(), at));
      SINS_FUZZ_CHECK(parser.locked() == (pos != 0U && ref[pos - 1U].locked));
    }
    if (pos < n) {
      std::size_t sunk = 0;
      const std::size_t frames = parser.push(s.data() + pos, n - pos, [&](const ImuFrame& f) {
        got.push_back(f);
        ++sunk;
      });
      SINS_FUZZ_CHECK(frames == sunk);
    }
    SINS_FUZZ_CHECK(same_counters(parser.counters(), final_counters));
    SINS_FUZZ_CHECK(got.size() == ref_frames.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      SINS_FUZZ_CHECK(same_frame(got[i], ref_frames[i]));
    }

    parser.reset();
    SINS_FUZZ_CHECK(!parser.locked());
    SINS_FUZZ_CHECK(same_counters(parser.counters(), ImuParserCounters{}));
    std::size_t index = 0;
    bool agree = true;
    const std::size_t frames = parser.push(s.data(), n, [&](const ImuFrame& f) {
      agree = agree && index < ref_frames.size() && same_frame(f, ref_frames[index]);
      ++index;
    });
    SINS_FUZZ_CHECK(agree);
    SINS_FUZZ_CHECK(frames == ref_frames.size() && index == ref_frames.size());
    SINS_FUZZ_CHECK(same_counters(parser.counters(), final_counters));
    SINS_FUZZ_CHECK(parser.locked() == (n != 0U && ref[n - 1U].locked));
  }

  // Every 32-byte window through the decoder.
  for (std::size_t start = 0; start + imu_frame_size <= n; ++start) {
    std::uint8_t window[imu_frame_size];
    std::copy_n(s.begin() + static_cast<std::ptrdiff_t>(start), imu_frame_size, window);
    const bool sync = window[0] == imu_frame_sync0 && window[1] == imu_frame_sync1;
    const auto stored_crc = static_cast<std::uint16_t>(
        static_cast<unsigned>(window[imu_frame_crc_offset]) |
        (static_cast<unsigned>(window[imu_frame_crc_offset + 1U]) << 8U));
    const bool crc_ok =
        sync && sins::proto::crc16_ccitt_false_bitwise(window, imu_frame_crc_offset) == stored_crc;
    ImuFrame f = sentinel;
    const FrameCheck check = decode_imu_frame(window, f);
    SINS_FUZZ_CHECK(check == (!sync    ? FrameCheck::bad_sync
                              : crc_ok ? FrameCheck::ok
                                       : FrameCheck::bad_crc));
    if (check != FrameCheck::ok) {
      SINS_FUZZ_CHECK(same_frame(f, sentinel));
      continue;
    }

    // The codec moves bits only: the frame encodes to the same 32 bytes.
    std::uint8_t encoded[imu_frame_size];
    encode_imu_frame(f, encoded);
    SINS_FUZZ_CHECK(std::equal(std::begin(encoded), std::end(encoded), std::begin(window)));
    ImuFrame again = sentinel;
    SINS_FUZZ_CHECK(decode_imu_frame(encoded, again) == FrameCheck::ok);
    SINS_FUZZ_CHECK(same_frame(again, f));

    // The parser accepted this window, or a frame it accepted overlaps it (accepted frames are
    // the earliest valid windows that do not overlap).
    const auto it = std::lower_bound(ref_starts.begin(), ref_starts.end(), start);
    const bool accepted = it != ref_starts.end() && *it == start;
    const bool overlapped = (it != ref_starts.end() && *it < start + imu_frame_size) ||
                            (it != ref_starts.begin() && *(it - 1) + imu_frame_size > start);
    SINS_FUZZ_CHECK(accepted || overlapped);
    if (accepted) {
      SINS_FUZZ_CHECK(same_frame(f, ref_frames[static_cast<std::size_t>(it - ref_starts.begin())]));
    }
    check_frame_values(f);
  }
}

// The stream with the correct CRC after every sync pair that starts a 32-byte window, scanning
// left to right and skipping the rest of each window so repaired. Returns false if nothing
// changed.
bool repair_crcs(std::vector<std::uint8_t>& s) {
  bool changed = false;
  std::size_t i = 0;
  while (i + imu_frame_size <= s.size()) {
    if (s[i] != imu_frame_sync0 || s[i + 1U] != imu_frame_sync1) {
      ++i;
      continue;
    }
    const std::uint16_t crc =
        sins::proto::crc16_ccitt_false_bitwise(s.data() + i, imu_frame_crc_offset);
    const auto lo = static_cast<std::uint8_t>(crc & 0xFFU);
    const auto hi = static_cast<std::uint8_t>(crc >> 8U);
    changed =
        changed || s[i + imu_frame_crc_offset] != lo || s[i + imu_frame_crc_offset + 1U] != hi;
    s[i + imu_frame_crc_offset] = lo;
    s[i + imu_frame_crc_offset + 1U] = hi;
    i += imu_frame_size;
  }
  return changed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> stream(data, data + size);

  // The 32-bit word at every byte offset, the limits from the words after it (cyclically).
  for (std::size_t i = 0; i + 4U <= size; ++i) {
    const std::size_t words = size - 3U;
    check_binary32(load_u32_le(data + i), load_u32_le(data + (i + 4U) % words),
                   load_u32_le(data + (i + 8U) % words));
  }

  check_stream(stream);
  if (repair_crcs(stream)) {
    check_stream(stream);
  }
  return 0;
}
