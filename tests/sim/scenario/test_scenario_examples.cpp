// Scenario files (host_sim/scenario/include/sins_sim/scenario.hpp): the shipped examples parse to
// the values they state, and absent keys take the documented defaults.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sins_sim/scenario.hpp"

namespace {

using sins::sim::HeightMode;
using sins::sim::ImuOutputKind;
using sins::sim::load_scenario;
using sins::sim::MotionKind;
using sins::sim::NavPreset;
using sins::sim::NavScheme;
using sins::sim::parse_scenario;
using sins::sim::Scenario;

const std::filesystem::path kExamples{SINS_EXAMPLES_DIR};

double total_motion_s(const Scenario& s) {
  double sum = 0.0;
  for (const auto& m : s.motions) {
    sum += m.duration_s;
  }
  return sum;
}

TEST(ScenarioExamples, EveryExampleFileParses) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    if (entry.path().extension() == ".toml") {
      files.push_back(entry.path());
    }
  }
  ASSERT_GE(files.size(), 4U) << "examples/ should hold at least the four documented scenarios";
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    Scenario s;
    ASSERT_NO_THROW(s = load_scenario(file));
    EXPECT_EQ(s.name, file.stem().string()) << "each example's name matches its file";
    EXPECT_GT(s.duration_s, 0.0);
    EXPECT_LE(total_motion_s(s), s.duration_s + 1e-9) << "no example plans motion past its end";
    EXPECT_EQ(s.motion_locations.size(), s.motions.size());
  }
}

TEST(ScenarioExamples, SarFlightIsTheTenMinuteDemo) {
  const Scenario s = load_scenario(kExamples / "sar_flight.toml");
  EXPECT_EQ(s.name, "sar_flight");
  EXPECT_EQ(s.source, kExamples / "sar_flight.toml");
  EXPECT_EQ(s.duration_s, 600.0);
  EXPECT_EQ(s.rate_hz, 1000.0);
  EXPECT_EQ(s.seed, 1U);
  EXPECT_EQ(s.start.lat_deg, 55.75);
  EXPECT_EQ(s.start.lon_deg, 37.6);
  EXPECT_EQ(s.start.height_m, 3000.0);
  EXPECT_EQ(s.start.heading_deg, 90.0);
  EXPECT_EQ(s.start.pitch_deg, 0.0);
  EXPECT_EQ(s.start.roll_deg, 0.0);
  EXPECT_EQ(s.start.speed_mps, 200.0);

  ASSERT_EQ(s.motions.size(), 3U);
  EXPECT_EQ(s.motions[0].kind, MotionKind::wobble);
  EXPECT_EQ(s.motions[1].kind, MotionKind::turn);
  EXPECT_EQ(s.motions[2].kind, MotionKind::wobble);
  for (const std::size_t i : {0U, 2U}) {
    const auto& w = s.motions[i];
    EXPECT_EQ(w.lateral_m, 0.5);
    EXPECT_EQ(w.vertical_m, 0.3);
    EXPECT_EQ(w.roll_deg, 0.5);
    EXPECT_EQ(w.pitch_deg, 0.3);
    EXPECT_EQ(w.yaw_deg, 0.2);
    EXPECT_EQ(w.period_s, 8.0);
  }
  EXPECT_EQ(s.motions[1].rate_dps, 3.0);
  EXPECT_EQ(s.motions[1].duration_s, 62.0);
  EXPECT_EQ(total_motion_s(s), 600.0);

  EXPECT_EQ(s.imu.output, ImuOutputKind::rates);
  EXPECT_EQ(s.imu.gyro_noise_dps, 0.0013);
  EXPECT_EQ(s.imu.accel_noise_mps2, 0.003);
  EXPECT_EQ(s.imu.spikes_per_s, 0.5);
  EXPECT_EQ(s.imu.spike_gyro_dps, 0.05);
  EXPECT_EQ(s.imu.spike_accel_mps2, 0.1);
  EXPECT_TRUE(s.imu.gyro_bias_body_dph.isZero(0.0));
  EXPECT_TRUE(s.imu.accel_bias_body_mps2.isZero(0.0));
  EXPECT_FALSE(s.imu.quantize);

  EXPECT_EQ(s.nav.preset, NavPreset::f64);
  EXPECT_EQ(s.nav.scheme, NavScheme::seed);
  EXPECT_EQ(s.nav.height, HeightMode::damped);
  EXPECT_EQ(s.nav.output_hz, 100.0);

  // The turn's [[motion]] header, and the text that prefixes later messages about it.
  const std::string origin = sins::sim::motion_origin(s, 1);
  EXPECT_NE(origin.find("sar_flight.toml:" + std::to_string(s.motion_locations[1].line) +
                        ":1: "
                        "motion[1] (turn)"),
            std::string::npos)
      << origin;
  EXPECT_GT(s.motion_locations[1].line, s.motion_locations[0].line);
  EXPECT_THROW(static_cast<void>(sins::sim::motion_origin(s, 3)), std::out_of_range);
}

TEST(ScenarioExamples, StationaryLabIsTheSeedsLaboratoryCase) {
  const Scenario s = load_scenario(kExamples / "stationary_lab.toml");
  EXPECT_EQ(s.duration_s, 3000.0);
  EXPECT_EQ(s.start.lat_deg, 55.75);
  EXPECT_EQ(s.start.lon_deg, 37.6);
  EXPECT_EQ(s.start.height_m, 150.0);
  EXPECT_EQ(s.start.heading_deg, -0.301308);
  EXPECT_EQ(s.start.pitch_deg, -0.000941);
  EXPECT_EQ(s.start.roll_deg, 0.000091);
  EXPECT_EQ(s.start.speed_mps, 0.0);
  EXPECT_TRUE(s.motions.empty()) << "the carrier holds its start state";
  EXPECT_EQ(s.imu.gyro_noise_dps, 0.0013);
  EXPECT_EQ(s.imu.accel_noise_mps2, 0.003);
  EXPECT_EQ(s.imu.spikes_per_s, 0.5);
  EXPECT_EQ(s.nav.height, HeightMode::fixed);
  EXPECT_EQ(s.nav.scheme, NavScheme::seed);
}

TEST(ScenarioExamples, ConingHasPerfectSensors) {
  const Scenario s = load_scenario(kExamples / "coning.toml");
  EXPECT_EQ(s.duration_s, 60.0);
  ASSERT_EQ(s.motions.size(), 1U);
  EXPECT_EQ(s.motions[0].kind, MotionKind::coning);
  EXPECT_EQ(s.motions[0].duration_s, 60.0);
  EXPECT_EQ(s.motions[0].half_angle_deg, 1.0);
  EXPECT_EQ(s.motions[0].frequency_hz, 10.0);
  EXPECT_EQ(s.imu.output, ImuOutputKind::increments);
  EXPECT_EQ(s.imu.gyro_noise_dps, 0.0);
  EXPECT_EQ(s.imu.accel_noise_mps2, 0.0);
  EXPECT_EQ(s.imu.spikes_per_s, 0.0);
  EXPECT_TRUE(s.imu.gyro_bias_body_dph.isZero(0.0));
  EXPECT_TRUE(s.imu.accel_bias_body_mps2.isZero(0.0));
  EXPECT_FALSE(s.imu.quantize);
  EXPECT_EQ(s.nav.scheme, NavScheme::compensated);
}

TEST(ScenarioExamples, PolarCrossingHoldsTrackNorthOverThePole) {
  const Scenario s = load_scenario(kExamples / "polar_crossing.toml");
  EXPECT_EQ(s.duration_s, 120.0);
  EXPECT_EQ(s.start.lat_deg, 89.9);
  EXPECT_EQ(s.start.heading_deg, 0.0);
  EXPECT_EQ(s.start.speed_mps, 250.0);
  ASSERT_EQ(s.motions.size(), 1U);
  EXPECT_EQ(s.motions[0].kind, MotionKind::hold);
  EXPECT_EQ(s.motions[0].duration_s, 120.0);
  // 0.1 deg of latitude near the pole is 11.2 km: at 250 m/s the run (30 km) passes the pole.
  EXPECT_GT(s.start.speed_mps * s.duration_s, 0.1 * 111694.0);
}

// Lines 1-4 of the smallest valid scenario.
const std::string kMinimal =
    "duration_s = 60\n"
    "[start]\n"
    "lat_deg = 55\n"
    "lon_deg = 37.6\n";

TEST(ScenarioDefaults, AbsentKeysTakeTheDocumentedDefaults) {
  const Scenario s = parse_scenario(kMinimal, "runs/my_run.toml");
  EXPECT_EQ(s.name, "my_run") << "the name defaults to the file stem";
  EXPECT_EQ(s.source, std::filesystem::path("runs/my_run.toml"));
  EXPECT_EQ(s.duration_s, 60.0);
  EXPECT_EQ(s.rate_hz, 1000.0);
  EXPECT_EQ(s.seed, 1U);
  EXPECT_EQ(s.start.lat_deg, 55.0) << "an integer is accepted where a number is expected";
  EXPECT_EQ(s.start.lon_deg, 37.6);
  EXPECT_EQ(s.start.height_m, 0.0);
  EXPECT_EQ(s.start.heading_deg, 0.0);
  EXPECT_EQ(s.start.pitch_deg, 0.0);
  EXPECT_EQ(s.start.roll_deg, 0.0);
  EXPECT_EQ(s.start.speed_mps, 0.0);
  EXPECT_TRUE(s.motions.empty());
  EXPECT_EQ(s.imu.output, ImuOutputKind::rates);
  EXPECT_TRUE(s.imu.gyro_bias_body_dph.isZero(0.0));
  EXPECT_TRUE(s.imu.accel_bias_body_mps2.isZero(0.0));
  EXPECT_EQ(s.imu.gyro_noise_dps, 0.0);
  EXPECT_EQ(s.imu.accel_noise_mps2, 0.0);
  EXPECT_EQ(s.imu.spikes_per_s, 0.0);
  EXPECT_EQ(s.imu.spike_gyro_dps, 0.05);
  EXPECT_EQ(s.imu.spike_accel_mps2, 0.1);
  EXPECT_FALSE(s.imu.quantize);
  EXPECT_EQ(s.imu.gyro_lsb_dps, 1e-4);
  EXPECT_EQ(s.imu.accel_lsb_mps2, 1e-4);
  EXPECT_EQ(s.nav.preset, NavPreset::f64);
  EXPECT_EQ(s.nav.scheme, NavScheme::seed);
  EXPECT_EQ(s.nav.height, HeightMode::fixed);
  EXPECT_EQ(s.nav.output_hz, 100.0);
  EXPECT_EQ(s.nav.damping_time_s, 100.0);
}

TEST(ScenarioDefaults, EveryKeyIsRead) {
  const Scenario s = parse_scenario(
      "name = \"all keys\"\n"
      "duration_s = 100\n"
      "rate_hz = 400\n"
      "seed = 42\n"
      "[start]\n"
      "lat_deg = -33.5\n"
      "lon_deg = 151.25\n"
      "height_m = 1200\n"
      "heading_deg = 270\n"
      "pitch_deg = 2.5\n"
      "roll_deg = -1\n"
      "speed_mps = 120\n"
      "[[motion]]\n"
      "kind = \"hold\"\n"
      "duration_s = 5\n"
      "[[motion]]\n"
      "kind = \"climb\"\n"
      "duration_s = 10\n"
      "rate_mps = -4\n"
      "[[motion]]\n"
      "kind = \"accelerate\"\n"
      "duration_s = 10\n"
      "accel_mps2 = 1.5\n"
      "[[motion]]\n"
      "kind = \"sculling\"\n"
      "duration_s = 10\n"
      "angle_deg = 0.5\n"
      "displacement_m = 0.01\n"
      "frequency_hz = 20\n"
      "[[motion]]\n"
      "kind = \"turn\"\n"
      "duration_s = 10\n"
      "rate_dps = -2\n"
      "[imu]\n"
      "output = \"increments\"\n"
      "gyro_bias_body_dph = [-0.52034, -0.213434, 0.007713]\n"
      "accel_bias_body_mps2 = [0.044248, -0.000294, 1]\n"
      "gyro_noise_dps = 0.001\n"
      "accel_noise_mps2 = 0.0025\n"
      "spikes_per_s = 2\n"
      "spike_gyro_dps = 0.2\n"
      "spike_accel_mps2 = 0.5\n"
      "quantize = true\n"
      "gyro_lsb_dps = 0.0005\n"
      "accel_lsb_mps2 = 0.002\n"
      "[nav]\n"
      "preset = \"q64\"\n"
      "scheme = \"compensated\"\n"
      "height = \"damped\"\n"
      "output_hz = 50\n"
      "damping_time_s = 30\n",
      "all.toml");
  EXPECT_EQ(s.name, "all keys");
  EXPECT_EQ(s.rate_hz, 400.0);
  EXPECT_EQ(s.seed, 42U);
  EXPECT_EQ(s.start.lat_deg, -33.5);
  EXPECT_EQ(s.start.heading_deg, 270.0);
  EXPECT_EQ(s.start.pitch_deg, 2.5);
  EXPECT_EQ(s.start.roll_deg, -1.0);
  ASSERT_EQ(s.motions.size(), 5U);
  EXPECT_EQ(s.motions[1].kind, MotionKind::climb);
  EXPECT_EQ(s.motions[1].rate_mps, -4.0);
  EXPECT_EQ(s.motions[2].accel_mps2, 1.5);
  EXPECT_EQ(s.motions[3].angle_deg, 0.5);
  EXPECT_EQ(s.motions[3].displacement_m, 0.01);
  EXPECT_EQ(s.motions[3].frequency_hz, 20.0);
  EXPECT_EQ(s.motions[4].rate_dps, -2.0);
  EXPECT_EQ(s.motions[4].kind, MotionKind::turn);
  EXPECT_EQ(s.motion_locations[4].line, 30U);
  EXPECT_EQ(s.imu.output, ImuOutputKind::increments);
  EXPECT_EQ(s.imu.gyro_bias_body_dph, Eigen::Vector3d(-0.52034, -0.213434, 0.007713));
  EXPECT_EQ(s.imu.accel_bias_body_mps2, Eigen::Vector3d(0.044248, -0.000294, 1.0));
  EXPECT_EQ(s.imu.gyro_noise_dps, 0.001);
  EXPECT_EQ(s.imu.accel_noise_mps2, 0.0025);
  EXPECT_EQ(s.imu.spikes_per_s, 2.0);
  EXPECT_EQ(s.imu.spike_gyro_dps, 0.2);
  EXPECT_EQ(s.imu.spike_accel_mps2, 0.5);
  EXPECT_TRUE(s.imu.quantize);
  EXPECT_EQ(s.imu.gyro_lsb_dps, 0.0005);
  EXPECT_EQ(s.imu.accel_lsb_mps2, 0.002);
  EXPECT_EQ(s.nav.preset, NavPreset::q64);
  EXPECT_EQ(s.nav.scheme, NavScheme::compensated);
  EXPECT_EQ(s.nav.height, HeightMode::damped);
  EXPECT_EQ(s.nav.output_hz, 50.0);
  EXPECT_EQ(s.nav.damping_time_s, 30.0);
}

TEST(ScenarioDefaults, InlineTablesAndLargeSeedsAreAccepted) {
  const Scenario s = parse_scenario(
      "duration_s = 1.5\n"
      "seed = 9223372036854775807\n"
      "start = { lat_deg = 0, lon_deg = -180 }\n"
      "motion = [ { kind = \"coning\", duration_s = 1, half_angle_deg = 0.1, frequency_hz = 499 } "
      "]\n",
      "inline.toml");
  EXPECT_EQ(s.seed, 9223372036854775807U);
  EXPECT_EQ(s.start.lon_deg, -180.0);
  ASSERT_EQ(s.motions.size(), 1U);
  EXPECT_EQ(s.motions[0].frequency_hz, 499.0);
}

TEST(ScenarioNames, ToStringAndFromStringAreInverse) {
  using namespace sins::sim;
  for (const auto kind :
       {MotionKind::hold, MotionKind::turn, MotionKind::climb, MotionKind::accelerate,
        MotionKind::coning, MotionKind::sculling, MotionKind::wobble}) {
    EXPECT_EQ(motion_kind_from_string(to_string(kind)), kind);
  }
  for (const auto v : {ImuOutputKind::rates, ImuOutputKind::increments}) {
    EXPECT_EQ(imu_output_from_string(to_string(v)), v);
  }
  for (const auto v : {NavPreset::f32, NavPreset::f64, NavPreset::q64}) {
    EXPECT_EQ(nav_preset_from_string(to_string(v)), v);
  }
  for (const auto v : {NavScheme::seed, NavScheme::compensated}) {
    EXPECT_EQ(nav_scheme_from_string(to_string(v)), v);
  }
  for (const auto v : {HeightMode::free, HeightMode::fixed, HeightMode::damped}) {
    EXPECT_EQ(height_mode_from_string(to_string(v)), v);
  }
  EXPECT_EQ(to_string(MotionKind::sculling), "sculling");
  EXPECT_EQ(to_string(NavPreset::q64), "q64");
  EXPECT_FALSE(nav_preset_from_string("F64").has_value()) << "names are case-sensitive";
  EXPECT_FALSE(motion_kind_from_string("").has_value());
}

TEST(ScenarioFiles, LoadReadsTheFileItNames) {
  const std::filesystem::path file =
      std::filesystem::path(testing::TempDir()) / "sins_scenario_load_test.toml";
  {
    std::ofstream out(file, std::ios::binary);
    out << kMinimal << "seed = 7\n";  // a key of [start]: rejected below
  }
  try {
    static_cast<void>(load_scenario(file));
    ADD_FAILURE() << "seed inside [start] must be rejected";
  } catch (const sins::sim::ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string() + ":5:1: start.seed: unknown key in [start]"),
              std::string::npos)
        << msg;
  }
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << "seed = 7\n" << kMinimal;
  }
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.seed, 7U);
  EXPECT_EQ(s.name, "sins_scenario_load_test");
  EXPECT_EQ(s.source, file);
  std::filesystem::remove(file);
}

}  // namespace
