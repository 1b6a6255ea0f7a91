#include "stringnet/sandbox/recorder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "stringnet/sandbox/event_json.hpp"
#include "stringnet/sandbox/simulation.hpp"

namespace stringnet {

namespace fs = std::filesystem;

namespace {

std::FILE* open_log(const std::string& path, const char* header) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  if (header) std::fputs(header, f);
  return f;
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

Recorder::Recorder(const std::string& dir, const nlohmann::json& scenario_doc, int log_every)
    : dir_(dir), log_every_(std::max(1, log_every)) {
  fs::create_directories(dir_);
  // A previous run's summary in the same folder must not survive next to new logs.
  fs::remove(dir_ + "/summary.json");
  write_file_atomic(dir_ + "/scenario.json", scenario_doc.dump(2) + "\n");
  trajectory_ = open_log(dir_ + "/trajectory.csv", "t,id,team,x,y,vx,vy,ux,uy,group,phase\n");
  strings_ = open_log(dir_ + "/strings.csv", "t,a,b\n");
  events_ = open_log(dir_ + "/events.jsonl", nullptr);
}

Recorder::~Recorder() {
  for (std::FILE* f : {trajectory_, strings_, events_})
    if (f) std::fclose(f);
}

void Recorder::log_state(const Snapshot& snap) {
  // Fixed decimals: 0.1 mm, 0.1 mm/s; enough for the checks and bit-identical run to run.
  for (const AgentSnapshot& a : snap.agents)
    std::fprintf(trajectory_, "%.3f,%d,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%s\n", snap.t, a.id,
                 team_name(a.team), a.r.x, a.r.y, a.v.x, a.v.y, a.u.x, a.u.y, a.group,
                 phase_name(a.phase));
  for (const StringLink& l : snap.strings) std::fprintf(strings_, "%.3f,%d,%d\n", snap.t, l.a, l.b);
}

void Recorder::log_events(const EventLog& events) {
  for (const Event& e : events) {
    const std::string line = event_json(e).dump() + "\n";
    std::fputs(line.c_str(), events_);
  }
}

void Recorder::finish(const nlohmann::json& summary, const nlohmann::json& manifest) {
  for (std::FILE** f : {&trajectory_, &strings_, &events_}) {
    if (*f && std::fclose(*f) != 0) throw std::runtime_error("cannot finish the logs in " + dir_);
    *f = nullptr;
  }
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
