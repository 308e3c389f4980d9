#pragma once
// Fixed-size state and input types shared by every area.

#include <Eigen/Core>

namespace agtrack {

/// Planar pose eta = (x, y, theta) in metres and radians (paper eq. 1).
using Pose2 = Eigen::Vector3d;
/// Differential-drive input u = (v, w) in m/s and rad/s.
using Twist2 = Eigen::Vector2d;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;

/// Wraps an angle to (-pi, pi].
double wrapAngle(double angle);

}  // namespace agtrack
