// Conventions shared by the run plots: legend names, run styles, shared reference lines and
// the steady-state window.

#include <cmath>
#include <cstdio>
#include <sstream>

#include "agtrack/io/run_plots.hpp"
#include "agtrack/plot/color.hpp"
#include "run_plots_panels.hpp"

namespace agtrack {

std::string runDisplayName(const std::string& label) {
  // Variant names are words joined by '_': an optional model, the controller, and "do" last
  // when the disturbance observer runs (polar_mpc_do).
  std::vector<std::string> words;
  std::stringstream in(label);
  for (std::string word; std::getline(in, word, '_');) words.push_back(word);
  const bool observer = words.size() > 1 && words.back() == "do";
  if (observer) words.pop_back();
  std::string name;
  bool controller = false;
  for (const auto& word : words) {
    std::string shown;
    if (word == "mpc") shown = "MPC";
    if (word == "kanayama") shown = "Kanayama";
    if (word == "polar") shown = word;
    if (shown.empty()) return label;
    controller = controller || word == "mpc" || word == "kanayama";
    name += (name.empty() ? "" : " ") + shown;
  }
  if (!controller) return label;
  return observer ? name + " + DO" : name;
}

namespace run_plots {

namespace {

constexpr Color kTargetColor{20, 20, 20};
constexpr Color kWindowColor{226, 238, 250};
// Same tolerance as the steady-state metrics: a step at t = start - 1 ns belongs to the window.
constexpr double kWindowSlack = 1e-9;

bool sameValues(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const bool both_nan = std::isnan(a[i]) && std::isnan(b[i]);
    if (!both_nan && !(std::abs(a[i] - b[i]) <= 1e-9 * (1.0 + std::abs(a[i])))) return false;
  }
  return true;
}

}  // namespace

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

bool anyHas(const Runs& runs, const std::vector<std::string>& names) {
  for (const auto& run : runs) {
    if (hasAll(run, names)) return true;
  }
  return false;
}

std::string runName(const Runs& runs, size_t i) {
  return runs[i].label.empty() ? "run " + std::to_string(i + 1) : runDisplayName(runs[i].label);
}

std::string entry(const Runs& runs, size_t i, const std::string& what) {
  return runs.size() == 1 ? what : what + " (" + runName(runs, i) + ")";
}

LineStyle runStyle(size_t run, size_t color_index, double width) {
  LineStyle s;
  s.color = paletteColor(color_index);
  s.width = width;
  s.dashed = run > 0;
  return s;
}

bool anyNonZero(const RunTable& run, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    if (!run.has(name)) continue;
    for (const double v : run.col(name)) {
      if (std::isfinite(v) && v != 0.0) return true;
    }
  }
  return false;
}

bool observerRan(const RunTable& run) {
  if (run.observer_enabled) return *run.observer_enabled;
  return run.has("zeta_hat_1_a") || anyNonZero(run, {"d_hat", "dist_hat_v", "dist_hat_w"});
}

void sharedLine(Axes& axes, const Runs& runs, const std::string& x_name, const std::string& name,
                const std::string& label) {
  const RunTable* base = nullptr;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!hasAll(runs[i], {x_name, name})) continue;
    if (!base) {
      base = &runs[i];
      axes.addLine(runs[i].col(x_name), runs[i].col(name), {kTargetColor, 1.6, true}, label);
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

void steadyStateWindow(Axes& axes, const Runs& runs) {
  std::vector<double> starts;
  for (const auto& run : runs) {
    const double start = run.steady_state_start_s;
    if (!std::isfinite(start) || !run.has("t") || run.rows() == 0) continue;
    const double end = run.col("t").back();
    bool seen = false;
    for (const double s : starts) seen = seen || s == start;
    if (seen || !std::isfinite(end) || end < start) continue;
    axes.addVSpan(start, end, kWindowColor, "steady state t >= " + fmt(start) + " s");
    starts.push_back(start);
  }
}

double steadyStateRms(const RunTable& run, const std::string& name) {
  const double start = run.steady_state_start_s;
  if (!std::isfinite(start) || !hasAll(run, {"t", name})) return std::nan("");
  const auto &t = run.col("t"), &v = run.col(name);
  double sum = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (!(t[k] >= start - kWindowSlack)) continue;
    sum += v[k] * v[k];
    ++n;
  }
  return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : std::nan("");
}

}  // namespace run_plots
}  // namespace agtrack
