#include "agtrack/model/polar.hpp"

#include <cmath>

namespace agtrack {

PolarError polarError(const Pose2& robot, const Pose2& reference) {
  PolarError p;
  const double dx = reference(0) - robot(0), dy = reference(1) - robot(1);
  p.e = std::hypot(dx, dy);
  // eq. 5: phi = atan2(-y_e, -x_e) with x_e = x - x_r, i.e. the bearing of the target.
  p.phi = p.e > 0.0 ? std::atan2(dy, dx) : robot(2);
  p.alpha = wrapAngle(p.phi - robot(2));
  p.theta_e = wrapAngle(robot(2) - reference(2));
  return p;
}

Eigen::Matrix2d polarInputMatrix(double alpha, double T) {
  Eigen::Matrix2d G;
  G << -T * std::cos(alpha), 0.0, 0.0, T;
  return G;
}

Eigen::Vector2d polarStep(const Eigen::Vector2d& p, double alpha, const Twist2& u, double w_r,
                          double T, double d) {
  const Eigen::Vector2d F{p(0), p(1) - w_r * T};
  return F + polarInputMatrix(alpha, T) * u + Eigen::Vector2d::Constant(d);
}

}  // namespace agtrack
