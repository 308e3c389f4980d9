// The controller from a Config: feedback law, observer, pose filter and actuator belief.
#include "agtrack/setup/controller_setup.hpp"

#include <algorithm>
#include <cmath>

#include "agtrack/control/hybrid.hpp"
#include "agtrack/control/kanayama.hpp"
#include "io/option_bindings.hpp"

namespace agtrack {

namespace {

// The one-step model of the observer's innovation. The pose model is exact for a disturbance in
// the velocity channel; the paper's polar model (eq. 12) ignores the target's motion (erratum 3),
// which then biases d_hat, but it is where an error-state disturbance is defined.
ObserverModel observerModel(const Config& c, const ObserverBelief& belief) {
  const std::string innovation = c.getString("observer", "innovation");
  const bool error_state = belief.channel == DisturbanceChannel::kErrorState;
  if (innovation == "pose" && error_state) {
    throw ConfigError(c.source() +
                      " [observer] innovation = pose: an error-state disturbance (channel = "
                      "error_state) enters the polar error, not the pose; use polar or auto");
  }
  if (innovation == "polar" || (innovation == "auto" && error_state)) return ObserverModel::kPolar;
  return ObserverModel::kUnicycle;
}

// [controller] assumed_*: the controller's belief about the actuators (never robot.*).
ActuatorBelief actuatorBeliefFromConfig(const Config& c) {
  ActuatorBelief b;
  const ControllerOptions belief = controllerOptions(c);
  b.lag_tau_s = belief.assumed_lag_tau_s;
  const double T = simulationOptions(c).period_s;
  const double delay = belief.assumed_delay_s;
  const double steps = std::round(delay / T);
  if (std::abs(delay - steps * T) > 1e-9 * std::max(1.0, delay / T)) {
    throw ConfigError(c.source() + " [controller] assumed_delay_s = " + std::to_string(delay) +
                      ": must be a multiple of simulation.period_s = " + std::to_string(T) +
                      " (the predictor works in control periods)");
  }
  b.delay_steps = static_cast<int>(steps);
  return b;
}

}  // namespace

std::unique_ptr<Controller> buildController(const Config& c) {
  const bool mpc = controllerOptions(c).type == ControllerType::kMpc;
  const double T = simulationOptions(c).period_s;
  std::unique_ptr<Controller> feedback;
  if (mpc) {
    feedback = buildMpcController(c);
  } else {
    KanayamaGains g;
    kanayamaBindings().read(c, g);
    feedback = std::make_unique<KanayamaController>(g);
  }
  const ObserverBelief belief = observerBeliefFromConfig(c);
  const ObserverModel model = observerModel(c, belief);
  auto observer = observerFromConfig(c, belief, model == ObserverModel::kPolar ? 2 : 3);
  CompensationOptions co;
  co.actuator = actuatorBeliefFromConfig(c);
  co.estimate_pose = c.getString("estimator", "type") == "kalman";
  estimatorBindings().read(c, co.estimator);
  if (!observer && co.actuator.ideal() && !co.estimate_pose) return feedback;
  co.model = model;
  co.channel = belief.channel;
  co.min_abs_cos = c.getDouble("observer", "min_abs_cos");
  if (mpc && c.getString("mpc", "feedforward") == "planned") {
    const MpcOptions mo = mpcOptionsFromConfig(c);
    co.feedforward = FeedforwardMode::kPlanned;
    co.horizon = mo.horizon;
    co.steps_per_prediction = static_cast<int>(std::lround(mo.predictionPeriod(T) / T));
  }
  try {
    return std::make_unique<HybridController>(std::move(feedback), std::move(observer), co, T);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.source() + ": " + e.what());
  }
}

}  // namespace agtrack
