#pragma once
// Options of the model predictive controller with relaxing factor (paper sec. 3.2, eqs. 22-31).

#include <Eigen/Core>

#include "agtrack/model/unicycle.hpp"

namespace agtrack {

/// Prediction model of the MPC (design notes sec. 3).
enum class MpcModel {
  kUnicycle,  ///< eq. 1 predicted from the measured pose, error in the reference frame (default)
  kPolar,     ///< the paper's polar error model, eqs. 20-21, alpha frozen (reproduction only)
};

/// How the optimisation problem is parameterised (design notes sec. 5). Both have the same optimum.
enum class MpcFormulation {
  kReduced,  ///< unknowns u_m over the horizon (box bounds), gamma eliminated into the cost
  kLiteral,  ///< unknowns du and gamma (eqs. 29-31), all bounds as inequality constraints
};

/// NLopt local algorithm (all gradient based).
enum class MpcAlgorithm {
  kAuto,    ///< kLbfgs for kUnicycle kReduced without state bounds (after Gauss-Newton steps),
            ///< else kSlsqp (default)
  kSlsqp,   ///< LD_SLSQP
  kMma,     ///< LD_MMA
  kCcsaq,   ///< LD_CCSAQ
  kAuglag,  ///< AUGLAG with LD_SLSQP as the inner solver
  kLbfgs,   ///< LD_LBFGS: box constraints only, so kReduced without state bounds
};

/// Source of the cost and constraint gradients handed to the solver.
enum class MpcGradient {
  kAnalytic,          ///< adjoint recursion (default)
  kFiniteDifference,  ///< forward differences: the baseline the benchmark compares against
};

/// Short name of an algorithm ("Slsqp", "Lbfgs", ...) for logs and test names.
const char* algorithmName(MpcAlgorithm algorithm);

struct MpcOptions {
  MpcModel model = MpcModel::kUnicycle;
  int horizon = 20;      ///< n prediction steps
  double dt_pred = 0.0;  ///< prediction period [s]; 0 = the control period T

  /// V of eq. 22 on [e_long, e_lat, e_theta] (unicycle) or [e, theta_e, unused] (polar). The
  /// paper's third entry (disturbance-estimate error) is predicted as 0 (design notes erratum 5).
  /// The heading weight is small on purpose: with Euler steps on a curve the exact-tracking
  /// heading leads the reference by w T / 2, and a large V(2,2) trades position error for it.
  Eigen::Matrix3d V = Eigen::Vector3d(10.0, 10.0, 0.1).asDiagonal();
  /// Multiplies the position part of V at the last prediction step (S V S with S =
  /// diag(sqrt(f), sqrt(f), 1)): a short horizon (0.4 s) needs it for lateral convergence. The
  /// heading weight is not amplified: at the last step it would hold the heading on the
  /// reference where a lateral error needs it turned (measured with a 0.2 s actuator lag:
  /// 0.158 mm steady state with V x 10 at the last step, 0.017 mm with this weight).
  double terminal_factor = 10.0;
  Eigen::Matrix2d Y = Eigen::Vector2d(0.1, 0.1).asDiagonal();  ///< on du (eq. 22)
  /// On gamma (eq. 22). W / c^2 is the price of an increment beyond its bound; much stiffer
  /// values make the eliminated (C1) slack ill-conditioned for quasi-Newton solvers.
  Eigen::Matrix2d W = Eigen::Vector2d(1.0, 1.0).asDiagonal();

  // eq. 23. Defaults: QBot 2 / Kobuki limits (design notes erratum 7). du is per prediction
  // step, also for the first increment u_m(k) - u_m(k-1) (one control period) when dt_pred > T.
  // u_min, u_max: the robot's limits as [robot] v_max and w_max give them by default (mpc.u_min
  // and mpc.u_max default to those).
  Eigen::Vector2d u_min{-0.7, -3.14159};
  Eigen::Vector2d u_max{0.7, 3.14159};
  Eigen::Vector2d du_min{-0.05, -0.2};
  Eigen::Vector2d du_max{0.05, 0.2};
  /// Relaxing factor gain coefficients: du_min + gamma c_min <= du <= du_max + gamma c_max.
  /// Strictly c_min < 0 < c_max, so every increment is reachable at a price (soft constraint).
  Eigen::Vector2d c_min{-0.05, -0.05};
  Eigen::Vector2d c_max{0.05, 0.05};

  /// Optional state bounds p_min <= p <= p_max on [e_long, e_lat, e_theta] (unicycle) or
  /// [e, theta_e, unused] (polar) at every predicted step.
  bool state_bounds = false;
  Eigen::Vector3d p_min{-1.0, -1.0, -3.0};
  Eigen::Vector3d p_max{1.0, 1.0, 3.0};

  MpcFormulation formulation = MpcFormulation::kReduced;
  MpcAlgorithm algorithm = MpcAlgorithm::kAuto;
  /// kReduced with a constraint-capable algorithm (not kLbfgs): solve in z with U = U_ref + P z,
  /// P = L^-T from the Gauss-Newton Hessian L L' at the start plan. Same optimum; SLSQP then
  /// needs a few iterations instead of ~2n (its initial Hessian is the identity). The input box
  /// becomes 4n linear inequalities. Ignored for kLiteral and kLbfgs.
  bool precondition = true;
  MpcGradient gradient = MpcGradient::kAnalytic;
  double xtol_rel = 1e-6;
  double ftol_rel = 1e-10;
  /// Cost evaluations per NLopt solve (a step has one, or two with the cold-start retry; the
  /// Gauss-Newton refinement adds at most 8 per iteration). 0 = derived: with kLbfgs from the
  /// horizon, kAutoEvaluationsBase + kAutoEvaluationsPerStep n (tracking steps need 3-10, a
  /// start-up transient after the Gauss-Newton steps up to ~50 at n = 20); with the other
  /// algorithms kAutoEvaluationsDense (SLSQP needs up to ~550 in transients, the polar model
  /// more). Reaching the cap is fallback rung 1 (the best iterate).
  int max_evaluations = 0;
  static constexpr int kAutoEvaluationsBase = 100;
  static constexpr int kAutoEvaluationsPerStep = 5;
  static constexpr int kAutoEvaluationsDense = 1000;
  double max_solve_time_s = 0.0;  ///< wall budget per solve; 0 = none
  bool warm_start = true;         ///< start from the shifted previous plan
  /// Gauss-Newton iterations (Riccati steps, O(n) each, with a projected backtracking line
  /// search on the exact cost) that improve the start plan before NLopt solves from it
  /// (kReduced unicycle without state bounds; 0 = none).
  int gauss_newton_iterations = 20;
  Integration integration = Integration::kEuler;  ///< unicycle prediction (eq. 1 is Euler)
  /// The controller's belief about the actuator lag [s] (controller.assumed_lag_tau_s): with
  /// tau > 0 the unicycle prediction carries the velocity as a state, driven by the plan through
  /// the first-order lag (model/actuator.hpp). 0 = the velocity follows the command at once.
  double lag_tau_s = 0.0;

  /// Largest horizon of the dense algorithms (all but kLbfgs): their subproblem is O(n^3).
  static constexpr int kMaxDenseHorizon = 50;
  /// Largest max_evaluations x horizon of kMma, kCcsaq and kAuglag (their iterations are
  /// many and dense): 1000 evaluations at n = 20, about 1.1 s of CPU per simulated second from
  /// a 1 m initial error (auglag; 15 s at n = 50, 69 s with 10000 evaluations).
  static constexpr int kMaxSlowAlgorithmWork = 20000;
  /// Largest horizon with kLbfgs (O(n) per evaluation and Gauss-Newton step).
  static constexpr int kMaxHorizon = 400;

  /// These options with kAuto and max_evaluations = 0 resolved.
  MpcOptions resolved() const;

  /// Throws std::invalid_argument "mpc.<key> = <value>: <rule>" for the first broken rule.
  /// `control_period_s` is T: dt_pred must be 0 or a positive integer multiple of it.
  void validate(double control_period_s) const;

  /// dt_pred with 0 resolved to T.
  double predictionPeriod(double control_period_s) const {
    return dt_pred > 0.0 ? dt_pred : control_period_s;
  }
};

}  // namespace agtrack
