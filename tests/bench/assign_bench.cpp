// Assignment benchmark: C20 Fig. 2 ("run-time for assignment algorithms", "% error in the
// costs"). For N_a = N_d ∈ {40, 70, 100} and K swarms, random instances (assign_instances.hpp)
// solved by `exact`, `milp` (GLPK), `hierarchical_paper` (C20 Algorithm 1 as is) and
// `hierarchical` (Algorithm 1 + our local search); one CSV row per solve, a summary per (N_a, K)
// and over all instances on stdout, and the "300 defenders, 60 swarms" hierarchical timings.
//
//   assign_bench [--agents 40,70,100] [--max-swarms 24] [--instances 10] [--milp-max-swarms 24]
//                [--milp-budget 120] [--leaf-swarms 4] [--window 8] [--max-block 3]
//                [--spread 1.2] [--seed-offset 0] [--large-budget 60] [--out assign_results.csv]
// --spread: swarm centres have x ∈ [−spread·L, spread·L] (L the half length of the line).
// --window, --max-block: HierarchicalOptions of the refined solver.
// --seed-offset: added to every instance seed (fresh instances for the same set-up).
// --large-budget: seconds `exact` gets on each 300 / 60 instance (the %E reference there).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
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
  double large_budget = 60.0;
  int leaf_swarms = 4;
  int window = 8;
  int max_block = 3;
  double spread = 1.2;
  unsigned long long seed_offset = 0;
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
    if (a == "--agents")
      o.agents = parse_list(next());
    else if (a == "--max-swarms")
      o.max_swarms = std::stoi(next());
    else if (a == "--instances")
      o.instances = std::stoi(next());
    else if (a == "--milp-max-swarms")
      o.milp_max_swarms = std::stoi(next());
    else if (a == "--milp-budget")
      o.milp_budget = std::stod(next());
    else if (a == "--large-budget")
      o.large_budget = std::stod(next());
    else if (a == "--leaf-swarms")
      o.leaf_swarms = std::stoi(next());
    else if (a == "--window")
      o.window = std::stoi(next());
    else if (a == "--max-block")
      o.max_block = std::stoi(next());
    else if (a == "--spread")
      o.spread = std::stod(next());
    else if (a == "--seed-offset")
      o.seed_offset = std::stoull(next());
    else if (a == "--out")
      o.out = next();
    else {
      std::cerr
          << "usage: assign_bench [--agents 40,70,100] [--max-swarms 24] [--instances 10]\n"
             "                    [--milp-max-swarms 24] [--milp-budget 120] [--leaf-swarms 4]\n"
             "                    [--window 8] [--max-block 3] [--spread 1.2] [--seed-offset 0]\n"
             "                    [--large-budget 60] [--out assign_results.csv]\n";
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
AssignmentSolver::Outcome timed_solve(AssignmentSolver& solver, const AssignmentProblem& p,
                                      double budget, bool repeat) {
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
double max_of(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}
/// The q-quantile (nearest rank).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}
/// %E = 100 (J_H − J*)/J* [C20 Fig. 2, T23 §III-E]
double percent_error(double cost, double optimum) { return 100.0 * (cost - optimum) / optimum; }

void print_error_summary(const char* name, const std::vector<double>& err) {
  const auto over5 = std::count_if(err.begin(), err.end(), [](double e) { return e > 5.0; });
  const auto over2 = std::count_if(err.begin(), err.end(), [](double e) { return e > 2.0; });
  const auto zero = std::count_if(err.begin(), err.end(), [](double e) { return e <= 1e-9; });
  std::printf(
      "%-19s %%E over %zu instances: median %.3f, mean %.3f, 90th pct %.3f, max %.2f; "
      "> 5%%: %td, > 2%%: %td, optimal (≤ 1e-9%%): %td\n",
      name, err.size(), median(err), mean(err), quantile(err, 0.9), max_of(err), over5, over2,
      zero);
}

}  // namespace

int main(int argc, char** argv) try {
  const Options opt = parse(argc, argv);
  std::ofstream csv(opt.out);
  csv.precision(12);
  csv << "agents,swarms,instance,solver,status,cost,solve_ms\n";
  auto exact = make_assignment_solver(AssignmentSolverKind::exact);
  auto milp = make_assignment_solver(AssignmentSolverKind::milp);
  HierarchicalOptions hopt;
  hopt.leaf_swarms = opt.leaf_swarms;
  hopt.window_swarms = opt.window;
  hopt.max_block = opt.max_block;
  auto hier = make_hierarchical_assignment_solver(hopt);
  hopt.refine = false;
  auto paper = make_hierarchical_assignment_solver(hopt);

  std::printf("%6s %3s | %10s %10s %10s %10s | %9s %9s | %8s %8s %8s | %8s %8s %8s | %s\n", "N_a",
              "K", "exact_ms", "milp_ms", "paper_ms", "hier_ms", "milp/ex", "min_ratio", "pE_mean",
              "pE_med", "pE_max", "hE_mean", "hE_med", "hE_max", "exact==milp");
  int mismatches = 0, worse_than_paper = 0, below_optimum = 0;
  std::vector<double> all_paper, all_hier;
  for (int n : opt.agents) {
    for (int k = 2; k <= std::min(opt.max_swarms, n / 3); ++k) {
      std::vector<double> t_exact, t_milp, t_paper, t_hier, ratio, err_paper, err_hier;
      int agree = 0, compared = 0;
      for (int inst = 0; inst < opt.instances; ++inst) {
        const AssignmentProblem p = bench::random_instance(
            n, k, 1'000'003ull * n + 1009ull * k + inst + opt.seed_offset, 3, opt.spread);
        const auto e = timed_solve(*exact, p, 600.0, true);
        const auto a = timed_solve(*paper, p, 600.0, true);
        const auto h = timed_solve(*hier, p, 600.0, true);
        auto row = [&](const char* solver, const AssignmentSolver::Outcome& o) {
          csv << n << ',' << k << ',' << inst << ',' << solver << ',' << status_name(o.status)
              << ',' << o.result.cost << ',' << o.result.solve_ms << '\n';
        };
        row("exact", e);
        row("hierarchical_paper", a);
        row("hierarchical", h);
        t_exact.push_back(e.result.solve_ms);
        t_paper.push_back(a.result.solve_ms);
        t_hier.push_back(h.result.solve_ms);
        err_paper.push_back(percent_error(a.result.cost, e.result.cost));
        err_hier.push_back(percent_error(h.result.cost, e.result.cost));
        if (h.result.cost > a.result.cost * (1.0 + 1e-12)) ++worse_than_paper;
        if (h.result.cost < e.result.cost * (1.0 - 1e-12)) ++below_optimum;
        if (k <= opt.milp_max_swarms) {
          const auto m = timed_solve(*milp, p, opt.milp_budget, false);
          row("milp", m);
          t_milp.push_back(m.result.solve_ms);
          ratio.push_back(m.result.solve_ms / e.result.solve_ms);
          if (m.status == SolveStatus::optimal && e.status == SolveStatus::optimal) {
            ++compared;
            if (std::abs(m.result.cost - e.result.cost) <= 1e-6 * e.result.cost)
              ++agree;
            else
              ++mismatches;
          }
        }
      }
      all_paper.insert(all_paper.end(), err_paper.begin(), err_paper.end());
      all_hier.insert(all_hier.end(), err_hier.begin(), err_hier.end());
      std::printf(
          "%6d %3d | %10.4f %10.2f %10.4f %10.4f | %9.0f %9.0f | %8.3f %8.3f %8.3f | %8.3f %8.3f "
          "%8.3f | %d/%d\n",
          n, k, mean(t_exact), mean(t_milp), mean(t_paper), mean(t_hier),
          mean(t_milp) / mean(t_exact),
          ratio.empty() ? NAN : *std::min_element(ratio.begin(), ratio.end()), mean(err_paper),
          median(err_paper), max_of(err_paper), mean(err_hier), median(err_hier), max_of(err_hier),
          agree, compared);
      std::fflush(stdout);
    }
  }
  print_error_summary("hierarchical_paper", all_paper);
  print_error_summary("hierarchical", all_hier);
  // Hundreds of swarms: 300 defenders, 60 swarms (sizes ≥ 3), both hierarchical variants timed;
  // %E against `exact` (one untimed solve per instance, budget --large-budget; its status says
  // whether the reference is a proven optimum).
  {
    std::vector<double> t_paper, t_hier, err_paper, err_hier;
    int proven = 0;
    for (int inst = 0; inst < 20; ++inst) {
      const AssignmentProblem p =
          bench::random_instance(300, 60, 777 + inst + opt.seed_offset, 3, opt.spread);
      const auto a = timed_solve(*paper, p, 600.0, true);
      const auto h = timed_solve(*hier, p, 600.0, true);
      const auto e = exact->solve(p, Budget{opt.large_budget});
      proven += e.status == SolveStatus::optimal;
      t_paper.push_back(a.result.solve_ms);
      t_hier.push_back(h.result.solve_ms);
      err_paper.push_back(percent_error(a.result.cost, e.result.cost));
      err_hier.push_back(percent_error(h.result.cost, e.result.cost));
      if (h.result.cost > a.result.cost * (1.0 + 1e-12)) ++worse_than_paper;
      if (e.status == SolveStatus::optimal && h.result.cost < e.result.cost * (1.0 - 1e-12))
        ++below_optimum;
      for (const auto* o : {&a, &h, &e}) {
        const char* solver = o == &a ? paper->name() : o == &h ? hier->name() : exact->name();
        csv << 300 << ',' << 60 << ',' << inst << ',' << solver << ',' << status_name(o->status)
            << ',' << o->result.cost << ',' << o->result.solve_ms << '\n';
      }
    }
    std::printf("300 defenders / 60 swarms (20 instances; exact proved the optimum on %d):\n",
                proven);
    std::printf("  hierarchical_paper: mean %.3f ms, max %.3f ms; %%E median %.3f, max %.3f\n",
                mean(t_paper), max_of(t_paper), median(err_paper), max_of(err_paper));
    std::printf("  hierarchical:       mean %.3f ms, max %.3f ms; %%E median %.3f, max %.3f\n",
                mean(t_hier), max_of(t_hier), median(err_hier), max_of(err_hier));
  }
  std::printf(
      "hierarchical worse than hierarchical_paper: %d, below the optimum: %d (all instances)\n",
      worse_than_paper, below_optimum);
  std::printf("exact vs milp cost mismatches: %d\n", mismatches);
  return mismatches == 0 && worse_than_paper == 0 && below_optimum == 0 ? 0 : 1;
} catch (const std::exception& e) {  // a failed write, a malformed file, ...
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
