#include "agtrack/mpc/problem.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "agtrack/model/polar.hpp"
#include "agtrack/model/tracking_error.hpp"
#include "agtrack/model/unicycle.hpp"

namespace agtrack {

MpcProblem::MpcProblem(const MpcOptions& options, double control_period_s)
    : options_(options),
      n_(options.horizon),
      s_(options.model == MpcModel::kUnicycle ? 3 : 2),
      literal_(options.formulation == MpcFormulation::kLiteral),
      unicycle_(options.model == MpcModel::kUnicycle),
      dt_(options.predictionPeriod(control_period_s)),
      lag_(options.lag_tau_s, options.predictionPeriod(control_period_s)) {
  options.validate(control_period_s);
  Vs_ = options.V.topLeftCorner(s_, s_);
  // The terminal weight amplifies the position error only (S V S, S = diag(sqrt(f), sqrt(f), 1)
  // for the unicycle, diag(sqrt(f), 1) for polar): an amplified heading weight at the last step
  // holds the heading on the reference where a lateral error needs it turned.
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(s_);
  scale.head(s_ - 1).setConstant(std::sqrt(options.terminal_factor));
  Vt_ = scale.asDiagonal() * Vs_ * scale.asDiagonal();
  feed_forward_.setZero(2, n_);
  ref_poses_.setZero(3, n_);
  offset_.setZero(2, n_);
  drift_.setZero(2, n_);
  U_.setZero(2, n_);
  gU_.setZero(2, n_);
  states_.setZero(s_, n_);
  dS_dU_.setZero(s_ * n_, 2 * n_);
  A_.assign(static_cast<size_t>(n_), Eigen::Matrix3d::Identity());
  J_.assign(static_cast<size_t>(n_), Eigen::Matrix3d::Identity());
  B_.assign(static_cast<size_t>(n_), Eigen::Matrix<double, 3, 2>::Zero());
  gn_feedback_.assign(static_cast<size_t>(n_), Eigen::Matrix<double, 2, 7>::Zero());
  gn_feedforward_.setZero(2, n_);
}

void MpcProblem::update(const Pose2& pose, const ReferenceSample& reference,
                        const std::vector<ReferenceSample>* preview, const Twist2& u_prev,
                        const Eigen::Matrix2Xd* input_offset, const Eigen::Matrix2Xd* drift,
                        const Twist2& velocity) {
  for (const Eigen::Matrix2Xd* m : {input_offset, drift}) {
    if (m && m->cols() != n_) {
      throw std::invalid_argument(
          "MpcProblem::update: a disturbance forecast must have horizon = " + std::to_string(n_) +
          " columns, got " + std::to_string(m->cols()));
    }
  }
  if (drift && unicycle_) {
    throw std::invalid_argument(
        "MpcProblem::update: an error-state drift needs the polar model (mpc.model = polar)");
  }
  if (input_offset) {
    offset_ = *input_offset;
  } else {
    offset_.setZero();
  }
  has_drift_ = drift != nullptr;
  if (drift) drift_ = *drift;
  const bool have_preview = preview && static_cast<int>(preview->size()) == n_;
  if (!have_preview && (unicycle_ || preview)) {
    throw std::invalid_argument(
        "MpcProblem::update: preview must hold horizon = " + std::to_string(n_) + " samples, got " +
        (preview ? std::to_string(preview->size()) : std::string("none")));
  }
  pose_ = pose;
  u_prev_ = u_prev;
  nu0_ = velocity;
  for (int j = 0; j < n_; ++j) {
    // Step j runs from t + j dt to t + (j+1) dt: its reference input is the sample at its start.
    const ReferenceSample& start = (j == 0 || !have_preview) ? reference : (*preview)[j - 1];
    feed_forward_.col(j) = start.twist();
    if (have_preview) ref_poses_.col(j) = (*preview)[j].pose();
  }
  if (!unicycle_) {
    const PolarError pe = polarError(pose, reference.pose());
    p0_ = pe.state();
    G_ = polarInputMatrix(pe.alpha, dt_);  // alpha frozen over the horizon (eq. 21)
  }
}

int MpcProblem::numInequalities() const {
  return (literal_ ? 8 * n_ : 0) + (options_.state_bounds ? 2 * s_ * n_ : 0);
}

Twist2 MpcProblem::feedForward(int j) const { return feed_forward_.col(j); }

Twist2 MpcProblem::relaxingFactor(const Twist2& du) const {
  Twist2 gamma = Twist2::Zero();
  for (int c = 0; c < 2; ++c) {
    if (du(c) > options_.du_max(c)) gamma(c) = (du(c) - options_.du_max(c)) / options_.c_max(c);
    if (du(c) < options_.du_min(c)) gamma(c) = (du(c) - options_.du_min(c)) / options_.c_min(c);
  }
  return gamma;
}

void MpcProblem::inputsFromVariables(const double* x, Eigen::Matrix2Xd& U) const {
  if (!literal_) {
    U = Eigen::Map<const Eigen::Matrix2Xd>(x, 2, n_);
    return;
  }
  Twist2 u = u_prev_;
  for (int j = 0; j < n_; ++j) {
    u += Eigen::Map<const Twist2>(x + 2 * j);
    U.col(j) = u;
  }
}

void MpcProblem::variablesFromInputs(const Eigen::Matrix2Xd& U, double* x) const {
  if (!literal_) {
    Eigen::Map<Eigen::Matrix2Xd>(x, 2, n_) = U;
    return;
  }
  for (int j = 0; j < n_; ++j) {
    const Twist2 du = U.col(j) - (j == 0 ? u_prev_ : Twist2(U.col(j - 1)));
    Eigen::Map<Twist2>(x + 2 * j) = du;
    Eigen::Map<Twist2>(x + 2 * (n_ + j)) = relaxingFactor(du);
  }
}

void MpcProblem::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(dimension());
  upper.resize(dimension());
  if (!literal_) {
    for (int j = 0; j < n_; ++j) {
      lower.segment<2>(2 * j) = inputLower(j);
      upper.segment<2>(2 * j) = inputUpper(j);
    }
    return;
  }
  // du is bounded by the input range; gamma by the value that makes the widest jump admissible.
  // Both are implied by the constraints, but finite boxes help MMA/CCSAQ.
  const Eigen::Vector2d range = options_.u_max - options_.u_min;
  const Eigen::Vector2d cap =
      ((range - options_.du_max).cwiseQuotient(options_.c_max))
              .cwiseMax((-range - options_.du_min).cwiseQuotient(options_.c_min)) *
          2.0 +
      Eigen::Vector2d::Ones();
  for (int j = 0; j < n_; ++j) {
    lower.segment<2>(2 * j) = -range;
    upper.segment<2>(2 * j) = range;
    lower.segment<2>(2 * (n_ + j)).setZero();
    upper.segment<2>(2 * (n_ + j)) = cap;
  }
}

void MpcProblem::rollout(const Eigen::Matrix2Xd& U, bool jacobians) {
  if (!unicycle_) {
    // p(j+1) = p(j) + G u(j) + [0, -w_r(j) T] (eq. 21 as a recursion, design notes erratum 4).
    Eigen::Vector2d p = p0_;
    for (int j = 0; j < n_; ++j) {
      p += G_ * U.col(j);
      p(1) -= feed_forward_(1, j) * dt_;
      if (has_drift_) p += drift_.col(j);
      states_.col(j) = p;
    }
    return;
  }
  Pose2 eta = pose_;
  Twist2 nu = nu0_;
  for (int j = 0; j < n_; ++j) {
    const auto k = static_cast<size_t>(j);
    const Twist2 mean = lag_.mean(U.col(j), nu);  // = U_j without a lag
    eta = jacobians ? unicycleStep(eta, mean, dt_, options_.integration, &A_[k], &B_[k])
                    : unicycleStep(eta, mean, dt_, options_.integration);
    nu = lag_.next(U.col(j), nu);
    states_.col(j) = referenceFrameError(eta, ref_poses_.col(j), jacobians ? &J_[k] : nullptr);
  }
}

double MpcProblem::trackingCost(Eigen::Matrix2Xd* gU) {
  double f = 0.0;
  for (int j = 0; j < n_; ++j) f += states_.col(j).dot(weight(j) * states_.col(j));
  if (!gU) return f;
  // Adjoint (backward) recursion: O(n). lambda = dJ / d(state after step j).
  if (unicycle_) {
    // lambda = dJ / d eta_{j+1}, mu = dJ / d nu_{j+1} (zero without a lag: a = 1, g = 0).
    Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
    Twist2 mu = Twist2::Zero();
    for (int j = n_ - 1; j >= 0; --j) {
      const auto k = static_cast<size_t>(j);
      lambda += J_[k].transpose() * (2.0 * (weight(j) * states_.col(j)));
      const Twist2 b = B_[k].transpose() * lambda;  // dJ / d mean velocity of step j
      gU->col(j) = (1.0 - lag_.g) * b + lag_.a * mu;
      mu = lag_.g * b + (1.0 - lag_.a) * mu;
      lambda = A_[k].transpose() * lambda;
    }
  } else {
    Eigen::Vector2d lambda = Eigen::Vector2d::Zero();
    for (int j = n_ - 1; j >= 0; --j) {
      lambda += 2.0 * (weight(j) * states_.col(j));
      gU->col(j) = G_.transpose() * lambda;
    }
  }
  return f;
}

// du' Y du (eq. 22) and, in kReduced, the eliminated slack gamma(du)' W gamma(du).
double MpcProblem::incrementCost(const Eigen::Matrix2Xd& U, Eigen::Matrix2Xd* gU) const {
  double f = 0.0;
  const Eigen::Matrix2d& Y = options_.Y;
  const Eigen::Matrix2d& W = options_.W;
  for (int j = 0; j < n_; ++j) {
    const Twist2 du = U.col(j) - (j == 0 ? u_prev_ : Twist2(U.col(j - 1)));
    f += du.dot(Y * du);
    Twist2 g = 2.0 * (Y * du);
    if (!literal_) {
      const Twist2 gamma = relaxingFactor(du);
      f += gamma.dot(W * gamma);
      const Twist2 wg = 2.0 * (W * gamma);
      for (int c = 0; c < 2; ++c) {
        if (du(c) > options_.du_max(c)) g(c) += wg(c) / options_.c_max(c);
        if (du(c) < options_.du_min(c)) g(c) += wg(c) / options_.c_min(c);
      }
    }
    if (gU) {
      gU->col(j) += g;
      if (j > 0) gU->col(j - 1) -= g;
    }
  }
  return f;
}

// kLiteral: U_j = u_prev + sum_{l<=j} du_l, so dJ/d du_l = sum_{i>=l} dJ/dU_i.
void MpcProblem::inputsToVariableGradient(const Eigen::Matrix2Xd& gU, double* grad) const {
  if (!literal_) {
    Eigen::Map<Eigen::Matrix2Xd>(grad, 2, n_) = gU;
    return;
  }
  Twist2 sum = Twist2::Zero();
  for (int j = n_ - 1; j >= 0; --j) {
    sum += gU.col(j);
    Eigen::Map<Twist2>(grad + 2 * j) = sum;
  }
}

double MpcProblem::cost(const double* x, double* grad) {
  inputsFromVariables(x, U_);
  rollout(U_, grad != nullptr);
  double f = trackingCost(grad ? &gU_ : nullptr);
  f += incrementCost(U_, grad ? &gU_ : nullptr);
  if (grad) inputsToVariableGradient(gU_, grad);
  if (literal_) {
    const Eigen::Map<const Eigen::Matrix2Xd> gamma(x + 2 * n_, 2, n_);
    for (int j = 0; j < n_; ++j) {
      f += gamma.col(j).dot(options_.W * gamma.col(j));
      if (grad) Eigen::Map<Twist2>(grad + 2 * (n_ + j)) = 2.0 * (options_.W * gamma.col(j));
    }
  }
  return f;
}

}  // namespace agtrack
