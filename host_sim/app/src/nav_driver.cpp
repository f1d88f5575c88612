#include "sins_sim/app/nav_driver.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <type_traits>

#include "sins/imu/compensation.hpp"
#include "sins/nav/compensated_scheme.hpp"
#include "sins/nav/preset.hpp"
#include "sins/nav/seed_scheme.hpp"
#include "sins/scalar/fixed.hpp"
#include "sins_sim/app/onboard.hpp"

namespace sins::sim::app {

namespace {

// Host double to a kernel scalar and back (host code only: the kernel never converts through
// double).
template <class T>
T to_scalar(double x) {
  return to_kernel_scalar<T>(x);
}

template <class T>
double to_host(T x) {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<double>(x);
  } else {
    return sins::to_double(x);
  }
}

template <class T>
sins::math::Vec3<T> vec3_from(const float (&v)[3]) {
  return {{to_scalar<T>(static_cast<double>(v[0])), to_scalar<T>(static_cast<double>(v[1])),
           to_scalar<T>(static_cast<double>(v[2]))}};
}

template <class T>
sins::math::Vec3<T> vec3_from(const Eigen::Vector3d& v) {
  return {{to_scalar<T>(v.x()), to_scalar<T>(v.y()), to_scalar<T>(v.z())}};
}

template <class T>
Eigen::Matrix3d to_eigen(const sins::math::Mat3<T>& m) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out(i, j) = to_host(m.m[i][j]);
    }
  }
  return out;
}

sins::nav::VerticalMode vertical_mode(HeightMode h) {
  switch (h) {
    case HeightMode::free:
      return sins::nav::VerticalMode::free;
    case HeightMode::fixed:
      return sins::nav::VerticalMode::fixed;
    case HeightMode::damped:
      return sins::nav::VerticalMode::damped;
  }
  return sins::nav::VerticalMode::fixed;
}

}  // namespace

struct NavDriver::Impl {
  virtual ~Impl() = default;
  virtual void step(const sins::proto::ImuFrame& frame, std::uint64_t frame_index) = 0;
  virtual void step_exact(const BodySignals& sample) = 0;
  virtual void step_exact(const BodyIncrements& sample) = 0;
  virtual void set_external_height(double height_m) = 0;
  virtual NavRecord record(double t_s) = 0;
};

namespace {

template <class P, template <class> class Scheme>
class KernelImpl final : public NavDriver::Impl {
 public:
  using Navigator = sins::nav::Navigator<P, Scheme>;
  static constexpr bool kIncrements =
      std::is_same_v<typename Navigator::sample_type, sins::nav::IncrementSample<P>>;

  KernelImpl(const NavDriverConfig& config, const TruthState& initial)
      : compensator_(sins::imu::seed_unit<P>(to_scalar<typename P::time>(1.0 / config.rate_hz))) {
    const sins::nav::InitialConditions<P> ic = initial_conditions<P>(initial);
    sins::clear_fixed_status();
    const auto tau_s = to_scalar<typename P::time>(1.0 / config.rate_hz);
    navigator_.initialize(sins::nav::initial_state<P>(ic), tau_s, vertical_mode(config.height));
    navigator_.set_vertical_loop(sins::nav::vertical_loop<P>(
        to_scalar<typename P::dcm>(1.0 / config.damping_time_s), tau_s));
  }

  void step(const sins::proto::ImuFrame& frame, std::uint64_t frame_index) override {
    const bool frame_increments = (frame.status & sins::proto::ImuFrame::status_increments) != 0U;
    if (frame_increments != kIncrements) {
      throw NavDriverError(fmt::format(
          "frame {}: carries {} but the navigation was configured for {}; set [imu] output "
          "in the scenario to match the frames",
          frame_index, frame_increments ? "increments" : "rates",
          kIncrements ? "increments" : "rates"));
    }
    if constexpr (kIncrements) {
      const sins::imu::SensorIncrements<P> raw{vec3_from<typename P::angle>(frame.fog),
                                               vec3_from<typename P::vel>(frame.acc)};
      navigator_.step(compensator_.compensate_increments(raw));
    } else {
      const sins::imu::SensorSample<P> raw{vec3_from<typename P::rate>(frame.fog),
                                           vec3_from<typename P::accel>(frame.acc)};
      navigator_.step(compensator_.compensate(raw));
    }
  }

  void step_exact(const BodySignals& sample) override {
    if constexpr (kIncrements) {
      throw NavDriverError("step_exact: the navigation takes increments, not rate samples");
    } else {
      navigator_.step({vec3_from<typename P::rate>(sample.omega_ib_b_radps),
                       vec3_from<typename P::accel>(sample.f_b_mps2)});
    }
  }

  void step_exact(const BodyIncrements& sample) override {
    if constexpr (kIncrements) {
      navigator_.step({vec3_from<typename P::angle>(sample.dtheta_b_rad),
                       vec3_from<typename P::vel>(sample.dv_b_mps)});
    } else {
      throw NavDriverError("step_exact: the navigation takes rate samples, not increments");
    }
  }

  void set_external_height(double height_m) override {
    navigator_.set_external_height(to_scalar<typename P::height>(height_m));
  }

  NavRecord record(double t_s) override {
    const auto out = navigator_.outputs();
    NavRecord r;
    r.t_s = t_s;
    r.lat_rad = to_host(out.lat_rad);
    r.lon_rad = to_host(out.lon_rad);
    r.height_m = to_host(out.h_m);
    r.v_enu_mps = {to_host(out.v_east_mps), to_host(out.v_north_mps), to_host(out.v_up_mps)};
    r.heading_rad = to_host(out.heading_rad);
    r.pitch_rad = to_host(out.pitch_rad);
    r.roll_rad = to_host(out.roll_rad);
    r.status = out.status;
    const auto& s = navigator_.state();
    r.c_be = to_eigen(s.c_ne) * to_eigen(s.c_bn);
    r.v_e_mps = to_eigen(s.c_ne) * Eigen::Vector3d(to_host(s.v_n_mps.v[0]), to_host(s.v_n_mps.v[1]),
                                                   to_host(s.v_n_mps.v[2]));
    return r;
  }

 private:
  sins::imu::Compensator<P> compensator_;
  Navigator navigator_{};
};

template <class P>
std::unique_ptr<NavDriver::Impl> make_for_preset(const NavDriverConfig& config,
                                                 const TruthState& initial) {
  if (config.scheme == NavScheme::seed) {
    if (config.input == ImuOutputKind::increments) {
      throw NavDriverError(
          "the seed scheme integrates rate samples, but the IMU delivers increments; use "
          "--scheme compensated, or set [imu] output = \"rates\" in the scenario");
    }
    return std::make_unique<KernelImpl<P, sins::nav::SeedRates>>(config, initial);
  }
  if (config.input == ImuOutputKind::increments) {
    return std::make_unique<KernelImpl<P, sins::nav::CompensatedIncrements>>(config, initial);
  }
  return std::make_unique<KernelImpl<P, sins::nav::CompensatedRates>>(config, initial);
}

}  // namespace

NavDriver::NavDriver(const NavDriverConfig& config, const TruthState& initial) : config_(config) {
  if (!(config.rate_hz > 0.0) || !std::isfinite(config.rate_hz)) {
    throw NavDriverError(
        fmt::format("rate_hz = {}: the IMU rate must be a positive number of Hz", config.rate_hz));
  }
  if (!(config.damping_time_s > 0.0) || !std::isfinite(config.damping_time_s)) {
    throw NavDriverError(fmt::format(
        "damping_time_s = {}: the vertical loop's time constant must be a positive number of s",
        config.damping_time_s));
  }
  switch (config.preset) {
    case NavPreset::f32:
      impl_ = make_for_preset<sins::nav::PresetF32>(config, initial);
      break;
    case NavPreset::f64:
      impl_ = make_for_preset<sins::nav::PresetF64>(config, initial);
      break;
    case NavPreset::q64:
      impl_ = make_for_preset<sins::nav::PresetQ64>(config, initial);
      break;
  }
}

NavDriver::~NavDriver() = default;
NavDriver::NavDriver(NavDriver&&) noexcept = default;
NavDriver& NavDriver::operator=(NavDriver&&) noexcept = default;

void NavDriver::step(const sins::proto::ImuFrame& frame, std::uint64_t frame_index) {
  impl_->step(frame, frame_index);
}

void NavDriver::step_exact(const BodySignals& sample_at_t_m) {
  impl_->step_exact(sample_at_t_m);
}

void NavDriver::step_exact(const BodyIncrements& over_interval) {
  impl_->step_exact(over_interval);
}

void NavDriver::set_external_height(double height_m) {
  impl_->set_external_height(height_m);
}

NavRecord NavDriver::record(double t_s) {
  return impl_->record(t_s);
}

const NavDriverConfig& NavDriver::config() const {
  return config_;
}

}  // namespace sins::sim::app
