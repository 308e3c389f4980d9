#pragma once
// What the controller believes about the robot's actuators: a first-order velocity lag and a
// command delay (design notes sec. 6). Never the plant's values: the controller is told these
// through [controller] assumed_lag_tau_s and assumed_delay_s.
//
// With the command u held over one control period T and the velocity nu at its start,
//   nu(t) = u + (nu - u) exp(-t / tau),
// so the mean velocity over the period (what moves the pose) and the velocity at its end are
//   nu_bar = (1 - g) u + g nu,     nu_next = a u + (1 - a) nu,
// with a = 1 - exp(-T / tau) and g = tau a / T (tau = 0: a = 1, g = 0, nu_bar = u).

#include <Eigen/Core>
#include <vector>

#include "agtrack/model/types.hpp"
#include "agtrack/model/unicycle.hpp"

namespace agtrack {

struct ActuatorBelief {
  double lag_tau_s = 0.0;  ///< first-order lag of (v, w) [s]
  int delay_steps = 0;     ///< a command sent at step k takes effect at step k + delay_steps

  bool ideal() const { return lag_tau_s == 0.0 && delay_steps == 0; }
};

/// The lag over one period dt, in the form above.
struct LagStep {
  double a = 1.0;  ///< weight of the command in the end velocity
  double g = 0.0;  ///< weight of the start velocity in the mean velocity

  LagStep() = default;
  LagStep(double lag_tau_s, double dt);
  Twist2 mean(const Twist2& u, const Twist2& nu) const { return (1.0 - g) * u + g * nu; }
  Twist2 next(const Twist2& u, const Twist2& nu) const { return a * u + (1.0 - a) * nu; }
};

/// The robot as the controller believes it moves: the commands already sent but not yet in
/// effect (the delay line) and the velocity state of the lag, advanced once per control period.
/// predict() rolls the pose forward over the delay: the classic predictor for dead time, from
/// which a controller plans the command that takes effect next. Per period: predict(), then
/// the command u is sent, oneStep(pose, u) (the observer's model of the period), advance(u).
class ActuatorPredictor {
 public:
  ActuatorPredictor(const ActuatorBelief& belief, double period_s);

  /// The believed velocity of the robot now (the lag state).
  const Twist2& velocity() const { return nu_; }
  /// The command in effect over the period starting now, `sent` being the command sent now.
  const Twist2& inEffect(const Twist2& sent) const;
  /// The pose and velocity when the command sent now takes effect: `pose` (now) moved with the
  /// commands in the delay line through the lag (exact arcs of the mean velocities).
  void predict(const Pose2& pose, Pose2& pose_out, Twist2& velocity_out) const;
  /// The pose after this period from `pose`, `sent` being the command sent now. B (optional) =
  /// d pose_next / d nu_bar, the input matrix of the mean velocity; A = d pose_next / d pose.
  Pose2 oneStep(const Pose2& pose, const Twist2& sent, Eigen::Matrix<double, 3, 2>* B = nullptr,
                Eigen::Matrix3d* A = nullptr) const;
  /// The period ends: `sent` joins the delay line, the lag state advances.
  void advance(const Twist2& sent);
  void reset();

  const ActuatorBelief& belief() const { return belief_; }
  const LagStep& lag() const { return lag_; }

 private:
  ActuatorBelief belief_;
  double period_;
  LagStep lag_;
  std::vector<Twist2> line_;  // the delay_steps pending commands, oldest at head_
  int head_ = 0;
  Twist2 nu_ = Twist2::Zero();
};

}  // namespace agtrack
