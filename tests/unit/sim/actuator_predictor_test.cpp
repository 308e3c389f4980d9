// The controller's actuator model against the simulated plant: told the plant's delay and lag,
// the predictor reproduces the delayed response in open loop.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "agtrack/model/actuator.hpp"
#include "agtrack/sim/plant.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;

// Largest position and heading error of the prediction over a random command sequence, and
// (third entry) the largest position error of not predicting (the pose now for the pose then).
Eigen::Vector3d worstPredictionError(double lag, double delay_s) {
  PlantOptions o;
  o.initial_pose = Pose2(0.2, -0.1, 0.4);
  o.lag_tau_s = lag;
  o.delay_s = delay_s;
  DiffDrivePlant plant(o, kT);
  const int d = static_cast<int>(std::lround(delay_s / kT));
  ActuatorPredictor predictor({lag, d}, kT);
  std::mt19937 rng(3);
  // Commands that change every period within the robot's increment bounds (a controller's).
  std::uniform_real_distribution<double> dv(-0.05, 0.05), dw(-0.2, 0.2);
  Twist2 u(0.25, 0.0);
  std::vector<Pose2> predicted, measured;
  Eigen::Vector3d worst = Eigen::Vector3d::Zero();
  for (int k = 0; k < 400; ++k) {
    if (k >= d) {  // the prediction made d steps ago is for now
      const Pose2& p = predicted[static_cast<size_t>(k - d)];
      worst(0) = std::max(worst(0), std::hypot(p(0) - plant.pose()(0), p(1) - plant.pose()(1)));
      worst(1) = std::max(worst(1), std::abs(wrapAngle(p(2) - plant.pose()(2))));
      const Pose2& then = measured[static_cast<size_t>(k - d)];
      worst(2) = std::max(worst(2), (then - plant.pose()).head<2>().norm());
    }
    measured.push_back(plant.pose());
    Pose2 ahead;
    Twist2 nu;
    predictor.predict(plant.pose(), ahead, nu);
    predicted.push_back(ahead);
    u = (u + Twist2(dv(rng), dw(rng))).cwiseMax(Twist2(0.0, -1.5)).cwiseMin(Twist2(0.5, 1.5));
    plant.step(u);
    predictor.advance(u);
  }
  return worst;
}

TEST(ActuatorPredictor, ReproducesThePlantsDelayedResponse) {
  // Delay only: what is left is the plant's own integration (0.5 ms Euler substeps whose
  // velocity is one substep old, plant_test.cpp): each command change acts one substep late.
  // Measured: 1.5e-4 m and 1.8e-4 rad, against 1.9e-2 m without the prediction.
  const Eigen::Vector3d pure = worstPredictionError(0.0, 0.04);
  std::printf("delay 40 ms: worst %.2e m, %.2e rad (%.2e m without)\n", pure(0), pure(1), pure(2));
  EXPECT_LT(pure(0), 5e-4);
  EXPECT_LT(pure(1), 6e-4);
  EXPECT_LT(pure(0), 0.02 * pure(2));
  // With the lag the plant's discrete lag differs from the exact exponential by a few percent
  // of a one-period velocity change (measured: 9.3e-3 vs 9.5e-3 m/s after a 0.1 m/s step).
  // Measured: 1.5e-4 m and 3.9e-4 rad.
  const Eigen::Vector3d lagged = worstPredictionError(0.05, 0.04);
  std::printf("lag 50 ms + delay 40 ms: worst %.2e m, %.2e rad (%.2e m without)\n", lagged(0),
              lagged(1), lagged(2));
  EXPECT_LT(lagged(0), 5e-4);
  EXPECT_LT(lagged(1), 1.2e-3);
  EXPECT_LT(lagged(0), 0.02 * lagged(2));
}

TEST(ActuatorPredictor, IdealActuatorsPredictNothing) {
  ActuatorPredictor p({0.0, 0}, kT);
  Pose2 ahead;
  Twist2 nu;
  p.advance(Twist2(0.3, 0.2));
  p.predict(Pose2(1.0, 2.0, 0.5), ahead, nu);
  EXPECT_EQ(ahead, Pose2(1.0, 2.0, 0.5));
  EXPECT_EQ(nu, Twist2(0.3, 0.2));  // the velocity is the last command
  EXPECT_EQ(p.inEffect(Twist2(0.1, 0.0)), Twist2(0.1, 0.0));
}

TEST(LagStep, MatchesTheExponentialResponse) {
  const LagStep lag(0.1, kT);
  EXPECT_NEAR(lag.a, 1.0 - std::exp(-0.2), 1e-15);
  // Mean velocity over the period of a step from 0 to 1: 1 - tau (1 - e^-T/tau) / T.
  EXPECT_NEAR(lag.mean(Twist2(1, 1), Twist2::Zero())(0), 1.0 - 0.1 * lag.a / kT, 1e-15);
  EXPECT_THROW(LagStep(-0.1, kT), std::invalid_argument);
}

}  // namespace
}  // namespace agtrack
