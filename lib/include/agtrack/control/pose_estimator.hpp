#pragma once
// A small pose filter in front of the controller (design notes sec. 6): an extended Kalman
// filter on the unicycle, driven by the commands the controller believes the robot executes
// (lag and delay included, the estimated disturbance added) and corrected by the noisy measured
// pose. Its noise settings are the controller's beliefs ([estimator]), never the plant's.

#include <Eigen/Core>

#include "agtrack/model/types.hpp"

namespace agtrack {

struct PoseEstimatorOptions {
  double position_std_m = 0.005;   ///< believed std. deviation of the measured x and y [m]
  double heading_std_rad = 0.005;  ///< believed std. deviation of the measured heading [rad]
  /// Believed per-step std. deviation of the motion the model does not predict (slip, the
  /// disturbance estimate's error) [m per step, rad per step].
  double process_position_std_m = 2e-4;
  double process_heading_std_rad = 2e-4;

  /// Throws std::invalid_argument naming the key ("estimator.<key>") when a value is not > 0.
  void validate() const;
};

class PoseEstimator {
 public:
  explicit PoseEstimator(const PoseEstimatorOptions& options);

  /// The first measurement: the estimate starts there with the measurement's covariance.
  void initialize(const Pose2& measured);
  bool initialized() const { return initialized_; }
  /// Time update with the model's next pose and its Jacobian A = d pose_next / d pose.
  void predict(const Pose2& next, const Eigen::Matrix3d& A);
  /// Measurement update with a measured pose (heading innovation wrapped).
  void correct(const Pose2& measured);

  /// The filtered pose (heading wrapped) and its covariance.
  const Pose2& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return P_; }

 private:
  PoseEstimatorOptions options_;
  Eigen::Matrix3d Q_, R_;
  Pose2 pose_ = Pose2::Zero();
  Eigen::Matrix3d P_ = Eigen::Matrix3d::Identity();
  bool initialized_ = false;
};

}  // namespace agtrack
