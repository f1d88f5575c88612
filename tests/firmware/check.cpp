// The firmware's bit-identity checker, built for the host (POSIX I/O) and for the Cortex-M4
// (semihosting, run under qemu like the firmware):
//
//   sins_firmware_check steps FRAMES CASE
//       writes the per-step reference of a stream of nav frames to standard output: a header,
//       "steps N", then N lines, the CRC-32 of the navigation payload (nav frame byte 6 and bytes
//       8-59, sins_test/nav_steps.hpp) after step 1, 2, ..., N. FRAMES is `sins navigate
//       --nav-frames` output (one frame per step); the firmware-reference-update target writes
//       tests/firmware/expected/CASE.steps with it.
//
//   sins_firmware_check check EXPECTED FRAMES [--cycle-frames]
//       checks a stream of nav frames against EXPECTED (a .steps file). The frames are indexed by
//       the cumulative step count N (the sum of their `samples` bytes): every frame that stepped
//       (samples >= 1) must have the payload of step N, every frame that did not must repeat the
//       previous frame's solution, and the last N must be EXPECTED's total. With --cycle-frames
//       (the firmware's output: one frame per cycle) the frames' output counters must also run
//       on by one, so that no frame was lost or sent twice on the UART.
//
// Exit status 0 when the check passes (a summary on standard output), 1 with the first difference
// on standard error, 2 on a usage or I/O error. No heap, no stdio, no libm.
#include <cstddef>
#include <cstdint>

#include "crc32.hpp"
#include "golden_case.hpp"
#include "golden_io.hpp"
#include "sins/proto/nav_frame.hpp"
#include "sins_test/nav_steps.hpp"

namespace {

namespace io = sins::golden::io;
using sins::golden::Line;

using sins::golden::equal_text;

int usage() {
  Line err;
  err.text("usage: sins_firmware_check steps FRAMES CASE").emit_error();
  err.text("       sins_firmware_check check EXPECTED.steps FRAMES [--cycle-frames]").emit_error();
  return 2;
}

int io_error(const char* what, const char* path) {
  Line err;
  err.text("sins_firmware_check: ").text(what).text(path);
  err.emit_error();
  return 2;
}

// A file read in chunks: bytes or lines.
class Reader {
 public:
  explicit Reader(int file) : file_(file) {}

  // Exactly n bytes; false at the end of the file, on a short tail (truncated()) or an error.
  bool bytes(std::uint8_t* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!fill()) {
        truncated_ = truncated_ || i != 0U;
        return false;
      }
      out[i] = buf_[pos_++];
    }
    return true;
  }

  // The next line without its newline (at most sizeof(line) - 1 characters; longer ones are cut);
  // false at the end of the file.
  bool line(char (&out)[128]) {
    std::size_t n = 0;
    bool any = false;
    while (fill()) {
      any = true;
      const char c = static_cast<char>(buf_[pos_++]);
      if (c == '\n') {
        break;
      }
      if (n + 1U < sizeof(out)) {
        out[n++] = c;
      }
    }
    out[n] = '\0';
    return any;
  }

  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] bool truncated() const { return truncated_; }

 private:
  bool fill() {
    if (pos_ < size_) {
      return true;
    }
    const long got = io::read(file_, buf_, sizeof(buf_));
    if (got <= 0) {
      failed_ = failed_ || got < 0;
      return false;
    }
    size_ = static_cast<std::size_t>(got);
    pos_ = 0;
    return true;
  }

  int file_;
  std::uint8_t buf_[4096] = {};
  std::size_t size_ = 0;
  std::size_t pos_ = 0;
  bool failed_ = false;
  bool truncated_ = false;
};

bool parse_hex32(const char* text, std::uint32_t& out) {
  std::uint32_t v = 0U;
  int n = 0;
  for (; *text != '\0'; ++text, ++n) {
    const int d = sins::golden::detail::hex_digit(*text);
    if (d < 0 || n == 8) {
      return false;
    }
    v = (v << 4U) | static_cast<std::uint32_t>(d);
  }
  out = v;
  return n == 8;
}

bool parse_decimal(const char* text, std::uint64_t& out) {
  std::uint64_t v = 0U;
  if (*text == '\0') {
    return false;
  }
  for (; *text != '\0'; ++text) {
    if (*text < '0' || *text > '9') {
      return false;
    }
    v = v * 10U + static_cast<std::uint64_t>(*text - '0');
  }
  out = v;
  return true;
}

std::uint32_t payload_crc(const sins_test::NavStep& s) {
  return sins_test::crc32_iso_hdlc(s.payload, sins_test::nav_payload_size);
}

// The frames of a stream, with their frame index; an invalid frame is an error.
class Frames {
 public:
  explicit Frames(int file) : reader_(file) {}

  // 1: a frame; 0: the end of the stream; -1: an error (reported).
  int next(sins_test::NavStep& step, std::uint16_t& counter) {
    std::uint8_t frame[sins::proto::nav_frame_size];
    if (!reader_.bytes(frame, sizeof(frame))) {
      if (reader_.failed() || reader_.truncated()) {
        Line err;
        err.text("frame ").number(index_ + 1U).text(": read error or a truncated frame");
        err.emit_error();
        return -1;
      }
      return 0;
    }
    ++index_;
    if (!walker_.next(frame, step)) {
      Line err;
      err.text("frame ").number(index_).text(": not a navigation frame (sync A5 4E or CRC)");
      err.emit_error();
      return -1;
    }
    counter = static_cast<std::uint16_t>(frame[2] | (frame[3] << 8U));
    return 1;
  }

  [[nodiscard]] std::uint64_t index() const { return index_; }

 private:
  Reader reader_;
  sins_test::NavStepWalker walker_;
  std::uint64_t index_ = 0U;
};

int write_steps(const char* frames_path, const char* case_name) {
  const int file = io::open_read(frames_path);
  if (file < 0) {
    return io_error("cannot open ", frames_path);
  }
  static Frames frames(file);
  // Two passes: the first counts the steps for the header, the second writes their CRCs.
  sins_test::NavStep step{};
  std::uint16_t counter = 0U;
  std::uint64_t total = 0U;
  int got = 0;
  while ((got = frames.next(step, counter)) == 1) {
    total = step.step;
  }
  io::close(file);
  if (got < 0) {
    return 1;
  }
  const int again = io::open_read(frames_path);
  if (again < 0) {
    return io_error("cannot open ", frames_path);
  }
  static Frames second(again);
  Line line;
  line.text("# sins firmware reference 1: the CRC-32/ISO-HDLC of the navigation payload (nav frame")
      .emit();
  line.text("# byte 6 and bytes 8-59) after each navigation step, one line per step from step 1.")
      .emit();
  line.text("# Written by the firmware-reference-update target from `sins navigate --nav-frames`;")
      .emit();
  line.text("# checked against the host and the firmware by tests/firmware (README.md).").emit();
  line.text("# case ").text(case_name).emit();
  line.text("steps ").number(total).emit();
  std::uint64_t written = 0U;
  while ((got = second.next(step, counter)) == 1) {
    if (step.samples == 0U) {
      continue;
    }
    if (step.samples != 1U) {
      Line err;
      err.text("frame ").number(second.index()).text(": ").number(step.samples);
      err.text(" steps in one frame; the reference needs one frame per step (--nav-frames)");
      err.emit_error();
      io::close(again);
      return 1;
    }
    line.hex(payload_crc(step), 8).emit();
    ++written;
  }
  io::close(again);
  return got < 0 || written != total ? 1 : 0;
}

int check(const char* expected_path, const char* frames_path, bool cycle_frames) {
  const int ref_file = io::open_read(expected_path);
  if (ref_file < 0) {
    return io_error("cannot open ", expected_path);
  }
  static Reader ref(ref_file);
  char text[128];
  std::uint64_t total = 0U;
  bool have_total = false;
  while (ref.line(text)) {
    if (text[0] == '#' || text[0] == '\0') {
      continue;
    }
    if (text[0] == 's' && text[1] == 't' && text[2] == 'e' && text[3] == 'p' && text[4] == 's' &&
        text[5] == ' ' && parse_decimal(text + 6, total)) {
      have_total = true;
    }
    break;
  }
  if (!have_total) {
    return io_error("no 'steps N' line before the CRCs: ", expected_path);
  }

  const int frames_file = io::open_read(frames_path);
  if (frames_file < 0) {
    return io_error("cannot open ", frames_path);
  }
  static Frames frames(frames_file);
  sins_test::NavStep step{};
  sins_test::NavStep previous{};
  bool have_previous = false;
  std::uint16_t counter = 0U;
  std::uint16_t previous_counter = 0U;
  std::uint64_t ref_step = 0U;  // the reference line read last
  std::uint32_t ref_crc = 0U;
  std::uint64_t compared = 0U;
  std::uint64_t by_samples[3] = {0U, 0U, 0U};
  int got = 0;
  int rc = 0;
  while ((got = frames.next(step, counter)) == 1) {
    Line err;
    err.text("frame ").number(frames.index()).text(" (step ").number(step.step).text("): ");
    if (cycle_frames && have_previous &&
        counter != static_cast<std::uint16_t>(previous_counter + 1U)) {
      err.text("output counter ").number(counter).text(" after ").number(previous_counter);
      err.text(": a frame was lost or sent twice").emit_error();
      rc = 1;
      break;
    }
    by_samples[step.samples < 2U ? step.samples : 2U] += 1U;
    if (step.samples == 0U) {
      bool same = true;
      for (std::size_t k = 1; k < sins_test::nav_payload_size && have_previous; ++k) {
        same = same && step.payload[k] == previous.payload[k];
      }
      if (!same) {
        err.text("no step, but the solution differs from the previous frame's").emit_error();
        rc = 1;
        break;
      }
    } else {
      if (step.step > total) {
        err.text("beyond the reference's ").number(total).text(" steps").emit_error();
        rc = 1;
        break;
      }
      while (ref_step < step.step) {
        if (!ref.line(text) || !parse_hex32(text, ref_crc)) {
          err.text("the reference has no CRC for this step (line ").number(ref_step + 1U);
          err.text(" after 'steps')").emit_error();
          rc = 2;
          break;
        }
        ++ref_step;
      }
      if (rc != 0) {
        break;
      }
      const std::uint32_t crc = payload_crc(step);
      if (crc != ref_crc) {
        err.text("payload CRC ").hex(crc, 8).text(", the reference's ").hex(ref_crc, 8);
        err.emit_error();
        // The payload in two lines of hexadecimal bytes: byte 6, then bytes 8-59.
        Line bytes;
        bytes.text("  payload:");
        for (std::size_t k = 0; k < sins_test::nav_payload_size; ++k) {
          bytes.text(" ").hex(step.payload[k], 2);
          if (k + 1U == sins_test::nav_payload_size / 2U) {
            bytes.emit_error();
            bytes.text("          ");
          }
        }
        bytes.emit_error();
        rc = 1;
        break;
      }
      ++compared;
    }
    previous = step;
    previous_counter = counter;
    have_previous = true;
  }
  io::close(frames_file);
  io::close(ref_file);
  if (got < 0) {
    return 1;
  }
  if (rc != 0) {
    return rc;
  }
  Line line;
  line.text("frames ").number(frames.index()).text(": ").number(by_samples[0]);
  line.text(" without a step, ").number(by_samples[1]).text(" with one, ").number(by_samples[2]);
  line.text(" with two; ").number(compared).text(" compared with the reference").emit();
  if (previous.step != total) {
    Line err;
    err.text("the frames end at step ").number(previous.step).text(", the reference at step ");
    err.number(total).emit_error();
    return 1;
  }
  line.text("steps ").number(total).text(": every payload equals the reference's").emit();
  return 0;
}

}  // namespace

// argv[0] is the program (run-qemu.sh passes the ELF's path first; so does a hosted system).
int main(int argc, char** argv) {
  if (argc == 4 && equal_text(argv[1], "steps")) {
    return write_steps(argv[2], argv[3]);
  }
  if ((argc == 4 || argc == 5) && equal_text(argv[1], "check")) {
    if (argc == 5 && !equal_text(argv[4], "--cycle-frames")) {
      return usage();
    }
    return check(argv[2], argv[3], argc == 5);
  }
  return usage();
}
