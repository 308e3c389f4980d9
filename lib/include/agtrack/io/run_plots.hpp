#pragma once
// The standard figures of a run (paper figs. 5-9 and the diagnostics behind them), drawn for
// one run or several overlaid (e.g. with and without the disturbance observer).

#include <string>
#include <vector>

#include "agtrack/io/run_table.hpp"
#include "agtrack/plot/figure.hpp"

namespace agtrack {

/// One figure of the run plots and the file name it is saved under.
struct RunPlot {
  std::string file;  ///< e.g. "top_view.png"
  Figure figure;
};

/// The figures writeRunPlots saves, in the same order and with the same skipping rules, for
/// callers that render them elsewhere or inspect them. Throws std::invalid_argument for no runs.
std::vector<RunPlot> buildRunPlots(const std::vector<RunTable>& runs);

/// Writes the PNGs into `out_dir` (created if missing) and returns their paths in this order:
/// x_over_time, y_over_time, tracking_errors, top_view, flight_3d, commands, disturbance, slack,
/// solver, overview. A plot is skipped when no run has its columns (a rawlog holds no solver
/// data); a run that lacks them is left out of that plot only. Runs are told apart by palette
/// colour (the first solid, the others dashed) and their labels in the legend. Throws
/// std::invalid_argument for no runs, std::runtime_error naming the file it cannot write.
std::vector<std::string> writeRunPlots(const std::vector<RunTable>& runs,
                                       const std::string& out_dir);

}  // namespace agtrack
