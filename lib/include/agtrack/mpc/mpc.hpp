#pragma once
// Model predictive controller with relaxing factor (paper sec. 3.2): computes the feedback input
// u_m(k) from the measured pose and the reference preview. The disturbance feed-forward u_d and
// the Controller interface are wrapped around it elsewhere (u = u_m - u_d, Remark 4).
//
// Fallback ladder: step() never throws for solver failures and never returns a silent zero.
// MpcResult::fallback_rung says which rung produced u_m; summary.status is the status of the
// last solve attempted.
//
//   rung | condition                                         | u_m(k)
//   -----+---------------------------------------------------+----------------------------------
//    0   | solve returned kOk (feasible)                     | plan[0] of the solution
//    1   | kMaxEvaluations / kTimeLimit with a finite         | plan[0] of the best iterate
//        | iterate inside the bounds and constraints         |
//    2   | otherwise, if the first attempt was warm started: | plan[0] of the re-solve (accepted
//        | re-solve from a cold start (feed-forward          | under the rung 0/1 conditions)
//        | (v_r, w_r), rate limited from u_m(k-1) by the     |
//        | du bounds, clamped to the input bounds)           |
//    3   | no accepted solve, a previous plan exists that    | next input of the previous plan
//        | has served fewer than n consecutive steps         | (shifted each step, clamped to
//        |                                                   | the step's input bounds)
//    4   | no usable plan                                    | safe stop: u_m(k-1) moved towards
//        |                                                   | 0 by at most the du bounds
//        |                                                   | (scaled to the control period)

#include <memory>
#include <vector>

#include "agtrack/model/types.hpp"
#include "agtrack/mpc/options.hpp"
#include "agtrack/mpc/solver.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {

struct MpcInput {
  double t = 0.0;              ///< time of step k [s]
  Pose2 pose = Pose2::Zero();  ///< measured pose
  ReferenceSample reference;   ///< reference at t
  /// n samples at t + (j+1) dt_pred (see previewConstantTwist). Required for kUnicycle; for
  /// kPolar only w_r is used and null means w_r constant. Must outlive the call.
  const std::vector<ReferenceSample>* preview = nullptr;
  Twist2 u_prev = Twist2::Zero();  ///< u_m(k-1), the feedback input applied at the last step
  /// The believed velocity of the robot when the plan starts (the lag state; used only with
  /// MpcOptions::lag_tau_s > 0).
  Twist2 velocity = Twist2::Zero();
  /// Planned feed-forward: u_d(k + j) (2 x n). The bounds then apply to u_m - u_d (the command
  /// the robot receives) instead of u_m. Null = no offset. Must outlive the call.
  const Eigen::Matrix2Xd* input_offset = nullptr;
  /// Polar model: predicted drift of the error state per step (2 x n, the error-state channel's
  /// disturbance forecast). Null = none.
  const Eigen::Matrix2Xd* drift = nullptr;
};

struct MpcResult {
  Twist2 u_m = Twist2::Zero();    ///< feedback input u_m(k)
  Twist2 gamma = Twist2::Zero();  ///< relaxing factor gamma(k|k) of u_m(k) - u_m(k-1)
  /// Status, message and cost of the last solve attempted this step; evaluations and
  /// solve_time_s are summed over all attempts of the step (a rung-2 step has two).
  SolveSummary summary;
  int fallback_rung = 0;  ///< see the table above
};

/// Fallback rungs (values of MpcResult::fallback_rung).
enum FallbackRung : int {
  kRungSolved = 0,
  kRungBestIterate = 1,
  kRungColdStart = 2,
  kRungPreviousPlan = 3,
  kRungSafeStop = 4,
};

class ModelPredictiveController {
 public:
  /// Validates `options` (std::invalid_argument) and preallocates. A null backend means NLopt.
  ModelPredictiveController(const MpcOptions& options, double control_period_s,
                            std::unique_ptr<SolverBackend> backend = nullptr);
  ~ModelPredictiveController();
  ModelPredictiveController(ModelPredictiveController&&) noexcept;
  ModelPredictiveController& operator=(ModelPredictiveController&&) noexcept;

  /// One control step. Throws std::invalid_argument only for malformed input (missing preview);
  /// solver failures go down the fallback ladder.
  MpcResult step(const MpcInput& in);
  /// Forgets the previous plan (next step is cold started).
  void reset();

  const MpcOptions& options() const;
  /// The current plan u_m(k+j|k), 2 x n (valid after a step with rung <= 3; the warm start of
  /// the next step is this plan shifted by one control period).
  const Eigen::Matrix2Xd& plan() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agtrack
