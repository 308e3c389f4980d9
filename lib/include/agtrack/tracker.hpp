#pragma once
// The tracking controller as a library: one call per control period, independent of the
// simulator. Built from a config (file, ini text or a Config), it holds the feedback law (MPC or
// Kanayama), the disturbance observer, the pose filter, the reference preview and the MPC's warm
// start. The simulator's closed loop (sim/closed_loop.hpp) drives the same class.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/model/types.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {

class Config;

/// What became of one step. Every rejected input gives the stop command (0, 0) and leaves the
/// controller's state as it was (the observer skips the period).
enum class TrackerStatus : int {
  kOk = 0,             ///< command computed; the solver converged or was not needed
  kFallback = 1,       ///< command computed by an MPC fallback rung (diagnostics say which)
  kInvalidTime = 2,    ///< time not finite or not after the last finite time given: stop
  kInvalidPose = 3,    ///< measured pose not finite: stop
  kInvalidTarget = 4,  ///< target sample not finite: stop
  kStaleTarget = 5,    ///< target time stamp older than the last accepted target's: stop
  /// TrackerInput::applied not finite, or the controller produced a non-finite command: stop
  kInvalidCommand = 6,
};

/// Short stable name ("ok", "fallback", "invalid_time", ...) for logs.
const char* toString(TrackerStatus status);
/// True when the step's input was used and the command is the controller's.
inline bool accepted(TrackerStatus s) {
  return s == TrackerStatus::kOk || s == TrackerStatus::kFallback;
}

/// The target sample of a received UAV state: its ground projection (eq. 2) from the world-frame
/// position, velocity and acceleration: theta = atan2(y', x'), v = |(x', y')|,
/// w = (x' y'' - y' x'') / v^2, z = altitude. Below `stop_speed_mps` the heading is undefined:
/// `heading_if_stopped` (e.g. the previous target's) is used, with w = 0.
ReferenceSample groundTrack(double t, const Eigen::Vector3d& position,
                            const Eigen::Vector3d& velocity, const Eigen::Vector3d& acceleration,
                            double heading_if_stopped = 0.0, double stop_speed_mps = 0.02);

/// What the robot knows at the start of a control period.
struct TrackerInput {
  double t = 0.0;              ///< time of this step [s]; strictly increasing across calls
  Pose2 pose = Pose2::Zero();  ///< measured robot pose (x, y, theta) [m, m, rad]
  /// The target (the UAV's ground track) as received: time stamp, position, heading, speed and
  /// turn rate (eq. 2). A message held over several periods may be passed again.
  ReferenceSample target;
  /// The command the robot executed over the previous period (after its own saturation).
  /// Empty: the previous command clipped to the configured limits (robot.v_max, robot.w_max).
  std::optional<Twist2> applied;
};

struct TrackerOutput {
  Twist2 command = Twist2::Zero();  ///< (v, w) to send [m/s, rad/s]; (0, 0) when rejected
  TrackerStatus status = TrackerStatus::kOk;
  ControlDiagnostics diagnostics;  ///< zeros when rejected
};

/// Settings of a tracker around a controller built elsewhere (the simulator's case).
struct TrackerSettings {
  double period_s = 0.02;  ///< control period T the controller was built for [s]
  /// Limits that clip the previous command when TrackerInput::applied is empty.
  double v_max = 1e300;
  double w_max = 1e300;
};

/// One tracker serves one robot. Not thread-safe: call one instance from one thread at a time;
/// distinct instances share nothing and may run concurrently.
class Tracker {
 public:
  /// From an ini file plus "section.key=value" overrides. Throws ConfigError naming file, key.
  static Tracker fromFile(const std::string& path, const std::vector<std::string>& overrides = {});
  /// From ini text; `source` names it in error messages.
  static Tracker fromIni(const std::string& text, const std::vector<std::string>& overrides = {},
                         const std::string& source = "<ini text>");
  /// From a validated config: [simulation] period_s, [robot] v_max/w_max, [controller], [mpc],
  /// [kanayama], [observer], [estimator] (never the simulated plant's truth).
  explicit Tracker(const Config& config);
  /// Around a controller the caller keeps alive (not owned); reset() then throws.
  Tracker(Controller& controller, const TrackerSettings& settings);
  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;
  ~Tracker();

  /// One control period: checks the input, updates the observer with the previous period's
  /// outcome, and computes the command. Does not throw for bad input (see TrackerStatus).
  TrackerOutput step(const TrackerInput& input);
  /// Back to the state after construction (a new controller from the config).
  void reset();
  /// The target's future trajectory when it is known (a planned flight): the MPC previews it
  /// over its horizon with mpc.preview = full. Null (the default) previews the latest target
  /// sample at constant (v, w). Not owned; must outlive its use.
  void setPreview(const Reference* trajectory);

  double period() const;
  std::string name() const;  ///< of the controller ("mpc-unicycle+observer", ...)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agtrack
