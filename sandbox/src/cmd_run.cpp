// `stringnet run`, `stringnet validate` and `stringnet sweep` (README.md "Using it").
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "stringnet/controllers/registry.hpp"
#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/cli_parse.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/recorder.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

namespace stringnet::cli {

std::string& invocation() {
  static std::string text;
  return text;
}

namespace {

/// Loads and validates a scenario, returning the model and its parsed document.
std::pair<Scenario, nlohmann::json> load_with_document(const std::string& path) {
  Scenario s = load_scenario_file(path);  // throws InputError with file/field/problem
  std::ifstream in(path);
  nlohmann::json doc = nlohmann::json::parse(in);  // valid: load_scenario_file parsed it
  return {std::move(s), std::move(doc)};
}

int report_input_error(const InputError& e) {
  std::cerr << "stringnet: " << e.what() << "\n";
  return 2;
}

struct RunArgs {
  std::string scenario;
  std::string out;
  bool render = false, no_render = false;
  int width = 0, height = 0;
  double fps = 0;
  double video_speed = 0;
  std::string view;
  std::string seed;  // exact decimal digits (parse_seed)
  double t_max = -1;
  int log_every = -1;
  bool profile = false, quiet = false;
  std::string controllers, defenders, attackers;  // registered names ("": the scenario's)
  std::vector<std::string> sets;                  // key=value overrides
};

/// --defenders, --attackers and the shorthand --controllers NAME (the defenders NAME, the
/// attackers NAME when an attacker controller of that name is registered, else the default
/// attackers) into doc.controllers. True when one was given.
bool choose_controllers(const RunArgs& a, nlohmann::json& doc) {
  auto pick = [&](Team team, const std::string& name, const char* option, const char* key) {
    const std::vector<std::string> known = controller_names(team);
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InputError(
          "command line", option,
          "unknown value \"" + name + "\" (expected " + controller_names_list(team) + ")");
    doc["controllers"][key] = name;
  };
  if (!a.controllers.empty()) {
    pick(Team::defender, a.controllers, "--controllers", "defenders");
    const std::vector<std::string> attackers = controller_names(Team::attacker);
    if (std::find(attackers.begin(), attackers.end(), a.controllers) != attackers.end())
      doc["controllers"]["attackers"] = a.controllers;
  }
  if (!a.defenders.empty()) pick(Team::defender, a.defenders, "--defenders", "defenders");
  if (!a.attackers.empty()) pick(Team::attacker, a.attackers, "--attackers", "attackers");
  return !a.controllers.empty() || !a.defenders.empty() || !a.attackers.empty();
}

int do_run(const RunArgs& a, const std::string& command_line) {
  try {
    auto [scenario, doc] = load_with_document(a.scenario);
    if (!a.seed.empty()) doc["seed"] = parse_seed(a.seed, "--seed");
    if (a.t_max > 0) doc["time"]["t_max"] = a.t_max;
    if (a.log_every > 0) doc["time"]["log_every"] = a.log_every;
    apply_video_options(doc, a.video_speed, a.view);
    for (const std::string& kv : a.sets) apply_override(doc, kv, a.scenario);
    const bool chosen = choose_controllers(a, doc);
    if (!a.seed.empty() || a.t_max > 0 || a.log_every > 0 || a.video_speed > 0 || !a.view.empty() ||
        !a.sets.empty() || chosen)
      scenario = scenario_from_json(doc, a.scenario);
    RunOptions opt;
    opt.out_dir = a.out.empty() ? "out/" + scenario.name : a.out;
    opt.render = a.render || (scenario.render.enabled && !a.no_render);
    opt.width = a.width > 0 ? a.width : scenario.render.width;
    opt.height = a.height > 0 ? a.height : scenario.render.height;
    opt.fps = a.fps > 0 ? a.fps : scenario.render.fps;
    check_frame_limits(opt.width, opt.height, opt.fps, "command line",
                       {"--width", "--height", "--fps"});
    if (opt.width % 2 || opt.height % 2)
      throw InputError("command line", "--width/--height",
                       "must be even (H.264 yuv420p), got " + std::to_string(opt.width) + "x" +
                           std::to_string(opt.height));
    opt.profile = a.profile;
    opt.quiet = a.quiet;
    opt.command_line = command_line;
    const RunResult r = run_scenario(scenario, doc, opt);
    if (!a.quiet)
      std::fprintf(
          stderr, "%s: %s at t = %.2f s (%lld steps, %.2f s wall, %.0fx real time) -> %s\n",
          scenario.name.c_str(), outcome_name(r.outcome), r.t_end, static_cast<long long>(r.steps),
          r.wall_s, r.t_end / std::max(r.wall_s, 1e-9), opt.out_dir.c_str());
    return 0;
  } catch (const InputError& e) {
    return report_input_error(e);
  }
}

/// "A..B" → [A, B] (or "A" → [A, A]), seeds as parse_seed.
std::pair<std::uint64_t, std::uint64_t> parse_seed_range(const std::string& text) {
  const auto dots = text.find("..");
  const std::uint64_t a = parse_seed(text.substr(0, dots), "--seeds");
  const std::uint64_t b =
      dots == std::string::npos ? a : parse_seed(text.substr(dots + 2), "--seeds");
  if (b < a)
    throw InputError("command line", "--seeds",
                     "must be A..B with 0 <= A <= B, got \"" + text + "\"");
  return {a, b};
}

struct SweepArgs {
  std::string scenario;
  std::string seeds;
  int jobs = 1;
  std::vector<std::string> sets;
  std::string out;
  bool keep_runs = false;
};

struct SweepRun {
  std::uint64_t seed = 0;
  std::string settings;  // "key=value;key=value"
  nlohmann::json doc;
  Scenario scenario;
  RunResult result;
  std::string error;
};

int do_sweep(const SweepArgs& a, const std::string& command_line) {
  try {
    auto [base, base_doc] = load_with_document(a.scenario);
    const auto [s0, s1] = parse_seed_range(a.seeds);
    // --set: values of the same key are alternatives; the runs cover every combination.
    std::map<std::string, std::vector<std::string>> alternatives;
    std::vector<std::string> keys;
    for (const std::string& s : a.sets) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("command line", "--set", "must be key=value, got \"" + s + "\"");
      const std::string key = s.substr(0, eq);
      if (!alternatives.count(key)) keys.push_back(key);
      alternatives[key].push_back(s);
    }
    std::vector<std::vector<std::string>> combos{{}};
    for (const std::string& k : keys) {
      std::vector<std::vector<std::string>> next;
      for (const auto& c : combos)
        for (const std::string& v : alternatives[k]) {
          auto d = c;
          d.push_back(v);
          next.push_back(d);
        }
      combos = std::move(next);
    }
    std::vector<SweepRun> runs;
    for (const auto& combo : combos) {
      nlohmann::json doc = base_doc;
      std::string settings;
      for (const std::string& s : combo) {
        apply_override(doc, s, a.scenario);
        settings += (settings.empty() ? "" : ";") + s;
      }
      for (std::uint64_t seed = s0;; ++seed) {
        SweepRun r;
        r.seed = seed;
        r.settings = settings;
        r.doc = doc;
        r.doc["seed"] = seed;
        r.scenario = scenario_from_json(r.doc, a.scenario);  // validate before anything runs
        runs.push_back(std::move(r));
        if (seed == s1) break;  // s1 may be 2^64−1
      }
    }
    std::filesystem::create_directories(a.out);
    std::atomic<std::size_t> next{0}, done{0};
    std::mutex print;
    auto worker = [&] {
      for (std::size_t k = next++; k < runs.size(); k = next++) {
        SweepRun& r = runs[k];
        RunOptions opt;
        opt.quiet = true;
        if (a.keep_runs)
          opt.out_dir = a.out + "/runs/" + std::to_string(k) + "_seed" + std::to_string(r.seed);
        opt.command_line = command_line;
        try {
          r.result = run_scenario(r.scenario, r.doc, opt);
        } catch (const std::exception& e) {
          r.error = e.what();
        }
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "[%zu/%zu] seed %llu%s%s: %s (t = %.1f s, %.2f s wall)\n", ++done,
                     runs.size(), static_cast<unsigned long long>(r.seed),
                     r.settings.empty() ? "" : " ", r.settings.c_str(),
                     r.error.empty() ? outcome_name(r.result.outcome) : "error", r.result.t_end,
                     r.result.wall_s);
      }
    };
    const int jobs = std::max(1, std::min<int>(a.jobs, static_cast<int>(runs.size())));
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();

    std::ostringstream csv;
    csv << "seed,outcome,breached,herded,crossings,t_end,wall_s"
        << (keys.empty() ? "" : ",settings") << "\n";
    std::map<std::string, int> outcomes;
    int errors = 0;
    double t_sum = 0;
    for (const SweepRun& r : runs) {
      const std::string oc = r.error.empty() ? outcome_name(r.result.outcome) : "error";
      ++outcomes[oc];
      errors += !r.error.empty();
      t_sum += r.result.t_end;
      char line[256];
      std::snprintf(line, sizeof line, "%llu,%s,%d,%d,%d,%.3f,%.3f",
                    static_cast<unsigned long long>(r.seed), oc.c_str(), r.result.figures.breached,
                    r.result.figures.herded, r.result.figures.string_crossings, r.result.t_end,
                    r.result.wall_s);
      csv << line << (keys.empty() ? "" : ",\"" + r.settings + "\"") << "\n";
    }
    write_file_atomic(a.out + "/results.csv", csv.str());
    nlohmann::json summary = {{"scenario", base.name},
                              {"runs", runs.size()},
                              {"seeds", {s0, s1}},
                              {"outcomes", outcomes},
                              {"errors", errors},
                              {"mean_t_end", runs.empty() ? 0.0 : t_sum / runs.size()},
                              {"command_line", command_line}};
    write_file_atomic(a.out + "/summary.json", summary.dump(2) + "\n");
    std::fprintf(stderr, "sweep: %zu runs -> %s/results.csv\n", runs.size(), a.out.c_str());
    return errors ? 1 : 0;
  } catch (const InputError& e) {
    return report_input_error(e);
  }
}

}  // namespace

void register_run(CLI::App& app, int& status) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "Run a scenario and write its outputs");
  sub->add_option("scenario", args->scenario, "Scenario file (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", args->out, "Output folder (default out/<scenario name>)");
  auto* r = sub->add_flag("--render", args->render, "Write PNG frames (and video.mp4 with ffmpeg)");
  sub->add_flag("--no-render", args->no_render, "Do not render")->excludes(r);
  sub->add_option("--width", args->width, "Frame width [px] (even)")->check(CLI::PositiveNumber);
  sub->add_option("--height", args->height, "Frame height [px] (even)")->check(CLI::PositiveNumber);
  sub->add_option("--fps", args->fps, "Frames per simulated second")->check(finite_positive());
  add_video_options(*sub, args->video_speed, args->view);
  sub->add_option("--seed", args->seed, "Override the scenario seed (0..2^64-1)");
  sub->add_option("--t-max", args->t_max, "Override time.t_max [s]")->check(finite_positive());
  sub->add_option("--log-every", args->log_every, "Override time.log_every [steps]")
      ->check(CLI::PositiveNumber);
  sub->add_option("--set", args->sets, "key=value override of a scenario key (repeatable)");
  sub->add_flag("--profile", args->profile, "Print the time spent in each tick stage");
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->add_option("--defenders", args->defenders,
                  "Defender controller: " + controller_names_list(Team::defender) +
                      " (default: the scenario's controllers.defenders)");
  sub->add_option("--attackers", args->attackers,
                  "Attacker controller: " + controller_names_list(Team::attacker) +
                      " (default: the scenario's controllers.attackers)");
  sub->add_option("--controllers", args->controllers,
                  "Both teams by one name: the defenders NAME, the attackers NAME when registered "
                  "for them (plain), else the scenario's");
  sub->callback([args, &status] { status = do_run(*args, invocation()); });
}

void register_validate(CLI::App& app, int& status) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("validate", "Check a scenario file (exit 0 valid, 2 invalid)");
  sub->add_option("scenario", *path, "Scenario file (JSON)")->required();
  sub->callback([path, &status] {
    try {
      const Scenario s = load_scenario_file(*path);
      std::printf("%s: valid (%d attackers, %d defenders, %zu split-plan entries)\n", path->c_str(),
                  s.num_attackers(), s.num_defenders(), s.attackers.split_plan.size());
      status = 0;
    } catch (const InputError& e) {
      status = report_input_error(e);
    }
  });
}

void register_sweep(CLI::App& app, int& status) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sub =
      app.add_subcommand("sweep", "Run a scenario over a range of seeds (and settings)");
  sub->add_option("scenario", args->scenario, "Scenario file (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--seeds", args->seeds, "Seed range A..B")->required();
  sub->add_option("--jobs", args->jobs, "Parallel runs")->check(CLI::PositiveNumber);
  sub->add_option("--set", args->sets,
                  "key=value override; several values of one key are swept as alternatives");
  sub->add_option("--out", args->out, "Output folder (results.csv, summary.json)")->required();
  sub->add_flag("--keep-runs", args->keep_runs,
                "Also keep each run's full outputs under DIR/runs/");
  sub->callback([args, &status] { status = do_sweep(*args, invocation()); });
}

}  // namespace stringnet::cli
