#include "agtrack/mpc/options.hpp"

#include <Eigen/Eigenvalues>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace agtrack {

const char* algorithmName(MpcAlgorithm a) {
  switch (a) {
    case MpcAlgorithm::kAuto:
      return "Auto";
    case MpcAlgorithm::kSlsqp:
      return "Slsqp";
    case MpcAlgorithm::kMma:
      return "Mma";
    case MpcAlgorithm::kCcsaq:
      return "Ccsaq";
    case MpcAlgorithm::kAuglag:
      return "Auglag";
    case MpcAlgorithm::kLbfgs:
      return "Lbfgs";
  }
  return "Unknown";
}
namespace {

template <typename T>
[[noreturn]] void fail(const std::string& key, const T& value, const std::string& rule) {
  std::ostringstream s;
  s << "mpc." << key << " = " << value << ": " << rule;
  throw std::invalid_argument(s.str());
}

std::string str(const Eigen::MatrixXd& m) {
  std::ostringstream s;
  s << "[";
  for (Eigen::Index i = 0; i < m.size(); ++i) s << (i ? " " : "") << m(i);
  s << "]";
  return s.str();
}

bool allFinite(const Eigen::MatrixXd& m) { return m.allFinite(); }

void requireSymmetric(const std::string& key, const Eigen::MatrixXd& m, bool definite) {
  if (!allFinite(m) || (m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + m.norm())) {
    fail(key, str(m), "must be finite and symmetric");
  }
  const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff();
  if (definite ? lowest <= 0.0 : lowest < 0.0) {
    fail(key, str(m), definite ? "must be positive definite" : "must be positive semidefinite");
  }
}

void validateWeights(const MpcOptions& o) {
  requireSymmetric("V", o.V, false);
  if (!(o.V.norm() > 0.0)) fail("V", str(o.V), "must not be zero");
  requireSymmetric("Y", o.Y, false);
  requireSymmetric("W", o.W, true);
  if (o.formulation == MpcFormulation::kReduced && o.W(0, 1) < 0.0) {
    // Eliminating gamma (gamma = its lower bound) is exact only if W's off-diagonal is >= 0.
    fail("W", str(o.W), "off-diagonal must be >= 0 for formulation = reduced");
  }
  if (!(std::isfinite(o.terminal_factor) && o.terminal_factor > 0.0)) {
    fail("terminal_factor", o.terminal_factor, "must be finite and > 0");
  }
}

void validateBounds(const MpcOptions& o) {
  if (!allFinite(o.u_min) || !allFinite(o.u_max) || !(o.u_min.array() < o.u_max.array()).all()) {
    fail("u_min", str(o.u_min), "must be finite and < u_max = " + str(o.u_max));
  }
  if (!(o.u_min.array() <= 0.0).all() || !(o.u_max.array() >= 0.0).all()) {
    // The safe stop (fallback rung 4) needs zero to be admissible.
    fail("u_min", str(o.u_min), "must satisfy u_min <= 0 <= u_max = " + str(o.u_max));
  }
  if (!allFinite(o.du_min) || !allFinite(o.du_max) || !(o.du_min.array() < 0.0).all() ||
      !(o.du_max.array() > 0.0).all()) {
    fail("du_max", str(o.du_max), "must be finite, > 0, with du_min = " + str(o.du_min) + " < 0");
  }
  if (!allFinite(o.c_min) || !(o.c_min.array() < 0.0).all()) {
    fail("c_min", str(o.c_min), "must be finite and < 0 (eq. 23 relaxes the lower bound down)");
  }
  if (!allFinite(o.c_max) || !(o.c_max.array() > 0.0).all()) {
    fail("c_max", str(o.c_max), "must be finite and > 0 (eq. 23 relaxes the upper bound up)");
  }
  if (o.state_bounds &&
      (!allFinite(o.p_min) || !allFinite(o.p_max) || !(o.p_min.array() < o.p_max.array()).all())) {
    fail("p_min", str(o.p_min), "must be finite and < p_max = " + str(o.p_max));
  }
}

// The algorithm as a config value (mpc.algorithm = slsqp).
std::string configName(MpcAlgorithm a) {
  std::string name = algorithmName(a);
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

bool lbfgsApplies(const MpcOptions& o) {
  return o.formulation == MpcFormulation::kReduced && !o.state_bounds;
}

void validateSolver(const MpcOptions& o) {
  if (o.algorithm == MpcAlgorithm::kLbfgs && !lbfgsApplies(o)) {
    fail("algorithm", "lbfgs", "needs formulation = reduced and state_bounds = false");
  }
  const MpcOptions resolved = o.resolved();
  const MpcAlgorithm a = resolved.algorithm;
  if (a != MpcAlgorithm::kLbfgs && o.horizon > MpcOptions::kMaxDenseHorizon) {
    fail("horizon", o.horizon,
         std::string("must be <= ") + std::to_string(MpcOptions::kMaxDenseHorizon) + " with " +
             configName(a) + " (a dense O(n^3) subproblem); up to " +
             std::to_string(MpcOptions::kMaxHorizon) +
             " with algorithm = lbfgs (formulation = reduced, state_bounds = false)");
  }
  const bool slow =
      a == MpcAlgorithm::kMma || a == MpcAlgorithm::kCcsaq || a == MpcAlgorithm::kAuglag;
  const long work = static_cast<long>(resolved.max_evaluations) * o.horizon;
  if (slow && work > MpcOptions::kMaxSlowAlgorithmWork) {
    fail("max_evaluations", o.max_evaluations,
         "gives " + std::to_string(resolved.max_evaluations) + " evaluations x horizon " +
             std::to_string(o.horizon) + " = " + std::to_string(work) + " per step, more than " +
             std::to_string(MpcOptions::kMaxSlowAlgorithmWork) + " with " + configName(a) +
             " (many dense iterations): shorten mpc.horizon, lower mpc.max_evaluations or use "
             "slsqp or lbfgs");
  }
  if (o.gauss_newton_iterations < 0 || o.gauss_newton_iterations > 50) {
    fail("gauss_newton_iterations", o.gauss_newton_iterations, "must be in [0, 50]");
  }
  if (!(o.xtol_rel >= 0.0) || !(o.ftol_rel >= 0.0) || (o.xtol_rel == 0.0 && o.ftol_rel == 0.0)) {
    fail("xtol_rel", o.xtol_rel, "xtol_rel and ftol_rel must be >= 0 and not both 0");
  }
  if (o.max_evaluations < 0) fail("max_evaluations", o.max_evaluations, "must be >= 0 (0 = auto)");
  if (!(std::isfinite(o.max_solve_time_s) && o.max_solve_time_s >= 0.0)) {
    fail("max_solve_time_s", o.max_solve_time_s, "must be finite and >= 0 (0 = no limit)");
  }
}

}  // namespace

MpcOptions MpcOptions::resolved() const {
  MpcOptions r = *this;
  if (r.algorithm == MpcAlgorithm::kAuto) {  // L-BFGS after Gauss-Newton steps (unicycle only)
    r.algorithm = lbfgsApplies(r) && r.model == MpcModel::kUnicycle ? MpcAlgorithm::kLbfgs
                                                                    : MpcAlgorithm::kSlsqp;
  }
  if (r.max_evaluations == 0) {
    r.max_evaluations = r.algorithm == MpcAlgorithm::kLbfgs
                            ? kAutoEvaluationsBase + kAutoEvaluationsPerStep * r.horizon
                            : kAutoEvaluationsDense;
  }
  return r;
}

void MpcOptions::validate(double control_period_s) const {
  if (!(std::isfinite(control_period_s) && control_period_s > 0.0)) {
    fail("control_period", control_period_s, "must be finite and > 0");
  }
  if (horizon < 1 || horizon > kMaxHorizon) {
    fail("horizon", horizon, "must be in [1, " + std::to_string(kMaxHorizon) + "]");
  }
  if (dt_pred != 0.0) {
    const double ratio = dt_pred / control_period_s;
    if (!(std::isfinite(dt_pred) && dt_pred > 0.0) || ratio < 1.0 - 1e-9 ||
        std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      fail("dt_pred", dt_pred,
           "must be 0 (= T) or a positive integer multiple of T = " +
               std::to_string(control_period_s));
    }
  }
  validateWeights(*this);
  validateBounds(*this);
  validateSolver(*this);
  if (!(std::isfinite(lag_tau_s) && lag_tau_s >= 0.0 && lag_tau_s <= 10.0)) {
    throw std::invalid_argument("controller.assumed_lag_tau_s = " + std::to_string(lag_tau_s) +
                                ": must be in [0, 10]");
  }
  if (lag_tau_s > 0.0 && model != MpcModel::kUnicycle) {
    throw std::invalid_argument("controller.assumed_lag_tau_s = " + std::to_string(lag_tau_s) +
                                ": the polar model (mpc.model = polar, the paper's, for "
                                "reproduction) has no lag; use mpc.model = unicycle");
  }
}

}  // namespace agtrack
