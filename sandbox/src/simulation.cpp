#include "stringnet/sandbox/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>

#include "stringnet/controllers/attacker_swarm.hpp"
#include "stringnet/controllers/defender_team.hpp"
#include "stringnet/controllers/net_geometry.hpp"
#include "stringnet/controllers/plain.hpp"
#include "stringnet/model/random.hpp"

namespace stringnet {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Moves each position uniformly within a disc of radius `r` (the "spawn" stream).
std::vector<Vec2> jittered(const std::vector<Vec2>& p, double r, std::mt19937_64& g) {
  std::vector<Vec2> out = p;
  if (r <= 0) return out;
  for (Vec2& q : out) {
    const double rho = r * std::sqrt(uniform01(g));
    const double th = 2.0 * M_PI * uniform01(g);
    q += rho * heading(th);
  }
  return out;
}

/// Signed side of point p relative to the directed segment a→b (cross product).
double side(Vec2 a, Vec2 b, Vec2 p) { return cross(b - a, p - a); }

/// Projection parameter of p on segment a→b (unclamped).
double lambda_on(Vec2 a, Vec2 b, Vec2 p) {
  const double l2 = norm2(b - a);
  return l2 > 0 ? dot(p - a, b - a) / l2 : -1.0;
}

}  // namespace

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::running: return "running";
    case Outcome::herded: return "herded";
    case Outcome::breached: return "breached";
    case Outcome::timeout: return "timeout";
  }
  return "?";
}

std::pair<std::unique_ptr<Controller>, std::unique_ptr<Controller>> make_controllers(
    const Scenario& scenario, const std::string& name) {
  if (name == "plain")
    return {std::make_unique<PlainAttackers>(scenario), std::make_unique<HoldDefenders>(scenario)};
  assert(name == "stringnet");
  return {std::make_unique<AttackerSwarm>(scenario), std::make_unique<DefenderTeam>(scenario)};
}

Simulation::Simulation(const Scenario& scenario, std::unique_ptr<Controller> attackers,
                       std::unique_ptr<Controller> defenders)
    : scenario_(scenario),
      world_(physics::WorldDef{scenario.dt, scenario.drag, scenario.substeps,
                               scenario.velocity_iterations, scenario.position_iterations}) {
  auto defaults = make_controllers(scenario_, "stringnet");
  attackers_ = attackers ? std::move(attackers) : std::move(defaults.first);
  defenders_ = defenders ? std::move(defenders) : std::move(defaults.second);
  team_ = dynamic_cast<DefenderTeam*>(defenders_.get());

  // Initial positions, jittered from the seed's "spawn" stream (the only use of that stream).
  std::mt19937_64 spawn = random_stream(scenario_.seed, "spawn");
  const auto ra =
      jittered(scenario_.attackers.positions, scenario_.attackers.position_jitter, spawn);
  const auto rd =
      jittered(scenario_.defenders.positions, scenario_.defenders.position_jitter, spawn);
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  auto add_team = [this](Team team, const std::vector<Vec2>& r, const std::vector<Vec2>& v,
                         double radius, double mass, double u_max) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      physics::DiscDef d;
      d.team = team;
      d.position = r[k];
      d.velocity = v.empty() ? Vec2{} : v[k];
      d.radius = radius;
      d.mass = mass;
      d.u_max = u_max;
      world_.add_disc(d);
    }
  };
  const AttackerParams& A = scenario_.attackers;
  const DefenderParams& D = scenario_.defenders;
  add_team(Team::attacker, ra, A.velocities, A.radius, A.mass, A.u_max);
  first_defender_ = na;  // World ids: attackers 0..N_a−1, then defenders
  add_team(Team::defender, rd, D.velocities, D.radius, D.mass, D.u_max);
  breached_.assign(na, false);
  herded_.assign(na, false);
  crossed_.assign(na, false);
  cmd_.u_attackers.assign(na, {});
  cmd_.u_defenders.assign(nd, {});
  observe();
}

Simulation::~Simulation() = default;

double Simulation::time() const { return world_.time(); }

const DefenderTeam* Simulation::team() const { return team_; }

void Simulation::emit(const std::string& type, nlohmann::json data) {
  tick_events_.push_back(Event{time(), type, std::move(data)});
}

// --- the stages -----------------------------------------------------------------------------

void Simulation::observe() {
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  obs_.t = world_.time();
  obs_.dt = scenario_.dt;
  obs_.attackers.resize(na);
  obs_.defenders.resize(nd);
  for (int i = 0; i < na; ++i) obs_.attackers[i] = world_.state(i);
  for (int j = 0; j < nd; ++j) obs_.defenders[j] = world_.state(first_defender_ + j);
  // A string the World broke is gone (its event and the defenders' reaction: next round).
  std::erase_if(string_ids_, [this](const auto& e) { return !world_.has_string(e.second); });
  obs_.strings.clear();
  for (const auto& [link, id] : string_ids_) obs_.strings.push_back(link);  // map: sorted
  obs_.attacker_active.resize(na);
  for (int i = 0; i < na; ++i) obs_.attacker_active[i] = !breached_[i];
}

void Simulation::perceive() {
  if (team_) team_->perceive(obs_);
}

void Simulation::allocate() {
  if (team_) team_->allocate(obs_);
}

void Simulation::control() {
  cmd_.clear_requests();
  std::fill(cmd_.u_attackers.begin(), cmd_.u_attackers.end(), Vec2{});
  std::fill(cmd_.u_defenders.begin(), cmd_.u_defenders.end(), Vec2{});
  attackers_->act(obs_, cmd_);
  if (team_)
    team_->control(obs_, cmd_);
  else
    defenders_->act(obs_, cmd_);
  attackers_->drain_events(tick_events_);
  defenders_->drain_events(tick_events_);
  for (Event& e : tick_events_) e.t = obs_.t;
}

bool Simulation::may_attach(int a, int b) const {
  const AgentState& da = obs_.defenders[a];
  const AgentState& db = obs_.defenders[b];
  const double d = distance(da.r, db.r);
  if (scenario_.strings.strict_attach) {
    // The paper's physical rule: ‖r_j − r_j'‖ ≤ R̲_s and ‖v_j − v_j'‖ ≤ ε [T21 §III].
    const double r_lo = scenario_.strings.strict_attach_distance > 0
                            ? scenario_.strings.strict_attach_distance
                            : 0.95 * scenario_.strings.max_length;
    return d <= r_lo && distance(da.v, db.v) <= scenario_.strings.strict_attach_speed;
  }
  return d <= scenario_.attach_distance();
}

void Simulation::act() {
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  // Controls: the World clamps ‖u‖ ≤ ū (SPEC "act: clamp ‖u‖ <= ū").
  for (int i = 0; i < na; ++i) {
    const Vec2 u = is_finite(cmd_.u_attackers[i]) ? cmd_.u_attackers[i] : Vec2{};
    world_.set_control(i, u);
  }
  for (int j = 0; j < nd; ++j) {
    const Vec2 u = is_finite(cmd_.u_defenders[j]) ? cmd_.u_defenders[j] : Vec2{};
    world_.set_control(first_defender_ + j, u);
  }
  // Cuts first, then attaches (a request to re-attach in the same tick wins).
  for (StringLink l : cmd_.cut) {
    l = make_link(l.a, l.b);
    auto it = string_ids_.find(l);
    if (it == string_ids_.end()) continue;
    world_.cut_string(it->second);
    string_ids_.erase(it);
    emit("string_cut", {{"a", l.a}, {"b", l.b}});
  }
  for (StringLink l : cmd_.attach) {
    l = make_link(l.a, l.b);
    if (l.a < 0 || l.b >= nd || l.a == l.b || string_ids_.count(l)) continue;
    if (!may_attach(l.a, l.b)) {
      ++figures_.attach_rejected;
      continue;
    }
    physics::StringDef s;
    s.a = first_defender_ + l.a;
    s.b = first_defender_ + l.b;
    s.max_length = scenario_.strings.max_length;
    s.model = scenario_.strings.model;
    s.thickness = scenario_.strings.thickness;
    s.rope_links = scenario_.strings.rope_links;
    s.rope_link_mass = scenario_.strings.rope_link_mass;
    s.rope_slack = scenario_.strings.rope_slack;
    s.rope_damping = scenario_.strings.rope_damping;
    s.stiffness = scenario_.strings.stiffness;
    s.damping_ratio = scenario_.strings.damping_ratio;
    s.break_tension = scenario_.strings.break_tension.value_or(s.break_tension);
    s.break_duration = scenario_.strings.break_duration;
    string_ids_[l] = world_.attach_string(s);
    emit("string_attach", {{"a", l.a}, {"b", l.b}});
  }
}

void Simulation::step() { world_.step(); }

void Simulation::check_invariants(const Observation& before) {
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  const double vbar_a = std::sqrt(scenario_.attackers.u_max / scenario_.drag);
  const double vbar_d = std::sqrt(scenario_.defenders.u_max / scenario_.drag);
  const double ra = scenario_.attackers.radius, rd = scenario_.defenders.radius;
  for (int i = 0; i < na; ++i) {
    const AgentState& s = obs_.attackers[i];
    if (!is_finite(s.r) || !is_finite(s.v)) ++figures_.nonfinite_states;
    figures_.max_speed_ratio_attacker =
        std::max(figures_.max_speed_ratio_attacker, norm(s.v) / vbar_a);
    figures_.max_u_attacker = std::max(figures_.max_u_attacker, norm(world_.control(i)));
  }
  for (int j = 0; j < nd; ++j) {
    const AgentState& s = obs_.defenders[j];
    if (!is_finite(s.r) || !is_finite(s.v)) ++figures_.nonfinite_states;
    figures_.max_speed_ratio_defender =
        std::max(figures_.max_speed_ratio_defender, norm(s.v) / vbar_d);
    figures_.max_u_defender =
        std::max(figures_.max_u_defender, norm(world_.control(first_defender_ + j)));
  }
  // Critical distance ratios (contact distance / smallest distance), from squared distances.
  double dd2 = 1e300, da2 = 1e300, aa2 = 1e300;
  for (int j = 0; j < nd; ++j) {
    const Vec2 rj = obs_.defenders[j].r;
    for (int k = j + 1; k < nd; ++k) dd2 = std::min(dd2, norm2(rj - obs_.defenders[k].r));
    for (int i = 0; i < na; ++i) da2 = std::min(da2, norm2(rj - obs_.attackers[i].r));
  }
  for (int i = 0; i < na; ++i)
    for (int k = i + 1; k < na; ++k)
      aa2 = std::min(aa2, norm2(obs_.attackers[i].r - obs_.attackers[k].r));
  figures_.ratio_dd = std::max(figures_.ratio_dd, 2 * rd / std::sqrt(dd2));
  figures_.ratio_da = std::max(figures_.ratio_da, (ra + rd) / std::sqrt(da2));
  figures_.ratio_aa = std::max(figures_.ratio_aa, 2 * ra / std::sqrt(aa2));
  // Strings: longest chord, and crossings: an attacker that changes side of a string present
  // before and after the step, inside its span at both times (as tools/check_run.py judges).
  // A rope bends, so its chord is no barrier line: rope runs are judged by breaches alone.
  const bool rope = scenario_.strings.model == BarrierModel::rope;
  for (const StringLink& l : obs_.strings) {
    const Vec2 a1 = obs_.defenders[l.a].r, b1 = obs_.defenders[l.b].r;
    figures_.max_string_length = std::max(figures_.max_string_length, distance(a1, b1));
    if (rope || !std::binary_search(before.strings.begin(), before.strings.end(), l)) continue;
    const Vec2 a0 = before.defenders[l.a].r, b0 = before.defenders[l.b].r;
    for (int i = 0; i < na; ++i) {
      if (crossed_[i]) continue;
      const Vec2 p0 = before.attackers[i].r, p1 = obs_.attackers[i].r;
      if ((side(a0, b0, p0) >= 0) == (side(a1, b1, p1) >= 0)) continue;
      const double l0 = lambda_on(a0, b0, p0), l1 = lambda_on(a1, b1, p1);
      if (l0 < 0 || l0 > 1 || l1 < 0 || l1 > 1) continue;
      crossed_[i] = true;
      ++figures_.string_crossings;
      emit("string_crossed", {{"attacker", i}, {"a", l.a}, {"b", l.b}});
    }
  }
}

void Simulation::decide_outcome() {
  const int na = scenario_.num_attackers();
  // Breach: an attacker's centre inside P (SPEC "The physical model").
  for (int i = 0; i < na; ++i) {
    if (!breached_[i] && scenario_.protected_area.contains(obs_.attackers[i].r)) {
      breached_[i] = true;
      ++figures_.breached;
      emit("breach", {{"attacker", i}});
    }
  }
  // Herded: inside a closed net whose... centre is inside a safe area (the attacker's centre).
  const auto& nets = nets_.cycles(obs_.strings, scenario_.num_defenders());
  std::vector<std::vector<Vec2>> polys;
  for (const auto& net : nets) {
    std::vector<Vec2> poly;
    for (int j : net) poly.push_back(obs_.defenders[j].r);
    polys.push_back(std::move(poly));
  }
  int herded = 0;
  for (int i = 0; i < na; ++i) {
    const Vec2 p = obs_.attackers[i].r;
    bool in_safe = false;
    for (const DiscArea& s : scenario_.safe_areas) in_safe = in_safe || s.contains(p);
    bool in_net = false;
    for (const auto& poly : polys) in_net = in_net || inside_polygon(p, poly);
    const bool h = !breached_[i] && in_safe && in_net;
    if (h && !herded_[i]) emit("herded", {{"attacker", i}});
    herded_[i] = h;
    herded += h;
  }
  figures_.herded = herded;
  if (figures_.breached > 0)
    outcome_ = Outcome::breached;
  else if (herded == na)
    outcome_ = Outcome::herded;
  else if (world_.time() >= scenario_.t_max - 0.5 * scenario_.dt)
    outcome_ = Outcome::timeout;
}

void Simulation::record() {
  // Phase marks for the summary's per-group timeline.
  for (const Event& e : tick_events_) {
    if (e.type != "phase") continue;
    const auto to = parse_phase(e.data.value("to", ""));
    if (to) phase_marks_.push_back({e.data.value("group", 0), *to, e.t});
  }
}

void Simulation::tick() {
  if (finished()) return;
  tick_events_.clear();
  // Each stage timed into the profile when profiling is on (clock reads cost ~10% of a small
  // scenario's tick on this machine kind, so they are off by default).
  auto stage = [this](double& acc, auto&& body) {
    if (!profiling_) return body();
    const auto t0 = Clock::now();
    body();
    acc += seconds_since(t0);
  };
  stage(profile_.perceive, [&] { perceive(); });
  stage(profile_.allocate, [&] { allocate(); });
  stage(profile_.control, [&] { control(); });
  stage(profile_.act, [&] { act(); });
  before_ = obs_;
  stage(profile_.step, [&] {
    step();
    ++steps_;
  });
  stage(profile_.observe, [&] { observe(); });
  stage(profile_.record, [&] {
    check_invariants(before_);
    decide_outcome();
    record();
  });
}

void Simulation::run_to_end() {
  while (!finished()) tick();
}

Snapshot Simulation::snapshot() const {
  Snapshot s;
  s.t = obs_.t;
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  s.agents.reserve(na + nd);
  for (int i = 0; i < na; ++i)
    s.agents.push_back({i, Team::attacker, obs_.attackers[i].r, obs_.attackers[i].v,
                        world_.control(i), -1, Phase::gathering});
  for (int j = 0; j < nd; ++j)
    s.agents.push_back({j, Team::defender, obs_.defenders[j].r, obs_.defenders[j].v,
                        world_.control(first_defender_ + j), -1, Phase::gathering});
  s.strings = obs_.strings;
  if (team_) team_->fill_snapshot(s);
  return s;
}

}  // namespace stringnet
