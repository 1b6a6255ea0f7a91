// `hierarchical`: the paper's Algorithm 1 (C20 §IV-C; in full, T23 Algorithm 2 without the
// unclustered attackers), then, unless HierarchicalOptions::refine is false, a local search of
// ours.
//
// Algorithm 1. While a group has more than N̲_ac swarms, splitClustersEqual halves it:
//   ψ_k = ∠(r_ac,k − r_dc, r_d,last − r_dc), r_dc the midpoint of the group's two end defenders;
//   the swarms sorted by ψ descending; the first ones, holding about half the group's attackers,
//   form the left group and get the group's first (their attacker count) defenders in line order,
//   the others the remaining defenders.
// Groups of at most N̲_ac swarms are solved optimally (`exact` instead of the paper's MIQCP: the
// same optimum). Every leaf tiles its own contiguous part of the line, so the result is feasible;
// it is optimal when no split was needed, otherwise a heuristic (status feasible).
//
// Refinement (ours, not the paper's). A split is final in Algorithm 1: a swarm sent to the wrong
// half (a far swarm whose angle ψ exceeds that of a nearer swarm further left) cannot be moved back
// by the leaves. A feasible assignment is a swarm order π (c2gap.hpp, assignment_of_order) with
// cost J(π) = Σ_i C_{π_i}(s_i), s_i = Σ_{i'<i} n_{π_i'} (C20 eq (2a) on the runs, RunCosts). From
// Algorithm 1's order, two neighbourhoods are searched to a local optimum, each move accepted only
// when it lowers J, so the result is never worse than Algorithm 1's and always feasible:
//  * window re-ordering: the runs at positions [a, a + W) re-ordered optimally from their common
//    start s_a by the subset DP  dp[S] = min_{k∈S} dp[S∖k] + C_k(s_a + Σ_{k'∈S∖k} n_k')  (2^W·W);
//  * block moves (or-opt): the runs at [a, a + L), L ≤ max_block, total size m, moved (as they are
//    or reversed) to just after position b > a + L − 1 or just before b < a. The runs passed over
//    shift by ∓m, so with the run-cost table the change is
//      ΔJ(b) = Σ_{i passed} [C_{π_i}(s_i ∓ m) − C_{π_i}(s_i)] + C_block(new start) − C_block(s_a),
//    accumulated while b walks away from a: O(L) per target, O(K²·L²) per sweep.
// The search stops at a local optimum of both, or at the budget; it costs O(K·2^W·W + K²·L²) per
// sweep. With K ≤ W one window is the whole order, so the result is the optimum. Measured: the
// optimum on all 570 C20 Fig. 2 instances, 0.3 ms for 300 defenders / 60 swarms
// (tests/bench/assign_bench.cpp, docs/benchmarks.md "Assignment").
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

#include "c2gap_solvers.hpp"
#include "stringnet/model/names.hpp"

namespace stringnet::c2gap {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Local search over a swarm order (the refinement above, ours).
class OrderSearch {
 public:
  OrderSearch(const RunCosts& costs, int window, int max_block, Clock::time_point t0,
              double seconds)
      : costs_(costs),
        window_(window),
        max_block_(std::max(1, max_block)),
        t0_(t0),
        seconds_(seconds) {}

  /// Improves `order` in place to a local optimum of both neighbourhoods, or until the budget is
  /// spent (then returns false).
  bool run(std::vector<int>& order) {
    order_ = std::move(order);
    k_ = static_cast<int>(order_.size());
    update_starts();
    double cost = costs_.order_cost(order_);
    const int w = std::min(window_, k_);
    bool improved = true;
    while (improved && !expired()) {
      improved = false;
      if (w >= 2) improved = windows(w, cost) || improved;
      improved = block_moves(cost) || improved;
    }
    order = std::move(order_);
    return !stopped_;
  }

 private:
  bool expired() {
    stopped_ = stopped_ || std::chrono::duration<double>(Clock::now() - t0_).count() > seconds_;
    return stopped_;
  }
  double tolerance(double cost) const { return 1e-10 * (1.0 + std::abs(cost)); }
  void update_starts() {
    start_.resize(static_cast<std::size_t>(k_) + 1);
    start_[0] = 0;
    for (int i = 0; i < k_; ++i)
      start_[i + 1] = start_[i] + costs_.size(order_[static_cast<std::size_t>(i)]);
  }
  int at(int i) const { return order_[static_cast<std::size_t>(i)]; }
  int s(int i) const { return start_[static_cast<std::size_t>(i)]; }

  /// One sweep of exact window re-orderings; true when J dropped.
  bool windows(int w, double& cost) {
    bool improved = false;
    const std::size_t full = (std::size_t{1} << w) - 1;
    dp_.resize(full + 1);
    dp_start_.resize(full + 1);
    last_.resize(full + 1);
    for (int a = 0; a + w <= k_; ++a) {
      if (expired()) break;
      const int s0 = s(a);
      const int* win = &order_[static_cast<std::size_t>(a)];
      double before = 0.0;
      for (int i = 0; i < w; ++i) before += costs_.run(win[i], s(a + i));
      // dp[S]: least cost of the window swarms S laid from s0, in some order.
      dp_[0] = 0.0;
      dp_start_[0] = s0;
      for (std::size_t set = 1; set <= full; ++set) {
        const int low = std::countr_zero(set);
        dp_start_[set] = dp_start_[set & (set - 1)] + costs_.size(win[low]);
        double best = kInf;
        int arg = 0;
        for (std::size_t rest = set; rest != 0; rest &= rest - 1) {
          const int i = std::countr_zero(rest);
          const std::size_t prev = set ^ (std::size_t{1} << i);
          const double c = dp_[prev] + costs_.run(win[i], dp_start_[prev]);
          if (c < best) {
            best = c;
            arg = i;
          }
        }
        dp_[set] = best;
        last_[set] = static_cast<std::uint8_t>(arg);
      }
      if (dp_[full] < before - tolerance(cost)) {
        std::vector<int> better(static_cast<std::size_t>(w));
        std::size_t set = full;
        for (int pos = w - 1; pos >= 0; --pos) {
          const int i = last_[set];
          better[static_cast<std::size_t>(pos)] = win[i];
          set ^= std::size_t{1} << i;
        }
        std::copy(better.begin(), better.end(), order_.begin() + a);
        update_starts();
        cost += dp_[full] - before;
        improved = true;
      }
    }
    return improved;
  }

  /// Cost of the block order_[a, a + len) laid from line position t, forwards or reversed.
  double block_cost(int a, int len, int t, bool reversed) const {
    double c = 0.0;
    for (int j = 0; j < len; ++j) {
      const int k = at(reversed ? a + len - 1 - j : a + j);
      c += costs_.run(k, t);
      t += costs_.size(k);
    }
    return c;
  }

  /// One sweep of or-opt block moves (best target per block); true when J dropped.
  bool block_moves(double& cost) {
    bool improved = false;
    for (int len = 1; len <= std::min(max_block_, k_ - 1); ++len) {
      for (int a = 0; a + len <= k_; ++a) {
        if (expired()) return improved;
        const int m = s(a + len) - s(a);
        const double old_block = block_cost(a, len, s(a), false);
        double best = -tolerance(cost);
        int best_b = -1;
        bool best_reversed = false;
        auto consider = [&](double passed, int t, int b) {
          for (bool reversed : {false, true}) {
            if (reversed && len == 1) continue;
            const double delta = passed + block_cost(a, len, t, reversed) - old_block;
            if (delta < best) {
              best = delta;
              best_b = b;
              best_reversed = reversed;
            }
          }
        };
        // In place but reversed.
        if (len > 1) consider(0.0, s(a), a);
        // To the right: after position b, the runs a + len..b shift left by m.
        double passed = 0.0;
        for (int b = a + len; b < k_; ++b) {
          passed += costs_.run(at(b), s(b) - m) - costs_.run(at(b), s(b));
          consider(passed, s(b + 1) - m, b);
        }
        // To the left: before position b, the runs b..a − 1 shift right by m.
        passed = 0.0;
        for (int b = a - 1; b >= 0; --b) {
          passed += costs_.run(at(b), s(b) + m) - costs_.run(at(b), s(b));
          consider(passed, s(b), b);
        }
        if (best_b < 0) continue;
        std::vector<int> block(order_.begin() + a, order_.begin() + a + len);
        if (best_reversed) std::reverse(block.begin(), block.end());
        order_.erase(order_.begin() + a, order_.begin() + a + len);
        // Insertion index in the shortened order: after b (right: b − len + 1), before b (left).
        const int insert_at = best_b > a ? best_b - len + 1 : best_b == a ? a : best_b;
        order_.insert(order_.begin() + insert_at, block.begin(), block.end());
        update_starts();
        cost += best;
        improved = true;
      }
    }
    return improved;
  }

  const RunCosts& costs_;
  int window_, max_block_;
  Clock::time_point t0_;
  double seconds_;
  bool stopped_ = false;
  int k_ = 0;
  std::vector<int> order_, start_;
  std::vector<double> dp_;
  std::vector<int> dp_start_;
  std::vector<std::uint8_t> last_;
};

class HierarchicalSolver final : public AssignmentSolver {
 public:
  explicit HierarchicalSolver(const HierarchicalOptions& options)
      : options_(options), leaf_solver_(make_exact_solver()) {
    options_.leaf_swarms = std::max(kMinLeafSwarms, options_.leaf_swarms);
    options_.window_swarms = std::clamp(options_.window_swarms, 1, 12);
    options_.max_block = std::max(1, options_.max_block);
  }
  const char* name() const override {
    return options_.refine ? name_of(AssignmentSolverKind::hierarchical) : "hierarchical_paper";
  }

  Outcome solve(const AssignmentProblem& problem, Budget budget) override {
    const auto t0 = Clock::now();
    Outcome out;
    if (auto bad = reject_malformed(problem, t0)) return *bad;
    t0_ = t0;
    budget_ = budget;
    status_ = SolveStatus::optimal;
    message_.clear();
    out.result.swarm_of_defender.assign(problem.defenders.size(), 0);
    std::vector<int> all(problem.swarms.size());
    std::iota(all.begin(), all.end(), 0);
    if (!all.empty()) assign(problem, all, 0, out.result.swarm_of_defender);
    out.result.cost = assignment_cost(problem, out.result.swarm_of_defender);
    if (options_.refine && status_ == SolveStatus::feasible &&
        is_feasible(problem, out.result.swarm_of_defender))
      refine(problem, out.result);
    out.status = status_;
    out.message = message_;
    out.result.solve_ms = ms_since(t0);
    return out;
  }

 private:
  /// assignHierarchical(A, D): the swarms `swarms` take the defenders [first, first + Σ n_k).
  void assign(const AssignmentProblem& problem, const std::vector<int>& swarms, int first,
              std::vector<int>& swarm_of_defender) {
    int count = 0;
    for (int k : swarms) count += problem.swarms[static_cast<std::size_t>(k)].size;
    if (static_cast<int>(swarms.size()) <= options_.leaf_swarms) {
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
    if (status_ == SolveStatus::optimal) {
      status_ = SolveStatus::feasible;
      message_ = "hierarchical heuristic (not proven optimal)";
    }
    const std::vector<int> left(sorted.begin(),
                                sorted.begin() + static_cast<std::ptrdiff_t>(split));
    const std::vector<int> right(sorted.begin() + static_cast<std::ptrdiff_t>(split), sorted.end());
    assign(problem, left, first, swarm_of_defender);
    assign(problem, right, first + left_count, swarm_of_defender);
  }

  /// assignMIQCP on a leaf: the exact optimum of the sub-problem, mapped back.
  void solve_leaf(const AssignmentProblem& problem, const std::vector<int>& swarms, int first,
                  int count, std::vector<int>& swarm_of_defender) {
    AssignmentProblem sub;
    sub.defenders.assign(problem.defenders.begin() + first,
                         problem.defenders.begin() + first + count);
    for (int k : swarms) sub.swarms.push_back(problem.swarms[static_cast<std::size_t>(k)]);
    const Outcome leaf = leaf_solver_->solve(sub, Budget{remaining_s()});
    if (leaf.status != SolveStatus::optimal) {
      status_ = leaf.status == SolveStatus::error ? SolveStatus::error : SolveStatus::feasible;
      message_ = "leaf: " + leaf.message;
    }
    if (static_cast<int>(leaf.result.swarm_of_defender.size()) != count) return;
    for (std::size_t j = 0; j < leaf.result.swarm_of_defender.size(); ++j)
      swarm_of_defender[static_cast<std::size_t>(first) + j] =
          swarms[static_cast<std::size_t>(leaf.result.swarm_of_defender[j])];
  }

  /// The local search (ours) from Algorithm 1's order; keeps the better of the two by J.
  void refine(const AssignmentProblem& problem, AssignmentResult& result) {
    const RunCosts costs(problem);
    std::vector<int> order = order_of_assignment(result.swarm_of_defender);
    OrderSearch search(costs, options_.window_swarms, options_.max_block, t0_, budget_.seconds);
    const bool converged = search.run(order);
    std::vector<int> refined = assignment_of_order(problem, order);
    const double cost = assignment_cost(problem, refined);
    if (cost < result.cost) {
      result.swarm_of_defender = std::move(refined);
      result.cost = cost;
    }
    if (converged && static_cast<int>(order.size()) <= options_.window_swarms) {
      // One window held every swarm: its subset DP is the exact optimum of (2).
      status_ = SolveStatus::optimal;
      message_.clear();
    } else {
      message_ += converged ? ", refined by local search" : ", local search stopped at the budget";
    }
  }

  double remaining_s() const { return std::max(0.0, budget_.seconds - ms_since(t0_) / 1000.0); }

  HierarchicalOptions options_;
  std::unique_ptr<AssignmentSolver> leaf_solver_;
  Clock::time_point t0_;
  Budget budget_;
  SolveStatus status_ = SolveStatus::optimal;
  std::string message_;
};

}  // namespace

std::unique_ptr<AssignmentSolver> make_hierarchical_solver(const HierarchicalOptions& options) {
  return std::make_unique<HierarchicalSolver>(options);
}

}  // namespace stringnet::c2gap
