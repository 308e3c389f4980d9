#pragma once
// Solver interface of the MPC: a nonlinear program with box bounds and inequality constraints,
// solved by an exchangeable backend (NLopt by default; no NLopt types here).

#include <Eigen/Core>
#include <memory>
#include <string>

#include "agtrack/mpc/options.hpp"

namespace agtrack {

/// Outcome of one solve. The integer values are written to CSV logs (solver_status column) and
/// are stable: append new values, never renumber.
enum class SolveStatus : int {
  kOk = 0,              ///< converged (xtol/ftol/stopval), or roundoff-limited with a finite cost
  kMaxEvaluations = 1,  ///< max_evaluations reached; x is the best iterate
  kTimeLimit = 2,       ///< max_solve_time_s reached; x is the best iterate
  kInfeasible = 3,      ///< finished but the constraints are violated beyond tolerance at x
  kFailure = 4,         ///< the solver failed (generic failure, forced stop, exception)
  kInvalidProblem = 5,  ///< non-finite cost or gradient, or invalid arguments to the solver
};

/// Short stable name ("ok", "max_evaluations", ...) for logs.
const char* toString(SolveStatus status);

struct SolveSummary {
  SolveStatus status = SolveStatus::kOk;
  /// Empty on success (so a successful step does not allocate); says what went wrong otherwise.
  std::string message;
  int evaluations = 0;  ///< cost evaluations
  double cost = 0.0;
  double solve_time_s = 0.0;
};

/// The nonlinear program: minimise cost(x) s.t. lower <= x <= upper, inequalities(x) <= 0.
class NlpCallbacks {
 public:
  virtual ~NlpCallbacks() = default;
  virtual int dimension() const = 0;
  virtual int numInequalities() const = 0;
  /// Cost at x; fills grad (dimension()) when non-null.
  virtual double cost(const double* x, double* grad) = 0;
  /// c(x) <= 0 into c (numInequalities()); jac (row-major, numInequalities() x dimension(),
  /// jac[i * dimension() + j] = dc_i / dx_j) when non-null.
  virtual void inequalities(const double* x, double* c, double* jac) = 0;
};

/// A local NLP solver. One instance serves one problem size; it may keep state between calls.
class SolverBackend {
 public:
  virtual ~SolverBackend() = default;
  /// Minimises `problem` from x (in: start point, out: best iterate found). Must not throw for
  /// solver failures (report them in the summary); callers still guard against exceptions.
  virtual SolveSummary minimize(NlpCallbacks& problem, Eigen::VectorXd& x,
                                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) = 0;
};

/// NLopt backend for options.algorithm, xtol_rel, ftol_rel, max_evaluations, max_solve_time_s.
/// The nlopt::opt object is created on the first call and reused while the dimensions match.
std::unique_ptr<SolverBackend> makeNloptBackend(const MpcOptions& options);

}  // namespace agtrack
