#include "agtrack/uav/flight_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "agtrack/model/types.hpp"

namespace agtrack {

namespace {

void requirePositive(const std::string& name, const Eigen::Vector3d& a) {
  if (!(a.allFinite() && (a.array() > 0.0).all())) {
    std::ostringstream os;
    os << "uav_controller." << name << " = (" << a(0) << ", " << a(1) << ", " << a(2)
       << "): every component must be finite and > 0";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

void ControllerGains::validate() const {
  requirePositive("kp", kp);
  requirePositive("kd", kd);
  requirePositive("k_R", k_R);
  requirePositive("k_omega", k_omega);
}

void FlightControllerOptions::validate() const {
  gains.validate();
  std::ostringstream os;
  if (!(max_tilt_rad > 0.0 && max_tilt_rad < 0.5 * kPi)) {
    os << "uav_controller.max_tilt_rad = " << max_tilt_rad << ": must be in (0, pi/2)";
  } else if (!std::isfinite(fixed_yaw_rad)) {
    os << "uav_controller.fixed_yaw_rad = " << fixed_yaw_rad << ": must be finite";
  } else if (!(std::isfinite(face_travel_min_speed) && face_travel_min_speed > 0.0)) {
    os << "uav_controller.face_travel_min_speed = " << face_travel_min_speed
       << ": must be finite and > 0";
  } else {
    return;
  }
  throw std::invalid_argument(os.str());
}

FlightController::FlightController(const QuadrotorParams& params,
                                   const FlightControllerOptions& options)
    : params_(params), options_(options) {
  params_.validate();
  options_.validate();
  tan_max_tilt_ = std::tan(options_.max_tilt_rad);
  held_yaw_ = options_.fixed_yaw_rad;
}

QuadrotorInput FlightController::compute(const QuadrotorState& x, const SetPoint& sp) {
  const Eigen::Vector3d thrust_vector = desiredThrustVector(x, sp);
  last_Rd_ = desiredAttitude(thrust_vector, desiredYaw(sp));
  QuadrotorInput u;
  // Lee et al.: f = F_d . R e3, the part of the desired force the current attitude can deliver.
  u.thrust_n = std::clamp(thrust_vector.dot(x.R.col(2)), 0.0, params_.max_thrust_n);
  u.torque_nm = attitudeTorque(x, last_Rd_);
  return u;
}

Eigen::Vector3d FlightController::desiredThrustVector(const QuadrotorState& x,
                                                      const SetPoint& sp) const {
  const ControllerGains& g = options_.gains;
  const Eigen::Vector3d a_cmd =
      sp.a + g.kp.cwiseProduct(sp.p - x.p) + g.kd.cwiseProduct(sp.v - x.v);
  // Drag is compensated at the set point velocity: a feed-forward of the known model, while
  // the velocity feedback takes care of the difference.
  Eigen::Vector3d F = params_.mass_kg * (a_cmd + params_.gravity * Eigen::Vector3d::UnitZ()) +
                      params_.linear_drag * sp.v;
  // Rotors only push: a demand to accelerate down faster than g becomes zero lift.
  F.z() = std::max(F.z(), 0.0);
  // Tilt limit by shortening the horizontal part, so altitude keeps priority over position.
  const double horizontal = F.head<2>().norm(), max_horizontal = F.z() * tan_max_tilt_;
  if (horizontal > max_horizontal) F.head<2>() *= max_horizontal / horizontal;
  // Scaling the whole vector keeps the (limited) tilt direction when thrust saturates.
  const double magnitude = F.norm();
  if (magnitude > params_.max_thrust_n) F *= params_.max_thrust_n / magnitude;
  return F;
}

Eigen::Matrix3d FlightController::desiredAttitude(const Eigen::Vector3d& thrust_vector,
                                                  double yaw) {
  // With no thrust demand there is no direction to align with: stay level.
  const double magnitude = thrust_vector.norm();
  const Eigen::Vector3d b3 =
      magnitude > 1e-9 ? Eigen::Vector3d(thrust_vector / magnitude) : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d b1c(std::cos(yaw), std::sin(yaw), 0.0);
  // b3 is within the tilt limit (< 90 deg) of vertical, so b3 x b1c never vanishes.
  const Eigen::Vector3d b2 = b3.cross(b1c).normalized();
  Eigen::Matrix3d Rd;
  Rd.col(0) = b2.cross(b3);
  Rd.col(1) = b2;
  Rd.col(2) = b3;
  return Rd;
}

Eigen::Vector3d FlightController::attitudeError(const Eigen::Matrix3d& R,
                                                const Eigen::Matrix3d& Rd) {
  return 0.5 * vee(Rd.transpose() * R - R.transpose() * Rd);
}

double FlightController::desiredYaw(const SetPoint& sp) {
  if (options_.yaw_mode == YawMode::kFaceTravel &&
      sp.v.head<2>().norm() > options_.face_travel_min_speed) {
    held_yaw_ = std::atan2(sp.v.y(), sp.v.x());
  }
  return options_.yaw_mode == YawMode::kFixed ? options_.fixed_yaw_rad : held_yaw_;
}

Eigen::Vector3d FlightController::attitudeTorque(const QuadrotorState& x,
                                                 const Eigen::Matrix3d& Rd) const {
  const ControllerGains& g = options_.gains;
  const Eigen::Vector3d& J = params_.inertia_kgm2;
  const Eigen::Vector3d e_R = attitudeError(x.R, Rd);
  // Lee et al. eq. 11 with a slowly varying Rd (omega_d ~ 0) and diagonal gains J k.
  const Eigen::Vector3d tau = -J.cwiseProduct(g.k_R.cwiseProduct(e_R)) -
                              J.cwiseProduct(g.k_omega.cwiseProduct(x.omega)) +
                              x.omega.cross(J.cwiseProduct(x.omega));
  return tau.cwiseMax(-params_.max_torque_nm).cwiseMin(params_.max_torque_nm);
}

}  // namespace agtrack
