#include "agtrack/mpc/options.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace agtrack {
namespace {

// Expects validate() to throw std::invalid_argument whose message starts with "mpc.<key> = ".
void expectRejected(const std::function<void(MpcOptions&)>& edit, const std::string& key,
                    double T = 0.02) {
  MpcOptions o;
  edit(o);
  try {
    o.validate(T);
    ADD_FAILURE() << "no exception for mpc." << key;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("mpc." + key + " = ", 0), 0u) << msg;
    EXPECT_NE(msg.find(": "), std::string::npos) << msg;
  }
}

TEST(MpcOptions, DefaultsAreValid) { EXPECT_NO_THROW(MpcOptions{}.validate(0.02)); }

TEST(MpcOptions, PredictionPeriodDefaultsToControlPeriod) {
  MpcOptions o;
  EXPECT_DOUBLE_EQ(o.predictionPeriod(0.02), 0.02);
  o.dt_pred = 0.1;
  EXPECT_DOUBLE_EQ(o.predictionPeriod(0.02), 0.1);
  EXPECT_NO_THROW(o.validate(0.02));
}

TEST(MpcOptions, RejectsPredictionPeriodThatIsNotAMultipleOfT) {
  expectRejected([](MpcOptions& o) { o.dt_pred = 0.03; }, "dt_pred");
  expectRejected([](MpcOptions& o) { o.dt_pred = 0.01; }, "dt_pred");
  expectRejected([](MpcOptions& o) { o.dt_pred = -0.04; }, "dt_pred");
}

TEST(MpcOptions, RejectsBadHorizonAndPeriod) {
  expectRejected([](MpcOptions& o) { o.horizon = 0; }, "horizon");
  expectRejected([](MpcOptions&) {}, "control_period", 0.0);
}

TEST(MpcOptions, RejectsBadWeights) {
  expectRejected([](MpcOptions& o) { o.V(0, 0) = -1.0; }, "V");
  expectRejected([](MpcOptions& o) { o.Y(0, 1) = 0.5; }, "Y");  // not symmetric
  expectRejected([](MpcOptions& o) { o.W.setZero(); }, "W");
  expectRejected(
      [](MpcOptions& o) {
        o.W(0, 1) = o.W(1, 0) = -0.1;  // positive definite, but breaks the slack elimination
      },
      "W");
  expectRejected([](MpcOptions& o) { o.terminal_factor = 0.0; }, "terminal_factor");
}

TEST(MpcOptions, AcceptsNegativeWOffDiagonalInLiteralFormulation) {
  MpcOptions o;
  o.formulation = MpcFormulation::kLiteral;
  o.W(0, 1) = o.W(1, 0) = -0.1;
  EXPECT_NO_THROW(o.validate(0.02));
}

TEST(MpcOptions, RejectsBadBounds) {
  expectRejected([](MpcOptions& o) { o.u_min(0) = 1.0; }, "u_min");
  expectRejected([](MpcOptions& o) { o.u_min(1) = 0.1; }, "u_min");  // zero must be admissible
  expectRejected([](MpcOptions& o) { o.du_max(0) = 0.0; }, "du_max");
  expectRejected([](MpcOptions& o) { o.c_min(1) = 0.0; }, "c_min");
  expectRejected([](MpcOptions& o) { o.c_max(0) = -0.05; }, "c_max");
  expectRejected(
      [](MpcOptions& o) {
        o.state_bounds = true;
        o.p_min(2) = 5.0;
      },
      "p_min");
}

TEST(MpcOptions, RejectsLbfgsWithConstraints) {
  expectRejected(
      [](MpcOptions& o) {
        o.algorithm = MpcAlgorithm::kLbfgs;
        o.formulation = MpcFormulation::kLiteral;
      },
      "algorithm");
  expectRejected(
      [](MpcOptions& o) {
        o.algorithm = MpcAlgorithm::kLbfgs;
        o.state_bounds = true;
      },
      "algorithm");
}

TEST(MpcOptions, HorizonAboveTheDenseLimitNeedsLbfgs) {
  MpcOptions o;
  o.horizon = 80;
  EXPECT_NO_THROW(o.validate(0.02));  // auto: lbfgs for the reduced unicycle problem
  EXPECT_EQ(o.resolved().algorithm, MpcAlgorithm::kLbfgs);
  expectRejected([](MpcOptions& p) { p.horizon = MpcOptions::kMaxHorizon + 1; }, "horizon");
  expectRejected(
      [](MpcOptions& p) {
        p.horizon = MpcOptions::kMaxDenseHorizon + 1;
        p.algorithm = MpcAlgorithm::kSlsqp;
      },
      "horizon");
  expectRejected(
      [](MpcOptions& p) {
        p.horizon = MpcOptions::kMaxDenseHorizon + 1;
        p.state_bounds = true;  // auto resolves to slsqp
      },
      "horizon");
}

TEST(MpcOptions, SlowAlgorithmsHaveABoundedEvaluationBudget) {
  // 1000 evaluations (the default) at horizon 20 is the most MMA, CCSAQ and AUGLAG may do.
  for (const MpcAlgorithm a : {MpcAlgorithm::kMma, MpcAlgorithm::kCcsaq, MpcAlgorithm::kAuglag}) {
    MpcOptions o;
    o.algorithm = a;
    EXPECT_NO_THROW(o.validate(0.02)) << algorithmName(a);
    o.horizon = 10;
    o.max_evaluations = 2000;
    EXPECT_NO_THROW(o.validate(0.02)) << algorithmName(a);
    expectRejected(
        [a](MpcOptions& p) {
          p.algorithm = a;
          p.horizon = 21;
        },
        "max_evaluations");
    expectRejected(
        [a](MpcOptions& p) {
          p.algorithm = a;
          p.max_evaluations = 1001;
        },
        "max_evaluations");
  }
  MpcOptions slsqp;  // the dense horizon limit alone bounds SLSQP (measured 0.6 s/s at n = 50)
  slsqp.algorithm = MpcAlgorithm::kSlsqp;
  slsqp.horizon = MpcOptions::kMaxDenseHorizon;
  slsqp.max_evaluations = 10000;
  EXPECT_NO_THROW(slsqp.validate(0.02));
}

TEST(MpcOptions, AutoResolvesToLbfgsOnlyWhereGaussNewtonApplies) {
  MpcOptions o;
  EXPECT_EQ(o.resolved().algorithm, MpcAlgorithm::kLbfgs);
  EXPECT_EQ(o.resolved().max_evaluations,
            MpcOptions::kAutoEvaluationsBase + MpcOptions::kAutoEvaluationsPerStep * o.horizon);
  o.model = MpcModel::kPolar;
  EXPECT_EQ(o.resolved().algorithm, MpcAlgorithm::kSlsqp);
  o.model = MpcModel::kUnicycle;
  o.formulation = MpcFormulation::kLiteral;
  EXPECT_EQ(o.resolved().algorithm, MpcAlgorithm::kSlsqp);
}

TEST(MpcOptions, RejectsBadSolverSettings) {
  expectRejected([](MpcOptions& o) { o.max_evaluations = -1; }, "max_evaluations");
  expectRejected([](MpcOptions& o) { o.gauss_newton_iterations = 51; }, "gauss_newton_iterations");
  expectRejected([](MpcOptions& o) { o.max_solve_time_s = -1.0; }, "max_solve_time_s");
  expectRejected(
      [](MpcOptions& o) {
        o.xtol_rel = 0.0;
        o.ftol_rel = 0.0;
      },
      "xtol_rel");
}

}  // namespace
}  // namespace agtrack
