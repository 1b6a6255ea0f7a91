// `exact`: the C2GAP optimum [C20 eq (2)] by a search over swarm orders.
//
// Why orders suffice: with run sizes n_k fixed and Σ n_k = N_d, constraints (2b)–(2d) say each
// swarm holds one contiguous run of exactly n_k defenders, and the runs tile the line; a tiling is
// fixed by the left-to-right order of its runs. So min J = min over orders π of
// Σ_i C_{π_i}(s_i), with s_i = Σ_{i'<i} n_{π_i'} and C_k(s) the run cost (RunCosts).
//
// Three exact methods, chosen by the instance:
//  * every n_k = 1: contiguity is void and (2) is the linear assignment problem, solved by the
//    Hungarian method (shortest augmenting paths with potentials, O(N³));
//  * few swarms: the dynamic programme over subsets S of swarms placed at the left,
//      dp[∅] = 0,  dp[S] = min_{k∈S} dp[S∖k] + C_k(start(S∖k)),  start(T) = Σ_{k∈T} n_k,
//    O(2^K·K) time and O(2^K) memory; dp[all] is the optimum because every order is a chain of
//    subsets and the cost of the remaining suffix depends on S only through start(S);
//  * more swarms: depth-first branch and bound over orders (the same subset lattice), with
//      - a Lagrangian lower bound (below), admissible for every node,
//      - dominance: a node reached with placed set S at cost g is pruned when S was reached before
//        at cost ≤ g (same start, same remaining subproblem, so no better completion),
//      - an incumbent from the angle order of T23 Algorithm 2 improved by exact window
//        re-orderings and insertion moves.
//    A node is pruned only when its bound is ≥ the incumbent (with a relative slack of 1e-9 in
//    favour of exploring), so the search ends with a proven optimum, or at the budget with the best
//    incumbent (status feasible).
//
// The Lagrangian bound is the time-indexed relaxation of single-machine scheduling: let x_ks = 1
// when swarm k's run starts at s; the runs must cover each line position t exactly once. Pricing
// the cover constraints with multipliers λ_t gives, for the subproblem "swarms R tile [s0, N)",
//   LB(R, s0) = Σ_{t≥s0} λ_t + Σ_{k∈R} min_{s0 ≤ s ≤ N−n_k} [C_k(s) − Σ_{t=s}^{s+n_k−1} λ_t],
// a lower bound for any λ: on any tiling the Σ λ terms cancel and each bracket is ≤ its own run's.
// λ is set once at the root by subgradient ascent on LB(all, 0). The bound is also consistent
// (LB(R, s0) ≤ C_k(s0) + LB(R∖k, s0 + n_k)), which is why ordering children by their bound works.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

#include "c2gap_solvers.hpp"
#include "stringnet/controllers/linear_assignment.hpp"
#include "stringnet/model/names.hpp"

namespace stringnet::c2gap {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Swarm counts solved by the subset DP (2^14·14 ≈ 2·10⁵ steps, ≈ 0.15 ms); above, branch and
/// bound, which is faster there on the instances of tests/bench/assign_bench.cpp.
constexpr int kDpMaxSwarms = 14;

/// Best-known order and its cost.
struct Incumbent {
  std::vector<int> order;
  double cost = kInf;
};

class Deadline {
 public:
  Deadline(Clock::time_point t0, double seconds) : t0_(t0), seconds_(seconds) {}
  /// True once the budget is spent (reads the clock every 256th call: for cheap steps).
  bool expired() {
    if (expired_) return true;
    if ((++calls_ & 255u) != 0) return false;
    return expired_now();
  }
  /// True once the budget is spent (reads the clock: for expensive steps).
  bool expired_now() {
    expired_ = expired_ || std::chrono::duration<double>(Clock::now() - t0_).count() > seconds_;
    return expired_;
  }

 private:
  Clock::time_point t0_;
  double seconds_;
  std::uint32_t calls_ = 0;
  bool expired_ = false;
};

// ---- every n_k = 1: the Hungarian method --------------------------------------------------------

/// Min-cost perfect matching of defenders to swarms of one (linear_assignment.hpp's Hungarian
/// method, O(N³)): with every run of size 1 a feasible assignment is any perfect matching.
/// Fills the swarm per defender; false when the deadline hit first.
bool hungarian(const RunCosts& costs, Deadline& deadline, std::vector<int>& swarm_of_defender) {
  if (deadline.expired_now()) return false;
  const int n = costs.num_defenders();
  std::vector<std::vector<double>> cost(static_cast<std::size_t>(n), std::vector<double>(n));
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) cost[j][k] = costs.distance(k, j);
  swarm_of_defender = stringnet::hungarian(cost);
  return true;
}

// ---- few swarms: the subset DP
// -------------------------------------------------------------------

/// Optimal order of `swarms` laid from line position `s0` (the window re-ordering of the local
/// search uses it with s0 > 0; the solver with all swarms and s0 = 0). False when the deadline hit.
bool subset_dp(const RunCosts& costs, const std::vector<int>& swarms, int s0, Deadline& deadline,
               std::vector<int>& order) {
  const auto k_count = static_cast<int>(swarms.size());
  const std::size_t full = (std::size_t{1} << k_count) - 1;
  std::vector<double> dp(full + 1, kInf);
  std::vector<int> start(full + 1, s0);
  std::vector<std::uint8_t> last(full + 1, 0);
  dp[0] = 0.0;
  for (std::size_t set = 1; set <= full; ++set) {
    if ((set & 0xfff) == 0 && deadline.expired_now()) return false;
    const int low = std::countr_zero(set);
    start[set] = start[set & (set - 1)] + costs.size(swarms[static_cast<std::size_t>(low)]);
    double best = kInf;
    int arg = 0;
    for (std::size_t rest = set; rest != 0; rest &= rest - 1) {
      const int i = std::countr_zero(rest);
      const std::size_t prev = set ^ (std::size_t{1} << i);
      const double c = dp[prev] + costs.run(swarms[static_cast<std::size_t>(i)], start[prev]);
      if (c < best) {
        best = c;
        arg = i;
      }
    }
    dp[set] = best;
    last[set] = static_cast<std::uint8_t>(arg);
  }
  order.assign(swarms.size(), 0);
  std::size_t set = full;
  for (int pos = k_count - 1; pos >= 0; --pos) {
    const int i = last[set];
    order[static_cast<std::size_t>(pos)] = swarms[static_cast<std::size_t>(i)];
    set ^= std::size_t{1} << i;
  }
  return true;
}

// ---- incumbent: angle order + local search
// -------------------------------------------------------

/// Improves `inc` until no exact re-ordering of a window of w consecutive runs and no move of one
/// run to another place lowers the cost.
void local_search(const RunCosts& costs, Incumbent& inc, Deadline& deadline) {
  const auto k_count = static_cast<int>(inc.order.size());
  const int w = std::min(k_count, 7);
  std::vector<int> window, better, trial;
  bool improved = true;
  while (improved && !deadline.expired()) {
    improved = false;
    // Window re-ordering: positions [a, a + w) re-ordered optimally from their common start.
    int s = 0;
    for (int a = 0; a + w <= k_count; ++a) {
      window.assign(inc.order.begin() + a, inc.order.begin() + a + w);
      double before = 0.0;
      int t = s;
      for (int k : window) {
        before += costs.run(k, t);
        t += costs.size(k);
      }
      if (!subset_dp(costs, window, s, deadline, better)) return;
      double after = 0.0;
      t = s;
      for (int k : better) {
        after += costs.run(k, t);
        t += costs.size(k);
      }
      if (after < before - 1e-12 * (1.0 + before)) {
        std::copy(better.begin(), better.end(), inc.order.begin() + a);
        inc.cost = costs.order_cost(inc.order);
        improved = true;
      }
      s += costs.size(inc.order[static_cast<std::size_t>(a)]);
    }
    // Insertion: move the run at position a to position b.
    for (int a = 0; a < k_count; ++a) {
      for (int b = 0; b < k_count; ++b) {
        if (a == b) continue;
        trial = inc.order;
        const int k = trial[static_cast<std::size_t>(a)];
        trial.erase(trial.begin() + a);
        trial.insert(trial.begin() + b, k);
        const double c = costs.order_cost(trial);
        if (c < inc.cost - 1e-12 * (1.0 + inc.cost)) {
          inc.order = trial;
          inc.cost = c;
          improved = true;
        }
      }
    }
  }
}

// ---- more swarms: branch and bound
// ---------------------------------------------------------------

/// Lagrangian bound tables for one multiplier vector λ.
class LagrangianBound {
  static constexpr int kMaxIterations = 500;
  static constexpr int kPatience = 5;  // non-improving steps before the step is halved
  static constexpr int kWindow = 20;   // steps between progress checks

 public:
  LagrangianBound(const RunCosts& costs, double upper_bound) {
    const int n = costs.num_defenders();
    const int k_count = costs.num_swarms();
    // Start from λ_t = min_k ‖r_ac,k − r_dt‖ (each defender priced at its nearest swarm).
    std::vector<double> lambda(static_cast<std::size_t>(n), kInf);
    for (int k = 0; k < k_count; ++k)
      for (int t = 0; t < n; ++t) lambda[t] = std::min(lambda[t], costs.distance(k, t));
    std::vector<double> best_lambda = lambda;
    std::vector<double> subgrad(static_cast<std::size_t>(n));
    std::vector<double> lambda_prefix(static_cast<std::size_t>(n) + 1);
    double best = -kInf;
    double step_scale = 1.0;
    int since_best = 0;
    double window_start = -kInf;
    // Subgradient ascent on L(λ) = Σ_t λ_t + Σ_k min_s [C_k(s) − Λ_k(s)] (Polyak steps).
    for (int iter = 0; iter < kMaxIterations && step_scale > 1e-4; ++iter) {
      lambda_prefix[0] = 0.0;
      for (int t = 0; t < n; ++t) lambda_prefix[t + 1] = lambda_prefix[t] + lambda[t];
      double value = lambda_prefix[static_cast<std::size_t>(n)];
      std::fill(subgrad.begin(), subgrad.end(), 1.0);
      for (int k = 0; k < k_count; ++k) {
        const int nk = costs.size(k);
        double m = kInf;
        int arg = 0;
        for (int s = 0; s + nk <= n; ++s) {
          const double r = costs.run(k, s) - (lambda_prefix[s + nk] - lambda_prefix[s]);
          if (r < m) {
            m = r;
            arg = s;
          }
        }
        value += m;
        for (int t = arg; t < arg + nk; ++t) subgrad[t] -= 1.0;
      }
      if (iter == 0 || value > best + 1e-12 * (1.0 + std::abs(best))) {
        best = value;
        best_lambda = lambda;
        since_best = 0;
      } else if (++since_best >= kPatience) {
        step_scale *= 0.5;
        since_best = 0;
      }
      double norm2 = 0.0;
      for (double g : subgrad) norm2 += g * g;
      if (norm2 == 0.0) break;  // the relaxed runs tile the line: L(λ) is the optimum
      if (upper_bound - best <= 1e-5 * std::abs(upper_bound)) break;  // tight enough
      if (iter % kWindow == kWindow - 1) {  // diminishing returns: stop when the last window
        if (best - window_start < 0.02 * (upper_bound - best)) break;  // closed < 2% of the gap
        window_start = best;
      }
      const double gap = std::max(upper_bound - value, 1e-9 * (1.0 + std::abs(upper_bound)));
      const double step = step_scale * gap / norm2;
      for (int t = 0; t < n; ++t) lambda[t] += step * subgrad[t];
    }
    root_bound_ = best;
    // Node tables for λ*: suffix minima of the reduced run costs, and the tail sums of λ.
    stride_ = static_cast<std::size_t>(n) + 1;
    suffix_min_.assign(static_cast<std::size_t>(k_count) * stride_, kInf);
    tail_.assign(stride_, 0.0);
    lambda_prefix[0] = 0.0;
    for (int t = 0; t < n; ++t) lambda_prefix[t + 1] = lambda_prefix[t] + best_lambda[t];
    for (int t = n - 1; t >= 0; --t) tail_[t] = tail_[t + 1] + best_lambda[t];
    for (int k = 0; k < k_count; ++k) {
      const int nk = costs.size(k);
      double m = kInf;
      for (int s = n - nk; s >= 0; --s) {
        m = std::min(m, costs.run(k, s) - (lambda_prefix[s + nk] - lambda_prefix[s]));
        suffix_min_[static_cast<std::size_t>(k) * stride_ + s] = m;
      }
    }
  }
  double root_bound() const { return root_bound_; }
  /// LB(R, s0) for the remaining swarms `rest[0..count)` from line position s0.
  double bound(const int* rest, int count, int s0) const {
    double lb = tail_[static_cast<std::size_t>(s0)];
    for (int i = 0; i < count; ++i)
      lb += suffix_min_[static_cast<std::size_t>(rest[i]) * stride_ + static_cast<std::size_t>(s0)];
    return lb;
  }

 private:
  std::size_t stride_ = 0;
  std::vector<double> suffix_min_;  // per swarm, min_{s ≥ s0} reduced C_k(s)
  std::vector<double> tail_;        // Σ_{t ≥ s0} λ_t
  double root_bound_ = -kInf;
};

/// Open-addressing map from a placed set (bit mask) to the least cost g it was reached with.
/// Grows from 2^10 slots up to 2^22 (64 MiB); when full it stops recording new sets, which only
/// weakens the pruning.
class DominanceTable {
 public:
  DominanceTable() { resize(10); }
  /// True when `set` was reached before at cost ≤ g; otherwise records g and returns false.
  bool dominated(std::uint64_t set, double g) {
    std::size_t h = slot(set);
    while (true) {
      if (keys_[h] == set) {
        if (g_[h] <= g) return true;
        g_[h] = g;
        return false;
      }
      if (keys_[h] == kEmpty) break;
      h = (h + 1) & mask_;
    }
    if (2 * (used_ + 1) > mask_ + 1) {
      if (log2_ >= kMaxLog2) return false;
      grow();
      h = slot(set);
      while (keys_[h] != kEmpty) h = (h + 1) & mask_;
    }
    keys_[h] = set;
    g_[h] = g;
    ++used_;
    return false;
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr int kMaxLog2 = 22;
  std::size_t slot(std::uint64_t set) const {
    return static_cast<std::size_t>((set * 0x9E3779B97F4A7C15ull) >> (64 - log2_));
  }
  void resize(int log2) {
    log2_ = log2;
    mask_ = (std::size_t{1} << log2) - 1;
    keys_.assign(mask_ + 1, kEmpty);
    g_.assign(mask_ + 1, 0.0);
  }
  void grow() {
    const std::vector<std::uint64_t> keys = std::move(keys_);
    const std::vector<double> g = std::move(g_);
    resize(log2_ + 1);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == kEmpty) continue;
      std::size_t h = slot(keys[i]);
      while (keys_[h] != kEmpty) h = (h + 1) & mask_;
      keys_[h] = keys[i];
      g_[h] = g[i];
    }
  }
  int log2_ = 0;
  std::size_t mask_ = 0;
  std::vector<std::uint64_t> keys_;
  std::vector<double> g_;
  std::size_t used_ = 0;
};

class BranchAndBound {
 public:
  BranchAndBound(const RunCosts& costs, const LagrangianBound& lb, Incumbent& inc,
                 Deadline& deadline)
      : costs_(costs), lb_(lb), inc_(inc), deadline_(deadline), k_(costs.num_swarms()) {
    rest_.resize(static_cast<std::size_t>(k_));
    std::iota(rest_.begin(), rest_.end(), 0);
    prefix_.reserve(static_cast<std::size_t>(k_));
    children_.resize(static_cast<std::size_t>(k_) * static_cast<std::size_t>(k_));
  }
  /// False when stopped by the deadline.
  bool run() {
    search(0, 0.0, 0, k_);
    return !stopped_;
  }
  std::uint64_t nodes() const { return nodes_; }

 private:
  struct Child {
    double f;  // g + C_k(s0) + LB(rest ∖ k, s0 + n_k)
    int i;     // index into rest_
  };
  double slack() const { return 1e-9 * (1.0 + std::abs(inc_.cost)); }

  // rest_[0..count) are the unplaced swarms; prefix_ the placed ones, in order.
  void search(std::uint64_t placed, double g, int s0, int count) {
    ++nodes_;
    if (deadline_.expired()) {
      stopped_ = true;
      return;
    }
    if (count == 0) {
      if (g < inc_.cost) {
        inc_.cost = g;
        inc_.order = prefix_;
      }
      return;
    }
    Child* children =
        &children_[static_cast<std::size_t>(k_ - count) * static_cast<std::size_t>(k_)];
    int num = 0;
    for (int i = 0; i < count; ++i) {
      const int k = rest_[static_cast<std::size_t>(i)];
      std::swap(rest_[static_cast<std::size_t>(i)], rest_[static_cast<std::size_t>(count - 1)]);
      const double f =
          g + costs_.run(k, s0) + lb_.bound(rest_.data(), count - 1, s0 + costs_.size(k));
      std::swap(rest_[static_cast<std::size_t>(i)], rest_[static_cast<std::size_t>(count - 1)]);
      if (f - slack() < inc_.cost) children[num++] = {f, i};
    }
    std::sort(children, children + num, [&](const Child& a, const Child& b) {
      return a.f != b.f
                 ? a.f < b.f
                 : rest_[static_cast<std::size_t>(a.i)] < rest_[static_cast<std::size_t>(b.i)];
    });
    for (int c = 0; c < num && !stopped_; ++c) {
      if (children[c].f - slack() >= inc_.cost) break;  // sorted: the rest cannot improve either
      const int i = children[c].i;
      const int k = rest_[static_cast<std::size_t>(i)];
      const double child_g = g + costs_.run(k, s0);
      const std::uint64_t child_set = k_ <= 64 ? placed | (std::uint64_t{1} << k) : 0;
      if (k_ <= 64 && table_.dominated(child_set, child_g)) continue;
      std::swap(rest_[static_cast<std::size_t>(i)], rest_[static_cast<std::size_t>(count - 1)]);
      prefix_.push_back(k);
      search(child_set, child_g, s0 + costs_.size(k), count - 1);
      prefix_.pop_back();
      std::swap(rest_[static_cast<std::size_t>(i)], rest_[static_cast<std::size_t>(count - 1)]);
    }
  }

  const RunCosts& costs_;
  const LagrangianBound& lb_;
  Incumbent& inc_;
  Deadline& deadline_;
  int k_;
  DominanceTable table_;
  std::vector<int> rest_, prefix_;
  std::vector<Child> children_;  // one block of K per depth
  std::uint64_t nodes_ = 0;
  bool stopped_ = false;
};

class ExactSolver final : public AssignmentSolver {
 public:
  const char* name() const override { return name_of(AssignmentSolverKind::exact); }

  Outcome solve(const AssignmentProblem& problem, Budget budget) override {
    const auto t0 = Clock::now();
    Outcome out;
    if (auto bad = reject_malformed(problem, t0)) return *bad;
    const auto k_count = static_cast<int>(problem.swarms.size());
    Deadline deadline(t0, budget.seconds);
    std::vector<int> order;
    bool optimal = true;
    if (k_count == 0) {
      // no swarms and no defenders: the empty assignment
    } else if (k_count == 1) {
      order = {0};
    } else {
      const RunCosts costs(problem);
      std::vector<int> all(static_cast<std::size_t>(k_count));
      std::iota(all.begin(), all.end(), 0);
      if (k_count == costs.num_defenders()) {
        if (!hungarian(costs, deadline, out.result.swarm_of_defender)) {
          optimal = false;
          out.result.swarm_of_defender.clear();
          order = angle_order(problem, all, 0, costs.num_defenders() - 1);
        }
      } else if (k_count <= kDpMaxSwarms) {
        if (!subset_dp(costs, all, 0, deadline, order)) {
          optimal = false;
          order = angle_order(problem, all, 0, costs.num_defenders() - 1);
        }
      } else {
        Incumbent inc;
        inc.order = angle_order(problem, all, 0, costs.num_defenders() - 1);
        inc.cost = costs.order_cost(inc.order);
        local_search(costs, inc, deadline);
        const LagrangianBound lb(costs, inc.cost);
        // The incumbent is optimal already when it meets the root bound.
        if (lb.root_bound() < inc.cost - 1e-9 * (1.0 + inc.cost)) {
          BranchAndBound bnb(costs, lb, inc, deadline);
          optimal = bnb.run();
        }
        order = inc.order;
      }
    }
    if (out.result.swarm_of_defender.empty())
      out.result.swarm_of_defender = assignment_of_order(problem, order);
    out.result.cost = assignment_cost(problem, out.result.swarm_of_defender);
    out.status = optimal ? SolveStatus::optimal : SolveStatus::feasible;
    if (!optimal) out.message = "time limit: best order found so far (not proven optimal)";
    out.result.solve_ms = ms_since(t0);
    return out;
  }
};

}  // namespace

std::unique_ptr<AssignmentSolver> make_exact_solver() { return std::make_unique<ExactSolver>(); }

}  // namespace stringnet::c2gap
