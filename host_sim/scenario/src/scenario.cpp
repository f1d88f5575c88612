// Scenario files in TOML (docs/scenario-files.md): parsing with toml++ and checking every key.
//
// Every table is checked for unknown keys before its values are read, so that a misspelt key is
// reported as such rather than as a missing one. Values are then read one by one; the first
// problem throws ScenarioError with the file, the line and column of the key (toml++ source
// regions), the dotted key path, and what is expected.
#include "sins_sim/scenario.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <span>
#include <system_error>
#include <utility>

namespace sins::sim {
namespace {

// --- Names ---

template <class E>
struct NamedValue {
  E value;
  std::string_view name;
};

constexpr std::array<NamedValue<MotionKind>, 7> kMotionKindNames{{
    {MotionKind::hold, "hold"},
    {MotionKind::turn, "turn"},
    {MotionKind::climb, "climb"},
    {MotionKind::accelerate, "accelerate"},
    {MotionKind::coning, "coning"},
    {MotionKind::sculling, "sculling"},
    {MotionKind::wobble, "wobble"},
}};
constexpr std::array<NamedValue<ImuOutputKind>, 2> kImuOutputNames{{
    {ImuOutputKind::rates, "rates"},
    {ImuOutputKind::increments, "increments"},
}};
constexpr std::array<NamedValue<NavPreset>, 3> kNavPresetNames{{
    {NavPreset::f32, "f32"},
    {NavPreset::f64, "f64"},
    {NavPreset::q64, "q64"},
}};
constexpr std::array<NamedValue<NavScheme>, 2> kNavSchemeNames{{
    {NavScheme::seed, "seed"},
    {NavScheme::compensated, "compensated"},
}};
constexpr std::array<NamedValue<HeightMode>, 3> kHeightModeNames{{
    {HeightMode::free, "free"},
    {HeightMode::fixed, "fixed"},
    {HeightMode::damped, "damped"},
}};

// The file name of an enumerator ("unknown" for a value outside the table).
template <class E, std::size_t N>
std::string_view name_of(const std::array<NamedValue<E>, N>& names, E value) {
  for (const auto& entry : names) {
    if (entry.value == value) {
      return entry.name;
    }
  }
  return "unknown";
}

// The enumerator named `text` exactly, if any.
template <class E, std::size_t N>
std::optional<E> value_of(const std::array<NamedValue<E>, N>& names, std::string_view text) {
  for (const auto& entry : names) {
    if (entry.name == text) {
      return entry.value;
    }
  }
  return std::nullopt;
}

// --- Keys of each table ---

using KeyList = std::span<const std::string_view>;

constexpr std::array<std::string_view, 8> kTopLevelKeys{"name",  "duration_s", "rate_hz", "seed",
                                                        "start", "motion",     "imu",     "nav"};
constexpr std::array<std::string_view, 7> kStartKeys{
    "lat_deg", "lon_deg", "height_m", "heading_deg", "pitch_deg", "roll_deg", "speed_mps"};
constexpr std::array<std::string_view, 11> kImuKeys{
    "output",           "gyro_bias_body_dph", "accel_bias_body_mps2", "gyro_noise_dps",
    "accel_noise_mps2", "spikes_per_s",       "spike_gyro_dps",       "spike_accel_mps2",
    "quantize",         "gyro_lsb_dps",       "accel_lsb_mps2"};
constexpr std::array<std::string_view, 5> kNavKeys{"preset", "scheme", "height", "output_hz",
                                                   "damping_time_s"};

// Keys of every motion, then the parameters of each kind (index = MotionKind).
constexpr std::array<std::string_view, 2> kMotionCommonKeys{"kind", "duration_s"};
constexpr std::array<std::string_view, 0> kHoldKeys{};
constexpr std::array<std::string_view, 1> kTurnKeys{"rate_dps"};
constexpr std::array<std::string_view, 1> kClimbKeys{"rate_mps"};
constexpr std::array<std::string_view, 1> kAccelerateKeys{"accel_mps2"};
constexpr std::array<std::string_view, 2> kConingKeys{"half_angle_deg", "frequency_hz"};
constexpr std::array<std::string_view, 3> kScullingKeys{"angle_deg", "displacement_m",
                                                        "frequency_hz"};
constexpr std::array<std::string_view, 6> kWobbleKeys{"lateral_m", "vertical_m", "roll_deg",
                                                      "pitch_deg", "yaw_deg",    "period_s"};

// The parameter keys of one motion kind (besides kind and duration_s).
KeyList motion_parameter_keys(MotionKind kind) {
  switch (kind) {
    case MotionKind::hold:
      return kHoldKeys;
    case MotionKind::turn:
      return kTurnKeys;
    case MotionKind::climb:
      return kClimbKeys;
    case MotionKind::accelerate:
      return kAccelerateKeys;
    case MotionKind::coning:
      return kConingKeys;
    case MotionKind::sculling:
      return kScullingKeys;
    case MotionKind::wobble:
      return kWobbleKeys;
  }
  return kHoldKeys;
}

// Whether `key` is one of `keys`.
bool contains(KeyList keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// "a, b, c".
std::string join(KeyList keys) {
  std::string out;
  for (const auto& key : keys) {
    if (!out.empty()) {
      out += ", ";
    }
    out += key;
  }
  return out;
}

// "\"a\", \"b\"": the names of an enumeration as written in a file.
template <class E, std::size_t N>
std::string quoted_names(const std::array<NamedValue<E>, N>& names) {
  std::string out;
  for (const auto& entry : names) {
    if (!out.empty()) {
      out += ", ";
    }
    out += '"';
    out += entry.name;
    out += '"';
  }
  return out;
}

// --- Text helpers ---

// ASCII lower case (locale-independent).
char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

// Edit distance with adjacent transpositions (optimal string alignment; case-insensitive), so
// that "trun" is one edit from "turn":
//   d[i][j] = min(d[i-1][j] + 1, d[i][j-1] + 1, d[i-1][j-1] + [a_i != b_j],
//                 d[i-2][j-2] + 1 if a_i = b_{j-1} and a_{i-1} = b_j).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t columns = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * columns);
  const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * columns + j]; };
  for (std::size_t i = 0; i <= a.size(); ++i) {
    at(i, 0) = i;
  }
  for (std::size_t j = 0; j <= b.size(); ++j) {
    at(0, j) = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = lower(a[i - 1]) == lower(b[j - 1]);
      at(i, j) =
          std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + (same ? 0U : 1U)});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(a.size(), b.size());
}

// The allowed word closest to `word`: within an edit distance of max(1, |word| / 3), or an
// allowed key that is `word` plus a unit suffix ("lat" -> "lat_deg"). Empty when none is close.
std::string_view closest(std::string_view word, KeyList allowed) {
  std::string_view best;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const auto& candidate : allowed) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  if (best.empty()) {
    for (const auto& candidate : allowed) {
      if (candidate.size() > word.size() + 1 && candidate.substr(0, word.size()) == word &&
          candidate[word.size()] == '_') {
        return candidate;
      }
    }
  }
  return best;
}

// Shortest decimal text that reads back as x (std::to_chars): plain notation ("95", "0.0001",
// "100000") unless that takes more than 16 characters, then scientific ("1e-20").
std::string format_number(double x) {
  std::array<char, 400> buffer{};
  const auto fixed =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), x, std::chars_format::fixed);
  if (fixed.ec == std::errc() && fixed.ptr - buffer.data() <= 16) {
    return std::string(buffer.data(), fixed.ptr);
  }
  const auto shortest = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), shortest.ptr);
}

// At most 40 characters of `text`, for quoting user input in a message.
std::string clipped(std::string_view text) {
  constexpr std::size_t kMax = 40;
  return text.size() <= kMax ? std::string(text) : std::string(text.substr(0, kMax)) + "...";
}

// The value as TOML would write it, for "<key> = <value>: ..." messages.
std::string render(const toml::node& node) {
  if (const auto* i = node.as_integer()) {
    return std::to_string(i->get());
  }
  if (const auto* f = node.as_floating_point()) {
    return format_number(f->get());
  }
  if (const auto* s = node.as_string()) {
    return "\"" + clipped(s->get()) + "\"";
  }
  if (const auto* b = node.as_boolean()) {
    return b->get() ? "true" : "false";
  }
  if (node.is_array()) {
    return "[...]";
  }
  if (node.is_table()) {
    return "{...}";
  }
  return "(a date or time)";
}

// "a string (\"fast\")", "an integer (5)", ...: what was found, for "expected X, got Y".
std::string describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string (" + render(node) + ")";
    case toml::node_type::integer:
      return "an integer (" + render(node) + ")";
    case toml::node_type::floating_point:
      return "a floating-point number (" + render(node) + ")";
    case toml::node_type::boolean:
      return "a boolean (" + render(node) + ")";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

// "<file>:<line>:<column>", with what toml++ knows of the position.
std::string location(const std::string& source, const toml::source_region& where) {
  std::string out = source;
  if (where.begin.line != 0) {
    out += ":" + std::to_string(where.begin.line);
    if (where.begin.column != 0) {
      out += ":" + std::to_string(where.begin.column);
    }
  }
  return out;
}

// --- Reading tables ---

// One table of the file: its key path ("" at the top level), how messages name it, and where it
// starts.
struct TableRef {
  const toml::table* table = nullptr;
  std::string path;
  std::string label;
  toml::source_region where;
};

// One key that is present: its node, where the key is written, and its full dotted path.
struct Entry {
  const toml::node* node = nullptr;
  toml::source_region where;
  std::string path;
};

// The dotted path of `key` inside the table at `parent`.
std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

class Parser {
 public:
  explicit Parser(std::string source) : source_(std::move(source)) {}

  // "<file>:<line>:<column>: <path>: <message>".
  [[noreturn]] void fail(const toml::source_region& where, const std::string& path,
                         const std::string& message) const {
    throw ScenarioError(location(source_, where) + ": " + path + ": " + message);
  }

  // "<file>:<line>:<column>: <path> = <value>: <reason>".
  [[noreturn]] void reject(const Entry& entry, const std::string& reason) const {
    throw ScenarioError(location(source_, entry.where) + ": " + entry.path + " = " +
                        render(*entry.node) + ": " + reason);
  }

  // The entry of `key` in `table`, or nullopt when absent.
  [[nodiscard]] std::optional<Entry> find(const TableRef& table, std::string_view key) const {
    const auto it = table.table->find(key);
    if (it == table.table->end()) {
      return std::nullopt;
    }
    return Entry{&it->second, it->first.source(), child_path(table.path, key)};
  }

  // The entry of a required key; absent, the message points at the table.
  [[nodiscard]] Entry require(const TableRef& table, std::string_view key,
                              const std::string& expected) const {
    auto entry = find(table, key);
    if (!entry) {
      fail(table.where, child_path(table.path, key),
           "required key is missing from " + table.label + "; expected " + expected);
    }
    return *entry;
  }

  // Rejects the first key (in file order) that `allowed` does not hold. `foreign` may explain a
  // key that belongs elsewhere (a parameter of another motion kind); it returns "" otherwise.
  void check_keys(const TableRef& table, KeyList allowed,
                  const std::function<std::string(std::string_view)>& foreign = {}) const {
    const toml::key* first = nullptr;
    for (auto&& [key, node] : *table.table) {
      static_cast<void>(node);
      if (contains(allowed, key.str())) {
        continue;
      }
      const auto& b = key.source().begin;
      if (first == nullptr || b.line < first->source().begin.line ||
          (b.line == first->source().begin.line && b.column < first->source().begin.column)) {
        first = &key;
      }
    }
    if (first == nullptr) {
      return;
    }
    const std::string path = child_path(table.path, first->str());
    if (foreign) {
      const std::string note = foreign(first->str());
      if (!note.empty()) {
        fail(first->source(), path, note);
      }
    }
    std::string message = (table.path.empty() ? std::string("unknown top-level key")
                                              : "unknown key in " + table.label) +
                          ";";
    const std::string_view suggestion = closest(first->str(), allowed);
    if (!suggestion.empty()) {
      message += " did you mean " + std::string(suggestion) + "?";
    }
    message += allowed.empty() ? std::string(" this table takes no keys")
                               : " allowed keys: " + join(allowed);
    fail(first->source(), path, message);
  }

  // A sub-table, or nullopt when absent.
  [[nodiscard]] std::optional<TableRef> sub_table(const TableRef& parent,
                                                  std::string_view key) const {
    const auto entry = find(parent, key);
    if (!entry) {
      return std::nullopt;
    }
    const auto* table = entry->node->as_table();
    if (table == nullptr) {
      fail(entry->where, entry->path,
           "expected a table ([" + entry->path + "]), got " + describe(*entry->node));
    }
    return TableRef{table, entry->path, "[" + entry->path + "]", table->source()};
  }

  // A finite number in `unit`, written as an integer or a float.
  [[nodiscard]] double number(const Entry& entry, const std::string& unit) const {
    if (const auto* i = entry.node->as_integer()) {
      return static_cast<double>(i->get());
    }
    if (const auto* f = entry.node->as_floating_point()) {
      const double value = f->get();
      if (!std::isfinite(value)) {
        reject(entry, "expected a finite number (" + unit + ")");
      }
      return value;
    }
    fail(entry.where, entry.path, "expected a number (" + unit + "), got " + describe(*entry.node));
  }

  // A string; `expected` says which.
  [[nodiscard]] std::string string(const Entry& entry, const std::string& expected) const {
    if (const auto* s = entry.node->as_string()) {
      return s->get();
    }
    fail(entry.where, entry.path, "expected " + expected + ", got " + describe(*entry.node));
  }

  // A boolean.
  [[nodiscard]] bool boolean(const Entry& entry) const {
    if (const auto* b = entry.node->as_boolean()) {
      return b->get();
    }
    fail(entry.where, entry.path,
         "expected a boolean (true or false), got " + describe(*entry.node));
  }

  // An integer (a float such as 1.0 is rejected); `expected` gives the range.
  [[nodiscard]] std::int64_t integer(const Entry& entry, const std::string& expected) const {
    if (const auto* i = entry.node->as_integer()) {
      return i->get();
    }
    fail(entry.where, entry.path, "expected " + expected + ", got " + describe(*entry.node));
  }

  // An array of exactly three numbers, body axes x, y, z.
  [[nodiscard]] Eigen::Vector3d vector3(const Entry& entry, const std::string& unit) const {
    const std::string expected = "an array of 3 numbers [x, y, z] (" + unit + ", body axes)";
    const auto* array = entry.node->as_array();
    if (array == nullptr) {
      fail(entry.where, entry.path, "expected " + expected + ", got " + describe(*entry.node));
    }
    if (array->size() != 3) {
      fail(entry.where, entry.path,
           "expected " + expected + ", got an array of " + std::to_string(array->size()) +
               (array->size() == 1 ? " element" : " elements"));
    }
    Eigen::Vector3d out;
    for (std::size_t i = 0; i < 3; ++i) {
      const toml::node& element = *array->get(i);
      const Entry item{&element, element.source(), entry.path + "[" + std::to_string(i) + "]"};
      out[static_cast<Eigen::Index>(i)] = number(item, unit);
    }
    return out;
  }

  // One of the names of an enumeration.
  template <class E, std::size_t N>
  [[nodiscard]] E choice(const Entry& entry, const std::array<NamedValue<E>, N>& names,
                         const std::string& what) const {
    const std::string expected = "a string, one of " + quoted_names(names);
    const std::string text = string(entry, expected);
    if (const auto value = value_of(names, text)) {
      return *value;
    }
    std::array<std::string_view, N> words{};
    for (std::size_t i = 0; i < N; ++i) {
      words[i] = names[i].name;
    }
    const std::string_view suggestion = closest(text, words);
    reject(entry,
           "unknown " + what + "; expected one of " + quoted_names(names) +
               (suggestion.empty() ? "" : " (did you mean \"" + std::string(suggestion) + "\"?)"));
  }

  // Range checks on a number already read; each states the rule in the message.
  void require_positive(const Entry& entry, double value, const std::string& what,
                        const std::string& unit) const {
    if (!(value > 0.0)) {
      reject(entry, what + " must be > 0 " + unit);
    }
  }
  void require_non_negative(const Entry& entry, double value, const std::string& what,
                            const std::string& unit) const {
    if (!(value >= 0.0)) {
      reject(entry, what + " must be >= 0 " + unit);
    }
  }
  void require_within(const Entry& entry, double value, double low, double high,
                      const std::string& what, const std::string& unit) const {
    if (!(value >= low && value <= high)) {
      reject(entry, what + " must be within [" + format_number(low) + ", " + format_number(high) +
                        "] " + unit);
    }
  }

  // Optional number with a default; `check` validates a value that is present.
  template <class Check>
  [[nodiscard]] double optional_number(const TableRef& table, std::string_view key, double fallback,
                                       const std::string& unit, Check&& check) const {
    const auto entry = find(table, key);
    if (!entry) {
      return fallback;
    }
    const double value = number(*entry, unit);
    check(*entry, value);
    return value;
  }

 private:
  std::string source_;
};

// Limits of the trajectory model (host_sim/trajectory), checked here as well so that the message
// can point at the line.
constexpr double kMinHeight_m = -10'000.0;
constexpr double kMaxHeight_m = 100'000.0;
constexpr double kMaxAngleAmplitude_deg = 90.0;

// --- The tables ---

// [start]: lat_deg and lon_deg required, the rest default to 0.
StartState read_start(const Parser& p, const TableRef& t) {
  p.check_keys(t, kStartKeys);
  StartState s;
  const auto none = [](const Entry&, double) {};
  {
    const Entry e = p.require(t, "lat_deg", "a number (deg, geodetic latitude, north positive)");
    s.lat_deg = p.number(e, "deg");
    p.require_within(e, s.lat_deg, -90.0, 90.0, "latitude", "deg");
  }
  {
    const Entry e = p.require(t, "lon_deg", "a number (deg, longitude, east positive)");
    s.lon_deg = p.number(e, "deg");
    p.require_within(e, s.lon_deg, -360.0, 360.0, "longitude", "deg");
  }
  s.height_m = p.optional_number(t, "height_m", 0.0, "m", [&](const Entry& e, double v) {
    p.require_within(e, v, kMinHeight_m, kMaxHeight_m, "height above the ellipsoid", "m");
  });
  s.heading_deg = p.optional_number(t, "heading_deg", 0.0, "deg", none);
  s.pitch_deg = p.optional_number(t, "pitch_deg", 0.0, "deg", [&](const Entry& e, double v) {
    p.require_within(e, v, -90.0, 90.0, "pitch", "deg");
  });
  s.roll_deg = p.optional_number(t, "roll_deg", 0.0, "deg", [&](const Entry& e, double v) {
    p.require_within(e, v, -180.0, 180.0, "roll", "deg");
  });
  s.speed_mps = p.optional_number(t, "speed_mps", 0.0, "m/s", [&](const Entry& e, double v) {
    p.require_non_negative(e, v, "speed", "m/s");
  });
  return s;
}

// The motion kinds other than `kind` that take `key`, e.g. "a coning or sculling motion".
std::string kinds_taking(std::string_view key, MotionKind except) {
  std::vector<std::string_view> kinds;
  for (const auto& entry : kMotionKindNames) {
    if (entry.value != except && contains(motion_parameter_keys(entry.value), key)) {
      kinds.push_back(entry.name);
    }
  }
  std::string out;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (i > 0) {
      out += (i + 1 == kinds.size()) ? " or " : ", ";
    }
    out += kinds[i];
  }
  return out;
}

// One [[motion]] table: kind first (it decides the allowed keys), then its parameters.
MotionSegment read_motion(const Parser& p, const TableRef& t, double rate_hz) {
  MotionSegment m;
  const std::string kind_list = quoted_names(kMotionKindNames);
  m.kind = p.choice(p.require(t, "kind", "a string, one of " + kind_list), kMotionKindNames,
                    "motion kind");
  const std::string kind_name(name_of(kMotionKindNames, m.kind));

  std::vector<std::string_view> allowed(kMotionCommonKeys.begin(), kMotionCommonKeys.end());
  const KeyList parameters = motion_parameter_keys(m.kind);
  allowed.insert(allowed.end(), parameters.begin(), parameters.end());
  TableRef labelled = t;
  labelled.label = t.path + " (a " + kind_name + " motion)";
  p.check_keys(labelled, allowed, [&](std::string_view key) -> std::string {
    const std::string others = kinds_taking(key, m.kind);
    if (others.empty()) {
      return "";
    }
    return "this key belongs to a " + others + " motion, not to a " + kind_name + " motion; a " +
           kind_name + " motion takes: " + join(allowed);
  });

  {
    const Entry e = p.require(labelled, "duration_s", "a number (s) > 0");
    m.duration_s = p.number(e, "s");
    p.require_positive(e, m.duration_s, "the duration", "s");
  }
  const double nyquist_hz = 0.5 * rate_hz;
  const auto frequency = [&](const std::string& expected) {
    const Entry e = p.require(labelled, "frequency_hz", expected);
    const double f = p.number(e, "Hz");
    p.require_positive(e, f, "the frequency", "Hz");
    if (!(f < nyquist_hz)) {
      p.reject(e, "the frequency must be below half the IMU rate (rate_hz / 2 = " +
                      format_number(nyquist_hz) + " Hz) to be sampled");
    }
    return f;
  };
  const auto amplitude_deg = [&](std::string_view key, const std::string& what) {
    return p.optional_number(labelled, key, 0.0, "deg", [&](const Entry& e, double v) {
      p.require_within(e, v, -kMaxAngleAmplitude_deg, kMaxAngleAmplitude_deg, what, "deg");
    });
  };
  const auto none = [](const Entry&, double) {};
  switch (m.kind) {
    case MotionKind::hold:
      break;
    case MotionKind::turn:
      m.rate_dps = p.number(
          p.require(labelled, "rate_dps", "a number (deg/s, positive turns right)"), "deg/s");
      break;
    case MotionKind::climb:
      m.rate_mps = p.number(p.require(labelled, "rate_mps", "a number (m/s, positive up)"), "m/s");
      break;
    case MotionKind::accelerate:
      m.accel_mps2 =
          p.number(p.require(labelled, "accel_mps2", "a number (m/s^2, along the track)"), "m/s^2");
      break;
    case MotionKind::coning: {
      const Entry e = p.require(labelled, "half_angle_deg", "a number (deg) in [0, 90)");
      m.half_angle_deg = p.number(e, "deg");
      if (!(m.half_angle_deg >= 0.0 && m.half_angle_deg < 90.0)) {
        p.reject(e, "the half-cone angle must be within [0, 90) deg");
      }
      m.frequency_hz = frequency("a number (Hz) > 0, the coning frequency");
      break;
    }
    case MotionKind::sculling:
      m.angle_deg = amplitude_deg("angle_deg", "the angular amplitude");
      m.displacement_m = p.optional_number(labelled, "displacement_m", 0.0, "m", none);
      m.frequency_hz = frequency("a number (Hz) > 0, the sculling frequency");
      break;
    case MotionKind::wobble: {
      m.lateral_m = p.optional_number(labelled, "lateral_m", 0.0, "m", none);
      m.vertical_m = p.optional_number(labelled, "vertical_m", 0.0, "m", none);
      m.roll_deg = amplitude_deg("roll_deg", "the roll amplitude");
      m.pitch_deg = amplitude_deg("pitch_deg", "the pitch amplitude");
      m.yaw_deg = amplitude_deg("yaw_deg", "the yaw amplitude");
      const Entry e = p.require(labelled, "period_s", "a number (s) > 0, the wobble period");
      m.period_s = p.number(e, "s");
      p.require_positive(e, m.period_s, "the period", "s");
      const double shortest_s = 2.0 / rate_hz;
      if (!(m.period_s > shortest_s)) {
        p.reject(e, "the period must exceed two IMU samples (2 / rate_hz = " +
                        format_number(shortest_s) + " s) to be sampled");
      }
      break;
    }
  }
  return m;
}

// [imu]: every key optional.
ImuSettings read_imu(const Parser& p, const TableRef& t) {
  p.check_keys(t, kImuKeys);
  ImuSettings imu;
  if (const auto e = p.find(t, "output")) {
    imu.output = p.choice(*e, kImuOutputNames, "IMU output");
  }
  if (const auto e = p.find(t, "gyro_bias_body_dph")) {
    imu.gyro_bias_body_dph = p.vector3(*e, "deg/h");
  }
  if (const auto e = p.find(t, "accel_bias_body_mps2")) {
    imu.accel_bias_body_mps2 = p.vector3(*e, "m/s^2");
  }
  const auto non_negative = [&](const std::string& what, const std::string& unit) {
    return [&p, what, unit](const Entry& e, double v) { p.require_non_negative(e, v, what, unit); };
  };
  imu.gyro_noise_dps = p.optional_number(t, "gyro_noise_dps", 0.0, "deg/s",
                                         non_negative("the noise sigma", "deg/s"));
  imu.accel_noise_mps2 = p.optional_number(t, "accel_noise_mps2", 0.0, "m/s^2",
                                           non_negative("the noise sigma", "m/s^2"));
  imu.spikes_per_s =
      p.optional_number(t, "spikes_per_s", 0.0, "1/s", non_negative("the spike rate", "1/s"));
  imu.spike_gyro_dps = p.optional_number(t, "spike_gyro_dps", imu.spike_gyro_dps, "deg/s",
                                         non_negative("the spike amplitude", "deg/s"));
  imu.spike_accel_mps2 = p.optional_number(t, "spike_accel_mps2", imu.spike_accel_mps2, "m/s^2",
                                           non_negative("the spike amplitude", "m/s^2"));
  if (const auto e = p.find(t, "quantize")) {
    imu.quantize = p.boolean(*e);
  }
  const auto lsb = [&](std::string_view key, double fallback, const std::string& unit) {
    return p.optional_number(t, key, fallback, unit, [&](const Entry& e, double v) {
      p.require_positive(e, v, "the LSB", unit);
      if (!imu.quantize) {
        p.reject(e,
                 "an LSB is only used when imu.quantize = true; set "
                 "quantize = true or remove this key");
      }
    });
  };
  imu.gyro_lsb_dps = lsb("gyro_lsb_dps", imu.gyro_lsb_dps, "deg/s");
  imu.accel_lsb_mps2 = lsb("accel_lsb_mps2", imu.accel_lsb_mps2, "m/s^2");
  return imu;
}

// [nav]: every key optional.
NavSettings read_nav(const Parser& p, const TableRef& t) {
  p.check_keys(t, kNavKeys);
  NavSettings nav;
  if (const auto e = p.find(t, "preset")) {
    nav.preset = p.choice(*e, kNavPresetNames, "navigation preset");
  }
  if (const auto e = p.find(t, "scheme")) {
    nav.scheme = p.choice(*e, kNavSchemeNames, "navigation scheme");
  }
  if (const auto e = p.find(t, "height")) {
    nav.height = p.choice(*e, kHeightModeNames, "height mode");
  }
  nav.output_hz = p.optional_number(
      t, "output_hz", nav.output_hz, "Hz",
      [&](const Entry& e, double v) { p.require_positive(e, v, "the output rate", "Hz"); });
  nav.damping_time_s = p.optional_number(
      t, "damping_time_s", nav.damping_time_s, "s", [&](const Entry& e, double v) {
        p.require_positive(e, v, "the damping time constant", "s");
        if (nav.height != HeightMode::damped) {
          p.reject(e,
                   "the damping time is only used with nav.height = \"damped\"; set "
                   "height = \"damped\" or remove this key");
        }
      });
  return nav;
}

// rate_hz / output_hz must be a whole number >= 1 (the navigator reports every k-th step).
bool divides(double rate_hz, double output_hz) {
  const double ratio = rate_hz / output_hz;
  return ratio >= 1.0 - 1e-12 && std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio;
}

}  // namespace

// --- Public API ---

std::string_view to_string(MotionKind kind) {
  return name_of(kMotionKindNames, kind);
}
std::string_view to_string(ImuOutputKind output) {
  return name_of(kImuOutputNames, output);
}
std::string_view to_string(NavPreset preset) {
  return name_of(kNavPresetNames, preset);
}
std::string_view to_string(NavScheme scheme) {
  return name_of(kNavSchemeNames, scheme);
}
std::string_view to_string(HeightMode height) {
  return name_of(kHeightModeNames, height);
}

std::optional<MotionKind> motion_kind_from_string(std::string_view text) {
  return value_of(kMotionKindNames, text);
}
std::optional<ImuOutputKind> imu_output_from_string(std::string_view text) {
  return value_of(kImuOutputNames, text);
}
std::optional<NavPreset> nav_preset_from_string(std::string_view text) {
  return value_of(kNavPresetNames, text);
}
std::optional<NavScheme> nav_scheme_from_string(std::string_view text) {
  return value_of(kNavSchemeNames, text);
}
std::optional<HeightMode> height_mode_from_string(std::string_view text) {
  return value_of(kHeightModeNames, text);
}

Scenario parse_scenario(std::string_view toml_text, const std::string& source_name) {
  const Parser p(source_name);
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    throw ScenarioError(location(source_name, e.source()) +
                        ": not valid TOML: " + std::string(e.description()) +
                        " (fix the syntax at this position; see https://toml.io)");
  }
  const TableRef top{&root, "", "the top level of the file", root.source()};
  p.check_keys(top, kTopLevelKeys);

  Scenario s;
  s.source = source_name;
  s.name = std::filesystem::path(source_name).stem().string();
  if (s.name.empty()) {
    s.name = "scenario";
  }
  if (const auto e = p.find(top, "name")) {
    s.name = p.string(*e, "a string (the scenario's name)");
    if (s.name.empty()) {
      p.fail(e->where, e->path, "expected a non-empty string; remove the key to use the file name");
    }
  }

  const Entry duration = p.require(top, "duration_s", "a number (s) > 0, the length of the run");
  s.duration_s = p.number(duration, "s");
  p.require_positive(duration, s.duration_s, "the duration", "s");

  const auto rate_entry = p.find(top, "rate_hz");
  if (rate_entry) {
    s.rate_hz = p.number(*rate_entry, "Hz");
    p.require_positive(*rate_entry, s.rate_hz, "the IMU sample rate", "Hz");
  }
  if (!(s.duration_s * s.rate_hz >= 1.0)) {
    p.reject(duration, "the run must hold at least one IMU sample (duration_s * rate_hz = " +
                           format_number(s.duration_s * s.rate_hz) + ")");
  }

  if (const auto e = p.find(top, "seed")) {
    const std::string expected = "an integer in [0, 9223372036854775807]";
    const std::int64_t seed = p.integer(*e, expected);
    if (seed < 0) {
      p.reject(*e, "the seed must be >= 0");
    }
    s.seed = static_cast<std::uint64_t>(seed);
  }

  const auto start = p.sub_table(top, "start");
  if (!start) {
    p.fail(top.where, "start",
           "required table is missing; add a [start] table with at least lat_deg and lon_deg");
  }
  s.start = read_start(p, *start);

  if (const auto motion = p.find(top, "motion")) {
    const auto* array = motion->node->as_array();
    if (array == nullptr) {
      p.fail(motion->where, "motion",
             "expected an array of tables (write each segment as a [[motion]] table), got " +
                 describe(*motion->node));
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const std::string path = "motion[" + std::to_string(i) + "]";
      const auto* table = element.as_table();
      if (table == nullptr) {
        p.fail(element.source(), path,
               "expected a table ([[motion]] with kind and duration_s), got " + describe(element));
      }
      const TableRef ref{table, path, path, table->source()};
      s.motions.push_back(read_motion(p, ref, s.rate_hz));
      s.motion_locations.push_back({table->source().begin.line, table->source().begin.column});
    }
  }

  if (const auto imu = p.sub_table(top, "imu")) {
    s.imu = read_imu(p, *imu);
  }
  const auto nav = p.sub_table(top, "nav");
  if (nav) {
    s.nav = read_nav(p, *nav);
  }

  // Checks across tables.
  if (!divides(s.rate_hz, s.nav.output_hz)) {
    const std::string rule =
        "rate_hz = " + format_number(s.rate_hz) +
        " must be a whole multiple of nav.output_hz = " + format_number(s.nav.output_hz) +
        " (the navigator reports every k-th step)";
    const auto output_entry = nav ? p.find(*nav, "output_hz") : std::nullopt;
    if (output_entry) {
      p.reject(*output_entry,
               rule + "; choose an output rate that divides rate_hz, e.g. " +
                   format_number(s.rate_hz / std::ceil(s.rate_hz / s.nav.output_hz)) + " Hz");
    }
    if (rate_entry) {
      p.reject(*rate_entry, rule + " (the default); set nav.output_hz to a divisor of rate_hz");
    }
    p.fail(top.where, "nav.output_hz", rule);
  }
  if (s.imu.output == ImuOutputKind::increments && s.nav.scheme == NavScheme::seed) {
    const auto scheme_entry = nav ? p.find(*nav, "scheme") : std::nullopt;
    if (scheme_entry) {
      p.reject(*scheme_entry,
               "the seed scheme integrates rate samples, but imu.output = \"increments\"; set "
               "scheme = \"compensated\" or imu.output = \"rates\"");
    }
    const auto imu = p.sub_table(top, "imu");
    p.reject(*p.find(*imu, "output"),
             "the default nav.scheme = \"seed\" integrates rate samples only; set nav.scheme = "
             "\"compensated\" or output = \"rates\"");
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) {
    std::error_code cwd_ec;
    const auto cwd = std::filesystem::current_path(cwd_ec);
    throw ScenarioError(
        name + ": scenario file not found; check the path (relative paths are taken from " +
        (cwd_ec ? std::string("the current directory") : "the current directory, " + cwd.string()) +
        ") or start from a copy of one of the files in examples/");
  }
  if (std::filesystem::is_directory(status)) {
    throw ScenarioError(name +
                        ": is a directory, not a scenario file; give the path of a .toml file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ScenarioError(name +
                        ": cannot open the scenario file for reading; check its permissions");
  }
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) {
    throw ScenarioError(name + ": reading the scenario file failed; check the file and the disk");
  }
  return parse_scenario(text, name);
}

std::string motion_origin(const Scenario& scenario, std::size_t index) {
  if (index >= scenario.motions.size()) {
    throw std::out_of_range("motion_origin: motion[" + std::to_string(index) +
                            "] does not exist; the scenario has " +
                            std::to_string(scenario.motions.size()) + " motions");
  }
  std::string out = scenario.source.string();
  if (index < scenario.motion_locations.size() && scenario.motion_locations[index].line != 0) {
    out += ":" + std::to_string(scenario.motion_locations[index].line) + ":" +
           std::to_string(scenario.motion_locations[index].column);
  }
  return out + ": motion[" + std::to_string(index) + "] (" +
         std::string(to_string(scenario.motions[index].kind)) + ")";
}

}  // namespace sins::sim
