// Single-swarm StringNet herding (T-RO 2021, CDC 2020 §III) on the authors' code configuration:
// 6 defenders gather on a line in the path of 8 attackers, seek them, enclose them in a
// Closed-StringNet and herd them into the safe area. Prints each phase of the defenders' group
// as it starts, then the outcome and the safety figures.
//
//   single_swarm [SCENARIO.json]      (default assets/scenarios/reference_8v6.json)
//
// Exit status 0 when the swarm was herded with every invariant kept, 1 otherwise.
#include <cstdio>
#include <string>

#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

using namespace stringnet;

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1]
               : std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/reference_8v6.json";
  const Scenario scenario = load_scenario_file(path);
  std::printf("%s: %d attackers, %d defenders, strings of %.1f m\n", scenario.name.c_str(),
              scenario.num_attackers(), scenario.num_defenders(), scenario.strings.max_length);

  Simulation sim(scenario);  // the default controllers: AttackerSwarm and DefenderTeam
  while (!sim.finished()) {
    sim.tick();
    for (const Event& e : sim.tick_events()) {
      if (const auto* p = std::get_if<PhaseEvent>(&e.data))
        std::printf("  t = %7.2f s  group %d: %s\n", e.t, p->group, phase_name(p->to));
      else if (const auto* h = std::get_if<HerdedEvent>(&e.data))
        std::printf("  t = %7.2f s  attacker %d herded\n", e.t, h->attacker);
      else if (const auto* b = std::get_if<BreachEvent>(&e.data))
        std::printf("  t = %7.2f s  attacker %d breach\n", e.t, b->attacker);
    }
  }
  const RunFigures& f = sim.figures();
  std::printf("outcome: %s at t = %.2f s; herded %d/%d, breached %d, string crossings %d\n",
              outcome_name(sim.outcome()), sim.time(), f.herded, scenario.num_attackers(),
              f.breached, f.string_crossings);
  std::printf("longest string %.2f m (limit %.2f m); critical ratios dd %.3f da %.3f aa %.3f\n",
              f.max_string_length, scenario.strings.max_length, f.ratio_dd, f.ratio_da, f.ratio_aa);
  const bool ok = sim.outcome() == Outcome::herded && f.string_crossings == 0 &&
                  f.max_string_length <= scenario.strings.max_length * 1.001 && f.ratio_dd < 1 &&
                  f.ratio_da < 1 && f.ratio_aa < 1;
  return ok ? 0 : 1;
}
