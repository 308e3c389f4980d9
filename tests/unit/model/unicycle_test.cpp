#include "agtrack/model/unicycle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agtrack/model/polar.hpp"
#include "agtrack/model/tracking_error.hpp"

namespace agtrack {
namespace {

class UnicycleJacobian : public ::testing::TestWithParam<Integration> {};

TEST_P(UnicycleJacobian, MatchesCentralDifferencesOnRandomInputs) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-5, 5), ang(-kPi, kPi), vel(-1, 1);
  // Include near-zero turn rates to exercise the small-turn branch of the exact arc.
  const double turn_rates[] = {0.0, 1e-9, 3e-7, 0.3, -2.0};
  for (int trial = 0; trial < 50; ++trial) {
    const Pose2 x{pos(rng), pos(rng), ang(rng)};
    const Twist2 u{vel(rng), trial < 5 ? turn_rates[trial] : 3.0 * vel(rng)};
    const double dt = 0.05;
    Eigen::Matrix3d A;
    Eigen::Matrix<double, 3, 2> B;
    unicycleStep(x, u, dt, GetParam(), &A, &B);
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      Pose2 xp = x, xm = x;
      xp(i) += h;
      xm(i) -= h;
      const Pose2 col =
          (unicycleStep(xp, u, dt, GetParam()) - unicycleStep(xm, u, dt, GetParam())) / (2 * h);
      EXPECT_LT((col - A.col(i)).norm(), 1e-7) << "A column " << i << " trial " << trial;
    }
    for (int i = 0; i < 2; ++i) {
      Twist2 up = u, um = u;
      up(i) += h;
      um(i) -= h;
      const Pose2 col =
          (unicycleStep(x, up, dt, GetParam()) - unicycleStep(x, um, dt, GetParam())) / (2 * h);
      EXPECT_LT((col - B.col(i)).norm(), 1e-7) << "B column " << i << " trial " << trial;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, UnicycleJacobian,
                         ::testing::Values(Integration::kEuler, Integration::kExactArc),
                         [](const auto& param_info) {
                           return param_info.param == Integration::kEuler ? "Euler" : "ExactArc";
                         });

TEST(Unicycle, EulerStepIsPaperEquation1) {
  const Pose2 x{1.0, 2.0, 0.3};
  const Twist2 u{0.5, 0.2};
  const Pose2 n = unicycleStep(x, u, 0.02, Integration::kEuler);
  EXPECT_DOUBLE_EQ(n(0), 1.0 + 0.5 * std::cos(0.3) * 0.02);
  EXPECT_DOUBLE_EQ(n(1), 2.0 + 0.5 * std::sin(0.3) * 0.02);
  EXPECT_DOUBLE_EQ(n(2), 0.3 + 0.2 * 0.02);
}

TEST(Unicycle, ExactArcStaysOnTheCircleForManySteps) {
  // v = 0.08, w = 0.1: radius 0.8 m around (0, 0.8) from the origin with heading 0.
  Pose2 x = Pose2::Zero();
  for (int k = 0; k < 10000; ++k) x = unicycleStep(x, {0.08, 0.1}, 0.02, Integration::kExactArc);
  EXPECT_NEAR(std::hypot(x(0), x(1) - 0.8), 0.8, 1e-10);  // rounding only; Euler drifts ~1e-4
  EXPECT_NEAR(x(2), 0.1 * 200.0, 1e-9);
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.2), -0.2, 1e-15);
}

TEST(ReferenceFrameError, IsLateralForAnOffsetBesideTheReference) {
  const Pose2 ref{1.0, 1.0, kPi / 2};
  const Pose2 robot{0.9, 1.0, kPi / 2 + 0.1};  // 0.1 m to the left of a path heading +y
  const Eigen::Vector3d e = referenceFrameError(robot, ref);
  EXPECT_NEAR(e(0), 0.0, 1e-12);
  EXPECT_NEAR(e(1), 0.1, 1e-12);
  EXPECT_NEAR(e(2), 0.1, 1e-12);
  EXPECT_NEAR(positionError(robot, ref), 0.1, 1e-12);
}

TEST(ReferenceFrameError, JacobianMatchesCentralDifferences) {
  const Pose2 ref{0.3, -0.4, 2.0};
  const Pose2 robot{0.1, 0.2, -2.5};
  Eigen::Matrix3d J;
  referenceFrameError(robot, ref, &J);
  for (int i = 0; i < 3; ++i) {
    Pose2 p = robot, m = robot;
    p(i) += 1e-6;
    m(i) -= 1e-6;
    const Eigen::Vector3d col = (referenceFrameError(p, ref) - referenceFrameError(m, ref)) / 2e-6;
    EXPECT_LT((col - J.col(i)).norm(), 1e-8);
  }
}

TEST(Polar, InputMatrixIsScalarMinusCosAlpha) {
  const Eigen::Matrix2d G = polarInputMatrix(0.4, 0.02);
  EXPECT_DOUBLE_EQ(G(0, 0), -0.02 * std::cos(0.4));
  EXPECT_DOUBLE_EQ(G(1, 1), 0.02);
  EXPECT_DOUBLE_EQ(G(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(G(1, 0), 0.0);
}

TEST(Polar, PrintedG1FourTermsSumToMinusCosAlpha) {
  // Erratum 1: the four terms printed as a column in eq. 13 add up to -cos(phi - theta) with
  // theta = theta_r - theta_e as eq. 8 writes it.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  for (int i = 0; i < 100; ++i) {
    const double phi = ang(rng), theta_r = ang(rng), theta_e = ang(rng);
    const double sum = std::sin(phi) * std::cos(theta_r) * std::sin(theta_e) -
                       std::cos(phi) * std::sin(theta_r) * std::sin(theta_e) -
                       std::sin(phi) * std::sin(theta_r) * std::cos(theta_e) -
                       std::cos(phi) * std::cos(theta_r) * std::cos(theta_e);
    EXPECT_NEAR(sum, -std::cos(phi - (theta_r - theta_e)), 1e-12);
  }
}

TEST(Polar, StepMatchesExactDistanceChangeForAStaticTarget) {
  // For a static target (v_r = w_r = 0) eq. 6 is the first-order distance change.
  const Pose2 target{1.0, 0.5, 0.0};
  const Pose2 robot{0.0, 0.0, 0.2};
  const PolarError pe = polarError(robot, target);
  EXPECT_NEAR(pe.e, std::hypot(1.0, 0.5), 1e-12);
  EXPECT_NEAR(pe.phi, std::atan2(0.5, 1.0), 1e-12);
  EXPECT_NEAR(pe.theta_e, 0.2, 1e-12);
  const Twist2 u{0.3, 0.1};
  const double T = 1e-4;
  const Eigen::Vector2d next = polarStep(pe.state(), pe.alpha, u, 0.0, T);
  const PolarError actual = polarError(unicycleStep(robot, u, T, Integration::kEuler), target);
  EXPECT_NEAR(next(0), actual.e, 1e-9);
  EXPECT_NEAR(next(1), actual.theta_e, 1e-12);
}

TEST(Polar, ZeroDistanceTakesTheRobotHeading) {
  const PolarError pe = polarError({1, 1, 0.7}, {1, 1, 0.2});
  EXPECT_EQ(pe.e, 0.0);
  EXPECT_EQ(pe.alpha, 0.0);
  EXPECT_NEAR(pe.theta_e, 0.5, 1e-15);
}

}  // namespace
}  // namespace agtrack
