#include "agtrack/sim/batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace agtrack {

namespace {

// Shared by the workers: the next index to claim, the results and the failures, each failure
// stored at its run's index so the one reported does not depend on timing.
struct BatchState {
  BatchState(const std::vector<Config>& c, const std::function<void(int, int)>& p, bool keep)
      : configs(c), progress(p), keep_records(keep), outcomes(c.size()), errors(c.size()) {}
  const std::vector<Config>& configs;
  const std::function<void(int, int)>& progress;
  const bool keep_records;
  std::vector<RunOutcome> outcomes;
  std::vector<std::exception_ptr> errors;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex progress_mutex;
  int done = 0;  // guarded by progress_mutex
};

void reportDone(BatchState& s) {
  std::lock_guard<std::mutex> lock(s.progress_mutex);
  ++s.done;
  if (s.progress) s.progress(s.done, static_cast<int>(s.configs.size()));
}

void work(BatchState& s) {
  // Indices are claimed in increasing order, so when run j fails every run below j has already
  // been claimed and finishes: stopping early still reports the lowest failing index.
  while (!s.failed.load()) {
    const std::size_t i = s.next.fetch_add(1);
    if (i >= s.configs.size()) return;
    try {
      // Without records the run streams to nowhere: its memory stays that of one step.
      s.outcomes[i] = s.keep_records ? runScenario(s.configs[i])
                                     : runScenario(s.configs[i], {}, {}, [](const StepRecord&) {});
      reportDone(s);
    } catch (...) {
      s.errors[i] = std::current_exception();
      s.failed.store(true);
    }
  }
}

std::string runName(std::size_t i, std::size_t n, const std::vector<std::string>& labels) {
  std::string name = "run " + std::to_string(i + 1) + "/" + std::to_string(n);
  if (!labels.empty()) name += " (" + labels[i] + ")";
  return name;
}

[[noreturn]] void rethrowNamed(const std::exception_ptr& error, const std::string& name) {
  try {
    std::rethrow_exception(error);
  } catch (const ConfigError& e) {
    throw ConfigError(name + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(name + ": " + e.what());
  } catch (...) {
    throw std::runtime_error(name + ": unknown exception");
  }
}

std::vector<RunOutcome> runAll(const std::vector<Config>& configs, int threads,
                               const std::function<void(int, int)>& progress,
                               const std::vector<std::string>& labels, bool keep_records) {
  if (!labels.empty() && labels.size() != configs.size()) {
    throw std::invalid_argument("runBatch: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(configs.size()) + " configs");
  }
  BatchState state(configs, progress, keep_records);
  const int n_threads = batchThreadCount(threads, static_cast<int>(configs.size()));
  if (n_threads == 1) {
    work(state);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(n_threads));
    for (int t = 0; t < n_threads; ++t) pool.emplace_back(work, std::ref(state));
    for (auto& th : pool) th.join();
  }
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (state.errors[i]) rethrowNamed(state.errors[i], runName(i, configs.size(), labels));
  }
  return std::move(state.outcomes);
}

}  // namespace

int batchThreadCount(int threads, int runs) {
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, std::min(threads, runs));
}

std::vector<RunOutcome> runBatch(const std::vector<Config>& configs, int threads,
                                 const std::function<void(int, int)>& progress,
                                 const std::vector<std::string>& labels) {
  return runAll(configs, threads, progress, labels, true);
}

std::vector<Metrics> runBatchMetrics(const std::vector<Config>& configs, int threads,
                                     const std::function<void(int, int)>& progress,
                                     const std::vector<std::string>& labels) {
  return metricsOf(runAll(configs, threads, progress, labels, false));
}

std::vector<Metrics> metricsOf(const std::vector<RunOutcome>& outcomes) {
  std::vector<Metrics> metrics;
  metrics.reserve(outcomes.size());
  for (const auto& o : outcomes) metrics.push_back(o.metrics);
  return metrics;
}

}  // namespace agtrack
