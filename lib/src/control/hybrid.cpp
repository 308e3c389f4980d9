#include "agtrack/control/hybrid.hpp"

#include <algorithm>
#include <stdexcept>

#include "agtrack/model/polar.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/observer/feedforward.hpp"
#include "agtrack/reference/broadcast.hpp"

namespace agtrack {

HybridController::HybridController(std::unique_ptr<Controller> feedback,
                                   std::optional<HarmonicObserver> observer,
                                   const CompensationOptions& options, double period_s)
    : feedback_(std::move(feedback)),
      observer_(std::move(observer)),
      options_(options),
      period_(period_s),
      net_(options.actuator, period_s),
      sent_(options.actuator, period_s) {
  if (options_.estimate_pose) estimator_.emplace(options_.estimator);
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
  if (!options_.actuator.ideal() && polar) {
    throw std::invalid_argument(
        "controller.assumed_lag_tau_s / assumed_delay_s: the observer's polar one-step model "
        "(observer.innovation = polar, the paper's) has no lag or delay; use the pose innovation");
  }
  if (observer_) {
    const LagStep& lag = sent_.lag();
    observer_->setActuatorDynamics(options_.actuator.delay_steps, lag.a, lag.g);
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

// The context of the feedback law: the time, pose, velocity and reference at which the command
// sent now takes effect (the predictor for dead time), or `ctx` itself for ideal actuators.
ControlContext HybridController::whenTheCommandActs(const ControlContext& ctx) const {
  ControlContext c = ctx;
  if (options_.actuator.ideal()) return c;
  net_.predict(ctx.pose, c.pose, c.velocity);
  c.pose(2) = wrapAngle(c.pose(2));
  const double delay = options_.actuator.delay_steps * period_;
  c.t = ctx.t + delay;
  c.reference = ctx.preview_source ? ctx.preview_source->at(c.t)
                                   : extrapolateConstantTwist(ctx.reference, delay);
  return c;
}

Twist2 HybridController::compute(const ControlContext& ctx, ControlDiagnostics& diag) {
  Twist2 u_d = Twist2::Zero();
  Twist2 u_m = Twist2::Zero();
  if (observer_) {
    diag.d_hat = observer_->estimate();  // predicted d(k) from the update at k-1
    recordObserver(diag);
  }
  ControlContext filtered = ctx;
  if (estimator_) {
    if (!estimator_->initialized()) estimator_->initialize(ctx.pose);
    filtered.pose = estimator_->pose();
    diag.pose_estimate_std = estimator_->covariance().diagonal().cwiseSqrt();
  }
  pose_now_ = filtered.pose;
  diag.pose_estimate = pose_now_;
  ControlContext acting = whenTheCommandActs(filtered);
  if (observer_ && options_.feedforward == FeedforwardMode::kPlanned) {
    planForecast();
    acting.forecast = &forecast_;
    u_m = feedback_->compute(acting, diag);
    u_d = forecast_.input.col(0);
    diag.feedforward_planned = true;
  } else {
    u_m = feedback_->compute(acting, diag);
    if (observer_) u_d = postFeedforward(acting, diag);
  }
  // The disturbance enters with the command, so this command's compensation is delta_hat(k).
  delta_sent_ = observer_ ? observer_->channelEstimate() : Eigen::Vector2d::Zero();
  diag.u_feedback = u_m;
  diag.u_feedforward = u_d;
  return u_m - u_d;
}

void HybridController::observe(const ControlContext& ctx, const Twist2& applied,
                               const Pose2& next_pose, const ReferenceSample& next_reference) {
  feedback_->observe(ctx, applied, next_pose, next_reference);
  const bool velocity = options_.channel == DisturbanceChannel::kVelocity;
  const Twist2 net = velocity ? Twist2(applied + delta_sent_) : applied;
  if (estimator_) {
    Eigen::Matrix3d A;
    estimator_->predict(net_.oneStep(pose_now_, net, nullptr, &A), A);
    estimator_->correct(next_pose);
  }
  if (observer_) updateObserver(ctx, applied, next_pose, next_reference);
  net_.advance(net);
  sent_.advance(applied);
}

void HybridController::updateObserver(const ControlContext& ctx, const Twist2& applied,
                                      const Pose2& next_pose,
                                      const ReferenceSample& next_reference) {
  const Eigen::Vector2d& D = observer_->options().direction;
  const bool channels = observer_->channels() == 2;
  if (options_.model == ObserverModel::kUnicycle) {
    Eigen::Matrix<double, 3, 2> B;
    const Pose2 predicted = sent_.oneStep(ctx.pose, applied, &B);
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
