#pragma once
// Forward-difference gradients around an NlpCallbacks: the baseline of MpcGradient::
// kFiniteDifference (what a solver without analytic derivatives would do). Private header.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "agtrack/mpc/solver.hpp"

namespace agtrack {

class FiniteDifferenceNlp final : public NlpCallbacks {
 public:
  explicit FiniteDifferenceNlp(NlpCallbacks& inner)
      : inner_(inner),
        x_(inner.dimension()),
        c0_(inner.numInequalities()),
        c1_(inner.numInequalities()) {}

  int dimension() const override { return inner_.dimension(); }
  int numInequalities() const override { return inner_.numInequalities(); }

  double cost(const double* x, double* grad) override {
    const double f0 = inner_.cost(x, nullptr);
    if (!grad) return f0;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, dimension());
    for (int i = 0; i < dimension(); ++i) {
      const double h = step(x[i]);
      x_(i) = x[i] + h;
      grad[i] = (inner_.cost(x_.data(), nullptr) - f0) / h;
      x_(i) = x[i];
    }
    return f0;
  }

  void inequalities(const double* x, double* c, double* jac) override {
    inner_.inequalities(x, c, nullptr);
    if (!jac) return;
    const int n = dimension(), m = numInequalities();
    c0_ = Eigen::Map<const Eigen::VectorXd>(c, m);
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    for (int i = 0; i < n; ++i) {
      const double h = step(x[i]);
      x_(i) = x[i] + h;
      inner_.inequalities(x_.data(), c1_.data(), nullptr);
      x_(i) = x[i];
      for (int r = 0; r < m; ++r) jac[r * n + i] = (c1_(r) - c0_(r)) / h;
    }
  }

 private:
  // sqrt(machine epsilon) scaled: the usual forward-difference step.
  static double step(double xi) { return 1.4901161193847656e-08 * std::max(1.0, std::abs(xi)); }

  NlpCallbacks& inner_;
  Eigen::VectorXd x_, c0_, c1_;
};

}  // namespace agtrack
