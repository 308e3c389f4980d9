#include "agtrack/mpc/problem.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "agtrack/mpc/preview.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {
namespace {

struct RandomStep {
  Pose2 pose;
  ReferenceSample now;
  std::vector<ReferenceSample> preview;
  Twist2 u_prev;
};

RandomStep randomStep(std::mt19937& rng, int n, double dt) {
  std::uniform_real_distribution<double> off(-0.3, 0.3), unit(-1.0, 1.0);
  const CircleReference circle(Pose2(0.0, 0.0, 0.0), 0.3, 0.3);
  RandomStep s;
  s.now = circle.at(5.0 + 5.0 * (unit(rng) + 1.0));
  s.pose = s.now.pose() + Pose2(off(rng), off(rng), 2.0 * off(rng));
  circle.preview(s.now.t, dt, n, s.preview);
  s.u_prev = Twist2(0.3 + 0.2 * unit(rng), 0.3 + 0.5 * unit(rng));
  return s;
}

// Random x inside the box with increments that often exceed du_max (slack active).
Eigen::VectorXd randomVariables(std::mt19937& rng, const MpcProblem& p, bool literal) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd x(p.dimension());
  if (!literal) {
    for (int j = 0; j < p.horizon(); ++j) {
      x.segment<2>(2 * j) = Eigen::Vector2d(0.3 + 0.3 * unit(rng), 0.3 + 1.0 * unit(rng));
    }
  } else {
    for (int j = 0; j < p.horizon(); ++j) {
      x.segment<2>(2 * j) = Eigen::Vector2d(0.08 * unit(rng), 0.3 * unit(rng));
      x.segment<2>(2 * (p.horizon() + j)) = Eigen::Vector2d(1.0 + unit(rng), 1.0 + unit(rng));
    }
  }
  return x;
}

// (model, formulation, integration, assumed actuator lag [s]; unicycle only)
class ProblemGradient
    : public ::testing::TestWithParam<std::tuple<MpcModel, MpcFormulation, Integration, double>> {
 protected:
  // The lagged model starts from a velocity state away from the plan.
  Twist2 velocity() const {
    return std::get<3>(GetParam()) > 0.0 ? Twist2(0.1, -0.4) : Twist2::Zero();
  }
  MpcOptions options() const {
    MpcOptions o;
    o.lag_tau_s = std::get<3>(GetParam());
    o.model = std::get<0>(GetParam());
    o.formulation = std::get<1>(GetParam());
    o.integration = std::get<2>(GetParam());
    o.horizon = 8;
    o.dt_pred = 0.1;
    o.terminal_factor = 3.0;
    o.V << 10, 1, 0, 1, 8, 0.5, 0, 0.5, 2;  // non-diagonal to exercise the full products
    o.Y << 0.5, 0.1, 0.1, 0.3;
    o.W << 40, 5, 5, 20;
    o.state_bounds = true;
    return o;
  }
};

TEST_P(ProblemGradient, CostGradientMatchesCentralDifferences) {
  std::mt19937 rng(7);
  const MpcOptions o = options();
  MpcProblem p(o, 0.02);
  for (int trial = 0; trial < 20; ++trial) {
    RandomStep s = randomStep(rng, o.horizon, 0.1);
    p.update(s.pose, s.now, &s.preview, s.u_prev, nullptr, nullptr, velocity());
    Eigen::VectorXd x = randomVariables(rng, p, o.formulation == MpcFormulation::kLiteral);
    Eigen::VectorXd g(p.dimension());
    const double f = p.cost(x.data(), g.data());
    EXPECT_DOUBLE_EQ(f, p.cost(x.data(), nullptr));
    const double h = 1e-6;
    for (int i = 0; i < p.dimension(); ++i) {
      Eigen::VectorXd xp = x, xm = x;
      xp(i) += h;
      xm(i) -= h;
      const double fd = (p.cost(xp.data(), nullptr) - p.cost(xm.data(), nullptr)) / (2 * h);
      EXPECT_NEAR(g(i), fd, 1e-5 * (1.0 + std::abs(fd))) << "variable " << i << " trial " << trial;
    }
  }
}

TEST_P(ProblemGradient, ConstraintJacobianMatchesCentralDifferences) {
  std::mt19937 rng(11);
  const MpcOptions o = options();
  MpcProblem p(o, 0.02);
  const int m = p.numInequalities(), d = p.dimension();
  ASSERT_GT(m, 0);
  for (int trial = 0; trial < 10; ++trial) {
    RandomStep s = randomStep(rng, o.horizon, 0.1);
    p.update(s.pose, s.now, &s.preview, s.u_prev, nullptr, nullptr, velocity());
    Eigen::VectorXd x = randomVariables(rng, p, o.formulation == MpcFormulation::kLiteral);
    Eigen::VectorXd c(m), cp(m), cm(m), c2(m);
    std::vector<double> jac(static_cast<size_t>(m * d));
    p.inequalities(x.data(), c.data(), jac.data());
    p.inequalities(x.data(), c2.data(), nullptr);
    EXPECT_LT((c - c2).cwiseAbs().maxCoeff(), 1e-15);
    const double h = 1e-6;
    for (int i = 0; i < d; ++i) {
      Eigen::VectorXd xp = x, xm = x;
      xp(i) += h;
      xm(i) -= h;
      p.inequalities(xp.data(), cp.data(), nullptr);
      p.inequalities(xm.data(), cm.data(), nullptr);
      for (int r = 0; r < m; ++r) {
        const double fd = (cp(r) - cm(r)) / (2 * h);
        EXPECT_NEAR(jac[static_cast<size_t>(r * d + i)], fd, 1e-6 * (1.0 + std::abs(fd)))
            << "row " << r << " variable " << i << " trial " << trial;
      }
    }
  }
}

// Every model x formulation x integration; the lag for the unicycle only (the polar model is the
// paper's and has none).
std::vector<std::tuple<MpcModel, MpcFormulation, Integration, double>> gradientCases() {
  std::vector<std::tuple<MpcModel, MpcFormulation, Integration, double>> cases;
  for (const MpcModel m : {MpcModel::kUnicycle, MpcModel::kPolar}) {
    for (const MpcFormulation f : {MpcFormulation::kReduced, MpcFormulation::kLiteral}) {
      for (const Integration i : {Integration::kEuler, Integration::kExactArc}) {
        for (const double lag : {0.0, 0.15}) {
          if (lag == 0.0 || m == MpcModel::kUnicycle) cases.emplace_back(m, f, i, lag);
        }
      }
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(
    ModelsAndFormulations, ProblemGradient, ::testing::ValuesIn(gradientCases()),
    [](const auto& param_info) {
      return std::string(std::get<0>(param_info.param) == MpcModel::kUnicycle ? "Unicycle"
                                                                              : "Polar") +
             (std::get<1>(param_info.param) == MpcFormulation::kReduced ? "Reduced" : "Literal") +
             (std::get<2>(param_info.param) == Integration::kEuler ? "Euler" : "ExactArc") +
             (std::get<3>(param_info.param) > 0.0 ? "Lagged" : "");
    });

TEST(MpcProblem, LiteralAndReducedCostsAgreeAtMinimalSlack) {
  std::mt19937 rng(3);
  MpcOptions o;
  o.horizon = 6;
  MpcProblem reduced(o, 0.02);
  o.formulation = MpcFormulation::kLiteral;
  MpcProblem literal(o, 0.02);
  for (int trial = 0; trial < 10; ++trial) {
    RandomStep s = randomStep(rng, o.horizon, 0.02);
    reduced.update(s.pose, s.now, &s.preview, s.u_prev);
    literal.update(s.pose, s.now, &s.preview, s.u_prev);
    const Eigen::VectorXd u = randomVariables(rng, reduced, false);
    Eigen::Matrix2Xd U(2, o.horizon), back(2, o.horizon);
    reduced.inputsFromVariables(u.data(), U);
    Eigen::VectorXd x(literal.dimension());
    literal.variablesFromInputs(U, x.data());
    literal.inputsFromVariables(x.data(), back);
    EXPECT_LT((U - back).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(reduced.cost(u.data(), nullptr), literal.cost(x.data(), nullptr), 1e-9);
  }
}

TEST(MpcProblem, GaussNewtonHessianIsExactForPolarModelWithSlackActive) {
  // The polar prediction is linear in U, so the cost is piecewise quadratic and the Gauss-Newton
  // Hessian (with the active slack terms) is its exact Hessian: compare with differences of the
  // analytic gradient.
  MpcOptions o;
  o.model = MpcModel::kPolar;
  o.horizon = 6;
  o.V << 10, 1, 0, 1, 8, 0, 0, 0, 1;
  o.Y << 0.5, 0.1, 0.1, 0.3;
  MpcProblem p(o, 0.02);
  std::mt19937 rng(9);
  RandomStep s = randomStep(rng, o.horizon, 0.02);
  p.update(s.pose, s.now, &s.preview, s.u_prev);
  Eigen::VectorXd u = randomVariables(rng, p, false);
  Eigen::Matrix2Xd U = Eigen::Map<const Eigen::Matrix2Xd>(u.data(), 2, o.horizon);
  Eigen::MatrixXd H;
  p.gaussNewtonHessian(U, H);
  const int N = p.dimension();
  Eigen::VectorXd gp(N), gm(N);
  const double h = 1e-7;
  for (int i = 0; i < N; ++i) {
    Eigen::VectorXd up = u, um = u;
    up(i) += h;
    um(i) -= h;
    p.cost(up.data(), gp.data());
    p.cost(um.data(), gm.data());
    const Eigen::VectorXd col = (gp - gm) / (2 * h);
    EXPECT_LT((col - H.col(i)).norm(), 1e-5 * (1.0 + col.norm())) << "column " << i;
  }
}

TEST(MpcProblem, RelaxingFactorIsZeroInsideAndLinearOutsideTheIncrementBounds) {
  MpcOptions o;  // du in [-0.05, 0.05] x [-0.2, 0.2], c = -+0.05
  MpcProblem p(o, 0.02);
  EXPECT_EQ(p.relaxingFactor(Twist2(0.05, -0.2)), Twist2::Zero());
  EXPECT_TRUE(p.relaxingFactor(Twist2(0.06, -0.25)).isApprox(Twist2(0.2, 1.0), 1e-12));
  EXPECT_TRUE(p.relaxingFactor(Twist2(-0.1, 0.3)).isApprox(Twist2(1.0, 2.0), 1e-12));
}

TEST(MpcProblem, UpdateThrowsWhenUnicyclePreviewIsMissingOrShort) {
  MpcOptions o;
  MpcProblem p(o, 0.02);
  ReferenceSample now;
  std::vector<ReferenceSample> short_preview(3);
  EXPECT_THROW(p.update(Pose2::Zero(), now, nullptr, Twist2::Zero()), std::invalid_argument);
  EXPECT_THROW(p.update(Pose2::Zero(), now, &short_preview, Twist2::Zero()), std::invalid_argument);
  o.model = MpcModel::kPolar;
  MpcProblem polar(o, 0.02);
  EXPECT_NO_THROW(polar.update(Pose2::Zero(), now, nullptr, Twist2::Zero()));
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(MpcProblem, RiccatiStepEqualsTheDenseGaussNewtonStep) {
  std::mt19937 rng(5);
  for (const double lag : {0.0, 0.12}) {
    MpcOptions o;
    o.horizon = 15;
    o.lag_tau_s = lag;
    o.V << 10, 1, 0, 1, 8, 0.5, 0, 0.5, 2;
    o.W << 40, 0, 0, 20;  // diagonal: the eliminated slack's curvature
    MpcProblem p(o, 0.02);
    for (int trial = 0; trial < 10; ++trial) {
      RandomStep s = randomStep(rng, o.horizon, 0.02);
      p.update(s.pose, s.now, &s.preview, s.u_prev, nullptr, nullptr, Twist2(0.2, -0.3));
      const Eigen::VectorXd x = randomVariables(rng, p, false);  // slack often active
      Eigen::Matrix2Xd U = Eigen::Map<const Eigen::Matrix2Xd>(x.data(), 2, o.horizon);
      Eigen::VectorXd grad(p.dimension());
      p.cost(x.data(), grad.data());
      Eigen::MatrixXd H;
      p.gaussNewtonHessian(U, H);
      const Eigen::VectorXd dense = -H.ldlt().solve(grad);
      Eigen::Matrix2Xd step;
      ASSERT_TRUE(p.gaussNewtonStep(U, step));
      const Eigen::Map<const Eigen::VectorXd> riccati(step.data(), p.dimension());
      // Both solve H dU = -g; H is ill-conditioned (weights 0.1 to 400), so compare residuals.
      // Measured: relative residuals up to 4.8e-12, steps apart by up to 1.1e-6 relative.
      EXPECT_LT((H * riccati + grad).norm(), 3e-11 * grad.norm()) << "lag " << lag << " " << trial;
      EXPECT_LT((riccati - dense).norm(), 5e-6 * dense.norm()) << "lag " << lag << " " << trial;
    }
  }
}

}  // namespace
}  // namespace agtrack
