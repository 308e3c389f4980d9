#pragma once
// Wind as a force disturbance on the UAV: a sum of harmonics per axis plus white force noise.

#include <Eigen/Core>
#include <random>
#include <vector>

namespace agtrack {

/// F_i(t) = amplitude_n(i) sin(omega_rad_s t + phase_rad(i)) on each world axis i.
struct WindHarmonic {
  Eigen::Vector3d amplitude_n = Eigen::Vector3d::Zero();
  double omega_rad_s = 0.0;
  Eigen::Vector3d phase_rad = Eigen::Vector3d::Zero();
};

struct WindOptions {
  std::vector<WindHarmonic> harmonics;
  /// Standard deviation of the white force noise per world axis, held over each integration
  /// step (so its effect depends on the step: it is a sampled, not a continuous, process) [N].
  Eigen::Vector3d noise_std_n = Eigen::Vector3d::Zero();
  /// Throws std::invalid_argument naming the field ("wind.noise_std_n = ...").
  void validate() const;
  bool active() const;
};

/// The wind of one flight. Deterministic for a seed: the noise sequence depends only on the
/// seed and the number of calls to drawNoise().
class Wind {
 public:
  Wind(const WindOptions& options, unsigned seed);
  /// Deterministic harmonic part at time t [N].
  Eigen::Vector3d harmonicForce(double t) const;
  /// A new noise sample (zero without noise, and then no random numbers are consumed) [N].
  Eigen::Vector3d drawNoise();

 private:
  WindOptions options_;
  bool has_noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace agtrack
