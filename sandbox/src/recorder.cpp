#include "stringnet/sandbox/recorder.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "stringnet/sandbox/event_json.hpp"
#include "stringnet/sandbox/simulation.hpp"

namespace stringnet {

namespace fs = std::filesystem;

namespace {

std::unique_ptr<LogFile> open_log(const LogFileFactory& open, const std::string& path,
                                  const char* header) {
  std::unique_ptr<LogFile> f = open(path);
  if (header) f->write(header);
  return f;
}

/// Appends printf-formatted text to `out`.
template <class... Args>
void append(std::string& out, const char* format, Args... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, format, args...);
  if (n < 0) return;
  if (static_cast<std::size_t>(n) < sizeof buf) {
    out.append(buf, static_cast<std::size_t>(n));
    return;
  }
  const std::size_t at = out.size();  // a long row (huge coordinates): format in place
  out.resize(at + static_cast<std::size_t>(n) + 1);
  std::snprintf(&out[at], static_cast<std::size_t>(n) + 1, format, args...);
  out.resize(at + static_cast<std::size_t>(n));
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::unique_ptr<LogFile> f = open_stdio_log(tmp);
  try {
    f->write(text);
    f->close();
  } catch (const WriteError&) {
    f.reset();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path);
}

Recorder::Recorder(const std::string& dir, const nlohmann::json& scenario_doc, int log_every,
                   const LogFileFactory& open)
    : dir_(dir), log_every_(std::max(1, log_every)) {
  fs::create_directories(dir_);
  // A previous run's summary in the same folder must not survive next to new logs.
  fs::remove(dir_ + "/summary.json");
  write_file_atomic(dir_ + "/scenario.json", scenario_doc.dump(2) + "\n");
  trajectory_ = open_log(open, dir_ + "/trajectory.csv", "t,id,team,x,y,vx,vy,ux,uy,group,phase\n");
  strings_ = open_log(open, dir_ + "/strings.csv", "t,a,b\n");
  events_ = open_log(open, dir_ + "/events.jsonl", nullptr);
}

void Recorder::log_state(const Snapshot& snap) {
  // Fixed decimals: 0.1 mm, 0.1 mm/s; enough for the checks and bit-identical run to run.
  std::string rows;
  for (const AgentSnapshot& a : snap.agents)
    append(rows, "%.3f,%d,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%s\n", snap.t, a.id,
           team_name(a.team), a.r.x, a.r.y, a.v.x, a.v.y, a.u.x, a.u.y, a.group,
           phase_name(a.phase));
  trajectory_->write(rows);
  rows.clear();
  for (const StringLink& l : snap.strings) append(rows, "%.3f,%d,%d\n", snap.t, l.a, l.b);
  if (!rows.empty()) strings_->write(rows);
}

void Recorder::log_events(const EventLog& events) {
  for (const Event& e : events) events_->write(event_json(e).dump() + "\n");
}

void Recorder::finish(const nlohmann::json& summary, const nlohmann::json& manifest) {
  for (LogFile* f : {trajectory_.get(), strings_.get(), events_.get()}) f->close();
  write_file_atomic(dir_ + "/manifest.json", manifest.dump(2) + "\n");
  write_file_atomic(dir_ + "/summary.json", summary.dump(2) + "\n");
}

void Recorder::begin(const Simulation& sim) { log_state(sim.snapshot()); }

void Recorder::event(const Event& e) { log_events({e}); }

void Recorder::tick(const Simulation& sim) {
  if (sim.steps() % log_every_ == 0 || sim.finished()) log_state(sim.snapshot());
}

void Recorder::end(const Simulation& /*sim*/, RunRecord& record) {
  finish(record.summary, record.manifest);
}

}  // namespace stringnet
