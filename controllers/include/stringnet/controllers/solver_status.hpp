#pragma once
// Typed status and budget shared by the Clusterer and AssignmentSolver interfaces (OMPL style).
namespace stringnet {

enum class SolveStatus { optimal, feasible, infeasible, time_limit, error };

inline const char* status_name(SolveStatus s) {
  switch (s) {
    case SolveStatus::optimal: return "optimal";
    case SolveStatus::feasible: return "feasible";
    case SolveStatus::infeasible: return "infeasible";
    case SolveStatus::time_limit: return "time_limit";
    case SolveStatus::error: return "error";
  }
  return "?";
}

/// A solve budget: wall-clock seconds the solver may use.
struct Budget {
  double seconds = 1.0;
};

}  // namespace stringnet
