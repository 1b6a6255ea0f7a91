// The defenders' team controller: multi-swarm StringNet herding [C20; T21]: construction, the
// per-group phase machine of act() with the strings each group keeps, events and the snapshot.
// The stages and phases are in defender_perceive.cpp, defender_allocate.cpp, phase_gathering.cpp,
// phase_seeking.cpp, phase_enclosing.cpp and phase_herding.cpp; what they share in
// defender_motion.cpp. docs/method.md explains every choice and every deviation from the papers.
#include "stringnet/controllers/defender_team.hpp"

#include <algorithm>
#include <cassert>
#include "defender_common.hpp"
#include "stringnet/model/terminal_speed.hpp"

namespace stringnet {

DefenderTeamParams defender_team_params(const Scenario& s) {
  DefenderTeamParams p;
  p.h = s.herding;
  p.drag = s.drag;
  p.dt = s.dt;
  p.u_d = s.defenders.u_max;
  p.v_d = terminal_speed(p.u_d, p.drag);
  p.u_a = s.attackers.u_max;
  p.v_a = terminal_speed(p.u_a, p.drag);
  p.rho_d = s.defenders.radius;
  p.R_s = s.strings.max_length;
  p.strings = s.strings;
  p.protected_area = s.protected_area;
  p.safe_areas = s.safe_areas;
  p.num_attackers = s.num_attackers();
  p.num_defenders = s.num_defenders();

  const HerdingParams& h = p.h;
  p.spacing = h.line_spacing * p.R_s;  // T23 eq 7: R̂ ≤ R̄_sb
  p.u_gather = h.gather_u_share * p.u_d;
  // ū^s1_df = ū^s2_df = share·ū_a [T21 eq 14; code 0.6 ū_a], capped (kCentreBudgetShare).
  p.u_df = std::min(h.centre_u_share * p.u_a, kCentreBudgetShare * p.u_d);
  p.v_df = terminal_speed(2.0 * p.u_df, p.drag);  // v̄^s_df = sqrt((ū^s1 + ū^s2)/C_D)
  p.k2_df = h.centre_k2.value_or(p.u_df / p.v_a);
  p.k1_df = h.centre_k1.value_or(0.25 * p.k2_df * p.k2_df);
  // Seeking budget [T21 Assumption 4a]: ū_d > ‖η̇‖ + ū1 + ū2 with ‖η̇‖ ≤ ū^s1_df + ū^s2_df plus
  // the rotation of the line (kRotationBudgetShare of what is left).
  const double rest = p.u_d - 2.0 * p.u_df;
  p.u_rot = kRotationBudgetShare * rest;
  p.u_track_seek = rest - p.u_rot;
  p.u_h = h.herd_speed_share * p.u_a;  // ū^h1_df < ū_a [T21 §III-D]
  return p;
}

DefenderTeam::DefenderTeam(const Scenario& s)
    : p_(defender_team_params(s)),
      tracker_(SwarmTrackingParams{s.strings.max_length, s.num_defenders(), s.num_attackers(),
                                   s.herding.dbscan_min_pts, s.herding.dbscan_phi}),
      contact_(contact_speed_params(s)) {
  DefenderGroup g;
  g.id = 0;
  g.phase = Phase::gathering;
  for (int j = 0; j < p_.num_defenders; ++j) g.members.push_back(j);
  g.swarm = 0;  // the attackers start as one swarm, id 0 [C20 §III-1]
  g.timeline.push_back({Phase::gathering, 0.0});
  groups_.push_back(std::move(g));
}

std::unique_ptr<Controller> DefenderTeam::clone() const {
  return std::make_unique<DefenderTeam>(*this);
}

void DefenderTeam::drain_events(EventLog& out) {
  for (Event& e : events_) out.push_back(std::move(e));
  events_.clear();
}

void DefenderTeam::event(double t, EventData e) { events_.push_back(Event{t, std::move(e)}); }

void DefenderTeam::set_phase(DefenderGroup& g, Phase to, double t) {
  if (g.phase == to) return;
  event(t, PhaseEvent{g.id, g.phase, to});
  g.phase = to;
  g.progress_best.reset();  // the stall rule measures each phase afresh
  g.timeline.push_back({to, t});
}

void DefenderTeam::act(const Observation& obs, Commands& cmd) {
  if (static_cast<int>(cmd.u_defenders.size()) < p_.num_defenders)
    cmd.u_defenders.resize(p_.num_defenders);
  if (!planned_) {
    bool trigger = false;
    for (std::size_t i = 0; i < obs.attackers.size(); ++i)
      if ((obs.attacker_active.empty() || obs.attacker_active[i]) &&
          (!p_.h.gather_trigger_radius ||
           distance(obs.attackers[i].r, p_.protected_area.center) <= *p_.h.gather_trigger_radius))
        trigger = true;
    if (!trigger) {
      for (int j = 0; j < p_.num_defenders; ++j)
        cmd.u_defenders[j] = brake(obs.defenders[j], p_.drag, p_.u_d);
      return;
    }
    start_gathering(obs);
  }
  // Who is in which group this tick (collision_term's own-group test).
  owner_.assign(static_cast<std::size_t>(p_.num_defenders), -1);
  for (const DefenderGroup& g : groups_)
    for (int j : g.members) {
      assert(owner_[static_cast<std::size_t>(j)] < 0 && "a defender in two groups");
      owner_[static_cast<std::size_t>(j)] = g.id;
    }
  for (const Rider& r : riders_) owner_[static_cast<std::size_t>(r.defender)] = r.group;
  index_neighbours(obs);
  for (DefenderGroup& g : groups_) {
    switch (g.phase) {
      case Phase::gathering: control_gathering(g, obs, cmd); break;
      case Phase::seeking: control_seeking(g, obs, cmd); break;
      case Phase::enclosing: control_enclosing(g, obs, cmd); break;
      case Phase::herding:
      case Phase::done: control_herding(g, obs, cmd); break;
    }
  }
  control_interceptors(obs, cmd);
  control_riders(obs, cmd);
  contact_.apply(obs, cmd.u_defenders);  // every phase's commands, finished
  // Strings: a group keeps the strings between its line neighbours and, once closing, the one
  // between its two ends. Anything else (strings between runs after a split) is cut.
  std::vector<StringLink>& allowed = allowed_;
  allowed.clear();
  for (DefenderGroup& g : groups_) {
    if (g.restring) {  // a re-planned gathering line: every string of the group is cut
      g.restring = false;
      continue;
    }
    const int n = static_cast<int>(g.members.size());
    for (int l = 0; l + 1 < n; ++l) allowed.push_back(make_link(g.members[l], g.members[l + 1]));
    const bool closing =
        (g.phase == Phase::enclosing && g.enclose_stage == 2) || phase_holds_closed_net(g.phase);
    if (closing && n >= 3) allowed.push_back(make_link(g.members.front(), g.members.back()));
  }
  std::sort(allowed.begin(), allowed.end());
  for (const StringLink& l : obs.strings)
    if (!std::binary_search(allowed.begin(), allowed.end(), l)) cmd.cut.push_back(l);
}

std::vector<GroupSnapshot> DefenderTeam::groups() const {
  std::vector<GroupSnapshot> out;
  for (const DefenderGroup& g : groups_) {
    GroupSnapshot s;
    s.id = g.id;
    s.phase = g.phase;
    s.defenders = g.members;
    s.swarm = g.swarm;
    s.closed = net_closed(g);
    s.formation_center = g.r_df;
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end(),
            [](const GroupSnapshot& a, const GroupSnapshot& b) { return a.id < b.id; });
  return out;
}

std::vector<SwarmSnapshot> DefenderTeam::swarms() const {
  std::vector<SwarmSnapshot> out;
  for (const TrackedSwarm& s : tracker_.swarms())
    out.push_back({s.id, s.center, s.radius, s.size()});
  return out;
}

std::vector<std::pair<int, std::vector<PhaseStart>>> DefenderTeam::timelines() const {
  std::vector<std::pair<int, std::vector<PhaseStart>>> out;
  for (const DefenderGroup& g : groups_) out.emplace_back(g.id, g.timeline);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

void DefenderTeam::fill_snapshot(Snapshot& snap) const {
  snap.groups = groups();
  snap.swarms = swarms();
  const int na = p_.num_attackers;
  const std::vector<std::optional<int>> swarm_of = tracker_.swarm_of_attacker(na);
  for (AgentSnapshot& a : snap.agents) {
    if (a.team == Team::defender) {
      for (const DefenderGroup& g : groups_)
        if (slot_of(g, a.id) >= 0) {
          a.group = g.id;
          a.phase = g.phase;
        }
    } else if (a.id >= 0 && a.id < na && swarm_of[static_cast<std::size_t>(a.id)]) {
      a.group = swarm_of[static_cast<std::size_t>(a.id)];
    }
  }
}

}  // namespace stringnet
