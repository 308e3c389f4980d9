#pragma once
// Writing a run's outputs: run.csv, run.rawlog, metrics.json, config.ini.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agtrack/metrics/metrics.hpp"
#include "agtrack/sim/closed_loop.hpp"

namespace agtrack {

/// One run.csv column: name, meaning with unit, and how to read it from a record.
struct CsvColumn {
  std::string name;
  std::string help;
  std::function<double(const StepRecord&)> value;
};

/// The run.csv columns in order. The first 11 are fixed: t,x,y,theta,x_r,y_r,theta_r,v_r,w_r,v,w.
const std::vector<CsvColumn>& csvColumns();
/// csvColumns() plus, when the run has an observer, zeta_hat_<i>_a/_b for its N blocks (last).
std::vector<CsvColumn> csvColumnsFor(const std::vector<StepRecord>& records);

/// The column reference (Markdown table) generated from csvColumns().
std::string csvColumnsMarkdown();

/// Files of a run, written into a staging name and renamed into place only when every one has
/// been written, so a failure never leaves a truncated file posing as a result.
struct RunFiles {
  std::string csv;         ///< run.csv text
  std::string metrics;     ///< metrics.json text
  std::string config_ini;  ///< effective configuration
  bool rawlog = true;      ///< also write run.rawlog
};

/// Renders run.csv for `records`.
std::string renderCsv(const std::vector<StepRecord>& records);

/// Writes the run into `out_dir` (created if missing): config.ini, run.csv, run.rawlog (when
/// asked), the plots under plots/ (when asked) and metrics.json last. Throws std::runtime_error
/// naming the file, and before writing anything when a metric is not finite (a run that
/// diverged is no result). `effective_ini` goes into config.ini and into the rawlog comment.
void writeRunOutputs(const std::string& out_dir, const std::vector<StepRecord>& records,
                     const Metrics& metrics, const std::string& effective_ini, bool write_rawlog,
                     bool write_plots = false);

/// A second agtrack run already holds the output folder.
class OutputFolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exclusive use of a run folder for as long as it lives: creates `out_dir` if missing, takes
/// an exclusive lock on `out_dir`/.agtrack.lock (the kernel drops it when the process ends, even
/// on a kill, so it never goes stale), and removes the finished-run marker metrics.json of an
/// earlier run, so a run that fails or is killed never leaves the folder looking finished.
/// Throws OutputFolderBusy when another process holds the lock, std::runtime_error when the
/// folder cannot be made.
class RunFolderLock {
 public:
  explicit RunFolderLock(const std::string& out_dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// Name of the lock file in a run folder.
inline constexpr const char* kRunFolderLockName = ".agtrack.lock";

/// Throws std::runtime_error naming every metric that is NaN or infinite.
void requireFiniteMetrics(const Metrics& metrics);

/// Writes `records` as an MRPT observations-only rawlog (see doc/outputs.md for the labels).
void writeRunRawlog(const std::string& path, const std::vector<StepRecord>& records,
                    const std::string& comment);

/// Writes text to `path` via `path.tmp` + rename. Throws std::runtime_error naming the path.
void writeFileAtomically(const std::string& path, const std::string& text);

/// Sensor labels used in run.rawlog.
inline constexpr const char* kOdometryLabel = "AMR_ODOMETRY";
inline constexpr const char* kGroundTruthLabel = "AMR_GROUND_TRUTH";
inline constexpr const char* kUavLabel = "UAV_POSE";
/// Rawlog timestamps are kRawlogTimeOrigin + t (UNIX seconds; MRPT treats 0 as invalid).
inline constexpr double kRawlogTimeOrigin = 1.0e9;

}  // namespace agtrack
