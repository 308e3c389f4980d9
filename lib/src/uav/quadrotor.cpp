#include "agtrack/uav/quadrotor.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace agtrack {

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& value, const std::string& rule) {
  throw std::invalid_argument("uav." + name + " = " + value + ": " + rule);
}

std::string str(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string str(const Eigen::Vector3d& a) {
  std::ostringstream os;
  os << "(" << a(0) << ", " << a(1) << ", " << a(2) << ")";
  return os.str();
}

void requirePositive(const std::string& name, double x) {
  if (!(std::isfinite(x) && x > 0.0)) fail(name, str(x), "must be finite and > 0");
}

void requirePositive(const std::string& name, const Eigen::Vector3d& a) {
  if (!(a.allFinite() && (a.array() > 0.0).all())) {
    fail(name, str(a), "every component must be finite and > 0");
  }
}

QuadrotorState advance(const QuadrotorState& x, const QuadrotorStateDerivative& d, double h) {
  QuadrotorState y;
  y.p = x.p + h * d.dp;
  y.v = x.v + h * d.dv;
  y.R = x.R + h * d.dR;
  y.omega = x.omega + h * d.domega;
  return y;
}

}  // namespace

void QuadrotorParams::validate() const {
  requirePositive("mass_kg", mass_kg);
  requirePositive("inertia_kgm2", inertia_kgm2);
  requirePositive("gravity", gravity);
  requirePositive("max_thrust_n", max_thrust_n);
  // A quadrotor that cannot lift its own weight cannot fly any mission.
  if (!(max_thrust_n > mass_kg * gravity)) {
    fail("max_thrust_n", str(max_thrust_n),
         "must exceed the weight mass_kg * gravity = " + str(mass_kg * gravity) + " N");
  }
  requirePositive("max_torque_nm", max_torque_nm);
  if (!(std::isfinite(linear_drag) && linear_drag >= 0.0)) {
    fail("linear_drag", str(linear_drag), "must be finite and >= 0");
  }
}

QuadrotorState QuadrotorState::atRest(const Eigen::Vector3d& position) {
  QuadrotorState x;
  x.p = position;
  return x;
}

Eigen::Matrix3d hat(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a(2), a(1), a(2), 0.0, -a(0), -a(1), a(0), 0.0;
  return S;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  // Keep det = +1 (a reflection is never the nearest rotation of a near-rotation, but guard).
  if ((U * V.transpose()).determinant() < 0.0) U.col(2) = -U.col(2);
  return U * V.transpose();
}

QuadrotorStateDerivative quadrotorDerivative(const QuadrotorState& x, const QuadrotorInput& u,
                                             const QuadrotorParams& params,
                                             const Eigen::Vector3d& external_force) {
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& J = params.inertia_kgm2;
  QuadrotorStateDerivative d;
  d.dp = x.v;
  d.dv = (x.R.col(2) * u.thrust_n - params.linear_drag * x.v + external_force) / params.mass_kg -
         params.gravity * e3;
  d.dR = x.R * hat(x.omega);
  const Eigen::Vector3d J_omega = J.cwiseProduct(x.omega);
  d.domega = (u.torque_nm - x.omega.cross(J_omega)).cwiseQuotient(J);
  return d;
}

QuadrotorState quadrotorStep(const QuadrotorState& x, const QuadrotorInput& u,
                             const QuadrotorParams& params, double dt,
                             const ExternalForceSamples& external_force) {
  const auto k1 = quadrotorDerivative(x, u, params, external_force.start);
  const auto k2 = quadrotorDerivative(advance(x, k1, 0.5 * dt), u, params, external_force.mid);
  const auto k3 = quadrotorDerivative(advance(x, k2, 0.5 * dt), u, params, external_force.mid);
  const auto k4 = quadrotorDerivative(advance(x, k3, dt), u, params, external_force.end);
  QuadrotorState y;
  y.p = x.p + dt / 6.0 * (k1.dp + 2.0 * k2.dp + 2.0 * k3.dp + k4.dp);
  y.v = x.v + dt / 6.0 * (k1.dv + 2.0 * k2.dv + 2.0 * k3.dv + k4.dv);
  y.omega = x.omega + dt / 6.0 * (k1.domega + 2.0 * k2.domega + 2.0 * k3.domega + k4.domega);
  // RK4 on the matrix leaves SO(3) at O(dt^5) per step; projecting back keeps R a rotation
  // over arbitrarily long flights without changing the order of accuracy.
  y.R = orthonormalize(x.R + dt / 6.0 * (k1.dR + 2.0 * k2.dR + 2.0 * k3.dR + k4.dR));
  return y;
}

}  // namespace agtrack
