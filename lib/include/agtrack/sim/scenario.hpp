#pragma once
// A scenario assembled from a validated Config: reference, plant, controller, loop.

#include <memory>
#include <string>
#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/io/config.hpp"
#include "agtrack/metrics/metrics.hpp"
#include "agtrack/reference/reference.hpp"
#include "agtrack/sim/closed_loop.hpp"
#include "agtrack/sim/plant.hpp"

namespace agtrack {

struct Scenario {
  LoopOptions loop;
  PlantOptions plant;
  std::unique_ptr<Reference> reference;
  std::unique_ptr<Controller> controller;
  double steady_state_start_s = 0.0;
};

/// Builds every component from `config`. Throws ConfigError for inconsistent settings.
Scenario buildScenario(const Config& config);
std::unique_ptr<Reference> buildReference(const Config& config);
std::unique_ptr<Controller> buildController(const Config& config);

struct RunOutcome {
  std::vector<StepRecord> records;
  Metrics metrics;
};

/// Builds and runs the scenario; `progress` (may be empty) gets the fraction done.
RunOutcome runScenario(const Config& config, const std::function<void(double)>& progress = {});

}  // namespace agtrack
