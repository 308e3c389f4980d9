#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>

#include <map>
#include <stdexcept>

#include "agtrack/io/path_loader.hpp"
#include "rawlog_stream.hpp"

namespace agtrack {

namespace {

using mrpt::serialization::CSerializable;

struct Streams {
  // Observations-only: pose streams by label, in file order.
  std::map<std::string, LoadedPath> by_label;
  std::map<std::string, std::string> label_class;
  // SF format: composed odometry.
  LoadedPath odometry;
  mrpt::poses::CPose2D odo_pose;
};

void addPose(LoadedPath& p, double t, double x, double y, double z, double phi, size_t entry) {
  p.samples.push_back({t, x, y, z});
  p.headings.push_back(phi);
  p.entries.push_back(entry);
}

void takeObservation(const CSerializable::Ptr& obj, size_t entry, Streams& s) {
  if (auto rp = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(obj)) {
    const auto& m = rp->pose.mean;
    addPose(s.by_label[rp->sensorLabel], mrpt::Clock::toDouble(rp->timestamp), m.x(), m.y(), m.z(),
            m.yaw(), entry);
    s.label_class[rp->sensorLabel] = "CObservationRobotPose";
  } else if (auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obj)) {
    addPose(s.by_label[odo->sensorLabel], mrpt::Clock::toDouble(odo->timestamp), odo->odometry.x(),
            odo->odometry.y(), 0.0, odo->odometry.phi(), entry);
    s.label_class[odo->sensorLabel] = "CObservationOdometry";
  }
}

void takeAction(const mrpt::obs::CActionCollection& acts, size_t entry, Streams& s) {
  auto mov = acts.getBestMovementEstimation();
  if (!mov) return;
  if (s.odometry.samples.empty()) {
    addPose(s.odometry, -1.0, 0.0, 0.0, 0.0, 0.0, entry);  // start at the origin
  }
  s.odo_pose = s.odo_pose + mov->rawOdometryIncrementReading;
  const bool stamped = mov->timestamp != INVALID_TIMESTAMP;
  addPose(s.odometry, stamped ? mrpt::Clock::toDouble(mov->timestamp) : -1.0, s.odo_pose.x(),
          s.odo_pose.y(), 0.0, s.odo_pose.phi(), entry);
}

void takeFrame(const mrpt::obs::CSensoryFrame& sf, Streams& s) {
  // An action without a timestamp gets the time of the frame that follows it.
  if (s.odometry.samples.empty() || s.odometry.samples.back().t >= 0 || sf.size() == 0) return;
  const auto obs = sf.getObservationByIndex(0);
  if (obs && obs->timestamp != INVALID_TIMESTAMP) {
    s.odometry.samples.back().t = mrpt::Clock::toDouble(obs->timestamp);
  }
}

std::string labelList(const Streams& s) {
  std::string out;
  for (const auto& [label, cls] : s.label_class)
    out += (out.empty() ? "" : ", ") + label + " (" + cls + ")";
  return out.empty() ? "none" : out;
}

void readAll(const std::string& path, const PathLoadOptions& options, Streams& s) {
  forEachRawlogEntry(path, [&](const CSerializable::Ptr& obj, size_t entry) {
    if (auto acts = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj)) {
      takeAction(*acts, entry, s);
    } else if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj)) {
      takeFrame(*sf, s);
    } else {
      takeObservation(obj, entry, s);
    }
    if (options.progress && entry % 5000 == 4999) options.progress(entry + 1);
  });
}

}  // namespace

LoadedPath loadRawlogPath(const std::string& path, const PathLoadOptions& options) {
  Streams s;
  readAll(path, options, s);
  LoadedPath out;
  if (!s.odometry.samples.empty() && options.label.empty()) {
    out = std::move(s.odometry);
    // The origin sample takes the first increment's time minus one typical step.
    if (out.samples.size() >= 3 && out.samples[0].t < 0 && out.samples[1].t >= 0) {
      out.samples[0].t = out.samples[1].t - (out.samples[2].t - out.samples[1].t);
    }
    for (size_t i = 0; i < out.samples.size(); ++i) {
      if (out.samples[i].t < 0) {
        throw DataError(path + ": rawlog entry " + std::to_string(out.entries[i]) +
                        ": odometry action without a timestamp");
      }
    }
    out.format = "rawlog SF odometry (composed CActionRobotMovement2D increments)";
  } else {
    std::string label = options.label;
    if (label.empty() && s.by_label.size() == 1) label = s.by_label.begin()->first;
    const auto it = s.by_label.find(label);
    if (it == s.by_label.end()) {
      throw DataError(path + ": no pose stream with label '" + label +
                      "'; labels found: " + labelList(s));
    }
    out = std::move(it->second);
    out.format = "rawlog " + s.label_class[label] + " '" + label + "'";
  }
  checkPathSamples(out, path, options.max_gap_s, "rawlog entry");
  return out;
}

}  // namespace agtrack
