#include "experiment_report.hpp"

#include <filesystem>

#include "agtrack/io/run_output.hpp"
#include "agtrack/io/run_plots.hpp"
#include "agtrack/io/run_table.hpp"
#include "agtrack/sim/monte_carlo.hpp"
#include "agtrack/sim/sweep.hpp"
#include "agtrack/sim/variants.hpp"
#include "io/option_bindings.hpp"
#include "pareto_plot.hpp"

namespace agtrack::cli {

namespace fs = std::filesystem;

namespace {

std::string path(const std::string& dir, const char* name) {
  return (fs::path(dir) / name).string();
}

// The overlay plots come from the run folders on disk, not from records in memory, so a merge
// (which has only the folders) draws exactly what the unsharded command draws.
std::string compareReport(const std::string& dir, const Experiment& e,
                          const std::vector<Metrics>& metrics) {
  std::vector<RunTable> tables;
  for (const auto& name : e.variants) tables.push_back(readRun((fs::path(dir) / name).string()));
  writeRunPlots(tables, path(dir, "plots"));
  const std::string md = comparisonMarkdown(e.variants, metrics);
  writeFileAtomically(path(dir, "comparison.csv"), comparisonCsv(e.variants, metrics));
  writeFileAtomically(path(dir, "comparison.md"), md);
  return md + "agtrack: comparison of " + std::to_string(e.variants.size()) +
         " variants written to " + dir + "\n";
}

std::string sweepReport(const std::string& dir, const Experiment& e,
                        const std::vector<Metrics>& metrics) {
  const auto assignments = gridAssignments(e.axes);
  const std::string md = sweepMarkdown(e.axes, assignments, metrics);
  writeFileAtomically(path(dir, "sweep.csv"), sweepCsv(e.axes, assignments, metrics));
  writeParetoPlot(path(dir, "pareto.png"), metrics, sweepParetoFront(metrics));
  writeFileAtomically(path(dir, "sweep.md"), md);
  return md + "agtrack: sweep of " + std::to_string(assignments.size()) +
         " configurations written to " + dir + "\n";
}

std::string monteCarloReport(const std::string& dir, const std::vector<Metrics>& metrics) {
  const MonteCarloSummary summary = summarize(metrics);
  const std::string md = monteCarloMarkdown(summary);
  writeFileAtomically(path(dir, "montecarlo_runs.csv"), monteCarloRunsCsv(metrics));
  writeFileAtomically(path(dir, "montecarlo.csv"), monteCarloCsv(summary));
  writeFileAtomically(path(dir, "montecarlo.md"), md);
  return md + "agtrack: " + std::to_string(metrics.size()) + " Monte Carlo runs written to " + dir +
         "\n";
}

}  // namespace

void writeRunFolders(const std::string& dir, const std::vector<std::string>& labels,
                     const std::vector<Config>& configs, const std::vector<RunOutcome>& outcomes) {
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    writeRunOutputs((fs::path(dir) / labels[i]).string(), outcomes[i].records, outcomes[i].metrics,
                    configs[i].effectiveIni(), false, outputOptions(configs[i]).variant_plots);
  }
}

std::string writeReport(const std::string& dir, const Experiment& e,
                        const std::vector<Metrics>& metrics) {
  switch (e.kind) {
    case ExperimentKind::kCompare:
      return compareReport(dir, e, metrics);
    case ExperimentKind::kSweep:
      return sweepReport(dir, e, metrics);
    case ExperimentKind::kMonteCarlo:
      return monteCarloReport(dir, metrics);
  }
  return "";
}

}  // namespace agtrack::cli
