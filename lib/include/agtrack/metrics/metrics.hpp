#pragma once
// Tracking metrics of a run, written to metrics.json.

#include <string>
#include <utility>
#include <vector>

#include "agtrack/metrics/step_record.hpp"

namespace agtrack {

/// Ordered (name, value) pairs; names are stable, documented in doc/outputs.md.
class Metrics {
 public:
  void add(const std::string& name, double value) { values_.emplace_back(name, value); }
  /// Value of `name`; throws std::out_of_range when absent.
  double get(const std::string& name) const;
  bool has(const std::string& name) const;
  const std::vector<std::pair<std::string, double>>& values() const { return values_; }
  /// JSON object, one key per line, numbers with 17 significant digits (round-trip exact).
  std::string toJson() const;

 private:
  std::vector<std::pair<std::string, double>> values_;
};

/// Solver statistics of addSolverMetrics, one step at a time. The percentiles keep each step's
/// solve time and evaluation count (12 bytes a step); everything else is a running count.
class SolverMetricsAccumulator {
 public:
  void add(const ControlDiagnostics& diagnostics);
  void write(Metrics& metrics) const;

 private:
  std::vector<double> times_;
  std::vector<int> evaluations_;
  int rungs_[5] = {0, 0, 0, 0, 0};
  int not_ok_ = 0, slack_steps_ = 0, guarded_ = 0;
  double slack_sum_ = 0.0;
};

/// The metrics of trackingMetrics, one step at a time (running sums), so that a run need not be
/// kept in memory to be measured. The same steps in the same order give the same bits.
class TrackingMetricsAccumulator {
 public:
  TrackingMetricsAccumulator(double period_s, double steady_state_start_s);
  void add(const StepRecord& record);
  Metrics finish() const;

 private:
  struct ErrorSums {
    double pos2 = 0, lat2 = 0, lon2 = 0, head2 = 0, pos_max = 0;
    int n = 0;
    void add(const StepRecord& r);
    void write(Metrics& m, const std::string& suffix) const;
  };
  double period_s_, steady_state_start_s_;
  ErrorSums all_, steady_;
  double effort_ = 0.0, variation_ = 0.0;
  Eigen::Vector2d sum_ss_ = Eigen::Vector2d::Zero(), sum2_ss_ = Eigen::Vector2d::Zero();
  Twist2 last_applied_ = Twist2::Zero();
  int saturated_ = 0;
  long steps_ = 0;
  SolverMetricsAccumulator solver_;
};

/// RMS and max position error, RMS lateral/longitudinal/heading error (overall and over the
/// steady-state window t >= steady_state_start_s, suffix _ss), control effort (integral of
/// v^2 + w^2), total input variation, saturated steps.
Metrics trackingMetrics(const std::vector<StepRecord>& records, double period_s,
                        double steady_state_start_s);

/// Solver statistics: solve time median/p99/max, steps whose status was not ok, steps per
/// fallback rung (1-4, see agtrack/mpc/mpc.hpp), steps with an active relaxing factor.
void addSolverMetrics(const std::vector<StepRecord>& records, Metrics& metrics);

}  // namespace agtrack
