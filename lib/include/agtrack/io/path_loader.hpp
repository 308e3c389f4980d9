#pragma once
// Loading recorded paths (MRPT rawlogs, ground-truth text files) as reference samples.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agtrack/reference/sampled_reference.hpp"

namespace agtrack {

/// Unusable input data (a rawlog or text file): the app exits with code 2, like a config error.
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Most samples a recorded path may have (bounds the memory of the reference built from it).
inline constexpr size_t kMaxPathSamples = 2000000;
/// Largest coordinate of a recorded path [m], and of a position an option gives: 10,000 km
/// covers UTM coordinates (and keeps speeds, retiming and plots finite).
inline constexpr double kMaxPathCoordinate = 1e7;

struct PathLoadOptions {
  /// Sensor label to select in observations-only rawlogs ("" = the only pose stream present).
  std::string label;
  /// Rate of text files without a time column ("x y phi" rows) [Hz]; 0 = the file must have t.
  double text_rate_hz = 0.0;
  /// SF rawlogs: actions per second, timing every odometry action without its own timestamp
  /// (over its frame's observations); 0 = the frame's observation time, an error where none.
  double rawlog_rate_hz = 0.0;
  /// Largest allowed time step between consecutive entries [s]; larger is an error.
  double max_gap_s = 2.0;
  /// Called with the number of entries read so far, every few thousand entries; may be empty.
  std::function<void(size_t)> progress;
};

struct LoadedPath {
  std::vector<TimedPosition> samples;  ///< strictly increasing t, original time base
  std::vector<std::string> warnings;   ///< repairs made (each names the entry)
  std::string format;                  ///< "text t x y phi", "rawlog SF odometry", ...
  std::vector<double> headings;        ///< recorded heading of each sample [rad]
  std::vector<size_t> entries;         ///< file line / rawlog entry index of each sample
};

/// Text: rows "t x y phi" (MRPT ground-truth format), "t x y z yaw pitch roll", or without
/// the time column ("x y phi", "x y z yaw pitch roll": MRPT's CPose2D / CPose3D text) with
/// text_rate_hz (row k at t = k / rate); pitch and roll are ignored; blank
/// lines and lines starting with '#' or '%' are skipped. The file must be a regular file of at
/// most 64 MiB. Throws DataError naming the file and line for non-numeric, NaN, wrong column
/// count, out-of-range values (|x|, |y| <= 1e7 m, |t| <= 1e10 s), backwards time or gaps.
LoadedPath loadTextPath(const std::string& path, const PathLoadOptions& options);
/// The same for text already in memory; `source` names it in messages.
LoadedPath parseTextPath(const std::string& text, const std::string& source,
                         const PathLoadOptions& options);

/// Rawlog: observations-only (CObservationRobotPose or CObservationOdometry selected by label)
/// or SF format (CActionRobotMovement2D odometry increments composed into a path). Streams the
/// file (memory grows with the poses kept, not the observations). Throws std::runtime_error
/// naming the file and entry index for truncated or corrupt entries, and listing the labels
/// found when the requested one is missing.
LoadedPath loadRawlogPath(const std::string& path, const PathLoadOptions& options);

/// Shared post-processing: drops repeated timestamps (closer than 1 us; warning), rejects
/// backwards time, gaps, non-finite or out-of-range values and more than kMaxPathSamples samples
/// (error naming `source` and the entry).
void checkPathSamples(LoadedPath& path, const std::string& source, double max_gap_s,
                      const char* entry_word);

}  // namespace agtrack
