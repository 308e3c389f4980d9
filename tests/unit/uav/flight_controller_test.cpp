#include "agtrack/uav/flight_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "agtrack/model/types.hpp"

namespace agtrack {
namespace {

SetPoint at(const Eigen::Vector3d& p) {
  return {p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

TEST(QuadrotorController, HoverThrustEqualsWeightWhenAtSetPoint) {
  const QuadrotorParams p;
  FlightController c(p, {});
  const Eigen::Vector3d here(0.5, -0.2, 1.5);
  const QuadrotorInput u = c.compute(QuadrotorState::atRest(here), at(here));
  EXPECT_NEAR(u.thrust_n, p.mass_kg * p.gravity, 1e-12);
  EXPECT_LT(u.torque_nm.norm(), 1e-15);
}

TEST(QuadrotorController, FeedForwardAccelerationAddsMassTimesAccelerationWhenOnTrack) {
  QuadrotorParams p;
  p.linear_drag = 0.0;
  FlightController c(p, {});
  SetPoint sp = at({0, 0, 1});
  sp.a = Eigen::Vector3d(0.0, 0.0, 2.0);  // pure vertical: the level attitude delivers it
  const QuadrotorInput u = c.compute(QuadrotorState::atRest(sp.p), sp);
  EXPECT_NEAR(u.thrust_n, p.mass_kg * (p.gravity + 2.0), 1e-12);
}

// Closed loop at 500 Hz from a hover at (0, 0, 1.5) to a set point 1 m away in x.
TEST(QuadrotorController, OneMetreStepSettlesWithinTwoCentimetresWithoutOvershoot) {
  const QuadrotorParams p;
  FlightController c(p, {});
  QuadrotorState x = QuadrotorState::atRest({0, 0, 1.5});
  const SetPoint sp = at({1, 0, 1.5});
  double max_x = 0.0, max_altitude_error = 0.0, error_after_3s = 0.0;
  const double dt = 0.002;
  for (int k = 1; k <= 5000; ++k) {  // 10 s
    x = quadrotorStep(x, c.compute(x, sp), p, dt);
    max_x = std::max(max_x, x.p.x());
    max_altitude_error = std::max(max_altitude_error, std::abs(x.p.z() - 1.5));
    if (k * dt >= 3.0) error_after_3s = std::max(error_after_3s, (x.p - sp.p).norm());
  }
  // Gains give zeta = 0.9: the measured response is overdamped-looking (max 1.00000 m).
  EXPECT_LT(max_x, 1.01);
  EXPECT_LT(error_after_3s, 0.02);
  EXPECT_LT((x.p - sp.p).norm(), 1e-4);
  // Tilting to accelerate costs little altitude (measured 4.5 mm).
  EXPECT_LT(max_altitude_error, 0.01);
}

TEST(QuadrotorController, ThrustVectorTiltIsLimitedWhenPositionErrorIsLarge) {
  const QuadrotorParams p;
  FlightControllerOptions o;
  o.max_tilt_rad = 20.0 * kPi / 180.0;
  FlightController c(p, o);
  const Eigen::Vector3d F =
      c.desiredThrustVector(QuadrotorState::atRest({0, 0, 1}), at({10, 5, 1}));
  EXPECT_NEAR(std::atan2(F.head<2>().norm(), F.z()), o.max_tilt_rad, 1e-12);
  // The horizontal part was shortened; the vertical part still carries the weight.
  EXPECT_NEAR(F.z(), p.mass_kg * p.gravity, 1e-12);
  EXPECT_NEAR(F.y() / F.x(), 0.5, 1e-12);  // direction of the error kept
}

TEST(QuadrotorController, ThrustIsClippedToMaximumWhenClimbDemandIsExcessive) {
  const QuadrotorParams p;
  FlightController c(p, {});
  const QuadrotorState x = QuadrotorState::atRest({0, 0, 0});
  const QuadrotorInput up = c.compute(x, at({0, 0, 50}));
  EXPECT_DOUBLE_EQ(up.thrust_n, p.max_thrust_n);
  const QuadrotorInput down = c.compute(x, at({0, 0, -50}));
  EXPECT_DOUBLE_EQ(down.thrust_n, 0.0);
}

TEST(QuadrotorController, DesiredAttitudeAlignsBodyZWithThrustAndKeepsYaw) {
  const Eigen::Vector3d F(2.0, -1.0, 10.0);
  const double yaw = 0.8;
  const Eigen::Matrix3d Rd = FlightController::desiredAttitude(F, yaw);
  EXPECT_LT((Rd.transpose() * Rd - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(Rd.determinant(), 1.0, 1e-14);
  EXPECT_LT((Rd.col(2) - F.normalized()).norm(), 1e-14);
  // Lee et al.: body x is the requested heading projected onto the plane normal to body z.
  const Eigen::Vector3d b1c(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d b3 = F.normalized();
  EXPECT_LT((Rd.col(0) - (b1c - b1c.dot(b3) * b3).normalized()).norm(), 1e-14);
  // Level thrust: the heading of body x is exactly the requested yaw.
  const Eigen::Matrix3d level = FlightController::desiredAttitude({0, 0, 5}, yaw);
  EXPECT_NEAR(std::atan2(level(1, 0), level(0, 0)), yaw, 1e-14);
}

TEST(QuadrotorController, AttitudeErrorIsRotationVectorForSmallAngles) {
  const Eigen::Matrix3d Rd =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  EXPECT_LT(FlightController::attitudeError(Rd, Rd).norm(), 1e-15);
  const Eigen::Vector3d delta(1e-4, -2e-4, 3e-4);
  const Eigen::Matrix3d R =
      Rd * Eigen::AngleAxisd(delta.norm(), delta.normalized()).toRotationMatrix();
  // e_R = sin(angle) axis for R = Rd exp([delta]x): equal to delta up to O(|delta|^3).
  EXPECT_LT((FlightController::attitudeError(R, Rd) - delta).norm(), 1e-11);
}

TEST(QuadrotorController, FaceTravelYawFollowsVelocityAndHoldsWhenHovering) {
  const QuadrotorParams p;
  FlightControllerOptions o;
  o.yaw_mode = YawMode::kFaceTravel;
  FlightController c(p, o);
  const QuadrotorState x = QuadrotorState::atRest({0, 0, 1});
  SetPoint sp = at({0, 0, 1});
  sp.v = Eigen::Vector3d(0.0, 0.5, 0.0);
  c.compute(x, sp);
  const Eigen::Matrix3d& Rd = c.lastDesiredAttitude();
  EXPECT_NEAR(std::atan2(Rd(1, 0), Rd(0, 0)), 0.5 * kPi, 1e-12);
  sp.v.setZero();  // hovering: no direction of travel, the yaw is held
  c.compute(x, sp);
  EXPECT_NEAR(std::atan2(c.lastDesiredAttitude()(1, 0), c.lastDesiredAttitude()(0, 0)), 0.5 * kPi,
              1e-12);
  FlightController fixed(p, {});
  sp.v = Eigen::Vector3d(0.0, 0.5, 0.0);
  fixed.compute(x, sp);
  EXPECT_NEAR(std::atan2(fixed.lastDesiredAttitude()(1, 0), fixed.lastDesiredAttitude()(0, 0)), 0.0,
              1e-12);
}

TEST(QuadrotorController, TorqueIsClippedPerAxisWhenAttitudeErrorIsLarge) {
  const QuadrotorParams p;
  FlightController c(p, {});
  QuadrotorState x = QuadrotorState::atRest({0, 0, 1});
  x.R = Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix();
  const QuadrotorInput u = c.compute(x, at({0, 0, 1}));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(u.torque_nm(i)), p.max_torque_nm(i), 1e-12) << i;
}

TEST(QuadrotorController, InvalidGainsAndOptionsThrowNamingThem) {
  const auto message = [](const FlightControllerOptions& o) -> std::string {
    try {
      FlightController c(QuadrotorParams{}, o);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  FlightControllerOptions o;
  o.gains.kp.x() = -1.0;
  EXPECT_EQ(message(o), "uav_controller.kp = (-1, 4, 4): every component must be finite and > 0");
  o = FlightControllerOptions{};
  o.gains.k_omega.z() = 0.0;
  EXPECT_NE(message(o).find("uav_controller.k_omega"), std::string::npos);
  o = FlightControllerOptions{};
  o.max_tilt_rad = 2.0;
  EXPECT_EQ(message(o), "uav_controller.max_tilt_rad = 2: must be in (0, pi/2)");
  QuadrotorParams bad;
  bad.mass_kg = 0.0;
  EXPECT_THROW(FlightController(bad, {}), std::invalid_argument);
}

}  // namespace
}  // namespace agtrack
