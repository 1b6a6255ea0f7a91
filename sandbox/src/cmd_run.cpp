// `stringnet run` and `stringnet validate` (docs/cli.md).
#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "stringnet/controllers/registry.hpp"
#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/cli_parse.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/interrupt.hpp"
#include "stringnet/sandbox/log_file.hpp"
#include "stringnet/sandbox/recorder.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/run_folder.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/sink_registry.hpp"

namespace stringnet::cli {

std::string& invocation() {
  static std::string text;
  return text;
}

namespace {

int report_input_error(const InputError& e) {
  std::cerr << "stringnet: " << e.what() << "\n";
  return 2;
}

struct RunArgs {
  std::string scenario;
  std::string out;
  bool render = false, no_render = false;
  // Overrides of the scenario's values (none: the scenario's).
  std::optional<int> width, height;
  std::optional<double> fps;
  std::optional<double> video_speed;
  std::optional<std::string> view;
  std::optional<std::string> seed;     // exact decimal digits (parse_seed)
  std::optional<std::string> threads;  // 1..64 (parse_threads)
  std::optional<double> t_max;
  std::optional<int> log_every;
  bool profile = false, quiet = false;
  std::string controllers, defenders, attackers;  // registered names ("": the scenario's)
  std::vector<std::string> sets;                  // key=value overrides
  std::vector<std::string> sinks;                 // more output sinks by registered name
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

/// The default run folder's name: the scenario name with every character other than letters,
/// digits, '-' and '_' replaced by '_', so that it stays inside out/ (no '/', no "..").
std::string folder_name(const std::string& scenario_name) {
  std::string name = scenario_name.empty() ? "_" : scenario_name;
  for (char& ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (!std::isalnum(c) && c != '-' && c != '_') ch = '_';
  }
  return name;
}

/// An output of the run must not replace the scenario file (`--out` its own folder).
void refuse_overwriting_input(const std::string& scenario_path, const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path in = fs::weakly_canonical(scenario_path);
  if (fs::weakly_canonical(out) == in.parent_path() && is_run_output(in.filename().string()))
    throw InputError(scenario_path, "--out",
                     "the run would overwrite this scenario file with its " +
                         in.filename().string() + "; choose another --out");
}

int do_run(const RunArgs& a, const std::string& command_line) {
  try {
    const int threads = a.threads ? parse_threads(*a.threads, "--threads") : 1;
    for (const std::string& name : a.sinks) check_output_sink(name, "command line", "--sink");
    if (a.no_render && std::find(a.sinks.begin(), a.sinks.end(), "frames") != a.sinks.end())
      throw InputError("command line", "--sink", "frames contradicts --no-render");
    auto [scenario, doc] = load_scenario_document(a.scenario);
    if (a.seed) doc["seed"] = parse_seed(*a.seed, "--seed");
    if (a.t_max) doc["time"]["t_max"] = *a.t_max;
    if (a.log_every) doc["time"]["log_every"] = *a.log_every;
    const bool video = apply_video_options(doc, a.video_speed, a.view);
    for (const std::string& kv : a.sets) apply_override(doc, kv, a.scenario);
    const bool chosen = choose_controllers(a, doc);
    if (a.seed || a.t_max || a.log_every || video || !a.sets.empty() || chosen)
      scenario = scenario_from_json(doc, a.scenario);
    // Test hook of the sweep's error rows (docs/evaluation.md): abort when the seed matches.
    if (const char* abort_seed = std::getenv("STRINGNET_ABORT_SEED");
        abort_seed && std::to_string(scenario.seed) == abort_seed)
      std::abort();
    RunOptions opt;
    opt.out_dir = a.out.empty() ? "out/" + folder_name(scenario.name) : a.out;
    refuse_overwriting_input(a.scenario, opt.out_dir);
    opt.render = a.render || (scenario.render.enabled && !a.no_render);
    opt.width = a.width.value_or(scenario.render.width);
    opt.height = a.height.value_or(scenario.render.height);
    opt.fps = a.fps.value_or(scenario.render.fps);
    check_frame_limits(opt.width, opt.height, opt.fps, "command line",
                       {"--width", "--height", "--fps"});
    if (opt.width % 2 || opt.height % 2)
      throw InputError("command line", "--width/--height",
                       "must be even (H.264 yuv420p), got " + std::to_string(opt.width) + "x" +
                           std::to_string(opt.height));
    opt.sinks = a.sinks;
    opt.profile = a.profile;
    opt.threads = threads;
    opt.quiet = a.quiet;
    opt.command_line = command_line;
    install_interrupt_handlers();
    const RunResult r = run_scenario(scenario, doc, opt);
    if (r.outcome == Outcome::error) {
      std::fprintf(stderr, "stringnet: %s: %s -> %s (summary outcome error)\n",
                   scenario.name.c_str(), r.error.c_str(), opt.out_dir.c_str());
      return 1;
    }
    // Interrupted in the loop (outcome interrupted) or while the video was encoded (ffmpeg
    // stopped, the outcome as decided).
    if (const int sig = interrupt_signal()) {
      std::fprintf(stderr, "stringnet: %s: interrupted by %s at t = %.2f s (%s) -> %s\n",
                   scenario.name.c_str(), sig == SIGTERM ? "SIGTERM" : "SIGINT", r.t_end,
                   outcome_name(r.outcome), opt.out_dir.c_str());
      return 128 + sig;
    }
    if (!a.quiet)
      std::fprintf(
          stderr, "%s: %s at t = %.2f s (%lld steps, %.2f s wall, %.0fx real time) -> %s\n",
          scenario.name.c_str(), outcome_name(r.outcome), r.t_end, static_cast<long long>(r.steps),
          r.wall_s, r.t_end / std::max(r.wall_s, 1e-9), opt.out_dir.c_str());
    return 0;
  } catch (const InputError& e) {
    return report_input_error(e);
  } catch (const WriteError& e) {
    std::fprintf(stderr, "stringnet: %s; the run stopped, %s keeps the previous run's files\n",
                 e.what(), (a.out.empty() ? std::string("its folder") : a.out).c_str());
    return 1;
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
  sub->add_option("--sink", args->sinks,
                  "One more output sink, by registered name: " + output_sink_names_list() +
                      " (repeatable; frames is --render; the built-in ones the run needs stay on)");
  sub->add_flag("--profile", args->profile, "Print the time spent in each tick stage");
  sub->add_option("--threads", args->threads,
                  "Threads of the attacker control, 1..64 (default 1; the results do not depend "
                  "on it)");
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

}  // namespace stringnet::cli
