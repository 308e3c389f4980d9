#include "agtrack/reference/reference.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

namespace agtrack {

namespace {
// Below this |w| the circle formulas switch to their straight-line limit.
constexpr double kTinyTurnRate = 1e-12;
}  // namespace

void Reference::preview(double t0, double dt, int n, std::vector<ReferenceSample>& out) const {
  if (static_cast<int>(out.size()) != n) out.resize(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) out[static_cast<size_t>(j)] = at(t0 + (j + 1) * dt);
}

ReferenceSample ParametricReference::at(double t) const {
  const Derivatives d = evaluate(t);
  ReferenceSample s;
  s.t = t;
  s.x = d.p.x();
  s.y = d.p.y();
  const double v2 = d.dp.squaredNorm();
  s.v = std::sqrt(v2);
  s.theta = std::atan2(d.dp.y(), d.dp.x());
  // theta' = (x' y'' - y' x'') / |p'|^2: the curvature times the speed.
  s.w = v2 > 0.0 ? (d.dp.x() * d.ddp.y() - d.dp.y() * d.ddp.x()) / v2 : 0.0;
  return s;
}

CircleReference::CircleReference(const Pose2& start, double v, double w)
    : start_(start), v_(v), w_(w) {}

ReferenceSample CircleReference::at(double t) const {
  ReferenceSample s;
  s.t = t;
  s.v = v_;
  s.w = w_;
  const double th0 = start_(2);
  const double th = th0 + w_ * t;
  if (std::abs(w_) < kTinyTurnRate) {
    s.x = start_(0) + v_ * t * std::cos(th0);
    s.y = start_(1) + v_ * t * std::sin(th0);
  } else {
    const double r = v_ / w_;
    s.x = start_(0) + r * (std::sin(th) - std::sin(th0));
    s.y = start_(1) - r * (std::cos(th) - std::cos(th0));
  }
  s.theta = wrapAngle(th);
  return s;
}

std::string CircleReference::describe() const {
  std::ostringstream o;
  o << "circle v=" << v_ << " m/s w=" << w_ << " rad/s (radius " << std::abs(v_ / w_) << " m)";
  return o.str();
}

LineReference::LineReference(const Pose2& start, double v) : start_(start), v_(v) {}

ReferenceSample LineReference::at(double t) const {
  ReferenceSample s;
  s.t = t;
  s.x = start_(0) + v_ * t * std::cos(start_(2));
  s.y = start_(1) + v_ * t * std::sin(start_(2));
  s.theta = wrapAngle(start_(2));
  s.v = v_;
  return s;
}

std::string LineReference::describe() const {
  std::ostringstream o;
  o << "line v=" << v_ << " m/s";
  return o.str();
}

LemniscateReference::LemniscateReference(const Eigen::Vector2d& center, double half_width,
                                         double period_s, double rotation)
    : center_(center), a_(half_width), omega_(2.0 * kPi / period_s), rotation_(rotation) {}

ParametricReference::Derivatives LemniscateReference::evaluate(double t) const {
  const double W = omega_, a = a_;
  const double s1 = std::sin(W * t), c1 = std::cos(W * t);
  const double s2 = std::sin(2 * W * t), c2 = std::cos(2 * W * t);
  const Eigen::Vector2d p{a * s1, 0.5 * a * s2};
  const Eigen::Vector2d dp{a * W * c1, a * W * c2};
  const Eigen::Vector2d ddp{-a * W * W * s1, -2.0 * a * W * W * s2};
  const Eigen::Rotation2Dd R(rotation_);
  return {center_ + R * p, R * dp, R * ddp};
}

std::string LemniscateReference::describe() const {
  std::ostringstream o;
  o << "lemniscate half-width " << a_ << " m, period " << 2.0 * kPi / omega_ << " s";
  return o.str();
}

SCurveReference::SCurveReference(const Pose2& start, double v0, double dv, double speed_period_s,
                                 double amplitude, double wavelength)
    : start_(start),
      v0_(v0),
      dv_(dv),
      omega_s_(2.0 * kPi / speed_period_s),
      amplitude_(amplitude),
      k_(2.0 * kPi / wavelength) {}

ParametricReference::Derivatives SCurveReference::evaluate(double t) const {
  const double W = omega_s_;
  const double s = v0_ * t + dv_ / W * (1.0 - std::cos(W * t));
  const double ds = v0_ + dv_ * std::sin(W * t);
  const double dds = dv_ * W * std::cos(W * t);
  const double A = amplitude_, k = k_;
  const double y = A * std::sin(k * s);
  const double dy_ds = A * k * std::cos(k * s);
  const double d2y_ds2 = -A * k * k * std::sin(k * s);
  const Eigen::Vector2d p{s, y};
  const Eigen::Vector2d dp{ds, dy_ds * ds};
  const Eigen::Vector2d ddp{dds, d2y_ds2 * ds * ds + dy_ds * dds};
  const Eigen::Rotation2Dd R(start_(2));
  return {start_.head<2>() + R * p, R * dp, R * ddp};
}

std::string SCurveReference::describe() const {
  std::ostringstream o;
  o << "s-curve v0=" << v0_ << " m/s +- " << dv_ << " m/s, amplitude " << amplitude_ << " m";
  return o.str();
}

}  // namespace agtrack
