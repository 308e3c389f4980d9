// The observer's panels: each channel's true disturbance against its estimate, the estimation
// error on a log axis, and the estimated frequencies. Runs without the observer draw only the
// truth: a zero estimate would read as a result.

#include <cmath>
#include <cstdio>

#include "agtrack/plot/color.hpp"
#include "run_plots_panels.hpp"

namespace agtrack::run_plots {
namespace {

constexpr Color kTruthColor{20, 20, 20};

// The velocity channel adds d to (v, w); the error-state channel (paper eq. 7) to (e, theta_e).
struct Channel {
  const char* truth;
  const char* estimate;
  const char* name;
  const char* velocity_unit;
  const char* error_state_unit;
};

constexpr Channel kLinear{"dist_v", "dist_hat_v", "linear", "m/s", "m"};
constexpr Channel kAngular{"dist_w", "dist_hat_w", "angular", "rad/s", "rad"};

const Channel& channelOf(bool linear) { return linear ? kLinear : kAngular; }

// Runs whose [disturbance] channel is unknown or differs between runs get both units.
std::string unitOf(const Runs& runs, const Channel& c) {
  bool velocity = false, error_state = false, unknown = false;
  for (const auto& run : runs) {
    velocity = velocity || run.disturbance_channel == "velocity";
    error_state = error_state || run.disturbance_channel == "error_state";
    unknown = unknown ||
              (run.disturbance_channel != "velocity" && run.disturbance_channel != "error_state");
  }
  if (velocity && !error_state && !unknown) return c.velocity_unit;
  if (error_state && !velocity && !unknown) return c.error_state_unit;
  return std::string(c.velocity_unit) + "; " + c.error_state_unit + " in the error-state channel";
}

bool observerHas(const RunTable& run, const std::vector<std::string>& names) {
  return hasAll(run, names) && observerRan(run);
}

bool anyObserverHas(const Runs& runs, const std::vector<std::string>& names) {
  for (const auto& run : runs) {
    if (observerHas(run, names)) return true;
  }
  return false;
}

bool moves(const std::vector<double>& values) {
  const double* first = nullptr;
  for (const double& v : values) {
    if (!std::isfinite(v)) continue;
    if (first && v != *first) return true;
    if (!first) first = &v;
  }
  return false;
}

double lastFinite(const std::vector<double>& values) {
  for (auto it = values.rbegin(); it != values.rend(); ++it) {
    if (std::isfinite(*it)) return *it;
  }
  return std::nan("");
}

// The plant's frequencies over the observer's nominal ones: frequency_scale, when the observer
// copies the configured blocks (observer.model = disturbance); unknown for an own model.
double trueScale(const RunTable& run) {
  return run.observer_model == "disturbance" ? run.frequency_scale : std::nan("");
}

std::string blockColumn(int block) { return "omega_hat_" + std::to_string(block); }

std::string scaleText(double final_value, double truth) {
  char buffer[96];
  if (std::isfinite(truth)) {
    std::snprintf(buffer, sizeof buffer, "final %.4f, %+.2g %% from the plant's", final_value,
                  (final_value / truth - 1.0) * 100.0);
  } else {
    std::snprintf(buffer, sizeof buffer, "final %.4f", final_value);
  }
  return buffer;
}

}  // namespace

void disturbance(Axes& axes, const Runs& runs, bool linear) {
  const Channel& c = channelOf(linear);
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!observerHas(runs[i], {"t", c.estimate})) continue;
    axes.addLine(
        runs[i].col("t"), runs[i].col(c.estimate), runStyle(i, i),
        std::string(c.estimate) + " (" + (runs.size() == 1 ? "observer" : runName(runs, i)) + ")");
  }
  sharedLine(axes, runs, "t", c.truth, std::string(c.truth) + " (true)");
  const bool estimated = anyObserverHas(runs, {"t", c.estimate});
  timeAxes(axes,
           std::string("Disturbance, ") + c.name + " channel" +
               (estimated ? ": true and estimated" : " (no observer ran)"),
           estimated ? std::string(c.truth) + ", " + c.estimate : c.truth, unitOf(runs, c));
}

void disturbanceError(Axes& axes, const Runs& runs, bool linear) {
  const Channel& c = channelOf(linear);
  bool any = false;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!observerHas(runs[i], {"t", c.truth, c.estimate})) continue;
    std::vector<double> error(runs[i].col(c.truth));
    const auto& estimate = runs[i].col(c.estimate);
    for (size_t k = 0; k < error.size(); ++k) error[k] = std::abs(error[k] - estimate[k]);
    axes.addLine(runs[i].col("t"), error, runStyle(i, i), runs.size() == 1 ? "" : runName(runs, i));
    any = true;
  }
  if (any) steadyStateWindow(axes, runs);
  axes.setYScale(AxisScale::kLog);
  timeAxes(axes,
           std::string("Estimation error, ") + c.name + " channel" +
               (any ? " (log scale)" : " (no observer ran)"),
           "|" + std::string(c.truth) + " - " + c.estimate + "|", unitOf(runs, c));
}

bool anyObserverRan(const Runs& runs) {
  for (const auto& run : runs) {
    if (observerRan(run)) return true;
  }
  return false;
}

bool anyDisturbance(const Runs& runs) {
  for (const auto& run : runs) {
    if (observerRan(run) || anyNonZero(run, {kLinear.truth, kAngular.truth})) return true;
  }
  return false;
}

bool anyAdaptsFrequency(const Runs& runs) {
  for (const auto& run : runs) {
    if (!observerRan(run)) continue;
    if (run.has("frequency_scale_hat") && moves(run.col("frequency_scale_hat"))) return true;
    for (int b = 1; run.has(blockColumn(b)); ++b) {
      if (moves(run.col(blockColumn(b)))) return true;
    }
  }
  return false;
}

void frequencyScale(Axes& axes, const Runs& runs) {
  std::vector<double> truths;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!observerHas(runs[i], {"t", "frequency_scale_hat"})) continue;
    const auto& s = runs[i].col("frequency_scale_hat");
    const std::string text = scaleText(lastFinite(s), trueScale(runs[i]));
    axes.addLine(runs[i].col("t"), s, runStyle(i, i),
                 (runs.size() == 1 ? "s_hat" : runName(runs, i)) + " (" + text + ")");
    const double truth = trueScale(runs[i]);
    bool seen = !std::isfinite(truth);
    for (const double t : truths) seen = seen || t == truth;
    if (seen) continue;
    axes.addHLine(truth, {kTruthColor, 1.6, true},
                  "plant frequency_scale = " + fmt(truth) + " (true)");
    truths.push_back(truth);
  }
  timeAxes(axes, "Frequency scale s_hat: estimated over nominal frequencies", "s_hat", "-");
}

void blockFrequencies(Axes& axes, const Runs& runs) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!observerHas(runs[i], {"t"})) continue;
    for (int b = 1; runs[i].has(blockColumn(b)); ++b) {
      const auto& omega = runs[i].col(blockColumn(b));
      if (!moves(omega) && lastFinite(omega) == 0.0) continue;  // a block that does not oscillate
      axes.addLine(runs[i].col("t"), omega, runStyle(i, static_cast<size_t>(b - 1)),
                   entry(runs, i, blockColumn(b)));
    }
  }
  timeAxes(axes, "Estimated frequency of each harmonic block", "omega_hat", "rad/s");
}

}  // namespace agtrack::run_plots
