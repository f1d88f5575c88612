#include "sins_sim/sensor_model.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sins::sim {

namespace {

using sins::proto::ImuFrame;

std::string number_text(double x) {
  // Enough digits to identify the value.
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void require_non_negative(double value, const std::string& field, const char* what_to_do) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument("sensor error configuration: " + field + " is " +
                                number_text(value) + ", but it must be finite and >= 0; " +
                                what_to_do);
  }
}

template <class Derived>
void require_finite(const Eigen::MatrixBase<Derived>& m, const std::string& field) {
  if (!m.allFinite()) {
    throw std::invalid_argument("sensor error configuration: " + field +
                                " has a non-finite element; give every element as a finite number");
  }
}

// The figures of one triad with the field names used in error messages; rate units throughout.
struct TriadFigures {
  std::string triad;  // "gyro" or "accel"
  const ErrorSwitches* enabled;
  Eigen::Vector3d bias_body;
  Eigen::Vector3d bias_sensor;
  Eigen::Matrix3d scale_misalignment;
  double white_sigma;
  double gm_sigma;
  double gm_correlation_s;
  double random_walk;
  double lsb_rate;
  double lsb_increment;
  double spikes_per_s;
  double spike_amplitude;
  double saturation;
  // Field names, in the order above.
  const char* names[13];
};

TriadFigures figures_of(const GyroErrorConfig& g) {
  return {"gyro",
          &g.enabled,
          g.bias_body_radps,
          g.bias_sensor_radps,
          g.scale_misalignment,
          g.white_noise_sigma_radps,
          g.bias_instability_sigma_radps,
          g.bias_instability_correlation_s,
          g.rate_random_walk_radps_per_sqrt_s,
          g.lsb_rate_radps,
          g.lsb_increment_rad,
          g.spikes_per_s,
          g.spike_amplitude_radps,
          g.saturation_radps,
          {"bias_body_radps", "bias_sensor_radps", "scale_misalignment", "white_noise_sigma_radps",
           "bias_instability_sigma_radps", "bias_instability_correlation_s",
           "rate_random_walk_radps_per_sqrt_s", "lsb_rate_radps", "lsb_increment_rad",
           "spikes_per_s", "spike_amplitude_radps", "saturation_radps", ""}};
}

TriadFigures figures_of(const AccelErrorConfig& a) {
  return {"accel",
          &a.enabled,
          a.bias_body_mps2,
          a.bias_sensor_mps2,
          a.scale_misalignment,
          a.white_noise_sigma_mps2,
          a.bias_instability_sigma_mps2,
          a.bias_instability_correlation_s,
          a.accel_random_walk_mps2_per_sqrt_s,
          a.lsb_rate_mps2,
          a.lsb_increment_mps,
          a.spikes_per_s,
          a.spike_amplitude_mps2,
          a.saturation_mps2,
          {"bias_body_mps2", "bias_sensor_mps2", "scale_misalignment", "white_noise_sigma_mps2",
           "bias_instability_sigma_mps2", "bias_instability_correlation_s",
           "accel_random_walk_mps2_per_sqrt_s", "lsb_rate_mps2", "lsb_increment_mps",
           "spikes_per_s", "spike_amplitude_mps2", "saturation_mps2", ""}};
}

}  // namespace

SensorModel::TriadState::TriadState(std::uint64_t seed, std::uint64_t first_stream)
    : white(stream_seed(seed, first_stream)),
      gauss_markov(stream_seed(seed, first_stream + 1U)),
      random_walk(stream_seed(seed, first_stream + 2U)),
      spikes(stream_seed(seed, first_stream + 3U)) {}

namespace {

// Checks the figures and turns them into the parameters of the per-sample model (see the header
// for the equations).
template <class Params>
Params make_parameters(const TriadFigures& f, const Eigen::Matrix3d& c_bs, ImuOutput output,
                       double tau_s) {
  const auto name = [&f](int k) { return f.triad + "." + f.names[k]; };
  require_finite(f.bias_body, name(0));
  require_finite(f.bias_sensor, name(1));
  require_finite(f.scale_misalignment, name(2));
  require_non_negative(f.white_sigma, name(3), "give the white-noise sigma per sample, or 0");
  require_non_negative(f.gm_sigma, name(4), "give the Gauss-Markov sigma, or 0");
  require_non_negative(f.gm_correlation_s, name(5), "give the correlation time in seconds");
  require_non_negative(f.random_walk, name(6), "give the random-walk density, or 0");
  require_non_negative(f.lsb_rate, name(7), "give the LSB of the rate output, or 0");
  require_non_negative(f.lsb_increment, name(8), "give the LSB of the increment output, or 0");
  require_non_negative(f.spikes_per_s, name(9), "give the mean number of spikes per second, or 0");
  require_non_negative(f.spike_amplitude, name(10), "give the spike amplitude, or 0");
  require_non_negative(f.saturation, name(11), "give the output range, or 0 for unlimited");
  const ErrorSwitches& on = *f.enabled;
  Params p;
  if (on.scale_misalignment) {
    p.scale_misalignment = f.scale_misalignment;
  }
  if (on.bias) {
    p.bias_sensor = c_bs * f.bias_body + f.bias_sensor;
  }
  if (on.white_noise) {
    p.white_sigma = f.white_sigma;
  }
  if (on.bias_instability && f.gm_sigma > 0.0) {
    if (!(f.gm_correlation_s > 0.0)) {
      throw std::invalid_argument("sensor error configuration: " + name(4) + " is " +
                                  number_text(f.gm_sigma) + " but " + name(5) +
                                  " is 0; give the Gauss-Markov correlation time in seconds (> 0)");
    }
    p.gm_sigma = f.gm_sigma;
    p.gm_phi = std::exp(-tau_s / f.gm_correlation_s);
    p.gm_drive = f.gm_sigma * std::sqrt(1.0 - p.gm_phi * p.gm_phi);
  }
  if (on.random_walk) {
    p.rw_step = f.random_walk * std::sqrt(tau_s);
  }
  const bool increments = output == ImuOutput::increments;
  const double unused_lsb = increments ? f.lsb_rate : f.lsb_increment;
  if (unused_lsb != 0.0) {
    throw std::invalid_argument("sensor error configuration: " + name(increments ? 7 : 8) + " is " +
                                number_text(unused_lsb) + ", but the output is " +
                                (increments ? "increments" : "rates") + "; set " +
                                name(increments ? 8 : 7) + " instead, or 0");
  }
  if (on.quantisation) {
    p.lsb = increments ? f.lsb_increment : f.lsb_rate;
  }
  if (on.spikes && f.spikes_per_s > 0.0) {
    // P(at least one Poisson event in tau) = 1 - exp(-rate tau).
    p.spike_probability = -std::expm1(-f.spikes_per_s * tau_s);
    p.spike_amplitude = f.spike_amplitude;
  }
  if (on.saturation) {
    p.saturation = f.saturation;
  }
  return p;
}

std::int16_t temperature_centi_c(double temperature_c) {
  const double centi = std::round(temperature_c * 100.0);
  if (!std::isfinite(temperature_c) || centi < -32768.0 || centi > 32767.0) {
    throw std::invalid_argument("sensor error configuration: temperature_c is " +
                                number_text(temperature_c) +
                                " degC; the frame carries -327.68 to 327.67 degC, give a value in"
                                " that range");
  }
  return static_cast<std::int16_t>(centi);
}

void require_finite_input(const Eigen::Vector3d& v, const char* field, std::uint64_t sample) {
  if (!v.allFinite()) {
    throw std::invalid_argument(std::string("sensor model: body input ") + field + " of sample " +
                                std::to_string(sample) +
                                " is not finite; check the trajectory that produced it");
  }
}

}  // namespace

SensorModel::SensorModel(const SensorErrorConfig& errors, ImuOutput output, double rate_hz,
                         std::uint64_t seed)
    : output_(output),
      rate_hz_(rate_hz),
      tau_s_(1.0 / rate_hz),
      size_effect_(errors.size_effect),
      positions_(errors.accelerometer_positions),
      temperature_centi_c_(temperature_centi_c(errors.temperature_c)),
      sequence_(errors.first_sequence),
      gyro_state_(seed, 0U),
      accel_state_(seed, 4U) {
  if (!std::isfinite(rate_hz) || !(rate_hz > 0.0)) {
    throw std::invalid_argument("sensor model: rate_hz is " + number_text(rate_hz) +
                                "; give the output rate in Hz (> 0, e.g. 1000)");
  }
  require_finite(positions_.acc_x_b_m, "accelerometer_positions.acc_x_b_m");
  require_finite(positions_.acc_y_b_m, "accelerometer_positions.acc_y_b_m");
  require_finite(positions_.acc_z_b_m, "accelerometer_positions.acc_z_b_m");
  gyro_ = make_parameters<TriadParameters>(figures_of(errors.gyro), gyro_body_to_sensor(), output,
                                           tau_s_);
  accel_ = make_parameters<TriadParameters>(figures_of(errors.accel), accel_body_to_sensor(),
                                            output, tau_s_);
  // The Gauss-Markov processes start stationary: b_gm,0 ~ N(0, sigma_gm^2).
  for (int i = 0; i < 3; ++i) {
    if (gyro_.gm_sigma > 0.0) {
      gyro_state_.gm(i) = gyro_.gm_sigma * gyro_state_.gauss_markov.normal();
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (accel_.gm_sigma > 0.0) {
      accel_state_.gm(i) = accel_.gm_sigma * accel_state_.gauss_markov.normal();
    }
  }
}

SensorSample SensorModel::next(const BodyKinematics& body) {
  if (output_ != ImuOutput::rates) {
    throw std::logic_error(
        "SensorModel::next: this model outputs increments; pass a BodyIncrementKinematics (the "
        "increments over the sample interval), or build the model with ImuOutput::rates");
  }
  require_finite_input(body.at_t.omega_ib_b_radps, "omega_ib_b_radps", samples_);
  require_finite_input(body.at_t.f_b_mps2, "f_b_mps2", samples_);
  require_finite_input(body.omega_dot_b_radps2, "omega_dot_b_radps2", samples_);
  return finish(exact_sensor_rates(body, positions_, size_effect_));
}

SensorSample SensorModel::next(const BodyIncrementKinematics& body) {
  if (output_ != ImuOutput::increments) {
    throw std::logic_error(
        "SensorModel::next: this model outputs rates; pass a BodyKinematics (the signals at t_m), "
        "or build the model with ImuOutput::increments");
  }
  require_finite_input(body.over_interval.dtheta_b_rad, "dtheta_b_rad", samples_);
  require_finite_input(body.over_interval.dv_b_mps, "dv_b_mps", samples_);
  require_finite_input(body.omega_begin_b_radps, "omega_begin_b_radps", samples_);
  require_finite_input(body.omega_end_b_radps, "omega_end_b_radps", samples_);
  return finish(exact_sensor_increments(body, tau_s_, positions_, size_effect_));
}

// The error model of the header, one axis at a time (X, Y, Z), in this order: scale and
// misalignment, the bias processes advanced to sample m, white noise, spike, saturation,
// quantisation.
Eigen::Vector3d SensorModel::apply_errors(const TriadParameters& p, TriadState& s,
                                          const Eigen::Vector3d& x, bool& saturated) {
  const bool increments = output_ == ImuOutput::increments;
  const double k = increments ? tau_s_ : 1.0;
  Eigen::Vector3d y = x + p.scale_misalignment * x;
  for (int i = 0; i < 3; ++i) {
    if (p.gm_sigma > 0.0) {
      s.gm(i) = p.gm_phi * s.gm(i) + p.gm_drive * s.gauss_markov.normal();
    }
    if (p.rw_step > 0.0) {
      s.rw(i) = s.rw(i) + p.rw_step * s.random_walk.normal();
    }
    double rate_error = (p.bias_sensor(i) + s.gm(i)) + s.rw(i);
    if (p.white_sigma > 0.0) {
      rate_error = rate_error + p.white_sigma * s.white.normal();
    }
    if (p.spike_probability > 0.0 && s.spikes.uniform() < p.spike_probability) {
      const double sign = s.spikes.uniform() < 0.5 ? -1.0 : 1.0;
      rate_error = rate_error + sign * p.spike_amplitude;
    }
    y(i) = y(i) + k * rate_error;
    if (p.saturation > 0.0) {
      const double limit = k * p.saturation;
      if (y(i) > limit) {
        y(i) = limit;
        saturated = true;
      } else if (y(i) < -limit) {
        y(i) = -limit;
        saturated = true;
      }
    }
    if (p.lsb > 0.0) {
      if (increments) {
        // Accumulating counter: the part below one LSB is carried to the next sample, so the
        // sum of the outputs stays within LSB/2 of the sum of the inputs.
        const double total = y(i) + s.counter_residual(i);
        const double q = p.lsb * std::nearbyint(total / p.lsb);
        s.counter_residual(i) = total - q;
        y(i) = q;
      } else {
        y(i) = p.lsb * std::nearbyint(y(i) / p.lsb);
      }
    }
  }
  return y;
}

// binary32 values for the frame. Rates: each value rounded to nearest. Increments: the rounding
// error is carried to the next sample, like the quantisation counter, so that the transmitted
// increments sum to the modelled ones within one binary32 rounding.
void SensorModel::to_binary32(const Eigen::Vector3d& y, TriadState& s, float (&out)[3]) {
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (output_ == ImuOutput::increments) {
      const double total = y(i) + s.binary32_residual(i);
      out[k] = static_cast<float>(total);
      s.binary32_residual(i) = total - static_cast<double>(out[k]);
    } else {
      out[k] = static_cast<float>(y(i));
    }
  }
}

SensorSample SensorModel::finish(const SensorTriads& exact) {
  SensorSample out;
  out.exact = exact;
  bool gyro_saturated = false;
  bool accel_saturated = false;
  out.modelled.gyro = apply_errors(gyro_, gyro_state_, exact.gyro, gyro_saturated);
  out.modelled.accel = apply_errors(accel_, accel_state_, exact.accel, accel_saturated);
  ImuFrame& f = out.frame;
  f.sequence = sequence_;
  sequence_ = static_cast<std::uint8_t>(sequence_ + 1U);
  unsigned status = 0;
  if (output_ == ImuOutput::increments) {
    status |= ImuFrame::status_increments;
  }
  if (gyro_saturated) {
    status |= ImuFrame::status_gyro_saturated;
  }
  if (accel_saturated) {
    status |= ImuFrame::status_accel_saturated;
  }
  f.status = static_cast<std::uint8_t>(status);
  to_binary32(out.modelled.gyro, gyro_state_, f.fog);
  to_binary32(out.modelled.accel, accel_state_, f.acc);
  f.temperature_centi_c = temperature_centi_c_;
  ++samples_;
  return out;
}

void append_imu_frame(const sins::proto::ImuFrame& frame, std::vector<std::uint8_t>& out) {
  std::uint8_t bytes[sins::proto::imu_frame_size];
  sins::proto::encode_imu_frame(frame, bytes);
  out.insert(out.end(), std::begin(bytes), std::end(bytes));
}

void write_imu_frame(const sins::proto::ImuFrame& frame, std::ostream& out) {
  std::uint8_t bytes[sins::proto::imu_frame_size];
  sins::proto::encode_imu_frame(frame, bytes);
  if (out) {
    out.write(reinterpret_cast<const char*>(bytes),
              static_cast<std::streamsize>(sins::proto::imu_frame_size));
  }
  if (!out) {
    throw std::runtime_error(
        "writing an IMU frame: the output stream is in a failed state; check that the output "
        "file can be written (path, permissions, free space)");
  }
}

}  // namespace sins::sim
