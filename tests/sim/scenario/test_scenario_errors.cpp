// Scenario files (host_sim/scenario/include/sins_sim/scenario.hpp): every error names the file,
// the line and column, the key path and what is expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <string_view>

#include "sins_sim/scenario.hpp"

namespace {

using sins::sim::load_scenario;
using sins::sim::parse_scenario;
using sins::sim::ScenarioError;

// Lines 1-4: a valid scenario that ends inside [start].
const std::string kHead =
    "duration_s = 60\n"
    "[start]\n"
    "lat_deg = 55.75\n"
    "lon_deg = 37.6\n";

// The message of the ScenarioError that parsing `text` as bad.toml throws ("" and a test failure
// when it does not throw).
std::string error_of(const std::string& text) {
  try {
    static_cast<void>(parse_scenario(text, "bad.toml"));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ScenarioError for:\n" << text;
  return {};
}

void expect_contains(const std::string& message, std::initializer_list<std::string_view> parts) {
  for (const auto part : parts) {
    EXPECT_NE(message.find(part), std::string::npos)
        << "missing \"" << part << "\" in\n  " << message;
  }
}

// --- The form of the message ---

TEST(ScenarioErrors, WrongTypeNamesFileLineColumnKeyAndExpectation) {
  const std::string text = kHead +
                           "[[motion]]\n"            // 5
                           "kind = \"hold\"\n"       // 6
                           "duration_s = 10\n"       // 7
                           "[[motion]]\n"            // 8
                           "kind = \"hold\"\n"       // 9
                           "duration_s = 10\n"       // 10
                           "[[motion]]\n"            // 11
                           "kind = \"turn\"\n"       // 12
                           "duration_s = 10\n"       // 13
                           "rate_dps = \"fast\"\n";  // 14
  const std::string msg = error_of(text);
  expect_contains(msg,
                  {"bad.toml:14:1: motion[2].rate_dps: expected a number (deg/s), got a string"});
  expect_contains(msg, {"\"fast\""});
}

TEST(ScenarioErrors, ImpossibleValueShowsTheValueAndTheRule) {
  const std::string msg = error_of(
      "duration_s = 60\n"
      "[start]\n"
      "lat_deg = 95\n"
      "lon_deg = 37.6\n");
  expect_contains(msg, {"bad.toml:3:1: start.lat_deg = 95: latitude must be within [-90, 90] deg"});
}

TEST(ScenarioErrors, ColumnIsTheKeysColumn) {
  const std::string msg = error_of(kHead + "   speed_mps = -1\n");
  expect_contains(msg, {"bad.toml:5:4: start.speed_mps = -1: speed must be >= 0 m/s"});
}

// --- TOML syntax and files ---

TEST(ScenarioErrors, SyntaxErrorPassesTomlDescriptionAndPosition) {
  const std::string msg = error_of(
      "duration_s = 60\n"
      "rate_hz = \n"
      "[start]\n");
  expect_contains(msg, {"bad.toml:2:", "not valid TOML", "expected", "fix the syntax"});
}

TEST(ScenarioErrors, DuplicateKeyIsASyntaxError) {
  const std::string msg = error_of(kHead + "lat_deg = 1\n");
  expect_contains(msg, {"bad.toml:5:", "not valid TOML", "lat_deg"});
}

TEST(ScenarioErrors, SyntaxErrorInAFileNamesThePath) {
  const std::filesystem::path file =
      std::filesystem::path(testing::TempDir()) / "sins_scenario_syntax.toml";
  {
    std::ofstream out(file, std::ios::binary);
    out << kHead << "[imu\n";
  }
  try {
    static_cast<void>(load_scenario(file));
    ADD_FAILURE() << "an unterminated table header must be rejected";
  } catch (const ScenarioError& e) {
    expect_contains(e.what(), {file.string() + ":5:", "not valid TOML"});
  }
  std::filesystem::remove(file);
}

TEST(ScenarioErrors, MissingFileSaysSoAndHowToFix) {
  const std::filesystem::path file =
      std::filesystem::path(testing::TempDir()) / "no_such_dir" / "nowhere.toml";
  try {
    static_cast<void>(load_scenario(file));
    ADD_FAILURE() << "a missing file must be rejected";
  } catch (const ScenarioError& e) {
    expect_contains(e.what(),
                    {file.string() + ": scenario file not found", "check the path", "examples/"});
  }
}

TEST(ScenarioErrors, DirectoryIsNotAScenarioFile) {
  try {
    static_cast<void>(load_scenario(testing::TempDir()));
    ADD_FAILURE() << "a directory must be rejected";
  } catch (const ScenarioError& e) {
    expect_contains(e.what(), {"is a directory", ".toml"});
  }
}

// --- Unknown keys ---

TEST(ScenarioErrors, UnknownTopLevelKeyListsTheAllowedKeys) {
  const std::string msg = error_of("duraton_s = 60\n[start]\nlat_deg = 1\nlon_deg = 2\n");
  expect_contains(msg,
                  {"bad.toml:1:1: duraton_s: unknown top-level key", "did you mean duration_s?",
                   "allowed keys: name, duration_s, rate_hz, seed, start, motion, imu, nav"});
}

TEST(ScenarioErrors, UnknownStartKeySuggestsTheKeyWithItsUnit) {
  const std::string msg = error_of(
      "duration_s = 60\n"
      "[start]\n"
      "lat = 55.75\n"
      "lon_deg = 37.6\n");
  expect_contains(msg, {"bad.toml:3:1: start.lat: unknown key in [start]", "did you mean lat_deg?",
                        "allowed keys: lat_deg, lon_deg, height_m, heading_deg, pitch_deg, "
                        "roll_deg, speed_mps"});
}

TEST(ScenarioErrors, UnknownKeyIsReportedBeforeAMissingOne) {
  // lat_degg is a typo of the required lat_deg: the typo is what the user must fix.
  const std::string msg = error_of("duration_s = 60\n[start]\nlon_deg = 1\nlat_degg = 5\n");
  expect_contains(msg, {"bad.toml:4:1: start.lat_degg: unknown key", "did you mean lat_deg?"});
}

TEST(ScenarioErrors, FirstUnknownKeyInFileOrderIsReported) {
  const std::string msg = error_of(kHead + "zeta = 1\nalpha = 2\n");
  expect_contains(msg, {"bad.toml:5:1: start.zeta: unknown key"});
}

TEST(ScenarioErrors, UnknownImuAndNavKeysListTheirTables) {
  expect_contains(
      error_of(kHead + "[imu]\ngyro_noise_dpss = 0.001\n"),
      {"bad.toml:6:1: imu.gyro_noise_dpss: unknown key in [imu]", "did you mean gyro_noise_dps?",
       "allowed keys: output, gyro_bias_body_dph, accel_bias_body_mps2, gyro_noise_dps, "
       "accel_noise_mps2, spikes_per_s, spike_gyro_dps, spike_accel_mps2, quantize, "
       "gyro_lsb_dps, accel_lsb_mps2"});
  expect_contains(error_of(kHead + "[nav]\nprecision = \"f64\"\n"),
                  {"bad.toml:6:1: nav.precision: unknown key in [nav]",
                   "allowed keys: preset, scheme, height, output_hz, damping_time_s"});
  expect_contains(error_of(kHead + "[imu.gyro]\nnoise = 1\n"),
                  {"bad.toml:5:", "imu.gyro: unknown key in [imu]"});
}

TEST(ScenarioErrors, UnknownMotionKeyListsTheKeysOfItsKind) {
  const std::string msg = error_of(kHead +
                                   "[[motion]]\n"       // 5
                                   "kind = \"turn\"\n"  // 6
                                   "duration_s = 10\n"  // 7
                                   "rate_dpss = 3\n");  // 8
  expect_contains(msg,
                  {"bad.toml:8:1: motion[0].rate_dpss: unknown key in motion[0] (a turn motion)",
                   "did you mean rate_dps?", "allowed keys: kind, duration_s, rate_dps"});
}

TEST(ScenarioErrors, KeyOfAnotherMotionKindIsAnError) {
  const std::string msg = error_of(kHead +
                                   "[[motion]]\n"          // 5
                                   "kind = \"hold\"\n"     // 6
                                   "duration_s = 10\n"     // 7
                                   "[[motion]]\n"          // 8
                                   "kind = \"climb\"\n"    // 9
                                   "duration_s = 10\n"     // 10
                                   "rate_mps = 5\n"        // 11
                                   "frequency_hz = 3\n");  // 12
  expect_contains(msg, {"bad.toml:12:1: motion[1].frequency_hz: this key belongs to a coning or "
                        "sculling motion, not to a climb motion",
                        "a climb motion takes: kind, duration_s, rate_mps"});
}

TEST(ScenarioErrors, HoldTakesNoParameters) {
  const std::string msg =
      error_of(kHead + "[[motion]]\nkind = \"hold\"\nduration_s = 1\nrate_dps = 1\n");
  expect_contains(msg, {"bad.toml:8:1: motion[0].rate_dps: this key belongs to a turn motion, not "
                        "to a hold motion; a hold motion takes: kind, duration_s"});
}

// --- Wrong types ---

TEST(ScenarioErrors, WrongTypesSayWhatWasFound) {
  expect_contains(error_of("duration_s = \"10 min\"\n[start]\nlat_deg = 1\nlon_deg = 2\n"),
                  {"bad.toml:1:1: duration_s: expected a number (s), got a string (\"10 min\")"});
  expect_contains(error_of(kHead + "speed_mps = true\n"),
                  {"bad.toml:5:1: start.speed_mps: expected a number (m/s), got a boolean (true)"});
  expect_contains(error_of("seed = 1.5\n" + kHead),
                  {"bad.toml:1:1: seed: expected an integer", "got a floating-point number (1.5)"});
  expect_contains(error_of("name = 3\n" + kHead),
                  {"bad.toml:1:1: name: expected a string", "got an integer (3)"});
  expect_contains(
      error_of(kHead + "[imu]\nquantize = 1\n"),
      {"bad.toml:6:1: imu.quantize: expected a boolean (true or false), got an integer"});
  expect_contains(error_of(kHead + "[nav]\npreset = 64\n"),
                  {"bad.toml:6:1: nav.preset: expected a string, one of \"f32\", \"f64\", \"q64\", "
                   "got an integer (64)"});
  expect_contains(error_of("start = 5\nduration_s = 1\n"),
                  {"bad.toml:1:1: start: expected a table ([start]), got an integer"});
  expect_contains(
      error_of(kHead + "[motion]\nkind = \"hold\"\n"),
      {"bad.toml:5:", "motion: expected an array of tables", "[[motion]]", "got a table"});
  expect_contains(error_of("motion = [1]\n" + kHead),
                  {"bad.toml:1:", "motion[0]: expected a table", "got an integer (1)"});
  expect_contains(error_of(kHead + "height_m = 1979-05-27\n"),
                  {"bad.toml:5:1: start.height_m: expected a number (m), got a date"});
}

TEST(ScenarioErrors, NonFiniteNumbersAreRejected) {
  expect_contains(error_of(kHead + "heading_deg = nan\n"),
                  {"bad.toml:5:1: start.heading_deg = nan: expected a finite number (deg)"});
  expect_contains(error_of(kHead + "height_m = -inf\n"),
                  {"bad.toml:5:1: start.height_m = -inf: expected a finite number (m)"});
}

TEST(ScenarioErrors, VectorMustBeThreeNumbers) {
  expect_contains(error_of(kHead + "[imu]\ngyro_bias_body_dph = [1, 2]\n"),
                  {"bad.toml:6:1: imu.gyro_bias_body_dph: expected an array of 3 numbers [x, y, z] "
                   "(deg/h, body axes), got an array of 2 elements"});
  expect_contains(error_of(kHead + "[imu]\naccel_bias_body_mps2 = 0.01\n"),
                  {"bad.toml:6:1: imu.accel_bias_body_mps2: expected an array of 3 numbers",
                   "(m/s^2, body axes), got a floating-point number (0.01)"});
  expect_contains(
      error_of(kHead + "[imu]\ngyro_bias_body_dph = [1, \"2\", 3]\n"),
      {"bad.toml:6:", "imu.gyro_bias_body_dph[1]: expected a number (deg/h), got a string"});
  expect_contains(error_of(kHead + "[imu]\ngyro_bias_body_dph = [1, 2, 3, 4]\n"),
                  {"got an array of 4 elements"});
}

// --- Missing keys ---

TEST(ScenarioErrors, MissingRequiredKeysAreNamed) {
  expect_contains(error_of("[start]\nlat_deg = 1\nlon_deg = 2\n"),
                  {"bad.toml:1:1: duration_s: required key is missing from the top level",
                   "expected a number (s) > 0"});
  expect_contains(error_of("duration_s = 1\n"),
                  {"bad.toml:1:1: start: required table is missing", "lat_deg and lon_deg"});
  expect_contains(error_of("duration_s = 1\n\n[start]\nlon_deg = 2\n"),
                  {"bad.toml:3:", "start.lat_deg: required key is missing from [start]",
                   "expected a number (deg"});
  expect_contains(error_of(kHead + "[[motion]]\nduration_s = 1\n"),
                  {"bad.toml:5:1: motion[0].kind: required key is missing from motion[0]",
                   "expected a string, one of \"hold\", \"turn\", \"climb\", \"accelerate\", "
                   "\"coning\", \"sculling\", \"wobble\""});
  expect_contains(error_of(kHead + "[[motion]]\nkind = \"turn\"\nduration_s = 1\n"),
                  {"bad.toml:5:1: motion[0].rate_dps: required key is missing from motion[0] (a "
                   "turn motion); expected a number (deg/s, positive turns right)"});
  expect_contains(
      error_of(kHead + "[[motion]]\nkind = \"wobble\"\nduration_s = 10\nlateral_m = 1\n"),
      {"bad.toml:5:1: motion[0].period_s: required key is missing"});
  expect_contains(error_of(kHead + "[[motion]]\nkind = \"coning\"\nduration_s = 10\n"
                                   "half_angle_deg = 1\n"),
                  {"bad.toml:5:1: motion[0].frequency_hz: required key is missing"});
}

// --- Impossible values ---

TEST(ScenarioErrors, DurationsMustBePositive) {
  expect_contains(error_of("duration_s = 0\n[start]\nlat_deg = 1\nlon_deg = 2\n"),
                  {"bad.toml:1:1: duration_s = 0: the duration must be > 0 s"});
  expect_contains(error_of("duration_s = -5.5\n[start]\nlat_deg = 1\nlon_deg = 2\n"),
                  {"bad.toml:1:1: duration_s = -5.5: the duration must be > 0 s"});
  expect_contains(error_of(kHead + "[[motion]]\nkind = \"hold\"\nduration_s = 0\n"),
                  {"bad.toml:7:1: motion[0].duration_s = 0: the duration must be > 0 s"});
  expect_contains(error_of("duration_s = 0.0001\n[start]\nlat_deg = 1\nlon_deg = 2\n"),
                  {"bad.toml:1:1: duration_s = 0.0001: the run must hold at least one IMU sample"});
}

TEST(ScenarioErrors, RatesAndFrequenciesMustBePositive) {
  expect_contains(error_of("rate_hz = 0\n" + kHead),
                  {"bad.toml:1:1: rate_hz = 0: the IMU sample rate must be > 0 Hz"});
  expect_contains(error_of(kHead + "[[motion]]\nkind = \"coning\"\nduration_s = 1\n"
                                   "half_angle_deg = 1\nfrequency_hz = 0\n"),
                  {"bad.toml:9:1: motion[0].frequency_hz = 0: the frequency must be > 0 Hz"});
  expect_contains(error_of(kHead + "[[motion]]\nkind = \"sculling\"\nduration_s = 1\n"
                                   "frequency_hz = 500\n"),
                  {"bad.toml:8:1: motion[0].frequency_hz = 500: the frequency must be below half "
                   "the IMU rate (rate_hz / 2 = 500 Hz)"});
  expect_contains(
      error_of(kHead + "[[motion]]\nkind = \"wobble\"\nduration_s = 1\nperiod_s = -8\n"),
      {"bad.toml:8:1: motion[0].period_s = -8: the period must be > 0 s"});
  expect_contains(error_of(kHead + "[nav]\noutput_hz = 0\n"),
                  {"bad.toml:6:1: nav.output_hz = 0: the output rate must be > 0 Hz"});
}

TEST(ScenarioErrors, StartValuesOutOfRange) {
  expect_contains(error_of("duration_s = 1\n[start]\nlat_deg = -90.5\nlon_deg = 0\n"),
                  {"bad.toml:3:1: start.lat_deg = -90.5: latitude must be within [-90, 90] deg"});
  expect_contains(error_of(kHead + "pitch_deg = 91\n"),
                  {"bad.toml:5:1: start.pitch_deg = 91: pitch must be within [-90, 90] deg"});
  expect_contains(error_of(kHead + "roll_deg = 181\n"),
                  {"bad.toml:5:1: start.roll_deg = 181: roll must be within [-180, 180] deg"});
  expect_contains(error_of(kHead + "height_m = 200000\n"),
                  {"bad.toml:5:1: start.height_m = 200000: height above the ellipsoid must be "
                   "within [-10000, 100000] m"});
  expect_contains(error_of("duration_s = 1\n[start]\nlat_deg = 0\nlon_deg = 400\n"),
                  {"bad.toml:4:1: start.lon_deg = 400: longitude must be within [-360, 360] deg"});
}

TEST(ScenarioErrors, MotionAmplitudesOutOfRange) {
  expect_contains(error_of(kHead + "[[motion]]\nkind = \"coning\"\nduration_s = 1\n"
                                   "half_angle_deg = 90\nfrequency_hz = 1\n"),
                  {"bad.toml:8:1: motion[0].half_angle_deg = 90: the half-cone angle must be "
                   "within [0, 90) deg"});
  expect_contains(error_of(kHead + "[[motion]]\nkind = \"wobble\"\nduration_s = 1\n"
                                   "roll_deg = -95\nperiod_s = 1\n"),
                  {"bad.toml:8:1: motion[0].roll_deg = -95: the roll amplitude must be within "
                   "[-90, 90] deg"});
}

TEST(ScenarioErrors, ImuFiguresMustNotBeNegative) {
  expect_contains(
      error_of(kHead + "[imu]\ngyro_noise_dps = -0.001\n"),
      {"bad.toml:6:1: imu.gyro_noise_dps = -0.001: the noise sigma must be >= 0 deg/s"});
  expect_contains(error_of(kHead + "[imu]\nspikes_per_s = -1\n"),
                  {"bad.toml:6:1: imu.spikes_per_s = -1: the spike rate must be >= 0 1/s"});
  expect_contains(error_of(kHead + "[imu]\nspike_accel_mps2 = -0.1\n"),
                  {"bad.toml:6:1: imu.spike_accel_mps2 = -0.1: the spike amplitude must be >= 0"});
}

TEST(ScenarioErrors, SeedMustNotBeNegative) {
  expect_contains(error_of("seed = -1\n" + kHead),
                  {"bad.toml:1:1: seed = -1: the seed must be >= 0"});
}

TEST(ScenarioErrors, UnknownNamesListTheValidOnes) {
  expect_contains(error_of(kHead + "[[motion]]\nkind = \"trun\"\nduration_s = 1\n"),
                  {"bad.toml:6:1: motion[0].kind = \"trun\": unknown motion kind; expected one of "
                   "\"hold\", \"turn\", \"climb\", \"accelerate\", \"coning\", \"sculling\", "
                   "\"wobble\"",
                   "did you mean \"turn\"?"});
  expect_contains(error_of(kHead + "[nav]\npreset = \"f16\"\n"),
                  {"bad.toml:6:1: nav.preset = \"f16\": unknown navigation preset; expected one of "
                   "\"f32\", \"f64\", \"q64\""});
  expect_contains(error_of(kHead + "[nav]\nscheme = \"coning\"\n"),
                  {"bad.toml:6:1: nav.scheme = \"coning\": unknown navigation scheme; expected one "
                   "of \"seed\", \"compensated\""});
  expect_contains(error_of(kHead + "[nav]\nheight = \"baro\"\n"),
                  {"bad.toml:6:1: nav.height = \"baro\": unknown height mode; expected one of "
                   "\"free\", \"fixed\", \"damped\""});
  expect_contains(error_of(kHead + "[imu]\noutput = \"Rates\"\n"),
                  {"bad.toml:6:1: imu.output = \"Rates\": unknown IMU output; expected one of "
                   "\"rates\", \"increments\"",
                   "did you mean \"rates\"?"});
}

TEST(ScenarioErrors, EmptyNameIsRejected) {
  expect_contains(error_of("name = \"\"\n" + kHead),
                  {"bad.toml:1:1: name: expected a non-empty string"});
}

// --- Checks across keys ---

TEST(ScenarioErrors, OutputRateMustDivideTheImuRate) {
  expect_contains(error_of(kHead + "[nav]\noutput_hz = 300\n"),
                  {"bad.toml:6:1: nav.output_hz = 300: rate_hz = 1000 must be a whole multiple of "
                   "nav.output_hz = 300",
                   "e.g. 250 Hz"});
  expect_contains(error_of("rate_hz = 150\n" + kHead),
                  {"bad.toml:1:1: rate_hz = 150: rate_hz = 150 must be a whole multiple of "
                   "nav.output_hz = 100",
                   "set nav.output_hz to a divisor of rate_hz"});
  expect_contains(error_of(kHead + "[nav]\noutput_hz = 2000\n"),
                  {"bad.toml:6:1: nav.output_hz = 2000: rate_hz = 1000 must be a whole multiple"});
}

TEST(ScenarioErrors, SettingsThatDoNothingAreRejected) {
  expect_contains(error_of(kHead + "[imu]\ngyro_lsb_dps = 0.001\n"),
                  {"bad.toml:6:1: imu.gyro_lsb_dps = 0.001: an LSB is only used when "
                   "imu.quantize = true"});
  expect_contains(error_of(kHead + "[nav]\ndamping_time_s = 50\n"),
                  {"bad.toml:6:1: nav.damping_time_s = 50: the damping time is only used with "
                   "nav.height = \"damped\""});
}

TEST(ScenarioErrors, SeedSchemeNeedsRateSamples) {
  expect_contains(error_of(kHead + "[imu]\noutput = \"increments\"\n"),
                  {"bad.toml:6:1: imu.output = \"increments\": the default nav.scheme = \"seed\" "
                   "integrates rate samples only"});
  expect_contains(error_of(kHead + "[imu]\noutput = \"increments\"\n[nav]\nscheme = \"seed\"\n"),
                  {"bad.toml:8:1: nav.scheme = \"seed\": the seed scheme integrates rate samples",
                   "scheme = \"compensated\""});
}

}  // namespace
