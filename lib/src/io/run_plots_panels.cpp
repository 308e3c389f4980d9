#include "run_plots_panels.hpp"

#include <cmath>
#include <cstdio>

#include "agtrack/plot/color.hpp"

namespace agtrack::run_plots {
namespace {

constexpr Color kTargetColor{20, 20, 20};
constexpr Color kBoundColor{110, 110, 110};
constexpr Color kFallbackColor = colors::kRed;

std::string fmt(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

bool hasAll(const RunTable& run, const std::vector<std::string>& names) {
  for (const auto& n : names) {
    if (!run.has(n)) return false;
  }
  return true;
}

std::string runName(const Runs& runs, size_t i) {
  return runs[i].label.empty() ? "run " + std::to_string(i + 1) : runs[i].label;
}

// "what" for a single run, "what (label)" when runs are overlaid.
std::string entry(const Runs& runs, size_t i, const std::string& what) {
  return runs.size() == 1 ? what : what + " (" + runName(runs, i) + ")";
}

// Runs differ by colour; the first is solid so that it reads as the baseline when overlaid.
LineStyle runStyle(size_t run, size_t color_index, double width = 2.0) {
  LineStyle s;
  s.color = paletteColor(color_index);
  s.width = width;
  s.dashed = run > 0;
  return s;
}

LineStyle targetStyle() { return {kTargetColor, 1.6, true}; }

std::vector<double> scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out(v);
  for (double& x : out) x *= factor;
  return out;
}

bool sameValues(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const bool both_nan = std::isnan(a[i]) && std::isnan(b[i]);
    if (!both_nan && !(std::abs(a[i] - b[i]) <= 1e-9 * (1.0 + std::abs(a[i])))) return false;
  }
  return true;
}

// A quantity every run shares (the target, the true disturbance) is drawn once, from the first
// run that has it; a run whose copy differs gets its own thin line in its colour.
void sharedLine(Axes& axes, const Runs& runs, const std::string& x_name, const std::string& name,
                const std::string& label) {
  const RunTable* base = nullptr;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {x_name, name})) continue;
    if (!base) {
      base = &runs[i];
      axes.addLine(runs[i].col(x_name), runs[i].col(name), targetStyle(), label);
    } else if (!sameValues(base->col(name), runs[i].col(name)) ||
               !sameValues(base->col(x_name), runs[i].col(x_name))) {
      axes.addLine(runs[i].col(x_name), runs[i].col(name), {paletteColor(i), 1.2, true},
                   (label.empty() ? name : label) + " (" + runName(runs, i) + ")");
    }
  }
}

void timeAxes(Axes& axes, const std::string& title, const std::string& y_label,
              const std::string& unit) {
  axes.setTitle(title);
  axes.setXLabel("time t", "s");
  axes.setYLabel(y_label, unit);
}

std::vector<double> zeros(size_t n) { return std::vector<double>(n, 0.0); }

// The start marker of a path; an empty table has none (NaN is skipped when drawn).
std::vector<double> first(const std::vector<double>& v) {
  return {v.empty() ? std::nan("") : v.front()};
}

// A rawlog records odometry velocities, not the commands: say which one a curve is.
const char* sourceOf(const RunTable& run) { return run.has("v_cmd") ? " applied" : " (odometry)"; }

}  // namespace

bool anyHas(const Runs& runs, const std::vector<std::string>& names) {
  for (const auto& run : runs) {
    if (hasAll(run, names)) return true;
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
                const std::string& y_label, const std::string& unit, double scale) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", name})) continue;
    axes.addLine(runs[i].col("t"), scaled(runs[i].col(name), scale), runStyle(i, i),
                 runs.size() == 1 ? "" : runName(runs, i));
  }
  timeAxes(axes, title, y_label, unit);
}

void timeSeriesMulti(Axes& axes, const Runs& runs, const std::vector<std::string>& names,
                     const std::vector<std::string>& targets, const std::string& title,
                     const std::string& y_label) {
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
  timeAxes(axes, title, y_label, "");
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

void command(Axes& axes, const Runs& runs, const std::string& name, const std::string& ff,
             bool v_bound, const std::string& unit) {
  const size_t n = runs.size();
  std::vector<double> bounds_drawn;
  for (size_t i = 0; i < n; ++i) {
    const double bound = v_bound ? runs[i].v_max : runs[i].w_max;
    if (!std::isfinite(bound) || !runs[i].has(name)) continue;
    bool seen = false;
    for (const double b : bounds_drawn) seen = seen || b == bound;
    if (seen) continue;
    const std::string label =
        std::string("bound +/-") + (v_bound ? "v_max = " : "w_max = ") + fmt(bound) + " " + unit;
    axes.addHLine(bound, {kBoundColor, 1.5, true}, label);
    axes.addHLine(-bound, {kBoundColor, 1.5, true});
    bounds_drawn.push_back(bound);
  }
  for (size_t i = 0; i < n; ++i) {
    if (hasAll(runs[i], {"t", name})) {
      axes.addLine(runs[i].col("t"), runs[i].col(name), runStyle(i, i),
                   entry(runs, i, name + sourceOf(runs[i])));
    }
    if (hasAll(runs[i], {"t", ff})) {
      axes.addLine(runs[i].col("t"), runs[i].col(ff), runStyle(i, n + i, 1.5),
                   entry(runs, i, ff + " feed-forward"));
    }
  }
  timeAxes(axes, (v_bound ? "Linear velocity v" : "Angular velocity w"), name, unit);
}

void disturbance(Axes& axes, const Runs& runs) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", "d_hat"})) continue;
    axes.addLine(runs[i].col("t"), runs[i].col("d_hat"), runStyle(i, i),
                 runs.size() == 1 ? "d_hat (observer)" : "d_hat (" + runName(runs, i) + ")");
  }
  sharedLine(axes, runs, "t", "d", "d (true)");
  timeAxes(axes, "Disturbance d and its observer estimate d_hat", "d, d_hat", "");
}

void disturbanceError(Axes& axes, const Runs& runs) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {"t", "d", "d_hat"})) continue;
    std::vector<double> diff(runs[i].col("d"));
    const auto& d_hat = runs[i].col("d_hat");
    for (size_t k = 0; k < diff.size(); ++k) diff[k] -= d_hat[k];
    axes.addLine(runs[i].col("t"), diff, runStyle(i, i), runs.size() == 1 ? "" : runName(runs, i));
  }
  timeAxes(axes, "Estimation error d - d_hat", "d - d_hat", "");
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
    if (!hasAll(runs[i], {"t", "solve_time_s"})) continue;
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
