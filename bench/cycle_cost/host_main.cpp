// Instruction counts of the on-board navigation cycle on x86-64 under valgrind's callgrind, for
// every preset and scheme, on the adversarial cases of bench/cycle_cost/cycle_cost.hpp:
//
//   valgrind --tool=callgrind [--callgrind-out-file=PATTERN]
//       sins_cycle_cost [f32|f64|q64|all] [--callgrind-out-file=PATTERN]
//
// prints the cases' counts (all presets without an argument); status 1 if a check fails or the
// worst whole cycle exceeds the preset's host ceiling (host_budgets below), 2 on a usage error or
// when not running under callgrind. The program reads callgrind's part files, so it must be
// given the same --callgrind-out-file as valgrind (default callgrind.out.%p, callgrind's own);
// it removes each part file once read. Collection must be on at the start (callgrind's default,
// not --collect-atstart=no).
//
// The counter. cycles() is the number of guest instructions executed so far with collection on.
// During a measured cycle every read asks callgrind to dump the cost since the previous dump
// (CALLGRIND_DUMP_STATS writes PATTERN.<part>, whose "summary:" line is that cost in
// instructions), switches collection off, adds the part's count to a running total, and switches
// collection back on. Callgrind books a superblock's instructions when the next one starts, so a
// dump holds the superblocks that ended before the one that asks for it; a client request that
// does nothing ends the superblock just before the dump, and another one just before collection
// comes back on, so that every read cuts the instruction stream at the same place in the same
// code and the file reading is not counted. The difference of two reads is then the exact count
// of the instructions between them plus a constant: the read's own instructions, which a stage
// record includes once per counter difference, as on the firmware. Outside the measured cycles a
// read only returns the total (the warm-up cycles' records are not printed). The start checks the
// method on runs of NOPs and on loops of known lengths and stops with status 1 if a count is off
// by one instruction.
#include <fcntl.h>
#include <unistd.h>
#include <valgrind/callgrind.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "cycle_cost.hpp"
#include "golden_case.hpp"
#include "sins/nav/preset.hpp"
#include "sins/scalar/fixed.hpp"

namespace {

// The whole-cycle budgets of the Cortex-M4F (sins::cost::m4_budgets), reported for comparison,
// and the x86-64 regression ceilings: the worst whole cycle of any scheme measured under
// callgrind in the test preset's build (gcc 12, -O2), rounded up by about 5 %, so that the cost
// can only come down. Another compiler or optimization level gives other counts; the -O3 build of
// this program (sins_cycle_cost_o3, bench/CMakeLists.txt) is held to the same ceilings, which its
// counts are within.
constexpr sins::cost::Budget host_budgets[] = {
    {"f32", sins::cost::m4_budgets[0].whole_cycle, 9700U},
    {"f64", sins::cost::m4_budgets[1].whole_cycle, 9650U},
    {"q64", sins::cost::m4_budgets[2].whole_cycle, 33500U}};

// The part files' name without the part number.
char g_out_base[1024];
std::size_t g_out_base_len = 0U;
unsigned g_part = 0U;

// Expands a callgrind file pattern: %p (the process id), %q{VAR} (an environment variable), %%.
bool set_out_pattern(const char* pattern) {
  std::size_t n = 0U;
  const auto put = [&n](const char* s, std::size_t len) {
    if (n + len >= sizeof(g_out_base)) {
      return false;
    }
    std::memcpy(g_out_base + n, s, len);
    n += len;
    return true;
  };
  for (const char* p = pattern; *p != '\0'; ++p) {
    bool ok = true;
    if (p[0] == '%' && p[1] == 'p') {
      char digits[24];
      std::size_t k = sizeof(digits);
      auto pid = static_cast<unsigned long>(::getpid());
      do {
        digits[--k] = static_cast<char>('0' + static_cast<int>(pid % 10U));
        pid /= 10U;
      } while (pid != 0U);
      ok = put(digits + k, sizeof(digits) - k);
      ++p;
    } else if (p[0] == '%' && p[1] == 'q' && p[2] == '{') {
      const char* end = std::strchr(p + 3, '}');
      if (end == nullptr) {
        return false;
      }
      char name[256];
      const auto len = static_cast<std::size_t>(end - (p + 3));
      if (len >= sizeof(name)) {
        return false;
      }
      std::memcpy(name, p + 3, len);
      name[len] = '\0';
      const char* value = std::getenv(name);
      ok = value == nullptr || put(value, std::strlen(value));
      p = end;
    } else if (p[0] == '%' && p[1] == '%') {
      ok = put("%", 1U);
      ++p;
    } else {
      ok = put(p, 1U);
    }
    if (!ok) {
      return false;
    }
  }
  g_out_base[n] = '\0';
  g_out_base_len = n;
  return true;
}

[[noreturn]] void part_file_error(const char* path, const char* what) {
  sins::golden::Line err;
  err.text("sins_cycle_cost: callgrind part file ").text(path).text(": ").text(what);
  err.emit_error();
  sins::golden::Line hint;
  hint.text("sins_cycle_cost: run it under valgrind --tool=callgrind and give it the same ");
  hint.text("--callgrind-out-file as valgrind").emit_error();
  std::_Exit(2);
}

// The instruction count of the next part file ("summary: N", the cost of that dump), which is
// then removed.
std::uint64_t read_next_part() {
  char path[sizeof(g_out_base) + 16];
  std::memcpy(path, g_out_base, g_out_base_len);
  std::size_t n = g_out_base_len;
  path[n++] = '.';
  char digits[12];
  std::size_t k = sizeof(digits);
  unsigned part = ++g_part;
  do {
    digits[--k] = static_cast<char>('0' + static_cast<int>(part % 10U));
    part /= 10U;
  } while (part != 0U);
  std::memcpy(path + n, digits + k, sizeof(digits) - k);
  n += sizeof(digits) - k;
  path[n] = '\0';

  const int fd = ::open(path, O_RDONLY);
  if (fd < 0) {
    part_file_error(path, "cannot be opened");
  }
  // The header, which ends with the summary line, comes first.
  static char buf[8192];
  std::size_t size = 0U;
  while (size < sizeof(buf) - 1U) {
    const ssize_t got = ::read(fd, buf + size, sizeof(buf) - 1U - size);
    if (got <= 0) {
      break;
    }
    size += static_cast<std::size_t>(got);
  }
  ::close(fd);
  buf[size] = '\0';
  const char* events = std::strstr(buf, "\nevents: Ir");
  const char* summary = std::strstr(buf, "\nsummary: ");
  if (events == nullptr || summary == nullptr) {
    part_file_error(path, "no \"events: Ir\" and \"summary:\" lines");
  }
  std::uint64_t count = 0U;
  const char* p = summary + std::strlen("\nsummary: ");
  if (*p < '0' || *p > '9') {
    part_file_error(path, "the summary is not a number");
  }
  for (; *p >= '0' && *p <= '9'; ++p) {
    count = count * 10U + static_cast<std::uint64_t>(*p - '0');
  }
  ::unlink(path);
  return count;
}

std::uint64_t g_total = 0U;
bool g_measuring = false;

// A client request that does nothing: it ends the superblock here.
[[gnu::always_inline]] inline void cut() {
  static_cast<void>(RUNNING_ON_VALGRIND);
}

// Adds the instructions since the previous dump, up to the first cut, to the total.
[[gnu::noinline]] void dump_and_add() {
  cut();
  CALLGRIND_DUMP_STATS;
  CALLGRIND_TOGGLE_COLLECT;
  g_total += read_next_part();
  cut();
  CALLGRIND_TOGGLE_COLLECT;
}

// The callgrind instruction count as the NavCycle clock (the method above).
struct CallgrindInstructionMeter {
  [[gnu::noinline]] static std::uint32_t cycles() {
    if (g_measuring) {
      dump_and_add();
    }
    return static_cast<std::uint32_t>(g_total);
  }
  static void begin_cycle() {}
  static void begin_measured() { g_measuring = true; }
  static void end_measured() { g_measuring = false; }
  // A counter difference is an instruction count already.
  static constexpr std::uint32_t instructions(std::uint32_t raw, std::uint32_t /*spans*/) {
    return raw;
  }
};
static_assert(sins::cost::InstructionMeter<CallgrindInstructionMeter>);

using Meter = CallgrindInstructionMeter;

template <int N>
[[gnu::noinline]] std::uint32_t count_nops() {
  Meter::begin_measured();
  const std::uint32_t t0 = Meter::cycles();
  asm volatile(".rept %c0\n\tnop\n\t.endr" : : "i"(N));
  const std::uint32_t t1 = Meter::cycles();
  Meter::end_measured();
  return Meter::instructions(t1 - t0, 1U);
}

// A loop of N iterations: one instruction, then two per iteration (a branch ends each one).
template <int N>
[[gnu::noinline]] std::uint32_t count_loop() {
  Meter::begin_measured();
  const std::uint32_t t0 = Meter::cycles();
  unsigned left = 0U;
  asm volatile("mov %1, %0\n1:\n\tdec %0\n\tjnz 1b" : "=&r"(left) : "i"(N) : "cc");
  const std::uint32_t t1 = Meter::cycles();
  Meter::end_measured();
  return Meter::instructions(t1 - t0, 1U);
}

// The counts of runs of 0..N NOPs must step by exactly one instruction per NOP (the runs longer
// than a superblock included), and those of loops by two instructions per iteration.
int check_counter() {
  const std::uint32_t base = count_nops<0>();
  const std::uint32_t measured[] = {count_nops<1>(),   count_nops<2>(),    count_nops<3>(),
                                    count_nops<5>(),   count_nops<8>(),    count_nops<13>(),
                                    count_nops<59>(),  count_nops<60>(),   count_nops<61>(),
                                    count_nops<100>(), count_nops<1001>(), count_loop<1>(),
                                    count_loop<2>(),   count_loop<100>(),  count_loop<1000>()};
  const std::uint32_t expected[] = {1U,  2U,   3U,    5U, 8U, 13U,  59U,  60U,
                                    61U, 100U, 1001U, 3U, 5U, 201U, 2001U};
  // The same run counted again gives the same count.
  const std::uint32_t again = count_nops<0>();
  sins::golden::Line line;
  line.text("counter: callgrind part dumps, read overhead ").number(base);
  line.text(" instructions");
  if (again != base) {
    line.emit();
    sins::golden::Line err;
    err.text("sins_cycle_cost: an empty run counted as ").number(base).text(" and then as ");
    err.number(again).text(" instructions").emit_error();
    return 1;
  }
  for (std::size_t k = 0; k < sizeof(expected) / sizeof(expected[0]); ++k) {
    if (measured[k] != base + expected[k]) {
      line.emit();
      sins::golden::Line err;
      err.text("sins_cycle_cost: a run of ").number(expected[k]).text(" instructions counted as ");
      err.number(measured[k] - base);
      err.emit_error();
      return 1;
    }
  }
  line.text(", exact on NOP runs of 1 to 1001 and loops of 1 to 1000 iterations").emit();
  return 0;
}

template <class P>
int run_preset(const sins::cost::Budget& budget) {
  using sins::cost::CostRun;
  sins::clear_fixed_status();
  static CostRun<P, sins::nav::SeedRates, Meter> seed(P::name, "seed", budget);
  static CostRun<P, sins::nav::CompensatedIncrements, Meter> compensated(P::name, "compensated",
                                                                         budget);
  static CostRun<P, sins::nav::CompensatedRates, Meter> compensated_rates(
      P::name, "compensated-rates", budget);
  int rc = seed.run_all();
  rc |= compensated.run_all();
  rc |= compensated_rates.run_all();
  return rc;
}

int usage() {
  sins::golden::Line err;
  err.text("usage: valgrind --tool=callgrind [--callgrind-out-file=PATTERN] sins_cycle_cost");
  err.emit_error();
  err.text("           [f32|f64|q64|all] [--callgrind-out-file=PATTERN]").emit_error();
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const char* preset = "all";
  bool preset_given = false;
  const char* pattern = "callgrind.out.%p";
  constexpr const char* kOutOption = "--callgrind-out-file=";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], kOutOption, std::strlen(kOutOption)) == 0) {
      pattern = argv[i] + std::strlen(kOutOption);
    } else if (argv[i][0] != '-' && !preset_given) {
      preset = argv[i];
      preset_given = true;
    } else {
      return usage();
    }
  }
  const bool all = std::strcmp(preset, "all") == 0;
  const bool f32 = all || std::strcmp(preset, "f32") == 0;
  const bool f64 = all || std::strcmp(preset, "f64") == 0;
  const bool q64 = all || std::strcmp(preset, "q64") == 0;
  if (!f32 && !f64 && !q64) {
    return usage();
  }
  if (RUNNING_ON_VALGRIND == 0) {
    sins::golden::Line err;
    err.text("sins_cycle_cost: counts instructions with callgrind; run it as").emit_error();
    err.text("  valgrind --tool=callgrind ").text(argv[0]).text(" ").text(preset).emit_error();
    return 2;
  }
  if (!set_out_pattern(pattern)) {
    sins::golden::Line err;
    err.text("sins_cycle_cost: bad --callgrind-out-file pattern ").text(pattern).emit_error();
    return 2;
  }
  if (check_counter() != 0) {
    return 1;
  }
  int rc = 0;
  if (f32) {
    rc |= run_preset<sins::nav::PresetF32>(host_budgets[0]);
  }
  if (f64) {
    rc |= run_preset<sins::nav::PresetF64>(host_budgets[1]);
  }
  if (q64) {
    rc |= run_preset<sins::nav::PresetQ64>(host_budgets[2]);
  }
  return rc;
}
