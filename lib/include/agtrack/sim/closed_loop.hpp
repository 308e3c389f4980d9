#pragma once
// The fixed-period closed loop: measure, control, saturate, disturb, step the plant, record.

#include <cstdint>
#include <functional>
#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/disturbance/exosystem.hpp"
#include "agtrack/disturbance/plant_disturbance.hpp"
#include "agtrack/reference/broadcast.hpp"
#include "agtrack/reference/reference.hpp"
#include "agtrack/sim/plant.hpp"

namespace agtrack {

/// Everything recorded at step k (time t = k T), before the plant moves.
struct StepRecord {
  double t = 0.0;
  Pose2 pose = Pose2::Zero();      ///< AMR ground truth
  Pose2 odometry = Pose2::Zero();  ///< AMR dead reckoning
  Pose2 measured = Pose2::Zero();  ///< the pose the controller saw (with measurement noise)
  Twist2 odometry_velocity = Twist2::Zero();
  ReferenceSample reference;        ///< the true reference at t (metrics use it)
  double reference_age_s = 0.0;     ///< t minus the time stamp of the message the AMR used
  Twist2 command = Twist2::Zero();  ///< controller output u
  Twist2 applied = Twist2::Zero();  ///< after saturation
  bool saturated = false;
  Eigen::Vector3d error = Eigen::Vector3d::Zero();  ///< [e_long, e_lat, e_theta] (ref frame)
  double position_error = 0.0;
  double disturbance = 0.0;  ///< true scalar disturbance d(k) (0 when disabled)
  /// True channel disturbance delta(k) added to (v, w) (velocity) or (e, theta_e) (error state).
  Eigen::Vector2d disturbance_channel = Eigen::Vector2d::Zero();
  ControlDiagnostics diagnostics;
};

enum class DisturbanceChannel {
  kVelocity,    ///< applied (v, w) = u + B_u d (wheel slip, terrain)
  kErrorState,  ///< paper eq. 7: e and theta_e each change by d (the pose is moved)
};

/// The true disturbance acting on the plant, and the noise on the measured pose (plant truth:
/// nothing here reaches the controller).
struct DisturbanceOptions {
  bool enabled = false;
  DisturbanceChannel channel = DisturbanceChannel::kVelocity;
  Eigen::Vector2d B_u{1.0, 1.0};
  std::vector<HarmonicBlock> blocks;  ///< as configured (nominal)
  bool allow_unstable = false;
  UnmodeledDisturbance unmodeled;  ///< frequency error, bias, step, noise, extra sinusoids
  double pose_noise_xy_m = 0.0;
  double pose_noise_theta_rad = 0.0;
  std::uint64_t seed = 1;  ///< of the measurement noise
};

struct LoopOptions {
  double period_s = 0.02;
  double duration_s = 60.0;
  DisturbanceOptions disturbance;
  /// How the AMR receives the reference (rate, latency); ideal by default.
  BroadcastOptions broadcast;
  /// Called about every 1 % of the run with the fraction done; may be empty.
  std::function<void(double)> progress;
};

/// Receives each step's record as soon as the step is done (to stream it to disk or reduce it).
using StepSink = std::function<void(const StepRecord&)>;

/// Runs the loop for round(duration / period) steps and hands one record per step to `sink`,
/// in step order; nothing of the run is kept, so memory does not grow with the duration.
void runClosedLoop(const LoopOptions& options, const Reference& reference, Controller& controller,
                   DiffDrivePlant& plant, const StepSink& sink);

/// Runs the loop for round(duration / period) steps and returns one record per step.
std::vector<StepRecord> runClosedLoop(const LoopOptions& options, const Reference& reference,
                                      Controller& controller, DiffDrivePlant& plant);

}  // namespace agtrack
