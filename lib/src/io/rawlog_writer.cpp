#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>

#include <stdexcept>

#include "agtrack/io/run_output.hpp"

namespace agtrack {

namespace {

// MRPT reads a zero time point as INVALID_TIMESTAMP, so simulated time t is stored as
// kRawlogTimeOrigin + t (documented in doc/outputs.md).
double stamp(double t) { return kRawlogTimeOrigin + t; }

mrpt::obs::CObservationRobotPose::Ptr poseObservation(const char* label, double t, double x,
                                                      double y, double z, double yaw) {
  auto obs = mrpt::obs::CObservationRobotPose::Create();
  obs->sensorLabel = label;
  obs->timestamp = mrpt::Clock::fromDouble(stamp(t));
  obs->pose.mean = mrpt::poses::CPose3D(x, y, z, yaw, 0.0, 0.0);
  return obs;
}

}  // namespace

void writeRunRawlog(const std::string& path, const std::vector<StepRecord>& records,
                    const std::string& comment) {
  try {
    mrpt::io::CFileGZOutputStream file;
    if (!file.open(path)) throw std::runtime_error(path + ": cannot open for writing");
    auto out = mrpt::serialization::archiveFrom(file);
    mrpt::obs::CObservationComment note;
    note.text = comment;
    note.sensorLabel = "CONFIG";
    note.timestamp = mrpt::Clock::fromDouble(stamp(records.empty() ? 0.0 : records.front().t));
    out << note;
    for (const auto& r : records) {
      auto odo = mrpt::obs::CObservationOdometry::Create();
      odo->sensorLabel = kOdometryLabel;
      odo->timestamp = mrpt::Clock::fromDouble(stamp(r.t));
      odo->odometry = mrpt::poses::CPose2D(r.odometry(0), r.odometry(1), r.odometry(2));
      odo->hasVelocities = true;
      odo->velocityLocal =
          mrpt::math::TTwist2D(r.odometry_velocity(0), 0.0, r.odometry_velocity(1));
      out << *odo;
      out << *poseObservation(kGroundTruthLabel, r.t, r.pose(0), r.pose(1), 0.0, r.pose(2));
      out << *poseObservation(kUavLabel, r.t, r.reference.x, r.reference.y, r.reference.z,
                              r.reference.theta);
    }
    file.close();
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": writing the rawlog failed: " + e.what());
  }
}

}  // namespace agtrack
