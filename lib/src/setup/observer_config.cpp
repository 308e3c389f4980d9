// Reading the observer's beliefs ([observer]) from a Config. With model = own nothing here reads
// [disturbance]; with model = disturbance only its nominal blocks, channel and B_u (never the
// plant-only terms: frequency_scale, bias, step, noise, unmodeled sinusoids).
#include <string>

#include "agtrack/setup/controller_setup.hpp"
#include "io/option_bindings.hpp"
#include "io/options_table.hpp"

namespace agtrack {

namespace {

DisturbanceChannel channelOf(const std::string& name) {
  return name == "velocity" ? DisturbanceChannel::kVelocity : DisturbanceChannel::kErrorState;
}

std::vector<HarmonicBlock> ownFrequencyBlocks(const Config& c, double T, const Eigen::MatrixXd& m) {
  const std::string where = c.source() + " [observer] ";
  const Eigen::VectorXd f = c.getVector("observer", "freq_radps");
  Eigen::VectorXd decay = Eigen::VectorXd::Zero(f.size());
  if (c.isSet("observer", "decay_per_s")) {
    decay = c.getVector("observer", "decay_per_s");
    if (decay.size() != f.size()) {
      throw ConfigError(where + "decay_per_s has " + std::to_string(decay.size()) +
                        " entries but freq_radps has " + std::to_string(f.size()));
    }
  }
  std::vector<HarmonicBlock> blocks;
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    blocks.push_back(harmonicFromFrequency(f(i), decay(i), T, m.row(i), Eigen::Vector2d::Zero()));
  }
  return blocks;
}

std::vector<HarmonicBlock> ownMatrixBlocks(const Config& c, const Eigen::MatrixXd& m) {
  const Eigen::MatrixXd z = c.getMatrix("observer", "z");
  std::vector<HarmonicBlock> blocks(static_cast<size_t>(z.rows() / 2));
  for (size_t i = 0; i < blocks.size(); ++i) {
    blocks[i].Z = z.block<2, 2>(2 * static_cast<Eigen::Index>(i), 0);
    blocks[i].M = m.row(static_cast<Eigen::Index>(i));
  }
  return blocks;
}

// model = own: frequency/decay or stacked Z, with M rows (default [1 0]).
std::vector<HarmonicBlock> ownBlocks(const Config& c, double T) {
  const std::string where = c.source() + " [observer] ";
  const bool has_f = c.isSet("observer", "freq_radps"), has_z = c.isSet("observer", "z");
  if (has_f == has_z) {
    throw ConfigError(where + "model = own needs exactly one of freq_radps or z");
  }
  if (c.isSet("observer", "decay_per_s") && !has_f) {
    throw ConfigError(where + "decay_per_s goes with freq_radps, not with z");
  }
  if (has_z && c.getMatrix("observer", "z").rows() % 2 != 0) {
    throw ConfigError(where + "z has " + std::to_string(c.getMatrix("observer", "z").rows()) +
                      " rows: expected the 2x2 blocks stacked (2 rows each)");
  }
  const Eigen::Index n = has_f ? c.getVector("observer", "freq_radps").size()
                               : c.getMatrix("observer", "z").rows() / 2;
  if (n > kMaxHarmonicBlocks) {
    throw ConfigError(where + "model = own has " + std::to_string(n) + " blocks; at most " +
                      std::to_string(kMaxHarmonicBlocks));
  }
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, 2);
  m.col(0).setOnes();
  if (c.isSet("observer", "m")) {
    m = c.getMatrix("observer", "m");
    if (m.rows() != n) {
      throw ConfigError(where + "m has " + std::to_string(m.rows()) + " rows but the model has " +
                        std::to_string(n) + " blocks (one row M_i each)");
    }
  }
  return has_f ? ownFrequencyBlocks(c, T, m) : ownMatrixBlocks(c, m);
}

ObserverOptions observerOptionsFromConfig(const Config& c, const Eigen::Vector2d& direction) {
  ObserverOptions o;
  observerBindings().read(c, o);
  o.direction = direction;
  return o;
}

// Messages of the model checks name [disturbance] blocks; for an own model they are [observer]'s.
std::string ownModelMessage(std::string msg) {
  for (const std::string from : {"disturbance.block", "disturbance blocks"}) {
    const auto at = msg.find(from);
    if (at != std::string::npos) msg.replace(at, from.size(), "observer model block");
  }
  return msg;
}

}  // namespace

ObserverBelief observerBeliefFromConfig(const Config& c) {
  ObserverBelief b;
  const double T = c.getDouble("simulation", "period_s");
  if (c.getString("observer", "model") == "disturbance") {
    b.blocks = disturbanceBlocksFromConfig(c, T);
    // Its channel, direction and stability rule only, never the plant-only terms.
    DisturbanceOptions nominal;
    disturbanceBindings().readOnly(c, {"channel", "b_u", "allow_unstable"}, nominal);
    b.channel = nominal.channel;
    b.direction = nominal.B_u;
    b.allow_unstable = nominal.allow_unstable;
  } else {
    b.own = true;
    b.blocks = ownBlocks(c, T);
    b.channel = channelOf(c.getString("observer", "channel"));
    b.direction = c.getVector("observer", "b_u");
  }
  // The error state receives d in e and theta_e alike (paper eq. 7: D = [1, 1]).
  if (b.channel == DisturbanceChannel::kErrorState) b.direction = Eigen::Vector2d::Ones();
  return b;
}

std::optional<HarmonicObserver> observerFromConfig(const Config& c, const ObserverBelief& belief,
                                                   int output_dim) {
  if (!c.getBool("observer", "enabled")) return std::nullopt;
  if (belief.blocks.empty()) {
    throw ConfigError(c.source() + (belief.own
                                        ? " [observer] model = own has no block"
                                        : " [observer] enabled = true needs the disturbance blocks "
                                          "(the observer's exosystem model) in [disturbance], or "
                                          "[observer] model = own"));
  }
  try {
    const Exosystem model(belief.blocks, belief.allow_unstable);
    checkObservable(model, c.getDouble("simulation", "period_s"));  // messages in rad/s
    return HarmonicObserver(model, output_dim, observerOptionsFromConfig(c, belief.direction));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.source() + ": " + (belief.own ? ownModelMessage(e.what()) : e.what()));
  }
}

}  // namespace agtrack
