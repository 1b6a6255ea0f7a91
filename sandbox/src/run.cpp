#include "stringnet/sandbox/run.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "stringnet/controllers/versions.hpp"
#include "stringnet/model/random.hpp"
#include "stringnet/physics/world.hpp"
#include "stringnet/render/frame_sink.hpp"
#include "stringnet/sandbox/recorder.hpp"

namespace stringnet {

namespace {

double round_to(double x, double q) { return std::round(x / q) * q; }

nlohmann::json summary_of(const Simulation& sim, double wall_s) {
  const Scenario& sc = sim.scenario();
  const RunFigures& f = sim.figures();
  nlohmann::json s;
  s["scenario"] = sc.name;
  s["seed"] = sc.seed;
  s["sim_time_s"] = round_to(sim.time(), 1e-6);
  s["steps"] = sim.steps();
  s["wall_time_s"] = wall_s;
  s["outcome"] = outcome_name(sim.outcome());
  s["attackers"] = {{"total", sc.num_attackers()}, {"breached", f.breached}, {"herded", f.herded}};
  s["defenders"] = sc.num_defenders();
  s["string_crossings"] = f.string_crossings;
  s["max_string_length"] = f.max_string_length;
  s["string_limit"] = sc.strings.max_length;
  s["critical_ratios"] = {{"defender_defender", f.ratio_dd},
                          {"defender_attacker", f.ratio_da},
                          {"attacker_attacker", f.ratio_aa}};
  s["max_speed_ratio"] = {{"attacker", f.max_speed_ratio_attacker},
                          {"defender", f.max_speed_ratio_defender}};
  s["max_control"] = {{"attacker", f.max_u_attacker}, {"defender", f.max_u_defender}};
  s["nonfinite_states"] = f.nonfinite_states;
  s["attach_rejected"] = f.attach_rejected;
  // Per group: the phases it went through, in order, with the time each started.
  nlohmann::json groups = nlohmann::json::object();
  for (const PhaseMark& m : sim.phase_marks())
    groups[std::to_string(m.group)].push_back(
        {{"phase", phase_name(m.phase)}, {"t", round_to(m.t, 1e-3)}});
  s["phase_timeline"] = groups;
  return s;
}

void collect_summary_events(const EventLog& events, nlohmann::json& s) {
  for (const Event& e : events) {
    const double t = round_to(e.t, 1e-3);
    if (e.type == "swarm_split") {
      nlohmann::json j = e.data;
      j["t"] = t;
      j["sizes"] = nlohmann::json::array();
      for (const auto& c : e.data.value("children", nlohmann::json::array()))
        j["sizes"].push_back(c.value("size", 0));
      s["splits"].push_back(j);
    } else if (e.type == "split") {
      nlohmann::json j = e.data;
      j["t"] = t;
      s["attacker_splits"].push_back(j);
    } else if (e.type == "assignment") {
      nlohmann::json j = e.data;
      j["t"] = t;
      s["assignments"].push_back(j);
    }
  }
}

}  // namespace

std::string hash_hex(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return buf;
}

RunResult run_scenario(const Scenario& scenario, const nlohmann::json& doc,
                       const RunOptions& options, std::unique_ptr<Controller> attackers,
                       std::unique_ptr<Controller> defenders) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!attackers || !defenders) {
    auto made = make_controllers(scenario, options.controllers);
    if (!attackers) attackers = std::move(made.first);
    if (!defenders) defenders = std::move(made.second);
  }
  Simulation sim(scenario, std::move(attackers), std::move(defenders));
  sim.set_profiling(options.profile);
  std::unique_ptr<Recorder> rec;
  if (!options.out_dir.empty()) rec = std::make_unique<Recorder>(options.out_dir, doc);
  std::unique_ptr<render::FrameSink> frames;
  if (options.render && !options.out_dir.empty()) {
    frames = std::make_unique<render::FrameSink>(options.out_dir, scenario, options.width,
                                                 options.height);
    if (!frames->enabled() && !options.quiet)
      std::fprintf(stderr, "stringnet: built without OSMesa (STRINGNET_RENDER=OFF): no frames\n");
  }
  // A frame every 1/fps simulated seconds, the first at t = 0 (ticks are counted, not
  // accumulated, so the frame times do not drift).
  const double frame_dt = 1.0 / options.fps;
  std::int64_t frames_added = 0;
  auto maybe_frame = [&] {
    if (!frames) return;
    if (sim.time() + 0.5 * scenario.dt >= frames_added * frame_dt || sim.finished()) {
      frames->add(sim.snapshot());
      ++frames_added;
    }
  };

  nlohmann::json summary_events;
  summary_events["splits"] = nlohmann::json::array();
  summary_events["attacker_splits"] = nlohmann::json::array();
  summary_events["assignments"] = nlohmann::json::array();

  const int log_every = std::max(1, scenario.log_every);
  if (rec) rec->log_state(sim.snapshot());
  maybe_frame();
  double next_progress = 0.0;
  while (!sim.finished()) {
    sim.tick();
    collect_summary_events(sim.tick_events(), summary_events);
    if (rec) {
      rec->log_events(sim.tick_events());
      if (sim.steps() % log_every == 0 || sim.finished()) rec->log_state(sim.snapshot());
    }
    maybe_frame();
    if (!options.quiet && sim.time() >= next_progress) {
      std::fprintf(stderr, "\r%s: t = %7.1f s  breached %d  herded %d/%d", scenario.name.c_str(),
                   sim.time(), sim.figures().breached, sim.figures().herded,
                   scenario.num_attackers());
      next_progress += 10.0;
    }
  }
  if (!options.quiet) std::fprintf(stderr, "\n");
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  RunResult result;
  result.outcome = sim.outcome();
  result.figures = sim.figures();
  result.t_end = sim.time();
  result.steps = sim.steps();
  result.wall_s = wall_s;
  result.summary = summary_of(sim, wall_s);
  for (const char* k : {"splits", "attacker_splits", "assignments"})
    result.summary[k] = summary_events[k];
  const StageProfile& p = sim.profile();
  if (options.profile) {
    result.summary["profile_s"] = {{"observe", p.observe},   {"perceive", p.perceive},
                                   {"allocate", p.allocate}, {"control", p.control},
                                   {"act", p.act},           {"step", p.step},
                                   {"record", p.record}};
    std::fprintf(stderr,
                 "profile [s]: observe %.3f perceive %.3f allocate %.3f control %.3f act %.3f "
                 "step %.3f record %.3f (total %.3f, wall %.3f)\n",
                 p.observe, p.perceive, p.allocate, p.control, p.act, p.step, p.record, p.total(),
                 wall_s);
  }
  std::string renderer = "none";
  if (frames) {
    const render::FrameStats fs = frames->finish();
    renderer = frames->renderer();
    const double speed = scenario.render.video_speed;
    const double rate = render::video_frame_rate(options.fps, speed);
    result.summary["render"] = {{"frames", fs.frames},
                                {"width", fs.width},
                                {"height", fs.height},
                                {"frames_per_sim_second", options.fps},
                                {"frames_written_per_wall_second", fs.frames_per_wall_second},
                                {"video_speed", speed},
                                {"video_frame_rate", rate},
                                {"video_duration_s", fs.frames / rate}};
    if (frames->enabled()) {
      const render::VideoResult v = render::encode_video(options.out_dir, options.fps, speed);
      result.summary["render"]["video"] = v.encoded ? "video.mp4" : "";
      if (!v.encoded && !options.quiet)
        std::fprintf(stderr, "stringnet: no video: %s\n", v.message.c_str());
    }
  }
  if (rec) {
    nlohmann::json manifest;
    manifest["project"] = {{"name", "stringnet"}, {"version", STRINGNET_VERSION}};
    manifest["box2d"] = physics::box2d_version();
    manifest["glpk"] = glpk_version();
    manifest["renderer"] = renderer;
    manifest["scenario"] = {{"name", scenario.name},
                            {"file", scenario.source_path},
                            {"hash_fnv1a64", hash_hex(doc.dump())}};
    manifest["seed"] = scenario.seed;
    manifest["command_line"] = options.command_line;
    manifest["final_state_hash"] = hash_hex(std::to_string(sim.state_hash()));
    rec->finish(result.summary, manifest);
  }
  return result;
}

}  // namespace stringnet
