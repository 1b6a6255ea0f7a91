#pragma once
// The output sink registry: name → factory of a RunObserver (observer.hpp) for one run. The
// built-in sinks are registered in sandbox/src/sink_registry.cpp: "summary" (the summary
// collector: splits, assignments, timings), "progress" (the progress line on stderr), "frames"
// (the frame output: PNG frames, video.mp4) and "recorder" (the logs, manifest.json and
// summary.json). run_scenario() (run.hpp) makes the sinks of run_sink_names(): the built-in ones
// its options call for, then those named in RunOptions::sinks (`stringnet run --sink NAME`). A
// program adds its own with register_output_sink() before the run that names it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stringnet/model/scenario.hpp"
#include "stringnet/sandbox/observer.hpp"
#include "stringnet/sandbox/run.hpp"

namespace stringnet {

/// What a sink is made from: the run it observes.
struct SinkContext {
  std::string dir;  // the folder to write into (the run folder's temporary folder, moved into
                    // RunOptions::out_dir at the end: run_folder.hpp); empty: no files
  const Scenario& scenario;
  const nlohmann::json& doc;  // the scenario document as loaded
  const RunOptions& options;  // frame size, fps, quiet, the recorder's log files, ...
};

/// Makes the sink for one run; nullptr when it has nothing to do in that run (the frames and the
/// recorder without a folder).
using OutputSinkFactory = std::function<std::unique_ptr<RunObserver>(const SinkContext&)>;

/// Registers `make` under `name`; false (and nothing changed) when the name is taken.
bool register_output_sink(const std::string& name, OutputSinkFactory make);

/// The sink registered under `name`, made for `context` (nullptr: nothing to do in this run).
/// Throws InputError("run options", "sinks", ...) listing the known names when `name` is unknown.
std::unique_ptr<RunObserver> make_output_sink(const std::string& name, const SinkContext& context);

/// The registered names, the built-in ones first, then in the order registered.
std::vector<std::string> output_sink_names();

/// "a | b | c" of output_sink_names(), for messages and help texts.
std::string output_sink_names_list();

/// Throws InputError(file, field, ...) listing the known names unless `name` is registered.
void check_output_sink(const std::string& name, const std::string& file, const std::string& field);

/// The sinks run_scenario() makes for `options`, in the order they end: "summary"; "progress"
/// unless quiet; "frames" with render and an out_dir; then RunOptions::sinks in their order (a
/// name already on, once); "recorder" last with an out_dir (it writes the summary the others add
/// to). Throws InputError("run options", "sinks", ...) for an unknown name in RunOptions::sinks.
std::vector<std::string> run_sink_names(const RunOptions& options);

}  // namespace stringnet
