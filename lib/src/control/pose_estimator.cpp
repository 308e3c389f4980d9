#include "agtrack/control/pose_estimator.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace agtrack {

namespace {

void requirePositive(const char* key, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    std::ostringstream s;
    s << "estimator." << key << " = " << value << ": must be finite and > 0";
    throw std::invalid_argument(s.str());
  }
}

Eigen::Matrix3d diagonal(double xy, double theta) {
  return Eigen::Vector3d(xy * xy, xy * xy, theta * theta).asDiagonal();
}

}  // namespace

void PoseEstimatorOptions::validate() const {
  requirePositive("position_std_m", position_std_m);
  requirePositive("heading_std_rad", heading_std_rad);
  requirePositive("process_position_std_m", process_position_std_m);
  requirePositive("process_heading_std_rad", process_heading_std_rad);
}

PoseEstimator::PoseEstimator(const PoseEstimatorOptions& options)
    : options_(options),
      Q_(diagonal(options.process_position_std_m, options.process_heading_std_rad)),
      R_(diagonal(options.position_std_m, options.heading_std_rad)) {
  options_.validate();
}

void PoseEstimator::initialize(const Pose2& measured) {
  pose_ = measured;
  pose_(2) = wrapAngle(pose_(2));
  P_ = R_;
  initialized_ = true;
}

void PoseEstimator::predict(const Pose2& next, const Eigen::Matrix3d& A) {
  pose_ = next;
  pose_(2) = wrapAngle(pose_(2));
  P_ = A * P_ * A.transpose() + Q_;
}

void PoseEstimator::correct(const Pose2& measured) {
  Eigen::Vector3d innovation = measured - pose_;
  innovation(2) = wrapAngle(innovation(2));
  const Eigen::Matrix3d K = P_ * (P_ + R_).inverse();
  pose_ += K * innovation;
  pose_(2) = wrapAngle(pose_(2));
  // Joseph form: stays symmetric and positive definite under rounding.
  const Eigen::Matrix3d IK = Eigen::Matrix3d::Identity() - K;
  P_ = IK * P_ * IK.transpose() + K * R_ * K.transpose();
}

}  // namespace agtrack
