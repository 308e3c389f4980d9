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
  // SF format: composed odometry; per sample, whether its action carried its own timestamp.
  LoadedPath odometry;
  std::vector<bool> action_stamped;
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
    s.action_stamped.push_back(false);
  }
  s.odo_pose = s.odo_pose + mov->rawOdometryIncrementReading;
  const bool stamped = mov->timestamp != INVALID_TIMESTAMP;
  addPose(s.odometry, stamped ? mrpt::Clock::toDouble(mov->timestamp) : -1.0, s.odo_pose.x(),
          s.odo_pose.y(), 0.0, s.odo_pose.phi(), entry);
  s.action_stamped.push_back(stamped);
}

void takeFrame(const mrpt::obs::CSensoryFrame& sf, Streams& s) {
  // An action without a timestamp gets the time of the frame that follows it: the first
  // observation of that frame that has one.
  if (s.odometry.samples.empty() || s.odometry.samples.back().t >= 0) return;
  for (size_t i = 0; i < sf.size(); ++i) {
    const auto obs = sf.getObservationByIndex(i);
    if (obs && obs->timestamp != INVALID_TIMESTAMP) {
      s.odometry.samples.back().t = mrpt::Clock::toDouble(obs->timestamp);
      return;
    }
  }
}

// Odometry at more than 1 kHz is no recording: frames stamped that densely were written at once
// (MRPT's simulator stamps every observation with the moment of writing).
void checkFrameTimes(const std::string& path, const Streams& s) {
  const auto& p = s.odometry.samples;
  double first = 0.0, last = 0.0;
  size_t n = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    if (s.action_stamped[i] || p[i].t < 0) continue;
    if (n++ == 0) first = p[i].t;
    last = p[i].t;
  }
  if (n >= 3 && (last - first) / static_cast<double>(n - 1) < 1e-3) {
    throw DataError(path + ": the odometry actions carry no timestamp and their sensory frames' " +
                    "observation times span " + std::to_string(last - first) + " s over " +
                    std::to_string(n) + " actions (written at once, not recorded); set " +
                    "reference.rawlog_rate_hz (actions per second)");
  }
}

// Times the composed odometry: reference.rawlog_rate_hz > 0 puts every action without its own
// timestamp at k / rate (simulated logs often stamp all observations with the moment of
// writing); else such actions keep the time of their frame's observations. The origin sample
// takes the first increment's time minus one typical step.
void timeOdometry(const std::string& path, double rate_hz, Streams& s) {
  auto& p = s.odometry;
  if (rate_hz > 0) {
    for (size_t i = 0; i < p.samples.size(); ++i) {
      if (!s.action_stamped[i]) p.samples[i].t = static_cast<double>(i) / rate_hz;
    }
  }
  // A log that ends with an action has no frame to time it.
  if (p.samples.size() > 2 && p.samples.back().t < 0 && !s.action_stamped.back()) {
    p.warnings.push_back(path + ": rawlog entry " + std::to_string(p.entries.back()) +
                         ": the last odometry action has no timestamp and no sensory frame "
                         "after it; dropped");
    p.samples.pop_back();
    p.headings.pop_back();
    p.entries.pop_back();
  }
  if (p.samples.size() >= 3 && p.samples[0].t < 0 && p.samples[1].t >= 0) {
    p.samples[0].t = p.samples[1].t - (p.samples[2].t - p.samples[1].t);
  }
  checkFrameTimes(path, s);
  for (size_t i = 0; i < p.samples.size(); ++i) {
    if (p.samples[i].t < 0) {
      throw DataError(path + ": rawlog entry " + std::to_string(p.entries[i]) +
                      ": odometry action without a timestamp, and no timed observation in its "
                      "sensory frame; set reference.rawlog_rate_hz (actions per second)");
    }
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
    timeOdometry(path, options.rawlog_rate_hz, s);
    out = std::move(s.odometry);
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
