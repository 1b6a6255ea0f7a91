#pragma once
// The recorder: one folder per run (docs/outputs.md): trajectory.csv, strings.csv,
// contacts.csv, events.jsonl while running; summary.json and manifest.json at the end (summary
// last, written under a temporary name and renamed, so a killed run never leaves a summary that
// looks complete). As a RunObserver it logs the state every `log_every` ticks (and at the first and
// last), the attacker–string contacts of every tick, each event, and writes the run record at the
// end. A write that fails (a full disk) throws WriteError naming the file and the reason
// (log_file.hpp: the writer seam).
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "stringnet/model/event.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/snapshot.hpp"
#include "stringnet/sandbox/log_file.hpp"
#include "stringnet/sandbox/observer.hpp"
#include "stringnet/sandbox/simulation.hpp"

namespace stringnet {

class Recorder final : public RunObserver {
 public:
  /// Creates `dir` (and parents) and opens the logs. Writes the resolved scenario document to
  /// DIR/scenario.json (so `stringnet render DIR` can re-render without the original file).
  /// The logs are opened through `open` (default: stdio files).
  Recorder(const std::string& dir, const nlohmann::json& scenario_doc, int log_every = 1,
           const LogFileFactory& open = open_stdio_log);
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Appends one logged time: a trajectory row per agent and a strings row per string.
  void log_state(const Snapshot& snap);
  /// Appends one tick's attacker–string contacts (contacts.csv), one row each.
  void log_contacts(double t, const std::vector<StringContact>& contacts);
  /// Appends events, one JSON object per line.
  void log_events(const EventLog& events);
  /// Closes the logs and writes manifest.json, then summary.json (last).
  void finish(const nlohmann::json& summary, const nlohmann::json& manifest);

  const std::string& dir() const { return dir_; }

  void begin(const Simulation& sim) override;
  void event(const Event& e) override;
  void tick(const Simulation& sim) override;
  void end(const Simulation& sim, RunRecord& record) override;

 private:
  std::string dir_;
  int log_every_ = 1;  // [ticks]
  std::unique_ptr<LogFile> trajectory_, strings_, contacts_, events_;
  std::string line_buffer_;  // one snapshot's rows, formatted before they are written
};

/// Writes `text` to `path` atomically (temporary name, then rename); throws WriteError.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace stringnet
