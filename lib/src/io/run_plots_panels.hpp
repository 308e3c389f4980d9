#pragma once
// Private: the panels of the run plots, shared by the single figures and the overview sheet.

#include <string>
#include <vector>

#include "agtrack/io/run_table.hpp"
#include "agtrack/plot/axes.hpp"

namespace agtrack::run_plots {

using Runs = std::vector<RunTable>;

/// True when at least one run has every one of `names`.
bool anyHas(const Runs& runs, const std::vector<std::string>& names);

/// `value` of the AMR (run colours) against `target` (black dashed) over time, e.g. x and x_r.
void timeVsTarget(Axes& axes, const Runs& runs, const std::string& value, const std::string& target,
                  const std::string& title);
/// One column per run over time; `scale` converts the stored unit to the shown one.
void timeSeries(Axes& axes, const Runs& runs, const std::string& name, const std::string& title,
                const std::string& y_label, const std::string& unit, double scale = 1.0);
/// Several columns of each run in one panel (x and y, or v and w): colours per run and column.
void timeSeriesMulti(Axes& axes, const Runs& runs, const std::vector<std::string>& names,
                     const std::vector<std::string>& targets, const std::string& title,
                     const std::string& y_label);
/// y over x with start markers, equal aspect (paper fig. 8).
void topView(Axes& axes, const Runs& runs);
/// UAV flight (x_r, y_r, z_uav) above the AMR ground paths (paper fig. 9).
void flight3d(Axes& axes, const Runs& runs);
/// Applied command with its feed-forward part u_d and the bound +-limit of each run.
void command(Axes& axes, const Runs& runs, const std::string& name, const std::string& ff,
             bool v_bound, const std::string& unit);
/// True disturbance d against the observer estimate d_hat.
void disturbance(Axes& axes, const Runs& runs);
/// d - d_hat per run.
void disturbanceError(Axes& axes, const Runs& runs);
/// Distance between the dead-reckoned and the true AMR position over time.
void odometryDrift(Axes& axes, const Runs& runs);
/// MPC solve time in ms against the control period, with fallback events.
void solveTime(Axes& axes, const Runs& runs);

}  // namespace agtrack::run_plots
