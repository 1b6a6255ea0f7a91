// Assignment benchmark: C20 Fig. 2 ("run-time for assignment algorithms", "% error in the
// costs"). For N_a = N_d ∈ {40, 70, 100} and K swarms, random instances (assign_instances.hpp)
// solved by `exact`, `milp` (GLPK) and `hierarchical`; one CSV row per solve, a summary per
// (N_a, K) on stdout, and the "300 defenders, 60 swarms" hierarchical timing.
//
//   assign_bench [--agents 40,70,100] [--max-swarms 24] [--instances 10] [--milp-max-swarms 24]
//                [--milp-budget 120] [--leaf-swarms 4] [--spread 1.2] [--out assign_results.csv]
// --spread: swarm centres have x ∈ [−spread·L, spread·L] (L the half length of the line).
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "assign_instances.hpp"
#include "stringnet/controllers/c2gap.hpp"

using namespace stringnet;

namespace {

struct Options {
  std::vector<int> agents{40, 70, 100};
  int max_swarms = 24;
  int instances = 10;
  int milp_max_swarms = 24;
  double milp_budget = 120.0;
  int leaf_swarms = 4;
  double spread = 1.2;
  std::string out = "assign_results.csv";
};

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> v;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) v.push_back(std::stoi(item));
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "assign_bench: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--agents") o.agents = parse_list(next());
    else if (a == "--max-swarms") o.max_swarms = std::stoi(next());
    else if (a == "--instances") o.instances = std::stoi(next());
    else if (a == "--milp-max-swarms") o.milp_max_swarms = std::stoi(next());
    else if (a == "--milp-budget") o.milp_budget = std::stod(next());
    else if (a == "--leaf-swarms") o.leaf_swarms = std::stoi(next());
    else if (a == "--spread") o.spread = std::stod(next());
    else if (a == "--out") o.out = next();
    else {
      std::cerr << "usage: assign_bench [--agents 40,70,100] [--max-swarms 24] [--instances 10]\n"
                   "                    [--milp-max-swarms 24] [--milp-budget 120] [--leaf-swarms 4]\n"
                   "                    [--spread 1.2] [--out assign_results.csv]\n";
      std::exit(a == "--help" ? 0 : 2);
    }
  }
  return o;
}

/// Thread CPU time [ms]: the machine is shared, so wall time would count other jobs' work.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

/// One solve, timed in thread CPU time; fast solvers are repeated for at least 20 ms and the mean
/// is reported (the first, cold, solve is not counted).
AssignmentSolver::Outcome timed_solve(AssignmentSolver& solver, const AssignmentProblem& p, double budget,
                                      bool repeat) {
  double t0 = cpu_ms();
  AssignmentSolver::Outcome out = solver.solve(p, Budget{budget});
  out.result.solve_ms = cpu_ms() - t0;
  if (!repeat) return out;
  int reps = 0;
  t0 = cpu_ms();
  double elapsed = 0.0;
  do {
    out = solver.solve(p, Budget{budget});
    ++reps;
    elapsed = cpu_ms() - t0;
  } while (elapsed < 20.0 && reps < 100000);
  out.result.solve_ms = elapsed / reps;
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  std::ofstream csv(opt.out);
  csv << "agents,swarms,instance,solver,status,cost,solve_ms\n";
  auto exact = make_assignment_solver(AssignmentSolverKind::exact);
  auto milp = make_assignment_solver(AssignmentSolverKind::milp);
  auto hier = make_assignment_solver(AssignmentSolverKind::hierarchical, opt.leaf_swarms);

  std::printf("%6s %3s | %10s %10s %10s | %9s %9s | %8s %8s %8s | %s\n", "N_a", "K", "exact_ms",
              "milp_ms", "hier_ms", "milp/ex", "min_ratio", "err_mean", "err_med", "err_max",
              "exact==milp");
  int mismatches = 0;
  for (int n : opt.agents) {
    for (int k = 2; k <= std::min(opt.max_swarms, n / 3); ++k) {
      std::vector<double> t_exact, t_milp, t_hier, ratio, err;
      int agree = 0, compared = 0;
      for (int inst = 0; inst < opt.instances; ++inst) {
        const AssignmentProblem p = bench::random_instance(n, k, 1'000'003ull * n + 1009ull * k + inst, 3, opt.spread);
        const auto e = timed_solve(*exact, p, 600.0, true);
        const auto h = timed_solve(*hier, p, 600.0, true);
        auto row = [&](const char* solver, const AssignmentSolver::Outcome& o) {
          csv << n << ',' << k << ',' << inst << ',' << solver << ',' << status_name(o.status) << ','
              << o.result.cost << ',' << o.result.solve_ms << '\n';
        };
        row("exact", e);
        row("hierarchical", h);
        t_exact.push_back(e.result.solve_ms);
        t_hier.push_back(h.result.solve_ms);
        // %E = 100 (J_H − J*)/J* [C20 Fig. 2, T23 §III-E]
        err.push_back(100.0 * (h.result.cost - e.result.cost) / e.result.cost);
        if (k <= opt.milp_max_swarms) {
          const auto m = timed_solve(*milp, p, opt.milp_budget, false);
          row("milp", m);
          t_milp.push_back(m.result.solve_ms);
          ratio.push_back(m.result.solve_ms / e.result.solve_ms);
          if (m.status == SolveStatus::optimal && e.status == SolveStatus::optimal) {
            ++compared;
            if (std::abs(m.result.cost - e.result.cost) <= 1e-6 * e.result.cost) ++agree;
            else ++mismatches;
          }
        }
      }
      std::printf("%6d %3d | %10.4f %10.2f %10.4f | %9.0f %9.0f | %8.3f %8.3f %8.3f | %d/%d\n", n, k,
                  mean(t_exact), mean(t_milp), mean(t_hier), mean(t_milp) / mean(t_exact),
                  ratio.empty() ? NAN : *std::min_element(ratio.begin(), ratio.end()), mean(err),
                  median(err), *std::max_element(err.begin(), err.end()), agree, compared);
      std::fflush(stdout);
    }
  }
  // Hundreds of swarms: 300 defenders, 60 swarms (sizes ≥ 3), hierarchical.
  std::vector<double> t300;
  for (int inst = 0; inst < 20; ++inst) {
    const AssignmentProblem p = bench::random_instance(300, 60, 777 + inst);
    const auto h = timed_solve(*hier, p, 600.0, true);
    t300.push_back(h.result.solve_ms);
    csv << 300 << ',' << 60 << ',' << inst << ",hierarchical," << status_name(h.status) << ','
        << h.result.cost << ',' << h.result.solve_ms << '\n';
  }
  std::printf("hierarchical, 300 defenders / 60 swarms: mean %.3f ms, max %.3f ms (20 instances)\n",
              mean(t300), *std::max_element(t300.begin(), t300.end()));
  std::printf("exact vs milp cost mismatches: %d\n", mismatches);
  return mismatches == 0 ? 0 : 1;
}
