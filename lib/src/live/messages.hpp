#pragma once
// The live-mode messages as MRPT objects (private to live/):
//   AMR pose:   mrpt::obs::CObservationOdometry (odometry) or CObservationRobotPose (pose.mean)
//   UAV state:  mrpt::obs::CObservationRobotPose, sensorLabel = the target topic (UAV_POSE):
//               position (x, y, z) and yaw in the world frame
//   command:    mrpt::kinematics::CVehicleVelCmd_DiffDriven (lin_vel [m/s], ang_vel [rad/s])
// Time stamps are mrpt::Clock (wall clock, seconds since the epoch by toDouble()).

#include <mrpt/serialization/CSerializable.h>

#include <optional>
#include <string>

#include "agtrack/model/types.hpp"

namespace agtrack::live {

struct StampedPose {
  double stamp_s = 0.0;  ///< mrpt::Clock::toDouble of the observation's time stamp
  Pose2 pose = Pose2::Zero();
  double z = 0.0;  ///< altitude (UAV state only)
};

/// The pose in an odometry or robot-pose observation; empty for anything else or non-finite
/// values.
std::optional<StampedPose> poseFromObject(const mrpt::serialization::CSerializable::Ptr& obj);
/// The UAV state in a robot-pose observation labelled `label`; empty otherwise.
std::optional<StampedPose> targetFromObject(const mrpt::serialization::CSerializable::Ptr& obj,
                                            const std::string& label);
/// The (v, w) of a CVehicleVelCmd_DiffDriven; empty otherwise.
std::optional<Twist2> commandFromObject(const mrpt::serialization::CSerializable::Ptr& obj);

/// The wall clock now, as in the messages' stamps [s].
double wallNow();

}  // namespace agtrack::live
