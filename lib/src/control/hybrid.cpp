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
  if (options_.feedforward == FeedforwardMode::kPlanned &&
      (options_.horizon < 1 || options_.steps_per_prediction < 1)) {
    throw std::invalid_argument("a planned feed-forward needs the MPC horizon (n >= 1)");
  }
  if (observer_ && options_.feedforward == FeedforwardMode::kPlanned) {
    forecast_.input.setZero(2, options_.horizon);
    if (options_.channel == DisturbanceChannel::kErrorState) {
      forecast_.drift.setZero(2, options_.horizon);
    }
  }
}

std::string HybridController::name() const { return feedback_->name() + (observer_ ? "+do" : ""); }

void HybridController::recordObserver(ControlDiagnostics& diag) const {
  const Eigen::VectorXd& z = observer_->stateEstimate();
  const int n = std::min(2 * observer_->numBlocks(), 2 * kMaxHarmonics);
  diag.harmonics = n / 2;
  for (int i = 0; i < n; ++i) diag.zeta_hat[static_cast<size_t>(i)] = z(i);
  for (int i = 0; i < n / 2; ++i) {
    diag.omega_hat[static_cast<size_t>(i)] = observer_->blockAngle(i) / period_;
  }
  diag.frequency_scale = observer_->frequencyScale();
  diag.channel_estimate = observer_->channelEstimate();
  diag.bias_estimate = observer_->biasEstimate();
  diag.gain_norm = observer_->gainNorm();
  if (options_.model == ObserverModel::kUnicycle) {
    diag.innovation = innovation3_;
  } else {
    diag.innovation << innovation2_, 0.0;
  }
}

// Remark 4: u_d from the current estimate, applied after the feedback law.
Twist2 HybridController::postFeedforward(const ControlContext& ctx,
                                         ControlDiagnostics& diag) const {
  const Eigen::Vector2d delta = observer_->channelEstimate();
  if (options_.channel == DisturbanceChannel::kVelocity) return delta;
  const PolarError pe = polarError(ctx.pose, ctx.reference.pose());
  const PolarFeedforward ff = polarFeedforward(pe.alpha, period_, delta, options_.min_abs_cos);
  diag.feedforward_guarded = ff.guarded;
  return ff.u_d;
}

// The estimate over the MPC horizon: the velocity channel's u_d(k + j), or the error state's
// drift (then nothing is subtracted from the command: the MPC plans around the drift).
void HybridController::planForecast() {
  if (options_.channel == DisturbanceChannel::kVelocity) {
    observer_->channelForecast(options_.horizon, options_.steps_per_prediction, forecast_.input);
  } else {
    observer_->channelForecast(options_.horizon, options_.steps_per_prediction, forecast_.drift);
    // One prediction step of p control periods accumulates p steps of the drift.
    forecast_.drift *= static_cast<double>(options_.steps_per_prediction);
  }
}

Twist2 HybridController::compute(const ControlContext& ctx, ControlDiagnostics& diag) {
  Twist2 u_d = Twist2::Zero();
  Twist2 u_m = Twist2::Zero();
  if (observer_) {
    diag.d_hat = observer_->estimate();  // predicted d(k) from the update at k-1
    recordObserver(diag);
  }
  if (observer_ && options_.feedforward == FeedforwardMode::kPlanned) {
    planForecast();
    ControlContext planned = ctx;
    planned.forecast = &forecast_;
    u_m = feedback_->compute(planned, diag);
    u_d = forecast_.input.col(0);
    diag.feedforward_planned = true;
  } else {
    u_m = feedback_->compute(ctx, diag);
    if (observer_) u_d = postFeedforward(ctx, diag);
  }
  diag.u_feedback = u_m;
  diag.u_feedforward = u_d;
  return u_m - u_d;
}

void HybridController::observe(const ControlContext& ctx, const Twist2& applied,
                               const Pose2& next_pose, const ReferenceSample& next_reference) {
  feedback_->observe(ctx, applied, next_pose, next_reference);
  if (!observer_) return;
  const Eigen::Vector2d& D = observer_->options().direction;
  const bool channels = observer_->channels() == 2;
  if (options_.model == ObserverModel::kUnicycle) {
    Eigen::Matrix<double, 3, 2> B;
    const Pose2 predicted =
        unicycleStep(ctx.pose, applied, period_, Integration::kEuler, nullptr, &B);
    innovation3_ = next_pose - predicted;
    innovation3_(2) = wrapAngle(innovation3_(2));
    if (channels) {
      H32_ = B;
      observer_->update(innovation3_, H32_);
    } else {
      H3_.noalias() = B * D;
      observer_->update(innovation3_, H3_);
    }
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
  const bool error_state = options_.channel == DisturbanceChannel::kErrorState;
  if (channels) {
    // The channels are (e, theta_e) themselves, or (v, w) through G.
    H22_ = error_state ? Eigen::Matrix2d::Identity() : polarInputMatrix(now.alpha, period_);
    observer_->update(innovation2_, H22_);
    return;
  }
  if (error_state) {
    H2_ = D;  // D = [1, 1]
  } else {
    H2_.noalias() = polarInputMatrix(now.alpha, period_) * D;
  }
  observer_->update(innovation2_, H2_);
}

}  // namespace agtrack
