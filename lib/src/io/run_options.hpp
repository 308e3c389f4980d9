#pragma once
// The options of a run that belong to no model: the clock and seed ([simulation]), which
// controller runs and what it believes of the actuators ([controller]), the metrics window
// ([metrics]) and the outputs ([output]). Bound to their rows in io/option_bindings.cpp; the
// defaults here are the documented ones (doc/options.md is printed from them).

namespace agtrack {

struct SimulationOptions {
  double period_s = 0.02;  ///< control period T [s]
  double duration_s = 60;  ///< simulated time [s]
  int seed = 1;            ///< seed of every random draw
};

enum class ControllerType { kKanayama, kMpc };

struct ControllerOptions {
  ControllerType type = ControllerType::kKanayama;
  double assumed_lag_tau_s = 0;  ///< the actuator lag the controller believes in [s]
  double assumed_delay_s = 0;    ///< the command delay it believes in [s]
};

struct MetricsOptions {
  double steady_state_start_s = 30;           ///< start of the *_ss window [s]
  bool compare_without_compensation = false;  ///< also run without the observer
};

struct OutputOptions {
  bool rawlog = true;
  bool plots = true;
  bool variant_plots = false;
  bool record_timing = true;
};

}  // namespace agtrack
