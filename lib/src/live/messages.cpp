#include "messages.hpp"

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/system/datetime.h>

#include <cmath>

namespace agtrack::live {

namespace {

bool finite(const StampedPose& p) {
  return std::isfinite(p.stamp_s) && p.pose.allFinite() && std::isfinite(p.z);
}

}  // namespace

double wallNow() { return mrpt::Clock::toDouble(mrpt::Clock::now()); }

std::optional<StampedPose> poseFromObject(const mrpt::serialization::CSerializable::Ptr& obj) {
  StampedPose p;
  if (const auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obj)) {
    p.stamp_s = mrpt::Clock::toDouble(odo->timestamp);
    p.pose = Pose2(odo->odometry.x(), odo->odometry.y(), odo->odometry.phi());
  } else if (const auto rp = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(obj)) {
    p.stamp_s = mrpt::Clock::toDouble(rp->timestamp);
    p.pose = Pose2(rp->pose.mean.x(), rp->pose.mean.y(), rp->pose.mean.yaw());
  } else {
    return std::nullopt;
  }
  if (!finite(p)) return std::nullopt;
  return p;
}

std::optional<StampedPose> targetFromObject(const mrpt::serialization::CSerializable::Ptr& obj,
                                            const std::string& label) {
  const auto rp = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(obj);
  if (!rp || rp->sensorLabel != label) return std::nullopt;
  StampedPose p;
  p.stamp_s = mrpt::Clock::toDouble(rp->timestamp);
  p.pose = Pose2(rp->pose.mean.x(), rp->pose.mean.y(), rp->pose.mean.yaw());
  p.z = rp->pose.mean.z();
  if (!finite(p)) return std::nullopt;
  return p;
}

std::optional<Twist2> commandFromObject(const mrpt::serialization::CSerializable::Ptr& obj) {
  const auto c = std::dynamic_pointer_cast<mrpt::kinematics::CVehicleVelCmd_DiffDriven>(obj);
  if (!c || !std::isfinite(c->lin_vel) || !std::isfinite(c->ang_vel)) return std::nullopt;
  return Twist2(c->lin_vel, c->ang_vel);
}

}  // namespace agtrack::live
