#pragma once
// The report of an experiment (private to the CLI): one writer for the unsharded commands and for
// `agtrack merge`, so the two cannot drift apart.

#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/metrics/metrics.hpp"
#include "agtrack/sim/experiment.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack::cli {

/// Each run's own outputs (run.csv, metrics.json, config.ini; plots/ only with
/// output.variant_plots = true) in dir/<label>/.
void writeRunFolders(const std::string& dir, const std::vector<std::string>& labels,
                     const std::vector<Config>& configs, const std::vector<RunOutcome>& outcomes);

/// Writes the tables and plots of `e` into `dir` from every run's metrics (in run order):
/// comparison.md/.csv and overlay plots of the run folders dir/<variant>/ (compare), sweep.md/.csv
/// and pareto.png (sweep), montecarlo.md/.csv and montecarlo_runs.csv (montecarlo). Returns the
/// Markdown table followed by the one-line summary the command prints.
std::string writeReport(const std::string& dir, const Experiment& e,
                        const std::vector<Metrics>& metrics);

}  // namespace agtrack::cli
