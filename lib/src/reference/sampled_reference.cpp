#include "agtrack/reference/sampled_reference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace agtrack {

namespace {

// Local-linear Gaussian kernel regression of the positions at each sample time (sigma =
// `sigma_s`). The Gaussian weights change smoothly as samples enter and leave (a box window makes
// steps, i.e. speed spikes), and the local-linear fit removes the lag a plain weighted mean has
// where the sampling is irregular (a gap on one side).
// Kernel evaluations smooth() may spend (about a second): the window holds every sample within
// 4 sigma, so a wide sigma over a densely sampled path would otherwise cost n^2.
constexpr double kMaxSmoothingWork = 2e8;

void checkSmoothingWork(const std::vector<TimedPosition>& in, double sigma_s) {
  double work = 0.0;
  size_t lo = 0, hi = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    while (in[lo].t < in[i].t - 4 * sigma_s) ++lo;
    while (hi < in.size() && in[hi].t <= in[i].t + 4 * sigma_s) ++hi;
    work += static_cast<double>(hi - lo);
  }
  if (work > kMaxSmoothingWork) {
    std::ostringstream o;
    o << "smoothing_s = " << sigma_s << " s averages " << work / static_cast<double>(in.size())
      << " samples per point over " << in.size() << " samples (" << work
      << " kernel evaluations, at most " << kMaxSmoothingWork << "): lower reference.smoothing_s";
    throw std::invalid_argument(o.str());
  }
}

std::vector<TimedPosition> smooth(const std::vector<TimedPosition>& in, double sigma_s) {
  if (sigma_s <= 0.0) return in;
  checkSmoothingWork(in, sigma_s);
  std::vector<TimedPosition> out(in.size());
  size_t lo = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    while (in[lo].t < in[i].t - 4 * sigma_s) ++lo;
    double s0 = 0, s1 = 0, s2 = 0;
    Eigen::Vector3d t0 = Eigen::Vector3d::Zero(), t1 = Eigen::Vector3d::Zero();
    for (size_t j = lo; j < in.size() && in[j].t <= in[i].t + 4 * sigma_s; ++j) {
      const double d = in[j].t - in[i].t, u = d / sigma_s;
      const double w = std::exp(-0.5 * u * u);
      const Eigen::Vector3d p(in[j].x, in[j].y, in[j].z);
      s0 += w;
      s1 += w * d;
      s2 += w * d * d;
      t0 += w * p;
      t1 += w * d * p;
    }
    const double det = s0 * s2 - s1 * s1;
    // A lone sample (det ~ 0) keeps its value.
    const Eigen::Vector3d m = det > 1e-12 * s0 * s2 ? Eigen::Vector3d((s2 * t0 - s1 * t1) / det)
                                                    : Eigen::Vector3d(t0 / s0);
    out[i] = {in[i].t, m.x(), m.y(), m.z()};
  }
  return out;
}

}  // namespace

std::string FeasibilityReport::summary() const {
  std::ostringstream o;
  if (feasible()) {
    o << "feasible (" << samples << " samples)";
    return o.str();
  }
  o << "infeasible: " << speed_violations << " samples over v_max (peak " << peak_speed << " m/s), "
    << turn_violations << " over w_max (peak " << peak_turn_rate << " rad/s), " << accel_violations
    << " over a_max (peak " << peak_accel << " m/s^2); first at t = " << first_violation_t << " s";
  return o.str();
}

SampledReference::SampledReference(std::vector<TimedPosition> samples,
                                   const SampledReferenceOptions& options, std::string description)
    : options_(options), description_(std::move(description)) {
  if (samples.size() < 2) {
    throw std::invalid_argument(description_ + ": a recorded reference needs at least 2 samples");
  }
  for (size_t i = 1; i < samples.size(); ++i) {
    if (!(samples[i].t > samples[i - 1].t)) {
      throw std::invalid_argument(description_ + ": sample " + std::to_string(i) +
                                  " is not after sample " + std::to_string(i - 1));
    }
  }
  const double t0 = samples.front().t;
  for (auto& s : samples) s.t -= t0;  // time remapped to start at 0
  samples_ = smooth(samples, options_.smoothing_s);
  const size_t n = samples_.size();
  knots_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    knots_[i].t = samples_[i].t;
    knots_[i].p = {samples_[i].x, samples_[i].y, samples_[i].z};
  }
  // Centred finite-difference slopes (one-sided at the ends): C1 Hermite interpolation.
  for (size_t i = 0; i < n; ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    knots_[i].dp = (knots_[b].p - knots_[a].p) / (knots_[b].t - knots_[a].t);
  }
  // Heading held through stops: start with the first moving direction.
  segment_heading_.assign(n, 0.0);
  double held = 0.0;
  bool have = false;
  for (size_t i = 0; i < n; ++i) {
    if (knots_[i].dp.head<2>().norm() > options_.stop_speed) {
      held = std::atan2(knots_[i].dp.y(), knots_[i].dp.x());
      if (!have) std::fill(segment_heading_.begin(), segment_heading_.begin() + i, held);
      have = true;
    }
    segment_heading_[i] = held;
  }
}

double SampledReference::duration() const { return knots_.back().t * time_scale_; }

void SampledReference::retime(double factor) {
  if (!(factor >= 1.0)) throw std::invalid_argument("retime factor must be >= 1");
  time_scale_ *= factor;
}

void SampledReference::evaluate(double t, Eigen::Vector3d& p, Eigen::Vector3d& dp,
                                Eigen::Vector3d& ddp) const {
  const double tc = std::clamp(t, knots_.front().t, knots_.back().t);
  auto it = std::upper_bound(knots_.begin(), knots_.end(), tc,
                             [](double v, const Knot& k) { return v < k.t; });
  const size_t i =
      std::min<size_t>(std::max<ptrdiff_t>(it - knots_.begin() - 1, 0), knots_.size() - 2);
  const Knot &k0 = knots_[i], &k1 = knots_[i + 1];
  const double h = k1.t - k0.t, s = (tc - k0.t) / h;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  p = h00 * k0.p + h10 * h * k0.dp + h01 * k1.p + h11 * h * k1.dp;
  dp = ((6 * s * s - 6 * s) * k0.p + (3 * s * s - 4 * s + 1) * h * k0.dp +
        (-6 * s * s + 6 * s) * k1.p + (3 * s * s - 2 * s) * h * k1.dp) /
       h;
  ddp = ((12 * s - 6) * k0.p + (6 * s - 4) * h * k0.dp + (-12 * s + 6) * k1.p +
         (6 * s - 2) * h * k1.dp) /
        (h * h);
  if (t < knots_.front().t || t > knots_.back().t) {
    dp.setZero();  // before the start / after the end the target stands still
    ddp.setZero();
  }
}

double SampledReference::heldHeading(size_t segment) const { return segment_heading_[segment]; }

ReferenceSample SampledReference::at(double t) const {
  const double tau = t / time_scale_;
  Eigen::Vector3d p, dp, ddp;
  evaluate(tau, p, dp, ddp);
  dp /= time_scale_;
  ddp /= time_scale_ * time_scale_;
  ReferenceSample s;
  s.t = t;
  s.x = p.x();
  s.y = p.y();
  s.z = p.z();
  const double v2 = dp.head<2>().squaredNorm();
  s.v = std::sqrt(v2);
  if (s.v > options_.stop_speed) {
    s.theta = std::atan2(dp.y(), dp.x());
    s.w = (dp.x() * ddp.y() - dp.y() * ddp.x()) / v2;
  } else {
    const auto it = std::upper_bound(knots_.begin(), knots_.end(), tau,
                                     [](double v, const Knot& k) { return v < k.t; });
    const size_t i = static_cast<size_t>(std::max<ptrdiff_t>(it - knots_.begin() - 1, 0));
    s.theta = heldHeading(i);
    s.w = 0.0;
  }
  return s;
}

FeasibilityReport SampledReference::checkFeasibility(double v_max, double w_max, double a_max,
                                                     double dt, double until_s) const {
  FeasibilityReport r;
  double v_prev = at(0.0).v;
  const double end = std::min(duration(), until_s);
  for (double t = 0.0; t <= end + 1e-12; t += dt) {
    const ReferenceSample s = at(t);
    const double a = std::abs(s.v - v_prev) / dt;
    v_prev = s.v;
    ++r.samples;
    r.peak_speed = std::max(r.peak_speed, s.v);
    r.peak_turn_rate = std::max(r.peak_turn_rate, std::abs(s.w));
    r.peak_accel = std::max(r.peak_accel, a);
    const bool sv = s.v > v_max, tv = std::abs(s.w) > w_max, av = a > a_max;
    r.speed_violations += sv;
    r.turn_violations += tv;
    r.accel_violations += av;
    if ((sv || tv || av) && r.first_violation_t < 0) r.first_violation_t = t;
  }
  return r;
}

}  // namespace agtrack
