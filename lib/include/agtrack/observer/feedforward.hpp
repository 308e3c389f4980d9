#pragma once
// Feed-forward of the disturbance estimate (DESIGN-NOTES sec. 3 "Feed-forward"): u_d with
// G u_d = H d_hat, applied as u = u_m - u_d (the sign of design notes sec. 1; Remark 4 prints u_m +
// u_d).

#include <Eigen/Core>

#include "agtrack/model/types.hpp"

namespace agtrack {

/// Velocity channel (applied velocities = u + B_u d): u_d = B_u d_hat cancels the disturbance
/// exactly, whatever the robot state.
Twist2 velocityFeedforward(const Eigen::Vector2d& B_u, double d_hat);

struct PolarFeedforward {
  Twist2 u_d = Twist2::Zero();
  /// True when |cos(alpha)| < min_abs_cos: the e-channel compensation was dropped (u_d(0) = 0),
  /// because v barely moves e there and G^-1 would divide by ~0.
  bool guarded = false;
};

/// Polar model, error_state channel (eq. 12: the estimate delta_hat = D d_hat (+ b_hat) enters e
/// and theta_e): u_d = G^-1 delta_hat with G = polarInputMatrix(alpha, T) = diag(-T cos(alpha),
/// T). Throws std::invalid_argument for T <= 0 or min_abs_cos outside (0, 1].
PolarFeedforward polarFeedforward(double alpha, double T, const Eigen::Vector2d& delta_hat,
                                  double min_abs_cos);

}  // namespace agtrack
