#pragma once
// The paper's polar tracking-error model (eqs. 4-13), with the corrections of doc/paper-notes.md:
// G1 is the scalar -cos(alpha) (erratum 1) and theta_e = theta - theta_r (eq. 3, erratum 2).

#include <Eigen/Core>

#include "agtrack/model/types.hpp"

namespace agtrack {

/// Polar error of the robot with respect to the target (eqs. 3-5).
struct PolarError {
  double e = 0.0;        ///< distance robot -> target [m]
  double phi = 0.0;      ///< direction of the target seen from the robot [rad]
  double alpha = 0.0;    ///< phi - theta, wrapped [rad]
  double theta_e = 0.0;  ///< theta - theta_r, wrapped [rad]

  Eigen::Vector2d state() const { return {e, theta_e}; }
};

/// Polar error of `robot` with respect to `reference` (eqs. 3-5). For e == 0 the direction phi is
/// undefined; it is then taken as the robot heading (alpha = 0).
PolarError polarError(const Pose2& robot, const Pose2& reference);

/// Input matrix G(p) = diag(-T cos(alpha), T) (eq. 13 with G1 = -cos(alpha)).
Eigen::Matrix2d polarInputMatrix(double alpha, double T);

/// One step of the polar error model p(k+1) = F(p) + G(p) u + D d (eq. 12) with
/// F(p) = [e, theta_e - w_r T], D = [1, 1] and alpha held at its current value.
Eigen::Vector2d polarStep(const Eigen::Vector2d& p, double alpha, const Twist2& u, double w_r,
                          double T, double d = 0.0);

}  // namespace agtrack
