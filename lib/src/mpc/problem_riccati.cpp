// The Gauss-Newton step of the reduced unicycle problem by a Riccati recursion: O(n) in the
// horizon where the dense Hessian (problem_hessian.cpp) costs O(n^3). The problem is an optimal
// control problem along the horizon with the state z_j = [d eta_j (3); d nu_j (2); dU_{j-1} (2)]
// (pose, lag velocity and previous input perturbations) and the input dU_j:
//   z_{j+1} = F_j z_j + G_j dU_j,
//   F_j = [A_j, g B_j, 0; 0, (1 - a) I, 0; 0, 0, 0],  G_j = [(1 - g) B_j; a I; I],
// the tracking term e_j(U + dU) ~ e_j + J_j d eta_{j+1} and the increment term expanded to second
// order in du_j = dU_j - dU_{j-1} with its exact gradient and the curvature of
// gaussNewtonHessian (2 Y, plus 2 W / c^2 on channels beyond their bound). Minimising that model
// by dynamic programming gives the same step as solving H dU = -g with the dense Hessian.

#include <Eigen/Cholesky>

#include "agtrack/mpc/problem.hpp"

namespace agtrack {

namespace {

using Mat7 = Eigen::Matrix<double, 7, 7>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat72 = Eigen::Matrix<double, 7, 2>;

}  // namespace

Eigen::Array<signed char, 2, 1> MpcProblem::slackSide(const Twist2& du) const {
  Eigen::Array<signed char, 2, 1> side;
  for (int c = 0; c < 2; ++c) {
    side(c) = du(c) > options_.du_max(c) ? 1 : (du(c) < options_.du_min(c) ? -1 : 0);
  }
  return side;
}

void MpcProblem::slackSides(const Eigen::Matrix2Xd& U, ActiveSet& sides) const {
  sides.resize(2, n_);
  for (int j = 0; j < n_; ++j) {
    sides.col(j) = slackSide(U.col(j) - (j == 0 ? u_prev_ : Twist2(U.col(j - 1))));
  }
}

// Gradient and curvature of the increment term of step j at du (eq. 22 with the eliminated
// slack): on its side, gamma_c = (du_c - bound_c) / c_c, also where du_c is within the bound (the
// quadratic continued), so that a model taken on the sides of the step's end point is exact.
void MpcProblem::incrementModel(const Twist2& du, const Eigen::Array<signed char, 2, 1>& side,
                                Twist2& gradient, Eigen::Matrix2d& curvature) const {
  const Eigen::Matrix2d& Y = options_.Y;
  gradient = 2.0 * (Y * du);
  curvature = 2.0 * Y;
  Twist2 gamma = Twist2::Zero(), c_side = Twist2::Ones();
  for (int c = 0; c < 2; ++c) {
    if (side(c) > 0) {
      c_side(c) = options_.c_max(c);
      gamma(c) = (du(c) - options_.du_max(c)) / c_side(c);
    } else if (side(c) < 0) {
      c_side(c) = options_.c_min(c);
      gamma(c) = (du(c) - options_.du_min(c)) / c_side(c);
    }
  }
  const Twist2 wg = 2.0 * (options_.W * gamma);
  for (int c = 0; c < 2; ++c) {
    if (side(c) == 0) continue;
    gradient(c) += wg(c) / c_side(c);
    curvature(c, c) += 2.0 * options_.W(c, c) / (c_side(c) * c_side(c));
  }
}

bool MpcProblem::gaussNewtonStep(const Eigen::Matrix2Xd& U, Eigen::Matrix2Xd& step,
                                 const ActiveSet* sides, const ActiveSet* held, double damping) {
  if (!unicycle_ || literal_) return false;
  rollout(U, true);
  if (step.cols() != n_) step.resize(2, n_);
  const double a = lag_.a, g = lag_.g;
  // Backward pass: V_{j+1}(z) = 1/2 z' P z + p' z.
  Mat7 P = Mat7::Zero();
  Vec7 p = Vec7::Zero();
  const auto addTracking = [&](int j) {  // e_{j} depends on z_{j+1}'s pose part
    const auto k = static_cast<size_t>(j);
    const Eigen::Matrix3d JW = J_[k].transpose() * weight(j);
    P.topLeftCorner<3, 3>() += 2.0 * JW * J_[k];
    p.head<3>() += 2.0 * JW * states_.col(j);
  };
  addTracking(n_ - 1);
  for (int j = n_ - 1; j >= 0; --j) {
    const auto k = static_cast<size_t>(j);
    Mat7 F = Mat7::Zero();
    F.topLeftCorner<3, 3>() = A_[k];
    F.block<3, 2>(0, 3) = g * B_[k];
    F.block<2, 2>(3, 3) = (1.0 - a) * Eigen::Matrix2d::Identity();
    Mat72 G = Mat72::Zero();
    G.topRows<3>() = (1.0 - g) * B_[k];
    G.block<2, 2>(3, 0) = a * Eigen::Matrix2d::Identity();
    G.bottomRows<2>().setIdentity();
    Twist2 r;
    Eigen::Matrix2d K;
    const Twist2 du = U.col(j) - (j == 0 ? u_prev_ : Twist2(U.col(j - 1)));
    incrementModel(du, sides ? Eigen::Array<signed char, 2, 1>(sides->col(j)) : slackSide(du), r,
                   K);
    // Q-function in (z_j, u_j) with du = u - E z (E picks dU_{j-1}; zero at j = 0).
    const Mat72 PG = P * G;
    Eigen::Matrix2d Huu = K + G.transpose() * PG;
    Eigen::Matrix<double, 2, 7> Huz = G.transpose() * P * F;
    Mat7 Hzz = F.transpose() * P * F;
    Twist2 hu = r + G.transpose() * p;
    Vec7 hz = F.transpose() * p;
    if (j > 0) {
      Huz.rightCols<2>() -= K;
      Hzz.bottomRightCorner<2, 2>() += K;
      hz.tail<2>() -= r;
    }
    const double scale = 1.0 + Huu.diagonal().maxCoeff();
    Huu.diagonal().array() += 1e-12 * scale + damping;
    if (held) {  // a held input gets a stiff curvature and no pull: its step is ~1e-10 of others
      for (int c = 0; c < 2; ++c) {
        if ((*held)(c, j) != 0) Huu(c, c) += 1e10 * scale;
      }
    }
    const Eigen::LLT<Eigen::Matrix2d> llt(Huu);
    const Eigen::Matrix<double, 2, 7> Kfb = llt.solve(Huz);
    const Twist2 kff = llt.solve(hu);
    gn_feedback_[k] = Kfb;
    gn_feedforward_.col(j) = kff;
    P = Hzz - Huz.transpose() * Kfb;
    p = hz - Huz.transpose() * kff;
    P = 0.5 * (P + P.transpose());
    if (j > 0) addTracking(j - 1);
  }
  // Forward pass from z_0 = 0.
  Vec7 z = Vec7::Zero();
  for (int j = 0; j < n_; ++j) {
    const auto k = static_cast<size_t>(j);
    const Twist2 u = -(gn_feedback_[k] * z + gn_feedforward_.col(j));
    step.col(j) = u;
    Vec7 next;
    next.head<3>() = A_[k] * z.head<3>() + B_[k] * (g * z.segment<2>(3) + (1.0 - g) * u);
    next.segment<2>(3) = (1.0 - a) * z.segment<2>(3) + a * u;
    next.tail<2>() = u;
    z = next;
  }
  return step.allFinite();
}

}  // namespace agtrack
