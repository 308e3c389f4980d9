#pragma once
// The disturbance the simulated plant really receives: the configured harmonic exosystem (eq. 14)
// plus terms no observer is told about (frequency error, bias, step, band-limited noise, extra
// sinusoids). This is plant truth: the controller, observer and estimator never see it.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "agtrack/disturbance/channel.hpp"
#include "agtrack/disturbance/exosystem.hpp"

namespace agtrack {

/// Plant-only terms on top of the harmonic blocks ([disturbance] in the config).
struct UnmodeledDisturbance {
  /// Multiplies the frequency of every oscillating block (1 = as configured).
  double frequency_scale = 1.0;
  /// Constant offset of the channel disturbance (v, w) or (e, theta_e).
  Eigen::Vector2d bias = Eigen::Vector2d::Zero();
  /// From step_time_s on, `step` is added to the channel disturbance.
  double step_time_s = 0.0;
  Eigen::Vector2d step = Eigen::Vector2d::Zero();
  /// Stationary standard deviation of band-limited noise per channel: white noise through a
  /// first-order low-pass with corner noise_bandwidth_hz, started in its stationary law.
  Eigen::Vector2d noise_std = Eigen::Vector2d::Zero();
  double noise_bandwidth_hz = 1.0;
  /// Extra sinusoids a_i sin(omega_i t) added to the scalar disturbance (both channels, along
  /// the disturbance direction). Equal lengths.
  Eigen::VectorXd unmodeled_freq_radps;
  Eigen::VectorXd unmodeled_amplitude;

  /// Throws std::invalid_argument naming the key ("disturbance.<key>") for the first broken rule.
  void validate() const;
  /// True when every term is neutral (the plant sees the blocks only).
  bool neutral() const;
};

/// The true disturbance acting on the plant, and the noise on the measured pose (plant truth:
/// nothing here reaches the controller).
struct DisturbanceOptions {
  bool enabled = false;
  DisturbanceChannel channel = DisturbanceChannel::kVelocity;
  Eigen::Vector2d B_u{1.0, 1.0};
  std::vector<HarmonicBlock> blocks;  ///< as configured (nominal)
  bool allow_unstable = false;
  UnmodeledDisturbance unmodeled;  ///< frequency error, bias, step, noise, extra sinusoids
  double pose_noise_xy_m = 0.0;
  double pose_noise_theta_rad = 0.0;
  std::uint64_t seed = 1;  ///< of the measurement noise
};

/// The block with the frequency of its complex eigenvalue pair multiplied by `scale` and its
/// decay kept: Z = T rho R(theta) T^-1 becomes T rho R(scale theta) T^-1. Blocks with real
/// eigenvalues (no oscillation) are returned unchanged. Throws std::invalid_argument for
/// scale <= 0 or non-finite.
HarmonicBlock scaleBlockFrequency(const HarmonicBlock& block, double scale);

/// Plant truth at step k: the scalar harmonic disturbance d(k) = M zeta(k) (plus unmodeled
/// sinusoids) and the channel disturbance delta(k) = D d(k) + bias + step + noise.
class PlantDisturbance {
 public:
  /// `blocks` as configured (frequency_scale is applied here), `direction` D (B_u for the
  /// velocity channel, [1, 1] for the error state), T the control period, `seed` of the noise.
  PlantDisturbance(const std::vector<HarmonicBlock>& blocks, bool allow_unstable,
                   const Eigen::Vector2d& direction, const UnmodeledDisturbance& extra, double T,
                   std::uint64_t seed);

  /// d(k): harmonics plus the unmodeled sinusoids.
  double scalar() const { return scalar_; }
  /// delta(k) = D d(k) + bias + step + noise: what is added to the channel.
  const Eigen::Vector2d& channel() const { return channel_; }
  /// k -> k + 1.
  void step();

 private:
  void evaluate();

  Exosystem exo_;
  Eigen::Vector2d direction_;
  UnmodeledDisturbance extra_;
  double T_;
  long k_ = 0;
  double noise_a_ = 0.0, noise_b_ = 0.0;  // x(k+1) = a x(k) + b sigma w
  Eigen::Vector2d noise_ = Eigen::Vector2d::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double scalar_ = 0.0;
  Eigen::Vector2d channel_ = Eigen::Vector2d::Zero();
};

}  // namespace agtrack
