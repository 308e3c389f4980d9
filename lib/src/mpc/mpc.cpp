#include "agtrack/mpc/mpc.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <string>

#include "agtrack/mpc/problem.hpp"
#include "finite_difference.hpp"
#include "preconditioned.hpp"

namespace agtrack {
namespace {

// Tolerance for accepting a returned iterate as inside its bounds and constraints (rungs 0-2).
constexpr double kAcceptTol = 1e-6;

}  // namespace

struct ModelPredictiveController::Impl {
  Impl(const MpcOptions& o, double T, std::unique_ptr<SolverBackend> b)
      : options(o.resolved()), period(T), backend(std::move(b)), problem(options, T) {
    if (!backend) backend = makeNloptBackend(options);
    NlpCallbacks* base = &problem;
    if (options.precondition && options.formulation == MpcFormulation::kReduced &&
        options.algorithm != MpcAlgorithm::kLbfgs) {
      pre = std::make_unique<PreconditionedNlp>(problem, options);
      base = pre.get();
    }
    analytic = base;
    callbacks = base;
    if (options.gradient == MpcGradient::kFiniteDifference) {
      fd = std::make_unique<FiniteDifferenceNlp>(*base);
      callbacks = fd.get();
    }
    const int n = options.horizon;
    if (pre) {
      lower.setConstant(pre->dimension(), -HUGE_VAL);
      upper.setConstant(pre->dimension(), HUGE_VAL);
    } else {
      problem.bounds(lower, upper);
    }
    x.setZero(base->dimension());
    cons.setZero(base->numInequalities());
    plan.setZero(2, n);
    start.setZero(2, n);
    candidate.setZero(2, n);
    step.setZero(2, n);
    trial.setZero(2, n);
    gradient.setZero(2, n);
    trial_gradient.setZero(2, n);
    sides.setZero(2, n);
    next_sides.setZero(2, n);
    held.setZero(2, n);
    gauss_newton = options.gauss_newton_iterations > 0 && options.model == MpcModel::kUnicycle &&
                   options.formulation == MpcFormulation::kReduced && !options.state_bounds;
    shift = T / options.predictionPeriod(T);
  }

  void coldStart();
  void refineStart(MpcResult& r);
  void clampToBounds(Eigen::Matrix2Xd& U) const;
  void shiftedPlan(Eigen::Matrix2Xd& out) const;
  SolveSummary attempt(MpcResult& r);
  int classify(const SolveSummary& s);
  Twist2 safeStop(const Twist2& u_prev) const;

  MpcOptions options;
  double period;
  std::unique_ptr<SolverBackend> backend;
  MpcProblem problem;
  std::unique_ptr<PreconditionedNlp> pre;   // null unless options.precondition applies
  std::unique_ptr<FiniteDifferenceNlp> fd;  // null unless kFiniteDifference
  NlpCallbacks* analytic = nullptr;         // the problem the solver sees, exact derivatives
  NlpCallbacks* callbacks = nullptr;        // what the backend is given (analytic or fd)
  Eigen::VectorXd x, lower, upper, cons;
  Eigen::Matrix2Xd plan, start, candidate, step, trial, gradient, trial_gradient;
  MpcProblem::ActiveSet sides, next_sides, held;  // refineStart's active sets
  double shift = 1.0;  // plan shift per control step, in prediction steps (T / dt_pred)
  bool has_plan = false;
  int plan_age = 0;           // consecutive steps served from an old plan (rung 3)
  bool gauss_newton = false;  // refineStart applies
};

// Feed-forward (v_r, w_r), rate limited from u_m(k-1) by the hard du bounds and clamped to the
// input bounds: a start without slack, close to the optimum even when a jump is demanded (the
// eliminated slack is only C1, and SLSQP converges slowly across its kink).
void ModelPredictiveController::Impl::coldStart() {
  Twist2 u = problem.previousInput();
  for (int j = 0; j < options.horizon; ++j) {
    const Twist2 lo = problem.inputLower(j), hi = problem.inputUpper(j);
    const Twist2 ff = problem.feedForward(j).cwiseMax(lo).cwiseMin(hi);
    u = ff.cwiseMax(u + options.du_min).cwiseMin(u + options.du_max);
    start.col(j) = u.cwiseMax(lo).cwiseMin(hi);
  }
}

void ModelPredictiveController::Impl::clampToBounds(Eigen::Matrix2Xd& U) const {
  for (int j = 0; j < options.horizon; ++j) {
    U.col(j) = U.col(j).cwiseMax(problem.inputLower(j)).cwiseMin(problem.inputUpper(j));
  }
}

// Gauss-Newton steps on the start plan, a projected Newton method on the input box: inputs at
// a bound whose gradient points outwards are held, the slack terms are modelled on the sides of
// the bounds the step ends on (a few Riccati passes until those sides repeat: the model is
// piecewise quadratic), and the step is projected onto the box. A step that does not decrease
// the exact cost is recomputed with Levenberg-Marquardt damping (ten times more each time), which
// turns it towards the gradient where the model is poor (large initial errors). NLopt then needs
// a few evaluations, also after a large error where a quasi-Newton method from a poor start
// needs hundreds.
void ModelPredictiveController::Impl::refineStart(MpcResult& r) {
  if (!gauss_newton) return;
  constexpr int kSidePasses = 4;
  constexpr int kDampingTries = 8;
  const int n = options.horizon;
  clampToBounds(start);
  double f = problem.cost(start.data(), gradient.data());
  ++r.summary.evaluations;
  double damping = 0.0;
  for (int it = 0; it < options.gauss_newton_iterations; ++it) {
    for (int j = 0; j < n; ++j) {
      const Twist2 lo = problem.inputLower(j), hi = problem.inputUpper(j);
      for (int c = 0; c < 2; ++c) {
        held(c, j) = (start(c, j) <= lo(c) && gradient(c, j) > 0.0) ||
                     (start(c, j) >= hi(c) && gradient(c, j) < 0.0);
      }
    }
    bool accepted = false;
    for (int attempt = 0; attempt < kDampingTries && !accepted; ++attempt) {
      problem.slackSides(start, sides);
      bool ok = false;
      for (int pass = 0; pass < kSidePasses; ++pass) {
        ok = problem.gaussNewtonStep(start, step, &sides, &held, damping);
        if (!ok) break;
        trial = start + step;
        problem.slackSides(trial, next_sides);
        if ((next_sides == sides).all()) break;
        sides.swap(next_sides);
      }
      if (!ok) return;
      clampToBounds(trial);  // trial = start + step from the last side pass
      const double ft = problem.cost(trial.data(), trial_gradient.data());
      ++r.summary.evaluations;
      accepted = std::isfinite(ft) && ft < f;
      if (!accepted) {
        damping = damping > 0.0 ? 10.0 * damping : 1e-2;
        continue;
      }
      const double decrease = f - ft;
      start.swap(trial);
      gradient.swap(trial_gradient);
      f = ft;
      damping *= 0.1;
      if (damping < 1e-6) damping = 0.0;
      if (decrease <= options.ftol_rel * std::abs(f)) return;
    }
    if (!accepted) return;
  }
}

// The previous plan advanced by one control period (linear interpolation when dt_pred > T).
void ModelPredictiveController::Impl::shiftedPlan(Eigen::Matrix2Xd& out) const {
  const int n = options.horizon;
  for (int j = 0; j < n; ++j) {
    const double p = std::min(j + shift, static_cast<double>(n - 1));
    const int i0 = static_cast<int>(std::floor(p));
    const int i1 = std::min(i0 + 1, n - 1);
    const double a = p - i0;
    out.col(j) = (1.0 - a) * plan.col(i0) + a * plan.col(i1);
  }
}

SolveSummary ModelPredictiveController::Impl::attempt(MpcResult& r) {
  if (pre) {
    pre->prepare(start, x.data());
  } else {
    problem.variablesFromInputs(start, x.data());
  }
  SolveSummary s;
  try {
    s = backend->minimize(*callbacks, x, lower, upper);
  } catch (const std::exception& e) {  // a backend must not throw, but one that does is contained
    s.status = SolveStatus::kFailure;
    s.message = std::string("backend threw: ") + e.what();
  } catch (...) {
    s.status = SolveStatus::kFailure;
    s.message = "backend threw a non-standard exception";
  }
  r.summary.evaluations += s.evaluations;
  r.summary.solve_time_s += s.solve_time_s;
  return s;
}

// 0 = converged and feasible, 1 = not converged but a usable iterate, -1 = rejected.
int ModelPredictiveController::Impl::classify(const SolveSummary& s) {
  const bool converged = s.status == SolveStatus::kOk;
  const bool budget =
      s.status == SolveStatus::kMaxEvaluations || s.status == SolveStatus::kTimeLimit;
  if ((!converged && !budget) || x.size() != lower.size() || !x.allFinite()) return -1;
  if (((x - upper).array() > kAcceptTol).any() || ((lower - x).array() > kAcceptTol).any()) {
    return -1;
  }
  if (cons.size() > 0) {
    analytic->inequalities(x.data(), cons.data(), nullptr);
    if (!cons.allFinite() || cons.maxCoeff() > kAcceptTol) return -1;
  }
  if (pre) {
    pre->inputs(x.data(), candidate);
    // The box is a constraint in z, met within kAcceptTol: make it exact.
    for (int j = 0; j < options.horizon; ++j) {
      candidate.col(j) =
          candidate.col(j).cwiseMax(problem.inputLower(j)).cwiseMin(problem.inputUpper(j));
    }
  } else {
    problem.inputsFromVariables(x.data(), candidate);
  }
  if (!candidate.allFinite()) return -1;
  return converged ? 0 : 1;
}

// Rung 4: brake towards zero within the increment bounds, scaled to one control period.
Twist2 ModelPredictiveController::Impl::safeStop(const Twist2& u_prev) const {
  Twist2 u = u_prev;
  for (int c = 0; c < 2; ++c) {
    if (u(c) > 0.0) u(c) = std::max(0.0, u(c) + options.du_min(c) * shift);
    if (u(c) < 0.0) u(c) = std::min(0.0, u(c) + options.du_max(c) * shift);
  }
  return u.cwiseMax(problem.inputLower(0)).cwiseMin(problem.inputUpper(0));
}

ModelPredictiveController::ModelPredictiveController(const MpcOptions& options,
                                                     double control_period_s,
                                                     std::unique_ptr<SolverBackend> backend)
    : impl_(std::make_unique<Impl>(options, control_period_s, std::move(backend))) {}

ModelPredictiveController::~ModelPredictiveController() = default;
ModelPredictiveController::ModelPredictiveController(ModelPredictiveController&&) noexcept =
    default;
ModelPredictiveController& ModelPredictiveController::operator=(
    ModelPredictiveController&&) noexcept = default;

const MpcOptions& ModelPredictiveController::options() const { return impl_->options; }
const Eigen::Matrix2Xd& ModelPredictiveController::plan() const { return impl_->plan; }

void ModelPredictiveController::reset() {
  impl_->has_plan = false;
  impl_->plan_age = 0;
}

MpcResult ModelPredictiveController::step(const MpcInput& in) {
  const auto started = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  m.problem.update(in.pose, in.reference, in.preview, in.u_prev, in.input_offset, in.drift,
                   in.velocity);
  if (!m.pre) m.problem.bounds(m.lower, m.upper);  // the input bounds move with the offset
  MpcResult r;
  const bool warm = m.options.warm_start && m.has_plan;
  if (warm) {
    m.shiftedPlan(m.start);
  } else {
    m.coldStart();
  }
  m.refineStart(r);
  SolveSummary s = m.attempt(r);
  int rung = m.classify(s);
  if (rung < 0 && warm) {
    m.coldStart();
    m.refineStart(r);
    s = m.attempt(r);
    rung = m.classify(s) >= 0 ? kRungColdStart : -1;
  }
  if (rung >= 0) {
    m.plan = m.candidate;
    m.has_plan = true;
    m.plan_age = 0;
    r.u_m = m.plan.col(0);
  } else if (m.has_plan && m.plan_age < m.options.horizon) {
    rung = kRungPreviousPlan;
    m.shiftedPlan(m.candidate);
    // The old plan met the old bounds; the input bounds move with a planned feed-forward.
    for (int j = 0; j < m.options.horizon; ++j) {
      m.candidate.col(j) =
          m.candidate.col(j).cwiseMax(m.problem.inputLower(j)).cwiseMin(m.problem.inputUpper(j));
    }
    m.plan = m.candidate;
    ++m.plan_age;
    r.u_m = m.plan.col(0);
  } else {
    rung = kRungSafeStop;
    m.has_plan = false;
    r.u_m = m.safeStop(in.u_prev);
  }
  r.summary.status = s.status;
  r.summary.message = std::move(s.message);
  r.summary.cost = s.cost;
  r.fallback_rung = rung;
  r.gamma = m.problem.relaxingFactor(r.u_m - in.u_prev);
  // The whole step (start plan, refinement, every attempt), not only the solver's share.
  r.summary.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace agtrack
