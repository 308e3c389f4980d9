#pragma once
// Cascaded quadrotor flight controller: a position/velocity PD loop with feed-forward reference
// acceleration gives the desired thrust vector (tilt and thrust limited); a geometric attitude
// controller on SO(3) (Lee, Leok, McClamroch, CDC 2010) turns it into body torques.

#include <Eigen/Core>

#include "agtrack/uav/mission.hpp"
#include "agtrack/uav/quadrotor.hpp"

namespace agtrack {

/// Gains. Position gains act on acceleration (mass-normalised); attitude gains are normalised
/// by the inertia, tau = -J (k_R o e_R) - J (k_omega o omega) + omega x J omega, so one set of
/// gains keeps its bandwidth when the airframe changes. Defaults: position loop wn = 2 rad/s,
/// zeta = 0.9 (horizontal) / 1.0 (vertical); attitude loop wn = 20 rad/s, zeta = 0.9, a
/// decade faster so the position loop sees it as nearly instantaneous.
struct ControllerGains {
  Eigen::Vector3d kp = Eigen::Vector3d(4.0, 4.0, 4.0);          ///< [1/s^2]
  Eigen::Vector3d kd = Eigen::Vector3d(3.6, 3.6, 4.0);          ///< [1/s]
  Eigen::Vector3d k_R = Eigen::Vector3d(400.0, 400.0, 100.0);   ///< [1/s^2]
  Eigen::Vector3d k_omega = Eigen::Vector3d(36.0, 36.0, 18.0);  ///< [1/s]
  /// Throws std::invalid_argument naming the gain ("uav_controller.kp = ...").
  void validate() const;
};

enum class YawMode {
  kFixed,       ///< hold FlightControllerOptions::fixed_yaw_rad
  kFaceTravel,  ///< body x along the horizontal set point velocity (held while hovering)
};

struct FlightControllerOptions {
  ControllerGains gains;
  double max_tilt_rad = 25.0 * 3.14159265358979323846 / 180.0;
  YawMode yaw_mode = YawMode::kFixed;
  double fixed_yaw_rad = 0.0;
  /// Below this horizontal set point speed kFaceTravel holds its last yaw [m/s].
  double face_travel_min_speed = 0.05;
  void validate() const;
};

/// Stateful only through the held yaw of kFaceTravel; call reset() before a new flight.
class FlightController {
 public:
  FlightController(const QuadrotorParams& params, const FlightControllerOptions& options);

  QuadrotorInput compute(const QuadrotorState& x, const SetPoint& sp);
  void reset() { held_yaw_ = options_.fixed_yaw_rad; }

  /// Desired thrust vector (world) after the tilt and magnitude limits [N].
  Eigen::Vector3d desiredThrustVector(const QuadrotorState& x, const SetPoint& sp) const;
  /// Rd with body z along `thrust_vector` and body x closest to heading `yaw`.
  static Eigen::Matrix3d desiredAttitude(const Eigen::Vector3d& thrust_vector, double yaw);
  /// Lee et al. attitude error e_R = 0.5 vee(Rd' R - R' Rd).
  static Eigen::Vector3d attitudeError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& Rd);
  /// The last desired attitude computed (for logs and tests).
  const Eigen::Matrix3d& lastDesiredAttitude() const { return last_Rd_; }

 private:
  double desiredYaw(const SetPoint& sp);
  Eigen::Vector3d attitudeTorque(const QuadrotorState& x, const Eigen::Matrix3d& Rd) const;

  QuadrotorParams params_;
  FlightControllerOptions options_;
  double tan_max_tilt_;
  double held_yaw_;
  Eigen::Matrix3d last_Rd_ = Eigen::Matrix3d::Identity();
};

}  // namespace agtrack
