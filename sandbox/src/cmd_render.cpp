// `stringnet render RUN_DIR`: re-renders a recorded run from its logs, without simulating
// (docs/rendering.md). Reads RUN_DIR/scenario.json (the resolved copy the recorder
// writes), trajectory.csv and strings.csv; rebuilds one Snapshot per frame (positions linearly
// interpolated between logged times; swarm circles from the attackers' swarm ids; groups from the
// defenders' group and phase columns); renders them with the FrameSink into DIR/frames/ and
// joins them into DIR/video.mp4 when ffmpeg is on PATH.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stringnet/render/frame_sink.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/cli_parse.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

namespace stringnet::cli {

namespace {

namespace fs = std::filesystem;

/// One logged time of the run.
struct LoggedState {
  double t = 0.0;
  std::vector<AgentSnapshot> agents;  // attackers (by id), then defenders (by id)
  std::vector<StringLink> strings;
  std::vector<StringLoad> string_loads;  // per strings[k]
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

/// Reads a CSV file line by line; messages name the file and the line.
class CsvReader {
 public:
  CsvReader(const fs::path& path, std::string_view header) : file_(path.string()), in_(path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
      throw InputError(file_, "", "is a directory, not a log file (is it a recorded run?)");
    if (!in_) throw InputError(file_, "", "cannot be read (is it a recorded run?)");
    std::string line;
    if (!std::getline(in_, line))
      throw InputError(file_, "line 1", "is empty (expected the header)");
    strip(line);
    if (line != header)
      throw InputError(file_, "line 1",
                       "header is \"" + line + "\", expected \"" + std::string(header) + "\"");
    line_ = 1;
  }

  /// The next non-empty line split at commas, checking the field count; false at the end.
  bool next(std::vector<std::string_view>& fields, std::size_t count) {
    while (std::getline(in_, text_)) {
      ++line_;
      strip(text_);
      if (text_.empty()) continue;
      fields = split(text_);
      if (fields.size() != count)
        fail("has " + std::to_string(fields.size()) + " fields, expected " + std::to_string(count));
      return true;
    }
    return false;
  }

  double number(std::string_view s, const char* column) const {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
      fail(std::string("column ") + column + ": \"" + std::string(s) + "\" is not a finite number");
    return v;
  }

  int integer(std::string_view s, const char* column) const {
    int v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail(std::string("column ") + column + ": \"" + std::string(s) + "\" is not an integer");
    return v;
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(file_, "line " + std::to_string(line_), problem);
  }

 private:
  static void strip(std::string& s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  }
  std::string file_;
  std::ifstream in_;
  std::string text_;
  long line_ = 0;
};

bool agent_order(const AgentSnapshot& a, const AgentSnapshot& b) {
  if (a.team != b.team) return a.team == Team::attacker;
  return a.id < b.id;
}

/// trajectory.csv: t,id,team,x,y,vx,vy,ux,uy,group,phase, rows grouped by t (non-decreasing).
std::vector<LoggedState> read_trajectory(const fs::path& path) {
  CsvReader csv(path, "t,id,team,x,y,vx,vy,ux,uy,group,phase");
  std::vector<LoggedState> states;
  std::vector<std::string_view> f;
  while (csv.next(f, 11)) {
    const double t = csv.number(f[0], "t");
    if (states.empty() || t > states.back().t) {
      states.push_back({t, {}, {}, {}});
    } else if (t < states.back().t) {
      csv.fail("time " + std::string(f[0]) + " goes back (rows must be in time order)");
    }
    AgentSnapshot a;
    a.id = csv.integer(f[1], "id");
    if (a.id < 0) csv.fail("column id: negative id " + std::string(f[1]));
    if (f[2] == "attacker")
      a.team = Team::attacker;
    else if (f[2] == "defender")
      a.team = Team::defender;
    else
      csv.fail("column team: \"" + std::string(f[2]) + "\" is neither attacker nor defender");
    a.r = {csv.number(f[3], "x"), csv.number(f[4], "y")};
    a.v = {csv.number(f[5], "vx"), csv.number(f[6], "vy")};
    a.u = {csv.number(f[7], "ux"), csv.number(f[8], "uy")};
    if (const int group = csv.integer(f[9], "group"); group >= 0) a.group = group;
    a.captured = f[10] == std::string_view(kCapturedPhase);
    if (!a.captured && !f[10].empty()) {  // empty: an attacker, or a defender outside a group
      const auto phase = parse_phase(f[10]);
      if (!phase) csv.fail("column phase: unknown phase \"" + std::string(f[10]) + "\"");
      a.phase = *phase;
    }
    std::vector<AgentSnapshot>& agents = states.back().agents;
    for (const AgentSnapshot& b : agents)
      if (b.team == a.team && b.id == a.id)
        csv.fail(std::string(team_name(a.team)) + " " + std::to_string(a.id) +
                 " appears twice at t = " + std::string(f[0]));
    agents.push_back(a);
  }
  if (states.empty()) throw InputError(path.string(), "", "has no rows");
  for (LoggedState& s : states) std::sort(s.agents.begin(), s.agents.end(), agent_order);
  return states;
}

/// strings.csv: t,a,b,length,tension; each row belongs to the logged time with the same t.
void read_strings(const fs::path& path, std::vector<LoggedState>& states) {
  CsvReader csv(path, "t,a,b,length,tension");
  std::vector<std::string_view> f;
  std::size_t k = 0;
  while (csv.next(f, 5)) {
    const double t = csv.number(f[0], "t");
    while (k < states.size() && states[k].t < t - 1e-9) ++k;
    if (k == states.size() || std::abs(states[k].t - t) > 1e-9)
      csv.fail("time " + std::string(f[0]) +
               " is not a logged time of trajectory.csv (or rows are out of order)");
    const int a = csv.integer(f[1], "a"), b = csv.integer(f[2], "b");
    if (a < 0 || b < 0 || a == b)
      csv.fail("a string needs two different defender ids, got " + std::to_string(a) + "," +
               std::to_string(b));
    const StringLink l = make_link(a, b);
    if (!states[k].strings.empty() && !(states[k].strings.back() < l))
      csv.fail("string " + std::to_string(l.a) + "," + std::to_string(l.b) +
               " is out of order or repeated (rows of a time are sorted by a, then b)");
    states[k].strings.push_back(l);
    states[k].string_loads.push_back({csv.number(f[3], "length"), csv.number(f[4], "tension")});
  }
}

/// The snapshot at time t: positions and velocities interpolated linearly between the logged
/// times around t; everything discrete (strings, groups, phases) from the earlier one.
Snapshot snapshot_at(const std::vector<LoggedState>& states, double t) {
  auto it = std::upper_bound(states.begin(), states.end(), t,
                             [](double x, const LoggedState& s) { return x < s.t; });
  const std::size_t k1 = static_cast<std::size_t>(it - states.begin());
  const LoggedState& s0 = states[k1 == 0 ? 0 : k1 - 1];
  Snapshot snap;
  snap.t = t;
  snap.agents = s0.agents;
  snap.strings = s0.strings;
  snap.string_loads = s0.string_loads;
  if (k1 > 0 && k1 < states.size()) {
    const LoggedState& s1 = states[k1];
    const double alpha = (t - s0.t) / (s1.t - s0.t);
    if (alpha > 0.0) {
      std::size_t j = 0;
      for (AgentSnapshot& a : snap.agents) {
        while (j < s1.agents.size() && agent_order(s1.agents[j], a)) ++j;
        if (j == s1.agents.size() || s1.agents[j].team != a.team || s1.agents[j].id != a.id)
          continue;
        a.r = a.r + (s1.agents[j].r - a.r) * alpha;
        a.v = a.v + (s1.agents[j].v - a.v) * alpha;
      }
    }
  }
  // Identified swarms: attackers by swarm id; centre r_ac,k = centroid, radius ρ_ac,k = max
  // distance to it (C20 §IV-A).
  std::map<int, std::vector<Vec2>> swarm_members;
  std::map<int, GroupSnapshot> groups;
  for (const AgentSnapshot& a : snap.agents) {
    if (!a.group) continue;
    if (a.team == Team::attacker) {
      swarm_members[*a.group].push_back(a.r);
    } else {
      GroupSnapshot& g = groups[*a.group];
      g.id = *a.group;
      g.phase = a.phase.value_or(Phase::gathering);  // a group row carries its phase
      g.defenders.push_back(a.id);
      g.formation_center += a.r;
    }
  }
  for (const auto& [id, pts] : swarm_members) {
    SwarmSnapshot sw;
    sw.id = id;
    sw.size = static_cast<int>(pts.size());
    for (Vec2 p : pts) sw.center += p;
    sw.center = sw.center / static_cast<double>(pts.size());
    for (Vec2 p : pts) sw.radius = std::max(sw.radius, distance(p, sw.center));
    snap.swarms.push_back(sw);
  }
  std::map<int, int> group_of;
  for (const AgentSnapshot& a : snap.agents)
    if (a.team == Team::defender && a.group) group_of[a.id] = *a.group;
  std::map<int, int> links_within;
  for (const StringLink& l : snap.strings) {
    const auto ga = group_of.find(l.a), gb = group_of.find(l.b);
    if (ga != group_of.end() && gb != group_of.end() && ga->second == gb->second)
      ++links_within[ga->second];
  }
  for (auto& [id, g] : groups) {
    const int n = static_cast<int>(g.defenders.size());
    g.formation_center = g.formation_center / static_cast<double>(n);
    // The log does not carry the assignment: past gathering, a group's swarm is taken to be the
    // identified swarm closest to its formation centre (for the insets' titles and framing).
    double best = 0.0;
    for (const SwarmSnapshot& sw : snap.swarms) {
      const double d = distance(sw.center, g.formation_center);
      if (g.phase != Phase::gathering && (!g.swarm || d < best)) {
        g.swarm = sw.id;
        best = d;
      }
    }
    // The net-closed rule (model/phase.hpp). The log does not carry the closing string: it is
    // taken as attached when the group's n ≥ 3 defenders hold a cycle of n strings among them
    // (a broken string of a closed net reads as open here).
    g.closed = net_closed(n >= 3 && links_within[id] >= n, g.phase);
    snap.groups.push_back(g);
  }
  return snap;
}

struct RenderArgs {
  std::string run_dir;
  std::string out;
  std::optional<int> width, height;  // none: the scenario's
  std::optional<double> fps;
  std::optional<double> video_speed;
  std::optional<std::string> view;
};

int do_render(const RenderArgs& a) {
  try {
    const fs::path run = a.run_dir;
    if (!fs::is_directory(run))
      throw InputError(a.run_dir, "", "is not a directory (expected a run folder)");
    const fs::path scenario_path = run / "scenario.json";
    if (!fs::exists(scenario_path))
      throw InputError(scenario_path.string(), "",
                       "is missing (a run folder written by `stringnet run` has it)");
    Scenario scenario = load_scenario_file(scenario_path.string());
    if (a.video_speed || a.view) {
      std::ifstream in(scenario_path);
      nlohmann::json doc = nlohmann::json::parse(in);  // valid: load_scenario_file parsed it
      apply_video_options(doc, a.video_speed, a.view);
      scenario = scenario_from_json(doc, scenario_path.string());
    }
    const int width = a.width.value_or(scenario.render.width);
    const int height = a.height.value_or(scenario.render.height);
    const double fps = a.fps.value_or(scenario.render.fps);
    try {
      render::check_frame_size(width, height);
    } catch (const std::invalid_argument& e) {
      throw InputError("command line", "--width/--height", e.what());
    }
    check_frame_limits(width, height, fps, "command line", {"--width", "--height", "--fps"});

    std::vector<LoggedState> states = read_trajectory(run / "trajectory.csv");
    read_strings(run / "strings.csv", states);

    if (!render::Rasterizer::available()) {
      std::fprintf(
          stderr,
          "stringnet: this build has no OSMesa renderer (STRINGNET_RENDER=OFF): no frames\n");
      return 1;
    }
    const fs::path out = a.out.empty() ? run : fs::path(a.out);
    fs::create_directories(out);
    render::FrameSink sink(out, scenario, width, height);
    const double t0 = states.front().t, t1 = states.back().t;
    const long frames = static_cast<long>(std::floor((t1 - t0) * fps + 1e-9)) + 1;
    for (long i = 0; i < frames; ++i) {
      sink.add(snapshot_at(states, t0 + static_cast<double>(i) / fps));
      if (frames >= 200 && (i + 1) % (frames / 10) == 0 && i + 1 < frames)
        std::fprintf(stderr, "render: %ld/%ld frames\n", i + 1, frames);
    }
    const render::FrameStats st = sink.finish();
    std::fprintf(stderr,
                 "render: %d frames %dx%d from %zu logged times (%.1f frames per wall second) "
                 "-> %s\n",
                 st.frames, st.width, st.height, states.size(), st.frames_per_wall_second,
                 (out / "frames").c_str());
    const double speed = scenario.render.video_speed;
    const render::VideoResult v = render::encode_video(out, fps, speed);
    if (v.encoded)
      std::fprintf(stderr, "render: video -> %s (%.1f s at %gx, %g frames/s)\n", v.path.c_str(),
                   st.frames / render::video_frame_rate(fps, speed), speed,
                   render::video_frame_rate(fps, speed));
    else if (render::ffmpeg_available())
      std::fprintf(stderr, "stringnet: %s\n", v.message.c_str());
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "stringnet: %s\n", e.what());
    return 2;
  }
}

}  // namespace

void register_render(CLI::App& app, int& status) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub =
      app.add_subcommand("render", "Re-render a recorded run's frames and video from its logs");
  sub->add_option("run_dir", args->run_dir,
                  "Run folder (scenario.json, trajectory.csv, strings.csv)")
      ->required();
  sub->add_option("--out", args->out, "Output folder for frames/ and video.mp4 (default RUN_DIR)");
  sub->add_option("--width", args->width, "Frame width [px] (even)")->check(CLI::PositiveNumber);
  sub->add_option("--height", args->height, "Frame height [px] (even)")->check(CLI::PositiveNumber);
  sub->add_option("--fps", args->fps, "Frames per simulated second")->check(finite_positive());
  add_video_options(*sub, args->video_speed, args->view);
  sub->callback([args, &status] { status = do_render(*args); });
}

void add_video_options(CLI::App& sub, std::optional<double>& speed,
                       std::optional<std::string>& view) {
  sub.add_option("--video-speed", speed,
                 "Simulated seconds per second of video.mp4 (default: the scenario's "
                 "render.video_speed, 10)")
      ->check(CLI::PositiveNumber);
  sub.add_option(
         "--view", view,
         "follow (all agents, P, the safe areas in use), fixed (render.view_center/"
         "view_width) or groups (the nets and swarms) (default: the scenario's render.view)")
      ->check(CLI::IsMember({"follow", "fixed", "groups"}));
}

bool apply_video_options(nlohmann::json& doc, const std::optional<double>& speed,
                         const std::optional<std::string>& view) {
  if (speed) doc["render"]["video_speed"] = *speed;
  if (view) doc["render"]["view"] = *view;
  return speed || view;
}

}  // namespace stringnet::cli
