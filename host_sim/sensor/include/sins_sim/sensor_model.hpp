// The IMU sensor model: exact body signals in, IMU frames out (host_sim/sensor/README.md).
//
// For each sample m the model forms the exact readings in sensor axes (sensor_axes.hpp: axes
// mapping and accelerometer size effect), applies the error model of each triad (gyros, then
// accelerometers), and packs the result into a sins::proto::ImuFrame (binary32, sensor axes,
// sequence counter, status bits, constant temperature).
//
// Error model of one triad, per sample, in sensor axes. x is the exact reading (a rate, or an
// increment over tau = 1/rate_hz); k = 1 for rate output and k = tau for increment output, so
// every figure below is stated once, in rate units (rad/s or m/s^2), for both outputs:
//   y = (I + S) x                                     scale factor and misalignment
//     + k (b + b_gm,m + b_rw,m)                        constant bias, Gauss-Markov, random walk
//     + k sigma w_m                                    white noise, w_m ~ N(0, 1) per axis
//     + k A s_m                                        spikes: s_m = +-1 on spiked samples, else 0
//   y <- clamp(y, -k L, k L)                           saturation (sets the frame's status bit)
//   y <- quantised to the LSB q                        rates: q nearbyint(y / q), ties to even;
//                                                      increments: an accumulating counter
// with b_gm,m = phi b_gm,m-1 + sigma_gm sqrt(1 - phi^2) w, phi = exp(-tau / T_c), drawn stationary
// at the start (b_gm,0 ~ N(0, sigma_gm^2)), and b_rw,m = b_rw,m-1 + K sqrt(tau) w, b_rw,0 = 0.
// The same structure as the kernel's compensation model raw = (I + S) x + b
// (sins/imu/compensation.hpp), so a calibration computed from S and b inverts it.
//
// Random numbers: one PortableRandom engine per triad and error source (white noise, Gauss-Markov,
// random walk, spikes), seeded from the model seed by stream_seed() with the streams numbered
//   gyro: 0 white, 1 Gauss-Markov, 2 random walk, 3 spikes; accel: 4, 5, 6, 7 likewise.
// While its source is on, an engine draws for axes X, Y, Z in that order once per sample, so
// switching one source on or off leaves the realisations of the others unchanged. The same seed
// and configuration give the same frames, byte for byte. The deviates are the same on every
// platform; the only inexact library functions used are exp() and expm1(), once at construction
// (phi and the spike probability), where another C library could differ in the last bit.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "sins/proto/imu_frame.hpp"
#include "sins_sim/portable_random.hpp"
#include "sins_sim/sensor_axes.hpp"

namespace sins::sim {

// What the sensor delivers per sample.
enum class ImuOutput {
  rates,       // samples of omega_IB and f at t_m: rad/s, m/s^2
  increments,  // integrals over (t_{m-1}, t_m]: rad, m/s (frame status bit 2 set)
};

// Each error source of one triad, on or off. A source whose magnitude is zero is off as well; the
// switches let a scenario keep its figures and turn a source off for one run.
struct ErrorSwitches {
  bool bias = true;                // constant bias b (body and sensor axes)
  bool scale_misalignment = true;  // S
  bool white_noise = true;
  bool bias_instability = true;  // Gauss-Markov
  bool random_walk = true;
  bool quantisation = true;
  bool spikes = true;
  bool saturation = true;
};

// Gyro triad errors. All rates in rad/s (1 deg/h = pi/(180*3600) rad/s = 4.8481e-6 rad/s; 1 deg/s
// = 0.0174533 rad/s). "Per sample" means at the model's rate_hz.
struct GyroErrorConfig {
  ErrorSwitches enabled;
  // Constant bias in body axes (rad/s), taken into sensor axes by C_BS: a scenario's
  // gyro_bias_body_dph times 4.8481368e-6.
  Eigen::Vector3d bias_body_radps = Eigen::Vector3d::Zero();
  // Constant bias in sensor axes (FOG_X, FOG_Y, FOG_Z; rad/s), added to the one above.
  Eigen::Vector3d bias_sensor_radps = Eigen::Vector3d::Zero();
  // S (dimensionless, sensor axes): diagonal = scale-factor errors (1e-4 = 100 ppm), off-diagonal
  // (i, j) = sensitivity of FOG_i to the rate about sensor axis j (small misalignment angle, rad).
  Eigen::Matrix3d scale_misalignment = Eigen::Matrix3d::Zero();
  // White noise, sigma per sample of the rate (rad/s). The seed's gyros: 0.001-0.0016 deg/s at
  // 1 kHz, i.e. 1.75e-5 to 2.8e-5 rad/s. Angle random walk = sigma sqrt(tau).
  double white_noise_sigma_radps = 0.0;
  // Bias instability: first-order Gauss-Markov, stationary sigma (rad/s) and correlation time
  // (s, > 0 when the sigma is).
  double bias_instability_sigma_radps = 0.0;
  double bias_instability_correlation_s = 0.0;
  // Rate random walk K (rad/s per sqrt(s)): the bias random walk grows by K sqrt(tau) per sample.
  double rate_random_walk_radps_per_sqrt_s = 0.0;
  // Quantisation step (LSB) of the output, 0 = none. Only the field of the model's output kind may
  // be non-zero. A power of two keeps every quantised value exact in binary32.
  double lsb_rate_radps = 0.0;     // rate output
  double lsb_increment_rad = 0.0;  // increment output (an accumulating counter)
  // Noise spikes: each sample of each axis carries a spike with probability 1 - exp(-rate tau),
  // i.e. the sample interval holds at least one event of a Poisson process of rate spikes_per_s
  // (1/s, per axis). A spike adds +-spike_amplitude_radps (rad/s; sign equally likely) to that
  // one sample (k A for increments).
  double spikes_per_s = 0.0;
  double spike_amplitude_radps = 0.0;
  // Output range: each axis is clamped to +-saturation_radps (rad/s; k L for increments) and the
  // frame's status_gyro_saturated bit is set. 0 = unlimited.
  double saturation_radps = 0.0;
};

// Accelerometer triad errors. All specific forces in m/s^2, as GyroErrorConfig field by field.
struct AccelErrorConfig {
  ErrorSwitches enabled;
  // Constant bias in body axes (m/s^2): a scenario's accel_bias_body_mps2 (the seed's calibration
  // file: (0.044248, -0.000294, 0.009820)).
  Eigen::Vector3d bias_body_mps2 = Eigen::Vector3d::Zero();
  // Constant bias in sensor axes (ACC_X, ACC_Y, ACC_Z; m/s^2).
  Eigen::Vector3d bias_sensor_mps2 = Eigen::Vector3d::Zero();
  // S (dimensionless, sensor axes), as for the gyros.
  Eigen::Matrix3d scale_misalignment = Eigen::Matrix3d::Zero();
  // White noise, sigma per sample (m/s^2). The seed's accelerometers: 0.0025-0.0035 m/s^2 at
  // 1 kHz. Velocity random walk = sigma sqrt(tau).
  double white_noise_sigma_mps2 = 0.0;
  double bias_instability_sigma_mps2 = 0.0;
  double bias_instability_correlation_s = 0.0;
  // Acceleration random walk (m/s^2 per sqrt(s)).
  double accel_random_walk_mps2_per_sqrt_s = 0.0;
  double lsb_rate_mps2 = 0.0;      // rate output
  double lsb_increment_mps = 0.0;  // increment output (an accumulating counter)
  double spikes_per_s = 0.0;
  double spike_amplitude_mps2 = 0.0;
  double saturation_mps2 = 0.0;  // sets status_accel_saturated
};

// Everything the sensor model needs besides the output kind, rate and seed.
struct SensorErrorConfig {
  GyroErrorConfig gyro;
  AccelErrorConfig accel;
  // Accelerometers sense at their own positions (true) or all at the body origin (false).
  bool size_effect = true;
  AccelerometerPositions accelerometer_positions = seed_accelerometer_positions();
  // Temperature reported in every frame (degC, constant; rounded to 0.01 degC, within int16).
  double temperature_c = 25.0;
  // Sequence counter of the first frame; later frames count up modulo 256.
  std::uint8_t first_sequence = 0;
};

// One sample of the model: the exact and the modelled readings in sensor axes (before binary32),
// and the frame that carries them. Units: rad/s and m/s^2 for rates, rad and m/s for increments.
struct SensorSample {
  SensorTriads exact;     // error-free readings (size effect included when enabled)
  SensorTriads modelled;  // with every enabled error, saturation and quantisation
  sins::proto::ImuFrame frame;
};

class SensorModel {
 public:
  // Throws std::invalid_argument naming the field when a figure is negative, not finite,
  // inconsistent (a Gauss-Markov sigma without a correlation time, an LSB for the other output
  // kind) or out of range (rate_hz <= 0, temperature outside the int16 range in 0.01 degC).
  SensorModel(const SensorErrorConfig& errors, ImuOutput output, double rate_hz,
              std::uint64_t seed);

  // The next sample from the exact body quantities of sample m. The rate form needs
  // output() == rates, the increment form output() == increments (std::logic_error otherwise);
  // non-finite body quantities throw std::invalid_argument.
  SensorSample next(const BodyKinematics& body);
  SensorSample next(const BodyIncrementKinematics& body);
  sins::proto::ImuFrame next_frame(const BodyKinematics& body) { return next(body).frame; }
  sins::proto::ImuFrame next_frame(const BodyIncrementKinematics& body) { return next(body).frame; }

  [[nodiscard]] ImuOutput output() const { return output_; }
  [[nodiscard]] double rate_hz() const { return rate_hz_; }
  [[nodiscard]] double tau_s() const { return tau_s_; }
  [[nodiscard]] std::uint64_t samples_produced() const { return samples_; }

 private:
  // One triad's figures in rate units, ready to apply.
  struct TriadParameters {
    Eigen::Matrix3d scale_misalignment = Eigen::Matrix3d::Zero();
    Eigen::Vector3d bias_sensor = Eigen::Vector3d::Zero();
    double white_sigma = 0.0;
    double gm_sigma = 0.0;
    double gm_phi = 0.0;
    double gm_drive = 0.0;  // sigma_gm sqrt(1 - phi^2)
    double rw_step = 0.0;   // K sqrt(tau)
    double lsb = 0.0;       // in output units
    double spike_probability = 0.0;
    double spike_amplitude = 0.0;
    double saturation = 0.0;  // in rate units; 0 = none
  };
  struct TriadState {
    explicit TriadState(std::uint64_t seed, std::uint64_t first_stream);
    PortableRandom white;
    PortableRandom gauss_markov;
    PortableRandom random_walk;
    PortableRandom spikes;
    Eigen::Vector3d gm = Eigen::Vector3d::Zero();                 // b_gm, rate units
    Eigen::Vector3d rw = Eigen::Vector3d::Zero();                 // b_rw, rate units
    Eigen::Vector3d counter_residual = Eigen::Vector3d::Zero();   // increments: quantisation carry
    Eigen::Vector3d binary32_residual = Eigen::Vector3d::Zero();  // increments: binary32 carry
  };

  SensorSample finish(const SensorTriads& exact);
  Eigen::Vector3d apply_errors(const TriadParameters& p, TriadState& s, const Eigen::Vector3d& x,
                               bool& saturated);
  void to_binary32(const Eigen::Vector3d& y, TriadState& s, float (&out)[3]);

  ImuOutput output_;
  double rate_hz_;
  double tau_s_;
  bool size_effect_;
  AccelerometerPositions positions_;
  std::int16_t temperature_centi_c_;
  std::uint8_t sequence_;
  std::uint64_t samples_ = 0;
  TriadParameters gyro_;
  TriadParameters accel_;
  TriadState gyro_state_;
  TriadState accel_state_;
};

// The 32 encoded bytes of `frame` appended to `out`.
void append_imu_frame(const sins::proto::ImuFrame& frame, std::vector<std::uint8_t>& out);

// The 32 encoded bytes of `frame` written to `out` (a binary stream). Throws std::runtime_error
// if the stream is or goes bad.
void write_imu_frame(const sins::proto::ImuFrame& frame, std::ostream& out);

}  // namespace sins::sim
