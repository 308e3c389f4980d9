#include "agtrack/sim/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "io/option_bindings.hpp"

namespace agtrack {

namespace {

// [robot] x0, y0, theta0_deg (unbound rows of robotBindings()).
Pose2 robotStartPose(const Config& c) {
  return {c.getDouble("robot", "x0"), c.getDouble("robot", "y0"),
          c.getDouble("robot", "theta0_deg") * kDegToRad};
}

}  // namespace

std::unique_ptr<Reference> buildReference(const Config& c, std::vector<std::string>& warnings,
                                          const std::function<void(size_t)>& load_progress) {
  const ReferenceOptions r = referenceOptions(c);
  if (r.type == ReferenceType::kRawlog || r.type == ReferenceType::kText) {
    return buildRecordedReference(c, warnings, load_progress);
  }
  if (r.type == ReferenceType::kQuadrotor) return buildQuadrotorReference(c, warnings);
  const Pose2 start{r.x0, r.y0, r.theta0_deg * kDegToRad};
  if (r.type == ReferenceType::kCircle) {
    if (r.w == 0.0) {
      throw ConfigError(c.source() +
                        " [reference] w = 0: a circle needs a non-zero turn rate "
                        "(use type = line for a straight path)");
    }
    return std::make_unique<CircleReference>(start, r.v, r.w);
  }
  if (r.type == ReferenceType::kLine) return std::make_unique<LineReference>(start, r.v);
  if (r.type == ReferenceType::kLemniscate) {
    return std::make_unique<LemniscateReference>(
        Eigen::Vector2d(r.lemniscate_center_x, r.lemniscate_center_y), r.lemniscate_half_width_m,
        r.lemniscate_period_s, r.lemniscate_rotation_deg * kDegToRad);
  }
  // s_curve: the speed must stay positive, or the heading of eq. 2 is undefined.
  if (!(r.v > r.s_curve_dv)) {
    throw ConfigError(
        c.source() + " [reference] s_curve needs v > s_curve_dv (v = " + std::to_string(r.v) +
        ", s_curve_dv = " + std::to_string(r.s_curve_dv) + "): the speed must stay positive");
  }
  return std::make_unique<SCurveReference>(start, r.v, r.s_curve_dv, r.s_curve_speed_period_s,
                                           r.s_curve_amplitude_m, r.s_curve_wavelength_m);
}

namespace {

// Reports (and, when asked, removes by slowing down) what the robot cannot follow.
void checkRecordedFeasibility(const Config& c, SampledReference& ref, Scenario& s) {
  const double v_max = s.plant.v_max, w_max = s.plant.w_max, a_max = c.getDouble("robot", "a_max");
  const double dt = s.loop.period_s;
  const double until = s.loop.duration_s;
  FeasibilityReport r = ref.checkFeasibility(v_max, w_max, a_max, dt, until);
  if (!r.feasible() && referenceOptions(c).retime_to_limits) {
    const double factor = std::max({1.0, r.peak_speed / v_max, r.peak_turn_rate / w_max,
                                    std::sqrt(r.peak_accel / a_max)}) *
                          1.01;
    ref.retime(factor);
    s.warnings.push_back("reference " + r.summary() + "; slowed down by a factor " +
                         std::to_string(factor) + " (reference.retime_to_limits)");
    r = ref.checkFeasibility(v_max, w_max, a_max, dt, until);
  }
  if (!r.feasible()) s.warnings.push_back("reference " + r.summary());
  s.feasibility = r;
}

}  // namespace

Scenario buildScenario(const Config& c, const std::function<void(size_t)>& load_progress) {
  Scenario s;
  const SimulationOptions sim = simulationOptions(c);
  s.loop.period_s = sim.period_s;
  s.loop.duration_s = sim.duration_s;
  if (s.loop.duration_s < s.loop.period_s) {
    throw ConfigError(c.source() + " [simulation] duration_s must be at least period_s");
  }
  if (s.loop.duration_s / s.loop.period_s > kMaxSimulationSteps) {
    throw ConfigError(c.source() + " [simulation] duration_s / period_s = " +
                      std::to_string(std::llround(s.loop.duration_s / s.loop.period_s)) +
                      " control steps, more than " + std::to_string(kMaxSimulationSteps) +
                      " (they bound a run's time and memory)");
  }
  const ReferenceOptions ref = referenceOptions(c);
  s.loop.broadcast.rate_hz = ref.broadcast_rate_hz;
  s.loop.broadcast.latency_s = ref.broadcast_latency_s;
  s.loop.broadcast.extrapolate = ref.extrapolate;
  PlantOptions& p = s.plant;
  p.initial_pose = robotStartPose(c);
  robotBindings().read(c, p);
  // The simulator applies commands on its 0.5 ms substeps.
  if (std::abs(p.delay_s / 5e-4 - std::round(p.delay_s / 5e-4)) > 1e-6) {
    throw ConfigError(c.source() + " [robot] delay_s = " + std::to_string(p.delay_s) +
                      ": must be a multiple of the simulator's 0.5 ms substep");
  }
  p.seed = static_cast<std::uint64_t>(sim.seed);
  s.loop.disturbance = disturbanceFromConfig(c, s.loop.period_s);
  s.reference = buildReference(c, s.warnings, load_progress);
  if (auto* rec = dynamic_cast<SampledReference*>(s.reference.get())) {
    checkRecordedFeasibility(c, *rec, s);
    if (rec->duration() < s.loop.duration_s && ref.type != ReferenceType::kQuadrotor) {
      s.warnings.push_back("the recorded reference ends at t = " + std::to_string(rec->duration()) +
                           " s, before simulation.duration_s; the target then stands still");
    }
  }
  s.controller = buildController(c);
  s.steady_state_start_s = metricsOptions(c).steady_state_start_s;
  if (s.steady_state_start_s >= s.loop.duration_s) {
    throw ConfigError(c.source() + " [metrics] steady_state_start_s must be below duration_s");
  }
  return s;
}

namespace {

// RMS of d - d_hat and of d, overall and over the steady-state window; the same for the channel
// disturbance delta (what the feed-forward compensates, bias and unmodelled terms included). Then
// the observer's final frequencies, and the post-hoc feed-forward steps that the robot limits
// clipped. Running sums: the run need not be kept.
class DisturbanceMetricsAccumulator {
 public:
  explicit DisturbanceMetricsAccumulator(double ss_start) : ss_start_(ss_start) {}

  void add(const StepRecord& r) {
    const ControlDiagnostics& d = r.diagnostics;
    const double e = r.disturbance - d.d_hat;
    e2_ += e * e;
    d2_ += r.disturbance * r.disturbance;
    if (r.t >= ss_start_ - 1e-9) {
      e2_ss_ += e * e;
      d2_ss_ += r.disturbance * r.disturbance;
      c2_ss_ += r.disturbance_channel.squaredNorm();
      ce2_ss_ += (r.disturbance_channel - d.channel_estimate).squaredNorm();
      ++n_ss_;
    }
    clipped_ += r.saturated && !d.feedforward_planned && !d.u_feedforward.isZero(0.0);
    last_ = d;
    ++steps_;
  }

  void write(Metrics& m) const {
    const double n = std::max<double>(1.0, static_cast<double>(steps_));
    m.add("rms_disturbance", std::sqrt(d2_ / n));
    m.add("rms_disturbance_estimation_error", std::sqrt(e2_ / n));
    m.add("rms_disturbance_ss", std::sqrt(d2_ss_ / std::max(1, n_ss_)));
    m.add("rms_disturbance_estimation_error_ss", std::sqrt(e2_ss_ / std::max(1, n_ss_)));
    m.add("rms_channel_disturbance_ss", std::sqrt(c2_ss_ / std::max(1, n_ss_)));
    m.add("rms_channel_disturbance_estimation_error_ss", std::sqrt(ce2_ss_ / std::max(1, n_ss_)));
    m.add("feedforward_clipped_steps", clipped_);
    if (steps_ == 0 || last_.harmonics == 0) return;
    m.add("frequency_scale_hat_final", last_.frequency_scale);
    for (int i = 0; i < last_.harmonics; ++i) {
      m.add("omega_hat_" + std::to_string(i + 1) + "_final_radps",
            last_.omega_hat[static_cast<size_t>(i)]);
    }
  }

 private:
  double ss_start_;
  double e2_ = 0, d2_ = 0, e2_ss_ = 0, d2_ss_ = 0, c2_ss_ = 0, ce2_ss_ = 0;
  int n_ss_ = 0, clipped_ = 0;
  long steps_ = 0;
  ControlDiagnostics last_;
};

}  // namespace

RunOutcome runScenario(const Config& config, const std::function<void(double)>& progress,
                       const std::function<void(size_t)>& load_progress, const StepSink& sink) {
  Scenario s = buildScenario(config, load_progress);
  s.loop.progress = progress;
  DiffDrivePlant plant(s.plant, s.loop.period_s);
  RunOutcome out;
  const bool record_timing = outputOptions(config).record_timing;
  TrackingMetricsAccumulator tracking(s.loop.period_s, s.steady_state_start_s);
  DisturbanceMetricsAccumulator disturbance(s.steady_state_start_s);
  if (!sink)
    out.records.reserve(static_cast<size_t>(std::llround(s.loop.duration_s / s.loop.period_s)));
  runClosedLoop(s.loop, *s.reference, *s.controller, plant, [&](const StepRecord& step) {
    StepRecord r = step;
    if (!record_timing) r.diagnostics.solve_time_s = 0.0;  // bit-identical outputs
    tracking.add(r);
    disturbance.add(r);
    if (sink) {
      sink(r);
    } else {
      out.records.push_back(r);
    }
  });
  out.metrics = tracking.finish();
  disturbance.write(out.metrics);
  if (metricsOptions(config).compare_without_compensation) {
    if (!config.getBool("observer", "enabled")) {
      throw ConfigError(config.source() +
                        " [metrics] compare_without_compensation needs "
                        "[observer] enabled = true");
    }
    Config off = config;
    off.set("observer.enabled=false");
    off.set("metrics.compare_without_compensation=false");
    const RunOutcome without = runScenario(off, {}, {}, [](const StepRecord&) {});
    const double with_ss = out.metrics.get("rms_position_error_m_ss");
    const double without_ss = without.metrics.get("rms_position_error_m_ss");
    out.metrics.add("rms_position_error_m_ss_without_compensation", without_ss);
    out.metrics.add("max_position_error_m_ss_without_compensation",
                    without.metrics.get("max_position_error_m_ss"));
    out.metrics.add("compensation_improvement_ratio_ss", without_ss / with_ss);
  }
  if (s.feasibility.samples > 0) {
    out.metrics.add("reference_feasible", s.feasibility.feasible());
    out.metrics.add("reference_speed_violations", s.feasibility.speed_violations);
    out.metrics.add("reference_turn_violations", s.feasibility.turn_violations);
    out.metrics.add("reference_accel_violations", s.feasibility.accel_violations);
    out.metrics.add("reference_duration_s", s.reference->duration());
  }
  out.warnings = std::move(s.warnings);
  return out;
}

}  // namespace agtrack
