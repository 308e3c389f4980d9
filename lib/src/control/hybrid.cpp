#include "agtrack/control/hybrid.hpp"

#include <algorithm>
#include <stdexcept>

#include "agtrack/model/polar.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/observer/feedforward.hpp"

namespace agtrack {

HybridController::HybridController(std::unique_ptr<Controller> feedback,
                                   std::optional<HarmonicObserver> observer,
                                   const CompensationOptions& options, double period_s)
    : feedback_(std::move(feedback)),
      observer_(std::move(observer)),
      options_(options),
      period_(period_s) {
  const bool polar = options_.model == ObserverModel::kPolar;
  if (!polar && options_.channel == DisturbanceChannel::kErrorState && observer_) {
    throw std::invalid_argument(
        "disturbance.channel = error_state: the observer needs the polar model (mpc.model = "
        "polar); the error-state disturbance has no feed-forward in the unicycle model");
  }
  if (observer_ && observer_->outputDim() != (polar ? 2 : 3)) {
    throw std::invalid_argument("observer output dimension does not match its model");
  }
}

std::string HybridController::name() const { return feedback_->name() + (observer_ ? "+do" : ""); }

void HybridController::recordObserver(ControlDiagnostics& diag) const {
  const Eigen::VectorXd& z = observer_->stateEstimate();
  const int n = std::min<int>(static_cast<int>(z.size()), 2 * kMaxHarmonics);
  diag.harmonics = n / 2;
  for (int i = 0; i < n; ++i) diag.zeta_hat[static_cast<size_t>(i)] = z(i);
  diag.gain_norm = observer_->gainNorm();
  if (options_.model == ObserverModel::kUnicycle) {
    diag.innovation = innovation3_;
  } else {
    diag.innovation << innovation2_, 0.0;
  }
}

Twist2 HybridController::compute(const ControlContext& ctx, ControlDiagnostics& diag) {
  const Twist2 u_m = feedback_->compute(ctx, diag);
  Twist2 u_d = Twist2::Zero();
  if (observer_) {
    const double d_hat = observer_->estimate();  // predicted d(k) from the update at k-1
    diag.d_hat = d_hat;
    recordObserver(diag);
    if (options_.channel == DisturbanceChannel::kVelocity) {
      u_d = velocityFeedforward(options_.B_u, d_hat);
    } else {
      const PolarError pe = polarError(ctx.pose, ctx.reference.pose());
      const PolarFeedforward ff = polarFeedforward(pe.alpha, period_, d_hat, options_.min_abs_cos);
      u_d = ff.u_d;
      diag.feedforward_guarded = ff.guarded;
    }
  }
  diag.u_feedback = u_m;
  diag.u_feedforward = u_d;
  return u_m - u_d;
}

void HybridController::observe(const ControlContext& ctx, const Twist2& applied,
                               const Pose2& next_pose, const ReferenceSample& next_reference) {
  feedback_->observe(ctx, applied, next_pose, next_reference);
  if (!observer_) return;
  if (options_.model == ObserverModel::kUnicycle) {
    Eigen::Matrix<double, 3, 2> B;
    const Pose2 predicted =
        unicycleStep(ctx.pose, applied, period_, Integration::kEuler, nullptr, &B);
    innovation3_ = next_pose - predicted;
    innovation3_(2) = wrapAngle(innovation3_(2));
    H3_.noalias() = B * options_.B_u;
    observer_->update(innovation3_, H3_);
    return;
  }
  // Polar (eq. 12): the paper's one-step model, alpha frozen, target motion ignored (erratum 3:
  // what it ignores ends up in the innovation too).
  const PolarError now = polarError(ctx.pose, ctx.reference.pose());
  const PolarError next = polarError(next_pose, next_reference.pose());
  const Eigen::Vector2d predicted =
      polarStep(now.state(), now.alpha, applied, ctx.reference.w, period_);
  innovation2_ = next.state() - predicted;
  innovation2_(1) = wrapAngle(innovation2_(1));
  if (options_.channel == DisturbanceChannel::kErrorState) {
    H2_ = Eigen::Vector2d::Ones();  // D = [1, 1]
  } else {
    H2_.noalias() = polarInputMatrix(now.alpha, period_) * options_.B_u;
  }
  observer_->update(innovation2_, H2_);
}

}  // namespace agtrack
