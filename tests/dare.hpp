#pragma once
// An independent solver of the filter-form discrete algebraic Riccati equation, for checking the
// steady gains of the library's recursions against a solution they did not compute.

#include <Eigen/Dense>

namespace agtrack::test {

/// The stabilising solution X of
///   X = F X F' - F X C' (C X C' + R)^-1 C X F' + Q
/// (the steady predicted covariance of x(k+1) = F x + w, y = C x + v, cov w = Q, cov v = R) by
/// the structure-preserving doubling algorithm (Chu et al. 2004) on the dual control problem:
/// A_0 = F', G_0 = C' R^-1 C, H_0 = Q, and
///   W = (I + G H)^-1,  A <- A W A,  G <- G + A W G A',  H <- H + A' H W A,
/// with H -> X quadratically. Unlike a plain Riccati iteration it doubles the horizon per step,
/// so 60 steps reach a horizon of 2^60 samples.
inline Eigen::MatrixXd solveFilterDare(const Eigen::MatrixXd& F, const Eigen::MatrixXd& C,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = F.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd A = F.transpose();
  Eigen::MatrixXd G = C.transpose() * R.ldlt().solve(C);
  Eigen::MatrixXd H = Q;
  for (int i = 0; i < 60; ++i) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + G * H);
    const Eigen::MatrixXd WA = W.solve(A);
    const Eigen::MatrixXd WG = W.solve(G);
    const Eigen::MatrixXd H_next = H + A.transpose() * H * WA;
    G = G + A * WG * A.transpose();
    A = A * WA;
    const double change = (H_next - H).norm();
    H = 0.5 * (H_next + H_next.transpose());
    if (change <= 1e-15 * H.norm()) break;
  }
  return H;
}

/// || X - (F X F' - F X C' (C X C' + R)^-1 C X F' + Q) || / || X ||: how well X solves the DARE.
inline double filterDareResidual(const Eigen::MatrixXd& X, const Eigen::MatrixXd& F,
                                 const Eigen::MatrixXd& C, const Eigen::MatrixXd& Q,
                                 const Eigen::MatrixXd& R) {
  const Eigen::MatrixXd S = C * X * C.transpose() + R;
  const Eigen::MatrixXd FXCt = F * X * C.transpose();
  const Eigen::MatrixXd rhs = F * X * F.transpose() - FXCt * S.ldlt().solve(FXCt.transpose()) + Q;
  return (X - rhs).norm() / X.norm();
}

}  // namespace agtrack::test
