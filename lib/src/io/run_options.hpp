#pragma once
// The options of a run that belong to no model: the clock and seed ([simulation]), which
// controller runs and what it believes of the actuators ([controller]), the metrics window
// ([metrics]) and the outputs ([output]). Bound to their rows in io/option_bindings.cpp; the
// defaults here are the documented ones (doc/options.md is printed from them).

#include <Eigen/Core>
#include <string>

namespace agtrack {

struct SimulationOptions {
  double period_s = 0.02;  ///< control period T [s]
  double duration_s = 60;  ///< simulated time [s]
  int seed = 1;            ///< seed of every random draw
};

enum class ControllerType { kKanayama, kMpc };

struct ControllerOptions {
  ControllerType type = ControllerType::kKanayama;
  double assumed_lag_tau_s = 0;  ///< the actuator lag the controller believes in [s]
  double assumed_delay_s = 0;    ///< the command delay it believes in [s]
};

struct MetricsOptions {
  double steady_state_start_s = 30;           ///< start of the *_ss window [s]
  bool compare_without_compensation = false;  ///< also run without the observer
};

struct OutputOptions {
  bool rawlog = true;
  bool plots = true;
  bool variant_plots = false;
  bool record_timing = true;
};

enum class ReferenceType { kCircle, kLemniscate, kLine, kSCurve, kRawlog, kText, kQuadrotor };

/// [reference]: the target trajectory, a generator's parameters or a recorded path, and how
/// the AMR receives it.
struct ReferenceOptions {
  ReferenceType type = ReferenceType::kCircle;
  double x0 = 0;          ///< start x [m] (circle, line, s_curve)
  double y0 = 0;          ///< start y [m]
  double theta0_deg = 0;  ///< start heading [deg]
  double v = 0.08;        ///< speed v_r [m/s]
  double w = 0.1;         ///< turn rate w_r [rad/s] (circle)
  double lemniscate_half_width_m = 1;
  double lemniscate_period_s = 60;
  double lemniscate_rotation_deg = 0;
  double lemniscate_center_x = 0;
  double lemniscate_center_y = 0;
  double s_curve_dv = 0.05;
  double s_curve_speed_period_s = 20;
  double s_curve_amplitude_m = 0.5;
  double s_curve_wavelength_m = 4;
  std::string file;   ///< recorded path, resolved against the config file's folder ("" = none)
  std::string label;  ///< rawlog sensor label of the pose stream
  double text_rate_hz = 0;
  double rawlog_rate_hz = 0;
  double max_gap_s = 2;
  double smoothing_s = 0;
  double stop_speed_mps = 0.02;
  bool translate_to_start = false;
  bool retime_to_limits = false;
  double broadcast_rate_hz = 0;
  double broadcast_latency_s = 0;
  bool extrapolate = true;
};

enum class UavMissionType { kCircle, kFigure8, kWaypoints, kHover };
enum class UavYaw { kFixed, kFaceTravel };

/// [uav]: the quadrotor's mission after take-off and hover, its airframe and its wind.
struct UavOptions {
  UavMissionType mission = UavMissionType::kCircle;
  double altitude_m = 1.5;
  double climb_rate_mps = 0.5;
  double hover_s = 3;
  double center_x = 0;
  double center_y = 0.8;
  double radius_m = 0.8;
  double speed_mps = 0.3;
  double laps = 10;
  double max_accel_mps2 = 0.5;
  double half_width_m = 1;
  double period_s = 30;
  /// One row x y z [m] per waypoint.
  Eigen::MatrixXd waypoints =
      (Eigen::MatrixXd(4, 3) << 1, 0, 1.5, 1, 1, 1.5, 0, 1, 1.5, 0, 0, 1.5).finished();
  double dwell_s = 0;
  double mass_kg = 1.2;
  double max_tilt_deg = 25;
  double integration_rate_hz = 500;
  double output_rate_hz = 50;
  UavYaw yaw = UavYaw::kFixed;
  /// One row x y z [N] per harmonic, with the frequency of the same entry of wind_omega_radps.
  Eigen::MatrixXd wind_amplitude_n = Eigen::MatrixXd::Zero(1, 3);
  Eigen::MatrixXd wind_omega_radps = Eigen::MatrixXd::Constant(1, 1, 0.5);  ///< a vector
  Eigen::Vector3d wind_noise_std_n = Eigen::Vector3d::Zero();
};

/// [live]: agtrack live / agtrack plant, ZeroMQ endpoints (HOST:PORT as written), topics and
/// the link's safety (live/zmq_link.hpp checks and converts them).
struct LiveOptions {
  std::string pose_endpoint = "127.0.0.1:5601";
  std::string target_endpoint = "127.0.0.1:5602";
  std::string command_endpoint = "127.0.0.1:5603";
  std::string pose_topic = "AMR_POSE";
  std::string target_topic = "UAV_POSE";
  std::string command_topic = "CMD_VEL";
  double timeout_s = 0.25;
  double give_up_s = 5;
  double max_message_bytes = 65536;
};

}  // namespace agtrack
