// A user's own C2GAP assignment solver, registered by name and chosen by the scenario: "greedy"
// lays the swarms' runs along the defenders' line in the order of the swarm centres projected on
// the line (from its first defender to its last), with no search. It registers "greedy", runs the
// paper scenario (two splits) with herding.assignment = "greedy" set as an override of the
// scenario document (the loader checks the name against the registry), and prints each
// assignment the defenders made.
//
//   custom_solver [SCENARIO.json] [T_MAX]
//
// Exit status 0 when every assignment of the run was made by "greedy", 1 otherwise, 2 on bad
// input.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <string>
#include <variant>

#include "stringnet/controllers/c2gap.hpp"
#include "stringnet/controllers/solver_registry.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

using namespace stringnet;

namespace {

class GreedySolver final : public AssignmentSolver {
 public:
  const char* name() const override { return "greedy"; }

  Outcome solve(const AssignmentProblem& problem, Budget /*budget*/) override {
    const auto t0 = std::chrono::steady_clock::now();
    Outcome out;
    out.message = check_problem(problem);
    if (!out.message.empty()) return out;  // status error
    const Vec2 a = problem.defenders.front(), axis = problem.defenders.back() - a;
    std::vector<int> order(problem.swarms.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int i, int j) {
      return dot(problem.swarms[i].center - a, axis) < dot(problem.swarms[j].center - a, axis);
    });
    out.result.swarm_of_defender = assignment_of_order(problem, order);
    out.result.cost = assignment_cost(problem, out.result.swarm_of_defender);
    out.result.solve_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.status = SolveStatus::feasible;  // a feasible assignment, not proven optimal
    return out;
  }
};

}  // namespace

int main(int argc, char** argv) try {
  const std::string path =
      argc > 1 ? argv[1] : std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/paper_18v18.json";
  // Registered before the scenario that names it is loaded.
  register_assignment_solver("greedy",
                             [](int /*leaf_swarms*/) { return std::make_unique<GreedySolver>(); });
  Scenario scenario;
  try {
    std::ifstream in(path);
    nlohmann::json doc = nlohmann::json::parse(in);
    apply_override(doc, "herding.assignment=\"greedy\"", path);
    scenario = scenario_from_json(doc, path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  scenario.t_max = argc > 2 ? std::atof(argv[2]) : 130.0;

  Simulation sim(scenario);
  int assignments = 0, by_greedy = 0;
  while (!sim.finished()) {
    sim.tick();
    for (const Event& e : sim.tick_events())
      if (const auto* a = std::get_if<AssignmentEvent>(&e.data)) {
        ++assignments;
        by_greedy += a->solver == "greedy";
        std::printf("t = %6.2f s: group %d split by %s (%s), cost J = %.1f m, %zu groups\n", e.t,
                    a->parent_group, a->solver.c_str(), a->status.c_str(), a->cost,
                    a->groups.size());
      }
  }
  std::printf("%s: %s at t = %.1f s, %d assignments, %d by greedy\n", scenario.name.c_str(),
              outcome_name(sim.outcome()), sim.time(), assignments, by_greedy);
  return assignments > 0 && by_greedy == assignments ? 0 : 1;
} catch (const std::exception& e) {  // a failed write, a malformed file, ...
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
