#include "agtrack/uav/mission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "agtrack/model/types.hpp"

namespace agtrack {
namespace {

WaypointOptions square() {
  WaypointOptions w;
  w.waypoints = {{0, 0, 1.5}, {2, 0, 1.5}, {2, 2, 2.0}, {0, 2, 1.5}};
  w.cruise_speed = 0.8;
  w.max_accel = 0.5;
  w.dwell_s = 1.0;
  return w;
}

std::vector<Mission> allMissions() {
  const TakeoffOptions to;
  return {Mission::hover({1, 2}, to), Mission::circle(to, CircleOptions{}),
          Mission::figure8(to, Figure8Options{}), Mission::waypoints(to, square())};
}

TEST(QuadrotorMission, StartsAtRestOnGroundAndHoversAtAltitudeAfterClimb) {
  TakeoffOptions to;
  to.altitude_m = 2.0;
  to.climb_rate = 0.5;
  to.max_accel = 1.0;
  to.hover_s = 4.0;
  const Mission m = Mission::hover({1, 2}, to);
  const SetPoint s0 = m.at(0.0);
  EXPECT_LT((s0.p - Eigen::Vector3d(1, 2, 0)).norm(), 1e-15);
  EXPECT_LT(s0.v.norm() + s0.a.norm(), 1e-15);
  EXPECT_LT((m.start() - Eigen::Vector3d(1, 2, 0)).norm(), 1e-15);
  // Climb: cosine ramp of pi v / (2 a) = 0.785 s each end, cruise for the rest of the 2 m.
  const double ramp = kPi * 0.5 / 2.0, climb = 2.0 * ramp + (2.0 - 0.5 * ramp) / 0.5;
  EXPECT_NEAR(m.duration(), climb + 4.0, 1e-12);
  EXPECT_NEAR(m.at(0.5 * climb).v.z(), 0.5, 1e-12);
  for (double t : {climb, climb + 2.0, climb + 4.0, climb + 100.0}) {
    const SetPoint s = m.at(t);
    EXPECT_LT((s.p - Eigen::Vector3d(1, 2, 2)).norm(), 1e-12) << t;
    EXPECT_LT(s.v.norm() + s.a.norm(), 1e-12) << t;
  }
}

TEST(QuadrotorMission, DerivativesMatchCentralDifferencesForEveryMissionType) {
  const double h = 1e-5;
  for (const Mission& m : allMissions()) {
    for (double t = 0.37; t < m.duration() - h; t += 0.731) {
      const SetPoint s = m.at(t), sp = m.at(t + h), sm = m.at(t - h);
      EXPECT_LT((s.v - (sp.p - sm.p) / (2 * h)).norm(), 1e-7) << m.describe() << " t=" << t;
      EXPECT_LT((s.a - (sp.v - sm.v) / (2 * h)).norm(), 1e-6) << m.describe() << " t=" << t;
    }
  }
}

TEST(QuadrotorMission, SetPointIsContinuousAcrossSegmentBoundaries) {
  // Sampling every 1 ms, a jump in p, v or a between samples would exceed these bounds.
  for (const Mission& m : allMissions()) {
    SetPoint prev = m.at(0.0);
    for (double t = 1e-3; t <= m.duration() + 1.0; t += 1e-3) {
      const SetPoint s = m.at(t);
      ASSERT_LT((s.p - prev.p).norm(), 2e-3) << m.describe() << " t=" << t;
      ASSERT_LT((s.v - prev.v).norm(), 5e-3) << m.describe() << " t=" << t;
      ASSERT_LT((s.a - prev.a).norm(), 2e-2) << m.describe() << " t=" << t;
      prev = s;
    }
  }
}

TEST(QuadrotorMission, WaypointSpeedAndAccelerationStayWithinLimits) {
  const WaypointOptions w = square();
  const Mission m = Mission::waypoints(TakeoffOptions{}, w);
  double peak_speed = 0.0, peak_accel = 0.0;
  for (double t = 0.0; t <= m.duration(); t += 1e-3) {
    const SetPoint s = m.at(t);
    if (s.p.z() < 1.5 - 1e-9) continue;  // skip the take-off climb (its own limits)
    peak_speed = std::max(peak_speed, s.v.norm());
    peak_accel = std::max(peak_accel, s.a.norm());
  }
  EXPECT_LE(peak_speed, w.cruise_speed + 1e-12);
  EXPECT_GT(peak_speed, w.cruise_speed - 1e-3);  // long segments do reach cruise
  EXPECT_LE(peak_accel, w.max_accel + 1e-12);
  EXPECT_GT(peak_accel, w.max_accel - 1e-3);
}

TEST(QuadrotorMission, WaypointsAreVisitedInOrderAndHeldForDwell) {
  const WaypointOptions w = square();
  const Mission m = Mission::waypoints(TakeoffOptions{}, w);
  size_t next = 0;
  double arrived = -1.0;
  std::vector<double> stays;
  for (double t = 0.0; t <= m.duration() && next < w.waypoints.size(); t += 1e-3) {
    // Held means exactly at rest there: a moving set point has v != 0 except at single instants.
    const SetPoint s = m.at(t);
    const bool there = (s.p - w.waypoints[next]).norm() < 1e-9 && s.v.norm() == 0.0;
    if (there && arrived < 0.0) arrived = t;
    if (!there && arrived >= 0.0) {
      stays.push_back(t - arrived);
      ++next;
      arrived = -1.0;
    }
  }
  // The last waypoint is held to the end, so only the first three are left; the first stay
  // includes the 3 s take-off hover (take-off is at the first waypoint).
  ASSERT_EQ(stays.size(), w.waypoints.size() - 1);
  EXPECT_NEAR(stays[0], 3.0 + w.dwell_s, 2e-3);
  EXPECT_NEAR(stays[1], w.dwell_s, 2e-3);
  EXPECT_NEAR(stays[2], w.dwell_s, 2e-3);
  EXPECT_LT((m.at(m.duration()).p - w.waypoints.back()).norm(), 1e-12);
}

TEST(QuadrotorMission, CircleHasRadiusAltitudeAndCruiseSpeed) {
  CircleOptions c;
  c.center = Eigen::Vector2d(1.0, -1.0);
  c.radius_m = 0.8;
  c.speed = 0.3;
  c.laps = 2.0;
  TakeoffOptions to;
  to.altitude_m = 1.5;
  const Mission m = Mission::circle(to, c);
  EXPECT_LT((m.start() - Eigen::Vector3d(1.8, -1.0, 0.0)).norm(), 1e-15);
  const double pattern = 2.0 * kPi * 0.8 * 2.0 / 0.3 + kPi * 0.3 / (2.0 * c.max_accel);
  const double begin = m.duration() - pattern;
  for (double t = begin; t <= m.duration(); t += 0.1) {
    const SetPoint s = m.at(t);
    EXPECT_NEAR((s.p.head<2>() - c.center).norm(), 0.8, 1e-12) << t;
    EXPECT_NEAR(s.p.z(), 1.5, 1e-15);
  }
  const SetPoint mid = m.at(begin + 0.5 * pattern);
  EXPECT_NEAR(mid.v.norm(), 0.3, 1e-12);
  EXPECT_NEAR(mid.a.norm(), 0.3 * 0.3 / 0.8, 1e-12);               // centripetal only at cruise
  EXPECT_LT((m.at(m.duration()).p - m.at(begin).p).norm(), 1e-9);  // whole laps
}

TEST(QuadrotorMission, Figure8IsLemniscateOfGeronoWithRequestedPeriod) {
  Figure8Options f;
  f.center = Eigen::Vector2d(0.5, 0.5);
  f.half_width_m = 1.2;
  f.period_s = 20.0;
  f.laps = 2.0;
  f.ramp_s = 3.0;
  const Mission m = Mission::figure8(TakeoffOptions{}, f);
  const double a = 1.2;
  const double pattern = 2.0 * 20.0 + 3.0;  // two laps at cruise plus one ramp's lost time
  EXPECT_NEAR(m.duration() - pattern, Mission::hover(f.center, TakeoffOptions{}).duration(), 1e-9);
  double max_x = 0.0;
  for (double t = m.duration() - pattern; t <= m.duration(); t += 0.05) {
    const Eigen::Vector2d q = m.at(t).p.head<2>() - f.center;
    // Implicit form x^4 = a^2 (x^2 - y^2).
    EXPECT_NEAR(std::pow(q.x(), 4), a * a * (q.x() * q.x() - q.y() * q.y()), 1e-12) << t;
    max_x = std::max(max_x, std::abs(q.x()));
  }
  EXPECT_NEAR(max_x, a, 1e-3);
  // At cruise, one period later the set point is back where it was.
  const double t0 = m.duration() - pattern + 5.0;
  EXPECT_LT((m.at(t0 + 20.0).p - m.at(t0).p).norm(), 1e-9);
  EXPECT_GT((m.at(t0 + 10.0).p - m.at(t0).p).norm(), 0.1);
}

TEST(QuadrotorMission, InvalidOptionsThrowNamingThem) {
  const auto message = [](const auto& make) -> std::string {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  TakeoffOptions to;
  to.altitude_m = 0.0;
  EXPECT_EQ(message([&] {
              Mission::hover({0, 0}, to);
            }),
            "mission.takeoff.altitude_m = 0: must be finite and > 0");
  CircleOptions c;
  c.radius_m = -0.8;
  EXPECT_EQ(message([&] { Mission::circle(TakeoffOptions{}, c); }),
            "mission.circle.radius_m = -0.8: must be finite and > 0");
  Figure8Options f;
  f.period_s = 0.0;
  EXPECT_EQ(message([&] { Mission::figure8(TakeoffOptions{}, f); }),
            "mission.figure8.period_s = 0: must be finite and > 0");
  WaypointOptions w;
  EXPECT_EQ(message([&] { Mission::waypoints(TakeoffOptions{}, w); }),
            "mission.waypoints.waypoints: needs at least one waypoint");
  w = square();
  w.waypoints[2].z() = 0.0;
  EXPECT_EQ(message([&] { Mission::waypoints(TakeoffOptions{}, w); }),
            "mission.waypoints.waypoints[2]: must be finite with z > 0 (airborne)");
  w = square();
  w.dwell_s = -1.0;
  EXPECT_EQ(message([&] { Mission::waypoints(TakeoffOptions{}, w); }),
            "mission.waypoints.dwell_s = -1: must be finite and >= 0");
}

}  // namespace
}  // namespace agtrack
