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
/// The nominal harmonic blocks of [disturbance] (without its plant-only terms).
std::vector<HarmonicBlock> disturbanceBlocksFromConfig(const Config& config, double T);

/// What the observer believes about the disturbance.
struct ObserverBelief {
  bool own = false;  ///< [observer] model = own (else the nominal blocks of [disturbance])
  std::vector<HarmonicBlock> blocks;
  DisturbanceChannel channel = DisturbanceChannel::kVelocity;
  Eigen::Vector2d direction{1.0, 1.0};  ///< B_u (velocity) or [1, 1] (error state)
};
/// [observer] model: its own blocks, channel and direction, or [disturbance]'s nominal ones.
ObserverBelief observerBeliefFromConfig(const Config& config);
/// The observer of [observer], or none when disabled. Throws ConfigError (e.g. unobservable).
std::optional<HarmonicObserver> observerFromConfig(const Config& config,
                                                   const ObserverBelief& belief, int output_dim);

/// [mpc] as MpcOptions (u bounds default to the robot limits); validated.
MpcOptions mpcOptionsFromConfig(const Config& config);
/// The MPC feedback law of [mpc].
std::unique_ptr<Controller> buildMpcController(const Config& config);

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
/// The configured controller: the feedback law, wrapped with the observer's feed-forward when
/// [observer] enabled = true (u = u_m - u_d). It reads only the controller's beliefs ([controller],
/// [mpc], [kanayama], [observer]; [disturbance]'s nominal blocks for observer.model =
/// disturbance), never the plant's truth.
std::unique_ptr<Controller> buildController(const Config& config);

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
