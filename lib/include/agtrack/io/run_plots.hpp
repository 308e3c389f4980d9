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

/// Legend name of a run label: controller variant names (lib/src/sim/variants.cpp) read as the
/// method: mpc_do -> "MPC + DO", mpc -> "MPC", polar_mpc_do -> "polar MPC + DO", kanayama ->
/// "Kanayama". Any other label is returned as given.
std::string runDisplayName(const std::string& label);

/// The figures writeRunPlots saves, in the same order and with the same skipping rules, for
/// callers that render them elsewhere or inspect them. Throws std::invalid_argument for no runs.
std::vector<RunPlot> buildRunPlots(const std::vector<RunTable>& runs);

/// Writes the PNGs into `out_dir` (created if missing) and returns their paths in this order:
/// x_over_time, y_over_time, tracking_errors, top_view, flight_3d, commands, disturbance,
/// frequencies, slack, solver, overview (doc/plots.md). A plot is skipped when no run has its
/// columns (a rawlog holds no solver data) and frequencies.png unless some run's observer
/// estimates its frequencies; a run that lacks them is left out of that plot only. Runs are
/// told apart by palette colour (the first solid, the others dashed) and their runDisplayName
/// in the legend. Throws
/// std::invalid_argument for no runs, std::runtime_error naming the file it cannot write.
std::vector<std::string> writeRunPlots(const std::vector<RunTable>& runs,
                                       const std::string& out_dir);

}  // namespace agtrack
