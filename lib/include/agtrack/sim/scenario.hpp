#pragma once
// A scenario assembled from a validated Config: reference, plant, controller, loop.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/io/config.hpp"
#include "agtrack/metrics/metrics.hpp"
#include "agtrack/mpc/options.hpp"
#include "agtrack/observer/harmonic_observer.hpp"
#include "agtrack/reference/reference.hpp"
#include "agtrack/reference/sampled_reference.hpp"
#include "agtrack/setup/controller_setup.hpp"
#include "agtrack/sim/closed_loop.hpp"
#include "agtrack/sim/plant.hpp"

namespace agtrack {

/// Most control steps (duration_s / period_s) a run may take: about 0.7 GB of records and
/// outputs at this size.
inline constexpr long kMaxSimulationSteps = 200000;

struct Scenario {
  LoopOptions loop;
  PlantOptions plant;
  std::unique_ptr<Reference> reference;
  std::unique_ptr<Controller> controller;
  double steady_state_start_s = 0.0;
  std::vector<std::string> warnings;  ///< repairs and feasibility findings, for the user
  FeasibilityReport feasibility;      ///< of a recorded reference (samples = 0 otherwise)
};

/// reference.type = quadrotor: the simulated UAV's flight ([uav]) projected onto the ground.
std::unique_ptr<SampledReference> buildQuadrotorReference(const Config& config,
                                                          std::vector<std::string>& warnings);

/// [disturbance] as loop options (blocks validated; T converts frequency/decay blocks): the
/// plant's truth.
DisturbanceOptions disturbanceFromConfig(const Config& config, double T);
/// Builds every component from `config`. Throws ConfigError for inconsistent settings.
/// `load_progress` (may be empty) gets the number of entries read from a large recorded path.
Scenario buildScenario(const Config& config, const std::function<void(size_t)>& load_progress = {});
/// The configured reference; recorded paths (rawlog, text) append their repairs to `warnings`.
std::unique_ptr<Reference> buildReference(const Config& config, std::vector<std::string>& warnings,
                                          const std::function<void(size_t)>& load_progress = {});
/// A recorded path (reference.type = rawlog or text) as a reference.
std::unique_ptr<SampledReference> buildRecordedReference(
    const Config& config, std::vector<std::string>& warnings,
    const std::function<void(size_t)>& load_progress = {});
struct RunOutcome {
  std::vector<StepRecord> records;  ///< empty when runScenario streamed them to a sink
  Metrics metrics;
  std::vector<std::string> warnings;
};

/// Builds and runs the scenario; `progress` (may be empty) gets the fraction done. With a `sink`,
/// each step's record goes to it as the step finishes (solve_time_s zeroed when
/// output.record_timing = false, as in the metrics) and RunOutcome::records stays empty, so the
/// run's memory does not grow with its duration; without one, records holds the whole run.
RunOutcome runScenario(const Config& config, const std::function<void(double)>& progress = {},
                       const std::function<void(size_t)>& load_progress = {},
                       const StepSink& sink = {});

}  // namespace agtrack
