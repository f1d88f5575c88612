// The golden runner: sins_golden_runner SCENARIO_DIR PRESET SCHEME
//
// Reads SCENARIO_DIR/initial.txt and the frame stream the scheme takes (rates.bin for seed and
// compensated-rates, increments.bin for compensated), runs it through the kernel and writes the
// golden text on standard output (golden_case.hpp). tests/golden/compare.cmake checks it against
// the committed SCENARIO_DIR/PRESET-SCHEME.golden; the golden-update target rewrites that file.
#include <cstddef>
#include <cstdint>

#include "golden_case.hpp"
#include "golden_io.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"

namespace {

using sins::golden::Line;

using sins::golden::equal_text;

// dir + "/" + name into out (false if it does not fit).
bool join(char (&out)[512], const char* dir, const char* name) {
  std::size_t n = 0;
  for (const char* parts[] = {dir, "/", name}; const char* p : parts) {
    while (*p != '\0') {
      if (n + 1U >= sizeof(out)) {
        return false;
      }
      out[n++] = *p++;
    }
  }
  out[n] = '\0';
  return true;
}

int fail(const char* what, const char* detail) {
  Line err;
  err.text("sins_golden_runner: ").text(what).text(detail);
  err.emit_error();
  return 2;
}

template <class P>
int run_preset(const char* scheme, const sins::golden::InitialState& init,
               sins::golden::FrameReader& frames, const char* case_name) {
  if (equal_text(scheme, "seed")) {
    return sins::golden::run_case<P, sins::nav::SeedRates>(init, frames, case_name);
  }
  if (equal_text(scheme, "compensated")) {
    return sins::golden::run_case<P, sins::nav::CompensatedIncrements>(init, frames, case_name);
  }
  return sins::golden::run_case<P, sins::nav::CompensatedRates>(init, frames, case_name);
}

char initial_text[4096];

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    return fail("usage: sins_golden_runner SCENARIO_DIR f32|f64|q64 ",
                "seed|compensated|compensated-rates");
  }
  const char* dir = argv[1];
  const char* preset = argv[2];
  const char* scheme = argv[3];
  if (!equal_text(preset, "f32") && !equal_text(preset, "f64") && !equal_text(preset, "q64")) {
    return fail("unknown preset (expected f32, f64 or q64): ", preset);
  }
  if (!equal_text(scheme, "seed") && !equal_text(scheme, "compensated") &&
      !equal_text(scheme, "compensated-rates")) {
    return fail("unknown scheme (expected seed, compensated or compensated-rates): ", scheme);
  }

  char path[512];
  if (!join(path, dir, "initial.txt")) {
    return fail("scenario directory path too long: ", dir);
  }
  const int initial_file = sins::golden::io::open_read(path);
  if (initial_file < 0) {
    return fail("cannot open ", path);
  }
  const long n = sins::golden::io::read(initial_file, reinterpret_cast<std::uint8_t*>(initial_text),
                                        sizeof(initial_text));
  sins::golden::io::close(initial_file);
  if (n < 0 || static_cast<std::size_t>(n) == sizeof(initial_text)) {
    return fail("cannot read, or larger than 4 KiB: ", path);
  }
  sins::golden::InitialState init;
  const int bad_line = sins::golden::parse_initial(initial_text, static_cast<std::size_t>(n), init);
  if (bad_line != 0) {
    Line err;
    err.text("sins_golden_runner: ")
        .text(path)
        .text(" line ")
        .number(static_cast<unsigned>(bad_line));
    err.text(": expected '<field> <16 hex digits>' or 'vertical fixed|free', each field once; ");
    err.text("regenerate it with the golden-frames target");
    err.emit_error();
    return 2;
  }

  if (!join(path, dir, equal_text(scheme, "compensated") ? "increments.bin" : "rates.bin")) {
    return fail("scenario directory path too long: ", dir);
  }
  const int frame_file = sins::golden::io::open_read(path);
  if (frame_file < 0) {
    return fail("cannot open ", path);
  }
  // The case name: the scenario directory's last component, the preset and the scheme.
  const char* scenario = dir;
  for (const char* p = dir; *p != '\0'; ++p) {
    if (*p == '/' && p[1] != '\0') {
      scenario = p + 1;
    }
  }
  static char case_name[128];
  std::size_t k = 0;
  for (const char* parts[] = {scenario, " ", preset, " ", scheme}; const char* p : parts) {
    while (*p != '\0' && *p != '/' && k + 1U < sizeof(case_name)) {
      case_name[k++] = *p++;
    }
  }
  case_name[k] = '\0';

  static sins::golden::FrameReader frames(frame_file);
  int rc = 0;
  if (equal_text(preset, "f32")) {
    rc = run_preset<sins::nav::PresetF32>(scheme, init, frames, case_name);
  } else if (equal_text(preset, "f64")) {
    rc = run_preset<sins::nav::PresetF64>(scheme, init, frames, case_name);
  } else {
    rc = run_preset<sins::nav::PresetQ64>(scheme, init, frames, case_name);
  }
  sins::golden::io::close(frame_file);
  return rc;
}
