#include "agtrack/control/pose_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "agtrack/model/unicycle.hpp"
#include "dare.hpp"

namespace agtrack {
namespace {

// The filter's gain K(k) read off its response: a correction with the innovation e_j moves the
// estimate by column j of K (the filter is linear in the innovation for a small heading one).
Eigen::Matrix3d gainOf(const PoseEstimator& filter) {
  Eigen::Matrix3d K;
  const double h = 1e-3;
  for (int j = 0; j < 3; ++j) {
    PoseEstimator probe = filter;
    probe.correct(filter.pose() + h * Eigen::Vector3d::Unit(j));
    K.col(j) = (probe.pose() - filter.pose()) / h;
  }
  return K;
}

TEST(PoseEstimator, SteadyGainSolvesTheRiccatiEquationOfItsModel) {
  // Driving straight at 0.5 m/s with heading 0.3 rad: the Jacobian A is constant, so the
  // filter's predicted covariance converges to the DARE solution X for (A, C = I, Q, R).
  PoseEstimatorOptions o;
  o.position_std_m = 0.005;
  o.heading_std_rad = 0.002;
  o.process_position_std_m = 2e-4;
  o.process_heading_std_rad = 1e-4;
  const double T = 0.02;
  const Twist2 u(0.5, 0.0);
  PoseEstimator filter(o);
  Pose2 pose(0.0, 0.0, 0.3);
  filter.initialize(pose);
  Eigen::Matrix3d A;
  for (int k = 0; k < 3000; ++k) {
    const Pose2 next = unicycleStep(filter.pose(), u, T, Integration::kEuler, &A);
    filter.predict(next, A);
    if (k + 1 < 3000) filter.correct(filter.pose());  // zero innovation: only P moves
  }
  const Eigen::Matrix3d Q =
      Eigen::Vector3d(4e-8, 4e-8, 1e-8).asDiagonal();  // the options' std, squared
  const Eigen::Matrix3d R = Eigen::Vector3d(2.5e-5, 2.5e-5, 4e-6).asDiagonal();
  const Eigen::MatrixXd X = test::solveFilterDare(A, Eigen::Matrix3d::Identity(), Q, R);
  ASSERT_LT(test::filterDareResidual(X, A, Eigen::Matrix3d::Identity(), Q, R), 1e-12);
  const Eigen::Matrix3d K_dare = X * (X + R).inverse();
  const Eigen::Matrix3d K = gainOf(filter);
  const double p_error = (filter.covariance() - X).norm() / X.norm();
  const double k_error = (K - K_dare).norm() / K_dare.norm();
  std::printf("pose filter vs DARE: predicted covariance %.2e, gain %.2e (relative)\n", p_error,
              k_error);
  EXPECT_LT(p_error, 2e-14);  // measured 3.5e-15
  EXPECT_LT(k_error, 2e-10);  // measured 2.8e-11
  // The heading couples into the position across the track (A(0:1, 2) != 0): the gain is not
  // diagonal, so a diagonal-only filter would fail the comparison.
  EXPECT_GT(std::abs(K_dare(1, 2)), 1e-3 * K_dare(1, 1));
  // The corrected covariance is (I - K) X.
  PoseEstimator corrected = filter;
  corrected.correct(filter.pose());
  const double c_error =
      (corrected.covariance() - (Eigen::Matrix3d::Identity() - K_dare) * X).norm() / X.norm();
  std::printf("corrected covariance vs (I - K) X: %.2e (relative)\n", c_error);
  EXPECT_LT(c_error, 2e-14);  // measured 3.3e-15
}

TEST(PoseEstimator, FirstCorrectionAveragesTwoEqualMeasurements) {
  // After initialize (P = R) and an identity prediction with Q, K = (R + Q)(R + Q + R)^-1.
  PoseEstimatorOptions o;
  PoseEstimator filter(o);
  filter.initialize(Pose2(1.0, 2.0, 0.5));
  filter.predict(Pose2(1.0, 2.0, 0.5), Eigen::Matrix3d::Identity());
  filter.correct(Pose2(1.01, 2.0, 0.5));
  const double r = o.position_std_m * o.position_std_m;
  const double q = o.process_position_std_m * o.process_position_std_m;
  EXPECT_NEAR(filter.pose()(0), 1.0 + 0.01 * (r + q) / (2 * r + q), 1e-15);
  EXPECT_DOUBLE_EQ(filter.pose()(1), 2.0);
}

TEST(PoseEstimatorOptions, RejectsNonPositiveStdNamingTheKey) {
  PoseEstimatorOptions o;
  o.heading_std_rad = 0.0;
  try {
    PoseEstimator filter(o);
    FAIL() << "nothing thrown";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "estimator.heading_std_rad = 0: must be finite and > 0");
  }
}

}  // namespace
}  // namespace agtrack
