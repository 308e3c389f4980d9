#pragma once
// The controller interface of the closed loop: one call per control period.

#include <array>
#include <string>
#include <vector>

#include "agtrack/model/types.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {

/// The disturbance estimate propagated over the MPC's horizon (n prediction steps), for a
/// feed-forward planned inside the MPC: the MPC bounds the applied command u = u_m - input, and
/// adds `drift` (error-state channel) to its predicted error state.
struct DisturbanceForecast {
  Eigen::Matrix2Xd input;  ///< u_d(k + j) (2 x n): the feed-forward part of the applied command
  Eigen::Matrix2Xd drift;  ///< predicted error-state disturbance (2 x n), or empty
};

/// What a controller sees at step k. References are valid for the duration of the call.
struct ControlContext {
  int k = 0;                                  ///< step index
  double t = 0.0;                             ///< time of step k [s]
  double period = 0.02;                       ///< control period T [s]
  Pose2 pose = Pose2::Zero();                 ///< measured AMR pose (heading wrapped)
  ReferenceSample reference;                  ///< the reference at t, as received
  const Reference* preview_source = nullptr;  ///< for a full preview; null = current state only
  Twist2 last_command = Twist2::Zero();       ///< command applied at step k-1
  /// The believed velocity of the robot at t (the actuator-lag state; zero for ideal
  /// actuators). With an assumed delay the hybrid controller hands the feedback law the pose,
  /// time, reference and velocity at which its command takes effect.
  Twist2 velocity = Twist2::Zero();
  /// Set by the hybrid controller when the feed-forward is planned inside the MPC; else null.
  const DisturbanceForecast* forecast = nullptr;
};

/// Harmonic blocks whose estimates a step record can hold (rows of [disturbance] m).
inline constexpr int kMaxHarmonics = 12;

/// Per-step diagnostics every controller fills (zeros where a field does not apply).
struct ControlDiagnostics {
  Twist2 u_feedback = Twist2::Zero();     ///< u_m: the feedback part
  Twist2 u_feedforward = Twist2::Zero();  ///< u_d: the disturbance compensation (u = u_m - u_d)
  double d_hat = 0.0;                     ///< disturbance estimate (harmonic part)
  /// Estimate of the channel disturbance delta = D d + b that u_d compensates.
  Eigen::Vector2d channel_estimate = Eigen::Vector2d::Zero();
  Eigen::Vector2d bias_estimate = Eigen::Vector2d::Zero();  ///< b_hat (bias_state)
  double frequency_scale = 1.0;                             ///< estimated common scale s
  std::array<double, kMaxHarmonics> omega_hat{};  ///< current frequency of each block [rad/s]
  bool feedforward_planned = false;               ///< u_d planned inside the MPC
  /// The pose the controller used (the pose filter's estimate, else the measured pose) and the
  /// filter's standard deviations (zero without the filter).
  Pose2 pose_estimate = Pose2::Zero();
  Eigen::Vector3d pose_estimate_std = Eigen::Vector3d::Zero();
  double solve_time_s = 0.0;
  int solver_status = 0;  ///< 0 = ok / not applicable; see mpc/solver.hpp for the codes
  int iterations = 0;
  double cost = 0.0;
  Twist2 slack = Twist2::Zero();     ///< relaxing factor gamma(k|k)
  int fallback_rung = 0;             ///< 0 = none
  bool feedforward_guarded = false;  ///< polar feed-forward dropped its e term (|cos alpha| small)
  // Observer internals of the update that produced d_hat (the one at the previous step).
  int harmonics = 0;                                     ///< N blocks estimated (0 = no observer)
  std::array<double, 2 * kMaxHarmonics> zeta_hat{};      ///< [zeta_hat_1; ...; zeta_hat_N]
  double gain_norm = 0.0;                                ///< Frobenius norm of L(k-1)
  Eigen::Vector3d innovation = Eigen::Vector3d::Zero();  ///< y(k-1) (2 entries for polar)
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Computes the command u(k) (before plant saturation) and its diagnostics.
  virtual Twist2 compute(const ControlContext& context, ControlDiagnostics& diagnostics) = 0;
  /// Called after the plant has moved: the command actually applied at k (after saturation), the
  /// measured pose at k+1 and the reference (as received) at k+1. Observers use it.
  virtual void observe(const ControlContext& /*context*/, const Twist2& /*applied*/,
                       const Pose2& /*next_pose*/, const ReferenceSample& /*next_reference*/) {}
  virtual std::string name() const = 0;
};

}  // namespace agtrack
