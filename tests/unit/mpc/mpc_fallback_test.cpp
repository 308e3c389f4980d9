// The fallback ladder of ModelPredictiveController (mpc.hpp), driven by fake backends injected
// through the SolverBackend interface.

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "agtrack/mpc/mpc.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;

enum class Fake { kReal, kFail, kThrow, kBudgetUnchanged, kNaN };

// Plays a script of behaviours, one per minimize() call (the last one repeats).
class ScriptedBackend final : public SolverBackend {
 public:
  ScriptedBackend(std::vector<Fake> script, int* calls)
      : script_(std::move(script)), calls_(calls), real_(makeNloptBackend(slsqp())) {}
  static MpcOptions slsqp() {
    MpcOptions o;
    o.algorithm = MpcAlgorithm::kSlsqp;
    return o;
  }

  SolveSummary minimize(NlpCallbacks& problem, Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper) override {
    const Fake f = script_[std::min(static_cast<size_t>(*calls_), script_.size() - 1)];
    ++*calls_;
    SolveSummary s;
    switch (f) {
      case Fake::kReal:
        return real_->minimize(problem, x, lower, upper);
      case Fake::kFail:
        s.status = SolveStatus::kFailure;
        s.message = "scripted failure";
        return s;
      case Fake::kThrow:
        throw std::runtime_error("scripted exception");
      case Fake::kBudgetUnchanged:
        s.status = SolveStatus::kMaxEvaluations;  // x left at the start point: finite, in bounds
        return s;
      case Fake::kNaN:
        x.setConstant(std::numeric_limits<double>::quiet_NaN());
        s.status = SolveStatus::kMaxEvaluations;
        return s;
    }
    return s;
  }

 private:
  std::vector<Fake> script_;
  int* calls_;
  std::unique_ptr<SolverBackend> real_;
};

class Fallback : public ::testing::Test {
 protected:
  ModelPredictiveController make(std::vector<Fake> script) {
    return ModelPredictiveController(options_, kT,
                                     std::make_unique<ScriptedBackend>(std::move(script), &calls_));
  }
  MpcInput input(double t, const Twist2& u_prev) {
    line_.preview(t, kT, options_.horizon, preview_);
    MpcInput in;
    in.t = t;
    in.pose = line_.at(t).pose() + Pose2(0.0, 0.02, 0.0);
    in.reference = line_.at(t);
    in.preview = &preview_;
    in.u_prev = u_prev;
    return in;
  }

  // The scripted backend plays the solve; the Gauss-Newton start would move the start plan the
  // tests check against.
  MpcOptions options_ = [] {
    MpcOptions o;
    o.gauss_newton_iterations = 0;
    return o;
  }();
  int calls_ = 0;
  LineReference line_{Pose2(0.0, 0.0, 0.0), 0.3};
  std::vector<ReferenceSample> preview_;
};

TEST_F(Fallback, SafeStopWhenBackendFailsWithoutPreviousPlan) {
  auto mpc = make({Fake::kFail});
  const MpcResult r = mpc.step(input(0.0, Twist2(0.3, 0.1)));
  EXPECT_EQ(r.fallback_rung, kRungSafeStop);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailure);
  EXPECT_EQ(r.summary.message, "scripted failure");
  EXPECT_EQ(calls_, 1);  // a cold start was the first attempt: no second cold start
  // Braked by |du_min| = (0.05, 0.2) per step towards zero, not set to zero.
  EXPECT_NEAR(r.u_m(0), 0.25, 1e-12);
  EXPECT_NEAR(r.u_m(1), 0.0, 1e-12);
  EXPECT_EQ(r.gamma, Twist2::Zero());
}

TEST_F(Fallback, ExceptionFromBackendIsContainedAndReported) {
  auto mpc = make({Fake::kThrow});
  MpcResult r;
  EXPECT_NO_THROW(r = mpc.step(input(0.0, Twist2(-0.2, -0.5))));
  EXPECT_EQ(r.fallback_rung, kRungSafeStop);
  EXPECT_EQ(r.summary.status, SolveStatus::kFailure);
  EXPECT_NE(r.summary.message.find("scripted exception"), std::string::npos) << r.summary.message;
  EXPECT_NEAR(r.u_m(0), -0.15, 1e-12);
  EXPECT_NEAR(r.u_m(1), -0.3, 1e-12);
}

TEST_F(Fallback, BestIterateAcceptedWhenBudgetExhaustedWithFiniteFeasiblePoint) {
  auto mpc = make({Fake::kBudgetUnchanged});
  const MpcResult r = mpc.step(input(0.0, Twist2(0.28, 0.0)));
  EXPECT_EQ(r.fallback_rung, kRungBestIterate);
  EXPECT_EQ(r.summary.status, SolveStatus::kMaxEvaluations);
  // The start point: feed-forward v_r = 0.3, rate limited from 0.28 by du_max = 0.05.
  EXPECT_NEAR(r.u_m(0), 0.3, 1e-12);
  EXPECT_NEAR(r.u_m(1), 0.0, 1e-12);
}

TEST_F(Fallback, NonFiniteIterateIsRejected) {
  auto mpc = make({Fake::kNaN});
  const MpcResult r = mpc.step(input(0.0, Twist2(0.1, 0.0)));
  EXPECT_EQ(r.fallback_rung, kRungSafeStop);
  EXPECT_EQ(r.summary.status, SolveStatus::kMaxEvaluations);
  EXPECT_TRUE(r.u_m.allFinite());
  EXPECT_NEAR(r.u_m(0), 0.05, 1e-12);
}

TEST_F(Fallback, ColdStartResolveWhenWarmStartedSolveFails) {
  auto mpc = make({Fake::kReal, Fake::kFail, Fake::kReal});
  const MpcResult first = mpc.step(input(0.0, Twist2(0.3, 0.0)));
  ASSERT_EQ(first.fallback_rung, kRungSolved);
  const MpcResult r = mpc.step(input(kT, first.u_m));
  EXPECT_EQ(calls_, 3);
  EXPECT_EQ(r.fallback_rung, kRungColdStart);
  EXPECT_EQ(r.summary.status, SolveStatus::kOk);
  EXPECT_GT(r.u_m(0), 0.2);
}

TEST_F(Fallback, PreviousPlanUsedWhenBothSolvesFailThenSafeStopWhenPlanRunsOut) {
  auto mpc = make({Fake::kReal, Fake::kFail});
  const MpcResult first = mpc.step(input(0.0, Twist2(0.3, 0.0)));
  ASSERT_EQ(first.fallback_rung, kRungSolved);
  const Eigen::Matrix2Xd plan = mpc.plan();
  Twist2 u = first.u_m;
  for (int k = 1; k <= options_.horizon; ++k) {
    const MpcResult r = mpc.step(input(k * kT, u));
    ASSERT_EQ(r.fallback_rung, kRungPreviousPlan) << "step " << k;
    EXPECT_EQ(r.summary.status, SolveStatus::kFailure);
    EXPECT_TRUE(r.u_m.isApprox(plan.col(std::min(k, options_.horizon - 1)), 1e-12));
    u = r.u_m;
  }
  const MpcResult stop = mpc.step(input((options_.horizon + 1) * kT, u));
  EXPECT_EQ(stop.fallback_rung, kRungSafeStop);
  EXPECT_LT(stop.u_m(0), u(0));
}

TEST_F(Fallback, ResetForgetsThePlan) {
  auto mpc = make({Fake::kReal, Fake::kFail});
  ASSERT_EQ(mpc.step(input(0.0, Twist2(0.3, 0.0))).fallback_rung, kRungSolved);
  mpc.reset();
  EXPECT_EQ(mpc.step(input(kT, Twist2(0.3, 0.0))).fallback_rung, kRungSafeStop);
}

}  // namespace
}  // namespace agtrack
