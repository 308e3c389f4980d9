// The harmonic blocks of [disturbance] (the plant's nominal blocks and, with observer.model =
// disturbance, the observer's belief) and of [observer] with model = own.
#include "setup/harmonic_blocks.hpp"

#include <string>

#include "agtrack/setup/controller_setup.hpp"
#include "io/options_table.hpp"

namespace agtrack {

namespace {

std::string count(Eigen::Index n, const char* what) { return std::to_string(n) + " " + what; }

// The per-block rows of `key` (N x 2), or `fallback` in every row when the key is not set.
Eigen::MatrixXd blockRows(const Config& c, const std::string& where, const std::string& section,
                          const char* key, Eigen::Index n, const Eigen::RowVector2d& fallback) {
  if (!c.isSet(section, key)) return fallback.replicate(n, 1);
  const Eigen::MatrixXd rows = c.getMatrix(section, key);
  if (rows.rows() != n) {
    throw ConfigError(where + key + " has " + count(rows.rows(), "rows") + " but the model has " +
                      count(n, "blocks") + " (one row each)");
  }
  return rows;
}

}  // namespace

std::vector<HarmonicBlock> harmonicBlocksFromConfig(const Config& c, const HarmonicBlockKeys& keys,
                                                    double T) {
  const std::string& s = keys.section;
  const std::string where = c.source() + " [" + s + "] ";
  const bool has_f = c.isSet(s, "freq_radps"), has_z = c.isSet(s, "z");
  if (keys.required && has_f == has_z) {
    throw ConfigError(where + "model = own needs exactly one of freq_radps or z");
  }
  if (has_f && has_z) throw ConfigError(where + "give either freq_radps or z, not both");
  if (c.isSet(s, "decay_per_s") && !has_f) {
    throw ConfigError(where + "decay_per_s needs freq_radps (a block given by z has no decay)");
  }
  if (!has_f && !has_z) {
    for (const char* key : {"m", "zeta0"}) {
      if (keys.plant && c.isSet(s, key)) {
        throw ConfigError(where + key + " is set but no block is: give freq_radps or z");
      }
    }
    return {};
  }
  const Eigen::VectorXd f = has_f ? c.getVector(s, "freq_radps") : Eigen::VectorXd();
  const Eigen::MatrixXd z = has_z ? c.getMatrix(s, "z") : Eigen::MatrixXd();
  if (z.rows() % 2 != 0) {
    throw ConfigError(where + "z has " + count(z.rows(), "rows") +
                      ": expected the 2x2 blocks stacked (2 rows each)");
  }
  const Eigen::Index n = has_f ? f.size() : z.rows() / 2;
  if (n > kMaxHarmonicBlocks) {
    throw ConfigError(where + "the model has " + count(n, "blocks") + "; at most " +
                      std::to_string(kMaxHarmonicBlocks));
  }
  if (keys.plant && !c.isSet(s, "m")) {
    throw ConfigError(where + "m is missing: one output row M_i per block");
  }
  const Eigen::MatrixXd m = blockRows(c, where, s, "m", n, Eigen::RowVector2d(1.0, 0.0));
  const Eigen::MatrixXd zeta0 =
      keys.plant ? blockRows(c, where, s, "zeta0", n, Eigen::RowVector2d(0.05, 0.0))
                 : Eigen::MatrixXd::Zero(n, 2);
  std::vector<HarmonicBlock> blocks;
  if (has_f) {
    Eigen::VectorXd decay = Eigen::VectorXd::Zero(n);
    if (c.isSet(s, "decay_per_s")) {
      decay = c.getVector(s, "decay_per_s");
      if (decay.size() != n) {
        throw ConfigError(where + "decay_per_s has " + count(decay.size(), "entries") +
                          " but freq_radps has " + std::to_string(n));
      }
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      blocks.push_back(
          harmonicFromFrequency(f(i), decay(i), T, m.row(i), zeta0.row(i).transpose()));
    }
    return blocks;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    HarmonicBlock b;
    b.Z = z.block<2, 2>(2 * i, 0);
    b.M = m.row(i);
    b.zeta0 = zeta0.row(i).transpose();
    blocks.push_back(b);
  }
  return blocks;
}

std::vector<HarmonicBlock> disturbanceBlocksFromConfig(const Config& c, double T) {
  return harmonicBlocksFromConfig(c, {"disturbance", true, false}, T);
}

}  // namespace agtrack
