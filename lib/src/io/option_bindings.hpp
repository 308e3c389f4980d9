#pragma once
// The option rows bound to options structs (option_binding.hpp): one list per struct, used by
// the registry (options_table.cpp) and by the readers of the setup and scenario layers.

#include "agtrack/control/kanayama.hpp"
#include "agtrack/control/pose_estimator.hpp"
#include "agtrack/disturbance/plant_disturbance.hpp"
#include "agtrack/model/plant_options.hpp"
#include "agtrack/mpc/options.hpp"
#include "agtrack/observer/harmonic_observer.hpp"
#include "io/option_binding.hpp"
#include "io/run_options.hpp"

namespace agtrack {

/// [robot]: the plant's limits, actuators and odometry noise; unbound: x0, y0, theta0_deg (the
/// start pose, read like the reference's), a_max (the reference's feasibility check).
const OptionBindings<PlantOptions>& robotBindings();
/// [mpc]; unbound: preview, u_min, u_max (default: the robot's limits), feedforward.
const OptionBindings<MpcOptions>& mpcBindings();
/// [kanayama].
const OptionBindings<KanayamaGains>& kanayamaBindings();
/// [estimator]; unbound: type.
const OptionBindings<PoseEstimatorOptions>& estimatorBindings();
/// [observer]: the observer's own settings; unbound: enabled, its model (model, freq_radps,
/// decay_per_s, z, m, channel, b_u), innovation, min_abs_cos.
const OptionBindings<ObserverOptions>& observerBindings();
/// [disturbance]: the plant's channel and pose noise; unbound: the harmonic blocks (z,
/// freq_radps, decay_per_s, m, zeta0; setup/harmonic_blocks.hpp).
const OptionBindings<DisturbanceOptions>& disturbanceBindings();
/// [disturbance], after the harmonic blocks: the plant-only terms.
const OptionBindings<UnmodeledDisturbance>& unmodeledDisturbanceBindings();
/// [simulation].
const OptionBindings<SimulationOptions>& simulationBindings();
/// [controller] (the Kanayama gains are [kanayama]).
const OptionBindings<ControllerOptions>& controllerBindings();
/// [metrics].
const OptionBindings<MetricsOptions>& metricsBindings();
/// [output].
const OptionBindings<OutputOptions>& outputBindings();
/// [reference]; `file` is read as a path relative to the config file's folder.
const OptionBindings<ReferenceOptions>& referenceBindings();
/// [uav].
const OptionBindings<UavOptions>& uavBindings();
/// [live].
const OptionBindings<LiveOptions>& liveBindings();

/// The struct `bindings` fill from `config`.
template <class S>
S readOptions(const Config& config, const OptionBindings<S>& bindings) {
  S s{};
  bindings.read(config, s);
  return s;
}

inline SimulationOptions simulationOptions(const Config& c) {
  return readOptions(c, simulationBindings());
}
inline ControllerOptions controllerOptions(const Config& c) {
  return readOptions(c, controllerBindings());
}
inline MetricsOptions metricsOptions(const Config& c) { return readOptions(c, metricsBindings()); }
inline OutputOptions outputOptions(const Config& c) { return readOptions(c, outputBindings()); }
inline ReferenceOptions referenceOptions(const Config& c) {
  return readOptions(c, referenceBindings());
}
inline UavOptions uavOptions(const Config& c) { return readOptions(c, uavBindings()); }
inline LiveOptions liveOptions(const Config& c) { return readOptions(c, liveBindings()); }

}  // namespace agtrack
