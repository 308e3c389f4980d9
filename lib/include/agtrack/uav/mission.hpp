#pragma once
// UAV missions: the position set point and its first two derivatives as functions of time.
// Every mission is take-off + hover + a pattern, so the ground projection starts with a hover
// (where the AMR reference must hold its heading).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace agtrack {

/// Position set point with velocity and acceleration (the controller's feed-forward).
struct SetPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< [m/s^2]
};

/// Vertical climb from the ground to `altitude_m`, then a hover of `hover_s` seconds.
struct TakeoffOptions {
  double altitude_m = 1.5;
  double climb_rate = 0.5;  ///< cruise climb speed [m/s]
  double max_accel = 1.0;   ///< bound of the set point acceleration [m/s^2]
  double hover_s = 3.0;
  void validate() const;
};

/// Circle at the take-off altitude, counter-clockwise, starting (and taking off) at
/// center + (radius, 0). Speed ramps up and down smoothly within `max_accel`.
struct CircleOptions {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius_m = 0.8;
  double speed = 0.3;  ///< [m/s]
  double laps = 2.0;
  double max_accel = 0.5;  ///< tangential set point acceleration bound [m/s^2]
  void validate() const;
};

/// Lemniscate of Gerono at the take-off altitude: x = a sin(phi), y = a sin(phi) cos(phi) about
/// `center`, phi = 2 pi t / period at cruise. Starts at the crossing point (the center).
struct Figure8Options {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double half_width_m = 1.0;  ///< a
  double period_s = 20.0;
  double laps = 1.0;
  double ramp_s = 3.0;  ///< time to reach (and leave) the cruise phase rate
  void validate() const;
};

/// Straight segments through `waypoints` (take-off at the first one's x, y) at `cruise_speed`,
/// cosine-blended speed up/down within `max_accel`, stopping and dwelling at each waypoint.
struct WaypointOptions {
  std::vector<Eigen::Vector3d> waypoints;
  double cruise_speed = 0.5;  ///< [m/s]
  double max_accel = 0.5;     ///< [m/s^2]
  double dwell_s = 0.0;       ///< hover at each waypoint
  void validate() const;
};

/// One piece of a mission in its own time tau in [0, duration()].
class MissionSegment {
 public:
  virtual ~MissionSegment() = default;
  virtual double duration() const = 0;
  virtual SetPoint at(double tau) const = 0;
};

/// A sequence of segments. Before t = 0 and after duration() it holds the end points at rest.
/// Immutable after construction; copies share the segments.
class Mission {
 public:
  static Mission hover(const Eigen::Vector2d& xy, const TakeoffOptions& takeoff);
  static Mission circle(const TakeoffOptions& takeoff, const CircleOptions& circle);
  static Mission figure8(const TakeoffOptions& takeoff, const Figure8Options& figure8);
  static Mission waypoints(const TakeoffOptions& takeoff, const WaypointOptions& waypoints);

  SetPoint at(double t) const;
  double duration() const { return end_time_; }
  /// The ground point the UAV takes off from.
  Eigen::Vector3d start() const { return at(0.0).p; }
  const std::string& describe() const { return description_; }

 private:
  Mission(const Eigen::Vector2d& xy, const TakeoffOptions& takeoff, std::string description);
  void append(std::shared_ptr<const MissionSegment> segment);

  std::vector<std::shared_ptr<const MissionSegment>> segments_;
  std::vector<double> starts_;
  double end_time_ = 0.0;
  std::string description_;
};

}  // namespace agtrack
