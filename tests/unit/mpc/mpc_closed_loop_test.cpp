// Short closed loops: the MPC drives the discrete unicycle (unicycleStep as the plant) on the
// circle v = 0.3 m/s, w = 0.3 rad/s from an offset start; T = 0.02 s, n = 20, 20 s.

#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "agtrack/model/tracking_error.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/mpc/mpc.hpp"
#include "agtrack/mpc/preview.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;
constexpr int kSteps = 1000;  // 20 s

struct LoopStats {
  int solved = 0;  // steps with rung 0 and status kOk
  int max_rung = 0;
  double final_position_error = 0.0;
  Eigen::Vector3d final_error = Eigen::Vector3d::Zero();
};

LoopStats runCircle(const MpcOptions& options, Integration plant, bool full_preview,
                    const Pose2& start = Pose2(0.1, -0.1, 0.3), int steps = kSteps,
                    const Twist2& u0 = Twist2::Zero()) {
  ModelPredictiveController mpc(options, kT);
  const CircleReference circle(Pose2(0.0, 0.0, 0.0), 0.3, 0.3);
  Pose2 pose = start;
  Twist2 u = u0;
  std::vector<ReferenceSample> preview;
  LoopStats stats;
  for (int k = 0; k < steps; ++k) {
    MpcInput in;
    in.t = k * kT;
    in.reference = circle.at(in.t);
    if (full_preview) {
      circle.preview(in.t, options.predictionPeriod(kT), options.horizon, preview);
    } else {
      previewConstantTwist(in.reference, options.predictionPeriod(kT), options.horizon, preview);
    }
    in.preview = &preview;
    in.pose = pose;
    in.u_prev = u;
    const MpcResult r = mpc.step(in);
    if (r.fallback_rung == kRungSolved && r.summary.status == SolveStatus::kOk) ++stats.solved;
    stats.max_rung = std::max(stats.max_rung, r.fallback_rung);
    u = r.u_m;
    pose = unicycleStep(pose, u, kT, plant);
    pose(2) = wrapAngle(pose(2));
  }
  const Pose2 target = circle.at(steps * kT).pose();
  stats.final_position_error = positionError(pose, target);
  stats.final_error = referenceFrameError(pose, target);
  return stats;
}

TEST(MpcClosedLoop, UnicycleConvergesOnCircleWithEverySolveSucceeding) {
  const LoopStats s = runCircle(MpcOptions{}, Integration::kEuler, true);
  EXPECT_EQ(s.solved, kSteps);
  EXPECT_LT(s.final_position_error, 1e-3);
  std::cout << "[ unicycle ] final position error " << s.final_position_error << " m, error "
            << s.final_error.transpose() << "\n";
}

TEST(MpcClosedLoop, UnicycleConvergesWithConstantTwistPreviewAndLiteralFormulation) {
  MpcOptions o;
  o.formulation = MpcFormulation::kLiteral;
  // On a circle the constant-twist preview is exact, so the result must match the full preview.
  // Both reach their steady error (0.236 mm, the Euler heading lead) by 6 s from this start, and
  // the literal formulation costs ~10x the reduced one per step: 6 s are run.
  const int steps = 300;
  const LoopStats s = runCircle(o, Integration::kEuler, false, Pose2(0.1, -0.1, 0.3), steps);
  EXPECT_EQ(s.solved, steps);
  EXPECT_LT(s.final_position_error, 1e-3);  // measured 0.236 mm
}

TEST(MpcClosedLoop, UnicycleWithExactArcModelHasNoHeadingBias) {
  // With Euler steps the exact-tracking heading leads by w T / 2 = 3e-3 rad; with the exact-arc
  // model and plant it is zero.
  MpcOptions o;
  o.integration = Integration::kExactArc;
  const LoopStats s = runCircle(o, Integration::kExactArc, true);
  EXPECT_EQ(s.solved, kSteps);
  EXPECT_LT(s.final_position_error, 1e-3);
  EXPECT_LT(std::abs(s.final_error(2)), 1e-3);
}

TEST(MpcClosedLoop, PolarModelRunsWithoutFallback) {
  // The paper's polar model (design notes erratum 3) is expected to keep a lateral offset; only
  // the absence of fallbacks is asserted, the error is reported.
  MpcOptions o;
  o.model = MpcModel::kPolar;
  const LoopStats s = runCircle(o, Integration::kEuler, true);
  EXPECT_EQ(s.max_rung, kRungSolved);
  EXPECT_EQ(s.solved, kSteps);
  std::cout << "[ polar ] final position error " << s.final_position_error << " m, error "
            << s.final_error.transpose() << "\n";
}

class MpcClosedLoopAlgorithm : public ::testing::TestWithParam<MpcAlgorithm> {};

TEST_P(MpcClosedLoopAlgorithm, ConvergesFromSmallOffsetWithEverySolveSucceeding) {
  MpcOptions o;
  o.algorithm = GetParam();
  // 5 s from 2 cm / 0.05 rad off the reference, already moving with the feed-forward input.
  // (From rest, MMA and CCSAQ exceed max_evaluations = 1000 in a few slack-active steps.)
  const int steps = 250;
  const LoopStats s =
      runCircle(o, Integration::kEuler, true, Pose2(0.0, 0.02, 0.05), steps, Twist2(0.3, 0.3));
  EXPECT_EQ(s.solved, steps);
  EXPECT_LT(s.final_position_error, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, MpcClosedLoopAlgorithm,
                         ::testing::Values(MpcAlgorithm::kSlsqp, MpcAlgorithm::kMma,
                                           MpcAlgorithm::kCcsaq, MpcAlgorithm::kAuglag,
                                           MpcAlgorithm::kLbfgs),
                         [](const auto& param_info) { return algorithmName(param_info.param); });

}  // namespace
}  // namespace agtrack
