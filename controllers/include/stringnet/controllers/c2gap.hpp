#pragma once
// The connectivity-constrained generalised assignment problem (C2GAP) [C20 §IV-B, eq (2)]:
// assign each defender (in Open-StringNet order) to a swarm so that swarm k gets exactly
// size_k defenders forming one contiguous run of the line, minimising
//   J = Σ_k Σ_{j assigned to k} ‖r_ac,k − r_dj‖.
// Three solvers behind one interface: `milp` (GLPK), `exact` (search over swarm orders),
// `hierarchical` (C20 Algorithm 1, leaves solved with `exact`, then by default a local search of
// ours over the resulting swarm order; HierarchicalOptions::refine = false is the paper's as is).
#include <memory>
#include <string>
#include <vector>

#include "stringnet/controllers/solver_status.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

struct AssignmentProblem {
  std::vector<Vec2> defenders;  // positions, in Open-StringNet order
  struct Swarm {
    Vec2 center;   // r_ac,k
    int size = 0;  // R_d(|A_k|): defenders it must get
  };
  std::vector<Swarm> swarms;  // sizes sum to defenders.size()
};

struct AssignmentResult {
  std::vector<int> swarm_of_defender;  // per defender (line order), the swarm index
  double cost = 0.0;                   // J
  double solve_ms = 0.0;               // wall time of the solve [ms]
};

class AssignmentSolver {
 public:
  virtual ~AssignmentSolver() = default;
  struct Outcome {
    SolveStatus status = SolveStatus::error;
    AssignmentResult result;
    std::string message;  // why, when not optimal
  };
  virtual const char* name() const = 0;
  virtual Outcome solve(const AssignmentProblem& problem, Budget budget) = 0;
};

/// Makes a solver by kind; `leaf_swarms` is N̲_ac for the hierarchical one (which is the refined
/// variant: HierarchicalOptions{} with that leaf_swarms).
std::unique_ptr<AssignmentSolver> make_assignment_solver(AssignmentSolverKind kind,
                                                         int leaf_swarms = kDefaultLeafSwarms);

/// Options of the `hierarchical` solver.
struct HierarchicalOptions {
  /// N̲_ac: groups of at most this many swarms are leaves, solved optimally (C20 Algorithm 1);
  /// below kMinLeafSwarms the solver takes kMinLeafSwarms.
  int leaf_swarms = kDefaultLeafSwarms;
  /// Not in the paper (ours): after Algorithm 1, improve its swarm order by a local search that
  /// only accepts moves lowering J: exact re-orderings of windows of `window_swarms` consecutive
  /// runs and moves of blocks of 1..`max_block` consecutive runs to any other place in the line
  /// (or-opt), repeated to a local optimum. false: the paper's Algorithm 1 exactly as it is (the
  /// solver is then named "hierarchical_paper").
  bool refine = true;
  int window_swarms = 8;  // W, 1..12 (a window costs 2^W·W steps; 1: no window moves)
  int max_block = 3;      // longest block an or-opt move carries, ≥ 1
};
/// The hierarchical solver with explicit options ("hierarchical", or "hierarchical_paper" when
/// refine is false).
std::unique_ptr<AssignmentSolver> make_hierarchical_assignment_solver(
    const HierarchicalOptions& options);

/// The cost J of an assignment (swarm per defender); checks nothing.
double assignment_cost(const AssignmentProblem& problem, const std::vector<int>& swarm_of_defender);
/// True when every swarm gets exactly its size in one contiguous run and every defender one swarm.
bool is_feasible(const AssignmentProblem& problem, const std::vector<int>& swarm_of_defender);

/// "" when the problem is well-formed, else what is wrong (a swarm of size ≤ 0, sizes that do not
/// sum to the number of defenders, a non-finite position). Every solver returns status `error`
/// with this message on a malformed problem.
std::string check_problem(const AssignmentProblem& problem);
/// The assignment that lays the swarms' runs along the line in `order` (a permutation of the
/// swarm indices, leftmost first): a feasible assignment is exactly such an ordering.
std::vector<int> assignment_of_order(const AssignmentProblem& problem,
                                     const std::vector<int>& order);
/// The swarm order along the line of a feasible assignment (the inverse of assignment_of_order).
std::vector<int> order_of_assignment(const std::vector<int>& swarm_of_defender);

}  // namespace stringnet
