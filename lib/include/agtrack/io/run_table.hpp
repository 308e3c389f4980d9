#pragma once
// A finished run as named columns, read back from run.csv or run.rawlog (or built from the
// records in memory), so that plots and comparisons work on any of the three sources alike.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "agtrack/io/run_output.hpp"
#include "agtrack/sim/closed_loop.hpp"

namespace agtrack {

struct RunTable {
  std::string label;                      ///< legend name when runs are overlaid
  std::vector<std::string> columns;       ///< run.csv names (doc/columns.md)
  std::vector<std::vector<double>> data;  ///< column-major: data[c][row]
  // What the plots need from the run's effective config (setPlotSettingsFromIni); NaN, empty
  // or unset when not known.
  double v_max = std::numeric_limits<double>::quiet_NaN();  ///< [robot] v_max [m/s]
  double w_max = std::numeric_limits<double>::quiet_NaN();  ///< [robot] w_max [rad/s]
  /// [metrics] steady_state_start_s [s]
  double steady_state_start_s = std::numeric_limits<double>::quiet_NaN();
  std::string disturbance_channel;  ///< [disturbance] channel: velocity or error_state
  /// [disturbance] frequency_scale: the plant's true frequencies over the configured blocks
  double frequency_scale = std::numeric_limits<double>::quiet_NaN();
  std::optional<bool> observer_enabled;  ///< [observer] enabled
  std::string observer_model;            ///< [observer] model: disturbance or own

  bool has(const std::string& name) const;
  /// Throws std::runtime_error naming the run, the missing column and the columns present.
  const std::vector<double>& col(const std::string& name) const;
  std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
  /// Appends a column. Throws std::invalid_argument for a duplicate name or a length that
  /// differs from the existing columns.
  void addColumn(const std::string& name, std::vector<double> values);
};

/// The records as a table with exactly the run.csv columns (csvColumns()).
RunTable runTableFromRecords(const std::vector<StepRecord>& records, const std::string& label);

/// Rows a RunTableRecorder keeps at most by default: runs of up to 4096 steps (81 s at 50 Hz) are
/// plotted step by step, longer ones at a stride (the figures are 1400-1920 px wide, so at least
/// 2048 rows, more than one sample per pixel column, are drawn whatever the duration).
inline constexpr std::size_t kMaxRecordedPlotRows = 4096;

/// Builds the table of runTableFromRecords one step at a time, in bounded memory: every
/// `stride`-th step is kept, and whenever `max_rows` are held every other row is dropped and the
/// stride doubles (deterministic: kept steps are the multiples of the final stride, plus the last
/// step). Up to `max_rows` steps the table equals runTableFromRecords.
class RunTableRecorder {
 public:
  explicit RunTableRecorder(std::string label, std::size_t max_rows = kMaxRecordedPlotRows);
  void add(const StepRecord& record);
  /// The table (the last step included); the recorder is empty afterwards.
  RunTable finish();
  std::size_t stride() const { return stride_; }

 private:
  void keep(const StepRecord& record);
  std::string label_;
  std::size_t max_rows_, stride_ = 1, steps_ = 0;
  std::vector<CsvColumn> columns_;
  std::vector<std::vector<double>> data_;
  StepRecord last_;
};

/// Reads the settings above from an ini text (an effective config or the rawlog comment) into
/// `table`: [robot] v_max, w_max; [metrics] steady_state_start_s; [disturbance] channel,
/// frequency_scale; [observer] enabled, model. Keys that are absent, or whose value is not of
/// the expected form (a plain number, true/false), leave the field unchanged.
void setPlotSettingsFromIni(RunTable& table, const std::string& ini_text);

/// Strict run.csv reader: a header line, then rows with the header's cell count, every cell a
/// number (nan/inf allowed, as run.csv writes them). Throws DataError naming file:line and the
/// column for malformed input, and for an empty file or one without data rows. The label is the
/// run folder's name for "run.csv", else the file's stem.
RunTable readRunCsv(const std::string& path);

/// Reads a run.rawlog written by agtrack: t, x, y, theta (AMR_GROUND_TRUTH), x_r, y_r, theta_r,
/// z_uav (UAV_POSE), x_odo, y_odo, theta_odo, v, w (AMR_ODOMETRY and its velocities), whichever
/// streams are present, plus e_long, e_lat, e_theta, e_pos derived from the two poses when both
/// are. The plot settings come from the config comment. Throws DataError naming the file and entry
/// for unreadable entries and streams whose time stamps do not line up.
RunTable readRunRawlog(const std::string& path);

/// A run folder (its run.csv, else its run.rawlog) or a .csv / .rawlog file. A config.ini next
/// to the data supplies the plot settings. Throws DataError when nothing readable is there.
RunTable readRun(const std::string& dir_or_file);

}  // namespace agtrack
