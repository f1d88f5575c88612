// Impossible inputs are refused with a TrajectoryError that names the input and what is allowed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "sins_sim/trajectory.hpp"
#include "trajectory_test_support.hpp"

namespace sins::sim {
namespace {

// The constructor throws, and the message contains every expected fragment.
void expect_rejected(const StartState& start, const std::vector<MotionSegment>& segments,
                     double duration_s, const std::vector<std::string>& fragments) {
  try {
    const Trajectory traj(start, segments, duration_s);
    ADD_FAILURE() << "accepted; expected a TrajectoryError mentioning " << fragments.front();
  } catch (const TrajectoryError& e) {
    const std::string message = e.what();
    for (const std::string& f : fragments) {
      EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' missing in: " << message;
    }
  }
}

const StartState kStart = test::start_state(45.0, 10.0, 1000.0, 0.0, 200.0);

TEST(TrajectoryInputs, BadStartStateIsRefused) {
  StartState s = kStart;
  s.lat_deg = 90.5;
  expect_rejected(s, {}, 10.0, {"start", "lat_deg", "90.5", "[-90, 90]"});
  s = kStart;
  s.speed_mps = -1.0;
  expect_rejected(s, {}, 10.0, {"start", "speed_mps", ">= 0"});
  s = kStart;
  s.height_m = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(s, {}, 10.0, {"start", "height_m"});
  s = kStart;
  s.pitch_deg = 91.0;
  expect_rejected(s, {}, 10.0, {"start", "pitch_deg"});
  expect_rejected(kStart, {}, -5.0, {"trajectory", "duration_s", "> 0"});
  expect_rejected(kStart, {}, 0.0, {"trajectory", "duration_s"});
}

TEST(TrajectoryInputs, BadSegmentsNameIndexKindAndParameter) {
  using test::hold;
  expect_rejected(kStart, {hold(5.0), test::turn(-3.0, 2.0)}, 10.0,
                  {"segments[1] (turn)", "duration_s", "-3", "> 0"});
  // 200 m/s at 30 deg/s needs atan(200 * 0.5236 / 9.8) = 84.7 deg of bank.
  expect_rejected(kStart, {hold(5.0), test::turn(10.0, 30.0)}, 20.0,
                  {"segments[1] (turn)", "rate_dps", "30", "bank", "80 deg"});
  expect_rejected(kStart, {test::turn(10.0, 200.0)}, 20.0,
                  {"segments[0] (turn)", "rate_dps", "[-180, 180]"});
  expect_rejected(kStart, {hold(1.0), hold(1.0), test::accelerate(20.0, -20.0)}, 30.0,
                  {"segments[2] (accelerate)", "accel_mps2", "speed", ">= 0"});
  expect_rejected(kStart, {test::climb(100.0, 2000.0)}, 100.0,
                  {"segments[0] (climb)", "rate_mps", "height"});
  expect_rejected(kStart, {test::coning(10.0, 1.0, 0.0)}, 10.0,
                  {"segments[0] (coning)", "frequency_hz", "> 0"});
  expect_rejected(kStart, {test::coning(10.0, 95.0, 1.0)}, 10.0,
                  {"segments[0] (coning)", "half_angle_deg", "[0, 90)"});
  expect_rejected(kStart, {test::sculling(10.0, 1.0, 0.1, -2.0)}, 10.0,
                  {"segments[0] (sculling)", "frequency_hz"});
  expect_rejected(kStart, {test::sculling(10.0, 120.0, 0.1, 2.0)}, 10.0,
                  {"segments[0] (sculling)", "angle_deg", "[-90, 90]"});
  expect_rejected(kStart, {test::wobble(10.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0)}, 10.0,
                  {"segments[0] (wobble)", "period_s", "> 0"});
  expect_rejected(
      kStart,
      {test::wobble(10.0, std::numeric_limits<double>::infinity(), 1.0, 1.0, 1.0, 1.0, 2.0)}, 10.0,
      {"segments[0] (wobble)", "lateral_m", "finite"});
  MotionSegment bad = hold(1.0);
  bad.kind = static_cast<MotionKind>(42);
  expect_rejected(kStart, {bad}, 10.0, {"segments[0]", "kind", "42"});
  // Segments beyond the duration are validated too.
  expect_rejected(kStart, {hold(5.0), test::coning(5.0, 1.0, -1.0)}, 2.0,
                  {"segments[1] (coning)", "frequency_hz"});
}

TEST(TrajectoryInputs, BadQueriesAreRefused) {
  const Trajectory traj(kStart, {test::hold(5.0)}, 5.0);
  EXPECT_THROW((void)traj.increments(1.0, 0.5), TrajectoryError);
  EXPECT_THROW((void)traj.increments(0.0, 0.001, 0), TrajectoryError);
  EXPECT_THROW((void)traj.segment_start_s(1), TrajectoryError);
  try {
    (void)traj.truth(std::numeric_limits<double>::quiet_NaN());
    ADD_FAILURE() << "NaN time accepted";
  } catch (const TrajectoryError& e) {
    EXPECT_NE(std::string(e.what()).find("t_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace sins::sim
