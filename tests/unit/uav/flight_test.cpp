#include "agtrack/uav/flight.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "agtrack/model/types.hpp"
#include "agtrack/reference/sampled_reference.hpp"

namespace agtrack {
namespace {

// Largest horizontal distance between flown position and set point over samples in [t0, t1].
double maxHorizontalError(const FlightLog& log, double t0, double t1) {
  double worst = 0.0;
  for (size_t i = 0; i < log.positions.size(); ++i) {
    const TimedPosition& q = log.positions[i];
    if (q.t < t0 || q.t > t1) continue;
    worst = std::max(worst, std::hypot(q.x - log.setpoints[i].x(), q.y - log.setpoints[i].y()));
  }
  return worst;
}

bool bitwiseEqual(const FlightLog& a, const FlightLog& b) {
  if (a.positions.size() != b.positions.size() || a.thrust_n != b.thrust_n) return false;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    const TimedPosition &p = a.positions[i], &q = b.positions[i];
    if (p.t != q.t || p.x != q.x || p.y != q.y || p.z != q.z) return false;
  }
  return true;
}

FlightOptions windy(unsigned seed) {
  FlightOptions o;
  o.seed = seed;
  o.wind.harmonics.push_back({Eigen::Vector3d(0.3, 0.2, 0.1), 0.8, Eigen::Vector3d(0, 1, 2)});
  o.wind.noise_std_n = Eigen::Vector3d(0.2, 0.2, 0.1);
  return o;
}

TEST(QuadrotorFlight, StartsLevelAtRestOnGroundAndLogsAtOutputRate) {
  FlightOptions o;
  o.duration_s = 10.0;
  const FlightLog log = simulateFlight(Mission::hover({1.0, -2.0}, TakeoffOptions{}), o);
  ASSERT_EQ(log.positions.size(), 501u);  // 10 s at 50 Hz, both ends included
  ASSERT_EQ(log.setpoints.size(), 501u);
  ASSERT_EQ(log.tilt_rad.size(), 501u);
  ASSERT_EQ(log.yaw_rad.size(), 501u);
  EXPECT_EQ(log.positions[0].x, 1.0);
  EXPECT_EQ(log.positions[0].y, -2.0);
  EXPECT_EQ(log.positions[0].z, 0.0);
  EXPECT_EQ(log.tilt_rad[0], 0.0);
  for (size_t i = 0; i < log.positions.size(); ++i) {
    EXPECT_NEAR(log.positions[i].t, 0.02 * static_cast<double>(i), 1e-12);
    EXPECT_GE(log.positions[i].z, 0.0);
  }
  EXPECT_NEAR(log.positions.back().z, 1.5, 1e-3);
}

TEST(QuadrotorFlight, HoverThrustEqualsWeightInSteadyStateWithoutWindAndDrag) {
  FlightOptions o;
  o.params.linear_drag = 0.0;
  TakeoffOptions to;
  to.hover_s = 20.0;
  const Mission m = Mission::hover({0.5, 0.5}, to);
  o.duration_s = m.duration();
  const FlightLog log = simulateFlight(m, o);
  const double weight = o.params.mass_kg * o.params.gravity;
  EXPECT_NEAR(log.thrust_n.back(), weight, 1e-6 * weight);
  EXPECT_NEAR(log.positions.back().z, 1.5, 1e-6);
  // It did climb: the thrust differed from the weight on the way up.
  EXPECT_GT(log.max_thrust_reached_n, 1.05 * weight);
}

TEST(QuadrotorFlight, TiltStaysWithinLimitOnAggressiveWaypointMission) {
  WaypointOptions w;
  w.waypoints = {{0, 0, 1.5}, {4, 0, 1.5}, {4, 4, 2.0}, {0, 4, 1.5}, {0, 0, 1.5}};
  w.cruise_speed = 3.0;
  w.max_accel = 8.0;  // beyond g tan(25 deg) = 4.6 m/s^2: the limiter must act
  const Mission m = Mission::waypoints(TakeoffOptions{}, w);
  for (const double limit_deg : {15.0, 25.0}) {
    for (const YawMode yaw : {YawMode::kFixed, YawMode::kFaceTravel}) {
      FlightOptions o;
      o.max_tilt_deg = limit_deg;
      o.yaw_mode = yaw;
      // Saturated, the UAV falls behind the set point; 6 s lets it catch up and settle.
      o.duration_s = m.duration() + 6.0;
      const FlightLog log = simulateFlight(m, o);
      const double reached_deg = log.max_tilt_reached_rad * 180.0 / kPi;
      // The attitude loop lags Rd slightly (measured 25.02 / 25.07 deg at a 25 deg limit,
      // 15.03 / 15.05 at 15 deg, fixed / facing travel).
      EXPECT_LE(reached_deg, limit_deg + 0.5) << "limit " << limit_deg;
      EXPECT_GT(reached_deg, limit_deg - 1.0) << "limit " << limit_deg << " never reached";
      const double finish = std::hypot(log.positions.back().x, log.positions.back().y);
      EXPECT_LT(finish, 1e-3) << "limit " << limit_deg;  // measured 3e-5 m
    }
  }
}

TEST(QuadrotorFlight, CircleTrackedWithinCentimetresAfterTransient) {
  CircleOptions c;  // 0.8 m radius at 0.3 m/s
  TakeoffOptions to;
  to.altitude_m = 1.5;
  const Mission m = Mission::circle(to, c);
  const double circle_start = Mission::hover(Eigen::Vector2d::Zero(), to).duration();
  FlightOptions o;
  o.duration_s = m.duration() + 3.0;
  const FlightLog log = simulateFlight(m, o);
  // Measured: 1.1 cm worst (during the speed ramps), 0.95 mm at cruise.
  EXPECT_LT(maxHorizontalError(log, circle_start + 2.0, o.duration_s), 0.05);
  EXPECT_LT(maxHorizontalError(log, circle_start + 5.0, m.duration() - 5.0), 0.002);
  for (size_t i = 0; i < log.positions.size(); ++i) {
    if (log.positions[i].t > circle_start) {
      EXPECT_NEAR(log.positions[i].z, 1.5, 1e-3) << log.positions[i].t;
    }
  }
}

TEST(QuadrotorFlight, Figure8TrackedWithinCentimetres) {
  const TakeoffOptions to;
  const Mission m = Mission::figure8(to, Figure8Options{});
  FlightOptions o;
  o.duration_s = m.duration() + 3.0;
  const FlightLog log = simulateFlight(m, o);
  const double start = Mission::hover(Eigen::Vector2d::Zero(), to).duration();
  EXPECT_LT(maxHorizontalError(log, start, o.duration_s), 0.01);  // measured 5.5 mm
}

TEST(QuadrotorFlight, WindChangesFlightButSameSeedGivesBitwiseIdenticalLog) {
  const Mission m = Mission::circle(TakeoffOptions{}, CircleOptions{});
  FlightOptions calm;
  calm.duration_s = 25.0;
  FlightOptions a = windy(7), b = windy(7), c = windy(8);
  a.duration_s = b.duration_s = c.duration_s = calm.duration_s;
  const FlightLog log_calm = simulateFlight(m, calm), log_a = simulateFlight(m, a),
                  log_b = simulateFlight(m, b), log_c = simulateFlight(m, c);
  EXPECT_TRUE(bitwiseEqual(log_a, log_b));
  EXPECT_FALSE(bitwiseEqual(log_a, log_c));
  double wind_effect = 0.0, seed_effect = 0.0;
  for (size_t i = 0; i < log_a.positions.size(); ++i) {
    const TimedPosition &p = log_a.positions[i], &q = log_calm.positions[i],
                        &r = log_c.positions[i];
    wind_effect = std::max(wind_effect, std::hypot(p.x - q.x, p.y - q.y));
    seed_effect = std::max(seed_effect, std::hypot(p.x - r.x, p.y - r.y));
  }
  EXPECT_GT(wind_effect, 0.02);  // measured 6.5 cm with 0.36 N of harmonic wind
  EXPECT_GT(seed_effect, 1e-3);  // noise alone, 0.2 N std: measured 6.6 mm
  EXPECT_LT(wind_effect, 0.2);   // and the controller still holds the circle
}

TEST(QuadrotorFlight, LogFeedsSampledReferenceWithCircleSpeed) {
  const TakeoffOptions to;
  const CircleOptions c;
  const Mission m = Mission::circle(to, c);
  FlightOptions o;
  o.duration_s = m.duration();
  const FlightLog log = simulateFlight(m, o);
  const SampledReference ref(log.positions, SampledReferenceOptions{}, "uav circle");
  const double circle_start = Mission::hover(Eigen::Vector2d::Zero(), to).duration();
  const double mid = 0.5 * (circle_start + m.duration());
  EXPECT_NEAR(ref.at(mid).v, c.speed, 0.01);
  EXPECT_NEAR(ref.at(mid).w, c.speed / c.radius_m, 0.02);
  EXPECT_NEAR(ref.at(mid).z, to.altitude_m, 1e-3);
  EXPECT_LT(ref.at(1.0).v, 1e-3);  // the ground projection of the climb does not move
}

TEST(QuadrotorFlight, InvalidOptionsThrowNamingThem) {
  const Mission m = Mission::hover({0, 0}, TakeoffOptions{});
  const auto message = [&](const FlightOptions& o) -> std::string {
    try {
      simulateFlight(m, o);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  FlightOptions o;
  o.duration_s = 0.0;
  EXPECT_EQ(message(o), "flight.duration_s = 0: must be finite and > 0");
  o = FlightOptions{};
  o.output_rate_hz = 30.0;
  EXPECT_EQ(message(o), "flight.output_rate_hz = 30: must divide flight.integration_rate_hz = 500");
  o = FlightOptions{};
  o.output_rate_hz = 1000.0;
  EXPECT_EQ(message(o),
            "flight.output_rate_hz = 1000: must divide flight.integration_rate_hz = 500");
  o = FlightOptions{};
  o.integration_rate_hz = -500.0;
  EXPECT_EQ(message(o), "flight.integration_rate_hz = -500: must be finite and > 0");
  o = FlightOptions{};
  o.max_tilt_deg = 95.0;
  EXPECT_EQ(message(o), "flight.max_tilt_deg = 95: must be in (0, 90)");
  o = FlightOptions{};
  o.params.mass_kg = -1.0;
  EXPECT_EQ(message(o), "uav.mass_kg = -1: must be finite and > 0");
  o = FlightOptions{};
  o.wind.noise_std_n.x() = -1.0;
  EXPECT_NE(message(o).find("wind.noise_std_n"), std::string::npos);
}

}  // namespace
}  // namespace agtrack
