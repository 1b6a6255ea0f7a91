// `hierarchical`: the paper's Algorithm 1 (C20 §IV-C; in full, T23 Algorithm 2 without the
// unclustered attackers). While a group has more than N̲_ac swarms, splitClustersEqual halves it:
//   ψ_k = ∠(r_ac,k − r_dc, r_d,last − r_dc), r_dc the midpoint of the group's two end defenders;
//   the swarms sorted by ψ descending; the first ones, holding about half the group's attackers,
//   form the left group and get the group's first (their attacker count) defenders in line order,
//   the others the remaining defenders.
// Groups of at most N̲_ac swarms are solved optimally (`exact` instead of the paper's MIQCP: the
// same optimum). Every leaf tiles its own contiguous part of the line, so the result is feasible;
// it is optimal when no split was needed, otherwise a heuristic (status feasible).
#include <algorithm>
#include <numeric>
#include <string>

#include "c2gap_solvers.hpp"

namespace stringnet::c2gap {
namespace {

class HierarchicalSolver final : public AssignmentSolver {
 public:
  explicit HierarchicalSolver(int leaf_swarms)
      : leaf_swarms_(std::max(1, leaf_swarms)), leaf_solver_(make_exact_solver()) {}
  const char* name() const override { return "hierarchical"; }

  Outcome solve(const AssignmentProblem& problem, Budget budget) override {
    const auto t0 = Clock::now();
    Outcome out;
    if (std::string why = check_problem(problem); !why.empty()) {
      out.status = SolveStatus::error;
      out.message = why;
      out.result.solve_ms = ms_since(t0);
      return out;
    }
    t0_ = t0;
    budget_ = budget;
    status_ = SolveStatus::optimal;
    message_.clear();
    out.result.swarm_of_defender.assign(problem.defenders.size(), 0);
    std::vector<int> all(problem.swarms.size());
    std::iota(all.begin(), all.end(), 0);
    if (!all.empty()) assign(problem, all, 0, out.result.swarm_of_defender);
    out.status = status_;
    out.message = message_;
    out.result.cost = assignment_cost(problem, out.result.swarm_of_defender);
    out.result.solve_ms = ms_since(t0);
    return out;
  }

 private:
  /// assignHierarchical(A, D): the swarms `swarms` take the defenders [first, first + Σ n_k).
  void assign(const AssignmentProblem& problem, const std::vector<int>& swarms, int first,
              std::vector<int>& swarm_of_defender) {
    int count = 0;
    for (int k : swarms) count += problem.swarms[static_cast<std::size_t>(k)].size;
    if (static_cast<int>(swarms.size()) <= leaf_swarms_) {
      solve_leaf(problem, swarms, first, count, swarm_of_defender);
      return;
    }
    // splitClustersEqual: left = the first swarms in descending ψ holding about half the attackers
    // (the prefix whose count is closest to half; at least one swarm on each side).
    const std::vector<int> sorted = angle_order(problem, swarms, first, first + count - 1);
    std::size_t split = 1;
    int left_count = problem.swarms[static_cast<std::size_t>(sorted[0])].size;
    int running = left_count;
    for (std::size_t m = 2; m < sorted.size(); ++m) {
      running += problem.swarms[static_cast<std::size_t>(sorted[m - 1])].size;
      if (std::abs(2 * running - count) < std::abs(2 * left_count - count)) {
        split = m;
        left_count = running;
      }
    }
    status_ = SolveStatus::feasible;
    message_ = "hierarchical heuristic (not proven optimal)";
    const std::vector<int> left(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(split));
    const std::vector<int> right(sorted.begin() + static_cast<std::ptrdiff_t>(split), sorted.end());
    assign(problem, left, first, swarm_of_defender);
    assign(problem, right, first + left_count, swarm_of_defender);
  }

  /// assignMIQCP on a leaf: the exact optimum of the sub-problem, mapped back.
  void solve_leaf(const AssignmentProblem& problem, const std::vector<int>& swarms, int first,
                  int count, std::vector<int>& swarm_of_defender) {
    AssignmentProblem sub;
    sub.defenders.assign(problem.defenders.begin() + first, problem.defenders.begin() + first + count);
    for (int k : swarms) sub.swarms.push_back(problem.swarms[static_cast<std::size_t>(k)]);
    const double left_s = std::max(0.0, budget_.seconds - ms_since(t0_) / 1000.0);
    const Outcome leaf = leaf_solver_->solve(sub, Budget{left_s});
    if (leaf.status != SolveStatus::optimal) {
      status_ = leaf.status == SolveStatus::error ? SolveStatus::error : SolveStatus::feasible;
      message_ = "leaf: " + leaf.message;
    }
    if (static_cast<int>(leaf.result.swarm_of_defender.size()) != count) return;
    for (int j = 0; j < count; ++j)
      swarm_of_defender[static_cast<std::size_t>(first + j)] =
          swarms[static_cast<std::size_t>(leaf.result.swarm_of_defender[static_cast<std::size_t>(j)])];
  }

  int leaf_swarms_;
  std::unique_ptr<AssignmentSolver> leaf_solver_;
  Clock::time_point t0_;
  Budget budget_;
  SolveStatus status_ = SolveStatus::optimal;
  std::string message_;
};

}  // namespace

std::unique_ptr<AssignmentSolver> make_hierarchical_solver(int leaf_swarms) {
  return std::make_unique<HierarchicalSolver>(leaf_swarms);
}

}  // namespace stringnet::c2gap
