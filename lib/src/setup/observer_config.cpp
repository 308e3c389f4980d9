// Reading the observer's beliefs ([observer]) from a Config. With model = own nothing here reads
// [disturbance]; with model = disturbance only its nominal blocks, channel and B_u (never the
// plant-only terms: frequency_scale, bias, step, noise, unmodeled sinusoids).
#include <string>

#include "agtrack/setup/controller_setup.hpp"
#include "io/option_bindings.hpp"
#include "io/options_table.hpp"
#include "setup/harmonic_blocks.hpp"

namespace agtrack {

namespace {

DisturbanceChannel channelOf(const std::string& name) {
  return name == "velocity" ? DisturbanceChannel::kVelocity : DisturbanceChannel::kErrorState;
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
  const double T = simulationOptions(c).period_s;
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
    b.blocks = harmonicBlocksFromConfig(c, {"observer", false, true}, T);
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
    checkObservable(model, simulationOptions(c).period_s);  // messages in rad/s
    return HarmonicObserver(model, output_dim, observerOptionsFromConfig(c, belief.direction));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.source() + ": " + (belief.own ? ownModelMessage(e.what()) : e.what()));
  }
}

}  // namespace agtrack
