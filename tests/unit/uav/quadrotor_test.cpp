#include "agtrack/uav/quadrotor.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "agtrack/model/types.hpp"

namespace agtrack {
namespace {

QuadrotorParams noDrag() {
  QuadrotorParams p;
  p.linear_drag = 0.0;
  return p;
}

// Flies `steps` RK4 steps of length dt with a constant input and no external force.
QuadrotorState integrate(QuadrotorState x, const QuadrotorInput& u, const QuadrotorParams& p,
                         double dt, int steps) {
  for (int k = 0; k < steps; ++k) x = quadrotorStep(x, u, p, dt);
  return x;
}

void expectThrowsMentioning(const QuadrotorParams& p, const std::string& text) {
  try {
    p.validate();
    ADD_FAILURE() << "no exception, expected one mentioning '" << text << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(QuadrotorModel, FreeFallMatchesHalfGTSquaredWhenThrustIsZero) {
  const QuadrotorParams p = noDrag();
  const QuadrotorState x0 = QuadrotorState::atRest({1.0, -2.0, 100.0});
  const double dt = 0.002;
  const int steps = 1500;  // 3 s
  const QuadrotorState x = integrate(x0, QuadrotorInput{}, p, dt, steps);
  const double t = dt * steps;
  // RK4 integrates a constant acceleration exactly: only rounding remains.
  EXPECT_NEAR(x.p.z(), 100.0 - 0.5 * p.gravity * t * t, 1e-9);
  EXPECT_NEAR(x.v.z(), -p.gravity * t, 1e-10);
  EXPECT_NEAR(x.p.x(), 1.0, 1e-12);
  EXPECT_NEAR(x.p.y(), -2.0, 1e-12);
  EXPECT_TRUE(x.R.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(QuadrotorModel, LinearDragGivesExponentialVelocityDecayWhenWeightIsCarried) {
  const QuadrotorParams p;  // drag 0.1 N s/m
  QuadrotorState x = QuadrotorState::atRest({0, 0, 1});
  x.v = Eigen::Vector3d(2.0, -1.0, 0.0);
  const QuadrotorInput hover{p.mass_kg * p.gravity, Eigen::Vector3d::Zero()};
  const QuadrotorState y = integrate(x, hover, p, 0.002, 2500);  // 5 s
  const double decay = std::exp(-p.linear_drag / p.mass_kg * 5.0);
  EXPECT_NEAR(y.v.x(), 2.0 * decay, 1e-9);
  EXPECT_NEAR(y.v.y(), -1.0 * decay, 1e-9);
  EXPECT_NEAR(y.p.z(), 1.0, 1e-9);
}

TEST(QuadrotorModel, DerivativeVanishesWhenLevelHoverThrustEqualsWeight) {
  const QuadrotorParams p;
  const QuadrotorState x = QuadrotorState::atRest({0.3, 0.4, 1.5});
  const auto d = quadrotorDerivative(x, {p.mass_kg * p.gravity, Eigen::Vector3d::Zero()}, p,
                                     Eigen::Vector3d::Zero());
  EXPECT_LT(d.dp.norm() + d.dv.norm() + d.dR.norm() + d.domega.norm(), 1e-14);
}

TEST(QuadrotorModel, TorqueFreeTumbleConservesEnergyAndAngularMomentum) {
  QuadrotorParams p = noDrag();
  p.inertia_kgm2 = Eigen::Vector3d(0.010, 0.014, 0.018);  // three distinct moments
  QuadrotorState x = QuadrotorState::atRest({0, 0, 0});
  x.omega = Eigen::Vector3d(1.0, 0.2, 2.0);  // near the stable axis, far from principal
  // Zero thrust: free fall does not couple into rotation, so only the rigid body spins.
  const auto energy = [&](const QuadrotorState& s) {
    return 0.5 * s.omega.dot(p.inertia_kgm2.cwiseProduct(s.omega));
  };
  const auto momentum = [&](const QuadrotorState& s) {
    return Eigen::Vector3d(s.R * p.inertia_kgm2.cwiseProduct(s.omega));
  };
  const QuadrotorState y = integrate(x, QuadrotorInput{}, p, 0.002, 5000);  // 10 s
  EXPECT_NEAR(energy(y), energy(x), 1e-9 * energy(x));
  EXPECT_LT((momentum(y) - momentum(x)).norm(), 1e-9 * momentum(x).norm());
  EXPECT_LT((y.R.transpose() * y.R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(y.R.determinant(), 1.0, 1e-12);
  // It did tumble: the check above is not trivially satisfied by a frozen attitude.
  EXPECT_GT((y.R - x.R).norm(), 0.5);
}

TEST(QuadrotorModel, Rk4ErrorShrinksAtFourthOrderWhenStepIsHalved) {
  QuadrotorParams p;
  p.inertia_kgm2 = Eigen::Vector3d(0.010, 0.014, 0.018);
  QuadrotorState x = QuadrotorState::atRest({0, 0, 2});
  x.omega = Eigen::Vector3d(3.0, -2.0, 4.0);
  x.v = Eigen::Vector3d(1.0, 0.5, 0.0);
  const QuadrotorInput u{14.0, Eigen::Vector3d(0.02, -0.01, 0.005)};
  const double T = 1.0;
  const QuadrotorState ref = integrate(x, u, p, T / 2048, 2048);
  const auto error = [&](int n) {
    const QuadrotorState y = integrate(x, u, p, T / n, n);
    return (y.p - ref.p).norm() + (y.R - ref.R).norm();
  };
  const double e1 = error(32), e2 = error(64);
  const double ratio = e1 / e2;
  EXPECT_GT(ratio, 12.0) << "e(T/32) = " << e1 << ", e(T/64) = " << e2;
  EXPECT_LT(ratio, 20.0) << "e(T/32) = " << e1 << ", e(T/64) = " << e2;
}

TEST(QuadrotorModel, HatIsCrossProductAndVeeItsInverseOnRandomVectors) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    EXPECT_LT((hat(a) * b - a.cross(b)).norm(), 1e-12);
    EXPECT_LT((vee(hat(a)) - a).norm(), 1e-12);
    EXPECT_LT((hat(a) + hat(a).transpose()).norm(), 1e-15);
  }
}

TEST(QuadrotorModel, OrthonormalizeReturnsNearestRotationOfPerturbedMatrix) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d M = R;
  M(0, 1) += 1e-6;
  M(2, 0) -= 2e-6;
  const Eigen::Matrix3d Q = orthonormalize(M);
  EXPECT_LT((Q.transpose() * Q - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(Q.determinant(), 1.0, 1e-14);
  EXPECT_LT((Q - R).norm(), 3e-6);
}

TEST(QuadrotorParams, DefaultsAreValidAndCanHover) {
  const QuadrotorParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_NEAR(p.max_thrust_n / (p.mass_kg * p.gravity), 2.5, 1e-12);
}

TEST(QuadrotorParams, ValidateThrowsNamingParameterWhenOutOfRange) {
  QuadrotorParams p;
  p.mass_kg = -1.0;
  expectThrowsMentioning(p, "uav.mass_kg = -1: must be finite and > 0");
  p = QuadrotorParams{};
  p.inertia_kgm2.y() = 0.0;
  expectThrowsMentioning(p, "uav.inertia_kgm2 = (0.01, 0, 0.018)");
  p = QuadrotorParams{};
  p.max_thrust_n = 10.0;  // below the 11.772 N weight
  expectThrowsMentioning(p, "uav.max_thrust_n = 10: must exceed the weight");
  p = QuadrotorParams{};
  p.max_torque_nm.z() = -0.1;
  expectThrowsMentioning(p, "uav.max_torque_nm");
  p = QuadrotorParams{};
  p.linear_drag = -0.5;
  expectThrowsMentioning(p, "uav.linear_drag = -0.5: must be finite and >= 0");
  p = QuadrotorParams{};
  p.gravity = std::numeric_limits<double>::quiet_NaN();
  expectThrowsMentioning(p, "uav.gravity = nan");
}

}  // namespace
}  // namespace agtrack
