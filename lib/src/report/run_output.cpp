#include "agtrack/io/run_output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "agtrack/io/run_plots.hpp"
#include "agtrack/io/run_table.hpp"

namespace agtrack {

namespace fs = std::filesystem;

namespace {

CsvColumn col(const char* name, const char* help, std::function<double(const StepRecord&)> f) {
  return CsvColumn{name, help, std::move(f)};
}

std::vector<CsvColumn> buildColumns() {
  using R = const StepRecord&;
  return {
      col("t", "time [s]", [](R r) { return r.t; }),
      col("x", "AMR ground-truth x [m]", [](R r) { return r.pose(0); }),
      col("y", "AMR ground-truth y [m]", [](R r) { return r.pose(1); }),
      col("theta", "AMR ground-truth heading [rad]", [](R r) { return r.pose(2); }),
      col("x_r", "reference x [m]", [](R r) { return r.reference.x; }),
      col("y_r", "reference y [m]", [](R r) { return r.reference.y; }),
      col("theta_r", "reference heading [rad]", [](R r) { return r.reference.theta; }),
      col("v_r", "reference speed [m/s]", [](R r) { return r.reference.v; }),
      col("w_r", "reference turn rate [rad/s]", [](R r) { return r.reference.w; }),
      col("v", "applied linear velocity command [m/s]", [](R r) { return r.applied(0); }),
      col("w", "applied angular velocity command [rad/s]", [](R r) { return r.applied(1); }),
      col("v_cmd", "controller output before saturation [m/s]", [](R r) { return r.command(0); }),
      col("w_cmd", "controller output before saturation [rad/s]", [](R r) { return r.command(1); }),
      col("saturated", "1 when the command hit v_max or w_max", [](R r) { return r.saturated; }),
      col("e_long", "longitudinal error, reference frame [m]", [](R r) { return r.error(0); }),
      col("e_lat", "lateral error, reference frame [m]", [](R r) { return r.error(1); }),
      col("e_theta", "heading error theta - theta_r [rad]", [](R r) { return r.error(2); }),
      col("e_pos", "position error |p - p_r| [m]", [](R r) { return r.position_error; }),
      col("x_odo", "AMR odometry x [m]", [](R r) { return r.odometry(0); }),
      col("y_odo", "AMR odometry y [m]", [](R r) { return r.odometry(1); }),
      col("theta_odo", "AMR odometry heading [rad]", [](R r) { return r.odometry(2); }),
      col("x_uav", "UAV x [m] (its ground projection is the reference)",
          [](R r) { return r.reference.x; }),
      col("y_uav", "UAV y [m]", [](R r) { return r.reference.y; }),
      col("z_uav", "UAV altitude [m] (0 for planar references)", [](R r) { return r.reference.z; }),
      col("reference_age_s", "age of the UAV state the controller used [s]",
          [](R r) { return r.reference_age_s; }),
      col("d", "true scalar disturbance d(k) (0 when disabled)", [](R r) { return r.disturbance; }),
      col("d_hat", "observer estimate of d(k) (0 when off)",
          [](R r) { return r.diagnostics.d_hat; }),
      col("x_meas", "measured x the controller saw [m]", [](R r) { return r.measured(0); }),
      col("y_meas", "measured y [m]", [](R r) { return r.measured(1); }),
      col("theta_meas", "measured heading [rad]", [](R r) { return r.measured(2); }),
      col("ff_guarded", "1 when the polar feed-forward dropped its e term",
          [](R r) { return r.diagnostics.feedforward_guarded; }),
      col("gain_norm", "observer gain norm of the update behind d_hat",
          [](R r) { return r.diagnostics.gain_norm; }),
      col("innovation_1", "observer innovation y (unicycle: x; polar: e) of that update",
          [](R r) { return r.diagnostics.innovation(0); }),
      col("innovation_2", "observer innovation (unicycle: y; polar: theta_e)",
          [](R r) { return r.diagnostics.innovation(1); }),
      col("innovation_3", "observer innovation (unicycle: theta; polar: 0)",
          [](R r) { return r.diagnostics.innovation(2); }),
      col("u_m_v", "feedback part u_m, linear [m/s]",
          [](R r) { return r.diagnostics.u_feedback(0); }),
      col("u_m_w", "feedback part u_m, angular [rad/s]",
          [](R r) { return r.diagnostics.u_feedback(1); }),
      col("u_d_v", "feed-forward u_d, linear [m/s] (u = u_m - u_d)",
          [](R r) { return r.diagnostics.u_feedforward(0); }),
      col("u_d_w", "feed-forward u_d, angular [rad/s]",
          [](R r) { return r.diagnostics.u_feedforward(1); }),
      col("solve_time_s", "MPC solve time [s] (0 for other controllers)",
          [](R r) { return r.diagnostics.solve_time_s; }),
      col("solver_status", "solver status code (0 = ok; see doc/outputs.md)",
          [](R r) { return r.diagnostics.solver_status; }),
      col("iterations", "solver evaluations", [](R r) { return r.diagnostics.iterations; }),
      col("cost", "optimal MPC cost", [](R r) { return r.diagnostics.cost; }),
      col("slack_v", "relaxing factor gamma(k|k), linear",
          [](R r) { return r.diagnostics.slack(0); }),
      col("slack_w", "relaxing factor gamma(k|k), angular",
          [](R r) { return r.diagnostics.slack(1); }),
      col("fallback", "fallback rung taken (0 = none)",
          [](R r) { return r.diagnostics.fallback_rung; }),
      col("dist_v", "true channel disturbance delta added to v [m/s] (error state: to e [m])",
          [](R r) { return r.disturbance_channel(0); }),
      col("dist_w", "true channel disturbance added to w [rad/s] (error state: theta_e [rad])",
          [](R r) { return r.disturbance_channel(1); }),
      col("dist_hat_v", "observer estimate of dist_v (D d_hat + b_hat; 0 when off)",
          [](R r) { return r.diagnostics.channel_estimate(0); }),
      col("dist_hat_w", "observer estimate of dist_w",
          [](R r) { return r.diagnostics.channel_estimate(1); }),
      col("bias_hat_v", "bias mode estimate b_hat, first channel (observer.bias_state)",
          [](R r) { return r.diagnostics.bias_estimate(0); }),
      col("bias_hat_w", "bias mode estimate b_hat, second channel",
          [](R r) { return r.diagnostics.bias_estimate(1); }),
      col("frequency_scale_hat", "estimated common frequency scale (1 without adaptation)",
          [](R r) { return r.diagnostics.frequency_scale; }),
      col("ff_planned", "1 when u_d was planned inside the MPC (mpc.feedforward = planned)",
          [](R r) { return r.diagnostics.feedforward_planned; }),
      col("x_est", "x the controller used (the pose filter's estimate, else x_meas) [m]",
          [](R r) { return r.diagnostics.pose_estimate(0); }),
      col("y_est", "y the controller used [m]", [](R r) { return r.diagnostics.pose_estimate(1); }),
      col("theta_est", "heading the controller used [rad]",
          [](R r) { return r.diagnostics.pose_estimate(2); }),
      col("pos_std_est", "the pose filter's position std. deviation sqrt(Pxx + Pyy) [m] (0: none)",
          [](R r) { return r.diagnostics.pose_estimate_std.head<2>().norm(); }),
  };
}

}  // namespace

const std::vector<CsvColumn>& csvColumns() {
  static const std::vector<CsvColumn> kColumns = buildColumns();
  return kColumns;
}

std::vector<CsvColumn> csvColumnsFor(const std::vector<StepRecord>& records) {
  return csvColumnsFor(records.empty() ? 0 : records.front().diagnostics.harmonics);
}

std::vector<CsvColumn> csvColumnsFor(int harmonics) {
  std::vector<CsvColumn> cols = csvColumns();
  const int n = harmonics;
  for (int i = 0; i < 2 * n; ++i) {
    const std::string name = "zeta_hat_" + std::to_string(i / 2 + 1) + (i % 2 == 0 ? "_a" : "_b");
    cols.push_back({name, "observer state estimate", [i](const StepRecord& r) {
                      return r.diagnostics.zeta_hat[static_cast<size_t>(i)];
                    }});
  }
  for (int i = 0; i < n; ++i) {
    cols.push_back(
        {"omega_hat_" + std::to_string(i + 1), "observer frequency of block i [rad/s]",
         [i](const StepRecord& r) { return r.diagnostics.omega_hat[static_cast<size_t>(i)]; }});
  }
  return cols;
}

std::string csvColumnsMarkdown() {
  std::string md =
      "# run.csv columns\n\n"
      "<!-- generated by `agtrack columns > doc/columns.md`; do not edit by hand -->\n\n"
      "One row per control step; SI units, angles in radians. See doc/outputs.md.\n\n"
      "| # | column | meaning |\n|---|---|---|\n";
  int i = 0;
  for (const auto& c : csvColumns()) {
    md += "| " + std::to_string(++i) + " | `" + c.name + "` | " + c.help + " |\n";
  }
  md +=
      "| ... | `zeta_hat_<i>_a`, `zeta_hat_<i>_b` | the observer's estimate of harmonic block i "
      "(i = 1..N), last, only when the observer runs |\n"
      "| ... | `omega_hat_<i>` | the observer's current frequency of block i [rad/s] (estimated "
      "with observer.adapt_frequency, else nominal), after the zeta_hat columns |\n";
  return md;
}

std::string csvHeader(const std::vector<CsvColumn>& columns) {
  std::string out;
  for (size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i].name;
  out += '\n';
  return out;
}

void appendCsvRow(std::string& out, const std::vector<CsvColumn>& columns, const StepRecord& r) {
  char buf[32];
  for (size_t i = 0; i < columns.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.10g", columns[i].value(r));
    if (i) out += ',';
    out += buf;
  }
  out += '\n';
}

std::string renderCsv(const std::vector<StepRecord>& records) {
  const auto cols = csvColumnsFor(records);
  std::string out = csvHeader(cols);
  out.reserve(records.size() * cols.size() * 12);
  for (const auto& r : records) appendCsvRow(out, cols, r);
  return out;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    f << text;
    f.flush();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot rename from " + tmp + ": " + ec.message());
}

RunFolderLock::RunFolderLock(const std::string& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create output folder: " + ec.message());
  const std::string lock = (fs::path(out_dir) / kRunFolderLockName).string();
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(lock + ": cannot create lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    if (e == EWOULDBLOCK) {
      throw OutputFolderBusy(out_dir + ": another agtrack run is writing into this folder (lock " +
                             lock + "); wait for it or choose another --out");
    }
    throw std::runtime_error(lock + ": cannot lock: " + std::strerror(e));
  }
  fs::remove(fs::path(out_dir) / "metrics.json", ec);
  if (ec) {
    ::close(fd_);
    throw std::runtime_error(out_dir +
                             "/metrics.json: cannot remove the old run's marker: " + ec.message());
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock; the empty file stays
}

void requireFiniteMetrics(const Metrics& metrics) {
  std::string bad;
  for (const auto& [name, value] : metrics.values()) {
    if (!std::isfinite(value))
      bad += (bad.empty() ? "" : ", ") + name + " = " + std::to_string(value);
  }
  if (!bad.empty()) {
    throw std::runtime_error("the run produced non-finite metrics (" + bad +
                             "): the simulation diverged; no outputs written");
  }
}

void writeRunOutputs(const std::string& out_dir, const std::vector<StepRecord>& records,
                     const Metrics& metrics, const std::string& effective_ini, bool write_rawlog,
                     bool write_plots) {
  requireFiniteMetrics(metrics);  // before anything is written
  RunOutputWriter writer(out_dir, effective_ini, write_rawlog, write_plots);
  for (const auto& r : records) writer.add(r);
  writer.finish(metrics);
}

}  // namespace agtrack
