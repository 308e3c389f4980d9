#pragma once
// Rigid-body model of a small quadrotor (the UAV the AMR follows): thrust along the body z axis
// and body torques as inputs, linear drag and an external force (wind) as disturbances.
//   m p'' = R e3 f - m g e3 - c_d v + F_ext
//   J w'  = tau - w x J w
//   R'    = R [w]x
// World frame z up, R maps body to world, w is the body angular velocity.

#include <Eigen/Core>

namespace agtrack {

/// Physical parameters; defaults resemble a Quanser-class small indoor quadrotor.
struct QuadrotorParams {
  double mass_kg = 1.2;
  /// Principal moments of inertia (diagonal of J) [kg m^2].
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d(0.010, 0.010, 0.018);
  /// Collective thrust limit, 2.5 x the default weight [N].
  double max_thrust_n = 2.5 * 1.2 * 9.81;
  /// Per-axis body torque limit (roll, pitch, yaw) [N m].
  Eigen::Vector3d max_torque_nm = Eigen::Vector3d(1.5, 1.5, 0.3);
  /// Linear aerodynamic drag coefficient [N / (m/s)].
  double linear_drag = 0.1;
  double gravity = 9.81;  ///< [m/s^2]

  /// Throws std::invalid_argument naming the offending parameter ("uav.mass_kg = -1: ...").
  void validate() const;
};

struct QuadrotorState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< position, world [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< velocity, world [m/s]
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< attitude, body to world
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< angular velocity, body [rad/s]

  /// Level and at rest at `position`.
  static QuadrotorState atRest(const Eigen::Vector3d& position);
};

struct QuadrotorInput {
  double thrust_n = 0.0;                                ///< collective thrust along body z
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();  ///< body torque
};

/// Time derivative of each state component (dR is not on SO(3), only tangent to it).
struct QuadrotorStateDerivative {
  Eigen::Vector3d dp, dv;
  Eigen::Matrix3d dR;
  Eigen::Vector3d domega;
};

/// External force at the start, middle and end of a step: RK4 evaluates the dynamics there, so a
/// time-varying disturbance (wind harmonics) is sampled where the integrator needs it.
struct ExternalForceSamples {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  Eigen::Vector3d end = Eigen::Vector3d::Zero();

  static ExternalForceSamples constant(const Eigen::Vector3d& force) {
    return {force, force, force};
  }
};

/// [w]x: the skew-symmetric matrix with hat(a) b = a x b.
Eigen::Matrix3d hat(const Eigen::Vector3d& a);
/// Inverse of hat() for a skew-symmetric matrix (the antisymmetric part of any other matrix).
Eigen::Vector3d vee(const Eigen::Matrix3d& S);
/// Nearest rotation matrix (polar factor via SVD) to an almost orthonormal matrix.
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& M);

QuadrotorStateDerivative quadrotorDerivative(const QuadrotorState& x, const QuadrotorInput& u,
                                             const QuadrotorParams& params,
                                             const Eigen::Vector3d& external_force);

/// One classical RK4 step of length dt with the input held, R re-orthonormalised at the end.
/// Parameters are not validated here (the control loop calls this every step).
QuadrotorState quadrotorStep(const QuadrotorState& x, const QuadrotorInput& u,
                             const QuadrotorParams& params, double dt,
                             const ExternalForceSamples& external_force = {});

}  // namespace agtrack
