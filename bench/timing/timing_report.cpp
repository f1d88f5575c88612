// sins_timing_report: writes docs/timing.md from the files that bench/timing/timing_doc.cmake
// collects (the `timing-doc` target). It measures nothing itself; every figure of the page comes
// from these inputs:
//
//   sins_timing_report --markdown FILE
//       --host-cost FILE          sins_cycle_cost under callgrind (x86-64 instruction counts)
//       --m4-cost FILE...         sins_cycle_cost_<preset> under qemu -icount (one per preset)
//       [--m4-estimate FILE]      the standard output of bench/m4_estimate/estimate.sh
//       [--m4-estimate-missing TEXT]  why there is no estimate (the page says "not measured")
//       --bench FILE              sins_bench --benchmark_filter=cycle/ --benchmark_format=json
//       --rt FILE [--rt-loadavg FILE] ...  `sins rt --stats` of each run, and /proc/loadavg as
//                                 read just before that run
//       --cpuinfo FILE            a copy of /proc/cpuinfo
//       --meta FILE               "key: value" lines: date, tools, flags, run settings
//
// The cycle-cost lines are those of bench/cycle_cost/cycle_cost.hpp:
//   counter: ...
//   cycle PRESET SCHEME MOTION ARRIVAL bytes=N steps=S decode=.. filter=.. compensate=.. step=..
//         output=.. whole=..
//   worst PRESET SCHEME whole=.. case=MOTION/ARRIVAL step_min=.. step_max=.. budget=.. ok|over
//         ceiling=.. ok|over
// Status 0 when the page is written, 1 when an input is missing, malformed or incomplete (nothing
// is written then), 2 on a usage error.
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what);
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    fail(fmt::format("{}: cannot be read", path));
  }
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') {
      ++i;
    }
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ') {
      ++i;
    }
    if (i > start) {
      out.emplace_back(s.substr(start, i - start));
    }
  }
  return out;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

std::uint64_t parse_count(const std::string& text, const std::string& where) {
  if (text.empty() ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    fail(fmt::format("{}: '{}' is not a count", where, text));
  }
  return std::stoull(text);
}

double parse_number(const std::string& text, const std::string& where) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) {
      return v;
    }
  } catch (const std::exception&) {
  }
  fail(fmt::format("{}: '{}' is not a number", where, text));
}

// Digits in groups of three, separated by spaces (docs' convention: "6 561").
std::string grouped(std::uint64_t v) {
  std::string digits = std::to_string(v);
  std::string out;
  const std::size_t n = digits.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && (n - i) % 3 == 0) {
      out += ' ';
    }
    out += digits[i];
  }
  return out;
}

std::string fixed(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (starts_with(s, "-")) {
    s = "−" + s.substr(1);
  }
  return s;
}

// --- cycle-cost lines ---------------------------------------------------------------------------

constexpr std::array<const char*, 5> kStages = {"decode", "filter", "compensate", "step", "output"};

struct CycleLine {
  std::string preset, scheme, motion, arrival;
  std::uint64_t bytes = 0;
  std::uint64_t steps = 0;
  std::array<std::uint64_t, kStages.size()> stage{};
  std::uint64_t whole = 0;
};

struct WorstLine {
  std::string preset, scheme, motion, arrival;
  std::uint64_t whole = 0;
  std::uint64_t step_min = 0;
  std::uint64_t step_max = 0;
  std::uint64_t budget = 0;
  std::uint64_t ceiling = 0;
  bool ceiling_ok = false;
};

// The key=value words of a line (the first `skip` words are positional).
std::map<std::string, std::string> key_values(const std::vector<std::string>& words,
                                              std::size_t skip) {
  std::map<std::string, std::string> kv;
  for (std::size_t k = skip; k < words.size(); ++k) {
    const std::size_t eq = words[k].find('=');
    if (eq != std::string::npos) {
      kv[words[k].substr(0, eq)] = words[k].substr(eq + 1);
    }
  }
  return kv;
}

std::string need(const std::map<std::string, std::string>& kv, const std::string& key,
                 const std::string& where) {
  const auto it = kv.find(key);
  if (it == kv.end()) {
    fail(fmt::format("{}: no {}=", where, key));
  }
  return it->second;
}

// The counts of one target: every cycle line and worst line, the counter self-check's text.
struct CostData {
  std::string target;
  std::vector<std::string> counter;  // the distinct counter lines, without "counter: "
  std::vector<CycleLine> cycles;
  std::vector<WorstLine> worst;

  [[nodiscard]] const CycleLine* find(const std::string& preset, const std::string& scheme,
                                      const std::string& motion, const std::string& arrival) const {
    for (const CycleLine& c : cycles) {
      if (c.preset == preset && c.scheme == scheme && c.motion == motion && c.arrival == arrival) {
        return &c;
      }
    }
    return nullptr;
  }
  [[nodiscard]] const WorstLine* find_worst(const std::string& preset,
                                            const std::string& scheme) const {
    for (const WorstLine& w : worst) {
      if (w.preset == preset && w.scheme == scheme) {
        return &w;
      }
    }
    return nullptr;
  }
};

void parse_cost_file(const std::string& path, CostData& data) {
  const std::vector<std::string> lines = read_lines(path);
  std::size_t n_cycles = 0;
  std::size_t n_worst = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const std::string where = fmt::format("{}:{}", path, i + 1);
    if (starts_with(line, "counter: ")) {
      const std::string text = line.substr(9);
      if (std::find(data.counter.begin(), data.counter.end(), text) == data.counter.end()) {
        data.counter.push_back(text);
      }
      continue;
    }
    const std::vector<std::string> w = split_words(line);
    if (w.empty()) {
      continue;
    }
    if (w[0] == "cycle") {
      if (w.size() < 5) {
        fail(fmt::format("{}: a cycle line without preset, scheme, motion and arrival", where));
      }
      const auto kv = key_values(w, 5);
      CycleLine c;
      c.preset = w[1];
      c.scheme = w[2];
      c.motion = w[3];
      c.arrival = w[4];
      c.bytes = parse_count(need(kv, "bytes", where), where);
      c.steps = parse_count(need(kv, "steps", where), where);
      for (std::size_t k = 0; k < kStages.size(); ++k) {
        c.stage[k] = parse_count(need(kv, kStages[k], where), where);
      }
      c.whole = parse_count(need(kv, "whole", where), where);
      data.cycles.push_back(c);
      ++n_cycles;
    } else if (w[0] == "worst") {
      if (w.size() < 3) {
        fail(fmt::format("{}: a worst line without preset and scheme", where));
      }
      const auto kv = key_values(w, 3);
      WorstLine x;
      x.preset = w[1];
      x.scheme = w[2];
      x.whole = parse_count(need(kv, "whole", where), where);
      const std::string cs = need(kv, "case", where);
      const std::size_t slash = cs.find('/');
      if (slash == std::string::npos) {
        fail(fmt::format("{}: case={} is not MOTION/ARRIVAL", where, cs));
      }
      x.motion = cs.substr(0, slash);
      x.arrival = cs.substr(slash + 1);
      x.step_min = parse_count(need(kv, "step_min", where), where);
      x.step_max = parse_count(need(kv, "step_max", where), where);
      x.budget = parse_count(need(kv, "budget", where), where);
      x.ceiling = parse_count(need(kv, "ceiling", where), where);
      x.ceiling_ok = w.back() == "ok";
      data.worst.push_back(x);
      ++n_worst;
    }
  }
  if (data.counter.empty() || n_cycles == 0 || n_worst == 0) {
    fail(
        fmt::format("{}: expected a counter line, cycle lines and worst lines ({} cycle, {} "
                    "worst lines found)",
                    path, n_cycles, n_worst));
  }
}

// The read overhead a counter line states ("read overhead N instructions").
std::optional<std::uint64_t> read_overhead(const CostData& d) {
  static const std::regex re("read overhead ([0-9]+) instructions");
  std::optional<std::uint64_t> v;
  for (const std::string& line : d.counter) {
    std::smatch m;
    if (std::regex_search(line, m, re)) {
      const std::uint64_t x = std::stoull(m[1].str());
      if (v && *v != x) {
        return std::nullopt;
      }
      v = x;
    }
  }
  return v;
}

// --- the Cortex-M4 estimate ---------------------------------------------------------------------

struct EstimateWorst {
  std::string kind;  // "worst" (by estimated cycles) or "worst-instructions"
  std::string preset, scheme, motion, arrival;
  std::uint64_t instructions = 0;
  std::uint64_t cycles = 0;
  double time_us = 0.0;
  double headroom_pct = 0.0;
  double period_us = 0.0;
  double clock_mhz = 0.0;
  std::uint64_t cycles_p3 = 0;
  double time_p3_us = 0.0;
  double headroom_p3_pct = 0.0;
};

// One function's instructions in a scheme's worst cycle (a `profile` line).
struct ProfileRow {
  std::string preset, scheme, motion, arrival;
  std::uint64_t instructions = 0;
  std::string function;
};

struct EstimateData {
  std::vector<std::string> model;  // the `model` lines, without "model "
  std::vector<ProfileRow> profile;
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> cycles;  // key: instr, cycles
  std::vector<EstimateWorst> worst;
  std::vector<std::string> runs;  // the `run` lines
  std::uint64_t checked = 0;      // cycle lines whose traced count equals whole=
  std::uint64_t check_of = 0;

  static std::string key(const std::string& preset, const std::string& scheme,
                         const std::string& motion, const std::string& arrival) {
    return preset + ' ' + scheme + ' ' + motion + ' ' + arrival;
  }
  [[nodiscard]] const EstimateWorst* find_worst(const std::string& preset,
                                                const std::string& scheme) const {
    for (const EstimateWorst& w : worst) {
      if (w.kind == "worst" && w.preset == preset && w.scheme == scheme) {
        return &w;
      }
    }
    return nullptr;
  }
};

EstimateData parse_estimate(const std::string& path) {
  static const std::regex worst_re(
      R"(^(worst|worst-instructions) (\S+) (\S+) case=([^/ ]+)/(\S+) instructions=([0-9]+) )"
      R"(cycles=([0-9]+) time_us=(-?[0-9.]+) headroom=(-?[0-9.]+)% \(of ([0-9.]+) us at )"
      R"(([0-9.]+) MHz; P=3: cycles=([0-9]+) time_us=(-?[0-9.]+) headroom=(-?[0-9.]+)%\)$)");
  static const std::regex check_re(R"(^check instructions equal whole= on ([0-9]+) of ([0-9]+) )");
  static const std::regex profile_re(
      R"(^profile (\S+) (\S+) case=([^/ ]+)/(\S+) instructions=([0-9]+) function (.+)$)");
  EstimateData e;
  const std::vector<std::string> lines = read_lines(path);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const std::string where = fmt::format("{}:{}", path, i + 1);
    if (starts_with(line, "model ")) {
      e.model.push_back(line.substr(6));
    } else if (starts_with(line, "estimate ")) {
      const std::vector<std::string> w = split_words(line);
      if (w.size() < 7) {
        fail(fmt::format("{}: an estimate line without its case", where));
      }
      const auto kv = key_values(w, 5);
      e.cycles[EstimateData::key(w[1], w[2], w[3], w[4])] = {
          parse_count(need(kv, "instructions", where), where),
          parse_count(need(kv, "cycles", where), where)};
    } else if (starts_with(line, "worst")) {
      std::smatch m;
      if (!std::regex_match(line, m, worst_re)) {
        fail(fmt::format("{}: a worst line not understood: {}", where, line));
      }
      EstimateWorst x;
      x.kind = m[1].str();
      x.preset = m[2].str();
      x.scheme = m[3].str();
      x.motion = m[4].str();
      x.arrival = m[5].str();
      x.instructions = std::stoull(m[6].str());
      x.cycles = std::stoull(m[7].str());
      x.time_us = parse_number(m[8].str(), where);
      x.headroom_pct = parse_number(m[9].str(), where);
      x.period_us = parse_number(m[10].str(), where);
      x.clock_mhz = parse_number(m[11].str(), where);
      x.cycles_p3 = std::stoull(m[12].str());
      x.time_p3_us = parse_number(m[13].str(), where);
      x.headroom_p3_pct = parse_number(m[14].str(), where);
      e.worst.push_back(x);
    } else if (starts_with(line, "run ")) {
      e.runs.push_back(line.substr(4));
    } else if (starts_with(line, "profile ")) {
      std::smatch m;
      if (!std::regex_match(line, m, profile_re)) {
        fail(fmt::format("{}: a profile line not understood: {}", where, line));
      }
      e.profile.push_back(
          {m[1].str(), m[2].str(), m[3].str(), m[4].str(), std::stoull(m[5].str()), m[6].str()});
    } else {
      std::smatch m;
      if (std::regex_search(line, m, check_re)) {
        e.checked += std::stoull(m[1].str());
        e.check_of += std::stoull(m[2].str());
      }
    }
  }
  if (e.model.empty() || e.cycles.empty() || e.worst.empty()) {
    fail(fmt::format("{}: expected model, estimate and worst lines (estimate.sh's output)", path));
  }
  return e;
}

// --- Google Benchmark ---------------------------------------------------------------------------

struct BenchRow {
  double p50 = 0.0;
  double p999 = 0.0;
  double max = 0.0;
  double mean = 0.0;
  std::uint64_t iterations = 0;
  std::string error;
};

struct BenchData {
  Json context;
  std::optional<BenchRow> timer;
  // preset -> scheme -> stage, in the order of the file.
  std::vector<std::string> presets, schemes, stages;
  std::map<std::string, BenchRow> rows;  // "preset/scheme/stage"
};

BenchRow bench_row(const Json& b, const std::string& where) {
  BenchRow r;
  r.iterations = b.value("iterations", std::uint64_t{0});
  if (b.value("error_occurred", false)) {
    r.error = b.value("error_message", std::string("error"));
    return r;
  }
  for (const char* k : {"p50_ns", "p999_ns", "max_ns", "mean_ns"}) {
    if (!b.contains(k) || !b[k].is_number()) {
      fail(fmt::format("{}: {} has no counter {}", where, b.value("name", "?"), k));
    }
  }
  r.p50 = b["p50_ns"].get<double>();
  r.p999 = b["p999_ns"].get<double>();
  r.max = b["max_ns"].get<double>();
  r.mean = b["mean_ns"].get<double>();
  return r;
}

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) {
    v.push_back(s);
  }
}

BenchData parse_bench(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    fail(fmt::format("{}: cannot be read", path));
  }
  Json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    fail(fmt::format("{}: not JSON ({})", path, e.what()));
  }
  BenchData d;
  d.context = j.value("context", Json::object());
  if (!j.contains("benchmarks") || !j["benchmarks"].is_array()) {
    fail(fmt::format("{}: no \"benchmarks\" array", path));
  }
  for (const Json& b : j["benchmarks"]) {
    if (b.value("run_type", std::string("iteration")) != "iteration") {
      continue;
    }
    const std::string name = b.value("name", std::string());
    std::vector<std::string> parts;
    std::stringstream ss(name);
    for (std::string p; std::getline(ss, p, '/');) {
      parts.push_back(p);
    }
    if (parts.size() < 2 || parts[0] != "cycle") {
      continue;
    }
    if (parts[1] == "timer-overhead") {
      d.timer = bench_row(b, path);
      continue;
    }
    if (parts.size() < 4 || starts_with(parts[3], "iterations:")) {
      fail(fmt::format("{}: benchmark name not understood: {}", path, name));
    }
    add_unique(d.presets, parts[1]);
    add_unique(d.schemes, parts[2]);
    add_unique(d.stages, parts[3]);
    d.rows[parts[1] + '/' + parts[2] + '/' + parts[3]] = bench_row(b, path);
  }
  if (!d.timer || d.rows.empty()) {
    fail(fmt::format("{}: no cycle/ benchmarks, or no cycle/timer-overhead", path));
  }
  return d;
}

// --- sins rt ------------------------------------------------------------------------------------

struct RtRun {
  std::string path;
  Json stats;
  std::string loadavg;  // the 1-minute load average before the run, if recorded
};

RtRun parse_rt(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    fail(fmt::format("{}: cannot be read (did the sins rt run write its --stats?)", path));
  }
  RtRun r;
  r.path = path;
  try {
    in >> r.stats;
  } catch (const std::exception& e) {
    fail(fmt::format("{}: not JSON ({})", path, e.what()));
  }
  for (const char* k : {"preset", "scheme", "cycles", "late_ticks", "steps", "cycle_time_ns"}) {
    if (!r.stats.contains(k)) {
      fail(fmt::format("{}: no \"{}\"", path, k));
    }
  }
  for (const char* k : {"p50", "p99_9", "max"}) {
    if (!r.stats["cycle_time_ns"].contains(k)) {
      fail(fmt::format("{}: no cycle_time_ns.{}", path, k));
    }
  }
  return r;
}

// --- the machine and the run
// ----------------------------------------------------------------------

struct Machine {
  std::string model;
  std::uint64_t cores = 0;
};

Machine parse_cpuinfo(const std::string& path) {
  Machine m;
  for (const std::string& line : read_lines(path)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) {
      continue;
    }
    std::string key = line.substr(0, colon);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) {
      key.pop_back();
    }
    std::string value = line.substr(colon + 1);
    while (!value.empty() && value.front() == ' ') {
      value.erase(0, 1);
    }
    if (key == "processor") {
      ++m.cores;
    } else if (key == "model name" && m.model.empty()) {
      m.model = value;
    }
  }
  if (m.cores == 0) {
    fail(fmt::format("{}: no processor lines (not a copy of /proc/cpuinfo?)", path));
  }
  if (m.model.empty()) {
    m.model = "(no model name in /proc/cpuinfo)";
  }
  return m;
}

std::map<std::string, std::string> parse_meta(const std::string& path) {
  std::map<std::string, std::string> meta;
  for (const std::string& line : read_lines(path)) {
    const std::size_t colon = line.find(": ");
    if (colon != std::string::npos) {
      meta[line.substr(0, colon)] = line.substr(colon + 2);
    }
  }
  return meta;
}

// --- the page
// ---------------------------------------------------------------------------------------

struct Inputs {
  CostData host;
  CostData m4;
  std::optional<EstimateData> estimate;
  std::string estimate_missing;
  BenchData bench;
  std::vector<RtRun> rt;
  Machine machine;
  std::map<std::string, std::string> meta;
};

std::string meta(const Inputs& in, const std::string& key) {
  const auto it = in.meta.find(key);
  return it == in.meta.end() || it->second.empty() ? "(not recorded)" : it->second;
}

// The presets, schemes, motions and arrivals in the order the host run printed them.
struct Axes {
  std::vector<std::string> presets, schemes, motions, arrivals;
};

Axes axes_of(const CostData& d) {
  Axes a;
  for (const CycleLine& c : d.cycles) {
    add_unique(a.presets, c.preset);
    add_unique(a.schemes, c.scheme);
    add_unique(a.motions, c.motion);
    add_unique(a.arrivals, c.arrival);
  }
  return a;
}

// Every target has every case of every preset and scheme, and a worst line for each.
void check_complete(const CostData& d, const Axes& a) {
  for (const std::string& p : a.presets) {
    for (const std::string& s : a.schemes) {
      for (const std::string& m : a.motions) {
        for (const std::string& r : a.arrivals) {
          if (d.find(p, s, m, r) == nullptr) {
            fail(fmt::format("{}: no cycle line for {} {} {} {}", d.target, p, s, m, r));
          }
        }
      }
      if (d.find_worst(p, s) == nullptr) {
        fail(fmt::format("{}: no worst line for {} {}", d.target, p, s));
      }
    }
  }
}

// The cycle with the most whole instructions, as the worst line names it.
const CycleLine& worst_cycle(const CostData& d, const WorstLine& w) {
  const CycleLine* c = d.find(w.preset, w.scheme, w.motion, w.arrival);
  if (c == nullptr || c->whole != w.whole) {
    fail(
        fmt::format("{}: the worst line of {} {} names {}/{} with whole={}, which no cycle line "
                    "has",
                    d.target, w.preset, w.scheme, w.motion, w.arrival, w.whole));
  }
  return *c;
}

// Short descriptions of the cases of bench/cycle_cost/cycle_cost.hpp (which has their values).
constexpr std::pair<std::string_view, std::string_view> kMotionText[] = {
    {"zero", "at rest, no rates, no specific force"},
    {"max-rates", "the largest rates and accelerations of a tactical IMU, at speed"},
    {"pole", "at rest at the pole (Earth rate and gravity on the sensor)"},
    {"equator", "at rest on the equator"},
    {"saturating", "values just inside the q64 formats, which saturate its products"},
};

constexpr std::pair<std::string_view, std::string_view> kArrivalText[] = {
    {"frames-0", "nothing arrives: no step"},
    {"frames-1", "one frame: one step"},
    {"frames-2", "two frames, the most one cycle reads: two steps"},
    {"crc-failed", "two frames whose CRC fails: no step"},
    {"crc-failed+frame", "a frame whose CRC fails, then a good one: two steps (one held)"},
    {"garbage", "two frames' worth of noise without a frame: no step"},
    {"sync-storm", "two frames' worth of sync words, a frame start at every other byte"},
    {"spike", "the frame in which the outlier filter replaces a spike: one step"},
    {"lost-frames", "two frames after a sequence gap: two held-sample steps, a backlog left"},
    {"backlog", "the cycle after lost-frames, nothing new: two held-sample steps"},
};

template <std::size_t N>
std::string_view text_of(const std::pair<std::string_view, std::string_view> (&table)[N],
                         const std::string& name) {
  for (const auto& [key, text] : table) {
    if (key == name) {
      return text;
    }
  }
  return "";
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    out += (k == 0 ? "" : sep) + v[k];
  }
  return out;
}

std::string code_list(const std::vector<std::string>& v) {
  std::vector<std::string> c;
  c.reserve(v.size());
  for (const std::string& s : v) {
    c.push_back('`' + s + '`');
  }
  return join(c, ", ");
}

void method_section(std::string& o, const Inputs& in, const Axes& a) {
  const std::optional<std::uint64_t> host_read = read_overhead(in.host);
  const std::optional<std::uint64_t> m4_read = read_overhead(in.m4);
  fmt::format_to(std::back_inserter(o), "## Method\n\n");
  fmt::format_to(std::back_inserter(o), "### Exact instruction counts\n\n");
  fmt::format_to(std::back_inserter(o),
                 "- **x86-64**: `sins_cycle_cost` (`bench/cycle_cost/host_main.cpp`) under "
                 "`valgrind --tool=callgrind` ({}), built by {} with `{}` ({}). Each counter read "
                 "during a measured cycle has callgrind dump the count since the previous read "
                 "(a part file) and adds it to a total, so a difference of two reads is the "
                 "exact instruction count between them plus the read's own instructions. The "
                 "program's self-check: \"{}\".\n",
                 meta(in, "valgrind"), meta(in, "host_compiler"), meta(in, "host_flags"),
                 meta(in, "host_build_type"), join(in.host.counter, "; "));
  fmt::format_to(
      std::back_inserter(o),
      "- **Cortex-M4F**: `sins_cycle_cost_<preset>` (`firmware/cycle_cost/main.cpp`), "
      "built by {} with `{}` ({}), on `qemu-system-arm -M mps2-an386` ({}) with `-icount "
      "shift={}`: qemu's virtual clock, and SysTick with it, advances a fixed time per "
      "instruction, and the firmware turns SysTick counts into instructions with a "
      "rounding that is exact for every span it measures. The program's self-check "
      "on runs of NOPs: \"{}\".\n",
      meta(in, "m4_compiler"), meta(in, "m4_flags"), meta(in, "m4_build_type"), meta(in, "qemu"),
      meta(in, "m4_icount_shift"), join(in.m4.counter, "; "));
  if (host_read && m4_read) {
    fmt::format_to(std::back_inserter(o),
                   "- A counter read costs {} instructions on x86-64 and {} on the Cortex-M4F. "
                   "Every counter difference below includes one read.\n",
                   *host_read, *m4_read);
  }
  fmt::format_to(std::back_inserter(o),
                 "- The counts are deterministic: the same build gives the same counts on every "
                 "run. The tests `cycle_cost.host.{{{}}}` (`test` workflow) and "
                 "`cycle_cost.m4.{{{}}}` (`cortex-m4` workflow) run the same programs. They fail "
                 "when the counter is not exact, when a case does not do what it names, or when "
                 "the worst whole cycle of a scheme exceeds the preset's ceiling, or when the "
                 "step does not cost the same on every case (required everywhere except the "
                 "Cortex-M4F's f64).\n\n",
                 join(a.presets, ","), join(a.presets, ","));

  fmt::format_to(std::back_inserter(o), "### Stages\n\n");
  fmt::format_to(std::back_inserter(o),
                 "The stage counts are `NavCycle`'s own timing records (`CycleTiming::last`, "
                 "`docs/nav-cycle.md`):\n\n"
                 "- **decode**: the streaming parser over the bytes received, and each complete "
                 "frame's values into the preset's formats;\n"
                 "- **filter**: the outlier filter, once per sample period;\n"
                 "- **compensate**: calibration, sensor-to-body axes and size effect, once per "
                 "stepped sample;\n"
                 "- **step**: the navigation step, once per stepped sample;\n"
                 "- **output**: the navigator's outputs and the encoded navigation frame;\n"
                 "- **whole**: counted around `NavCycle::run`, so it also holds the upkeep of "
                 "the timing records.\n\n"
                 "Each stage is one counter difference, except filter, compensate and step, "
                 "which add one difference per sample period: in a two-step cycle each of them "
                 "includes two counter reads.\n\n");

  fmt::format_to(std::back_inserter(o), "### Cases\n\n");
  fmt::format_to(std::back_inserter(o),
                 "A case is a motion and an arrival (`bench/cycle_cost/cycle_cost.hpp` has their "
                 "values). Each starts from a fresh cycle, runs one-frame warm-up cycles until "
                 "the outlier filter is armed and the scheme's history is full, and then counts "
                 "its measured cycle. {} motions × {} arrivals = {} cases per preset and scheme; "
                 "schemes {}.\n\n",
                 a.motions.size(), a.arrivals.size(), a.motions.size() * a.arrivals.size(),
                 code_list(a.schemes));
  o += "| motion | the constant sample every frame carries |\n|---|---|\n";
  for (const std::string& m : a.motions) {
    fmt::format_to(std::back_inserter(o), "| `{}` | {} |\n", m, text_of(kMotionText, m));
  }
  o += "\n| arrival | what the measured cycle receives |\n|---|---|\n";
  for (const std::string& r : a.arrivals) {
    fmt::format_to(std::back_inserter(o), "| `{}` | {} |\n", r, text_of(kArrivalText, r));
  }
  o += "\n";
}

std::string stage_cells(const CycleLine& c) {
  std::string s;
  for (std::uint64_t v : c.stage) {
    s += " " + grouped(v) + " |";
  }
  return s + " " + grouped(c.whole) + " |";
}

std::string step_range(const WorstLine& w) {
  if (w.step_min == w.step_max) {
    return fmt::format("{} (constant)", grouped(w.step_min));
  }
  return fmt::format("{} to {} (max/min = {})", grouped(w.step_min), grouped(w.step_max),
                     fixed(static_cast<double>(w.step_max) / static_cast<double>(w.step_min), 3));
}

void counts_section(std::string& o, const Inputs& in, const Axes& a) {
  fmt::format_to(std::back_inserter(o), "## Instructions per cycle\n\n");
  o += "Counts in instructions. *One frame* is the `zero` motion's `frames-1` cycle, *two frames* "
       "its `frames-2` cycle, *worst* the largest whole cycle over every case on that target. "
       "*Step per navigation step* is the step stage divided by the steps taken, over every "
       "cycle that stepped.\n\n";

  // Where the step costs the same on every case.
  std::vector<std::string> constant;
  std::vector<std::string> varying;
  for (const CostData* d : {&in.host, &in.m4}) {
    for (const std::string& p : a.presets) {
      bool same = true;
      double lo = 0.0;
      double hi = 0.0;
      for (const std::string& s : a.schemes) {
        const WorstLine* w = d->find_worst(p, s);
        same = same && w->step_min == w->step_max;
        const double r = static_cast<double>(w->step_max) / static_cast<double>(w->step_min);
        lo = lo == 0.0 ? r : std::min(lo, r);
        hi = std::max(hi, r);
      }
      const std::string label = d->target + " " + p;
      if (same) {
        constant.push_back(label);
      } else {
        varying.push_back(fmt::format("{} (max/min {} to {} over the schemes)", label, fixed(lo, 3),
                                      fixed(hi, 3)));
      }
    }
  }
  fmt::format_to(std::back_inserter(o),
                 "The step costs the same on every case (max/min = {}) on: {}.", fixed(1.0, 3),
                 constant.empty() ? "none" : join(constant, ", "));
  if (!varying.empty()) {
    fmt::format_to(std::back_inserter(o), " It varies on: {}.", join(varying, "; "));
    const bool m4_f64 = std::any_of(varying.begin(), varying.end(), [&](const std::string& v) {
      return starts_with(v, in.m4.target + " f64");
    });
    if (m4_f64) {
      o += " The Cortex-M4F's FPU is single precision, so `f64` runs binary64 arithmetic in "
           "software routines, whose instruction counts depend on the operands.";
    }
  }
  o += "\n\n";

  for (const std::string& p : a.presets) {
    for (const std::string& s : a.schemes) {
      fmt::format_to(std::back_inserter(o), "### {}, {}\n\n", p, s);
      o += "| cycle | target |";
      for (const char* st : kStages) {
        o += fmt::format(" {} |", st);
      }
      o += " whole |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
      const auto row = [&](const std::string& label, const CostData& d, const CycleLine& c) {
        fmt::format_to(std::back_inserter(o), "| {} | {} |{}\n", label, d.target, stage_cells(c));
      };
      for (const auto& [label, arrival] :
           {std::pair<std::string, std::string>{"one frame", "frames-1"},
            std::pair<std::string, std::string>{"two frames", "frames-2"}}) {
        for (const CostData* d : {&in.host, &in.m4}) {
          const CycleLine* c = d->find(p, s, "zero", arrival);
          if (c == nullptr) {
            fail(fmt::format("{}: no zero/{} cycle of {} {}", d->target, arrival, p, s));
          }
          row(label, *d, *c);
        }
      }
      for (const CostData* d : {&in.host, &in.m4}) {
        const WorstLine& w = *d->find_worst(p, s);
        row(fmt::format("worst: `{}/{}`", w.motion, w.arrival), *d, worst_cycle(*d, w));
      }
      const WorstLine& wh = *in.host.find_worst(p, s);
      const WorstLine& wm = *in.m4.find_worst(p, s);
      fmt::format_to(std::back_inserter(o), "\nStep per navigation step: {} {}; {} {}.\n\n",
                     in.host.target, step_range(wh), in.m4.target, step_range(wm));
    }
  }

  // The parser's cost per received byte of noise.
  const std::string s0 = a.schemes.front();
  o += fmt::format(
      "### Decode per received byte\n\n"
      "The decode stage divided by the bytes received, `zero` motion, scheme `{}`: a whole frame "
      "(`frames-1`) and two frames' worth of noise (`garbage`, `sync-storm`).\n\n"
      "| target | preset | frame: decode | per byte | garbage: per byte | sync-storm: per byte "
      "|\n|---|---|---:|---:|---:|---:|\n",
      s0);
  for (const CostData* d : {&in.host, &in.m4}) {
    for (const std::string& p : a.presets) {
      const auto per_byte = [&](const std::string& arrival) {
        const CycleLine* c = d->find(p, s0, "zero", arrival);
        if (c == nullptr || c->bytes == 0) {
          return std::string("–");
        }
        return fixed(static_cast<double>(c->stage[0]) / static_cast<double>(c->bytes), 1);
      };
      const CycleLine* f = d->find(p, s0, "zero", "frames-1");
      fmt::format_to(std::back_inserter(o), "| {} | {} | {} | {} | {} | {} |\n", d->target, p,
                     f != nullptr ? grouped(f->stage[0]) : "–", per_byte("frames-1"),
                     per_byte("garbage"), per_byte("sync-storm"));
    }
  }
  o += "\n";
}

// For each scheme over its budget: its worst cycle split into the part paid once per cycle and the
// part paid per sample period stepped, and the per-sample part that would fit the budget.
void gap_table(std::string& o, const Inputs& in, const Axes& a) {
  o += "#### What a budget leaves each sample period\n\n"
       "A worst cycle is a part paid once per cycle (decode, output and the upkeep of the timing "
       "records: the whole count less the three stages below) and a part paid once per sample "
       "period stepped (filter, compensate, step). For the budget to hold on the same case, the "
       "part per sample period may be at most (budget − part per cycle) / steps. Each scheme "
       "over its budget:\n\n"
       "| preset | scheme | worst case | steps | per cycle | per sample period | of it, the step "
       "| per sample period within budget | change needed |\n"
       "|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& p : a.presets) {
    for (const std::string& s : a.schemes) {
      const WorstLine& w = *in.m4.find_worst(p, s);
      if (w.whole <= w.budget) {
        continue;
      }
      const CycleLine& c = worst_cycle(in.m4, w);
      if (c.steps == 0) {
        fmt::format_to(std::back_inserter(o),
                       "| {} | {} | `{}/{}` | 0 | {} | – | – | none: the cycle steps no sample | – "
                       "|\n",
                       p, s, w.motion, w.arrival, grouped(c.whole));
        continue;
      }
      const std::uint64_t per_samples = c.stage[1] + c.stage[2] + c.stage[3];
      const std::uint64_t per_cycle = c.whole - per_samples;
      const double per_sample = static_cast<double>(per_samples) / static_cast<double>(c.steps);
      const double step = static_cast<double>(c.stage[3]) / static_cast<double>(c.steps);
      std::string allowed = "none: the part per cycle exceeds the budget";
      std::string change = "–";
      if (w.budget > per_cycle) {
        const double fit = static_cast<double>(w.budget - per_cycle) / static_cast<double>(c.steps);
        allowed = grouped(static_cast<std::uint64_t>(fit));
        change = fixed(100.0 * (fit / per_sample - 1.0), 0) + " %";
      }
      fmt::format_to(std::back_inserter(o), "| {} | {} | `{}/{}` | {} | {} | {} | {} | {} | {} |\n",
                     p, s, w.motion, w.arrival, c.steps, grouped(per_cycle),
                     grouped(static_cast<std::uint64_t>(per_sample)),
                     grouped(static_cast<std::uint64_t>(step)), allowed, change);
    }
  }
  o += "\n";
}

void budget_section(std::string& o, const Inputs& in, const Axes& a) {
  o += "## Cortex-M4F budgets\n\n"
       "The whole cycle's worst case on the Cortex-M4F against the budgets in instructions "
       "(`sins::cost::m4_budgets`, `bench/cycle_cost/cycle_cost.hpp`). The tests hold each "
       "preset to its ceiling, so that the cost can only come down.\n\n"
       "| preset | scheme | worst case | instructions | budget | measured / budget | status | "
       "test ceiling |\n|---|---|---|---:|---:|---:|---|---:|\n";
  for (const std::string& p : a.presets) {
    for (const std::string& s : a.schemes) {
      const WorstLine& w = *in.m4.find_worst(p, s);
      const double ratio =
          w.budget == 0 ? 0.0 : static_cast<double>(w.whole) / static_cast<double>(w.budget);
      fmt::format_to(std::back_inserter(o), "| {} | {} | `{}/{}` | {} | {} | {} | {} | {} ({}) |\n",
                     p, s, w.motion, w.arrival, grouped(w.whole), grouped(w.budget),
                     fixed(ratio, 3), w.whole <= w.budget ? "met" : "not met", grouped(w.ceiling),
                     w.ceiling_ok ? "within" : "exceeded");
    }
  }
  o += "\n";
  // Which presets meet their budget with every scheme.
  const auto preset_met = [&](const std::string& p) {
    for (const std::string& s : a.schemes) {
      const WorstLine& w = *in.m4.find_worst(p, s);
      if (w.whole > w.budget) {
        return false;
      }
    }
    return true;
  };
  const auto listed = [&](const std::string& p) {
    return std::find(a.presets.begin(), a.presets.end(), p) != a.presets.end();
  };
  const std::string f32_text =
      "the two steps, the filter and the compensation twice, the byte-by-byte hunt for the frame "
      "after a failed one, and the output stage, whose six atan2 (a quotient, a table of "
      "atan(j/128) and a short series; `docs/math-accuracy.md`) and one sincos run in binary32.";
  const std::string f64_text =
      "the step and the output stage. Their binary64 arithmetic runs in software on the "
      "single-precision FPU: the addition in Thumb-2 assembly "
      "(`platform/cortex-m/aeabi_binary64.cpp`), the multiplication from a Thumb-2 path for "
      "normal operands and zeros and the division from a reciprocal path for normal operands "
      "(`sins::platform::soft_binary64::divide_normal`), each in front of the run-time library's "
      "routine, the square root in integer arithmetic (two Karatsuba steps). The output stage "
      "computes the frame's binary32 fields (velocity and angles) on the FPU in binary32 "
      "(`sins::nav::frame_outputs`); the frame's latitude and longitude are binary64, so their "
      "two atan2 and one square root stay in software.";
  const std::string q64_text =
      "the step and the compensation, which are products, sums of products and saturating "
      "additions of 64-bit fixed-point numbers: on the Cortex-M4F the exact 128-bit products from "
      "UMULL and UMAAL, summed, rounded once and saturated, and the additions with their overflow "
      "from the V flag, in assembly (`kernel/include/sins/scalar/fixed.hpp`), a few hundred "
      "operations per step. The output stage computes the frame's binary32 fields (velocity and "
      "angles) on the FPU in binary32 (`sins::nav::frame_outputs`); the frame's latitude and "
      "longitude stay in fixed point (two atan2 and one square root).";
  const std::pair<std::string, const std::string*> texts[] = {
      {"f32", &f32_text}, {"f64", &f64_text}, {"q64", &q64_text}};
  std::string missed;
  std::string met;
  for (const auto& [p, text] : texts) {
    if (!listed(p)) {
      continue;
    }
    if (preset_met(p)) {
      met += fmt::format(
          "- **{}** meets its budget with every scheme. Where its worst cases spend most: {}\n", p,
          *text);
    } else {
      missed += fmt::format("- **{}**: {}\n", p, *text);
    }
  }
  if (!met.empty()) {
    o += "### Where the budgets are met\n\n" + met + "\n";
  }
  if (missed.empty()) {
    return;
  }
  o += "### Where the budgets are not met\n\n"
       "The worst cases are cycles that step twice (two frames, or a failed frame and the next "
       "one, or a backlog), which a 1 ms cycle must allow: the IMU's clock is not the cycle's, "
       "so some cycles receive two frames, and the backlog after lost frames is worked off at "
       "two steps per cycle (`docs/nav-cycle.md`). What each preset still spends, by the tables "
       "above:\n\n";
  o += missed;
  o += "\n";
  gap_table(o, in, a);
  o += "Meeting the budgets takes changes of design rather than of code generation: an output "
       "frame computed at a lower rate or spread over the cycles between frames, fewer products "
       "per step (shared terms, first-order "
       "updates where the error analysis allows them), and a fixed-point format with 32-bit "
       "words where the range analysis allows one. Each changes results, so each comes with its "
       "accuracy figures and an explicit update of the references.\n\n";
}

void estimate_section(std::string& o, const Inputs& in, const Axes& a) {
  o += "## Cortex-M4 core cycles (estimate)\n\n";
  if (!in.estimate) {
    fmt::format_to(std::back_inserter(o), "Not measured: {}\n\n", in.estimate_missing);
    return;
  }
  const EstimateData& e = *in.estimate;
  // The estimate traces the same firmware: its instruction counts must be the measured ones.
  for (const CycleLine& c : in.m4.cycles) {
    const auto it = e.cycles.find(EstimateData::key(c.preset, c.scheme, c.motion, c.arrival));
    if (it == e.cycles.end()) {
      fail(fmt::format("the estimate has no line for {} {} {} {}", c.preset, c.scheme, c.motion,
                       c.arrival));
    }
    if (it->second.first != c.whole) {
      fail(
          fmt::format("the estimate's trace of {} {} {} {} has {} instructions, the firmware "
                      "counted whole={}",
                      c.preset, c.scheme, c.motion, c.arrival, it->second.first, c.whole));
    }
  }
  const EstimateWorst* first = nullptr;
  for (const std::string& p : a.presets) {
    for (const std::string& s : a.schemes) {
      const EstimateWorst* w = e.find_worst(p, s);
      if (w == nullptr) {
        fail(fmt::format("the estimate has no worst line for {} {}", p, s));
      }
      first = first == nullptr ? w : first;
    }
  }
  if (first == nullptr) {
    fail("the estimate has no presets or schemes to report");
  }
  const double period_cycles = first->clock_mhz * first->period_us;
  fmt::format_to(std::back_inserter(o),
                 "An estimate, not a measurement. `sins_m4_estimate` (`bench/m4_estimate/`, run "
                 "by `estimate.sh`) reads qemu's trace of the same firmware runs, checks that the "
                 "traced instructions equal the firmware's `whole=` counts ({} of {} cycles "
                 "equal), and charges each executed instruction its Cortex-M4 time from the "
                 "Technical Reference Manual. The time is at {} MHz; the period of {} µs is "
                 "{} cycles there. *P = 3* charges every pipeline refill its largest time, an "
                 "upper bound of the model.\n\n",
                 e.checked, e.check_of, fixed(first->clock_mhz, 0), fixed(first->period_us, 0),
                 grouped(static_cast<std::uint64_t>(std::llround(period_cycles))));
  o += "| preset | scheme | one frame: cycles | worst case | instructions | core cycles | "
       "cycles per instruction | time | headroom | P = 3: cycles | time | headroom |\n"
       "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& p : a.presets) {
    for (const std::string& s : a.schemes) {
      const EstimateWorst& w = *e.find_worst(p, s);
      const auto one = e.cycles.find(EstimateData::key(p, s, "zero", "frames-1"));
      fmt::format_to(
          std::back_inserter(o),
          "| {} | {} | {} | `{}/{}` | {} | {} | {} | {} µs | {} % | {} | {} µs | {} % |\n", p, s,
          one == e.cycles.end() ? "–" : grouped(one->second.second), w.motion, w.arrival,
          grouped(w.instructions), grouped(w.cycles),
          fixed(static_cast<double>(w.cycles) / static_cast<double>(w.instructions), 2),
          fixed(w.time_us, 1), fixed(w.headroom_pct, 1), grouped(w.cycles_p3),
          fixed(w.time_p3_us, 1), fixed(w.headroom_p3_pct, 1));
    }
  }
  std::vector<std::string> differ;
  for (const EstimateWorst& w : e.worst) {
    if (w.kind == "worst-instructions") {
      differ.push_back(fmt::format("{} {}: `{}/{}`, {} cycles", w.preset, w.scheme, w.motion,
                                   w.arrival, grouped(w.cycles)));
    }
  }
  if (!differ.empty()) {
    fmt::format_to(std::back_inserter(o),
                   "\nThe worst case by instructions is another one on: {}.\n", join(differ, "; "));
  }
  o += "\nThe model, as the estimator prints it:\n\n```text\n";
  for (const std::string& m : e.model) {
    o += m + "\n";
  }
  o += "```\n\n";
}

std::string ns(double v) {
  return grouped(static_cast<std::uint64_t>(std::llround(v < 0.0 ? 0.0 : v)));
}

void bench_section(std::string& o, const Inputs& in) {
  const BenchData& b = in.bench;
  const Json& ctx = b.context;
  std::string load = "(not recorded)";
  if (ctx.contains("load_avg") && ctx["load_avg"].is_array() && !ctx["load_avg"].empty()) {
    load = fixed(ctx["load_avg"][0].get<double>(), 2);
  }
  o += "## Wall-clock time on the desktop\n\n";
  fmt::format_to(std::back_inserter(o),
                 "Machine: {}, {} cores (`/proc/cpuinfo`). These are wall times on a "
                 "general-purpose kernel without real-time scheduling: preemption and other load "
                 "show in p99.9 and in the maximum.\n\n",
                 in.machine.model, in.machine.cores);
  o += "### Per stage: Google Benchmark\n\n";
  const BenchRow& t = *b.timer;
  fmt::format_to(
      std::back_inserter(o),
      "`sins_bench --benchmark_filter=cycle/` (`bench/cycle_bench.cpp`), built with `{}` ({}), run "
      "{}; load average {} (1 minute) at its start. Each benchmark times {} iterations one by "
      "one with `std::chrono::steady_clock` on an ordinary input ring (no faults, one step per "
      "frame) and gives the median, the 99.9th percentile and the largest. Nothing is "
      "subtracted: each time includes two clock reads, which alone take p50 {} ns, p99.9 {} ns, "
      "max {} ns (`cycle/timer-overhead`).\n\n"
      "The benchmarks' stages are the cycle's work cut differently: `parse` is the decode of "
      "one frame, `outputs` and `output-frame` together the output stage, `whole` and "
      "`whole-2frames` `OnboardNavCycle::run` on one and on two new frames.\n\n",
      meta(in, "host_flags"), meta(in, "host_build_type"),
      ctx.value("date", std::string("(no date)")), load, grouped(t.iterations), ns(t.p50),
      ns(t.p999), ns(t.max));
  for (const std::string& p : b.presets) {
    fmt::format_to(std::back_inserter(o), "#### {}: p50 / p99.9 / max, ns\n\n| stage |", p);
    for (const std::string& s : b.schemes) {
      o += " " + s + " |";
    }
    o += "\n|---|";
    for (std::size_t k = 0; k < b.schemes.size(); ++k) {
      o += "---:|";
    }
    o += "\n";
    for (const std::string& st : b.stages) {
      o += "| `" + st + "` |";
      for (const std::string& s : b.schemes) {
        std::string key = p;
        key += '/';
        key += s;
        key += '/';
        key += st;
        const auto it = b.rows.find(key);
        if (it == b.rows.end()) {
          o += " – |";
        } else if (!it->second.error.empty()) {
          o += " error: " + it->second.error + " |";
        } else {
          o += fmt::format(" {} / {} / {} |", ns(it->second.p50), ns(it->second.p999),
                           ns(it->second.max));
        }
      }
      o += "\n";
    }
    o += "\n";
  }
}

void rt_section(std::string& o, const Inputs& in) {
  fmt::format_to(std::back_inserter(o), "### Per cycle: `sins rt`, {} s through a pty\n\n",
                 meta(in, "rt_seconds"));
  fmt::format_to(
      std::back_inserter(o),
      "`sins imu-emulator --pty` streams `{}` at 1 kHz into a pty pair for {} s, and `sins rt "
      "--height fixed --preset P --scheme S` runs the cycle on its other end (`docs/realtime.md`), "
      "one run after the other, nothing else of this measurement running. The cycle time is the "
      "cycle's own timing record, decode to output frame, read from `CLOCK_MONOTONIC`; its "
      "percentiles are over every cycle of the run, the empty ones before the first and after "
      "the last frame included. `--scheme compensated` on this scenario's rate frames is "
      "`compensated-rates`.\n\n",
      meta(in, "rt_scenario"), meta(in, "rt_seconds"));
  o += "| preset | scheme | cycles | steps | frames lost | p50 | p99.9 | max | late ticks | load "
       "average at start |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const RtRun& r : in.rt) {
    const Json& j = r.stats;
    const Json& c = j["cycle_time_ns"];
    const std::uint64_t lost =
        j.contains("link") ? j["link"].value("frames_lost", std::uint64_t{0}) : 0U;
    fmt::format_to(
        std::back_inserter(o), "| {} | {} | {} | {} | {} | {} µs | {} µs | {} µs | {} | {} |\n",
        j["preset"].get<std::string>(), j["scheme"].get<std::string>(),
        grouped(j["cycles"].get<std::uint64_t>()), grouped(j["steps"].get<std::uint64_t>()),
        grouped(lost), fixed(c["p50"].get<double>() * 1e-3, 1),
        fixed(c["p99_9"].get<double>() * 1e-3, 1), fixed(c["max"].get<double>() * 1e-3, 1),
        grouped(j["late_ticks"].get<std::uint64_t>()), r.loadavg.empty() ? "–" : r.loadavg);
  }
  o += "\nA late tick is a 1 ms tick that passed while the previous round was still running or "
       "the process was not scheduled; the next rounds step two samples each until the backlog "
       "is gone.\n";
}

// The instructions per function of each scheme's worst cycle on the Cortex-M4F, from the
// estimate's trace and the firmware's symbols (bench/m4_estimate). Each column adds up to the
// worst case's whole count, which is checked.
void profile_section(std::string& o, const Inputs& in, const Axes& a) {
  if (!in.estimate || in.estimate->profile.empty()) {
    return;
  }
  const EstimateData& e = *in.estimate;
  constexpr std::size_t kRows = 12;
  o += "### Where the worst cycles' instructions go\n\n"
       "The Cortex-M4F's worst cycle of each scheme by function, from the estimate's instruction "
       "trace (below) and the firmware's symbol table: instructions executed inside each "
       "function's code, with what the compiler inlined into it, so a callee that was inlined "
       "counts in its caller. Template instantiations and compiler clones of one function count "
       "together. The functions that take the most in any scheme are listed; each column adds up "
       "to the worst case's whole count.\n\n";
  for (const std::string& p : a.presets) {
    std::map<std::string, std::map<std::string, std::uint64_t>> by_function;  // function, scheme
    std::map<std::string, std::uint64_t> totals;
    std::map<std::string, std::string> cases;
    for (const ProfileRow& r : e.profile) {
      if (r.preset != p) {
        continue;
      }
      by_function[r.function][r.scheme] += r.instructions;
      totals[r.scheme] += r.instructions;
      cases[r.scheme] = r.motion + "/" + r.arrival;
    }
    if (totals.empty()) {
      continue;
    }
    for (const std::string& s : a.schemes) {
      const WorstLine& w = *in.m4.find_worst(p, s);
      if (totals[s] != w.whole || cases[s] != w.motion + "/" + w.arrival) {
        fail(
            fmt::format("the profile of {} {} ({}, {} instructions) is not the worst case "
                        "{}/{} of {} instructions",
                        p, s, cases[s], totals[s], w.motion, w.arrival, w.whole));
      }
    }
    std::vector<std::pair<std::uint64_t, std::string>> order;
    for (const auto& [f, counts] : by_function) {
      std::uint64_t most = 0;
      for (const auto& [scheme, n] : counts) {
        most = std::max(most, n);
      }
      order.emplace_back(most, f);
    }
    std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) {
      return x.first != y.first ? x.first > y.first : x.second < y.second;
    });
    fmt::format_to(std::back_inserter(o), "#### {}\n\n| function |", p);
    for (const std::string& s : a.schemes) {
      fmt::format_to(std::back_inserter(o), " {} (`{}`) |", s, cases[s]);
    }
    o += "\n|---|";
    for (std::size_t k = 0; k < a.schemes.size(); ++k) {
      o += "---:|";
    }
    o += "\n";
    std::map<std::string, std::uint64_t> rest;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto& counts = by_function[order[k].second];
      if (k >= kRows) {
        for (const auto& [scheme, n] : counts) {
          rest[scheme] += n;
        }
        continue;
      }
      fmt::format_to(std::back_inserter(o), "| `{}` |", order[k].second);
      for (const std::string& s : a.schemes) {
        const auto it = counts.find(s);
        fmt::format_to(std::back_inserter(o), " {} |",
                       it == counts.end() ? std::string("-") : grouped(it->second));
      }
      o += "\n";
    }
    if (order.size() > kRows) {
      fmt::format_to(std::back_inserter(o), "| {} other functions |", order.size() - kRows);
      for (const std::string& s : a.schemes) {
        fmt::format_to(std::back_inserter(o), " {} |", grouped(rest[s]));
      }
      o += "\n";
    }
    o += "| **whole cycle** |";
    for (const std::string& s : a.schemes) {
      fmt::format_to(std::back_inserter(o), " **{}** |", grouped(totals[s]));
    }
    o += "\n\n";
  }
}

std::string page(const Inputs& in) {
  const Axes a = axes_of(in.host);
  check_complete(in.host, a);
  check_complete(in.m4, a);
  std::string o;
  fmt::format_to(
      std::back_inserter(o),
      "# Timing of the navigation cycle\n\n"
      "Generated by `cmake --build --preset test --target timing-doc` (`bench/timing/`) on {}; "
      "do not edit by hand. Every figure comes from that run.\n\n"
      "The cost of one 1 ms navigation cycle (`sins::cycle::OnboardNavCycle`, "
      "`docs/nav-cycle.md`), measured four ways: exact instruction counts on x86-64 and on the "
      "Cortex-M4F, per stage, on adversarial cases; an estimate of the Cortex-M4 core cycles "
      "from the executed instructions; the wall time per stage on the desktop (Google "
      "Benchmark); and the wall time per cycle of `sins rt` on a pty.\n\n",
      meta(in, "date"));
  method_section(o, in, a);
  counts_section(o, in, a);
  budget_section(o, in, a);
  profile_section(o, in, a);
  estimate_section(o, in, a);
  bench_section(o, in);
  rt_section(o, in);
  return o;
}

int usage(const std::string& problem) {
  fmt::print(stderr,
             "sins_timing_report: {}\nusage: sins_timing_report --markdown FILE --host-cost FILE "
             "--m4-cost FILE... [--m4-estimate FILE | --m4-estimate-missing TEXT] --bench "
             "FILE.json --rt FILE.json [--rt-loadavg FILE]... --cpuinfo FILE --meta FILE\n",
             problem);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string markdown;
  std::string host_cost;
  std::vector<std::string> m4_cost;
  std::string estimate;
  std::string estimate_missing;
  std::string bench;
  std::vector<std::pair<std::string, std::string>> rt;  // stats, loadavg
  std::string cpuinfo;
  std::string meta_path;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (i + 1 >= argc) {
      return usage(fmt::format("{} needs a value", arg));
    }
    const std::string value = argv[++i];
    if (arg == "--markdown") {
      markdown = value;
    } else if (arg == "--host-cost") {
      host_cost = value;
    } else if (arg == "--m4-cost") {
      m4_cost.push_back(value);
    } else if (arg == "--m4-estimate") {
      estimate = value;
    } else if (arg == "--m4-estimate-missing") {
      estimate_missing = value;
    } else if (arg == "--bench") {
      bench = value;
    } else if (arg == "--rt") {
      rt.emplace_back(value, "");
    } else if (arg == "--rt-loadavg") {
      if (rt.empty()) {
        return usage("--rt-loadavg comes after the --rt it belongs to");
      }
      rt.back().second = value;
    } else if (arg == "--cpuinfo") {
      cpuinfo = value;
    } else if (arg == "--meta") {
      meta_path = value;
    } else {
      return usage(fmt::format("unknown option {}", arg));
    }
  }
  if (markdown.empty() || host_cost.empty() || m4_cost.empty() || bench.empty() || rt.empty() ||
      cpuinfo.empty() || meta_path.empty()) {
    return usage("an input is missing");
  }
  if (estimate.empty() && estimate_missing.empty()) {
    return usage("give --m4-estimate FILE or --m4-estimate-missing TEXT");
  }
  try {
    Inputs in;
    in.host.target = "x86-64";
    parse_cost_file(host_cost, in.host);
    in.m4.target = "Cortex-M4F";
    for (const std::string& f : m4_cost) {
      parse_cost_file(f, in.m4);
    }
    if (!estimate.empty()) {
      in.estimate = parse_estimate(estimate);
    }
    in.estimate_missing = estimate_missing;
    in.bench = parse_bench(bench);
    for (const auto& [stats, loadavg] : rt) {
      RtRun r = parse_rt(stats);
      if (!loadavg.empty()) {
        const std::vector<std::string> lines = read_lines(loadavg);
        const std::vector<std::string> w =
            lines.empty() ? std::vector<std::string>{} : split_words(lines.front());
        r.loadavg = w.empty() ? "" : w.front();
      }
      in.rt.push_back(std::move(r));
    }
    in.machine = parse_cpuinfo(cpuinfo);
    in.meta = parse_meta(meta_path);
    const std::string text = page(in);
    const std::filesystem::path tmp = markdown + ".tmp";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << text;
      out.close();
      if (!out) {
        fail(fmt::format("{}: cannot be written", tmp.string()));
      }
    }
    std::filesystem::rename(tmp, markdown);
    fmt::print("sins_timing_report: wrote {}\n", markdown);
  } catch (const std::exception& e) {
    fmt::print(stderr, "sins_timing_report: {}\n", e.what());
    return 1;
  }
  return 0;
}
