#pragma once
// Time-indexed reference trajectories for the AMR (the ground projection of the UAV, sec. 2.1).

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "agtrack/model/types.hpp"

namespace agtrack {

/// Reference state at one instant. theta, v and w satisfy the projected dynamics (eq. 2):
/// (x', y') = v (cos theta, sin theta), theta' = w.
struct ReferenceSample {
  double t = 0.0;      ///< [s]
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad]
  double v = 0.0;      ///< [m/s]
  double w = 0.0;      ///< [rad/s]
  double z = 0.0;      ///< UAV altitude where known [m], else 0

  Pose2 pose() const { return {x, y, theta}; }
  Twist2 twist() const { return {v, w}; }
};

/// A reference trajectory. Implementations are immutable after construction, so one instance may
/// be shared by concurrent runs.
class Reference {
 public:
  virtual ~Reference() = default;
  /// State at time t >= 0.
  virtual ReferenceSample at(double t) const = 0;
  /// Time span [s] over which the reference is defined (infinity for analytic ones).
  virtual double duration() const { return std::numeric_limits<double>::infinity(); }
  /// Short description for logs ("circle v=0.08 m/s w=0.1 rad/s").
  virtual std::string describe() const = 0;

  /// Fills out[j] = at(t0 + (j + 1) dt) for j = 0..n-1: the preview over a horizon of n steps.
  /// `out` is resized only when its size differs, so a reused buffer does not allocate.
  void preview(double t0, double dt, int n, std::vector<ReferenceSample>& out) const;
};

/// A reference given by analytic positions with first and second time derivatives; heading,
/// speed and turn rate follow from them (eq. 2). Where the speed vanishes, the heading of the last
/// moving instant is undefined analytically; implementations keep speed > 0.
class ParametricReference : public Reference {
 public:
  ReferenceSample at(double t) const override;

 protected:
  struct Derivatives {
    Eigen::Vector2d p, dp, ddp;
  };
  virtual Derivatives evaluate(double t) const = 0;
};

/// Circle traced at constant (v, w) from a start pose: the paper's target (sec. 4.1).
class CircleReference final : public Reference {
 public:
  CircleReference(const Pose2& start, double v, double w);
  ReferenceSample at(double t) const override;
  std::string describe() const override;

 private:
  Pose2 start_;
  double v_, w_;
};

/// Straight line at constant speed.
class LineReference final : public Reference {
 public:
  LineReference(const Pose2& start, double v);
  ReferenceSample at(double t) const override;
  std::string describe() const override;

 private:
  Pose2 start_;
  double v_;
};

/// Lemniscate of Gerono (figure-8) centred at `center`: x = a sin(W t), y = (a/2) sin(2 W t),
/// rotated by `rotation`.
class LemniscateReference final : public ParametricReference {
 public:
  LemniscateReference(const Eigen::Vector2d& center, double half_width, double period_s,
                      double rotation);
  std::string describe() const override;

 protected:
  Derivatives evaluate(double t) const override;

 private:
  Eigen::Vector2d center_;
  double a_, omega_, rotation_;
};

/// S-curve with varying speed: the path y = A sin(2 pi s / L) along the start heading, travelled
/// with arc-parameter s(t) = v0 t + (dv / W)(1 - cos(W t)), so the speed oscillates around v0.
class SCurveReference final : public ParametricReference {
 public:
  SCurveReference(const Pose2& start, double v0, double dv, double speed_period_s, double amplitude,
                  double wavelength);
  std::string describe() const override;

 protected:
  Derivatives evaluate(double t) const override;

 private:
  Pose2 start_;
  double v0_, dv_, omega_s_, amplitude_, k_;
};

}  // namespace agtrack
