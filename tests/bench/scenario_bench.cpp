// scenario_bench [SCENARIO.json ...]: runs each scenario headless (no logs, no frames) a few
// times and prints the real-time factor (simulated seconds per wall second) and the stage profile.
// Targets (docs/benchmarks.md): reference_8v6 >= 1000x, paper_18v18 >= 500x.
// scenario_bench --scene N [--t-max T] [--defenders NAME]: the scaled paper scene N v N
// [--log DIR] (bench_scenes.hpp; NAME a registered defender controller, default stringnet;
// DIR: also write trajectory.csv and strings.csv there and time it, ms per tick), one
// profiled run: ms per tick per stage, the real-time factor and the peak memory (maxrss) of this
// process, so run one process per size (docs/benchmarks.md "Scale").
// --threads K (either form, default 1): the controllers' act() on K threads
// (Simulation::set_threads, as `stringnet run --threads`; the last CSV column).
// --help, an unknown option or a scenario that does not load: the usage or the error, exit 2.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "bench_scenes.hpp"
#include "stringnet/controllers/parallel_for.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/recorder.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

namespace {

constexpr const char* kUsage =
    "usage: scenario_bench [SCENARIO.json ...]\n"
    "       scenario_bench --scene N [--t-max T] [--defenders NAME] [--log DIR]\n"
    "       (either form: [--threads K], 1..64, default 1)\n";

int run_scene(int n, double t_max, const std::string& defenders, const std::string& log_dir,
              int threads) {
  stringnet::Scenario sc = stringnet::bench::scaled_paper_scene(n, t_max);
  if (!defenders.empty()) sc.controllers.defenders = defenders;
  const auto t0 = std::chrono::steady_clock::now();
  stringnet::Simulation sim(sc);
  sim.set_profiling(true);
  sim.set_threads(threads);
  // The first tick plans the gathering (the slot assignment of the line, run once):
  // it is reported apart from the per-tick figures of the other ticks.
  sim.tick();
  const stringnet::StageProfile first = sim.profile();
  double log_s = 0.0;  // the Recorder's trajectory.csv and strings.csv (with --log DIR)
  if (log_dir.empty()) {
    sim.run_to_end();
  } else {
    stringnet::Recorder rec(log_dir, nlohmann::json::object(), sc.log_every);
    rec.begin(sim);
    while (!sim.finished()) {
      sim.tick();
      const auto l0 = std::chrono::steady_clock::now();
      rec.tick(sim);
      log_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - l0).count();
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stringnet::StageProfile p = sim.profile();
  for (auto [stage, f] : {std::pair{&p.observe, first.observe},
                          {&p.perceive, first.perceive},
                          {&p.allocate, first.allocate},
                          {&p.control, first.control},
                          {&p.act, first.act},
                          {&p.step, first.step},
                          {&p.record, first.record}})
    *stage -= f;
  const double ticks = static_cast<double>(sim.steps() - 1);
  const double ms = 1e3 / ticks;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double non_step = p.total() - p.step;
  std::printf(
      "agents,ticks,perceive,allocate,control,act,step,observe,record,non_step_over_step,rtf,"
      "maxrss_mb,log,first_tick_s,threads\n");
  std::printf("%d,%.0f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.1f,%.1f,%.4f,%.3f,%d\n", n, ticks,
              p.perceive * ms, p.allocate * ms, p.control * ms, p.act * ms, p.step * ms,
              p.observe * ms, p.record * ms, non_step / p.step, sim.time() / wall,
              static_cast<double>(ru.ru_maxrss) / 1024.0, log_s * ms, first.total(), threads);
  return 0;
}

int run(int argc, char** argv) {
  std::vector<std::string> files;
  int scene = 0, threads = 1;
  double t_max = 20.0;
  std::string defenders, log_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scene" && i + 1 < argc)
      scene = std::atoi(argv[++i]);
    else if (a == "--log" && i + 1 < argc)
      log_dir = argv[++i];
    else if (a == "--defenders" && i + 1 < argc)
      defenders = argv[++i];
    else if (a == "--t-max" && i + 1 < argc)
      t_max = std::atof(argv[++i]);
    else if (a == "--threads" && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (a.starts_with('-')) {  // --help, or an option without its value
      std::fputs(kUsage, stderr);
      return 2;
    } else
      files.push_back(a);
  }
  if (scene < 0 || t_max <= 0.0 || !stringnet::ParallelFor::accepts(threads)) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if (scene > 0) return run_scene(scene, t_max, defenders, log_dir, threads);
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
      sim.set_threads(threads);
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

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const stringnet::InputError& e) {  // a scenario file that does not load
    std::fprintf(stderr, "scenario_bench: %s\n", e.what());
    return 2;
  }
}
