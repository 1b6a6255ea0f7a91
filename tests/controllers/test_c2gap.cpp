// C2GAP solvers [C20 eq (2)]: one conformance suite for `exact`, `milp` and `hierarchical`
// (the AssignmentSolver interface of c2gap.hpp), checked against brute force over swarm orders and
// an independent subset DP written here; the paper's Algorithm 1 (`hierarchical_paper`) against an
// independent implementation of C20 §IV-C / T23 Algorithm 2 written here, and the refined
// `hierarchical` (Algorithm 1 + our local search) against both.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "assign_instances.hpp"
#include "stringnet/controllers/c2gap.hpp"

using namespace stringnet;

namespace {

constexpr AssignmentSolverKind kAllKinds[] = {
    AssignmentSolverKind::exact, AssignmentSolverKind::milp, AssignmentSolverKind::hierarchical};

/// The optimum over all K! orders of the runs (brute force, K ≤ 8).
double brute_force_optimum(const AssignmentProblem& p) {
  std::vector<int> order(p.swarms.size());
  std::iota(order.begin(), order.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    best = std::min(best, assignment_cost(p, assignment_of_order(p, order)));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

/// The optimum by the subset DP over placed swarms, from the distances directly (K ≤ 20).
double subset_dp_optimum(const AssignmentProblem& p) {
  const std::size_t k_count = p.swarms.size();
  const std::size_t full = (std::size_t{1} << k_count) - 1;
  std::vector<double> dp(full + 1, std::numeric_limits<double>::infinity());
  dp[0] = 0.0;
  for (std::size_t set = 0; set < full; ++set) {
    int start = 0;
    for (std::size_t k = 0; k < k_count; ++k)
      if (set >> k & 1) start += p.swarms[k].size;
    for (std::size_t k = 0; k < k_count; ++k) {
      if (set >> k & 1) continue;
      double c = 0.0;
      for (int j = start; j < start + p.swarms[k].size; ++j)
        c += distance(p.swarms[k].center, p.defenders[static_cast<std::size_t>(j)]);
      dp[set | std::size_t{1} << k] = std::min(dp[set | std::size_t{1} << k], dp[set] + c);
    }
  }
  return dp[full];
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(b)); }

/// C20 Algorithm 1 (T23 Algorithm 2, splitClustersEqual + assignHierarchical) written again from
/// T23 §III-C-2 (Chipade & Panagou, T-RO 2023): the cost of the swarms `swarms` on the defenders
/// [first, first + Σ n_k), leaves of ≤ leaf swarms solved by brute force over their orders.
double algorithm1_cost(const AssignmentProblem& p, std::vector<int> swarms, int first, int leaf) {
  int count = 0;
  for (int k : swarms) count += p.swarms[static_cast<std::size_t>(k)].size;
  if (static_cast<int>(swarms.size()) <= leaf) {
    std::sort(swarms.begin(), swarms.end());
    double best = std::numeric_limits<double>::infinity();
    do {
      double c = 0.0;
      int j = first;
      for (int k : swarms)
        for (int i = 0; i < p.swarms[static_cast<std::size_t>(k)].size; ++i, ++j)
          c += distance(p.swarms[static_cast<std::size_t>(k)].center,
                        p.defenders[static_cast<std::size_t>(j)]);
      best = std::min(best, c);
    } while (std::next_permutation(swarms.begin(), swarms.end()));
    return best;
  }
  // ψ_k = ∠(r_ac,k − r_dc, r_d,last − r_dc), r_dc the midpoint of the end defenders; descending.
  const Vec2 a = p.defenders[static_cast<std::size_t>(first)];
  const Vec2 b = p.defenders[static_cast<std::size_t>(first + count - 1)];
  const Vec2 mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
  auto psi = [&](int k) {
    const Vec2 c = p.swarms[static_cast<std::size_t>(k)].center;
    const double ux = b.x - mid.x, uy = b.y - mid.y, wx = c.x - mid.x, wy = c.y - mid.y;
    return std::acos(
        std::clamp((ux * wx + uy * wy) / (std::hypot(ux, uy) * std::hypot(wx, wy)), -1.0, 1.0));
  };
  std::stable_sort(swarms.begin(), swarms.end(), [&](int x, int y) { return psi(x) > psi(y); });
  // The left group: the prefix (≥ 1 swarm, ≤ all but one) whose attacker count is nearest half.
  std::size_t split = 1;
  int left = 0, best_left = 0, running = 0;
  for (std::size_t m = 1; m < swarms.size(); ++m) {
    running += p.swarms[static_cast<std::size_t>(swarms[m - 1])].size;
    if (m == 1 || std::abs(2 * running - count) < std::abs(2 * best_left - count)) {
      split = m;
      best_left = running;
    }
  }
  left = best_left;
  return algorithm1_cost(p, {swarms.begin(), swarms.begin() + static_cast<std::ptrdiff_t>(split)},
                         first, leaf) +
         algorithm1_cost(p, {swarms.begin() + static_cast<std::ptrdiff_t>(split), swarms.end()},
                         first + left, leaf);
}

std::unique_ptr<AssignmentSolver> paper_solver(int leaf) {
  HierarchicalOptions o;
  o.leaf_swarms = leaf;
  o.refine = false;
  return make_hierarchical_assignment_solver(o);
}

/// The invariants every solver's outcome must satisfy on a well-formed problem.
void check_outcome(const AssignmentProblem& p, const AssignmentSolver::Outcome& out) {
  INFO("status " << status_name(out.status) << ": " << out.message);
  REQUIRE((out.status == SolveStatus::optimal || out.status == SolveStatus::feasible));
  REQUIRE(is_feasible(p, out.result.swarm_of_defender));
  CHECK(close(out.result.cost, assignment_cost(p, out.result.swarm_of_defender)));
  CHECK(out.result.solve_ms >= 0.0);
}

}  // namespace

TEST_CASE("is_feasible accepts exactly one contiguous run of the right size per swarm",
          "[controllers][c2gap]") {
  AssignmentProblem p;
  for (int j = 0; j < 6; ++j) p.defenders.push_back({double(j), 0.0});
  p.swarms = {{{0, 5}, 2}, {{3, 5}, 3}, {{6, 5}, 1}};
  CHECK(is_feasible(p, {0, 0, 1, 1, 1, 2}));
  CHECK(is_feasible(p, {2, 1, 1, 1, 0, 0}));
  CHECK_FALSE(is_feasible(p, {0, 1, 0, 1, 1, 2}));  // swarm 0 split in two runs
  CHECK_FALSE(is_feasible(p, {0, 0, 0, 1, 1, 2}));  // wrong sizes
  CHECK_FALSE(is_feasible(p, {0, 0, 1, 1, 1}));     // a defender missing
  CHECK_FALSE(is_feasible(p, {0, 0, 1, 1, 1, 3}));  // no such swarm
  CHECK(order_of_assignment({2, 1, 1, 1, 0, 0}) == std::vector<int>{2, 1, 0});
  CHECK(assignment_of_order(p, {2, 1, 0}) == std::vector<int>{2, 1, 1, 1, 0, 0});
  // J = Σ distances [C20 eq (2a)]: defenders (0,0),(1,0) to (0,5); (2..4,0) to (3,5); (5,0) to
  // (6,5).
  const double expected =
      5.0 + std::sqrt(26.0) + std::sqrt(26.0) + 5.0 + std::sqrt(26.0) + std::sqrt(26.0);
  CHECK(assignment_cost(p, {0, 0, 1, 1, 1, 2}) == Approx(expected).epsilon(1e-14));
}

TEST_CASE("the MIQCP constraints (2b)-(2e) with exact sizes force contiguous runs",
          "[controllers][c2gap]") {
  // Enumerate every assignment δ of N = 7 defenders to K = 3 swarms and compare the MIQCP's
  // feasibility (with the products δ_jk δ_(j+1)k, which the linearisation reproduces for binary δ:
  // max z_jk = min(δ_jk, δ_(j+1)k)) with "one contiguous run of n_k per swarm".
  const int n = 7, k_count = 3;
  for (const std::vector<int>& sizes :
       {std::vector<int>{2, 2, 3}, {1, 5, 1}, {3, 1, 3}, {4, 2, 1}}) {
    AssignmentProblem p;
    for (int j = 0; j < n; ++j) p.defenders.push_back({double(j), 0.0});
    for (int s : sizes) p.swarms.push_back({{0.0, 1.0}, s});
    int feasible_count = 0;
    std::vector<int> a(n, 0);
    for (int code = 0; code < 2187; ++code) {  // 3^7
      for (int j = 0, c = code; j < n; ++j, c /= 3) a[static_cast<std::size_t>(j)] = c % 3;
      bool miqcp = true;
      for (int k = 0; k < k_count; ++k) {
        int count = 0, pairs = 0;
        for (int j = 0; j < n; ++j) count += a[static_cast<std::size_t>(j)] == k;
        for (int j = 0; j + 1 < n; ++j)
          pairs +=
              (a[static_cast<std::size_t>(j)] == k) * (a[static_cast<std::size_t>(j) + 1] == k);
        const int nk = sizes[static_cast<std::size_t>(k)];
        miqcp =
            miqcp && count == nk && pairs >= nk - 1;  // (2c), (2d); (2b), (2e) hold by construction
      }
      CHECK(miqcp == is_feasible(p, a));
      feasible_count += miqcp;
    }
    CHECK(feasible_count == 6);  // 3! orders of three runs
  }
}

TEST_CASE(
    "exact and milp reach the brute-force optimum; hierarchical is feasible, optimal up to 7 "
    "swarms",
    "[controllers][c2gap]") {
  int instances = 0;
  for (int k_count = 1; k_count <= 7; ++k_count) {
    for (int n : {3 * k_count, 3 * k_count + 4, 30}) {
      if (n < 3 * k_count) continue;
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const AssignmentProblem p =
            bench::random_instance(n, k_count, 1000ULL * seed + 37ULL * k_count + n);
        const double opt = brute_force_optimum(p);
        INFO("K=" << k_count << " N=" << n << " seed=" << seed);
        for (AssignmentSolverKind kind : kAllKinds) {
          for (int leaf : {2, 4}) {
            if (kind != AssignmentSolverKind::hierarchical && leaf != 4) continue;
            auto solver = make_assignment_solver(kind, leaf);
            INFO(solver->name() << " leaf " << leaf);
            const auto out = solver->solve(p, Budget{30.0});
            check_outcome(p, out);
            if (kind == AssignmentSolverKind::hierarchical) {
              CHECK(out.result.cost >= opt * (1.0 - 1e-12));
              // K ≤ 7 < W = 8: the refinement's window holds every swarm, so it is exact.
              CHECK(out.status == SolveStatus::optimal);
              CHECK(close(out.result.cost, opt));
              // The paper's Algorithm 1 alone: optimal when no split was needed.
              const auto paper = paper_solver(leaf)->solve(p, Budget{30.0});
              check_outcome(p, paper);
              CHECK(paper.result.cost >= opt * (1.0 - 1e-12));
              CHECK(out.result.cost <= paper.result.cost * (1.0 + 1e-12));
              if (k_count <= leaf) {
                CHECK(paper.status == SolveStatus::optimal);
                CHECK(close(paper.result.cost, opt));
              }
            } else {
              CHECK(out.status == SolveStatus::optimal);
              CHECK(close(out.result.cost, opt));
            }
          }
        }
        ++instances;
      }
    }
  }
  CHECK(instances > 100);
}

TEST_CASE("swarms of any size >= 1, including K = N_d (every run of size 1)",
          "[controllers][c2gap]") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (int k_count : {4, 6, 7}) {
      const int n = k_count + static_cast<int>(seed % 3) * 2;  // seed % 3 == 0: K = N_d
      const AssignmentProblem p = bench::random_instance(n, k_count, seed * 7919 + k_count, 1);
      const double opt = brute_force_optimum(p);
      for (AssignmentSolverKind kind : kAllKinds) {
        auto solver = make_assignment_solver(kind);
        INFO(solver->name() << " K=" << k_count << " N=" << n << " seed=" << seed);
        const auto out = solver->solve(p, Budget{30.0});
        check_outcome(p, out);
        if (kind == AssignmentSolverKind::hierarchical) {
          CHECK(out.result.cost >= opt * (1.0 - 1e-12));
          CHECK(out.result.cost <= 1.05 * opt);
          const auto paper = paper_solver(4)->solve(p, Budget{30.0});
          check_outcome(p, paper);
          CHECK(out.result.cost <= paper.result.cost * (1.0 + 1e-12));
        } else {
          CHECK(close(out.result.cost, opt));
        }
      }
    }
  }
}

TEST_CASE("exact is optimal beyond the DP range (branch and bound, Hungarian)",
          "[controllers][c2gap]") {
  auto exact = make_assignment_solver(AssignmentSolverKind::exact);
  // Branch and bound: 15–18 swarms, against the subset DP written above; swarms scattered ahead
  // (geometry 0), hugging the line (1: the weakest Lagrangian bounds) and bunched near its middle
  // (2: many near-ties between orders).
  for (int k_count : {15, 16, 17, 18}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      for (int n : {3 * k_count, 3 * k_count + 25}) {
        AssignmentProblem p = bench::random_instance(n, k_count, seed * 104729 + k_count + n);
        const double half = 0.5 * (n - 1) * 9.5;
        const int geometry = static_cast<int>((seed + static_cast<std::uint64_t>(n)) % 3);
        for (auto& s : p.swarms) {
          if (geometry == 1) s.center.y *= 0.05;
          if (geometry == 2) s.center = {0.15 * s.center.x, 0.2 * half + 0.1 * s.center.y};
        }
        INFO("K=" << k_count << " N=" << n << " seed=" << seed << " geometry=" << geometry);
        const auto out = exact->solve(p, Budget{60.0});
        check_outcome(p, out);
        CHECK(out.status == SolveStatus::optimal);
        CHECK(close(out.result.cost, subset_dp_optimum(p)));
      }
    }
  }
  // Every run of size 1 (the linear assignment problem), K = N_d = 16 and 40.
  for (int n : {16, 40}) {
    const AssignmentProblem p = bench::random_instance(n, n, 4242 + n, 1);
    const auto out = exact->solve(p, Budget{60.0});
    check_outcome(p, out);
    CHECK(out.status == SolveStatus::optimal);
    if (n == 16) CHECK(close(out.result.cost, subset_dp_optimum(p)));
    if (n == 40) {  // against GLPK
      const auto milp = make_assignment_solver(AssignmentSolverKind::milp)->solve(p, Budget{60.0});
      REQUIRE(milp.status == SolveStatus::optimal);
      CHECK(close(out.result.cost, milp.result.cost));
    }
  }
  // Two mixed sizes with many unit runs (the bound is tight, the DP range is exceeded).
  {
    AssignmentProblem p = bench::random_instance(30, 20, 99, 1);
    const auto out = exact->solve(p, Budget{60.0});
    check_outcome(p, out);
    CHECK(out.status == SolveStatus::optimal);
    CHECK(close(out.result.cost, subset_dp_optimum(p)));
  }
}

TEST_CASE("exact and milp agree on medium instances", "[controllers][c2gap]") {
  for (int k_count : {8, 12, 16}) {
    const AssignmentProblem p =
        bench::random_instance(std::max(40, 3 * k_count + 4), k_count, 555 + k_count);
    const auto a = make_assignment_solver(AssignmentSolverKind::exact)->solve(p, Budget{60.0});
    const auto b = make_assignment_solver(AssignmentSolverKind::milp)->solve(p, Budget{60.0});
    check_outcome(p, a);
    check_outcome(p, b);
    REQUIRE(b.status == SolveStatus::optimal);
    CHECK(a.status == SolveStatus::optimal);
    CHECK(close(a.result.cost, b.result.cost));
  }
}

TEST_CASE("hierarchical handles hundreds of swarms", "[controllers][c2gap]") {
  const AssignmentProblem p = bench::random_instance(900, 250, 2024);
  // Below kMinLeafSwarms the solver takes kMinLeafSwarms (the file and the CLI reject less).
  CHECK(paper_solver(kMinLeafSwarms - 1)->solve(p, Budget{30.0}).result.swarm_of_defender ==
        paper_solver(kMinLeafSwarms)->solve(p, Budget{30.0}).result.swarm_of_defender);
  for (int leaf : {2, 4, 6}) {
    const auto out =
        make_assignment_solver(AssignmentSolverKind::hierarchical, leaf)->solve(p, Budget{30.0});
    const auto paper = paper_solver(leaf)->solve(p, Budget{30.0});
    INFO("leaf " << leaf);
    check_outcome(p, out);
    check_outcome(p, paper);
    CHECK(out.status == SolveStatus::feasible);
    CHECK(paper.status == SolveStatus::feasible);
    CHECK(out.result.cost <= paper.result.cost * (1.0 + 1e-12));
  }
}

TEST_CASE("hierarchical_paper is C20 Algorithm 1 as is", "[controllers][c2gap]") {
  CHECK(std::string(paper_solver(4)->name()) == "hierarchical_paper");
  CHECK(std::string(make_assignment_solver(AssignmentSolverKind::hierarchical)->name()) ==
        "hierarchical");
  int instances = 0, differ = 0;
  for (int k_count = 2; k_count <= 13; ++k_count) {
    for (int n : {3 * k_count, 40, 70}) {
      if (n < 3 * k_count) continue;
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        for (double spread : {1.2, 0.3}) {
          const AssignmentProblem p =
              bench::random_instance(n, k_count, 7000ULL * seed + 31ULL * k_count + n, 3, spread);
          for (int leaf : {2, 3, 4}) {
            INFO("K=" << k_count << " N=" << n << " seed=" << seed << " spread=" << spread
                      << " leaf=" << leaf);
            const auto out = paper_solver(leaf)->solve(p, Budget{30.0});
            check_outcome(p, out);
            const double expected = algorithm1_cost(
                p,
                [&] {
                  std::vector<int> all(p.swarms.size());
                  std::iota(all.begin(), all.end(), 0);
                  return all;
                }(),
                0, leaf);
            CHECK(close(out.result.cost, expected));
            CHECK(out.status == (k_count <= leaf ? SolveStatus::optimal : SolveStatus::feasible));
            const auto refined = make_assignment_solver(AssignmentSolverKind::hierarchical, leaf)
                                     ->solve(p, Budget{30.0});
            differ += refined.result.cost < out.result.cost * (1.0 - 1e-9);
            ++instances;
          }
        }
      }
    }
  }
  CHECK(instances > 500);
  CHECK(differ > 0);  // the refinement does change Algorithm 1's answer on some of them
}

TEST_CASE(
    "refined hierarchical: feasible, never below the optimum, never worse than Algorithm 1, within "
    "5%",
    "[controllers][c2gap]") {
  auto exact = make_assignment_solver(AssignmentSolverKind::exact);
  const auto check_instance = [&](const AssignmentProblem& p, const HierarchicalOptions& options) {
    const double opt = [&] {
      const auto e = exact->solve(p, Budget{60.0});
      REQUIRE(e.status == SolveStatus::optimal);
      return e.result.cost;
    }();
    HierarchicalOptions paper_options = options;
    paper_options.refine = false;
    const auto paper = make_hierarchical_assignment_solver(paper_options)->solve(p, Budget{30.0});
    const auto out = make_hierarchical_assignment_solver(options)->solve(p, Budget{30.0});
    check_outcome(p, paper);
    check_outcome(p, out);
    CHECK(out.result.cost >= opt * (1.0 - 1e-12));
    CHECK(out.result.cost <= paper.result.cost * (1.0 + 1e-12));
    CHECK(out.result.cost <= 1.05 * opt);
    if (out.status == SolveStatus::optimal) CHECK(close(out.result.cost, opt));
    return std::pair{100.0 * (paper.result.cost - opt) / opt,
                     100.0 * (out.result.cost - opt) / opt};
  };
  // The two instances of tests/bench/assign_bench.cpp (seed 1'000'003 N + 1009 K + instance) on
  // which Algorithm 1 alone is > 5% above the optimum (a far swarm put in the wrong half).
  for (const auto& [n, k_count, inst] : {std::tuple{40, 5, 7}, std::tuple{70, 5, 8}}) {
    const AssignmentProblem p =
        bench::random_instance(n, k_count, 1'000'003ull * n + 1009ull * k_count + inst);
    INFO("bench instance N=" << n << " K=" << k_count << " #" << inst);
    const auto [paper_error, refined_error] = check_instance(p, HierarchicalOptions{});
    CHECK(paper_error > 5.0);
    CHECK(refined_error < 1e-9);
  }
  // Random instances up to 24 swarms, scattered and bunched, with several options.
  HierarchicalOptions small_search;
  small_search.window_swarms = 1;  // block moves only
  small_search.max_block = 1;
  HierarchicalOptions leaf2;
  leaf2.leaf_swarms = 2;
  leaf2.window_swarms = 4;
  int instances = 0;
  for (int n : {40, 70, 100}) {
    for (int k_count = 5; k_count <= std::min(24, n / 3); k_count += 3) {
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        for (double spread : {1.2, 0.3}) {
          const AssignmentProblem p =
              bench::random_instance(n, k_count, 90001ULL * seed + 101ULL * k_count + n, 3, spread);
          for (const HierarchicalOptions& o : {HierarchicalOptions{}, small_search, leaf2}) {
            INFO("N=" << n << " K=" << k_count << " seed=" << seed << " spread=" << spread
                      << " leaf=" << o.leaf_swarms << " W=" << o.window_swarms
                      << " L=" << o.max_block);
            check_instance(p, o);
            ++instances;
          }
        }
      }
    }
  }
  CHECK(instances > 200);
}

TEST_CASE("hierarchical puts well-separated swarms in line order", "[controllers][c2gap]") {
  // Eight swarms far ahead of their own stretch of a straight line: the angle split keeps each
  // swarm over its own defenders, which is the optimum.
  AssignmentProblem p;
  for (int j = 0; j < 40; ++j) p.defenders.push_back({10.0 * j, 0.0});
  const int sizes[] = {3, 7, 5, 4, 6, 3, 8, 4};
  int first = 0;
  for (int k = 0; k < 8; ++k) {
    const double mid = 10.0 * (first + 0.5 * (sizes[k] - 1));
    p.swarms.push_back({{mid, 60.0}, sizes[k]});
    first += sizes[k];
  }
  std::reverse(p.swarms.begin(), p.swarms.end());  // swarm indices not in line order
  const auto h = make_assignment_solver(AssignmentSolverKind::hierarchical)->solve(p, Budget{10.0});
  const auto e = make_assignment_solver(AssignmentSolverKind::exact)->solve(p, Budget{10.0});
  check_outcome(p, h);
  CHECK(order_of_assignment(h.result.swarm_of_defender) ==
        std::vector<int>{7, 6, 5, 4, 3, 2, 1, 0});
  CHECK(close(h.result.cost, e.result.cost));
  // Mirrored: the swarms behind the line (y < 0); the unsigned angle gives the same split.
  for (auto& s : p.swarms) s.center.y = -s.center.y;
  const auto m = make_assignment_solver(AssignmentSolverKind::hierarchical)->solve(p, Budget{10.0});
  CHECK(order_of_assignment(m.result.swarm_of_defender) ==
        std::vector<int>{7, 6, 5, 4, 3, 2, 1, 0});
}

TEST_CASE("single swarm, empty problem and bad problems", "[controllers][c2gap]") {
  for (AssignmentSolverKind kind : kAllKinds) {
    auto solver = make_assignment_solver(kind);
    INFO(solver->name());
    AssignmentProblem one;
    for (int j = 0; j < 5; ++j) one.defenders.push_back({double(j), 0.0});
    one.swarms = {{{2.0, 3.0}, 5}};
    auto out = solver->solve(one, Budget{5.0});
    check_outcome(one, out);
    CHECK(out.status == SolveStatus::optimal);
    CHECK(out.result.swarm_of_defender == std::vector<int>(5, 0));

    const auto empty = solver->solve(AssignmentProblem{}, Budget{5.0});
    CHECK(empty.status == SolveStatus::optimal);
    CHECK(empty.result.swarm_of_defender.empty());

    AssignmentProblem bad = one;
    bad.swarms = {{{0, 1}, 2}, {{1, 1}, 2}};  // 4 ≠ 5 defenders
    out = solver->solve(bad, Budget{5.0});
    CHECK(out.status == SolveStatus::error);
    CHECK(out.message.find("sum to 4") != std::string::npos);
    CHECK(out.message.find("5 defenders") != std::string::npos);

    bad.swarms = {{{0, 1}, 5}, {{1, 1}, 0}};  // a swarm of size 0
    out = solver->solve(bad, Budget{5.0});
    CHECK(out.status == SolveStatus::error);
    CHECK(out.message.find("swarm 1 has size 0") != std::string::npos);

    bad.swarms = {{{0, 1}, 6}, {{1, 1}, -1}};
    CHECK(solver->solve(bad, Budget{5.0}).status == SolveStatus::error);

    bad = one;
    bad.defenders[3].x = std::numeric_limits<double>::quiet_NaN();
    out = solver->solve(bad, Budget{5.0});
    CHECK(out.status == SolveStatus::error);
    CHECK(out.message.find("defender 3") != std::string::npos);

    AssignmentProblem none = one;
    none.swarms.clear();
    CHECK(solver->solve(none, Budget{5.0}).status == SolveStatus::error);
  }
}

TEST_CASE("solvers respect a tiny budget and still return a feasible assignment",
          "[controllers][c2gap]") {
  const AssignmentProblem p = bench::random_instance(200, 60, 77);
  const auto e = make_assignment_solver(AssignmentSolverKind::exact)->solve(p, Budget{1e-6});
  check_outcome(p, e);
  const auto h = make_assignment_solver(AssignmentSolverKind::hierarchical)->solve(p, Budget{1e-6});
  check_outcome(p, h);
  CHECK(h.result.cost <= paper_solver(4)->solve(p, Budget{30.0}).result.cost * (1.0 + 1e-12));
  const auto m = make_assignment_solver(AssignmentSolverKind::milp)->solve(p, Budget{1e-6});
  INFO(m.message);
  CHECK((m.status == SolveStatus::feasible || m.status == SolveStatus::time_limit ||
         m.status == SolveStatus::optimal));
  if (m.status == SolveStatus::feasible) CHECK(is_feasible(p, m.result.swarm_of_defender));
}
