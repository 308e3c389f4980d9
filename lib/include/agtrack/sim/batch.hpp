#pragma once
// Many independent scenario runs on a small thread pool (compare, sweep, Monte Carlo).

#include <functional>
#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {

/// The most runs of one experiment (compare, sweep or Monte Carlo): about two CPU days of 60 s
/// runs, and a bound on the memory of the run list.
inline constexpr int kMaxBatchRuns = 100000;

/// Runs runScenario(configs[i]) for every i on `threads` worker threads (<= 0: one per hardware
/// thread) and returns the outcomes in the order of `configs`. Every run builds its own
/// components from its own Config, so the outcomes do not depend on the thread count or on the
/// order in which the runs finish.
///
/// Runs share the cores, so measured solve times (solve_time_*) of a parallel batch are
/// inflated by contention; compare timings with threads = 1.
///
/// `progress` (may be empty) is called once per finished run with (finished runs, total), from a
/// worker thread but never concurrently, with `done` strictly increasing.
///
/// When runs fail, the remaining unstarted runs are skipped, every thread is joined and the
/// failure of the lowest index is rethrown with "run i/n (label): " in front of its message; a
/// ConfigError stays a ConfigError, other std::invalid_argument stay std::invalid_argument,
/// anything else becomes std::runtime_error. `labels` (empty, or one per config) names the runs.
std::vector<RunOutcome> runBatch(const std::vector<Config>& configs, int threads,
                                 const std::function<void(int done, int total)>& progress = {},
                                 const std::vector<std::string>& labels = {});

/// runBatch keeping only each run's metrics: every run's step records are dropped as soon as it
/// finishes, so a batch of thousands of runs needs memory for its metrics only.
std::vector<Metrics> runBatchMetrics(const std::vector<Config>& configs, int threads,
                                     const std::function<void(int done, int total)>& progress = {},
                                     const std::vector<std::string>& labels = {});

/// The metrics of each outcome, in order.
std::vector<Metrics> metricsOf(const std::vector<RunOutcome>& outcomes);

/// The worker count runBatch uses for `threads` and `runs` (at least 1, at most `runs`).
int batchThreadCount(int threads, int runs);

}  // namespace agtrack
