// Inequality constraints of MpcProblem (eq. 28 / 30): input bounds and relaxed increment bounds
// in the literal formulation, optional state bounds in both. Row order: see problem.hpp.

#include <algorithm>

#include "agtrack/mpc/problem.hpp"

namespace agtrack {

// Block (j, i) = dS_j / dU_i for i <= j (zero above: S_j does not depend on later inputs).
// Single shooting: d eta_{j+1} / dU_i = A_j ... A_{i+1} B_i. O(n^2), inherent in a dense
// constraint Jacobian.
void MpcProblem::stateJacobian() {
  for (int i = 0; i < n_; ++i) {
    if (!unicycle_) {
      for (int j = i; j < n_; ++j) dS_dU_.block(s_ * j, 2 * i, 2, 2) = G_;
      continue;
    }
    // M = d eta_{j+1} / dU_i, N = d nu_{j+1} / dU_i (through the lag; N = 0 without one).
    Eigen::Matrix<double, 3, 2> M = (1.0 - lag_.g) * B_[static_cast<size_t>(i)];
    Eigen::Matrix2d N = lag_.a * Eigen::Matrix2d::Identity();
    for (int j = i; j < n_; ++j) {
      dS_dU_.block<3, 2>(3 * j, 2 * i) = J_[static_cast<size_t>(j)] * M;
      if (j + 1 < n_) {
        M = A_[static_cast<size_t>(j + 1)] * M + lag_.g * B_[static_cast<size_t>(j + 1)] * N;
        N *= 1.0 - lag_.a;
      }
    }
  }
}

// kLiteral rows 0..8n-1: input bounds on U_j = u_prev + sum_{l<=j} du_l and the relaxed
// increment bounds of eq. 23.
void MpcProblem::literalInequalities(const double* x, double* c, double* jac) const {
  const int D = dimension(), n2 = 2 * n_;
  for (int j = 0; j < n_; ++j) {
    for (int ch = 0; ch < 2; ++ch) {
      const int r = 2 * j + ch;
      const double du = x[r], gamma = x[n2 + r];
      c[r] = U_(ch, j) - (options_.u_max(ch) + offset_(ch, j));
      c[n2 + r] = options_.u_min(ch) + offset_(ch, j) - U_(ch, j);
      c[2 * n2 + r] = du - options_.du_max(ch) - gamma * options_.c_max(ch);
      c[3 * n2 + r] = options_.du_min(ch) + gamma * options_.c_min(ch) - du;
      if (!jac) continue;
      for (int l = 0; l <= j; ++l) {
        jac[r * D + 2 * l + ch] = 1.0;
        jac[(n2 + r) * D + 2 * l + ch] = -1.0;
      }
      jac[(2 * n2 + r) * D + r] = 1.0;
      jac[(2 * n2 + r) * D + n2 + r] = -options_.c_max(ch);
      jac[(3 * n2 + r) * D + r] = -1.0;
      jac[(3 * n2 + r) * D + n2 + r] = options_.c_min(ch);
    }
  }
}

// State-bound rows (from `row` on) at the plan U_ (set by the caller).
void MpcProblem::stateInequalities(int row, double* c, double* jac) {
  const int D = dimension(), sn = s_ * n_;
  rollout(U_, jac != nullptr);
  for (int j = 0; j < n_; ++j) {
    for (int r = 0; r < s_; ++r) {
      c[row + s_ * j + r] = states_(r, j) - options_.p_max(r);
      c[row + sn + s_ * j + r] = options_.p_min(r) - states_(r, j);
    }
  }
  if (!jac) return;
  stateJacobian();
  for (int R = 0; R < sn; ++R) {
    double* upper = jac + (row + R) * D;
    double* lower = jac + (row + sn + R) * D;
    for (int ch = 0; ch < 2; ++ch) {
      double sum = 0.0;  // kLiteral: dS_j / d du_l = sum_{i=l}^{j} dS_j / dU_i
      for (int i = R / s_; i >= 0; --i) {
        const double d = dS_dU_(R, 2 * i + ch);
        sum += d;
        const double value = literal_ ? sum : d;
        upper[2 * i + ch] = value;
        lower[2 * i + ch] = -value;
      }
    }
  }
}

void MpcProblem::inequalities(const double* x, double* c, double* jac) {
  const int m = numInequalities();
  if (jac) std::fill(jac, jac + static_cast<size_t>(m) * static_cast<size_t>(dimension()), 0.0);
  inputsFromVariables(x, U_);
  if (literal_) literalInequalities(x, c, jac);
  if (options_.state_bounds) stateInequalities(literal_ ? 8 * n_ : 0, c, jac);
}

}  // namespace agtrack
