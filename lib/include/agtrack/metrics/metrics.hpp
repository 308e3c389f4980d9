#pragma once
// Tracking metrics of a run, written to metrics.json.

#include <string>
#include <utility>
#include <vector>

#include "agtrack/sim/closed_loop.hpp"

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

/// RMS and max position error, RMS lateral/longitudinal/heading error (overall and over the
/// steady-state window t >= steady_state_start_s, suffix _ss), control effort (integral of
/// v^2 + w^2), total input variation, saturated steps.
Metrics trackingMetrics(const std::vector<StepRecord>& records, double period_s,
                        double steady_state_start_s);

/// Solver statistics: solve time median/p99/max, steps whose status was not ok, steps per
/// fallback rung (1-4, see agtrack/mpc/mpc.hpp), steps with an active relaxing factor.
void addSolverMetrics(const std::vector<StepRecord>& records, Metrics& metrics);

}  // namespace agtrack
