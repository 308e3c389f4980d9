// Gauss-Newton Hessian of the MPC cost (eq. 22) with respect to the input plan: the curvature
// model behind the preconditioned formulation (design notes sec. 5: SLSQP starts from an identity
// Hessian, so the number of iterations depends on how far the true curvature is from it).

#include "agtrack/mpc/problem.hpp"

namespace agtrack {

void MpcProblem::gaussNewtonHessian(const Eigen::Matrix2Xd& U, Eigen::MatrixXd& H) {
  const int N = 2 * n_;
  if (H.rows() != N || H.cols() != N) H.resize(N, N);
  H.setZero();
  rollout(U, true);
  stateJacobian();
  // Tracking: sum_j S_j' V_j S_j -> 2 dS_j' V_j dS_j (S_j depends on U_0..U_j only).
  for (int j = 0; j < n_; ++j) {
    const int cols = 2 * (j + 1);
    const auto dS = dS_dU_.block(s_ * j, 0, s_, cols);
    H.topLeftCorner(cols, cols).noalias() += 2.0 * dS.transpose() * (weight(j) * dS);
  }
  // Increments du_j = U_j - U_{j-1}: 2 Y, plus 2 W_cc / c^2 on channels beyond their bound.
  for (int j = 0; j < n_; ++j) {
    Twist2 gradient;
    Eigen::Matrix2d K;
    const Twist2 du = U.col(j) - (j == 0 ? u_prev_ : Twist2(U.col(j - 1)));
    incrementModel(du, slackSide(du), gradient, K);
    H.block<2, 2>(2 * j, 2 * j) += K;
    if (j > 0) {
      H.block<2, 2>(2 * (j - 1), 2 * (j - 1)) += K;
      H.block<2, 2>(2 * j, 2 * (j - 1)) -= K;
      H.block<2, 2>(2 * (j - 1), 2 * j) -= K;
    }
  }
}

}  // namespace agtrack
