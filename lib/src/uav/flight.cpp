#include "agtrack/uav/flight.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "agtrack/model/types.hpp"

namespace agtrack {

namespace {

// Integration steps per logged sample; validate() guarantees an integer ratio >= 1.
int stepsPerSample(const FlightOptions& o) {
  return static_cast<int>(std::lround(o.integration_rate_hz / o.output_rate_hz));
}

void requirePositive(const std::string& name, double x) {
  if (!(std::isfinite(x) && x > 0.0)) {
    std::ostringstream os;
    os << "flight." << name << " = " << x << ": must be finite and > 0";
    throw std::invalid_argument(os.str());
  }
}

void applyGround(QuadrotorState& x) {
  if (x.p.z() >= 0.0) return;
  x.p.z() = 0.0;
  x.v.z() = std::max(x.v.z(), 0.0);
  x.v.head<2>().setZero();
}

void record(const QuadrotorState& x, const QuadrotorInput& u, const SetPoint& sp, double t,
            FlightLog& log) {
  log.positions.push_back({t, x.p.x(), x.p.y(), x.p.z()});
  log.setpoints.push_back(sp.p);
  log.thrust_n.push_back(u.thrust_n);
  log.tilt_rad.push_back(tiltAngle(x.R));
  log.yaw_rad.push_back(std::atan2(x.R(1, 0), x.R(0, 0)));
}

FlightControllerOptions controllerOptions(const FlightOptions& o) {
  FlightControllerOptions c;
  c.gains = o.gains;
  c.max_tilt_rad = o.max_tilt_deg * kPi / 180.0;
  c.yaw_mode = o.yaw_mode;
  c.fixed_yaw_rad = o.fixed_yaw_rad;
  return c;
}

}  // namespace

void FlightOptions::validate() const {
  params.validate();
  gains.validate();
  wind.validate();
  requirePositive("integration_rate_hz", integration_rate_hz);
  requirePositive("output_rate_hz", output_rate_hz);
  requirePositive("duration_s", duration_s);
  const double ratio = integration_rate_hz / output_rate_hz;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    std::ostringstream os;
    os << "flight.output_rate_hz = " << output_rate_hz
       << ": must divide flight.integration_rate_hz = " << integration_rate_hz;
    throw std::invalid_argument(os.str());
  }
  if (!(max_tilt_deg > 0.0 && max_tilt_deg < 90.0)) {
    std::ostringstream os;
    os << "flight.max_tilt_deg = " << max_tilt_deg << ": must be in (0, 90)";
    throw std::invalid_argument(os.str());
  }
  if (!std::isfinite(fixed_yaw_rad)) {
    throw std::invalid_argument("flight.fixed_yaw_rad: must be finite");
  }
}

double tiltAngle(const Eigen::Matrix3d& R) { return std::acos(std::clamp(R(2, 2), -1.0, 1.0)); }

FlightLog simulateFlight(const Mission& mission, const FlightOptions& options) {
  options.validate();
  const double dt = 1.0 / options.integration_rate_hz;
  const long steps = std::lround(std::ceil(options.duration_s / dt - 1e-9));
  const int per_sample = stepsPerSample(options);
  FlightController controller(options.params, controllerOptions(options));
  Wind wind(options.wind, options.seed);

  FlightLog log;
  const size_t samples = static_cast<size_t>(steps / per_sample) + 1;
  log.positions.reserve(samples);
  log.setpoints.reserve(samples);
  log.thrust_n.reserve(samples);
  log.tilt_rad.reserve(samples);
  log.yaw_rad.reserve(samples);

  Eigen::Vector3d ground = mission.start();
  ground.z() = 0.0;
  QuadrotorState x = QuadrotorState::atRest(ground);
  for (long k = 0;; ++k) {
    // t from the step count, not by accumulation, so long flights keep exact sample times.
    const double t = static_cast<double>(k) * dt;
    const SetPoint sp = mission.at(t);
    const QuadrotorInput u = controller.compute(x, sp);
    log.max_tilt_reached_rad = std::max(log.max_tilt_reached_rad, tiltAngle(x.R));
    log.max_thrust_reached_n = std::max(log.max_thrust_reached_n, u.thrust_n);
    if (k % per_sample == 0) record(x, u, sp, t, log);
    if (k == steps) break;
    // Noise is held over the step; the harmonics are sampled where RK4 evaluates.
    const Eigen::Vector3d noise = wind.drawNoise();
    const ExternalForceSamples f{wind.harmonicForce(t) + noise,
                                 wind.harmonicForce(t + 0.5 * dt) + noise,
                                 wind.harmonicForce(t + dt) + noise};
    x = quadrotorStep(x, u, options.params, dt, f);
    applyGround(x);
  }
  return log;
}

}  // namespace agtrack
