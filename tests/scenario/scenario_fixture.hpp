#pragma once
// Setup shared by the closed-loop scenario tests: the shipped configs and the steady-state
// error of a run with and without the observer.

#include <string>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack::test {

/// config/<name> of the source tree.
inline Config shipped(const std::string& name) {
  return Config::fromFile(std::string(AGTRACK_SOURCE_DIR) + "/config/" + name);
}

/// Steady-state rms position error of one run of `c` [m].
inline double ssError(const Config& c) {
  return runScenario(c).metrics.get("rms_position_error_m_ss");
}

/// `c` with the observer off: the same controller without compensation.
inline Config mpcAlone(Config c) {
  c.set("observer.enabled=false");
  return c;
}

}  // namespace agtrack::test
