#pragma once
// Tracking error expressed in the reference frame (longitudinal, lateral, heading).

#include <Eigen/Core>

#include "agtrack/model/types.hpp"

namespace agtrack {

/// Error of `robot` relative to `reference` (robot minus reference, paper eq. 3), rotated into
/// the reference frame: [e_long, e_lat, e_theta], e_theta wrapped to (-pi, pi].
/// Optional Jacobian J = d error / d robot (3x3).
Eigen::Vector3d referenceFrameError(const Pose2& robot, const Pose2& reference,
                                    Eigen::Matrix3d* J = nullptr);

/// Euclidean position error |p - p_r|.
double positionError(const Pose2& robot, const Pose2& reference);

}  // namespace agtrack
