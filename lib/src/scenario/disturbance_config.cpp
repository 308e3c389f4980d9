// Reading [disturbance] (the plant's truth) from a Config.
#include <string>

#include "agtrack/sim/scenario.hpp"
#include "io/option_bindings.hpp"

namespace agtrack {

namespace {

UnmodeledDisturbance unmodeledFromConfig(const Config& c) {
  UnmodeledDisturbance u;
  unmodeledDisturbanceBindings().read(c, u);
  try {
    u.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.source() + ": " + e.what());
  }
  return u;
}

}  // namespace

DisturbanceOptions disturbanceFromConfig(const Config& c, double T) {
  DisturbanceOptions d;
  disturbanceBindings().read(c, d);
  d.seed = static_cast<std::uint64_t>(simulationOptions(c).seed);
  d.blocks = disturbanceBlocksFromConfig(c, T);
  d.unmodeled = unmodeledFromConfig(c);
  if (d.enabled && d.blocks.empty()) {
    throw ConfigError(c.source() +
                      " [disturbance] enabled = true but no block is defined "
                      "(freq_radps or z, with m)");
  }
  try {
    Exosystem check(d.blocks, d.allow_unstable);  // validates now, with the config's name
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.source() + ": " + e.what());
  }
  return d;
}

}  // namespace agtrack
