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
  RunTable no_do;        ///< the same without the observer, from its run.csv and config.ini
  Metrics metrics;       ///< of `csv`
};

inline const Tables& tables() {
  static const test::ScratchDir kScratch("agtrack_run_plots_test_");
  static const Tables kTables = [] {
    Tables t;
    for (const bool observer : {true, false}) {
      Config c = Config::embeddedDefault();
      c.set("simulation.duration_s=3");
      c.set("metrics.steady_state_start_s=1");
      c.set(std::string("observer.enabled=") + (observer ? "true" : "false"));
      const RunOutcome run = runScenario(c);
      const auto dir = kScratch.fresh(observer ? "with_do" : "without_do");
      writeRunOutputs(dir.string(), run.records, run.metrics, c.effectiveIni(), observer);
      if (observer) {
        t.csv = readRun((dir / "run.csv").string());
        t.rawlog = readRun((dir / "run.rawlog").string());
        t.metrics = run.metrics;
      } else {
        t.no_do = readRun((dir / "run.csv").string());
      }
    }
    return t;
  }();
  return kTables;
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
