#pragma once
// Preconditioned reduced formulation (private): the plan is U = P z with P = L^-T, L L' = the
// Gauss-Newton Hessian at the start plan U_ref. In z the cost has curvature close to the identity,
// which is SLSQP's initial Hessian, so it converges in a few iterations instead of ~2n. The
// change of variables is linear and invertible: same optimum as kReduced. z = L' U rather than
// a correction around U_ref, so that xtol_rel stays relative to the size of the solution. The box
// u_min <= U <= u_max becomes 4n linear inequality rows (first), then the problem's own rows.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "agtrack/mpc/problem.hpp"
#include "agtrack/mpc/solver.hpp"

namespace agtrack {

class PreconditionedNlp final : public NlpCallbacks {
 public:
  /// Relative ridge added to the Hessian diagonal, so that L exists when Y is only semidefinite:
  /// H + kRidge (1 + max diag H) I is factored.
  static constexpr double kRidge = 1e-9;

  PreconditionedNlp(MpcProblem& problem, const MpcOptions& options);

  /// Builds P from the curvature at the plan U_ref (2 x n) and writes its coordinates to z0.
  void prepare(const Eigen::Matrix2Xd& U_ref, double* z0);
  /// The plan for z.
  void inputs(const double* z, Eigen::Matrix2Xd& U);

  int dimension() const override { return N_; }
  int numInequalities() const override { return 2 * N_ + problem_.numInequalities(); }
  double cost(const double* z, double* grad) override;
  void inequalities(const double* z, double* c, double* jac) override;

 private:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  void expand(const double* z);

  MpcProblem& problem_;
  int N_;
  Eigen::VectorXd u_min_, u_max_;  // stacked over the horizon
  Eigen::VectorXd u_, g_;
  Eigen::MatrixXd H_, P_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  RowMajor inner_jac_;
};

}  // namespace agtrack
