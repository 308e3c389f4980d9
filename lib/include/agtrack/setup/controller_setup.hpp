#pragma once
// The controller built from a validated Config: the feedback law ([controller], [mpc],
// [kanayama]), the observer ([observer]), the pose filter ([estimator]) and the actuator belief
// ([controller] assumed_*). It reads only the controller's beliefs, never the plant's truth
// (test ControllerWall.*); the scenario layer above adds the plant and the reference.

#include <memory>
#include <optional>
#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/disturbance/channel.hpp"
#include "agtrack/disturbance/exosystem.hpp"
#include "agtrack/io/config.hpp"
#include "agtrack/mpc/options.hpp"
#include "agtrack/observer/harmonic_observer.hpp"

namespace agtrack {

/// The nominal harmonic blocks of [disturbance] (without its plant-only terms).
std::vector<HarmonicBlock> disturbanceBlocksFromConfig(const Config& config, double T);

/// What the observer believes about the disturbance.
struct ObserverBelief {
  bool own = false;  ///< [observer] model = own (else the nominal blocks of [disturbance])
  std::vector<HarmonicBlock> blocks;
  DisturbanceChannel channel = DisturbanceChannel::kVelocity;
  Eigen::Vector2d direction{1.0, 1.0};  ///< B_u (velocity) or [1, 1] (error state)
  bool allow_unstable = false;          ///< blocks with spectral radius > 1 accepted
};
/// [observer] model: its own blocks, channel and direction, or [disturbance]'s nominal ones.
ObserverBelief observerBeliefFromConfig(const Config& config);
/// The observer of [observer], or none when disabled. Throws ConfigError (e.g. unobservable).
std::optional<HarmonicObserver> observerFromConfig(const Config& config,
                                                   const ObserverBelief& belief, int output_dim);

/// The robot's speed limits (robot.v_max, robot.w_max), which the controller is told.
Eigen::Vector2d robotLimitsFromConfig(const Config& config);

/// [mpc] as MpcOptions (u bounds default to the robot limits); validated.
MpcOptions mpcOptionsFromConfig(const Config& config);
/// The MPC feedback law of [mpc].
std::unique_ptr<Controller> buildMpcController(const Config& config);

/// The configured controller: the feedback law, wrapped with the observer's feed-forward when
/// [observer] enabled = true (u = u_m - u_d). It reads only the controller's beliefs ([controller],
/// [mpc], [kanayama], [observer]; [disturbance]'s nominal blocks for observer.model =
/// disturbance), never the plant's truth.
std::unique_ptr<Controller> buildController(const Config& config);

}  // namespace agtrack
