#include "agtrack/sim/plant.hpp"

#include <mrpt/kinematics/CVehicleSimul_DiffDriven.h>
#include <mrpt/math/TPose2D.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace agtrack {

namespace {
// MRPT's internal Euler substep ("firmware control period") [s].
constexpr double kSubstep = 500e-6;
}  // namespace

struct DiffDrivePlant::Impl {
  mrpt::kinematics::CVehicleSimul_DiffDriven sim;
};

DiffDrivePlant::DiffDrivePlant(const PlantOptions& options, double period_s)
    : impl_(std::make_unique<Impl>()), options_(options), period_(period_s), rng_(options.seed) {
  options_.validate();
  if (!(period_s >= 2 * kSubstep)) {
    throw std::invalid_argument("simulation.period_s must be at least 1 ms (MRPT substep 0.5 ms)");
  }
  auto& sim = impl_->sim;
  sim.resetStatus();
  sim.resetTime();
  // Never pass a command delay to MRPT (see the class comment); only the lag.
  if (options_.lag_tau_s > 0) {
    sim.setDelayModelParams(options_.lag_tau_s, 0.0);
  } else {
    sim.setDelayModelParams(0.0, 0.0);
  }
  const mrpt::math::TPose2D p0(options_.initial_pose(0), options_.initial_pose(1),
                               options_.initial_pose(2));
  sim.setCurrentGTPose(p0);
  sim.setCurrentOdometricPose(p0);
}

DiffDrivePlant::~DiffDrivePlant() = default;

Twist2 DiffDrivePlant::saturate(const Twist2& u) const {
  return {std::clamp(u(0), -options_.v_max, options_.v_max),
          std::clamp(u(1), -options_.w_max, options_.w_max)};
}

void DiffDrivePlant::advanceTo(double t) {
  auto& sim = impl_->sim;
  const double remaining = t - sim.getTime();
  // MRPT runs floor(dt/p)+1 substeps; asking for remaining - p/2 gives round(remaining/p).
  if (remaining > kSubstep / 2) sim.simulateOneTimeStep(remaining - kSubstep / 2);
}

void DiffDrivePlant::step(const Twist2& velocity) {
  auto& sim = impl_->sim;
  const double t0 = time();
  const double t1 = period_ * static_cast<double>(steps_ + 1);
  queue_.push_back({t0 + options_.delay_s, velocity});
  // Apply every queued command whose due time falls before the end of this period, at its time.
  while (!queue_.empty() && queue_.front().due < t1 - kSubstep / 2) {
    const Pending p = queue_.front();
    queue_.pop_front();
    advanceTo(p.due);
    sim.movementCommand(p.u(0), p.u(1));
  }
  advanceTo(t1);
  ++steps_;
  if (options_.odometry_noise) addSlipNoise();
}

void DiffDrivePlant::addSlipNoise() {
  // Random walk with the given intensities: over one period the increments have
  // mean bias * T and standard deviation std * sqrt(T), independent of MRPT's substep.
  const double sq = std::sqrt(period_);
  const mrpt::math::TPose2D p = impl_->sim.getCurrentGTPose();
  const double dx =
      options_.xy_bias_mps * period_ + options_.xy_std_m_per_sqrt_s * sq * normal_(rng_);
  const double dy =
      options_.xy_bias_mps * period_ + options_.xy_std_m_per_sqrt_s * sq * normal_(rng_);
  const double dphi =
      options_.phi_bias_radps * period_ + options_.phi_std_rad_per_sqrt_s * sq * normal_(rng_);
  impl_->sim.setCurrentGTPose(mrpt::math::TPose2D(p.x + dx, p.y + dy, p.phi + dphi));
}

Pose2 DiffDrivePlant::pose() const {
  const auto& p = impl_->sim.getCurrentGTPose();
  return {p.x, p.y, wrapAngle(p.phi)};
}

Pose2 DiffDrivePlant::odometry() const {
  const auto& p = impl_->sim.getCurrentOdometricPose();
  return {p.x, p.y, wrapAngle(p.phi)};
}

Twist2 DiffDrivePlant::odometryVelocity() const {
  const auto v = impl_->sim.getCurrentOdometricVelLocal();
  return {v.vx, v.omega};
}

void DiffDrivePlant::setPose(const Pose2& pose) {
  impl_->sim.setCurrentGTPose(mrpt::math::TPose2D(pose(0), pose(1), pose(2)));
}

}  // namespace agtrack
