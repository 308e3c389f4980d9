#include "agtrack/disturbance/plant_disturbance.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "agtrack/model/types.hpp"

namespace agtrack {

namespace {

[[noreturn]] void fail(const char* key, const std::string& rule) {
  throw std::invalid_argument(std::string("disturbance.") + key + ": " + rule);
}

bool finite2(const Eigen::Vector2d& v) { return v.allFinite(); }

}  // namespace

void UnmodeledDisturbance::validate() const {
  if (!(std::isfinite(frequency_scale) && frequency_scale > 0.0)) {
    fail("frequency_scale", "must be finite and > 0");
  }
  if (!finite2(bias)) fail("bias", "must be finite");
  if (!(std::isfinite(step_time_s) && step_time_s >= 0.0)) {
    fail("step_time_s", "must be finite and >= 0");
  }
  if (!finite2(step)) fail("step", "must be finite");
  if (!finite2(noise_std) || (noise_std.array() < 0.0).any()) {
    fail("noise_std", "must be finite and >= 0");
  }
  if (!(std::isfinite(noise_bandwidth_hz) && noise_bandwidth_hz > 0.0)) {
    fail("noise_bandwidth_hz", "must be finite and > 0");
  }
  if (unmodeled_freq_radps.size() != unmodeled_amplitude.size()) {
    fail("unmodeled_amplitude", "has " + std::to_string(unmodeled_amplitude.size()) +
                                    " entries but unmodeled_freq_radps has " +
                                    std::to_string(unmodeled_freq_radps.size()) +
                                    " (one amplitude per frequency)");
  }
  if (!unmodeled_freq_radps.allFinite() || (unmodeled_freq_radps.array() < 0.0).any()) {
    fail("unmodeled_freq_radps", "must be finite and >= 0");
  }
  if (!unmodeled_amplitude.allFinite()) fail("unmodeled_amplitude", "must be finite");
}

bool UnmodeledDisturbance::neutral() const {
  return frequency_scale == 1.0 && bias.isZero(0.0) && step.isZero(0.0) && noise_std.isZero(0.0) &&
         unmodeled_freq_radps.size() == 0;
}

HarmonicBlock scaleBlockFrequency(const HarmonicBlock& block, double scale) {
  if (!(std::isfinite(scale) && scale > 0.0)) {
    throw std::invalid_argument("scaleBlockFrequency: scale must be finite and > 0");
  }
  const BlockRotation r = rotationForm(block.Z);
  if (scale == 1.0 || !r.oscillates) return block;  // real eigenvalues: nothing oscillates
  const double theta = r.theta * scale;
  Eigen::Matrix2d R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  HarmonicBlock out = block;
  out.Z = r.T * (r.rho * R) * r.T.inverse();
  return out;
}

namespace {

std::vector<HarmonicBlock> scaled(const std::vector<HarmonicBlock>& blocks, double scale) {
  std::vector<HarmonicBlock> out;
  out.reserve(blocks.size());
  for (const auto& b : blocks) out.push_back(scaleBlockFrequency(b, scale));
  return out;
}

}  // namespace

PlantDisturbance::PlantDisturbance(const std::vector<HarmonicBlock>& blocks, bool allow_unstable,
                                   const Eigen::Vector2d& direction,
                                   const UnmodeledDisturbance& extra, double T, std::uint64_t seed)
    : exo_((extra.validate(), scaled(blocks, extra.frequency_scale)), allow_unstable),
      direction_(direction),
      extra_(extra),
      T_(T),
      rng_(seed ^ 0xd15ea5e5ULL) {
  if (!(std::isfinite(T) && T > 0.0)) {
    throw std::invalid_argument("PlantDisturbance: T must be finite and > 0");
  }
  noise_a_ = std::exp(-2.0 * kPi * extra_.noise_bandwidth_hz * T);
  noise_b_ = std::sqrt(1.0 - noise_a_ * noise_a_);
  if (!extra_.noise_std.isZero(0.0)) {
    for (int c = 0; c < 2; ++c) noise_(c) = extra_.noise_std(c) * normal_(rng_);
  }
  evaluate();
}

void PlantDisturbance::evaluate() {
  const double t = static_cast<double>(k_) * T_;
  scalar_ = exo_.output();
  for (Eigen::Index i = 0; i < extra_.unmodeled_freq_radps.size(); ++i) {
    scalar_ += extra_.unmodeled_amplitude(i) * std::sin(extra_.unmodeled_freq_radps(i) * t);
  }
  channel_ = direction_ * scalar_ + extra_.bias + noise_;
  if (t >= extra_.step_time_s - 1e-9 * T_) channel_ += extra_.step;
}

void PlantDisturbance::step() {
  exo_.step();
  if (!extra_.noise_std.isZero(0.0)) {
    for (int c = 0; c < 2; ++c) {
      noise_(c) = noise_a_ * noise_(c) + noise_b_ * extra_.noise_std(c) * normal_(rng_);
    }
  }
  ++k_;
  evaluate();
}

}  // namespace agtrack
