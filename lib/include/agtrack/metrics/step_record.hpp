#pragma once
// What one control step of a run records: the closed loop writes it, metrics and run outputs
// read it.

#include <Eigen/Core>

#include "agtrack/control/controller.hpp"
#include "agtrack/model/types.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {

/// Everything recorded at step k (time t = k T), before the plant moves.
struct StepRecord {
  double t = 0.0;
  Pose2 pose = Pose2::Zero();      ///< AMR ground truth
  Pose2 odometry = Pose2::Zero();  ///< AMR dead reckoning
  Pose2 measured = Pose2::Zero();  ///< the pose the controller saw (with measurement noise)
  Twist2 odometry_velocity = Twist2::Zero();
  ReferenceSample reference;        ///< the true reference at t (metrics use it)
  double reference_age_s = 0.0;     ///< t minus the time stamp of the message the AMR used
  Twist2 command = Twist2::Zero();  ///< controller output u
  Twist2 applied = Twist2::Zero();  ///< after saturation
  bool saturated = false;
  Eigen::Vector3d error = Eigen::Vector3d::Zero();  ///< [e_long, e_lat, e_theta] (ref frame)
  double position_error = 0.0;
  double disturbance = 0.0;  ///< true scalar disturbance d(k) (0 when disabled)
  /// True channel disturbance delta(k) added to (v, w) (velocity) or (e, theta_e) (error state).
  Eigen::Vector2d disturbance_channel = Eigen::Vector2d::Zero();
  ControlDiagnostics diagnostics;
};

}  // namespace agtrack
