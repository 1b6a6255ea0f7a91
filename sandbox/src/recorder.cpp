#include "stringnet/sandbox/recorder.hpp"

#include <algorithm>
#include <charconv>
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

/// Appends x as printf's "%.*f" would write it (std::to_chars is specified so), without the
/// format parsing: the logs are the largest part of a logged run's output.
void put_fixed(std::string& out, double x, int decimals) {
  char buf[400];  // the longest fixed form of a double (309 digits) with sign, point and decimals
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, decimals);
  out.append(buf, r.ptr);
}

void put_int(std::string& out, int v) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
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
  strings_ = open_log(open, dir_ + "/strings.csv", "t,a,b,length,tension\n");
  contacts_ = open_log(open, dir_ + "/contacts.csv", "t,attacker,a,b,x,y,normal_impulse\n");
  events_ = open_log(open, dir_ + "/events.jsonl", nullptr);
}

void Recorder::log_state(const Snapshot& snap) {
  // Fixed decimals: 0.1 mm, 0.1 mm/s; enough for the checks and bit-identical run to run. The
  // rows "%.3f,%d,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%s" and "%.3f,%d,%d,%.4f,%.3f" of a
  // snapshot are formatted into one buffer each and written at once.
  std::string& out = line_buffer_;
  out.clear();
  for (const AgentSnapshot& a : snap.agents) {
    put_fixed(out, snap.t, 3);
    out += ',';
    put_int(out, a.id);
    (out += ',') += team_name(a.team);
    for (const double x : {a.r.x, a.r.y, a.v.x, a.v.y, a.u.x, a.u.y}) {
      out += ',';
      put_fixed(out, x, 4);
    }
    out += ',';
    put_int(out, a.group.value_or(-1));  // -1: none (docs/outputs.md)
    ((out += ',') += logged_phase(a)) += '\n';
  }
  trajectory_->write(out);
  out.clear();
  for (std::size_t k = 0; k < snap.strings.size(); ++k) {
    const StringLink& l = snap.strings[k];
    const StringLoad load = k < snap.string_loads.size() ? snap.string_loads[k] : StringLoad{};
    put_fixed(out, snap.t, 3);
    out += ',';
    put_int(out, l.a);
    out += ',';
    put_int(out, l.b);
    out += ',';
    put_fixed(out, load.length, 4);  // 0.1 mm
    out += ',';
    put_fixed(out, load.tension, 3);  // 1 mN
    out += '\n';
  }
  if (!out.empty()) strings_->write(out);
}

void Recorder::log_contacts(double t, const std::vector<StringContact>& contacts) {
  // "%.3f,%d,%d,%d,%.4f,%.4f,%.6f": the normal impulse to 1 µN·s (a tick's impulse is small).
  std::string& out = line_buffer_;
  out.clear();
  for (const StringContact& c : contacts) {
    put_fixed(out, t, 3);
    for (const int id : {c.attacker, c.string.a, c.string.b}) {
      out += ',';
      put_int(out, id);
    }
    for (const double x : {c.point.x, c.point.y}) {
      out += ',';
      put_fixed(out, x, 4);
    }
    out += ',';
    put_fixed(out, c.normal_impulse, 6);
    out += '\n';
  }
  if (!out.empty()) contacts_->write(out);
}

void Recorder::log_events(const EventLog& events) {
  for (const Event& e : events) events_->write(event_json(e).dump() + "\n");
}

void Recorder::finish(const nlohmann::json& summary, const nlohmann::json& manifest) {
  for (LogFile* f : {trajectory_.get(), strings_.get(), contacts_.get(), events_.get()}) f->close();
  write_file_atomic(dir_ + "/manifest.json", manifest.dump(2) + "\n");
  write_file_atomic(dir_ + "/summary.json", summary.dump(2) + "\n");
}

void Recorder::begin(const Simulation& sim) { log_state(sim.snapshot()); }

void Recorder::event(const Event& e) { log_events({e}); }

void Recorder::tick(const Simulation& sim) {
  log_contacts(sim.time(), sim.string_contacts());
  if (sim.steps() % log_every_ == 0 || sim.finished()) log_state(sim.snapshot());
}

void Recorder::end(const Simulation& /*sim*/, RunRecord& record) {
  finish(record.summary, record.manifest);
}

}  // namespace stringnet
