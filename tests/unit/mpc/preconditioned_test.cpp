// The private preconditioned formulation (lib/src/mpc/preconditioned.hpp).

#include "mpc/preconditioned.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "agtrack/reference/reference.hpp"

namespace agtrack {
namespace {

class Preconditioned : public ::testing::TestWithParam<MpcModel> {
 protected:
  void SetUp() override {
    options_.model = GetParam();
    options_.horizon = 8;
    options_.state_bounds = true;
    problem_ = std::make_unique<MpcProblem>(options_, 0.02);
    const CircleReference circle(Pose2(0.0, 0.0, 0.0), 0.3, 0.3);
    circle.preview(1.0, 0.02, options_.horizon, preview_);
    problem_->update(circle.at(1.0).pose() + Pose2(0.05, -0.03, 0.2), circle.at(1.0), &preview_,
                     Twist2(0.0, 0.1));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    U_.resize(2, options_.horizon);
    for (int j = 0; j < options_.horizon; ++j) {
      U_.col(j) = Twist2(0.3 + 0.2 * unit(rng), 0.3 + 0.5 * unit(rng));
    }
  }

  MpcOptions options_;
  std::unique_ptr<MpcProblem> problem_;
  std::vector<ReferenceSample> preview_;
  Eigen::Matrix2Xd U_;
};

TEST_P(Preconditioned, StartCoordinatesMapBackToTheStartPlan) {
  PreconditionedNlp pre(*problem_, options_);
  Eigen::VectorXd z(pre.dimension());
  pre.prepare(U_, z.data());
  Eigen::Matrix2Xd back(2, options_.horizon);
  pre.inputs(z.data(), back);
  EXPECT_LT((back - U_).cwiseAbs().maxCoeff(), 1e-12);
  // Same cost as the unpreconditioned problem at the same plan.
  EXPECT_NEAR(pre.cost(z.data(), nullptr), problem_->cost(U_.data(), nullptr), 1e-12);
}

TEST_P(Preconditioned, GaussNewtonCurvatureIsIdentityInNewCoordinates) {
  PreconditionedNlp pre(*problem_, options_);
  Eigen::VectorXd z(pre.dimension());
  pre.prepare(U_, z.data());
  // Columns of P are the images of unit vectors in z.
  const int N = pre.dimension();
  Eigen::MatrixXd P(N, N), H;
  Eigen::Matrix2Xd col(2, options_.horizon);
  for (int i = 0; i < N; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Unit(N, i);
    pre.inputs(e.data(), col);
    P.col(i) = Eigen::Map<const Eigen::VectorXd>(col.data(), N);
  }
  problem_->gaussNewtonHessian(U_, H);
  H.diagonal().array() += PreconditionedNlp::kRidge * (1.0 + H.diagonal().maxCoeff());
  EXPECT_LT((P.transpose() * H * P - Eigen::MatrixXd::Identity(N, N)).norm(), 1e-9);
}

TEST_P(Preconditioned, GradientsMatchCentralDifferences) {
  PreconditionedNlp pre(*problem_, options_);
  const int N = pre.dimension(), m = pre.numInequalities();
  Eigen::VectorXd z(N);
  pre.prepare(U_, z.data());
  z.array() += 0.1;  // away from the start
  Eigen::VectorXd g(N), c(m), cp(m), cm(m);
  std::vector<double> jac(static_cast<size_t>(m * N));
  pre.cost(z.data(), g.data());
  pre.inequalities(z.data(), c.data(), jac.data());
  const double h = 1e-6;
  for (int i = 0; i < N; ++i) {
    Eigen::VectorXd zp = z, zm = z;
    zp(i) += h;
    zm(i) -= h;
    const double fd = (pre.cost(zp.data(), nullptr) - pre.cost(zm.data(), nullptr)) / (2 * h);
    EXPECT_NEAR(g(i), fd, 1e-5 * (1.0 + std::abs(fd))) << "variable " << i;
    pre.inequalities(zp.data(), cp.data(), nullptr);
    pre.inequalities(zm.data(), cm.data(), nullptr);
    for (int r = 0; r < m; ++r) {
      const double fdc = (cp(r) - cm(r)) / (2 * h);
      EXPECT_NEAR(jac[static_cast<size_t>(r * N + i)], fdc, 1e-6 * (1.0 + std::abs(fdc)))
          << "row " << r << " variable " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Preconditioned,
                         ::testing::Values(MpcModel::kUnicycle, MpcModel::kPolar));

}  // namespace
}  // namespace agtrack
