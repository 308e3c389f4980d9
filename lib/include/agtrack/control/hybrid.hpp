#pragma once
// The hybrid controller of the paper (sec. 3.1, Remark 4): a feedback law u_m plus the
// disturbance observer's feed-forward u_d, applied as u = u_m - u_d.

#include <memory>
#include <optional>

#include "agtrack/control/controller.hpp"
#include "agtrack/control/pose_estimator.hpp"
#include "agtrack/disturbance/channel.hpp"
#include "agtrack/model/actuator.hpp"
#include "agtrack/observer/harmonic_observer.hpp"

namespace agtrack {

/// The model in which the observer forms its innovation y(k) = p(k+1) - f(p(k), u(k)).
enum class ObserverModel {
  kUnicycle,  ///< p = pose (3 outputs), f = eq. 1 Euler; needs the velocity channel
  kPolar,     ///< p = [e, theta_e] (2 outputs), f = eq. 12 with alpha frozen (paper)
};

/// Where the feed-forward u_d enters.
enum class FeedforwardMode {
  kPost,     ///< the paper's Remark 4: u = u_m - u_d after the feedback law (then saturated)
  kPlanned,  ///< inside the MPC: its bounds apply to u_m - u_d over the horizon, with the
             ///< observer's estimate propagated forward (needs an MPC feedback law)
};

/// The controller's beliefs about how the disturbance enters (never the plant's truth).
struct CompensationOptions {
  ObserverModel model = ObserverModel::kUnicycle;
  DisturbanceChannel channel = DisturbanceChannel::kVelocity;
  double min_abs_cos = 0.2;  ///< polar feed-forward guard (kPost)
  FeedforwardMode feedforward = FeedforwardMode::kPost;
  int horizon = 0;               ///< kPlanned: MPC prediction steps n
  int steps_per_prediction = 1;  ///< kPlanned: dt_pred / T
  /// The controller's belief about the actuators ([controller] assumed_*): the feedback law
  /// plans from the pose predicted over the delay, and the observer's innovation uses the same
  /// lagged, delayed one-step model.
  ActuatorBelief actuator;
  /// [estimator] type = kalman: filter the measured pose before the feedback law and the
  /// observer see it.
  bool estimate_pose = false;
  PoseEstimatorOptions estimator;
};

/// u = u_m - u_d. Without an observer it is the feedback law alone (d_hat = 0), behind the
/// pose filter and the actuator predictor when the controller has them.
class HybridController final : public Controller {
 public:
  /// `observer` may be empty (no compensation). Throws std::invalid_argument for a combination
  /// that has no feed-forward (error_state channel with the unicycle model).
  HybridController(std::unique_ptr<Controller> feedback, std::optional<HarmonicObserver> observer,
                   const CompensationOptions& options, double period_s);
  Twist2 compute(const ControlContext& context, ControlDiagnostics& diagnostics) override;
  void observe(const ControlContext& context, const Twist2& applied, const Pose2& next_pose,
               const ReferenceSample& next_reference) override;
  std::string name() const override;

 private:
  void recordObserver(ControlDiagnostics& diagnostics) const;
  Twist2 postFeedforward(const ControlContext& context, ControlDiagnostics& diagnostics) const;
  ControlContext whenTheCommandActs(const ControlContext& context) const;
  void updateObserver(const ControlContext& context, const Twist2& applied, const Pose2& next_pose,
                      const ReferenceSample& next_reference);
  void planForecast();

  std::unique_ptr<Controller> feedback_;
  std::optional<HarmonicObserver> observer_;
  CompensationOptions options_;
  double period_;
  // Per-step workspace: fixed-size, so the observer update does not allocate.
  Eigen::Vector3d innovation3_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d H3_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d innovation2_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d H2_ = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 3, 2> H32_ = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Matrix2d H22_ = Eigen::Matrix2d::Zero();
  DisturbanceForecast forecast_;
  // The believed actuators, fed with the commands the robot receives: net_ with the estimated
  // disturbance added (what moves it: the predictor's input), sent_ without (the observer's
  // one-step model, whose innovation then holds the disturbance).
  ActuatorPredictor net_, sent_;
  Eigen::Vector2d delta_sent_ = Eigen::Vector2d::Zero();  // delta_hat(k) behind this command
  std::optional<PoseEstimator> estimator_;
  Pose2 pose_now_ = Pose2::Zero();  // the pose the step used (filtered, else measured)
};

}  // namespace agtrack
