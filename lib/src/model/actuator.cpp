#include "agtrack/model/actuator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace agtrack {

LagStep::LagStep(double lag_tau_s, double dt) {
  if (!(std::isfinite(lag_tau_s) && lag_tau_s >= 0.0) || !(std::isfinite(dt) && dt > 0.0)) {
    throw std::invalid_argument("LagStep: the lag must be finite and >= 0, the period > 0");
  }
  if (lag_tau_s == 0.0) return;  // a = 1, g = 0: the velocity follows the command at once
  a = -std::expm1(-dt / lag_tau_s);
  g = lag_tau_s * a / dt;
}

ActuatorPredictor::ActuatorPredictor(const ActuatorBelief& belief, double period_s)
    : belief_(belief), period_(period_s), lag_(belief.lag_tau_s, period_s) {
  if (belief.delay_steps < 0) {
    throw std::invalid_argument(
        "ActuatorPredictor: delay_steps = " + std::to_string(belief.delay_steps) + " must be >= 0");
  }
  line_.assign(static_cast<size_t>(belief.delay_steps), Twist2::Zero());
}

void ActuatorPredictor::reset() {
  for (auto& c : line_) c.setZero();
  head_ = 0;
  nu_.setZero();
}

const Twist2& ActuatorPredictor::inEffect(const Twist2& sent) const {
  return line_.empty() ? sent : line_[static_cast<size_t>(head_)];
}

void ActuatorPredictor::predict(const Pose2& pose, Pose2& pose_out, Twist2& velocity_out) const {
  pose_out = pose;
  velocity_out = nu_;
  const int d = static_cast<int>(line_.size());
  for (int i = 0; i < d; ++i) {
    const Twist2& c = line_[static_cast<size_t>((head_ + i) % d)];
    pose_out = unicycleStep(pose_out, lag_.mean(c, velocity_out), period_, Integration::kExactArc);
    velocity_out = lag_.next(c, velocity_out);
  }
}

Pose2 ActuatorPredictor::oneStep(const Pose2& pose, const Twist2& sent,
                                 Eigen::Matrix<double, 3, 2>* B, Eigen::Matrix3d* A) const {
  return unicycleStep(pose, lag_.mean(inEffect(sent), nu_), period_, Integration::kEuler, A, B);
}

void ActuatorPredictor::advance(const Twist2& sent) {
  nu_ = lag_.next(inEffect(sent), nu_);
  if (line_.empty()) return;
  line_[static_cast<size_t>(head_)] = sent;
  head_ = (head_ + 1) % static_cast<int>(line_.size());
}

}  // namespace agtrack
