#include "preconditioned.hpp"

namespace agtrack {

PreconditionedNlp::PreconditionedNlp(MpcProblem& problem, const MpcOptions& options)
    : problem_(problem), N_(2 * options.horizon), llt_(2 * options.horizon) {
  u_min_.setZero(N_);  // set from the problem's per-step bounds in prepare()
  u_max_.setZero(N_);
  u_.setZero(N_);
  g_.setZero(N_);
  H_.setZero(N_, N_);
  P_.setIdentity(N_, N_);
  inner_jac_.setZero(problem.numInequalities(), N_);
}

void PreconditionedNlp::prepare(const Eigen::Matrix2Xd& U_ref, double* z0) {
  for (int j = 0; j < N_ / 2; ++j) {
    u_min_.segment<2>(2 * j) = problem_.inputLower(j);
    u_max_.segment<2>(2 * j) = problem_.inputUpper(j);
  }
  problem_.gaussNewtonHessian(U_ref, H_);
  H_.diagonal().array() += kRidge * (1.0 + H_.diagonal().maxCoeff());
  llt_.compute(H_);
  P_.setIdentity();
  if (llt_.info() == Eigen::Success) {
    llt_.matrixU().solveInPlace(P_);  // P = L^-T
  } else {
    P_.diagonal() = H_.diagonal().cwiseSqrt().cwiseInverse();  // diagonal scaling instead
  }
  Eigen::Map<Eigen::VectorXd> z(z0, N_);
  z = Eigen::Map<const Eigen::VectorXd>(U_ref.data(), N_);
  P_.triangularView<Eigen::Upper>().solveInPlace(z);
}

void PreconditionedNlp::expand(const double* z) {
  u_.noalias() = P_.triangularView<Eigen::Upper>() * Eigen::Map<const Eigen::VectorXd>(z, N_);
}

void PreconditionedNlp::inputs(const double* z, Eigen::Matrix2Xd& U) {
  expand(z);
  U = Eigen::Map<const Eigen::Matrix2Xd>(u_.data(), 2, N_ / 2);
}

double PreconditionedNlp::cost(const double* z, double* grad) {
  expand(z);
  const double f = problem_.cost(u_.data(), grad ? g_.data() : nullptr);
  if (grad) {
    Eigen::Map<Eigen::VectorXd>(grad, N_).noalias() =
        P_.triangularView<Eigen::Upper>().transpose() * g_;
  }
  return f;
}

void PreconditionedNlp::inequalities(const double* z, double* c, double* jac) {
  expand(z);
  Eigen::Map<Eigen::VectorXd>(c, N_) = u_ - u_max_;
  Eigen::Map<Eigen::VectorXd>(c + N_, N_) = u_min_ - u_;
  const int m_inner = problem_.numInequalities();
  if (m_inner > 0) problem_.inequalities(u_.data(), c + 2 * N_, jac ? inner_jac_.data() : nullptr);
  if (!jac) return;
  Eigen::Map<RowMajor> J(jac, numInequalities(), N_);
  J.topRows(N_) = P_.triangularView<Eigen::Upper>();
  J.middleRows(N_, N_) = -J.topRows(N_);
  if (m_inner > 0) {
    J.bottomRows(m_inner).noalias() = inner_jac_ * P_.triangularView<Eigen::Upper>();
  }
}

}  // namespace agtrack
