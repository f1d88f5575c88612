// The `sins` tool's subcommands, in process: files written, their columns, the report, and the
// errors a user sees for bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sins_sim/app/commands.hpp"
#include "sins_sim/app/nav_driver.hpp"
#include "sins_test/errors.hpp"

namespace {

namespace fs = std::filesystem;
using sins::sim::app::NavigateOptions;
using sins::sim::app::RunOptions;
using sins::sim::app::SimulateOptions;

// A fresh directory per test under the system's temporary directory.
fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sins_tool_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  return file;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count_lines(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) {
    n += c == '\n' ? 1U : 0U;
  }
  return n;
}

// A short level flight with perfect sensors.
const char* const kFlight = R"(
name = "short_flight"
duration_s = 5.0
rate_hz = 1000
seed = 7
[start]
lat_deg = 60.0
lon_deg = 30.0
height_m = 1000.0
heading_deg = 45.0
speed_mps = 100.0
[[motion]]
kind = "hold"
duration_s = 5.0
[nav]
preset = "f64"
scheme = "seed"
height = "fixed"
)";

using sins_test::error_of;

TEST(SinsTool, RunWritesReportWithEveryFieldAndSmallErrors) {
  const fs::path dir = scratch_dir("run");
  RunOptions o;
  o.scenario = write_file(dir / "flight.toml", kFlight);
  o.report_json = dir / "report.json";
  o.errors_csv = dir / "errors.csv";
  o.progress = false;
  sins::sim::app::run_command(o);
  const auto report = nlohmann::json::parse(read_file(*o.report_json));
  EXPECT_EQ(report.at("scenario"), "short_flight");
  EXPECT_EQ(report.at("preset"), "f64");
  EXPECT_EQ(report.at("scheme"), "seed");
  EXPECT_EQ(report.at("steps"), 5000);
  for (const char* group : {"max", "final"}) {
    for (const char* key : {"horizontal_m", "height_m", "velocity_mps", "attitude_rad",
                            "heading_rad", "pitch_rad", "roll_rad"}) {
      ASSERT_TRUE(report.at(group).contains(key)) << group << "." << key;
      EXPECT_GE(report.at(group).at(key).get<double>(), 0.0);
    }
  }
  // Perfect sensors through binary32 frames: 5 s of level flight stays within millimetres.
  EXPECT_LT(report.at("max").at("horizontal_m").get<double>(), 1e-2);
  EXPECT_LT(report.at("max").at("attitude_rad").get<double>(), 1e-6);
  const std::string csv = read_file(*o.errors_csv);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,err_north_m,err_east_m,err_up_m,err_vn_mps,err_ve_mps,err_vu_mps,"
            "err_heading_rad,err_pitch_rad,err_roll_rad");
  EXPECT_EQ(count_lines(csv), 1U + 501U);  // header, t = 0 and 100 Hz for 5 s
}

// Classical coning (1 deg, 10 Hz, 60 s) through the whole chain: the sensor model with the seed's
// accelerometer positions, binary32 frames, the kernel's size-effect compensation and the
// compensated scheme on increments. The velocity error is the one the coning residual's tilt
// causes with exact signals and no size effect (9.4e-5 m/s, sim_kernel_on_trajectories_tests):
// the size-effect compensation adds no drift. (Estimating the change of rate from a quadratic
// instead of a cubic fit gives 1.2e-3 m/s here.)
TEST(SinsTool, ConingThroughTheWholeChainAddsNoVelocityDrift) {
  const fs::path dir = scratch_dir("coning");
  RunOptions o;
  o.scenario = fs::path(SINS_EXAMPLES_DIR) / "coning.toml";
  o.report_json = dir / "report.json";
  o.progress = false;
  sins::sim::app::run_command(o);
  const auto report = nlohmann::json::parse(read_file(*o.report_json));
  const double velocity = report.at("max").at("velocity_mps").get<double>();
  std::printf(
      "[ figures  ] coning through the sensor model: velocity %.3e m/s, attitude %.3e rad\n",
      velocity, report.at("max").at("attitude_rad").get<double>());
  EXPECT_LT(velocity, 1.2e-4);
  EXPECT_LT(report.at("max").at("attitude_rad").get<double>(), 3.1e-7);
}

TEST(SinsTool, SimulateThenNavigateWritesTheDocumentedFiles) {
  const fs::path dir = scratch_dir("simulate");
  SimulateOptions s;
  s.scenario = write_file(dir / "flight.toml", kFlight);
  s.output_dir = dir / "out";
  s.progress = false;
  sins::sim::app::simulate_command(s);
  EXPECT_EQ(fs::file_size(s.output_dir / "imu.bin"), 5000U * 32U);
  const std::string truth = read_file(s.output_dir / "truth.csv");
  EXPECT_EQ(truth.substr(0, truth.find('\n')),
            "t_s,lat_deg,lon_deg,height_m,ve_mps,vn_mps,vu_mps,heading_deg,pitch_deg,roll_deg");
  EXPECT_EQ(count_lines(truth), 1U + 5001U);  // t_0 = 0 to t_5000

  NavigateOptions n;
  n.frames = s.output_dir / "imu.bin";
  n.scenario = s.scenario;
  n.output_dir = dir / "nav";
  n.progress = false;
  n.overrides.output_hz = 10.0;
  sins::sim::app::navigate_command(n);
  const std::string nav = read_file(n.output_dir / "nav.csv");
  EXPECT_EQ(nav.substr(0, nav.find('\n')),
            "t_s,lat_deg,lon_deg,height_m,ve_mps,vn_mps,vu_mps,heading_deg,pitch_deg,roll_deg,"
            "status");
  EXPECT_EQ(count_lines(nav), 1U + 51U);  // t = 0 and 10 Hz for 5 s
}

// initial.txt holds the start state exactly, as binary64 bit patterns; --imu-output switches the
// frames to increments without editing the scenario, and a bad value names the flag.
TEST(SinsTool, SimulateWritesTheExactStartStateAndTakesTheImuOutputOverride) {
  const fs::path dir = scratch_dir("initial");
  SimulateOptions s;
  s.scenario = write_file(dir / "flight.toml", kFlight);
  s.output_dir = dir / "out";
  s.progress = false;
  s.imu_output = "increments";
  sins::sim::app::simulate_command(s);
  const std::string initial = read_file(s.output_dir / "initial.txt");
  // 60 deg = 1.0471975511965976 rad is 0x3ff0c152382d7365; 1000 Hz is 0x408f400000000000.
  EXPECT_NE(initial.find("\nlat_rad 3ff0c152382d7365\n"), std::string::npos) << initial;
  EXPECT_NE(initial.find("\nrate_hz 408f400000000000\n"), std::string::npos) << initial;
  EXPECT_NE(initial.find("\nvertical fixed\n"), std::string::npos) << initial;
  const std::string frames = read_file(s.output_dir / "imu.bin");
  ASSERT_EQ(frames.size(), 5000U * 32U);
  EXPECT_NE(static_cast<unsigned char>(frames[3]) & sins::proto::ImuFrame::status_increments, 0U);

  s.imu_output = "counts";
  const std::string error = error_of([&] { sins::sim::app::simulate_command(s); });
  EXPECT_NE(error.find("--imu-output counts"), std::string::npos) << error;
  EXPECT_NE(error.find("\"rates\" or \"increments\""), std::string::npos) << error;
}

TEST(SinsTool, BadInputsNameTheInputAndTheRemedy) {
  const fs::path dir = scratch_dir("errors");
  const fs::path scenario = write_file(dir / "flight.toml", kFlight);

  RunOptions bad_preset;
  bad_preset.scenario = scenario;
  bad_preset.overrides.preset = "f16";
  bad_preset.progress = false;
  const std::string preset_error = error_of([&] { sins::sim::app::run_command(bad_preset); });
  EXPECT_NE(preset_error.find("--preset f16"), std::string::npos) << preset_error;
  EXPECT_NE(preset_error.find("f32, f64 or q64"), std::string::npos) << preset_error;

  SimulateOptions s;
  s.scenario = scenario;
  s.output_dir = dir / "out";
  s.progress = false;
  sins::sim::app::simulate_command(s);
  const fs::path frames = s.output_dir / "imu.bin";
  std::string bytes = read_file(frames);

  // A truncated stream.
  const fs::path truncated = write_file(dir / "truncated.bin", bytes.substr(0, 32 * 10 + 5));
  NavigateOptions n;
  n.frames = truncated;
  n.scenario = scenario;
  n.output_dir = dir / "nav";
  n.progress = false;
  const std::string truncated_error = error_of([&] { sins::sim::app::navigate_command(n); });
  EXPECT_NE(truncated_error.find("325 bytes"), std::string::npos) << truncated_error;
  EXPECT_NE(truncated_error.find("truncated.bin"), std::string::npos) << truncated_error;

  // A damaged frame: frame 5 (bytes 128..159) has one payload bit flipped.
  bytes[4 * 32 + 9] = static_cast<char>(bytes[4 * 32 + 9] ^ 0x10);
  n.frames = write_file(dir / "damaged.bin", bytes);
  const std::string crc_error = error_of([&] { sins::sim::app::navigate_command(n); });
  EXPECT_NE(crc_error.find("frame 5 (bytes 128..159)"), std::string::npos) << crc_error;
  EXPECT_NE(crc_error.find("CRC"), std::string::npos) << crc_error;

  // The seed scheme cannot take increments: the scenario file names the line and the remedy.
  std::string increments = kFlight;
  increments += "[imu]\noutput = \"increments\"\n";
  RunOptions seed_on_increments;
  seed_on_increments.scenario = write_file(dir / "increments.toml", increments);
  seed_on_increments.progress = false;
  const std::string scheme_error =
      error_of([&] { sins::sim::app::run_command(seed_on_increments); });
  EXPECT_NE(scheme_error.find("increments.toml:"), std::string::npos) << scheme_error;
  EXPECT_NE(scheme_error.find("scheme = \"compensated\""), std::string::npos) << scheme_error;

  // The same combination given on the command line is caught by the navigation.
  RunOptions override_to_seed;
  std::string compensated = kFlight;
  compensated.replace(compensated.find("scheme = \"seed\""), 15, "scheme = \"compensated\"");
  compensated += "[imu]\noutput = \"increments\"\n";
  override_to_seed.scenario = write_file(dir / "compensated.toml", compensated);
  override_to_seed.overrides.scheme = "seed";
  override_to_seed.progress = false;
  const std::string override_error =
      error_of([&] { sins::sim::app::run_command(override_to_seed); });
  EXPECT_NE(override_error.find("--scheme compensated"), std::string::npos) << override_error;
}

}  // namespace
