#include "agtrack/uav/mission.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "agtrack/model/types.hpp"

namespace agtrack {

namespace {

void requirePositive(const std::string& name, double x) {
  if (!(std::isfinite(x) && x > 0.0)) {
    std::ostringstream os;
    os << "mission." << name << " = " << x << ": must be finite and > 0";
    throw std::invalid_argument(os.str());
  }
}

void requireNonNegative(const std::string& name, double x) {
  if (!(std::isfinite(x) && x >= 0.0)) {
    std::ostringstream os;
    os << "mission." << name << " = " << x << ": must be finite and >= 0";
    throw std::invalid_argument(os.str());
  }
}

// Distance s(t) along a path of given length: cosine-blended speed up to `speed` over t_ramp,
// cruise, and the mirror image down to rest, so ds is continuous and dds is bounded by
// pi speed / (2 t_ramp). Paths too short to reach cruise get a lower peak speed at the same
// acceleration bound.
class SpeedProfile {
 public:
  SpeedProfile(double length, double speed, double max_accel) : length_(length) {
    speed_ = speed;
    ramp_ = kPi * speed / (2.0 * max_accel);
    if (speed_ * ramp_ > length_) {
      speed_ = std::sqrt(2.0 * max_accel * length_ / kPi);
      ramp_ = kPi * speed_ / (2.0 * max_accel);
    }
    cruise_ = speed_ > 0.0 ? (length_ - speed_ * ramp_) / speed_ : 0.0;
  }
  double duration() const { return 2.0 * ramp_ + cruise_; }
  /// s, ds/dt and d2s/dt2 at time t in [0, duration()].
  Eigen::Vector3d at(double t) const {
    if (length_ <= 0.0) return Eigen::Vector3d::Zero();
    t = std::clamp(t, 0.0, duration());
    if (t < ramp_) return rampUp(t);
    if (t <= ramp_ + cruise_) return {0.5 * speed_ * ramp_ + speed_ * (t - ramp_), speed_, 0.0};
    const Eigen::Vector3d mirrored = rampUp(duration() - t);
    return {length_ - mirrored(0), mirrored(1), -mirrored(2)};
  }

 private:
  Eigen::Vector3d rampUp(double t) const {
    const double phase = kPi * t / ramp_;
    return {0.5 * speed_ * (t - ramp_ / kPi * std::sin(phase)),
            0.5 * speed_ * (1.0 - std::cos(phase)), 0.5 * speed_ * kPi / ramp_ * std::sin(phase)};
  }
  double length_, speed_ = 0.0, ramp_ = 0.0, cruise_ = 0.0;
};

class HoldSegment final : public MissionSegment {
 public:
  HoldSegment(const Eigen::Vector3d& p, double duration) : p_(p), duration_(duration) {}
  double duration() const override { return duration_; }
  SetPoint at(double /*tau*/) const override { return {p_, {0, 0, 0}, {0, 0, 0}}; }

 private:
  Eigen::Vector3d p_;
  double duration_;
};

class LineSegment final : public MissionSegment {
 public:
  LineSegment(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double speed,
              double max_accel)
      : from_(from),
        direction_((to - from).normalized()),
        profile_((to - from).norm(), speed, max_accel) {}
  double duration() const override { return profile_.duration(); }
  SetPoint at(double tau) const override {
    const Eigen::Vector3d s = profile_.at(tau);
    return {from_ + s(0) * direction_, s(1) * direction_, s(2) * direction_};
  }

 private:
  Eigen::Vector3d from_, direction_;
  SpeedProfile profile_;
};

// A planar curve c(phi) at constant altitude, phi(t) following a SpeedProfile; the set point
// derivatives follow by the chain rule: v = c' phi', a = c'' phi'^2 + c' phi''.
class CurveSegment : public MissionSegment {
 public:
  CurveSegment(double altitude, SpeedProfile profile) : altitude_(altitude), profile_(profile) {}
  double duration() const override { return profile_.duration(); }
  SetPoint at(double tau) const override {
    const Eigen::Vector3d phi = profile_.at(tau);
    Eigen::Vector2d c, dc, ddc;
    curve(phi(0), c, dc, ddc);
    SetPoint sp;
    sp.p << c, altitude_;
    sp.v << dc * phi(1), 0.0;
    sp.a << ddc * phi(1) * phi(1) + dc * phi(2), 0.0;
    return sp;
  }

 protected:
  virtual void curve(double phi, Eigen::Vector2d& c, Eigen::Vector2d& dc,
                     Eigen::Vector2d& ddc) const = 0;

 private:
  double altitude_;
  SpeedProfile profile_;
};

// Parameterised by arc length, so the profile speaks in m/s and m/s^2.
class CircleSegment final : public CurveSegment {
 public:
  CircleSegment(const CircleOptions& o, double altitude)
      : CurveSegment(altitude, SpeedProfile(2.0 * kPi * o.radius_m * o.laps, o.speed, o.max_accel)),
        center_(o.center),
        radius_(o.radius_m) {}

 protected:
  void curve(double s, Eigen::Vector2d& c, Eigen::Vector2d& dc,
             Eigen::Vector2d& ddc) const override {
    const double th = s / radius_;
    const Eigen::Vector2d radial(std::cos(th), std::sin(th));
    c = center_ + radius_ * radial;
    dc << -radial(1), radial(0);
    ddc = -radial / radius_;
  }

 private:
  Eigen::Vector2d center_;
  double radius_;
};

// Lemniscate of Gerono in the phase angle; the cruise phase rate is 2 pi / period and the ramp
// time fixes the phase acceleration bound pi rate / (2 ramp).
class Figure8Segment final : public CurveSegment {
 public:
  Figure8Segment(const Figure8Options& o, double altitude)
      : CurveSegment(altitude, SpeedProfile(2.0 * kPi * o.laps, 2.0 * kPi / o.period_s,
                                            kPi * (2.0 * kPi / o.period_s) / (2.0 * o.ramp_s))),
        center_(o.center),
        a_(o.half_width_m) {}

 protected:
  void curve(double phi, Eigen::Vector2d& c, Eigen::Vector2d& dc,
             Eigen::Vector2d& ddc) const override {
    const double s = std::sin(phi), co = std::cos(phi);
    c = center_ + a_ * Eigen::Vector2d(s, s * co);
    dc = a_ * Eigen::Vector2d(co, std::cos(2.0 * phi));
    ddc = -a_ * Eigen::Vector2d(s, 2.0 * std::sin(2.0 * phi));
  }

 private:
  Eigen::Vector2d center_;
  double a_;
};

}  // namespace

void TakeoffOptions::validate() const {
  requirePositive("takeoff.altitude_m", altitude_m);
  requirePositive("takeoff.climb_rate", climb_rate);
  requirePositive("takeoff.max_accel", max_accel);
  requireNonNegative("takeoff.hover_s", hover_s);
}

void CircleOptions::validate() const {
  if (!center.allFinite()) throw std::invalid_argument("mission.circle.center: must be finite");
  requirePositive("circle.radius_m", radius_m);
  requirePositive("circle.speed", speed);
  requirePositive("circle.laps", laps);
  requirePositive("circle.max_accel", max_accel);
}

void Figure8Options::validate() const {
  if (!center.allFinite()) throw std::invalid_argument("mission.figure8.center: must be finite");
  requirePositive("figure8.half_width_m", half_width_m);
  requirePositive("figure8.period_s", period_s);
  requirePositive("figure8.laps", laps);
  requirePositive("figure8.ramp_s", ramp_s);
}

void WaypointOptions::validate() const {
  if (waypoints.empty()) {
    throw std::invalid_argument("mission.waypoints.waypoints: needs at least one waypoint");
  }
  for (size_t i = 0; i < waypoints.size(); ++i) {
    if (!waypoints[i].allFinite() || !(waypoints[i].z() > 0.0)) {
      throw std::invalid_argument("mission.waypoints.waypoints[" + std::to_string(i) +
                                  "]: must be finite with z > 0 (airborne)");
    }
  }
  requirePositive("waypoints.cruise_speed", cruise_speed);
  requirePositive("waypoints.max_accel", max_accel);
  requireNonNegative("waypoints.dwell_s", dwell_s);
}

Mission::Mission(const Eigen::Vector2d& xy, const TakeoffOptions& takeoff, std::string description)
    : description_(std::move(description)) {
  takeoff.validate();
  const Eigen::Vector3d ground(xy.x(), xy.y(), 0.0), top(xy.x(), xy.y(), takeoff.altitude_m);
  append(std::make_shared<LineSegment>(ground, top, takeoff.climb_rate, takeoff.max_accel));
  append(std::make_shared<HoldSegment>(top, takeoff.hover_s));
}

void Mission::append(std::shared_ptr<const MissionSegment> segment) {
  starts_.push_back(end_time_);
  end_time_ += segment->duration();
  segments_.push_back(std::move(segment));
}

Mission Mission::hover(const Eigen::Vector2d& xy, const TakeoffOptions& takeoff) {
  if (!xy.allFinite()) throw std::invalid_argument("mission.hover.xy: must be finite");
  return Mission(xy, takeoff, "take-off and hover");
}

Mission Mission::circle(const TakeoffOptions& takeoff, const CircleOptions& circle) {
  circle.validate();
  Mission m(circle.center + Eigen::Vector2d(circle.radius_m, 0.0), takeoff, "circle");
  m.append(std::make_shared<CircleSegment>(circle, takeoff.altitude_m));
  return m;
}

Mission Mission::figure8(const TakeoffOptions& takeoff, const Figure8Options& figure8) {
  figure8.validate();
  Mission m(figure8.center, takeoff, "figure-8");
  m.append(std::make_shared<Figure8Segment>(figure8, takeoff.altitude_m));
  return m;
}

Mission Mission::waypoints(const TakeoffOptions& takeoff, const WaypointOptions& waypoints) {
  waypoints.validate();
  const std::vector<Eigen::Vector3d>& w = waypoints.waypoints;
  Mission m(w.front().head<2>(), takeoff, "waypoints");
  Eigen::Vector3d from = m.at(m.duration()).p;
  for (const Eigen::Vector3d& to : w) {
    if ((to - from).norm() > 0.0) {
      m.append(
          std::make_shared<LineSegment>(from, to, waypoints.cruise_speed, waypoints.max_accel));
    }
    if (waypoints.dwell_s > 0.0) m.append(std::make_shared<HoldSegment>(to, waypoints.dwell_s));
    from = to;
  }
  return m;
}

SetPoint Mission::at(double t) const {
  // The last segment starting at or before t; t < 0 maps to the first, t > end to the last.
  const auto next = std::upper_bound(starts_.begin(), starts_.end(), t);
  const size_t i = next == starts_.begin() ? 0 : static_cast<size_t>(next - starts_.begin()) - 1;
  const double tau = std::clamp(t - starts_[i], 0.0, segments_[i]->duration());
  SetPoint sp = segments_[i]->at(tau);
  if (t < 0.0 || t > end_time_) {
    sp.v.setZero();
    sp.a.setZero();
  }
  return sp;
}

}  // namespace agtrack
