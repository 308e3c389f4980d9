#pragma once
// Monte Carlo runs (`agtrack montecarlo`): perturbed copies of one config and their statistics.

#include <cstdint>
#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/metrics/metrics.hpp"

namespace agtrack {

struct MonteCarloOptions {
  int runs = 20;
  std::uint64_t seed = 1;
  double pose_offset_m = 0.0;       ///< std. deviation of the offset added to robot.x0 and y0 [m]
  double heading_offset_deg = 0.0;  ///< std. deviation of the offset added to robot.theta0_deg
  /// Rotate each row of the base config's disturbance.zeta0 (default [0.05 0] per block) by its
  /// own uniform angle in [0, 2 pi): the same harmonics at random phases.
  bool random_disturbance_phase = false;
  bool noise = false;  ///< a different simulation.seed per run (odometry and pose noise)

  /// Throws ConfigError naming the option: runs in [1, kMaxBatchRuns], offsets finite and >= 0.
  void validate() const;
};

/// `options.runs` copies of `base`, run i perturbed by draws from its own generator seeded with
/// (seed, i), so run i is the same whatever the number of runs, threads or their order. Every run
/// draws the same sequence (x, y, heading offsets, 12 phases, seed); disabled perturbations
/// leave their keys untouched.
std::vector<Config> monteCarloConfigs(const Config& base, const MonteCarloOptions& options);

/// Run `run` (0-based) of monteCarloConfigs alone, e.g. to rerun the worst run with full output.
/// Throws ConfigError for a run outside [0, options.runs).
Config monteCarloConfig(const Config& base, const MonteCarloOptions& options, int run);

/// The metrics summarised (the columns of the comparison table plus the disturbance estimation
/// error), in order.
std::vector<std::string> monteCarloMetricNames();

struct MetricStatistics {
  std::string name;
  int count = 0;        ///< runs with a finite value of this metric
  double mean = 0.0;    ///< NaN when count = 0
  double stddev = 0.0;  ///< sample standard deviation (n - 1); 0 for one run, NaN for none
  double worst = 0.0;   ///< the maximum (every summarised metric is better when smaller)
  int worst_run = -1;   ///< 0-based index of the run with the maximum, -1 when count = 0
};

struct MonteCarloSummary {
  int runs = 0;
  std::vector<MetricStatistics> metrics;  ///< in the order of monteCarloMetricNames()
};

/// Statistics over the runs, summed in run order (deterministic).
MonteCarloSummary summarize(const std::vector<Metrics>& runs);

/// Markdown: one row per metric with mean, std and worst (mm / ms / mrad as in the comparison).
std::string monteCarloMarkdown(const MonteCarloSummary& summary);
/// CSV: metric,count,mean,std,worst,worst_run in SI units, 10 significant digits.
std::string monteCarloCsv(const MonteCarloSummary& summary);
/// CSV with one row per run: run, then every summarised metric.
std::string monteCarloRunsCsv(const std::vector<Metrics>& runs);

}  // namespace agtrack
