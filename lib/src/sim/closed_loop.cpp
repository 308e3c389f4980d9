#include "agtrack/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "agtrack/model/tracking_error.hpp"

namespace agtrack {

std::vector<StepRecord> runClosedLoop(const LoopOptions& options, const Reference& reference,
                                      Controller& controller, DiffDrivePlant& plant) {
  const int n = static_cast<int>(std::llround(options.duration_s / options.period_s));
  std::vector<StepRecord> records;
  records.reserve(static_cast<size_t>(n));
  ControlContext ctx;
  ctx.period = options.period_s;
  ctx.preview_source = &reference;
  const int progress_every = std::max(1, n / 100);
  const ReferenceLink link(reference, options.broadcast);
  for (int k = 0; k < n; ++k) {
    StepRecord rec;
    rec.t = k * options.period_s;
    rec.pose = plant.pose();
    rec.odometry = plant.odometry();
    rec.odometry_velocity = plant.odometryVelocity();
    rec.reference = reference.at(rec.t);
    ctx.k = k;
    ctx.t = rec.t;
    ctx.pose = rec.pose;
    ctx.reference = link.received(rec.t);
    rec.reference_age_s = rec.t - link.messageTime(rec.t);
    rec.command = controller.compute(ctx, rec.diagnostics);
    rec.applied = plant.saturate(rec.command);
    rec.saturated = rec.applied != rec.command;
    plant.step(rec.applied);
    controller.observe(ctx, rec.applied, plant.pose());
    ctx.last_command = rec.applied;
    rec.error = referenceFrameError(rec.pose, rec.reference.pose());
    rec.position_error = positionError(rec.pose, rec.reference.pose());
    records.push_back(rec);
    if (options.progress && (k + 1) % progress_every == 0) options.progress((k + 1.0) / n);
  }
  return records;
}

}  // namespace agtrack
