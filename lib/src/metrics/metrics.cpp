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

void TrackingMetricsAccumulator::ErrorSums::add(const StepRecord& r) {
  pos2 += r.position_error * r.position_error;
  lon2 += r.error(0) * r.error(0);
  lat2 += r.error(1) * r.error(1);
  head2 += r.error(2) * r.error(2);
  pos_max = std::max(pos_max, r.position_error);
  ++n;
}

void TrackingMetricsAccumulator::ErrorSums::write(Metrics& m, const std::string& suffix) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto rms = [&](double s) { return n > 0 ? std::sqrt(s / n) : nan; };
  m.add("rms_position_error_m" + suffix, rms(pos2));
  m.add("max_position_error_m" + suffix, n > 0 ? pos_max : nan);
  m.add("rms_lateral_error_m" + suffix, rms(lat2));
  m.add("rms_longitudinal_error_m" + suffix, rms(lon2));
  m.add("rms_heading_error_rad" + suffix, rms(head2));
}

TrackingMetricsAccumulator::TrackingMetricsAccumulator(double period_s, double steady_state_start_s)
    : period_s_(period_s), steady_state_start_s_(steady_state_start_s) {}

void TrackingMetricsAccumulator::add(const StepRecord& r) {
  all_.add(r);
  if (r.t >= steady_state_start_s_ - 1e-9) {
    steady_.add(r);
    sum_ss_ += r.applied;
    sum2_ss_ += r.applied.cwiseProduct(r.applied);
  }
  effort_ += r.applied.squaredNorm() * period_s_;
  if (steps_ > 0) variation_ += (r.applied - last_applied_).lpNorm<1>();
  last_applied_ = r.applied;
  saturated_ += r.saturated ? 1 : 0;
  ++steps_;
  solver_.add(r.diagnostics);
}

Metrics TrackingMetricsAccumulator::finish() const {
  Metrics m;
  m.add("steps", static_cast<double>(steps_));
  m.add("duration_s", static_cast<double>(steps_) * period_s_);
  m.add("steady_state_start_s", steady_state_start_s_);
  m.add("steady_state_steps", steady_.n);
  all_.write(m, "");
  steady_.write(m, "_ss");
  m.add("control_effort", effort_);
  m.add("control_variation", variation_);
  m.add("saturated_steps", saturated_);
  // Spread of the applied command over the steady state: a limit cycle shows here.
  const double n_ss = std::max(1, steady_.n);
  const Eigen::Vector2d var = (sum2_ss_ / n_ss - (sum_ss_ / n_ss).cwiseAbs2()).cwiseMax(0.0);
  m.add("std_v_ss", std::sqrt(var(0)));
  m.add("std_w_ss", std::sqrt(var(1)));
  solver_.write(m);
  return m;
}

void SolverMetricsAccumulator::add(const ControlDiagnostics& d) {
  times_.push_back(d.solve_time_s);
  evaluations_.push_back(d.iterations);
  if (d.fallback_rung >= 0 && d.fallback_rung <= 4) ++rungs_[d.fallback_rung];
  not_ok_ += d.solver_status != 0;
  slack_steps_ += d.slack.sum() > 0.0;
  slack_sum_ += d.slack.sum();
  guarded_ += d.feedforward_guarded;
}

void SolverMetricsAccumulator::write(Metrics& m) const {
  std::vector<double> times = times_;
  std::vector<int> evaluations = evaluations_;
  std::sort(times.begin(), times.end());
  std::sort(evaluations.begin(), evaluations.end());
  auto pct = [](const auto& v, double q) {
    return v.empty()
               ? 0.0
               : static_cast<double>(v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))]);
  };
  m.add("solve_time_median_s", pct(times, 0.5));
  m.add("solve_time_p99_s", pct(times, 0.99));
  m.add("solve_time_max_s", times.empty() ? 0.0 : times.back());
  m.add("evaluations_median", pct(evaluations, 0.5));
  m.add("evaluations_p99", pct(evaluations, 0.99));
  m.add("evaluations_max", evaluations.empty() ? 0.0 : evaluations.back());
  m.add("solver_not_ok_steps", not_ok_);
  for (int i = 1; i <= 4; ++i) m.add("fallback_rung" + std::to_string(i) + "_steps", rungs_[i]);
  m.add("fallback_steps", rungs_[1] + rungs_[2] + rungs_[3] + rungs_[4]);
  m.add("slack_active_steps", slack_steps_);
  m.add("slack_sum", slack_sum_);
  m.add("feedforward_guarded_steps", guarded_);
}

Metrics trackingMetrics(const std::vector<StepRecord>& records, double period_s,
                        double steady_state_start_s) {
  TrackingMetricsAccumulator acc(period_s, steady_state_start_s);
  for (const auto& r : records) acc.add(r);
  return acc.finish();
}

void addSolverMetrics(const std::vector<StepRecord>& records, Metrics& m) {
  SolverMetricsAccumulator acc;
  for (const auto& r : records) acc.add(r.diagnostics);
  acc.write(m);
}

}  // namespace agtrack
