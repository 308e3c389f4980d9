#include "agtrack/mpc/solver.hpp"

namespace agtrack {

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOk:
      return "ok";
    case SolveStatus::kMaxEvaluations:
      return "max_evaluations";
    case SolveStatus::kTimeLimit:
      return "time_limit";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kFailure:
      return "failure";
    case SolveStatus::kInvalidProblem:
      return "invalid_problem";
  }
  return "unknown";
}

}  // namespace agtrack
