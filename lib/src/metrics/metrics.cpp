#include "agtrack/metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace agtrack {

double Metrics::get(const std::string& name) const {
  for (const auto& [k, v] : values_) {
    if (k == name) return v;
  }
  throw std::out_of_range("metric '" + name + "' was not computed for this run");
}

bool Metrics::has(const std::string& name) const {
  return std::any_of(values_.begin(), values_.end(),
                     [&](const auto& kv) { return kv.first == name; });
}

std::string Metrics::toJson() const {
  std::ostringstream o;
  o << std::setprecision(17) << "{\n";
  for (size_t i = 0; i < values_.size(); ++i) {
    o << "  \"" << values_[i].first << "\": ";
    if (std::isfinite(values_[i].second)) {
      o << values_[i].second;
    } else {
      o << "null";  // JSON has no NaN/inf
    }
    o << (i + 1 < values_.size() ? ",\n" : "\n");
  }
  o << "}\n";
  return o.str();
}

namespace {

struct ErrorSums {
  double pos2 = 0, lat2 = 0, lon2 = 0, head2 = 0, pos_max = 0;
  int n = 0;
  void add(const StepRecord& r) {
    pos2 += r.position_error * r.position_error;
    lon2 += r.error(0) * r.error(0);
    lat2 += r.error(1) * r.error(1);
    head2 += r.error(2) * r.error(2);
    pos_max = std::max(pos_max, r.position_error);
    ++n;
  }
  void write(Metrics& m, const std::string& suffix) const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto rms = [&](double s) { return n > 0 ? std::sqrt(s / n) : nan; };
    m.add("rms_position_error_m" + suffix, rms(pos2));
    m.add("max_position_error_m" + suffix, n > 0 ? pos_max : nan);
    m.add("rms_lateral_error_m" + suffix, rms(lat2));
    m.add("rms_longitudinal_error_m" + suffix, rms(lon2));
    m.add("rms_heading_error_rad" + suffix, rms(head2));
  }
};

}  // namespace

Metrics trackingMetrics(const std::vector<StepRecord>& records, double period_s,
                        double steady_state_start_s) {
  ErrorSums all, steady;
  double effort = 0.0, variation = 0.0;
  Eigen::Vector2d sum_ss = Eigen::Vector2d::Zero(), sum2_ss = Eigen::Vector2d::Zero();
  int saturated = 0;
  for (size_t i = 0; i < records.size(); ++i) {
    const StepRecord& r = records[i];
    all.add(r);
    if (r.t >= steady_state_start_s - 1e-9) {
      steady.add(r);
      sum_ss += r.applied;
      sum2_ss += r.applied.cwiseProduct(r.applied);
    }
    effort += r.applied.squaredNorm() * period_s;
    if (i > 0) variation += (r.applied - records[i - 1].applied).lpNorm<1>();
    saturated += r.saturated ? 1 : 0;
  }
  Metrics m;
  m.add("steps", static_cast<double>(records.size()));
  m.add("duration_s", static_cast<double>(records.size()) * period_s);
  m.add("steady_state_start_s", steady_state_start_s);
  m.add("steady_state_steps", steady.n);
  all.write(m, "");
  steady.write(m, "_ss");
  m.add("control_effort", effort);
  m.add("control_variation", variation);
  m.add("saturated_steps", saturated);
  // Spread of the applied command over the steady state: a limit cycle shows here.
  const double n_ss = std::max(1, steady.n);
  const Eigen::Vector2d var = (sum2_ss / n_ss - (sum_ss / n_ss).cwiseAbs2()).cwiseMax(0.0);
  m.add("std_v_ss", std::sqrt(var(0)));
  m.add("std_w_ss", std::sqrt(var(1)));
  addSolverMetrics(records, m);
  return m;
}

void addSolverMetrics(const std::vector<StepRecord>& records, Metrics& m) {
  std::vector<double> times, evaluations;
  times.reserve(records.size());
  evaluations.reserve(records.size());
  int rungs[5] = {0, 0, 0, 0, 0};
  int not_ok = 0, slack_steps = 0, guarded = 0;
  double slack_sum = 0.0;
  for (const auto& r : records) {
    const ControlDiagnostics& d = r.diagnostics;
    times.push_back(d.solve_time_s);
    evaluations.push_back(d.iterations);
    if (d.fallback_rung >= 0 && d.fallback_rung <= 4) ++rungs[d.fallback_rung];
    not_ok += d.solver_status != 0;
    slack_steps += d.slack.sum() > 0.0;
    slack_sum += d.slack.sum();
    guarded += d.feedforward_guarded;
  }
  std::sort(times.begin(), times.end());
  std::sort(evaluations.begin(), evaluations.end());
  auto pct = [](const std::vector<double>& v, double q) {
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
  };
  m.add("solve_time_median_s", pct(times, 0.5));
  m.add("solve_time_p99_s", pct(times, 0.99));
  m.add("solve_time_max_s", times.empty() ? 0.0 : times.back());
  m.add("evaluations_median", pct(evaluations, 0.5));
  m.add("evaluations_p99", pct(evaluations, 0.99));
  m.add("evaluations_max", evaluations.empty() ? 0.0 : evaluations.back());
  m.add("solver_not_ok_steps", not_ok);
  for (int i = 1; i <= 4; ++i) m.add("fallback_rung" + std::to_string(i) + "_steps", rungs[i]);
  m.add("fallback_steps", rungs[1] + rungs[2] + rungs[3] + rungs[4]);
  m.add("slack_active_steps", slack_steps);
  m.add("slack_sum", slack_sum);
  m.add("feedforward_guarded_steps", guarded);
}

}  // namespace agtrack
