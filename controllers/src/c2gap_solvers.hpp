#pragma once
// Internal to the C2GAP solvers (controllers/src/c2gap*.cpp): factories and shared pieces.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stringnet/controllers/c2gap.hpp"

namespace stringnet::c2gap {

std::unique_ptr<AssignmentSolver> make_exact_solver();
std::unique_ptr<AssignmentSolver> make_milp_solver();
std::unique_ptr<AssignmentSolver> make_hierarchical_solver(const HierarchicalOptions& options);

using Clock = std::chrono::steady_clock;
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// The error outcome for a malformed problem (check_problem's reason), or nothing when the
/// problem is well formed: the first step of every solver's solve().
inline std::optional<AssignmentSolver::Outcome> reject_malformed(const AssignmentProblem& problem,
                                                                 Clock::time_point t0) {
  std::string why = check_problem(problem);
  if (why.empty()) return std::nullopt;
  AssignmentSolver::Outcome out;
  out.status = SolveStatus::error;
  out.message = std::move(why);
  out.result.solve_ms = ms_since(t0);
  return out;
}

/// Run costs C_k(s) = Σ_{j=s}^{s+n_k−1} ‖r_ac,k − r_dj‖: the cost J of swarm k taking the run of
/// n_k defenders that starts at line position s (C20 eq (2a) restricted to one run), tabulated for
/// every feasible start s ∈ [0, N − n_k] from prefix sums of the distances.
class RunCosts {
 public:
  explicit RunCosts(const AssignmentProblem& problem);
  int num_swarms() const { return num_swarms_; }
  int num_defenders() const { return num_defenders_; }
  int size(int k) const { return size_[k]; }
  double run(int k, int s) const { return run_[static_cast<std::size_t>(k) * stride_ + s]; }
  /// The distance ‖r_ac,k − r_dj‖.
  double distance(int k, int j) const {
    return distance_[static_cast<std::size_t>(k) * num_defenders_ + j];
  }
  /// The cost of laying the runs in `order` from line position 0.
  double order_cost(const std::vector<int>& order) const;

 private:
  int num_swarms_, num_defenders_;
  std::size_t stride_;
  std::vector<int> size_;
  std::vector<double> distance_;  // per swarm, ‖r_ac,k − r_dj‖, j = 0..N − 1
  std::vector<double> run_;       // per swarm, C_k(s), s = 0..N − n_k
};

/// The swarms `swarms` sorted by the angle ψ_k between r_ac,k − r_dc and r_d,last − r_dc,
/// descending (T23 Algorithm 2, splitClustersEqual), for the defenders [first, last] of the line;
/// r_dc is the midpoint of the two end defenders. ψ ∈ [0, π] (the unsigned angle), so the swarms
/// nearest the first defender's side come first whichever side of the line they are on.
std::vector<int> angle_order(const AssignmentProblem& problem, const std::vector<int>& swarms,
                             int first_defender, int last_defender);

}  // namespace stringnet::c2gap
