// Reading [disturbance] (the plant's truth) from a Config.
#include <string>

#include "agtrack/sim/scenario.hpp"

namespace agtrack {

namespace {

UnmodeledDisturbance unmodeledFromConfig(const Config& c) {
  const std::string s = "disturbance";
  UnmodeledDisturbance u;
  u.frequency_scale = c.getDouble(s, "frequency_scale");
  u.bias = c.getVector(s, "bias");
  u.step_time_s = c.getDouble(s, "step_time_s");
  u.step = c.getVector(s, "step");
  u.noise_std = c.getVector(s, "noise_std");
  u.noise_bandwidth_hz = c.getDouble(s, "noise_bandwidth_hz");
  if (c.isSet(s, "unmodeled_freq_radps")) {
    u.unmodeled_freq_radps = c.getVector(s, "unmodeled_freq_radps");
  }
  if (c.isSet(s, "unmodeled_amplitude")) {
    u.unmodeled_amplitude = c.getVector(s, "unmodeled_amplitude");
  }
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
  d.enabled = c.getBool("disturbance", "enabled");
  d.channel = c.getString("disturbance", "channel") == "velocity" ? DisturbanceChannel::kVelocity
                                                                  : DisturbanceChannel::kErrorState;
  d.B_u = c.getVector("disturbance", "b_u");
  d.allow_unstable = c.getBool("disturbance", "allow_unstable");
  d.pose_noise_xy_m = c.getDouble("disturbance", "pose_noise_xy_m");
  d.pose_noise_theta_rad = c.getDouble("disturbance", "pose_noise_theta_rad");
  d.seed = static_cast<std::uint64_t>(c.getInt("simulation", "seed"));
  d.blocks = disturbanceBlocksFromConfig(c, T);
  d.unmodeled = unmodeledFromConfig(c);
  if (d.enabled && d.blocks.empty()) {
    throw ConfigError(c.source() +
                      " [disturbance] enabled = true but no block is defined "
                      "(z1/m1 or freq_radps_1/m1, ...)");
  }
  try {
    Exosystem check(d.blocks, d.allow_unstable);  // validates now, with the config's name
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.source() + ": " + e.what());
  }
  return d;
}

}  // namespace agtrack
