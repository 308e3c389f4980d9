#pragma once
// A simulated UAV flight: quadrotor + flight controller + wind flying a mission, logged at an
// output rate as timestamped positions that feed SampledReference (the AMR's reference).

#include <Eigen/Core>
#include <vector>

#include "agtrack/reference/sampled_reference.hpp"
#include "agtrack/uav/flight_controller.hpp"
#include "agtrack/uav/mission.hpp"
#include "agtrack/uav/quadrotor.hpp"
#include "agtrack/uav/wind.hpp"

namespace agtrack {

struct FlightOptions {
  QuadrotorParams params;
  ControllerGains gains;
  /// RK4 and controller rate, independent of the AMR's control period [Hz].
  double integration_rate_hz = 500.0;
  /// Log rate; must divide integration_rate_hz so samples fall on integration steps [Hz].
  double output_rate_hz = 50.0;
  double duration_s = 30.0;
  unsigned seed = 1;  ///< wind noise
  WindOptions wind;
  double max_tilt_deg = 25.0;
  YawMode yaw_mode = YawMode::kFixed;
  double fixed_yaw_rad = 0.0;
  /// Throws std::invalid_argument naming the option ("flight.duration_s = 0: must be > 0").
  void validate() const;
};

/// Everything sampled at output_rate_hz, index-aligned with `positions`.
struct FlightLog {
  std::vector<TimedPosition> positions;
  std::vector<Eigen::Vector3d> setpoints;  ///< mission position set point [m]
  std::vector<double> thrust_n;            ///< commanded collective thrust
  std::vector<double> tilt_rad;            ///< angle between body z and world z
  std::vector<double> yaw_rad;             ///< heading of body x, atan2(R10, R00)
  /// Over every integration step, not only the logged ones.
  double max_tilt_reached_rad = 0.0;
  double max_thrust_reached_n = 0.0;
};

/// Flies `mission` from rest, level, on the ground at the mission's start point (x, y, 0). The
/// ground is a floor: the UAV cannot sink below z = 0 and does not slide while touching it.
/// Throws std::invalid_argument for invalid options. Thrust and torque saturate, so the state
/// stays finite for any valid gains (a badly tuned loop oscillates or drifts, without NaNs).
FlightLog simulateFlight(const Mission& mission, const FlightOptions& options);

/// acos of R(2,2), robust to rounding just outside [-1, 1].
double tiltAngle(const Eigen::Matrix3d& R);

}  // namespace agtrack
