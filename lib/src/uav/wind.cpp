#include "agtrack/uav/wind.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace agtrack {

namespace {

std::string str(const Eigen::Vector3d& a) {
  std::ostringstream os;
  os << "(" << a(0) << ", " << a(1) << ", " << a(2) << ")";
  return os.str();
}

}  // namespace

void WindOptions::validate() const {
  if (!(noise_std_n.allFinite() && (noise_std_n.array() >= 0.0).all())) {
    throw std::invalid_argument("wind.noise_std_n = " + str(noise_std_n) +
                                ": every component must be finite and >= 0");
  }
  for (size_t i = 0; i < harmonics.size(); ++i) {
    const WindHarmonic& h = harmonics[i];
    const std::string name = "wind.harmonics[" + std::to_string(i) + "].";
    if (!h.amplitude_n.allFinite()) {
      throw std::invalid_argument(name + "amplitude_n = " + str(h.amplitude_n) +
                                  ": must be finite");
    }
    if (!(std::isfinite(h.omega_rad_s) && h.omega_rad_s >= 0.0)) {
      std::ostringstream os;
      os << name << "omega_rad_s = " << h.omega_rad_s << ": must be finite and >= 0";
      throw std::invalid_argument(os.str());
    }
    if (!h.phase_rad.allFinite()) {
      throw std::invalid_argument(name + "phase_rad = " + str(h.phase_rad) + ": must be finite");
    }
  }
}

bool WindOptions::active() const {
  if ((noise_std_n.array() > 0.0).any()) return true;
  for (const WindHarmonic& h : harmonics) {
    if ((h.amplitude_n.array() != 0.0).any()) return true;
  }
  return false;
}

Wind::Wind(const WindOptions& options, unsigned seed)
    : options_(options), has_noise_((options.noise_std_n.array() > 0.0).any()), rng_(seed) {
  options_.validate();
}

Eigen::Vector3d Wind::harmonicForce(double t) const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const WindHarmonic& h : options_.harmonics) {
    for (int i = 0; i < 3; ++i)
      f(i) += h.amplitude_n(i) * std::sin(h.omega_rad_s * t + h.phase_rad(i));
  }
  return f;
}

Eigen::Vector3d Wind::drawNoise() {
  if (!has_noise_) return Eigen::Vector3d::Zero();
  // Three draws every call, even on axes with zero std, so one axis' setting does not shift
  // the random sequence seen by the others.
  Eigen::Vector3d n;
  for (int i = 0; i < 3; ++i) n(i) = normal_(rng_);
  return options_.noise_std_n.cwiseProduct(n);
}

}  // namespace agtrack
