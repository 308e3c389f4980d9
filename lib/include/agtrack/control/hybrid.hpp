#pragma once
// The hybrid controller of the paper (sec. 3.1, Remark 4): a feedback law u_m plus the
// disturbance observer's feed-forward u_d, applied as u = u_m - u_d.

#include <memory>
#include <optional>

#include "agtrack/control/controller.hpp"
#include "agtrack/observer/harmonic_observer.hpp"
#include "agtrack/sim/closed_loop.hpp"

namespace agtrack {

/// The model in which the observer forms its innovation y(k) = p(k+1) - f(p(k), u(k)).
enum class ObserverModel {
  kUnicycle,  ///< p = pose (3 outputs), f = eq. 1 Euler; needs the velocity channel
  kPolar,     ///< p = [e, theta_e] (2 outputs), f = eq. 12 with alpha frozen (paper)
};

struct CompensationOptions {
  ObserverModel model = ObserverModel::kUnicycle;
  DisturbanceChannel channel = DisturbanceChannel::kVelocity;
  Eigen::Vector2d B_u{1.0, 1.0};
  double min_abs_cos = 0.2;  ///< polar feed-forward guard
};

/// u = u_m - u_d. Without an observer it is the feedback law alone (d_hat = 0).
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

  std::unique_ptr<Controller> feedback_;
  std::optional<HarmonicObserver> observer_;
  CompensationOptions options_;
  double period_;
  // Per-step workspace: fixed-size, so the observer update does not allocate.
  Eigen::Vector3d innovation3_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d H3_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d innovation2_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d H2_ = Eigen::Vector2d::Zero();
};

}  // namespace agtrack
