#pragma once
// Short simulated runs written by the real writer and read back once per test process, shared
// by the run-plot tests.

#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/io/run_output.hpp"
#include "agtrack/io/run_plots.hpp"
#include "agtrack/io/run_table.hpp"
#include "agtrack/sim/scenario.hpp"
#include "test_util.hpp"

namespace agtrack::run_plots_test {

struct Tables {
  RunTable csv, rawlog;  ///< default scenario (MPC + DO), 3 s, steady state from 1 s
  Metrics metrics;       ///< of `csv`
};

/// The default scenario shortened to 3 s, steady state from 1 s, written into `folder` and read
/// back from its run.csv and (when written) run.rawlog.
inline RunTable writtenRun(const std::string& folder, bool observer, RunTable* rawlog = nullptr,
                           Metrics* metrics = nullptr) {
  static const test::ScratchDir kScratch("agtrack_run_plots_test_");
  Config c = Config::embeddedDefault();
  c.set("simulation.duration_s=3");
  c.set("metrics.steady_state_start_s=1");
  c.set(std::string("observer.enabled=") + (observer ? "true" : "false"));
  const RunOutcome run = runScenario(c);
  const auto dir = kScratch.fresh(folder);
  writeRunOutputs(dir.string(), run.records, run.metrics, c.effectiveIni(), rawlog != nullptr);
  if (rawlog) *rawlog = readRun((dir / "run.rawlog").string());
  if (metrics) *metrics = run.metrics;
  return readRun((dir / "run.csv").string());
}

/// With the observer (folder with_do), once per test process.
inline const Tables& tables() {
  static const Tables kTables = [] {
    Tables t;
    t.csv = writtenRun("with_do", true, &t.rawlog, &t.metrics);
    return t;
  }();
  return kTables;
}

/// The same run without the observer (folder without_do), once per test process.
inline const RunTable& noObserverRun() {
  static const RunTable kRun = writtenRun("without_do", false);
  return kRun;
}

inline const Figure& plotNamed(const std::vector<RunPlot>& plots, const std::string& file) {
  for (const auto& p : plots) {
    if (p.file == file) return p.figure;
  }
  throw std::runtime_error("no plot " + file);
}

inline bool hasPlot(const std::vector<RunPlot>& plots, const std::string& file) {
  for (const auto& p : plots) {
    if (p.file == file) return true;
  }
  return false;
}

/// `table` with column `name` changed by `edit`.
template <typename Edit>
RunTable withColumn(RunTable table, const std::string& name, Edit edit) {
  for (size_t c = 0; c < table.columns.size(); ++c) {
    if (table.columns[c] == name) edit(table.data[c]);
  }
  return table;
}

/// Labels of the series of `axes`, in order.
inline std::vector<std::string> labels(const Axes& axes) {
  std::vector<std::string> out;
  for (const auto& s : axes.series()) out.push_back(s.label);
  return out;
}

}  // namespace agtrack::run_plots_test
