#include "agtrack/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "agtrack/model/tracking_error.hpp"
#include "agtrack/tracker.hpp"

namespace agtrack {

namespace {

// Measurement noise on the pose the controller sees (seeded, independent of the plant's).
class PoseSensor {
 public:
  explicit PoseSensor(const DisturbanceOptions& o)
      : xy_(o.pose_noise_xy_m), th_(o.pose_noise_theta_rad), rng_(o.seed ^ 0x5eed5eedULL) {}
  Pose2 measure(const Pose2& p) {
    if (xy_ == 0.0 && th_ == 0.0) return p;
    return {p(0) + xy_ * n_(rng_), p(1) + xy_ * n_(rng_), wrapAngle(p(2) + th_ * n_(rng_))};
  }

 private:
  double xy_, th_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
};

// Paper eq. 7 realised on the plant: move the robot radially away from the target by delta(0)
// (e grows by it) and turn it by delta(1) (theta_e = theta - theta_r grows by it).
void applyErrorStateDisturbance(DiffDrivePlant& plant, const ReferenceSample& target,
                                const Eigen::Vector2d& delta) {
  Pose2 p = plant.pose();
  const double dx = p(0) - target.x, dy = p(1) - target.y, e = std::hypot(dx, dy);
  const double ux = e > 0 ? dx / e : -std::cos(p(2)), uy = e > 0 ? dy / e : -std::sin(p(2));
  p(0) += delta(0) * ux;
  p(1) += delta(0) * uy;
  p(2) += delta(1);
  plant.setPose(p);
}

PlantDisturbance plantDisturbance(const DisturbanceOptions& d, double T) {
  const bool velocity = d.channel == DisturbanceChannel::kVelocity;
  return d.enabled ? PlantDisturbance(d.blocks, d.allow_unstable,
                                      velocity ? d.B_u : Eigen::Vector2d(1.0, 1.0), d.unmodeled, T,
                                      d.seed)
                   : PlantDisturbance({}, false, Eigen::Vector2d::Zero(), {}, T, d.seed);
}

}  // namespace

void runClosedLoop(const LoopOptions& options, const Reference& reference, Controller& controller,
                   DiffDrivePlant& plant, const StepSink& sink) {
  const DisturbanceOptions& dist = options.disturbance;
  PlantDisturbance truth = plantDisturbance(dist, options.period_s);
  PoseSensor sensor(dist);
  const int n = static_cast<int>(std::llround(options.duration_s / options.period_s));
  // The controller runs behind the library's per-period API, as on a robot.
  TrackerSettings settings;
  settings.period_s = options.period_s;
  Tracker tracker(controller, settings);
  tracker.setPreview(&reference);
  TrackerInput input;
  const int progress_every = std::max(1, n / 100);
  const ReferenceLink link(reference, options.broadcast);
  // What the controller sees at step k; each is produced once, at the end of step k - 1, where
  // the observer needs it too.
  Pose2 measured = sensor.measure(plant.pose());
  ReferenceSample received = link.received(0.0);
  for (int k = 0; k < n; ++k) {
    StepRecord rec;
    rec.t = k * options.period_s;
    rec.pose = plant.pose();
    rec.measured = measured;
    rec.odometry = plant.odometry();
    rec.odometry_velocity = plant.odometryVelocity();
    rec.reference = reference.at(rec.t);
    input.t = rec.t;
    input.pose = measured;
    input.target = received;
    rec.reference_age_s = rec.t - link.messageTime(rec.t);
    // A rejected step (e.g. a non-finite command) stops the robot, as it would on hardware.
    const TrackerOutput out = tracker.step(input);
    rec.command = out.command;
    rec.diagnostics = out.diagnostics;
    rec.applied = plant.saturate(rec.command);
    rec.saturated = rec.applied != rec.command;
    rec.disturbance = truth.scalar();
    rec.disturbance_channel = truth.channel();
    const bool velocity_channel = dist.channel == DisturbanceChannel::kVelocity;
    plant.step(velocity_channel ? Twist2(rec.applied + rec.disturbance_channel) : rec.applied);
    const double t_next = (k + 1) * options.period_s;
    if (!velocity_channel && dist.enabled) {
      applyErrorStateDisturbance(plant, reference.at(t_next), rec.disturbance_channel);
    }
    truth.step();
    measured = sensor.measure(plant.pose());
    received = link.received(t_next);
    input.applied = rec.applied;
    rec.error = referenceFrameError(rec.pose, rec.reference.pose());
    rec.position_error = positionError(rec.pose, rec.reference.pose());
    sink(rec);
    if (options.progress && (k + 1) % progress_every == 0) options.progress((k + 1.0) / n);
  }
}

std::vector<StepRecord> runClosedLoop(const LoopOptions& options, const Reference& reference,
                                      Controller& controller, DiffDrivePlant& plant) {
  std::vector<StepRecord> records;
  records.reserve(static_cast<size_t>(std::llround(options.duration_s / options.period_s)));
  runClosedLoop(options, reference, controller, plant,
                [&records](const StepRecord& r) { records.push_back(r); });
  return records;
}

}  // namespace agtrack
