// reference.type = quadrotor: fly the simulated UAV, project its flight onto the ground and turn
// it into an AMR reference (sec. 2.1, eq. 2).
#include <cmath>

#include "agtrack/io/path_loader.hpp"
#include "agtrack/sim/scenario.hpp"
#include "agtrack/uav/flight.hpp"
#include "io/option_bindings.hpp"

namespace agtrack {

namespace {

Mission missionFromOptions(const UavOptions& u) {
  TakeoffOptions take;
  take.altitude_m = u.altitude_m;
  take.climb_rate = u.climb_rate_mps;
  take.hover_s = u.hover_s;
  const Eigen::Vector2d center(u.center_x, u.center_y);
  if (u.mission == UavMissionType::kCircle) {
    CircleOptions o;
    o.center = center;
    o.radius_m = u.radius_m;
    o.speed = u.speed_mps;
    o.laps = u.laps;
    o.max_accel = u.max_accel_mps2;
    return Mission::circle(take, o);
  }
  if (u.mission == UavMissionType::kFigure8) {
    Figure8Options o;
    o.center = center;
    o.half_width_m = u.half_width_m;
    o.period_s = u.period_s;
    o.laps = u.laps;
    return Mission::figure8(take, o);
  }
  if (u.mission == UavMissionType::kWaypoints) {
    WaypointOptions o;
    for (Eigen::Index i = 0; i < u.waypoints.rows(); ++i) {
      o.waypoints.emplace_back(u.waypoints.row(i).transpose());
    }
    o.cruise_speed = u.speed_mps;
    o.max_accel = u.max_accel_mps2;
    o.dwell_s = u.dwell_s;
    return Mission::waypoints(take, o);
  }
  return Mission::hover(center, take);
}

FlightOptions flightOptionsFrom(const Config& c, const UavOptions& u, const SimulationOptions& sim,
                                double duration_s) {
  FlightOptions f;
  f.params.mass_kg = u.mass_kg;
  f.params.max_thrust_n = 2.5 * f.params.mass_kg * f.params.gravity;  // thrust-to-weight 2.5
  f.integration_rate_hz = u.integration_rate_hz;
  f.output_rate_hz = u.output_rate_hz;
  f.duration_s = duration_s;
  f.seed = static_cast<unsigned>(sim.seed);
  f.max_tilt_deg = u.max_tilt_deg;
  f.yaw_mode = u.yaw == UavYaw::kFixed ? YawMode::kFixed : YawMode::kFaceTravel;
  // Multi-harmonic wind (eq. 14 style): one row of amplitudes per frequency.
  const Eigen::MatrixXd& amp = u.wind_amplitude_n;
  const Eigen::VectorXd omega = u.wind_omega_radps.reshaped();
  if (amp.rows() != omega.size()) {
    throw ConfigError(c.source() + " [uav] wind_amplitude_n has " + std::to_string(amp.rows()) +
                      " rows but wind_omega_radps " + std::to_string(omega.size()) +
                      " frequencies: give one frequency per row");
  }
  for (Eigen::Index i = 0; i < amp.rows(); ++i) {
    if (amp.row(i).norm() == 0.0) continue;
    WindHarmonic h;
    h.amplitude_n = amp.row(i).transpose();
    h.omega_rad_s = omega(i);
    f.wind.harmonics.push_back(h);
  }
  f.wind.noise_std_n = u.wind_noise_std_n;
  return f;
}

}  // namespace

std::unique_ptr<SampledReference> buildQuadrotorReference(const Config& c,
                                                          std::vector<std::string>& warnings) {
  const UavOptions u = uavOptions(c);
  const double integration = u.integration_rate_hz;
  const double output = u.output_rate_hz;
  const double ratio = integration / output;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1) {
    throw ConfigError(c.source() + " [uav] output_rate_hz = " + std::to_string(output) +
                      ": must divide integration_rate_hz = " + std::to_string(integration));
  }
  // Fly past the end of the run so the MPC preview (up to a few seconds) stays defined.
  const SimulationOptions sim = simulationOptions(c);
  const double duration = sim.duration_s + 10.0;
  if (duration * output > static_cast<double>(kMaxPathSamples)) {
    throw ConfigError(c.source() + " [uav] output_rate_hz = " + std::to_string(output) +
                      " over (simulation.duration_s + 10 s) logs " +
                      std::to_string(std::llround(duration * output)) + " samples, more than " +
                      std::to_string(kMaxPathSamples) + ": lower the rate or the duration");
  }
  try {
    const Mission mission = missionFromOptions(u);
    const FlightLog log = simulateFlight(mission, flightOptionsFrom(c, u, sim, duration));
    if (mission.duration() < sim.duration_s) {
      warnings.push_back("the UAV mission ends at t = " + std::to_string(mission.duration()) +
                         " s, before simulation.duration_s; the UAV then hovers");
    }
    if (log.max_tilt_reached_rad > u.max_tilt_deg * kDegToRad * 1.02) {
      warnings.push_back("the UAV exceeded its tilt limit");
    }
    SampledReferenceOptions so;
    so.stop_speed = referenceOptions(c).stop_speed_mps;
    return std::make_unique<SampledReference>(
        log.positions, so, "quadrotor " + mission.describe() + ", ground projection");
  } catch (const ConfigError&) {
    throw;  // already names the config
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.source() + ": " + e.what());
  }
}

}  // namespace agtrack
