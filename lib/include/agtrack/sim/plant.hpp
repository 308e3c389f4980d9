#pragma once
// The simulated AMR: MRPT's CVehicleSimul_DiffDriven stepped exactly to the control clock.

#include <cstdint>
#include <deque>
#include <memory>
#include <random>

#include "agtrack/model/plant_options.hpp"
#include "agtrack/model/types.hpp"

namespace agtrack {

/// Differential-drive plant. Each step(u) holds the velocity command u for one control period.
///
/// What it corrects in MRPT 2.5's simulator (doc/design.md, "Plant"):
/// - simulateOneTimeStep(dt) runs floor(dt/p)+1 substeps of p = 0.5 ms, so time drifts ahead;
///   the plant keeps its own clock and always asks for (remaining - p/2).
/// - setDelayModelParams with a command delay and zero lag divides 0/0, and any new command
///   restarts MRPT's delay timer (a delay longer than the period would never apply a command);
///   the plant queues commands itself and feeds each to MRPT at its due time.
/// - MRPT's odometry errors use the global random generator per substep in unclear units; the
///   plant adds its own seeded random walk with per-sqrt-second intensities instead.
class DiffDrivePlant {
 public:
  DiffDrivePlant(const PlantOptions& options, double period_s);
  ~DiffDrivePlant();
  DiffDrivePlant(const DiffDrivePlant&) = delete;
  DiffDrivePlant& operator=(const DiffDrivePlant&) = delete;

  /// Clamps a command to the velocity limits.
  Twist2 saturate(const Twist2& u) const;
  /// Applies `velocity` (already saturated, plus any velocity-channel disturbance) for one period.
  void step(const Twist2& velocity);

  Pose2 pose() const;               ///< ground-truth pose, heading wrapped
  Pose2 odometry() const;           ///< dead-reckoned pose (no slip noise)
  Twist2 odometryVelocity() const;  ///< current (v, w) in the robot frame
  double time() const { return period_ * static_cast<double>(steps_); }
  int steps() const { return steps_; }
  /// Moves the true pose (used by the error-state disturbance channel).
  void setPose(const Pose2& pose);

 private:
  struct Pending {
    double due;
    Twist2 u;
  };
  void advanceTo(double t);
  void addSlipNoise();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  PlantOptions options_;
  double period_;
  int steps_ = 0;
  std::deque<Pending> queue_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace agtrack
