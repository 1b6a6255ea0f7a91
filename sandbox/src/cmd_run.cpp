// `stringnet run` and `stringnet validate` (SPEC "The command line").
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "stringnet/sandbox/cli.hpp"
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
  long long seed = -1;
  double t_max = -1;
  int log_every = -1;
  bool profile = false, quiet = false;
  std::string controllers = "stringnet";
  std::vector<std::string> sets;  // key=value overrides
};

int do_run(const RunArgs& a, const std::string& command_line) {
  try {
    auto [scenario, doc] = load_with_document(a.scenario);
    if (a.seed >= 0) doc["seed"] = a.seed;
    if (a.t_max > 0) doc["time"]["t_max"] = a.t_max;
    if (a.log_every > 0) doc["time"]["log_every"] = a.log_every;
    apply_video_options(doc, a.video_speed, a.view);
    for (const std::string& kv : a.sets) apply_override(doc, kv, a.scenario);
    if (a.seed >= 0 || a.t_max > 0 || a.log_every > 0 || a.video_speed > 0 || !a.view.empty() ||
        !a.sets.empty())
      scenario = scenario_from_json(doc, a.scenario);
    // Test hook of the sweep's error rows (docs/evaluation.md): abort when the seed matches.
    if (const char* abort_seed = std::getenv("STRINGNET_ABORT_SEED");
        abort_seed && std::to_string(scenario.seed) == abort_seed)
      std::abort();
    RunOptions opt;
    opt.out_dir = a.out.empty() ? "out/" + scenario.name : a.out;
    opt.render = a.render || (scenario.render.enabled && !a.no_render);
    opt.width = a.width > 0 ? a.width : scenario.render.width;
    opt.height = a.height > 0 ? a.height : scenario.render.height;
    opt.fps = a.fps > 0 ? a.fps : scenario.render.fps;
    if (opt.width % 2 || opt.height % 2)
      throw InputError("command line", "--width/--height",
                       "must be even (H.264 yuv420p), got " + std::to_string(opt.width) + "x" +
                           std::to_string(opt.height));
    opt.profile = a.profile;
    opt.quiet = a.quiet;
    opt.controllers = a.controllers;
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
  sub->add_option("--fps", args->fps, "Frames per simulated second")->check(CLI::PositiveNumber);
  add_video_options(*sub, args->video_speed, args->view);
  sub->add_option("--seed", args->seed, "Override the scenario seed")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--t-max", args->t_max, "Override time.t_max [s]")->check(CLI::PositiveNumber);
  sub->add_option("--log-every", args->log_every, "Override time.log_every [steps]")
      ->check(CLI::PositiveNumber);
  sub->add_option("--set", args->sets, "key=value override of a scenario key (repeatable)");
  sub->add_flag("--profile", args->profile, "Print the time spent in each tick stage");
  sub->add_flag("--quiet", args->quiet, "No progress on stderr");
  sub->add_option("--controllers", args->controllers, "stringnet (default) or plain")
      ->check(CLI::IsMember({"stringnet", "plain"}));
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
