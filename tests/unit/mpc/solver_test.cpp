#include "agtrack/mpc/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace agtrack {
namespace {

// min (x0 - 2)^2 + 10 (x1 - x0^2)^2 s.t. x0 + x1 <= bound, box [-5, 5]^2.
class SmallNlp final : public NlpCallbacks {
 public:
  explicit SmallNlp(double bound, bool nan = false) : bound_(bound), nan_(nan) {}
  int dimension() const override { return 2; }
  int numInequalities() const override { return 1; }
  double cost(const double* x, double* g) override {
    if (nan_) return std::numeric_limits<double>::quiet_NaN();
    const double r = x[1] - x[0] * x[0];
    if (g) {
      g[0] = 2 * (x[0] - 2) - 40 * r * x[0];
      g[1] = 20 * r;
    }
    return (x[0] - 2) * (x[0] - 2) + 10 * r * r;
  }
  void inequalities(const double* x, double* c, double* jac) override {
    c[0] = x[0] + x[1] - bound_;
    if (jac) jac[0] = jac[1] = 1.0;
  }

 private:
  double bound_;
  bool nan_;
};

class NloptBackendTest : public ::testing::TestWithParam<MpcAlgorithm> {};

TEST_P(NloptBackendTest, SolvesConstrainedProblemAndReusesItself) {
  MpcOptions o;
  o.algorithm = GetParam();
  o.xtol_rel = 1e-10;
  o.max_evaluations = 5000;
  auto backend = makeNloptBackend(o);
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(2, -5.0);
  const Eigen::VectorXd upper = Eigen::VectorXd::Constant(2, 5.0);
  for (int repeat = 0; repeat < 2; ++repeat) {
    SmallNlp unconstrained(100.0);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
    const SolveSummary s = backend->minimize(unconstrained, x, lower, upper);
    EXPECT_EQ(s.status, SolveStatus::kOk) << s.message;
    EXPECT_TRUE(s.message.empty());
    EXPECT_NEAR(x(0), 2.0, 1e-4);
    EXPECT_NEAR(x(1), 4.0, 1e-3);
    EXPECT_NEAR(s.cost, 0.0, 1e-7);
    EXPECT_GT(s.evaluations, 0);
    SmallNlp active(3.0);  // optimum on x0 + x1 = 3: x0 = (-1 + sqrt(13)) / 2 approx.
    x.setZero();
    const SolveSummary c = backend->minimize(active, x, lower, upper);
    EXPECT_EQ(c.status, SolveStatus::kOk) << c.message;
    EXPECT_NEAR(x(0) + x(1), 3.0, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Algorithms, NloptBackendTest,
                         ::testing::Values(MpcAlgorithm::kSlsqp, MpcAlgorithm::kMma,
                                           MpcAlgorithm::kCcsaq, MpcAlgorithm::kAuglag),
                         [](const auto& param_info) { return algorithmName(param_info.param); });

// These problems have inequality constraints: SLSQP (the default resolves to L-BFGS, box only).
MpcOptions slsqp() {
  MpcOptions o;
  o.algorithm = MpcAlgorithm::kSlsqp;
  return o;
}

TEST(NloptBackend, ReportsMaxEvaluationsWithBestIterate) {
  MpcOptions o = slsqp();
  o.max_evaluations = 3;
  o.xtol_rel = 1e-14;
  auto backend = makeNloptBackend(o);
  SmallNlp p(100.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  const SolveSummary s = backend->minimize(p, x, Eigen::VectorXd::Constant(2, -5.0),
                                           Eigen::VectorXd::Constant(2, 5.0));
  EXPECT_EQ(s.status, SolveStatus::kMaxEvaluations);
  EXPECT_LE(s.evaluations, 3);
  EXPECT_TRUE(x.allFinite());
  EXPECT_LT(s.cost, 4.0);  // better than the start (cost 4 at 0)
}

TEST(NloptBackend, NonFiniteCostIsInvalidProblem) {
  auto backend = makeNloptBackend(slsqp());
  SmallNlp p(100.0, true);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  const SolveSummary s = backend->minimize(p, x, Eigen::VectorXd::Constant(2, -5.0),
                                           Eigen::VectorXd::Constant(2, 5.0));
  EXPECT_EQ(s.status, SolveStatus::kInvalidProblem);
  EXPECT_FALSE(s.message.empty());
}

TEST(NloptBackend, InfeasibleConstraintsAreReported) {
  auto backend = makeNloptBackend(slsqp());
  SmallNlp p(-20.0);  // x0 + x1 <= -20 is impossible inside the box [-5, 5]^2
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  const SolveSummary s = backend->minimize(p, x, Eigen::VectorXd::Constant(2, -5.0),
                                           Eigen::VectorXd::Constant(2, 5.0));
  EXPECT_NE(s.status, SolveStatus::kOk);
  EXPECT_FALSE(s.message.empty());
}

TEST(SolveStatus, NamesAreStable) {
  EXPECT_STREQ(toString(SolveStatus::kOk), "ok");
  EXPECT_STREQ(toString(SolveStatus::kTimeLimit), "time_limit");
  EXPECT_EQ(static_cast<int>(SolveStatus::kInvalidProblem), 5);
}

}  // namespace
}  // namespace agtrack
