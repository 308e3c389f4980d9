#pragma once
// What the simulated AMR is ([robot] in a config): the plant's truth, which the controller is not
// told (sim/plant.hpp simulates it).

#include <cstdint>

#include "agtrack/model/types.hpp"

namespace agtrack {

struct PlantOptions {
  Pose2 initial_pose = Pose2::Zero();
  double v_max = 0.7;      ///< |v| limit [m/s]
  double w_max = 3.14159;  ///< |w| limit [rad/s]
  double delay_s = 0.0;    ///< transport delay of commands [s]
  double lag_tau_s = 0.0;  ///< first-order velocity lag [s]
  bool odometry_noise = false;
  double xy_std_m_per_sqrt_s = 0.002;     ///< with odometry_noise [m/sqrt(s)]
  double phi_std_rad_per_sqrt_s = 0.002;  ///< with odometry_noise [rad/sqrt(s)]
  double xy_bias_mps = 0.0;
  double phi_bias_radps = 0.0;
  std::uint64_t seed = 1;

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

}  // namespace agtrack
