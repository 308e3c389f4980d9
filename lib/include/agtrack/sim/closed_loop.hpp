#pragma once
// The fixed-period closed loop: measure, control, saturate, disturb, step the plant, record.

#include <cstdint>
#include <functional>
#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/disturbance/channel.hpp"
#include "agtrack/disturbance/exosystem.hpp"
#include "agtrack/disturbance/plant_disturbance.hpp"
#include "agtrack/metrics/step_record.hpp"
#include "agtrack/reference/broadcast.hpp"
#include "agtrack/reference/reference.hpp"
#include "agtrack/sim/plant.hpp"

namespace agtrack {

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
