#include "stringnet/sandbox/run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "stringnet/controllers/parallel_for.hpp"
#include "stringnet/controllers/versions.hpp"
#include "stringnet/model/random.hpp"
#include "stringnet/physics/world.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/interrupt.hpp"
#include "stringnet/sandbox/run_folder.hpp"
#include "stringnet/sandbox/sink_registry.hpp"

namespace stringnet {

namespace {

double round_to(double x, double q) { return std::round(x / q) * q; }

nlohmann::json summary_of(const Simulation& sim, double wall_s) {
  const Scenario& sc = sim.scenario();
  const RunFigures& f = sim.figures();
  nlohmann::json s;
  s["scenario"] = sc.name;
  s["seed"] = sc.seed;
  s["sim_time_s"] = round_to(sim.time(), 1e-6);
  s["steps"] = sim.steps();
  s["wall_time_s"] = wall_s;
  s["outcome"] = outcome_name(sim.outcome());
  if (sim.outcome() == Outcome::error) s["error"] = sim.error();
  s["attackers"] = {{"total", sc.num_attackers()},
                    {"breached", f.breached},
                    {"herded", f.herded},
                    {"captured", f.captured}};
  s["defenders"] = sc.num_defenders();
  s["string_crossings"] = f.string_crossings;
  s["max_string_length"] = f.max_string_length;
  s["string_limit"] = sc.strings.max_length;
  s["critical_ratios"] = {{"defender_defender", f.ratio_dd},
                          {"defender_attacker", f.ratio_da},
                          {"attacker_attacker", f.ratio_aa}};
  s["max_speed_ratio"] = {{"attacker", f.max_speed_ratio_attacker},
                          {"defender", f.max_speed_ratio_defender}};
  s["max_control"] = {{"attacker", f.max_u_attacker}, {"defender", f.max_u_defender}};
  s["nonfinite_states"] = f.nonfinite_states;
  s["attach_rejected"] = f.attach_rejected;
  s["string_breaks"] = f.string_breaks;
  s["peak_tension"] = nlohmann::json::array();
  for (const auto& [l, p] : sim.tension_peaks())
    s["peak_tension"].push_back(
        {{"a", l.a}, {"b", l.b}, {"tension", p.tension}, {"t", round_to(p.t, 1e-3)}});
  // Per group: the phases it went through, in order, with the time each started.
  nlohmann::json groups = nlohmann::json::object();
  for (const PhaseMark& m : sim.phase_marks())
    groups[std::to_string(m.group)].push_back(
        {{"phase", phase_name(m.phase)}, {"t", round_to(m.t, 1e-3)}});
  s["phase_timeline"] = groups;
  return s;
}

nlohmann::json manifest_of(const Simulation& sim, const nlohmann::json& doc,
                           const RunOptions& options) {
  const Scenario& sc = sim.scenario();
  nlohmann::json m;
  m["project"] = {{"name", "stringnet"}, {"version", STRINGNET_VERSION}};
  m["box2d"] = physics::box2d_version();
  m["glpk"] = glpk_version();
  m["renderer"] = "none";  // the frame output says which one it used
  m["scenario"] = {
      {"name", sc.name}, {"file", sc.source_path}, {"hash_fnv1a64", hash_hex(doc.dump())}};
  m["seed"] = sc.seed;
  m["command_line"] = options.command_line;
  m["final_state_hash"] = hash_hex(std::to_string(sim.state_hash()));
  return m;
}

nlohmann::json profile_json(const StageProfile& p) {
  return {{"observe", p.observe}, {"perceive", p.perceive}, {"allocate", p.allocate},
          {"control", p.control}, {"act", p.act},           {"step", p.step},
          {"record", p.record}};
}

void print_profile(const StageProfile& p, double wall_s) {
  std::fprintf(stderr,
               "profile [s]: observe %.3f perceive %.3f allocate %.3f control %.3f act %.3f "
               "step %.3f record %.3f (total %.3f, wall %.3f)\n",
               p.observe, p.perceive, p.allocate, p.control, p.act, p.step, p.record, p.total(),
               wall_s);
}

}  // namespace

std::string hash_hex(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return buf;
}

RunResult run_scenario(const Scenario& scenario, const nlohmann::json& doc,
                       const RunOptions& options, std::unique_ptr<Controller> attackers,
                       std::unique_ptr<Controller> defenders) {
  if (!ParallelFor::accepts(options.threads))
    throw InputError("run options", "threads",
                     "must be 1.." + std::to_string(ParallelFor::kMaxThreads) + ", got " +
                         std::to_string(options.threads));
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(scenario, std::move(attackers), std::move(defenders));
  sim.set_profiling(options.profile);
  sim.set_threads(options.threads);

  // The files go to a temporary folder, moved into out_dir at the end (run_folder.hpp); declared
  // first, so that on an exception the outputs close their files before it is removed.
  const std::vector<std::string> names = run_sink_names(options);  // before any folder is made
  std::optional<RunFolder> folder;
  if (!options.out_dir.empty()) folder.emplace(options.out_dir);
  // The outputs, in the order they end: the recorder last (it writes the summary).
  const SinkContext context{folder ? folder->path() : std::string(), scenario, doc, options};
  std::vector<std::unique_ptr<RunObserver>> owned;
  owned.reserve(names.size());
  for (const std::string& name : names)
    if (std::unique_ptr<RunObserver> o = make_output_sink(name, context))
      owned.push_back(std::move(o));
  // The pointers of RunOptions::observers go just before the recorder (made when there is a
  // folder: it is run_sink_names()'s last).
  const bool recorder = !names.empty() && names.back() == "recorder" && folder;
  std::vector<RunObserver*> outputs;
  outputs.reserve(owned.size() + options.observers.size());
  for (auto& o : owned) outputs.push_back(o.get());
  outputs.insert(recorder ? outputs.end() - 1 : outputs.end(), options.observers.begin(),
                 options.observers.end());

  for (RunObserver* o : outputs) o->begin(sim);
  while (!sim.finished()) {
    sim.tick();
    if (interrupt_signal()) sim.interrupt();  // this tick is the last: the outputs see finished()
    for (const Event& e : sim.tick_events())
      for (RunObserver* o : outputs) o->event(e);
    for (RunObserver* o : outputs) o->tick(sim);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  RunRecord record{summary_of(sim, wall_s), manifest_of(sim, doc, options)};
  if (options.profile) record.summary["profile_s"] = profile_json(sim.profile());
  for (RunObserver* o : outputs) o->end(sim, record);
  if (folder) folder->commit();
  if (options.profile) print_profile(sim.profile(), wall_s);

  RunResult result;
  result.outcome = sim.outcome();
  result.error = sim.error();
  result.figures = sim.figures();
  result.t_end = sim.time();
  result.steps = sim.steps();
  result.wall_s = wall_s;
  result.summary = std::move(record.summary);
  return result;
}

}  // namespace stringnet
