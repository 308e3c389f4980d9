// The nominal harmonic blocks of [disturbance] (z/m or freq_radps/decay_per_s/m, zeta0): the
// plant's blocks and, with observer.model = disturbance, the observer's belief.
#include <string>

#include "agtrack/setup/controller_setup.hpp"
#include "io/options_table.hpp"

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

}  // namespace

std::vector<HarmonicBlock> disturbanceBlocksFromConfig(const Config& c, double T) {
  std::vector<HarmonicBlock> blocks;
  for (int i = 1; i <= kMaxHarmonicBlocks; ++i) {
    if (blockMentioned(c, i)) blocks.push_back(blockFromConfig(c, i, T));
  }
  return blocks;
}

}  // namespace agtrack
