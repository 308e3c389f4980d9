#include "run_plots_panels.hpp"

#include <cmath>

#include "agtrack/plot/color.hpp"

namespace agtrack::run_plots {
namespace {

constexpr Color kTargetColor{20, 20, 20};
constexpr Color kBoundColor{110, 110, 110};
constexpr Color kFallbackColor = colors::kRed;
constexpr double kTwoPi = 6.283185307179586;

std::vector<double> scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out(v);
  for (double& x : out) x *= factor;
  return out;
}

std::vector<double> zeros(size_t n) { return std::vector<double>(n, 0.0); }

// The start marker of a path; an empty table has none (NaN is skipped when drawn).
std::vector<double> first(const std::vector<double>& v) {
  return {v.empty() ? std::nan("") : v.front()};
}

// A rawlog records odometry velocities, not the commands: say which one a curve is.
const char* sourceOf(const RunTable& run) { return run.has("v_cmd") ? " applied" : " (odometry)"; }

}  // namespace

bool solverRan(const RunTable& run) { return anyNonZero(run, {"solve_time_s", "iterations"}); }

bool anySolverRan(const Runs& runs) {
  for (const auto& run : runs) {
    if (solverRan(run)) return true;
  }
  return false;
}

void timeVsTarget(Axes& axes, const Runs& runs, const std::string& value, const std::string& target,
                  const std::string& title) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", value})) continue;
    axes.addLine(runs[i].col("t"), runs[i].col(value), runStyle(i, i),
                 runs.size() == 1 ? value + " (AMR)" : runName(runs, i));
  }
  sharedLine(axes, runs, "t", target, target + " (target)");
  timeAxes(axes, title, value, "m");
}

void timeSeries(Axes& axes, const Runs& runs, const std::string& name, const std::string& title,
                const std::string& y_label, const std::string& unit, double scale,
                bool (*include)(const RunTable&)) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", name}) || (include && !include(runs[i]))) continue;
    axes.addLine(runs[i].col("t"), scaled(runs[i].col(name), scale), runStyle(i, i),
                 runs.size() == 1 ? "" : runName(runs, i));
  }
  timeAxes(axes, title, y_label, unit);
}

void timeSeriesMulti(Axes& axes, const Runs& runs, const std::vector<std::string>& names,
                     const std::vector<std::string>& targets, const std::string& title,
                     const std::string& y_label, const std::string& unit) {
  const size_t n = runs.size();
  for (size_t j = 0; j < names.size(); ++j) {
    for (size_t i = 0; i < n; ++i) {
      if (!hasAll(runs[i], {"t", names[j]})) continue;
      axes.addLine(runs[i].col("t"), runs[i].col(names[j]), runStyle(i, j * n + i),
                   entry(runs, i, names[j]));
    }
  }
  // One legend entry for all targets: they share the black dashed style.
  std::string target_label;
  for (const auto& target : targets) target_label += (target_label.empty() ? "" : ", ") + target;
  for (size_t j = 0; j < targets.size(); ++j) {
    sharedLine(axes, runs, "t", targets[j], j == 0 ? target_label + " (target)" : "");
  }
  timeAxes(axes, title, y_label, unit);
}

void positionErrorLog(Axes& axes, const Runs& runs) {
  steadyStateWindow(axes, runs);
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", "e_pos"})) continue;
    const double rms = steadyStateRms(runs[i], "e_pos");
    const std::string rms_text =
        std::isfinite(rms) ? "steady-state RMS " + fmt(rms * 1e3) + " mm" : std::string();
    std::string label = runs.size() == 1 ? "|p - p_r|" : runName(runs, i);
    if (!rms_text.empty()) label += runs.size() == 1 ? ", " + rms_text : " (" + rms_text + ")";
    axes.addLine(runs[i].col("t"), scaled(runs[i].col("e_pos"), 1e3), runStyle(i, i), label);
  }
  axes.setYScale(AxisScale::kLog);
  timeAxes(axes, "Position error |p - p_r| (log scale)", "|p - p_r|", "mm");
}

void headingError(Axes& axes, const Runs& runs) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", "e_theta"})) continue;
    axes.addWrappedLine(runs[i].col("t"), runs[i].col("e_theta"), kTwoPi, runStyle(i, i),
                        runs.size() == 1 ? "" : runName(runs, i));
  }
  timeAxes(axes, "Heading error theta - theta_r", "e_theta", "rad");
}

void topView(Axes& axes, const Runs& runs) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"x", "y"})) continue;
    axes.addLine(runs[i].col("x"), runs[i].col("y"), runStyle(i, i),
                 runs.size() == 1 ? "AMR" : runName(runs, i));
  }
  sharedLine(axes, runs, "x_r", "y_r", "target (UAV ground projection)");
  // Markers after the lines so they stay visible and the legend lists the paths first.
  bool first_start = true;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"x", "y"})) continue;
    axes.addScatter(first(runs[i].col("x")), first(runs[i].col("y")),
                    {paletteColor(i), 9.0, MarkerShape::kCircle}, first_start ? "AMR start" : "");
    first_start = false;
  }
  for (const auto& run : runs) {
    if (!hasAll(run, {"x_r", "y_r"})) continue;
    axes.addScatter(first(run.col("x_r")), first(run.col("y_r")),
                    {kTargetColor, 9.0, MarkerShape::kSquare}, "target start");
    break;
  }
  axes.setTitle("Top view: AMR path and target path");
  axes.setXLabel("x", "m");
  axes.setYLabel("y", "m");
  axes.setEqualAspect(true);
}

void flight3d(Axes& axes, const Runs& runs) {
  axes.set3dView(View3d{});
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"x", "y"})) continue;
    const auto &x = runs[i].col("x"), &y = runs[i].col("y");
    axes.addLine3d(x, y, zeros(x.size()), runStyle(i, i),
                   runs.size() == 1 ? "AMR (ground)" : runName(runs, i));
  }
  for (const auto& run : runs) {
    if (!hasAll(run, {"x_r", "y_r", "z_uav"})) continue;
    const auto &x = run.col("x_r"), &y = run.col("y_r"), &z = run.col("z_uav");
    axes.addLine3d(x, y, zeros(x.size()), {kBoundColor, 1.2, true}, "UAV ground projection");
    axes.addLine3d(x, y, z, {kTargetColor, 2.0, false}, "UAV flight");
    axes.addScatter3d(first(x), first(y), first(z), {kTargetColor, 9.0, MarkerShape::kSquare},
                      "UAV start");
    break;
  }
  axes.setTitle("3-D view: UAV flight above the AMR ground path");
}

void command(Axes& axes, const Runs& runs, bool linear) {
  const std::string name = linear ? "v" : "w", ff = linear ? "u_d_v" : "u_d_w";
  const std::string unit = linear ? "m/s" : "rad/s";
  const size_t n = runs.size();
  std::vector<double> bounds_drawn;
  for (size_t i = 0; i < n; ++i) {
    const double bound = linear ? runs[i].v_max : runs[i].w_max;
    if (!std::isfinite(bound) || !runs[i].has(name)) continue;
    bool seen = false;
    for (const double b : bounds_drawn) seen = seen || b == bound;
    if (seen) continue;
    const std::string label =
        std::string("bound +/-") + (linear ? "v_max = " : "w_max = ") + fmt(bound) + " " + unit;
    axes.addHLine(bound, {kBoundColor, 1.5, true}, label);
    axes.addHLine(-bound, {kBoundColor, 1.5, true});
    bounds_drawn.push_back(bound);
  }
  for (size_t i = 0; i < n; ++i) {
    if (hasAll(runs[i], {"t", name})) {
      axes.addLine(runs[i].col("t"), runs[i].col(name), runStyle(i, i),
                   entry(runs, i, name + sourceOf(runs[i])));
    }
    // Without the observer u_d is identically zero: a trace of it would only add clutter.
    if (hasAll(runs[i], {"t", ff}) && observerRan(runs[i])) {
      axes.addLine(runs[i].col("t"), runs[i].col(ff), runStyle(i, n + i, 1.5),
                   entry(runs, i, ff + " feed-forward"));
    }
  }
  timeAxes(axes, (linear ? "Linear velocity v" : "Angular velocity w"), name, unit);
}

void odometryDrift(Axes& axes, const Runs& runs) {
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunTable& run = runs[i];
    if (!hasAll(run, {"t", "x", "y", "x_odo", "y_odo"})) continue;
    const auto &x = run.col("x"), &y = run.col("y");
    const auto &x_odo = run.col("x_odo"), &y_odo = run.col("y_odo");
    std::vector<double> drift(run.rows());
    for (size_t k = 0; k < drift.size(); ++k)
      drift[k] = std::hypot(x_odo[k] - x[k], y_odo[k] - y[k]);
    axes.addLine(run.col("t"), drift, runStyle(i, i), runs.size() == 1 ? "" : runName(runs, i));
  }
  timeAxes(axes, "Odometry drift |p_odo - p|", "drift", "m");
}

void solveTime(Axes& axes, const Runs& runs) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", "fallback"})) continue;
    const auto &t = runs[i].col("t"), &fallback = runs[i].col("fallback");
    std::vector<double> events;
    for (size_t k = 0; k < t.size(); ++k) {
      if (fallback[k] != 0.0 && std::isfinite(fallback[k])) events.push_back(t[k]);
    }
    if (events.empty()) continue;
    const Color c = i == 0 ? kFallbackColor : paletteColor(i);
    axes.addVLines(events, {c, 1.0, false},
                   entry(runs, i, "fallback (" + std::to_string(events.size()) + " steps)"));
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", "solve_time_s"}) || !solverRan(runs[i])) continue;
    axes.addLine(runs[i].col("t"), scaled(runs[i].col("solve_time_s"), 1e3), runStyle(i, i, 1.5),
                 entry(runs, i, "solve time"));
  }
  for (const auto& run : runs) {
    if (!hasAll(run, {"t", "solve_time_s"}) || run.rows() < 2) continue;
    const double period_ms = (run.col("t")[1] - run.col("t")[0]) * 1e3;
    if (std::isfinite(period_ms) && period_ms > 0.0) {
      axes.addHLine(period_ms, {kBoundColor, 1.5, true},
                    "control period T = " + fmt(period_ms) + " ms");
    }
    break;
  }
  timeAxes(axes, "MPC solve time per step", "solve time", "ms");
}

}  // namespace agtrack::run_plots
