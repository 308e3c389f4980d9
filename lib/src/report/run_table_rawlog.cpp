// run.rawlog back into columns: one stream per sensor label, lined up by time stamp.

#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "agtrack/io/path_loader.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/io/run_table.hpp"
#include "agtrack/model/tracking_error.hpp"
#include "io/rawlog_stream.hpp"

namespace agtrack {

namespace {

using mrpt::serialization::CSerializable;

// One sensor stream: time stamps, the rawlog entry of each sample and named value columns.
struct Stream {
  std::vector<double> t;
  std::vector<size_t> entries;
  std::map<std::string, std::vector<double>> values;

  void add(double time, size_t entry, std::initializer_list<std::pair<const char*, double>> v) {
    t.push_back(time);
    entries.push_back(entry);
    for (const auto& [name, value] : v) values[name].push_back(value);
  }
};

struct Streams {
  Stream ground_truth, uav, odometry;
  std::string comment;
};

// Stamps are kRawlogTimeOrigin + t; MRPT's clock counts 100 ns ticks, so rounding to a tick
// recovers the simulated time without the double's noise at 1e9 s.
double runTime(const mrpt::Clock::time_point& stamp) {
  return std::round((mrpt::Clock::toDouble(stamp) - kRawlogTimeOrigin) * 1e7) / 1e7;
}

void takeObject(const std::string& path, const CSerializable::Ptr& obj, size_t entry, Streams& s) {
  using mrpt::obs::CObservationOdometry;
  using mrpt::obs::CObservationRobotPose;
  if (auto rp = std::dynamic_pointer_cast<CObservationRobotPose>(obj)) {
    const auto& m = rp->pose.mean;
    const double t = runTime(rp->timestamp);
    if (rp->sensorLabel == kGroundTruthLabel) {
      s.ground_truth.add(t, entry, {{"x", m.x()}, {"y", m.y()}, {"theta", m.yaw()}});
    } else if (rp->sensorLabel == kUavLabel) {
      s.uav.add(t, entry, {{"x_r", m.x()}, {"y_r", m.y()}, {"theta_r", m.yaw()}, {"z_uav", m.z()}});
    }
  } else if (auto odo = std::dynamic_pointer_cast<CObservationOdometry>(obj)) {
    if (odo->sensorLabel != kOdometryLabel) return;
    const double nan = std::nan("");
    const bool vel = decodedBool(odo->hasVelocities,
                                 path + ": rawlog entry " + std::to_string(entry), "hasVelocities");
    s.odometry.add(runTime(odo->timestamp), entry,
                   {{"x_odo", odo->odometry.x()},
                    {"y_odo", odo->odometry.y()},
                    {"theta_odo", odo->odometry.phi()},
                    {"v", vel ? odo->velocityLocal.vx : nan},
                    {"w", vel ? odo->velocityLocal.omega : nan}});
  } else if (auto note = std::dynamic_pointer_cast<mrpt::obs::CObservationComment>(obj)) {
    s.comment += note->text;
  }
}

Streams readStreams(const std::string& path) {
  Streams s;
  forEachRawlogEntry(
      path, [&](const CSerializable::Ptr& obj, size_t entry) { takeObject(path, obj, entry, s); });
  return s;
}

// Every stream must sample the same instants as the time base: agtrack writes one observation
// per label and step, so anything else is a different or damaged file.
void checkAligned(const std::string& path, const Stream& base, const char* base_label,
                  const Stream& other, const char* label) {
  if (other.t.empty()) return;
  if (other.t.size() != base.t.size()) {
    throw DataError(path + ": " + label + " has " + std::to_string(other.t.size()) +
                    " observations, " + base_label + " has " + std::to_string(base.t.size()) +
                    " (not a run.rawlog written by agtrack?)");
  }
  for (size_t i = 0; i < base.t.size(); ++i) {
    if (std::abs(other.t[i] - base.t[i]) > 1e-6) {
      throw DataError(path + ": rawlog entry " + std::to_string(other.entries[i]) + ": " + label +
                      " at t = " + std::to_string(other.t[i]) + " s, but " + base_label +
                      " sample " + std::to_string(i) + " is at t = " + std::to_string(base.t[i]) +
                      " s");
    }
  }
}

void addStream(RunTable& table, const Stream& s, std::initializer_list<const char*> names) {
  if (s.t.empty()) return;
  for (const char* name : names) table.addColumn(name, s.values.at(name));
}

// The reference-frame errors of run.csv, recomputed from the two recorded poses.
void addErrors(RunTable& table) {
  const size_t n = table.rows();
  std::vector<double> e_long(n), e_lat(n), e_theta(n), e_pos(n);
  const auto &x = table.col("x"), &y = table.col("y"), &th = table.col("theta");
  const auto &xr = table.col("x_r"), &yr = table.col("y_r"), &thr = table.col("theta_r");
  for (size_t i = 0; i < n; ++i) {
    const Pose2 robot(x[i], y[i], th[i]), ref(xr[i], yr[i], thr[i]);
    const Eigen::Vector3d e = referenceFrameError(robot, ref);
    e_long[i] = e(0);
    e_lat[i] = e(1);
    e_theta[i] = e(2);
    e_pos[i] = positionError(robot, ref);
  }
  table.addColumn("e_long", std::move(e_long));
  table.addColumn("e_lat", std::move(e_lat));
  table.addColumn("e_theta", std::move(e_theta));
  table.addColumn("e_pos", std::move(e_pos));
}

}  // namespace

RunTable readRunRawlog(const std::string& path) {
  const Streams s = readStreams(path);
  const std::pair<const Stream*, const char*> bases[] = {
      {&s.ground_truth, kGroundTruthLabel}, {&s.uav, kUavLabel}, {&s.odometry, kOdometryLabel}};
  const Stream* base = nullptr;
  const char* base_label = nullptr;
  for (const auto& [stream, label] : bases) {
    if (!base && !stream->t.empty()) std::tie(base, base_label) = std::tie(stream, label);
  }
  if (!base) {
    throw DataError(path + ": no " + kGroundTruthLabel + ", " + kUavLabel + " or " +
                    kOdometryLabel + " observations (not a run.rawlog written by agtrack?)");
  }
  checkAligned(path, *base, base_label, s.uav, kUavLabel);
  checkAligned(path, *base, base_label, s.odometry, kOdometryLabel);
  RunTable table;
  const std::filesystem::path file(path);
  const std::string folder = std::filesystem::absolute(file).parent_path().filename().string();
  table.label = file.filename() == "run.rawlog" && !folder.empty() ? folder : file.stem().string();
  table.addColumn("t", base->t);
  addStream(table, s.ground_truth, {"x", "y", "theta"});
  addStream(table, s.uav, {"x_r", "y_r", "theta_r", "z_uav"});
  addStream(table, s.odometry, {"x_odo", "y_odo", "theta_odo", "v", "w"});
  if (table.has("x") && table.has("x_r")) addErrors(table);
  setPlotSettingsFromIni(table, s.comment);
  return table;
}

}  // namespace agtrack
