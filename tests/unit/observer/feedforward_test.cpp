#include "agtrack/observer/feedforward.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "agtrack/model/polar.hpp"
#include "agtrack/model/types.hpp"
#include "agtrack/model/unicycle.hpp"

namespace agtrack {
namespace {

TEST(Feedforward, VelocityChannelCancelsDisturbanceExactly) {
  const Eigen::Vector2d B_u(1.0, 0.5);
  const double d_hat = -0.07;
  const Twist2 u_d = velocityFeedforward(B_u, d_hat);
  EXPECT_DOUBLE_EQ(u_d(0), -0.07);
  EXPECT_DOUBLE_EQ(u_d(1), -0.035);
  // Applied u_m - u_d plus the disturbance B_u d (with d_hat = d) moves the robot like u_m.
  const Pose2 x(0.3, -0.2, 1.1);
  const Twist2 u_m(0.4, 0.2);
  const Pose2 disturbed = unicycleStep(x, (u_m - u_d) + B_u * d_hat, 0.02, Integration::kExactArc);
  const Pose2 nominal = unicycleStep(x, u_m, 0.02, Integration::kExactArc);
  EXPECT_LT((disturbed - nominal).norm(), 1e-15);
}

TEST(Feedforward, PolarSolvesGTimesUdEqualsDTimesDhat) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-1.4, 1.4), dist(-0.1, 0.1);
  const double T = 0.02;
  for (int trial = 0; trial < 100; ++trial) {
    const double alpha = angle(rng), d_hat = dist(rng);
    const PolarFeedforward ff = polarFeedforward(alpha, T, Eigen::Vector2d::Constant(d_hat), 0.1);
    if (std::abs(std::cos(alpha)) < 0.1) continue;
    ASSERT_FALSE(ff.guarded);
    const Eigen::Vector2d Gu = polarInputMatrix(alpha, T) * ff.u_d;
    ASSERT_NEAR(Gu(0), d_hat, 1e-15);
    ASSERT_NEAR(Gu(1), d_hat, 1e-15);
    // One polar step with u = u_m - u_d and the disturbance d = d_hat equals the nominal step.
    const Eigen::Vector2d p(0.5, 0.2);
    const Twist2 u_m(0.1, -0.05);
    const Eigen::Vector2d with_d = polarStep(p, alpha, u_m - ff.u_d, 0.1, T, d_hat);
    ASSERT_LT((with_d - polarStep(p, alpha, u_m, 0.1, T)).norm(), 1e-15);
  }
}

TEST(Feedforward, PolarDropsDistanceChannelWhenCosAlphaIsSmall) {
  const double T = 0.02, d_hat = 0.05;
  const PolarFeedforward ff =
      polarFeedforward(kPi / 2 - 0.01, T, Eigen::Vector2d::Constant(d_hat), 0.05);
  EXPECT_TRUE(ff.guarded);
  EXPECT_EQ(ff.u_d(0), 0.0);
  EXPECT_DOUBLE_EQ(ff.u_d(1), d_hat / T);
  // Exactly at pi/2 (cos = 6e-17) there is no division by ~0 either.
  const PolarFeedforward at = polarFeedforward(kPi / 2, T, Eigen::Vector2d::Constant(d_hat), 1e-3);
  EXPECT_TRUE(at.guarded);
  EXPECT_TRUE(at.u_d.allFinite());
  // Just above the threshold the compensation is active.
  const double alpha = std::acos(0.06);
  const PolarFeedforward active =
      polarFeedforward(alpha, T, Eigen::Vector2d::Constant(d_hat), 0.05);
  EXPECT_FALSE(active.guarded);
  EXPECT_NEAR(active.u_d(0), -d_hat / (T * 0.06), 1e-9);
}

TEST(Feedforward, PolarRejectsBadArguments) {
  auto message = [](double T, double min_abs_cos) -> std::string {
    try {
      polarFeedforward(0.0, T, Eigen::Vector2d::Constant(0.1), min_abs_cos);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(0.0, 0.1).find("sample period T"), std::string::npos);
  EXPECT_NE(message(0.02, 0.0).find("min_abs_cos = 0"), std::string::npos);
  EXPECT_NE(message(0.02, 1.5).find("must be in (0, 1]"), std::string::npos);
}

}  // namespace
}  // namespace agtrack
