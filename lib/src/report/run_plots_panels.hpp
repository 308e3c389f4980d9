#pragma once
// Private: the panels of the run plots, shared by the single figures and the overview sheet,
// and the conventions they share (run names, styles, the steady-state window).

#include <initializer_list>
#include <string>
#include <vector>

#include "agtrack/io/run_table.hpp"
#include "agtrack/plot/axes.hpp"

namespace agtrack::run_plots {

using Runs = std::vector<RunTable>;

// --- conventions (run_plots_common.cpp) ---

/// True when `run` has every one of `names`; anyHas: at least one run has them all.
bool hasAll(const RunTable& run, const std::vector<std::string>& names);
bool anyHas(const Runs& runs, const std::vector<std::string>& names);
/// Legend name of run i: runDisplayName of its label, "run <i+1>" without one.
std::string runName(const Runs& runs, size_t i);
/// "what" for a single run, "what (name)" when runs are overlaid.
std::string entry(const Runs& runs, size_t i, const std::string& what);
/// Run i in palette colour `color_index`; the first run solid, the others dashed.
LineStyle runStyle(size_t run, size_t color_index, double width = 2.0);
/// True when one of the columns `names` that `run` has holds a finite value other than zero.
bool anyNonZero(const RunTable& run, std::initializer_list<const char*> names);
/// True when the disturbance observer ran: [observer] enabled of the config when known, else
/// its state columns or a non-zero estimate in the table.
bool observerRan(const RunTable& run);
/// A quantity all runs share (the target, the true disturbance) drawn once in black dashes from
/// the first run that has it, and again thin in the colour of a run whose copy differs.
void sharedLine(Axes& axes, const Runs& runs, const std::string& x_name, const std::string& name,
                const std::string& label);
/// Title, "time t [s]" and the y label with its unit.
void timeAxes(Axes& axes, const std::string& title, const std::string& y_label,
              const std::string& unit);
/// Shades t >= [metrics] steady_state_start_s up to the end of the data, when known.
void steadyStateWindow(Axes& axes, const Runs& runs);
/// RMS of `name` over the steady-state window of `run` (t >= start), NaN when unknown.
double steadyStateRms(const RunTable& run, const std::string& name);
/// "%.3g" of a value, for labels.
std::string fmt(double value);

// --- tracking, commands, solver (run_plots_panels.cpp) ---

/// `value` of the AMR (run colours) against `target` (black dashed) over time, e.g. x and x_r.
void timeVsTarget(Axes& axes, const Runs& runs, const std::string& value, const std::string& target,
                  const std::string& title);
/// One column per run over time; `scale` converts the stored unit to the shown one; `include`,
/// when given, leaves out the runs it rejects.
void timeSeries(Axes& axes, const Runs& runs, const std::string& name, const std::string& title,
                const std::string& y_label, const std::string& unit, double scale = 1.0,
                bool (*include)(const RunTable&) = nullptr);
/// Several columns of the same unit of each run in one panel: colours per run and column.
void timeSeriesMulti(Axes& axes, const Runs& runs, const std::vector<std::string>& names,
                     const std::vector<std::string>& targets, const std::string& title,
                     const std::string& y_label, const std::string& unit);
/// |p - p_r| in mm on a log axis with the steady-state window and each run's RMS in it.
void positionErrorLog(Axes& axes, const Runs& runs);
/// e_theta in rad, drawn without lines at its +-pi wraps.
void headingError(Axes& axes, const Runs& runs);
/// y over x with start markers, equal aspect (paper fig. 8).
void topView(Axes& axes, const Runs& runs);
/// UAV flight (x_r, y_r, z_uav) above the AMR ground paths (paper fig. 9).
void flight3d(Axes& axes, const Runs& runs);
/// Applied command v (linear) or w, its feed-forward part u_d (runs with the observer) and
/// the bound +-limit of each run.
void command(Axes& axes, const Runs& runs, bool linear);
/// Distance between the dead-reckoned and the true AMR position over time.
void odometryDrift(Axes& axes, const Runs& runs);
/// True when a solver ran: some solve time or iteration count is not zero (a Kanayama run
/// records zeros); anySolverRan: in some run.
bool solverRan(const RunTable& run);
bool anySolverRan(const Runs& runs);
/// MPC solve time in ms against the control period, with fallback events; runs without a
/// solver are left out.
void solveTime(Axes& axes, const Runs& runs);

// --- observer (run_plots_observer.cpp) ---

/// True channel disturbance dist_v (linear) or dist_w against the observer's estimate.
void disturbance(Axes& axes, const Runs& runs, bool linear);
/// |dist - dist_hat| of a channel on a log axis, with the steady-state window.
void disturbanceError(Axes& axes, const Runs& runs, bool linear);
/// True when the observer ran in some run (observerRan).
bool anyObserverRan(const Runs& runs);
/// True when some run has a channel disturbance that is not zero throughout, or an observer.
bool anyDisturbance(const Runs& runs);
/// True when some run's estimated frequencies move (observer.adapt_frequency).
bool anyAdaptsFrequency(const Runs& runs);
/// The estimated common frequency scale s_hat against the plant's, where that is known.
void frequencyScale(Axes& axes, const Runs& runs);
/// The estimated frequency omega_hat_i of every harmonic block on a log axis.
void blockFrequencies(Axes& axes, const Runs& runs);

}  // namespace agtrack::run_plots
