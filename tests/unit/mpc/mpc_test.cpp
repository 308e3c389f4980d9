#include "agtrack/mpc/mpc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "agtrack/model/tracking_error.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/mpc/preview.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;

MpcInput inputAt(const Reference& ref, double t, const Pose2& pose, const Twist2& u_prev,
                 double dt_pred, int n, std::vector<ReferenceSample>& buffer) {
  ref.preview(t, dt_pred, n, buffer);
  MpcInput in;
  in.t = t;
  in.pose = pose;
  in.reference = ref.at(t);
  in.preview = &buffer;
  in.u_prev = u_prev;
  return in;
}

TEST(ModelPredictiveController, StraightLineWithZeroErrorGivesFeedForwardInput) {
  MpcOptions o;
  o.xtol_rel = 1e-10;
  ModelPredictiveController mpc(o, kT);
  const LineReference line(Pose2(1.0, -2.0, 0.4), 0.5);
  std::vector<ReferenceSample> preview;
  // Started from rest the slack and du cost act; from u_prev = (v_r, 0) nothing should move.
  const MpcInput in =
      inputAt(line, 3.0, line.at(3.0).pose(), Twist2(0.5, 0.0), kT, o.horizon, preview);
  const MpcResult r = mpc.step(in);
  EXPECT_EQ(r.summary.status, SolveStatus::kOk) << r.summary.message;
  EXPECT_EQ(r.fallback_rung, kRungSolved);
  EXPECT_NEAR(r.u_m(0), 0.5, 1e-4);
  EXPECT_NEAR(r.u_m(1), 0.0, 1e-4);
  EXPECT_EQ(r.gamma, Twist2::Zero());
}

TEST(ModelPredictiveController, SlackIsZeroWhenIncrementBoundsAreLoose) {
  MpcOptions o;
  o.du_min = Twist2(-1.0, -3.0);
  o.du_max = Twist2(1.0, 3.0);
  ModelPredictiveController mpc(o, kT);
  const LineReference line(Pose2(0.0, 0.0, 0.0), 0.5);
  std::vector<ReferenceSample> preview;
  const MpcResult r =
      mpc.step(inputAt(line, 0.0, Pose2::Zero(), Twist2::Zero(), kT, o.horizon, preview));
  EXPECT_EQ(r.fallback_rung, kRungSolved);
  EXPECT_GT(r.u_m(0), 0.05);  // a real jump, only allowed because the bounds are loose
  EXPECT_EQ(r.gamma, Twist2::Zero());
}

TEST(ModelPredictiveController, SlackIsPositiveWhenForcedJumpExceedsIncrementBound) {
  MpcOptions o;
  o.du_max = Twist2(0.05, 0.2);
  o.du_min = -o.du_max;
  ModelPredictiveController mpc(o, kT);
  const LineReference line(Pose2(0.0, 0.0, 0.0), 0.5);
  std::vector<ReferenceSample> preview;
  const MpcResult r =
      mpc.step(inputAt(line, 0.0, Pose2::Zero(), Twist2::Zero(), kT, o.horizon, preview));
  EXPECT_EQ(r.fallback_rung, kRungSolved);
  EXPECT_GT(r.u_m(0), o.du_max(0));
  EXPECT_GT(r.gamma(0), 1e-3);
  EXPECT_NEAR(r.gamma(0), (r.u_m(0) - o.du_max(0)) / o.c_max(0), 1e-12);
  EXPECT_EQ(r.gamma(1), 0.0);
}

TEST(ModelPredictiveController, TimeBudgetExhaustedGivesTimeLimitStatusAndUsableInput) {
  MpcOptions o;
  o.max_solve_time_s = 1e-9;  // expires before the first iteration completes
  ModelPredictiveController mpc(o, kT);
  const LineReference line(Pose2(0.0, 0.0, 0.0), 0.5);
  std::vector<ReferenceSample> preview;
  const MpcResult r =
      mpc.step(inputAt(line, 0.0, Pose2(0.0, 0.1, 0.0), Twist2(0.5, 0.0), kT, o.horizon, preview));
  EXPECT_EQ(r.summary.status, SolveStatus::kTimeLimit);
  EXPECT_EQ(r.fallback_rung, kRungBestIterate);
  EXPECT_TRUE(r.u_m.allFinite());
  EXPECT_TRUE((r.u_m.array() >= o.u_min.array()).all() && (r.u_m.array() <= o.u_max.array()).all());
}

class FormulationEquivalence : public ::testing::TestWithParam<int> {};

TEST_P(FormulationEquivalence, LiteralAndReducedReachTheSameOptimum) {
  // Case 0: small offset, warm input; 1: start from rest (slack active); 2: state bounds on.
  const int c = GetParam();
  MpcOptions o;
  o.horizon = 10;
  o.xtol_rel = 1e-12;
  o.ftol_rel = 1e-14;
  o.max_evaluations = 2000;
  if (c == 2) {
    o.state_bounds = true;
    o.p_min = Pose2(-0.05, -0.05, -0.5);
    o.p_max = Pose2(0.05, 0.05, 0.5);
  }
  const CircleReference circle(Pose2(0.0, 0.0, 0.0), 0.3, 0.3);
  const double t = 2.0;
  const Pose2 pose = circle.at(t).pose() + Pose2(0.02, -0.03, 0.1);
  const Twist2 u_prev = c == 1 ? Twist2::Zero() : Twist2(0.3, 0.3);
  // Reduced (preconditioned, the default), reduced plain, literal.
  MpcResult results[3];
  for (int f = 0; f < 3; ++f) {
    o.formulation = f == 2 ? MpcFormulation::kLiteral : MpcFormulation::kReduced;
    o.precondition = f == 0;
    ModelPredictiveController mpc(o, kT);
    std::vector<ReferenceSample> preview;
    results[f] = mpc.step(inputAt(circle, t, pose, u_prev, kT, o.horizon, preview));
    EXPECT_EQ(results[f].fallback_rung, kRungSolved) << results[f].summary.message;
  }
  for (int f = 1; f < 3; ++f) {
    EXPECT_NEAR(results[0].summary.cost, results[f].summary.cost,
                1e-6 * (1.0 + results[0].summary.cost))
        << "variant " << f;
    EXPECT_LT((results[0].u_m - results[f].u_m).norm(), 1e-4) << "variant " << f;
    EXPECT_LT((results[0].gamma - results[f].gamma).norm(), 1e-3) << "variant " << f;
  }
  if (c == 1) {
    EXPECT_GT(results[0].gamma(0), 1e-3);  // the slack is active in this case
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, FormulationEquivalence, ::testing::Values(0, 1, 2));

}  // namespace
}  // namespace agtrack
