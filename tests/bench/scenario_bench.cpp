// scenario_bench [SCENARIO.json ...]: runs each scenario headless (no logs, no frames) a few
// times and prints the real-time factor (simulated seconds per wall second) and the stage profile.
// Targets (docs/benchmarks.md): reference_8v6 >= 1000x, paper_18v18 >= 500x.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) files.push_back(argv[i]);
  if (files.empty())
    for (const char* s : {"reference_8v6", "paper_18v18"})
      files.push_back(std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/" + s + ".json");
  std::printf("%-16s %8s %10s %10s %9s  %s\n", "scenario", "outcome", "sim [s]", "wall [s]", "RTF",
              "profile: perceive/allocate/control/act/step/observe+record [s]");
  for (const std::string& f : files) {
    const stringnet::Scenario sc = stringnet::load_scenario_file(f);
    double best = 1e30;
    stringnet::StageProfile prof;
    double t_end = 0;
    const char* outcome = "";
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      stringnet::Simulation sim(sc);
      sim.set_profiling(rep == 0);  // the first run gives the profile, the others the time
      sim.run_to_end();
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (rep == 0) {
        prof = sim.profile();
        t_end = sim.time();
        outcome = stringnet::outcome_name(sim.outcome());
      } else {
        best = std::min(best, wall);
      }
    }
    std::printf("%-16s %8s %10.1f %10.3f %8.0fx  %.3f/%.3f/%.3f/%.3f/%.3f/%.3f\n", sc.name.c_str(),
                outcome, t_end, best, t_end / best, prof.perceive, prof.allocate, prof.control,
                prof.act, prof.step, prof.observe + prof.record);
  }
  return 0;
}
