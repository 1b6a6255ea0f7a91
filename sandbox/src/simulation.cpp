#include "stringnet/sandbox/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "crossing_reach.hpp"
#include "stringnet/controllers/net_geometry.hpp"
#include "stringnet/controllers/potentials.hpp"
#include "stringnet/controllers/registry.hpp"
#include "stringnet/model/attach_rule.hpp"
#include "stringnet/model/random.hpp"
#include "stringnet/model/terminal_speed.hpp"
#include "stringnet/sandbox/input_error.hpp"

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

}  // namespace

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::running: return "running";
    case Outcome::herded: return "herded";
    case Outcome::breached: return "breached";
    case Outcome::timeout: return "timeout";
    case Outcome::error: return "error";
    case Outcome::interrupted: return "interrupted";
  }
  return "?";
}

/// The scenario's controller for `team` from the registry (a scenario built in code may name one
/// that is not registered: bad input, as in a file).
std::unique_ptr<Controller> scenario_controller(const Scenario& s, Team team) {
  const bool def = team == Team::defender;
  const std::string& name = def ? s.controllers.defenders : s.controllers.attackers;
  std::unique_ptr<Controller> c = make_controller(team, name, s);
  if (!c)
    throw InputError(
        s.source_path.empty() ? "scenario" : s.source_path,
        def ? "controllers.defenders" : "controllers.attackers",
        "unknown value \"" + name + "\" (expected " + controller_names_list(team) + ")");
  return c;
}

Simulation::Simulation(const Scenario& scenario, std::unique_ptr<Controller> attackers,
                       std::unique_ptr<Controller> defenders)
    : scenario_(scenario),
      world_(physics::WorldDef{scenario.dt, scenario.drag, scenario.substeps,
                               scenario.velocity_iterations, scenario.position_iterations}) {
  attackers_ = attackers ? std::move(attackers) : scenario_controller(scenario_, Team::attacker);
  defenders_ = defenders ? std::move(defenders) : scenario_controller(scenario_, Team::defender);
  // The skin of the minimum distances' pair lists: about kSkinTicks ticks of two agents closing
  // at the faster team's top speed (any skin gives the same minima; this one keeps a list for
  // several ticks and short).
  constexpr double kSkinTicks = 10.0;
  vbar_a_ = terminal_speed(scenario_.attackers.u_max, scenario_.drag);
  vbar_d_ = terminal_speed(scenario_.defenders.u_max, scenario_.drag);
  const double skin = kSkinTicks * scenario_.dt * 2.0 * std::max(vbar_a_, vbar_d_);
  if (std::isfinite(skin) && skin > 0.0)
    closest_dd_ = closest_da_ = closest_aa_ = ClosestPairs(skin);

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
  captured_.assign(na, false);
  crossed_.assign(na, false);
  cmd_.u_attackers.assign(na, {});
  cmd_.u_defenders.assign(nd, {});
  observe();
}

Simulation::~Simulation() = default;

double Simulation::time() const { return world_.time(); }

void Simulation::emit(EventData e) { tick_events_.push_back(Event{time(), std::move(e)}); }

// --- the stages -----------------------------------------------------------------------------

void Simulation::observe() {
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  obs_.t = world_.time();
  obs_.dt = scenario_.dt;
  obs_.attackers.resize(na);
  obs_.defenders.resize(nd);
  for (int i = 0; i < na; ++i) obs_.attackers[i] = world_.state(i);
  for (int j = 0; j < nd; ++j) obs_.defenders[j] = world_.state(first_defender_ + j);
  // Contacts first: a string broken in the step may have touched an attacker before it broke.
  auto link_of = [this](int id) {
    return std::find_if(string_ids_.begin(), string_ids_.end(),
                        [id](const auto& e) { return e.second == id; });
  };
  contacts_.clear();
  for (const physics::BarrierContact& c : world_.barrier_contacts())
    if (const auto it = link_of(c.string_id); it != string_ids_.end())
      contacts_.push_back({c.agent, it->first, c.point, c.normal_impulse});
  // A string the World broke is gone; the defenders ask for it again (docs/method.md "Broken
  // strings").
  for (const physics::BrokenString& b : world_.broken_strings()) {
    const auto it = link_of(b.string_id);
    emit(StringBreakEvent{it->first.a, it->first.b, b.tension});
    ++figures_.string_breaks;
    note_tension(it->first, b.tension, world_.time());
    string_ids_.erase(it);
  }
  obs_.strings.clear();
  obs_.string_tensions.clear();
  obs_.string_paths.clear();
  obs_.string_path_velocities.clear();
  loads_.clear();
  const bool chain = is_link_chain(scenario_.strings.model);
  for (const auto& [link, id] : string_ids_) {  // map: sorted
    obs_.strings.push_back(link);
    loads_.push_back({world_.string_length(id), world_.string_tension(id)});
    obs_.string_tensions.push_back(loads_.back().tension);
    // A rope's links lie off its chord (it sags by up to half its length): the defenders sense
    // where it is (docs/method.md "Speed bounds in contact", "Ropes").
    if (chain) {
      obs_.string_paths.push_back(world_.string_polyline(id));
      obs_.string_path_velocities.push_back(world_.string_polyline_velocities(id));
    }
  }
  obs_.attacker_active.resize(na);
  for (int i = 0; i < na; ++i) obs_.attacker_active[i] = !breached_[i] && !captured_[i];
}

void Simulation::set_threads(int threads) {
  attackers_->set_threads(threads);
  defenders_->set_threads(threads);
}

void Simulation::perceive() {
  attackers_->perceive(obs_);
  defenders_->perceive(obs_);
}

void Simulation::allocate() {
  attackers_->allocate(obs_);
  defenders_->allocate(obs_);
}

void Simulation::control() {
  const std::size_t first = tick_events_.size();
  cmd_.clear_requests();
  std::fill(cmd_.u_attackers.begin(), cmd_.u_attackers.end(), Vec2{});
  std::fill(cmd_.u_defenders.begin(), cmd_.u_defenders.end(), Vec2{});
  attackers_->act(obs_, cmd_);
  defenders_->act(obs_, cmd_);
  attackers_->drain_events(tick_events_);
  defenders_->drain_events(tick_events_);
  for (std::size_t k = first; k < tick_events_.size(); ++k) tick_events_[k].t = obs_.t;
}

void Simulation::final_round() {
  // The controllers see the final state once more, so that what they conclude from it (the
  // last group's `done` on the tick its swarm is herded) is logged at the run's end. Their
  // commands are never applied: the run is over.
  perceive();
  allocate();
  control();
}

bool Simulation::may_attach(int a, int b) const {
  return stringnet::may_attach(scenario_.strings, obs_.defenders[a], obs_.defenders[b]);
}

void Simulation::capture() {
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  const double reach = scenario_.capture_distance();
  for (const CaptureRequest& c : cmd_.capture) {
    if (c.attacker < 0 || c.attacker >= na || c.defender < 0 || c.defender >= nd) continue;
    if (!obs_.attacker_active[c.attacker]) continue;  // breached or captured already
    if (distance(obs_.defenders[c.defender].r, obs_.attackers[c.attacker].r) > reach) continue;
    captured_[c.attacker] = true;
    ++figures_.captured;
    world_.make_inert(c.attacker);
    obs_.attacker_active[c.attacker] = false;
    emit(CaptureEvent{c.attacker, c.defender});
  }
}

void Simulation::act() {
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  // Captures first: a captured attacker's control is not applied (its body is inert).
  capture();
  // Controls: the World clamps ‖u‖ ≤ ū [T21 eq 3].
  for (int i = 0; i < na; ++i) world_.set_control(i, cmd_.u_attackers[i]);
  for (int j = 0; j < nd; ++j) world_.set_control(first_defender_ + j, cmd_.u_defenders[j]);
  // Cuts first, then attaches (a request to re-attach in the same tick wins).
  for (StringLink l : cmd_.cut) {
    l = make_link(l.a, l.b);
    auto it = string_ids_.find(l);
    if (it == string_ids_.end()) continue;
    world_.cut_string(it->second);
    string_ids_.erase(it);
    emit(StringCutEvent{l.a, l.b});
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
    emit(StringAttachEvent{l.a, l.b});
  }
}

void Simulation::step() { world_.step(); }

void Simulation::interrupt() {
  if (!finished()) outcome_ = Outcome::interrupted;
}

// A NaN or an infinity stops the run at once with Outcome::error, naming the first agent
// (attackers first), the time and the stage.
bool Simulation::stop_nonfinite(const char* stage, const char* what, const char* team,
                                std::size_t id) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "non-finite %s of %s %zu at t = %.3f s (stage %s)", what, team, id,
                obs_.t, stage);
  error_ = buf;
  outcome_ = Outcome::error;
  return true;
}

bool Simulation::stop_if_nonfinite(const char* stage, const char* what,
                                   const std::vector<Vec2>& attackers,
                                   const std::vector<Vec2>& defenders) {
  for (std::size_t i = 0; i < attackers.size(); ++i)
    if (!is_finite(attackers[i])) return stop_nonfinite(stage, what, "attacker", i);
  for (std::size_t j = 0; j < defenders.size(); ++j)
    if (!is_finite(defenders[j])) return stop_nonfinite(stage, what, "defender", j);
  return false;
}

bool Simulation::nonfinite_state() {
  const auto stop = [this](const char* team, std::size_t id) {
    ++figures_.nonfinite_states;
    return stop_nonfinite("step", "position or velocity", team, id);
  };
  const auto finite = [](const AgentState& s) { return is_finite(s.r) && is_finite(s.v); };
  for (std::size_t i = 0; i < obs_.attackers.size(); ++i)
    if (!finite(obs_.attackers[i])) return stop("attacker", i);
  for (std::size_t j = 0; j < obs_.defenders.size(); ++j)
    if (!finite(obs_.defenders[j])) return stop("defender", j);
  return false;
}

void Simulation::note_tension(StringLink l, double tension, double t) {
  TensionPeak& p = peaks_[l];
  if (tension > p.tension) p = {tension, t};
}

void Simulation::check_invariants(const Observation& before) {
  check_speeds();
  check_distances();
  check_strings(before);
}

void Simulation::check_speeds() {
  const int na = scenario_.num_attackers(), nd = scenario_.num_defenders();
  for (int i = 0; i < na; ++i) {
    const AgentState& s = obs_.attackers[i];
    figures_.max_speed_ratio_attacker =
        std::max(figures_.max_speed_ratio_attacker, norm(s.v) / vbar_a_);
    figures_.max_u_attacker = std::max(figures_.max_u_attacker, norm(world_.control(i)));
  }
  for (int j = 0; j < nd; ++j) {
    const AgentState& s = obs_.defenders[j];
    figures_.max_speed_ratio_defender =
        std::max(figures_.max_speed_ratio_defender, norm(s.v) / vbar_d_);
    figures_.max_u_defender =
        std::max(figures_.max_u_defender, norm(world_.control(first_defender_ + j)));
  }
}

void Simulation::check_distances() {
  const int na = scenario_.num_attackers();
  const double ra = scenario_.attackers.radius, rd = scenario_.defenders.radius;
  // Critical distance ratios (contact distance / smallest distance), from squared distances.
  // Captured attackers are inert and out of play (no contacts): closest2 skips them as
  // non-finite positions.
  if (figures_.captured > 0) {
    in_play_.assign(obs_.attackers.begin(), obs_.attackers.end());
    for (int i = 0; i < na; ++i)
      if (captured_[i]) in_play_[i].r = {std::nan(""), std::nan("")};
  }
  const std::vector<AgentState>& att = figures_.captured > 0 ? in_play_ : obs_.attackers;
  min_dd2_ = closest_dd_.update(obs_.defenders, obs_.defenders, true, min_dd2_);
  min_da2_ = closest_da_.update(obs_.defenders, att, false, min_da2_);
  min_aa2_ = closest_aa_.update(att, att, true, min_aa2_);
  figures_.ratio_dd = std::max(figures_.ratio_dd, 2 * rd / std::sqrt(min_dd2_));
  figures_.ratio_da = std::max(figures_.ratio_da, (ra + rd) / std::sqrt(min_da2_));
  figures_.ratio_aa = std::max(figures_.ratio_aa, 2 * ra / std::sqrt(min_aa2_));
}

double Simulation::index_crossing_candidates(const Observation& before) {
  const int na = scenario_.num_attackers();
  double moved = 0.0;  // the largest step of an attacker [m]; ∞ when a position is not finite
  all_attackers_.resize(static_cast<std::size_t>(na));
  crossing_grid_.reset(scenario_.strings.max_length > 0.0 ? scenario_.strings.max_length : 1.0);
  for (int i = 0; i < na; ++i) {
    const Vec2 p0 = before.attackers[i].r, p1 = obs_.attackers[i].r;
    all_attackers_[static_cast<std::size_t>(i)] = i;
    moved = is_finite(p0) && is_finite(p1) ? std::max(moved, distance(p0, p1))
                                           : std::numeric_limits<double>::infinity();
    crossing_grid_.insert(i, p0);
  }
  crossing_grid_.finish();
  return moved;
}

void Simulation::check_strings(const Observation& before) {
  // Strings: longest chord, and crossings: an attacker that changes side of a string present
  // before and after the step, inside its span at both times (as tools/check_run.py judges).
  for (std::size_t k = 0; k < obs_.strings.size(); ++k)
    note_tension(obs_.strings[k], loads_[k].tension, obs_.t);
  // The chord is the barrier line of a string with a collision rod; a rope's is not (it
  // bends): rope runs are judged by breaches alone.
  const bool chord = has_collision_rod(scenario_.strings.model);
  // The crossing test's candidates: the attackers (by their positions before the step) within
  // crossing_reach of a string, in ascending id; all of them when that is not bounded.
  const double moved = chord && !obs_.strings.empty() ? index_crossing_candidates(before) : 0.0;
  for (const StringLink& l : obs_.strings) {
    const Vec2 a1 = obs_.defenders[l.a].r, b1 = obs_.defenders[l.b].r;
    figures_.max_string_length = std::max(figures_.max_string_length, distance(a1, b1));
    if (!chord || !std::binary_search(before.strings.begin(), before.strings.end(), l)) continue;
    const Vec2 a0 = before.defenders[l.a].r, b0 = before.defenders[l.b].r;
    // The segment's box widened by the reach (with a margin over rounding: kCullSlack).
    const double reach = crossing_reach(a0, b0, a1, b1, moved) * (1.0 + 1e-9) + kCullSlack;
    const Vec2 lo{std::min(a0.x, b0.x) - reach, std::min(a0.y, b0.y) - reach};
    const Vec2 hi{std::max(a0.x, b0.x) + reach, std::max(a0.y, b0.y) + reach};
    for (const int i : std::isfinite(reach) ? crossing_grid_.query(lo, hi) : all_attackers_) {
      // A captured attacker is inert and out of play: strings pass over it.
      if (crossed_[i] || captured_[i]) continue;
      const Vec2 p0 = before.attackers[i].r, p1 = obs_.attackers[i].r;
      if ((orientation(a0, b0, p0) >= 0) == (orientation(a1, b1, p1) >= 0)) continue;
      if (norm2(b0 - a0) == 0.0 || norm2(b1 - a1) == 0.0) continue;  // a chord of no length
      const double l0 = segment_param(p0, a0, b0), l1 = segment_param(p1, a1, b1);
      if (l0 < 0 || l0 > 1 || l1 < 0 || l1 > 1) continue;
      crossed_[i] = true;
      ++figures_.string_crossings;
      emit(StringCrossedEvent{i, l.a, l.b});
    }
  }
}

void Simulation::decide_outcome() {
  const int na = scenario_.num_attackers();
  // Breach: an attacker's centre inside P [T21 §II].
  for (int i = 0; i < na; ++i) {
    if (!breached_[i] && !captured_[i] && scenario_.protected_area.contains(obs_.attackers[i].r)) {
      breached_[i] = true;
      ++figures_.breached;
      emit(BreachEvent{i});
    }
  }
  // Herded: inside a closed net whose... centre is inside a safe area (the attacker's centre).
  // The nets' polygons are built for the first attacker that needs them (none outside the safe
  // areas).
  const auto& nets = nets_.cycles(obs_.strings, scenario_.num_defenders());
  bool polygons = false;
  int herded = 0;
  for (int i = 0; i < na; ++i) {
    const Vec2 p = obs_.attackers[i].r;
    bool in_safe = false;
    for (const DiscArea& s : scenario_.safe_areas) in_safe = in_safe || s.contains(p);
    bool in_net = false;  // tested only where it decides h
    const bool in_play = !breached_[i] && !captured_[i];
    if (in_play && in_safe && !polygons) {
      net_polys_.resize(nets.size());
      for (std::size_t c = 0; c < nets.size(); ++c)
        net_polygon(nets[c], obs_.defenders, net_polys_[c]);
      polygons = true;
    }
    if (in_play && in_safe)
      for (std::size_t c = 0; c < nets.size(); ++c)
        in_net = in_net || inside_polygon(p, net_polys_[c]);
    const bool h = in_play && in_safe && in_net;
    if (h && !herded_[i]) emit(HerdedEvent{i});
    herded_[i] = h;
    herded += h;
  }
  figures_.herded = herded;
  // With time.stop_on_breach false the run goes on, and ends breached (every attacker counted).
  // A captured attacker counts as herded for the outcome (it is out of play for good).
  const int settled = herded + figures_.captured;
  const bool ended =
      settled + figures_.breached == na || world_.time() >= scenario_.t_max - 0.5 * scenario_.dt;
  if (figures_.breached > 0 && (scenario_.stop_on_breach || ended))
    outcome_ = Outcome::breached;
  else if (settled == na)
    outcome_ = Outcome::herded;
  else if (world_.time() >= scenario_.t_max - 0.5 * scenario_.dt)
    outcome_ = Outcome::timeout;
}

void Simulation::record() {
  // Phase marks for the summary's per-group timeline.
  for (const Event& e : tick_events_)
    if (const auto* p = std::get_if<PhaseEvent>(&e.data))
      phase_marks_.push_back({p->group, p->to, e.t});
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
  if (stop_if_nonfinite("control", "control", cmd_.u_attackers, cmd_.u_defenders)) return;
  stage(profile_.act, [&] { act(); });
  before_ = obs_;
  stage(profile_.step, [&] {
    step();
    ++steps_;
  });
  stage(profile_.observe, [&] { observe(); });
  if (nonfinite_state()) return;
  stage(profile_.record, [&] {
    check_invariants(before_);
    decide_outcome();
    if (finished()) final_round();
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
                        world_.control(i), std::nullopt, std::nullopt});
  for (int j = 0; j < nd; ++j)
    s.agents.push_back({j, Team::defender, obs_.defenders[j].r, obs_.defenders[j].v,
                        world_.control(first_defender_ + j), std::nullopt, std::nullopt});
  s.strings = obs_.strings;
  s.string_loads = loads_;
  attackers_->fill_snapshot(s);
  defenders_->fill_snapshot(s);
  for (int i = 0; i < na; ++i) s.agents[i].captured = captured_[i];
  return s;
}

}  // namespace stringnet
