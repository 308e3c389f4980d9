#include "agtrack/sim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agtrack {
namespace {

TEST(DiffDrivePlant, ConstantCommandFor10sEndsWhereTheArcFormulaSays) {
  PlantOptions o;
  o.initial_pose = {0.5, -0.2, 0.3};
  DiffDrivePlant plant(o, 0.02);
  const double v = 0.4, w = 0.5;
  for (int k = 0; k < 500; ++k) plant.step({v, w});
  EXPECT_NEAR(plant.time(), 10.0, 1e-12);
  const double th = 0.3 + w * 10.0;
  const double x = 0.5 + v / w * (std::sin(th) - std::sin(0.3));
  const double y = -0.2 - v / w * (std::cos(th) - std::cos(0.3));
  const Pose2 p = plant.pose();
  // MRPT integrates with p = 0.5 ms Euler substeps whose velocity is one substep old: the first
  // substep does not move (v p along the start heading) and the velocity direction lags the
  // heading by 1.5 p w, which rotates the whole displacement by that angle.
  const double p_sub = 0.5e-3;
  const double chord = std::hypot(x - 0.5, y + 0.2);
  const double bound = v * p_sub + chord * 1.5 * p_sub * w;
  EXPECT_LT(std::hypot(p(0) - x, p(1) - y), bound);
  EXPECT_NEAR(wrapAngle(p(2) - th), 0.0, w * p_sub + 1e-9);
}

TEST(DiffDrivePlant, ClockDoesNotDriftAtAnyPeriod) {
  for (double period : {0.01, 0.02, 0.0137, 0.1}) {
    PlantOptions o;
    DiffDrivePlant plant(o, period);
    const int n = static_cast<int>(std::round(5.0 / period));
    for (int k = 0; k < n; ++k) plant.step({1.0, 0.0});
    // Travelled distance = v * time: no substep overshoot accumulates (0.5 ms quantisation).
    EXPECT_NEAR(plant.pose()(0), n * period, 1e-3) << "period " << period;
  }
}

TEST(DiffDrivePlant, SaturatesAtTheVelocityLimits) {
  PlantOptions o;
  o.v_max = 0.7;
  o.w_max = 3.0;
  DiffDrivePlant plant(o, 0.02);
  const Twist2 s = plant.saturate({2.0, -5.0});
  EXPECT_DOUBLE_EQ(s(0), 0.7);
  EXPECT_DOUBLE_EQ(s(1), -3.0);
}

TEST(DiffDrivePlant, DelayLongerThanThePeriodStillAppliesEveryCommand) {
  PlantOptions o;
  o.delay_s = 0.05;  // 2.5 periods
  DiffDrivePlant plant(o, 0.02);
  for (int k = 0; k < 100; ++k) plant.step({1.0, 0.0});
  const Pose2 p = plant.pose();
  EXPECT_TRUE(std::isfinite(p(0)));
  // Moving for 2.0 - 0.05 s at 1 m/s.
  EXPECT_NEAR(p(0), 1.95, 2e-3);
}

TEST(DiffDrivePlant, LagFollowsTheFirstOrderResponse) {
  PlantOptions o;
  o.lag_tau_s = 0.2;
  DiffDrivePlant plant(o, 0.02);
  for (int k = 0; k < 10; ++k) plant.step({1.0, 0.0});
  // v(t) = 1 - exp(-t / tau): distance = t - tau (1 - exp(-t / tau)) at t = 0.2 s.
  EXPECT_NEAR(plant.pose()(0), 0.2 - 0.2 * (1 - std::exp(-1.0)), 2e-3);
  EXPECT_NEAR(plant.odometryVelocity()(0), 1 - std::exp(-1.0), 1e-2);
}

TEST(DiffDrivePlant, NoiseIsSeededAndScalesWithSqrtTime) {
  auto run = [](std::uint64_t seed) {
    PlantOptions o;
    o.odometry_noise = true;
    o.xy_std_m_per_sqrt_s = 0.01;
    o.seed = seed;
    DiffDrivePlant plant(o, 0.02);
    for (int k = 0; k < 50; ++k) plant.step({0.0, 0.0});
    return plant.pose();
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
  // Spread after 1 s over many seeds: std = 0.01 m.
  double s2 = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) s2 += run(100 + i)(0) * run(100 + i)(0);
  EXPECT_NEAR(std::sqrt(s2 / n), 0.01, 0.0015);
}

TEST(DiffDrivePlant, OdometryStaysCleanWhileTheTruePoseSlips) {
  PlantOptions o;
  o.odometry_noise = true;
  o.xy_std_m_per_sqrt_s = 0.0;  // a pure drift: the true pose is known exactly
  o.phi_std_rad_per_sqrt_s = 0.0;
  o.xy_bias_mps = 0.1;
  DiffDrivePlant plant(o, 0.02);
  for (int k = 0; k < 50; ++k) plant.step({0.0, 0.0});
  EXPECT_NEAR(plant.pose()(0), 0.1, 1e-9);
  EXPECT_NEAR(plant.odometry()(0), 0.0, 1e-12);
}

TEST(PlantOptions, RejectsNonPositiveLimits) {
  PlantOptions o;
  o.v_max = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace agtrack
