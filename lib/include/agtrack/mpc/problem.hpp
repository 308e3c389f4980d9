#pragma once
// The MPC optimisation problem (paper eqs. 22-28) for one control step: prediction, cost and
// constraints with analytic gradients, in either formulation (design notes sec. 5). Eigen only.
//
// Variables x:
//   kReduced: [u_m(k) .. u_m(k+n-1)] (2n), box bounds u_min/u_max; gamma eliminated (see cost()).
//   kLiteral: [du(k) .. du(k+n-1), gamma(k) .. gamma(k+n-1)] (4n), eqs. 29-31.
// Inequalities c(x) <= 0, in this row order:
//   kLiteral only: U_j - u_max (2n), u_min - U_j (2n),
//                  du_j - du_max - gamma_j c_max (2n), du_min + gamma_j c_min - du_j (2n)
//   state bounds (when enabled): S_j - p_max (s n), p_min - S_j (s n),
// With an assumed actuator lag the unicycle state is (eta, nu): the plan U drives the velocity
// nu through the lag and the pose moves with its mean over each step (model/actuator.hpp).
// where U_j = u_m(k+j), du_j = U_j - U_{j-1} (U_{-1} = u_m(k-1)), S_j the predicted bounded state
// at step j+1 (s = 3: [e_long, e_lat, e_theta] for the unicycle; s = 2: [e, theta_e] for polar).

#include <Eigen/Core>
#include <vector>

#include "agtrack/model/actuator.hpp"
#include "agtrack/model/types.hpp"
#include "agtrack/mpc/options.hpp"
#include "agtrack/mpc/solver.hpp"
#include "agtrack/reference/reference.hpp"

namespace agtrack {

class MpcProblem final : public NlpCallbacks {
 public:
  /// Validates `options` against the control period T and preallocates every workspace.
  MpcProblem(const MpcOptions& options, double control_period_s);

  /// Sets the data of step k: measured pose, reference at t, preview (n samples at
  /// t + (j+1) dt_pred; may be null for kPolar, which then holds w_r constant) and u_m(k-1).
  /// `input_offset` (2 x n or null) shifts the input bounds of step j by its column j (planned
  /// feed-forward: u_min + u_d <= u_m <= u_max + u_d); `drift` (2 x n or null, kPolar only) is
  /// added to the predicted error state at every step.
  /// Throws std::invalid_argument if a needed preview is missing or a size is wrong.
  void update(const Pose2& pose, const ReferenceSample& reference,
              const std::vector<ReferenceSample>* preview, const Twist2& u_prev,
              const Eigen::Matrix2Xd* input_offset = nullptr,
              const Eigen::Matrix2Xd* drift = nullptr, const Twist2& velocity = Twist2::Zero());

  int horizon() const { return n_; }
  int stateDimension() const { return s_; }
  int dimension() const override { return literal_ ? 4 * n_ : 2 * n_; }
  int numInequalities() const override;
  /// eq. 22. In kReduced the relaxing factor is gamma_j = relaxingFactor(du_j), so the slack term
  /// is gamma' W gamma = W max(0, ..)^2: C1 and with the same optimum as eqs. 29-31.
  double cost(const double* x, double* grad) override;
  void inequalities(const double* x, double* c, double* jac) override;

  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// Input bounds of prediction step j (u_min / u_max shifted by the input offset).
  Twist2 inputLower(int j) const { return options_.u_min + offset_.col(j); }
  Twist2 inputUpper(int j) const { return options_.u_max + offset_.col(j); }
  /// The input plan U (2 x n) encoded by x.
  void inputsFromVariables(const double* x, Eigen::Matrix2Xd& U) const;
  /// x encoding plan U (kLiteral: with the smallest admissible gamma).
  void variablesFromInputs(const Eigen::Matrix2Xd& U, double* x) const;
  /// Smallest gamma >= 0 with du_min + gamma c_min <= du <= du_max + gamma c_max (eq. 23).
  Twist2 relaxingFactor(const Twist2& du) const;
  /// Reference input (v_r, w_r) over prediction step j: the feed-forward u_m converges to.
  Twist2 feedForward(int j) const;
  const Twist2& previousInput() const { return u_prev_; }
  /// Gauss-Newton Hessian of cost() with respect to the plan U (stacked as in kReduced, 2n x 2n)
  /// at U, with the slack terms of the increments that are beyond their bounds at U. Used to
  /// precondition the solver (mpc/preconditioned.hpp); writes into a preallocated H.
  void gaussNewtonHessian(const Eigen::Matrix2Xd& U, Eigen::MatrixXd& H);
  /// Per step j and channel c: which side of the increment bound (+1 du_max, -1 du_min, 0 none)
  /// the slack term of the Gauss-Newton model is taken on (its value at U extended
  /// quadratically), and which inputs are held at their box bound (nonzero = step 0).
  using ActiveSet = Eigen::Array<signed char, 2, Eigen::Dynamic>;
  /// Sides of the increment bounds that plan U is beyond (0 where du is within them).
  void slackSides(const Eigen::Matrix2Xd& U, ActiveSet& sides) const;
  /// kReduced unicycle: the Gauss-Newton step at U, the minimiser of the quadratic model with
  /// the exact tracking gradient, the slack terms on `sides` (those of U when null) and the
  /// inputs marked in `held` kept fixed (none when null), with `damping` added to the curvature
  /// of every input (Levenberg-Marquardt), by a Riccati recursion in O(n)
  /// (problem_riccati.cpp). Box bounds are otherwise ignored. Returns false (step unset) for
  /// other problems or a non-finite step. Does not allocate.
  bool gaussNewtonStep(const Eigen::Matrix2Xd& U, Eigen::Matrix2Xd& step,
                       const ActiveSet* sides = nullptr, const ActiveSet* held = nullptr,
                       double damping = 0.0);
  /// Predicted bounded states S (s x n) of the last cost() or inequalities() call.
  const Eigen::MatrixXd& predictedStates() const { return states_; }

 private:
  void rollout(const Eigen::Matrix2Xd& U, bool jacobians);
  double trackingCost(Eigen::Matrix2Xd* gU);
  double incrementCost(const Eigen::Matrix2Xd& U, Eigen::Matrix2Xd* gU) const;
  void stateJacobian();
  void literalInequalities(const double* x, double* c, double* jac) const;
  void stateInequalities(int row, double* c, double* jac);
  void inputsToVariableGradient(const Eigen::Matrix2Xd& gU, double* grad) const;
  /// Gradient and Gauss-Newton curvature of the increment term (du' Y du + gamma' W gamma), the
  /// slack of channel c taken on side(c) (+1 upper, -1 lower, 0 none).
  void incrementModel(const Twist2& du, const Eigen::Array<signed char, 2, 1>& side,
                      Twist2& gradient, Eigen::Matrix2d& curvature) const;
  Eigen::Array<signed char, 2, 1> slackSide(const Twist2& du) const;

  MpcOptions options_;
  int n_, s_;
  bool literal_, unicycle_;
  double dt_;
  Eigen::MatrixXd Vs_;  // V restricted to the model's state (s x s)
  Eigen::MatrixXd Vt_;  // the weight of the last step (position part times terminal_factor)
  const Eigen::MatrixXd& weight(int j) const { return j == n_ - 1 ? Vt_ : Vs_; }

  // Step data
  Pose2 pose_ = Pose2::Zero();
  Twist2 u_prev_ = Twist2::Zero();
  Eigen::Matrix2Xd feed_forward_;                 // (v_r, w_r) per prediction step
  Eigen::Matrix3Xd ref_poses_;                    // preview poses (unicycle)
  Eigen::Vector2d p0_ = Eigen::Vector2d::Zero();  // polar state at k
  Eigen::Matrix2d G_ = Eigen::Matrix2d::Zero();   // polar input matrix, alpha frozen
  LagStep lag_;                                   // the believed actuator lag over dt_
  Twist2 nu0_ = Twist2::Zero();                   // velocity state at the plan start
  Eigen::Matrix2Xd offset_;                       // input-bound shift per step (zero: none)
  Eigen::Matrix2Xd drift_;                        // polar error-state drift per step
  bool has_drift_ = false;

  // Workspace (preallocated; no allocation per call)
  Eigen::Matrix2Xd U_, gU_;
  Eigen::MatrixXd states_;  // S_j (s x n)
  Eigen::MatrixXd dS_dU_;   // (s n) x (2n), block (j, i) = dS_j / dU_i
  std::vector<Eigen::Matrix3d> A_, J_;
  std::vector<Eigen::Matrix<double, 3, 2>> B_;
  std::vector<Eigen::Matrix<double, 2, 7>> gn_feedback_;  // Riccati gains of gaussNewtonStep
  Eigen::Matrix2Xd gn_feedforward_;
};

}  // namespace agtrack
