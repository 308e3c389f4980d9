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

struct RunRawlogWriter::Impl {
  std::string path, comment;
  mrpt::io::CFileGZOutputStream file;
  mrpt::serialization::CArchive::UniquePtr out;
  bool started = false;

  // The CONFIG comment, stamped with the first step's time, opens the rawlog.
  void start(double t0) {
    mrpt::obs::CObservationComment note;
    note.text = comment;
    note.sensorLabel = "CONFIG";
    note.timestamp = mrpt::Clock::fromDouble(stamp(t0));
    *out << note;
    started = true;
  }

  void add(const StepRecord& r) {
    if (!started) start(r.t);
    auto odo = mrpt::obs::CObservationOdometry::Create();
    odo->sensorLabel = kOdometryLabel;
    odo->timestamp = mrpt::Clock::fromDouble(stamp(r.t));
    odo->odometry = mrpt::poses::CPose2D(r.odometry(0), r.odometry(1), r.odometry(2));
    odo->hasVelocities = true;
    odo->velocityLocal = mrpt::math::TTwist2D(r.odometry_velocity(0), 0.0, r.odometry_velocity(1));
    *out << *odo;
    *out << *poseObservation(kGroundTruthLabel, r.t, r.pose(0), r.pose(1), 0.0, r.pose(2));
    *out << *poseObservation(kUavLabel, r.t, r.reference.x, r.reference.y, r.reference.z,
                             r.reference.theta);
  }
};

namespace {

// MRPT throws its own exception types; the caller sees a runtime_error naming the file.
template <typename F>
void named(const std::string& path, F&& f) {
  try {
    f();
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": writing the rawlog failed: " + e.what());
  }
}

}  // namespace

RunRawlogWriter::RunRawlogWriter(const std::string& path, std::string comment)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->comment = std::move(comment);
  named(path, [&] {
    if (!impl_->file.open(path)) throw std::runtime_error(path + ": cannot open for writing");
    impl_->out = mrpt::serialization::archiveUniquePtrFrom(impl_->file);
  });
}

RunRawlogWriter::~RunRawlogWriter() = default;

void RunRawlogWriter::add(const StepRecord& r) {
  named(impl_->path, [&] { impl_->add(r); });
}

void RunRawlogWriter::close() {
  named(impl_->path, [&] {
    if (!impl_->started) impl_->start(0.0);
    impl_->out.reset();
    impl_->file.close();
  });
}

void writeRunRawlog(const std::string& path, const std::vector<StepRecord>& records,
                    const std::string& comment) {
  RunRawlogWriter writer(path, comment);
  for (const auto& r : records) writer.add(r);
  writer.close();
}

}  // namespace agtrack
