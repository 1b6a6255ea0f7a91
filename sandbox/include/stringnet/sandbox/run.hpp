#pragma once
// Running one scenario with its outputs: the driver behind `stringnet run` and `stringnet sweep`.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stringnet/controllers/controller.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/sandbox/log_file.hpp"
#include "stringnet/sandbox/observer.hpp"
#include "stringnet/sandbox/simulation.hpp"

namespace stringnet {

struct RunOptions {
  std::string out_dir;                        // empty: no files written (else run_folder.hpp)
  bool render = false;                        // write frames (and a video when ffmpeg exists)
  int width = 1280, height = 720;             // frame size [px], even
  double fps = 10.0;                          // frames per simulated second
  bool profile = false;                       // print the stage profile to stderr
  int threads = 1;                            // threads of the controllers' act() (1..64:
                                              // Simulation::set_threads; same results)
  bool quiet = false;                         // no progress on stderr
  std::string command_line;                   // for the manifest
  LogFileFactory log_files = open_stdio_log;  // how the recorder opens its logs
  std::vector<std::string> sinks;             // more outputs by registered name
                                              // (sink_registry.hpp: run_sink_names)
  std::vector<RunObserver*> observers;        // more outputs (not owned), notified after the
                                              // named ones and before the recorder
};

struct RunResult {
  Outcome outcome = Outcome::running;
  std::string error;  // with Outcome::error: the agent, the time and the stage
  RunFigures figures;
  double t_end = 0.0;  // [s]
  std::int64_t steps = 0;
  double wall_s = 0.0;     // [s]
  nlohmann::json summary;  // the summary.json document
};

/// Runs a validated scenario to its end, or to the tick in which SIGINT/SIGTERM arrived
/// (interrupt.hpp: Outcome::interrupted). A write failure throws WriteError, leaving out_dir as it
/// was; a locked out_dir throws InputError. `doc` is the scenario document as loaded (copied to
/// DIR/scenario.json). The outputs are the sinks of run_sink_names(options) (sink_registry.hpp),
/// with options.observers before the recorder; an unknown sink name throws InputError before any
/// folder is made; threads outside 1..64 throw InputError("run options", "threads", ...). Custom
/// controllers may be passed (nullptr: the scenario's, by name).
RunResult run_scenario(const Scenario& scenario, const nlohmann::json& doc,
                       const RunOptions& options, std::unique_ptr<Controller> attackers = nullptr,
                       std::unique_ptr<Controller> defenders = nullptr);

/// 64-bit FNV-1a of a text, as 16 hex digits (the scenario hash of the manifest).
std::string hash_hex(const std::string& text);

}  // namespace stringnet
