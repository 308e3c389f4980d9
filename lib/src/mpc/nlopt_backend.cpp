// NLopt implementation of SolverBackend. NLopt stays in this file (STYLE.md: no NLopt types in
// public headers).

#include <chrono>
#include <cmath>
#include <memory>
#include <nlopt.hpp>
#include <stdexcept>
#include <vector>

#include "agtrack/mpc/solver.hpp"

namespace agtrack {
namespace {

// Per-constraint feasibility tolerance handed to NLopt, and the violation above which a
// "converged" result is reported as kInfeasible.
constexpr double kConstraintTol = 1e-8;
constexpr double kInfeasibleTol = 1e-6;

nlopt::algorithm toNlopt(MpcAlgorithm a) {
  switch (a) {
    case MpcAlgorithm::kMma:
      return nlopt::LD_MMA;
    case MpcAlgorithm::kCcsaq:
      return nlopt::LD_CCSAQ;
    case MpcAlgorithm::kAuglag:
      return nlopt::AUGLAG;
    case MpcAlgorithm::kLbfgs:
      return nlopt::LD_LBFGS;
    case MpcAlgorithm::kAuto:  // resolved by MpcOptions::resolved(); kept safe here
    case MpcAlgorithm::kSlsqp:
      break;
  }
  return nlopt::LD_SLSQP;
}

class NloptBackend final : public SolverBackend {
 public:
  explicit NloptBackend(const MpcOptions& options) : options_(options.resolved()) {}

  SolveSummary minimize(NlpCallbacks& problem, Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper) override;

 private:
  void configure(int dim, int m);
  SolveSummary run(Eigen::VectorXd& x);
  double maxViolation(const Eigen::VectorXd& x);
  double startCost(const Eigen::VectorXd& start);

  static double costThunk(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<NloptBackend*>(data);
    ++self->evaluations_;
    const double f = self->problem_->cost(x, grad);
    bool finite = std::isfinite(f);
    for (unsigned i = 0; grad && finite && i < n; ++i) finite = std::isfinite(grad[i]);
    if (!finite) {
      self->non_finite_ = true;
      self->opt_->force_stop();
    }
    return f;
  }
  static void constraintThunk(unsigned /*m*/, double* c, unsigned /*n*/, const double* x,
                              double* jac, void* data) {
    static_cast<NloptBackend*>(data)->problem_->inequalities(x, c, jac);
  }

  MpcOptions options_;
  std::unique_ptr<nlopt::opt> opt_;
  int dim_ = -1, m_ = -1;
  NlpCallbacks* problem_ = nullptr;
  int evaluations_ = 0;
  bool non_finite_ = false;
  std::vector<double> x_, lb_, ub_, tol_, c_;
};

void NloptBackend::configure(int dim, int m) {
  const auto algorithm = toNlopt(options_.algorithm);
  opt_ = std::make_unique<nlopt::opt>(algorithm, static_cast<unsigned>(dim));
  opt_->set_min_objective(&NloptBackend::costThunk, this);
  tol_.assign(static_cast<size_t>(m), kConstraintTol);
  c_.assign(static_cast<size_t>(m), 0.0);
  if (m > 0) opt_->add_inequality_mconstraint(&NloptBackend::constraintThunk, this, tol_);
  opt_->set_xtol_rel(options_.xtol_rel);
  opt_->set_ftol_rel(options_.ftol_rel);
  opt_->set_maxeval(options_.max_evaluations);
  if (options_.max_solve_time_s > 0.0) opt_->set_maxtime(options_.max_solve_time_s);
  if (algorithm == nlopt::AUGLAG) {
    nlopt::opt inner(nlopt::LD_SLSQP, static_cast<unsigned>(dim));
    inner.set_xtol_rel(options_.xtol_rel);
    inner.set_ftol_rel(options_.ftol_rel);
    inner.set_maxeval(options_.max_evaluations);
    opt_->set_local_optimizer(inner);
  }
  x_.assign(static_cast<size_t>(dim), 0.0);
  lb_.assign(static_cast<size_t>(dim), 0.0);
  ub_.assign(static_cast<size_t>(dim), 0.0);
  dim_ = dim;
  m_ = m;
}

double NloptBackend::maxViolation(const Eigen::VectorXd& x) {
  if (m_ == 0) return 0.0;
  problem_->inequalities(x.data(), c_.data(), nullptr);
  double worst = 0.0;
  for (double c : c_) worst = std::isfinite(c) ? std::max(worst, c) : HUGE_VAL;
  return worst;
}

// Cost at the start point as NLopt got it (clamped to the box); only on the failure path.
double NloptBackend::startCost(const Eigen::VectorXd& start) {
  std::vector<double> s(static_cast<size_t>(dim_));
  for (int i = 0; i < dim_; ++i) {
    const auto k = static_cast<size_t>(i);
    s[k] = std::min(std::max(start(i), lb_[k]), ub_[k]);
  }
  ++evaluations_;
  return problem_->cost(s.data(), nullptr);
}

SolveSummary NloptBackend::run(Eigen::VectorXd& x) {
  SolveSummary s;
  double f = HUGE_VAL;
  try {
    switch (opt_->optimize(x_, f)) {
      case nlopt::MAXEVAL_REACHED:
        s.status = SolveStatus::kMaxEvaluations;
        break;
      case nlopt::MAXTIME_REACHED:
        s.status = SolveStatus::kTimeLimit;
        break;
      default:
        s.status = SolveStatus::kOk;
    }
  } catch (const nlopt::roundoff_limited&) {
    // NLopt keeps the best iterate; with a finite cost it is usually as good as converged.
    s.status = std::isfinite(f) ? SolveStatus::kOk : SolveStatus::kFailure;
    if (!std::isfinite(f)) s.message = "nlopt: roundoff limited with non-finite cost";
  } catch (const nlopt::forced_stop&) {
    s.status = non_finite_ ? SolveStatus::kInvalidProblem : SolveStatus::kFailure;
    s.message = non_finite_ ? "non-finite cost or gradient" : "nlopt: forced stop";
  } catch (const std::invalid_argument& e) {
    s.status = SolveStatus::kInvalidProblem;
    s.message = std::string("nlopt: invalid argument: ") + e.what();
  } catch (const std::bad_alloc& e) {
    s.status = SolveStatus::kFailure;
    s.message = std::string("nlopt: ") + e.what();
  } catch (const std::exception& e) {  // nlopt's std::runtime_error (generic failure)
    s.status = SolveStatus::kFailure;
    s.message = std::string("nlopt: ") + e.what();
    // LD_LBFGS reports a line search that cannot improve any more (near the optimum, after the
    // Gauss-Newton start) as a generic failure: with a finite cost no higher than the start's it
    // is the roundoff limit above.
    if (options_.algorithm == MpcAlgorithm::kLbfgs && std::isfinite(f) && f <= startCost(x)) {
      s.status = SolveStatus::kOk;
      s.message.clear();
    }
  }
  for (int i = 0; i < dim_; ++i) x(i) = x_[static_cast<size_t>(i)];
  s.cost = f;
  return s;
}

SolveSummary NloptBackend::minimize(NlpCallbacks& problem, Eigen::VectorXd& x,
                                    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  const auto start = std::chrono::steady_clock::now();
  SolveSummary s;
  problem_ = &problem;
  evaluations_ = 0;
  non_finite_ = false;
  try {
    if (problem.dimension() != dim_ || problem.numInequalities() != m_) {
      configure(problem.dimension(), problem.numInequalities());
    }
    for (int i = 0; i < dim_; ++i) {
      const auto k = static_cast<size_t>(i);
      lb_[k] = lower(i);
      ub_[k] = upper(i);
      // NLopt rejects a start point outside the box for some algorithms: clamp it.
      x_[k] = std::min(std::max(x(i), lower(i)), upper(i));
    }
    opt_->set_lower_bounds(lb_);
    opt_->set_upper_bounds(ub_);
    s = run(x);
    if (s.status == SolveStatus::kOk && maxViolation(x) > kInfeasibleTol) {
      s.status = SolveStatus::kInfeasible;
      s.message = "constraints violated at the returned point";
    }
  } catch (const std::exception& e) {  // configuration errors (bad dimensions, bad_alloc)
    s.status = SolveStatus::kFailure;
    s.message = std::string("nlopt setup: ") + e.what();
  }
  s.evaluations = evaluations_;
  s.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace

std::unique_ptr<SolverBackend> makeNloptBackend(const MpcOptions& options) {
  return std::make_unique<NloptBackend>(options);
}

}  // namespace agtrack
