#pragma once
// Writing a run's outputs: run.csv, run.rawlog, metrics.json, config.ini.

#include <functional>
#include <memory>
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
/// The same for a run whose observer estimates `harmonics` blocks (0: none).
std::vector<CsvColumn> csvColumnsFor(int harmonics);

/// The run.csv header line (with its newline) of `columns`.
std::string csvHeader(const std::vector<CsvColumn>& columns);
/// Appends the run.csv row of `record` (with its newline) to `out`.
void appendCsvRow(std::string& out, const std::vector<CsvColumn>& columns,
                  const StepRecord& record);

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

/// Writes a run into its folder while it runs, so that no part of the run is held in memory:
/// run.csv and run.rawlog are streamed step by step into staging names (run.csv.tmp,
/// run.rawlog.tmp) and the plots keep a bounded table (RunTableRecorder). finish() writes the
/// same files as writeRunOutputs; a writer destroyed before finish() (a failed run) removes its
/// staging files and leaves the folder's earlier outputs alone.
class RunOutputWriter {
 public:
  /// Creates `out_dir` if missing. Throws std::runtime_error naming a file it cannot open.
  RunOutputWriter(const std::string& out_dir, std::string effective_ini, bool write_rawlog,
                  bool write_plots);
  ~RunOutputWriter();
  RunOutputWriter(const RunOutputWriter&) = delete;
  RunOutputWriter& operator=(const RunOutputWriter&) = delete;
  /// The next step's record (usable as a StepSink).
  void add(const StepRecord& record);
  /// Throws (and leaves the folder's earlier outputs) when a metric is not finite; else moves
  /// run.csv and run.rawlog into place, writes config.ini, the plots and metrics.json last.
  void finish(const Metrics& metrics);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a run's records into a rawlog as they come (see writeRunRawlog for the content).
class RunRawlogWriter {
 public:
  /// Opens `path` (gzip); `comment` becomes the CONFIG comment before the first step.
  RunRawlogWriter(const std::string& path, std::string comment);
  ~RunRawlogWriter();
  RunRawlogWriter(const RunRawlogWriter&) = delete;
  RunRawlogWriter& operator=(const RunRawlogWriter&) = delete;
  void add(const StepRecord& record);
  /// Flushes and closes the file. Throws std::runtime_error naming the path.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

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
