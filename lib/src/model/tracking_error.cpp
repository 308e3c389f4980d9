#include "agtrack/model/tracking_error.hpp"

#include <cmath>

namespace agtrack {

Eigen::Vector3d referenceFrameError(const Pose2& robot, const Pose2& reference,
                                    Eigen::Matrix3d* J) {
  const double c = std::cos(reference(2)), s = std::sin(reference(2));
  const double dx = robot(0) - reference(0), dy = robot(1) - reference(1);
  if (J) {
    *J << c, s, 0, -s, c, 0, 0, 0, 1;
  }
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(robot(2) - reference(2))};
}

double positionError(const Pose2& robot, const Pose2& reference) {
  return std::hypot(robot(0) - reference(0), robot(1) - reference(1));
}

}  // namespace agtrack
