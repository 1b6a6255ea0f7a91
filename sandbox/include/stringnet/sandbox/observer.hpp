#pragma once
// The output seam: a run's outputs are observers of the loop. run_scenario() (run.hpp) ticks the
// simulation and notifies each observer: begin() once at t = 0, then after every tick event() for
// each event of the tick and tick(), and end() once when the outcome is decided. The built-in
// observers are the summary collector, the progress line, the frame sink (PNG frames,
// video.mp4) and the recorder (trajectory.csv, strings.csv, events.jsonl, summary.json,
// manifest.json), which ends last so that the summary it writes holds what the others added;
// each is an output sink registered by name (sink_registry.hpp). A new output format is one file:
// a class deriving from RunObserver and its factory, registered with register_output_sink() and
// chosen by name in RunOptions::sinks (or passed as a pointer in RunOptions::observers).
#include <nlohmann/json.hpp>

#include "stringnet/model/event.hpp"

namespace stringnet {

class Simulation;

/// The documents a run ends with; observers add to them in end(), the recorder writes them.
struct RunRecord {
  nlohmann::json summary;   // summary.json
  nlohmann::json manifest;  // manifest.json
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// The run starts (the state at t = 0).
  virtual void begin(const Simulation& /*sim*/) {}
  /// One event of the tick that just ended (called before tick()).
  virtual void event(const Event& /*e*/) {}
  /// A tick ended (sim.finished() on the last one).
  virtual void tick(const Simulation& /*sim*/) {}
  /// The run ended; add to `record` what this output reports.
  virtual void end(const Simulation& /*sim*/, RunRecord& /*record*/) {}
};

}  // namespace stringnet
