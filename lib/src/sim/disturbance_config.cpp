// Reading [disturbance] (the plant's truth) from a Config.
#include <string>

#include "../io/options_table.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {

namespace {

HarmonicBlock blockFromConfig(const Config& c, int i, double T) {
  const std::string n = std::to_string(i);
  const std::string where = c.source() + " [disturbance] block " + n;
  const bool has_z = c.isSet("disturbance", "z" + n);
  const bool has_f = c.isSet("disturbance", "freq_radps_" + n);
  if (has_z && has_f) throw ConfigError(where + ": give either z" + n + " or freq_radps_" + n);
  if (!c.isSet("disturbance", "m" + n)) throw ConfigError(where + ": m" + n + " is missing");
  const Eigen::VectorXd m = c.getVector("disturbance", "m" + n);
  const Eigen::Vector2d zeta0 = c.isSet("disturbance", "zeta0_" + n)
                                    ? Eigen::Vector2d(c.getVector("disturbance", "zeta0_" + n))
                                    : Eigen::Vector2d(0.05, 0.0);
  if (has_f) {
    const double decay = c.isSet("disturbance", "decay_per_s_" + n)
                             ? c.getDouble("disturbance", "decay_per_s_" + n)
                             : 0.0;
    return harmonicFromFrequency(c.getDouble("disturbance", "freq_radps_" + n), decay, T,
                                 m.transpose(), zeta0);
  }
  HarmonicBlock b;
  b.Z = c.getMatrix("disturbance", "z" + n);
  b.M = m.transpose();
  b.zeta0 = zeta0;
  return b;
}

bool blockMentioned(const Config& c, int i) {
  const std::string n = std::to_string(i);
  for (const char* stem : {"z", "freq_radps_", "decay_per_s_", "m", "zeta0_"}) {
    if (c.isSet("disturbance", stem + n)) return true;
  }
  return false;
}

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

std::vector<HarmonicBlock> disturbanceBlocksFromConfig(const Config& c, double T) {
  std::vector<HarmonicBlock> blocks;
  for (int i = 1; i <= kMaxHarmonicBlocks; ++i) {
    if (blockMentioned(c, i)) blocks.push_back(blockFromConfig(c, i, T));
  }
  return blocks;
}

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
