// C2GAP [C20 §IV-B, eq (2)]: problem checks, costs, feasibility, and the solver factory.
#include "stringnet/controllers/c2gap.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <string>

#include "c2gap_solvers.hpp"

namespace stringnet {

std::unique_ptr<AssignmentSolver> make_assignment_solver(AssignmentSolverKind kind,
                                                         int leaf_swarms) {
  switch (kind) {
    case AssignmentSolverKind::exact: return c2gap::make_exact_solver();
    case AssignmentSolverKind::milp: return c2gap::make_milp_solver();
    case AssignmentSolverKind::hierarchical: {
      HierarchicalOptions options;
      options.leaf_swarms = leaf_swarms;
      return c2gap::make_hierarchical_solver(options);
    }
  }
  return nullptr;
}

std::unique_ptr<AssignmentSolver> make_hierarchical_assignment_solver(
    const HierarchicalOptions& options) {
  return c2gap::make_hierarchical_solver(options);
}

double assignment_cost(const AssignmentProblem& problem,
                       const std::vector<int>& swarm_of_defender) {
  // J = Σ_k Σ_j ‖r_ac,k − r_dj‖ δ_jk [C20 eq (2a)]
  assert(swarm_of_defender.size() == problem.defenders.size());
  double cost = 0.0;
  for (std::size_t j = 0; j < swarm_of_defender.size(); ++j)
    cost += distance(problem.swarms[static_cast<std::size_t>(swarm_of_defender[j])].center,
                     problem.defenders[j]);
  return cost;
}

bool is_feasible(const AssignmentProblem& problem, const std::vector<int>& swarm_of_defender) {
  // (2b) one swarm per defender, (2c) n_k defenders per swarm, (2d) contiguity: each swarm's
  // defenders form one run of the line.
  const std::size_t n = problem.defenders.size();
  const auto num_swarms = static_cast<int>(problem.swarms.size());
  if (swarm_of_defender.size() != n) return false;
  std::vector<bool> seen(problem.swarms.size(), false);
  for (std::size_t j = 0; j < n;) {
    const int k = swarm_of_defender[j];
    if (k < 0 || k >= num_swarms || seen[static_cast<std::size_t>(k)]) return false;
    seen[static_cast<std::size_t>(k)] = true;
    std::size_t end = j;
    while (end < n && swarm_of_defender[end] == k) ++end;
    if (static_cast<int>(end - j) != problem.swarms[static_cast<std::size_t>(k)].size) return false;
    j = end;
  }
  for (std::size_t k = 0; k < problem.swarms.size(); ++k)
    if (!seen[k] && problem.swarms[k].size != 0) return false;
  return true;
}

std::string check_problem(const AssignmentProblem& problem) {
  long long total = 0;
  for (std::size_t k = 0; k < problem.swarms.size(); ++k) {
    const auto& s = problem.swarms[k];
    if (s.size <= 0)
      return "swarm " + std::to_string(k) + " has size " + std::to_string(s.size) +
             " (each swarm needs at least one defender)";
    if (!is_finite(s.center)) return "swarm " + std::to_string(k) + " has a non-finite center";
    total += s.size;
  }
  for (std::size_t j = 0; j < problem.defenders.size(); ++j)
    if (!is_finite(problem.defenders[j]))
      return "defender " + std::to_string(j) + " has a non-finite position";
  if (total != static_cast<long long>(problem.defenders.size()))
    return "swarm sizes sum to " + std::to_string(total) + " but there are " +
           std::to_string(problem.defenders.size()) + " defenders";
  return "";
}

std::vector<int> assignment_of_order(const AssignmentProblem& problem,
                                     const std::vector<int>& order) {
  std::vector<int> swarm_of_defender;
  swarm_of_defender.reserve(problem.defenders.size());
  for (int k : order)
    swarm_of_defender.insert(
        swarm_of_defender.end(),
        static_cast<std::size_t>(problem.swarms[static_cast<std::size_t>(k)].size), k);
  return swarm_of_defender;
}

std::vector<int> order_of_assignment(const std::vector<int>& swarm_of_defender) {
  std::vector<int> order;
  for (std::size_t j = 0; j < swarm_of_defender.size(); ++j)
    if (j == 0 || swarm_of_defender[j] != swarm_of_defender[j - 1])
      order.push_back(swarm_of_defender[j]);
  return order;
}

namespace c2gap {

RunCosts::RunCosts(const AssignmentProblem& problem)
    : num_swarms_(static_cast<int>(problem.swarms.size())),
      num_defenders_(static_cast<int>(problem.defenders.size())),
      stride_(problem.defenders.size() + 1) {
  const auto k_count = static_cast<std::size_t>(num_swarms_);
  const auto n = static_cast<std::size_t>(num_defenders_);
  size_.resize(k_count);
  distance_.resize(k_count * n);
  run_.assign(k_count * stride_, 0.0);
  std::vector<double> prefix(stride_);
  for (std::size_t k = 0; k < k_count; ++k) {
    size_[k] = problem.swarms[k].size;
    prefix[0] = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      distance_[k * n + j] = stringnet::distance(problem.swarms[k].center, problem.defenders[j]);
      prefix[j + 1] = prefix[j] + distance_[k * n + j];
    }
    // C_k(s) summed directly for short runs (no cancellation); prefix differences otherwise.
    const auto nk = static_cast<std::size_t>(size_[k]);
    for (std::size_t s = 0; s + nk <= n; ++s) {
      double c = 0.0;
      if (nk <= 8) {
        for (std::size_t j = s; j < s + nk; ++j) c += distance_[k * n + j];
      } else {
        c = prefix[s + nk] - prefix[s];
      }
      run_[k * stride_ + s] = c;
    }
  }
}

double RunCosts::order_cost(const std::vector<int>& order) const {
  double cost = 0.0;
  int s = 0;
  for (int k : order) {
    cost += run(k, s);
    s += size_[static_cast<std::size_t>(k)];
  }
  return cost;
}

std::vector<int> angle_order(const AssignmentProblem& problem, const std::vector<int>& swarms,
                             int first_defender, int last_defender) {
  const Vec2 r_first = problem.defenders[static_cast<std::size_t>(first_defender)];
  const Vec2 r_last = problem.defenders[static_cast<std::size_t>(last_defender)];
  const Vec2 r_dc = 0.5 * (r_first + r_last);  // midpoint of the two end defenders
  const Vec2 u = r_last - r_dc;
  std::vector<std::pair<double, int>> keyed;
  keyed.reserve(swarms.size());
  for (int k : swarms) {
    const Vec2 w = problem.swarms[static_cast<std::size_t>(k)].center - r_dc;
    // ψ_k = ∠(r_ac,k − r_dc, r_d,last − r_dc) ∈ [0, π]
    keyed.emplace_back(std::atan2(std::abs(cross(u, w)), dot(u, w)), k);
  }
  // Descending ψ; ties by swarm index (deterministic).
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<int> order;
  order.reserve(keyed.size());
  for (const auto& kv : keyed) order.push_back(kv.second);
  return order;
}

}  // namespace c2gap
}  // namespace stringnet
