#pragma once
// Discrete-time unicycle (differential-drive) kinematics, paper eq. 1.

#include <Eigen/Core>

#include "agtrack/model/types.hpp"

namespace agtrack {

enum class Integration {
  kEuler,     ///< Paper eq. 1: x += v cos(theta) T, ...
  kExactArc,  ///< Exact zero-order-hold solution: constant (v, w) moves along an arc.
};

/// Advances pose `x` by input `u` held for `dt` seconds. Optional Jacobians
/// A = d x_next / d x (3x3) and B = d x_next / d u (3x2). The returned heading is not wrapped,
/// so predictions stay differentiable; wrap when comparing angles.
Pose2 unicycleStep(const Pose2& x, const Twist2& u, double dt, Integration method,
                   Eigen::Matrix3d* A = nullptr, Eigen::Matrix<double, 3, 2>* B = nullptr);

}  // namespace agtrack
