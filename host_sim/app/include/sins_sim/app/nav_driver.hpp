// The kernel as the host tools run it: IMU frames in, navigation records out.
//
// One frame goes through the same stages as on the on-board computer (docs/architecture.md):
// decode (sins/proto/imu_frame.hpp), compensation into body axes at the reference point
// (sins/imu/compensation.hpp: the seed's axes and accelerometer positions, no calibration), and
// one navigation step (sins/nav) of the chosen preset and scheme. The preset and scheme are
// chosen at run time here, each combination being its own template instantiation of the kernel.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include <stdexcept>

#include "sins/proto/imu_frame.hpp"
#include "sins_sim/scenario.hpp"
#include "sins_sim/types.hpp"

namespace sins::sim::app {

struct NavDriverConfig {
  NavPreset preset = NavPreset::f64;
  NavScheme scheme = NavScheme::seed;
  HeightMode height = HeightMode::fixed;
  ImuOutputKind input = ImuOutputKind::rates;
  double rate_hz = 1000.0;
  double damping_time_s = 100.0;  // HeightMode::damped: time constant of the vertical loop
};

// The navigation solution at one instant, in double for reporting.
struct NavRecord {
  double t_s = 0.0;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double height_m = 0.0;
  Eigen::Vector3d v_enu_mps = Eigen::Vector3d::Zero();
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  std::uint32_t status = 0;                            // sins::FixedStatus bits
  Eigen::Matrix3d c_be = Eigen::Matrix3d::Identity();  // C_NE C_BN: body to ECEF
  Eigen::Vector3d v_e_mps = Eigen::Vector3d::Zero();   // C_NE V^N: velocity in ECEF axes
};

// Thrown when a configuration cannot run (e.g. the seed scheme on increment frames) or a frame
// does not match it; the message says which and what to do.
class NavDriverError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

class NavDriver {
 public:
  // Starts the navigation at `initial` (wander angle 0).
  NavDriver(const NavDriverConfig& config, const TruthState& initial);
  ~NavDriver();
  NavDriver(NavDriver&&) noexcept;
  NavDriver& operator=(NavDriver&&) noexcept;

  // One navigation step with the frame that ends it. `frame_index` (1-based) names the frame in
  // errors.
  void step(const sins::proto::ImuFrame& frame, std::uint64_t frame_index);

  // One step with exact body-axis signals instead of a frame: no binary32 rounding, no
  // compensation stage (the signals are already at the reference point). For scheme studies and
  // cross-checks with perfect sensors. The sample kind must match the configured input.
  void step_exact(const BodySignals& sample_at_t_m);
  void step_exact(const BodyIncrements& over_interval);

  // The latest external height for HeightMode::damped (m).
  void set_external_height(double height_m);

  // The outputs at the current step, stamped t_s.
  [[nodiscard]] NavRecord record(double t_s);

  [[nodiscard]] const NavDriverConfig& config() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  NavDriverConfig config_;
};

}  // namespace sins::sim::app
