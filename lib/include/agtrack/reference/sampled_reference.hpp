#pragma once
// A reference built from timestamped positions (a recorded path, a UAV flight): heading, speed
// and turn rate are derived so that the result satisfies eq. 2.

#include <limits>
#include <string>
#include <vector>

#include "agtrack/reference/reference.hpp"

namespace agtrack {

/// One timestamped position of a recorded path (heading, where recorded, is not needed: the
/// AMR reference heading is the direction of motion, eq. 2).
struct TimedPosition {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

struct SampledReferenceOptions {
  /// Standard deviation of the Gaussian kernel smoothing the positions [s]; 0 = none.
  double smoothing_s = 0.0;
  /// Below this speed the path counts as stopped: the last heading is held and w = 0 [m/s].
  double stop_speed = 1e-3;
};

/// Where the reference asks more than the robot can do (speed, turn rate, acceleration).
struct FeasibilityReport {
  int samples = 0;           ///< samples checked
  int speed_violations = 0;  ///< |v_r| > v_max
  int turn_violations = 0;   ///< |w_r| > w_max
  int accel_violations = 0;  ///< |dv_r/dt| > a_max
  double peak_speed = 0.0, peak_turn_rate = 0.0, peak_accel = 0.0;
  double first_violation_t = -1.0;  ///< time of the first violation, -1 if none
  bool feasible() const { return speed_violations + turn_violations + accel_violations == 0; }
  std::string summary() const;
};

/// Piecewise-cubic (C1 Hermite with centred slopes) interpolation of x(t), y(t), z(t) through
/// the samples; theta = atan2(y', x'), v = |p'|, w = (x' y'' - y' x'') / v^2 (eq. 2).
/// Samples must have strictly increasing t (the loaders repair or reject other input).
class SampledReference final : public Reference {
 public:
  SampledReference(std::vector<TimedPosition> samples, const SampledReferenceOptions& options,
                   std::string description);
  ReferenceSample at(double t) const override;
  double duration() const override;
  std::string describe() const override { return description_; }
  /// Uniformly slows the reference down by `factor` >= 1 (time t maps to t * factor).
  void retime(double factor);
  /// Checks the derived reference every `dt` seconds from 0 to the end of the path or to
  /// `until_s`, whichever comes first (a run uses no more: the check stays as cheap as the run).
  FeasibilityReport checkFeasibility(
      double v_max, double w_max, double a_max, double dt,
      double until_s = std::numeric_limits<double>::infinity()) const;
  size_t size() const { return samples_.size(); }

 private:
  struct Knot {
    double t;
    Eigen::Vector3d p, dp;  // position and slope (x, y, z)
  };
  void evaluate(double t, Eigen::Vector3d& p, Eigen::Vector3d& dp, Eigen::Vector3d& ddp) const;
  double heldHeading(size_t segment) const;

  std::vector<TimedPosition> samples_;
  std::vector<Knot> knots_;
  std::vector<double> segment_heading_;  // heading at each knot, holding through stops
  SampledReferenceOptions options_;
  std::string description_;
  double time_scale_ = 1.0;
};

}  // namespace agtrack
