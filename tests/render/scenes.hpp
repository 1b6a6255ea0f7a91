#pragma once
// Hand-built scenes for the render tests, the golden frames and the render benchmark:
// plain Scenario + Snapshot + Trails, no simulation involved. Positions follow the paper's
// pictures (C20 Fig. 3): an Open-StringNet line facing a swarm, a closing net, a closed net
// herding into a safe area, two groups at once, and a paper-sized 18-vs-18 frame.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "stringnet/model/scenario.hpp"
#include "stringnet/model/snapshot.hpp"
#include "stringnet/render/trails.hpp"

namespace stringnet::render::scenes {

struct Scene {
  std::string name;
  Scenario scenario;
  Snapshot snapshot;
  std::vector<Snapshot> history;  // earlier snapshots, oldest first (fed to Trails)
};

inline Scenario base_scenario() {
  Scenario s;
  s.name = "render-scene";
  s.protected_area = {{0.0, 0.0}, 45.0};
  s.safe_areas = {{{420.0, 330.0}, 90.0}, {{-420.0, 330.0}, 90.0}};
  s.strings.max_length = 40.0;
  return s;
}

inline int add_agent(Snapshot& s, Team team, Vec2 r, Vec2 v, int group, Phase phase) {
  int id = 0;
  for (const AgentSnapshot& a : s.agents)
    if (a.team == team) ++id;
  AgentSnapshot a;
  a.id = id;
  a.team = team;
  a.r = r;
  a.v = v;
  if (group >= 0) a.group = group;
  a.phase = phase;
  s.agents.push_back(a);
  return id;
}

/// Attackers first, then defenders (the Snapshot convention).
inline void sort_agents(Snapshot& s) {
  std::stable_partition(s.agents.begin(), s.agents.end(),
                        [](const AgentSnapshot& a) { return a.team == Team::attacker; });
}

/// A compact blob of n attackers around c (a sunflower spiral, spacing ~`spacing` m).
inline std::vector<Vec2> blob(Vec2 c, int n, double spacing) {
  std::vector<Vec2> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double r = spacing * 0.55 * std::sqrt(i + 0.5);
    out.push_back(c + heading(golden * i) * r);
  }
  return out;
}

/// The swarm circle of the attackers of swarm `id`: centroid and max distance (C20 §IV-A).
inline void add_swarm(Snapshot& s, int id) {
  Vec2 c;
  int n = 0;
  for (const AgentSnapshot& a : s.agents)
    if (a.team == Team::attacker && a.group == id) {
      c += a.r;
      ++n;
    }
  if (n == 0) return;
  c = c / n;
  double r = 0.0;
  for (const AgentSnapshot& a : s.agents)
    if (a.team == Team::attacker && a.group == id) r = std::max(r, distance(a.r, c));
  s.swarms.push_back({id, c, r, n});
}

/// Defenders `ids` in order on a polyline of slots, strings between neighbours
/// (and the closing string when `closed`).
inline GroupSnapshot add_group(Snapshot& s, int id, Phase phase, const std::vector<Vec2>& slots,
                               Vec2 v, bool closed, int swarm, int strings_missing = 0) {
  GroupSnapshot g;
  g.id = id;
  g.phase = phase;
  g.closed = closed;
  g.swarm = swarm;
  Vec2 c;
  for (Vec2 p : slots) {
    g.defenders.push_back(add_agent(s, Team::defender, p, v, id, phase));
    c += p;
  }
  g.formation_center = c / static_cast<double>(slots.size());
  const int n = static_cast<int>(g.defenders.size());
  const int links = (closed ? n : n - 1) - strings_missing;
  for (int i = 0; i < links; ++i)
    s.strings.push_back(make_link(g.defenders[static_cast<std::size_t>(i)],
                                  g.defenders[static_cast<std::size_t>((i + 1) % n)]));
  s.groups.push_back(g);
  return g;
}

inline std::vector<Vec2> line_slots(Vec2 c, double theta, int n, double spacing) {
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int l = 0; l < n; ++l) out.push_back(c + heading(theta) * ((l - 0.5 * (n - 1)) * spacing));
  return out;
}

/// Closed-StringNet slots: angles θ + π(2l−1)/n on a circle of radius ρ (T21 eq. 19-22).
inline std::vector<Vec2> ring_slots(Vec2 c, double rho, int n, double theta,
                                    double arc = 2.0 * std::numbers::pi) {
  std::vector<Vec2> out;
  for (int l = 1; l <= n; ++l)
    out.push_back(c + heading(theta + arc * (2 * l - 1) / (2.0 * n)) * rho);
  return out;
}

/// Earlier snapshots: every agent moved back along its velocity (straight-line history).
inline std::vector<Snapshot> straight_history(const Snapshot& now, int samples, double interval) {
  std::vector<Snapshot> out;
  for (int k = samples; k >= 1; --k) {
    Snapshot s = now;
    s.t = now.t - k * interval;
    for (AgentSnapshot& a : s.agents) a.r = a.r - a.v * (k * interval);
    out.push_back(s);
  }
  return out;
}

inline void finish(Scene& sc, int history = 24, double interval = 1.0) {
  sort_agents(sc.snapshot);
  sc.history = straight_history(sc.snapshot, history, interval);
}

/// Seeking: an Open-StringNet line of 10 defenders between P and an approaching swarm of 10.
inline Scene open_line() {
  Scene sc{"open_line", base_scenario(), {}, {}};
  Snapshot& s = sc.snapshot;
  s.t = 74.5;
  for (Vec2 p : blob({15.0, 330.0}, 10, 9.0))
    add_agent(s, Team::attacker, p, {-0.4, -5.8}, 0, Phase::seeking);
  add_swarm(s, 0);
  add_group(s, 0, Phase::seeking, line_slots({0.0, 200.0}, 0.05, 10, 38.0), {0.6, 4.5}, false, 0);
  finish(sc);
  return sc;
}

/// Enclosing: 8 defenders wrapping a swarm of 6, the closing string not attached yet.
inline Scene closing_net() {
  Scene sc{"closing_net", base_scenario(), {}, {}};
  Snapshot& s = sc.snapshot;
  s.t = 152.3;
  const Vec2 c{40.0, 125.0};
  for (Vec2 p : blob(c, 6, 8.0)) add_agent(s, Team::attacker, p, {-1.0, -2.5}, 0, Phase::enclosing);
  add_swarm(s, 0);
  // The net came up from below (between the swarm and P) and wraps around it; its two end
  // defenders are still ~40° apart, behind the swarm (the gap is centred on the top).
  const double arc = 2.0 * std::numbers::pi * 0.89;
  add_group(s, 0, Phase::enclosing, ring_slots(c, 30.0, 8, -std::numbers::pi / 2 - arc / 2, arc),
            {-0.5, 2.0}, false, 0);
  finish(sc, 24, 0.8);
  return sc;
}

/// Herding: a closed hexagon around 5 attackers, close to S1.
inline Scene closed_herding() {
  Scene sc{"closed_herding", base_scenario(), {}, {}};
  // A fixed view on the net and S1 (Scenario::render's fixed view).
  sc.scenario.render.view = ViewMode::fixed;
  sc.scenario.render.view_center = {352.0, 288.0};
  sc.scenario.render.view_width = 330.0;
  Snapshot& s = sc.snapshot;
  s.t = 348.2;
  const Vec2 c{300.0, 250.0};
  const Vec2 v = unit(Vec2{420.0, 330.0} - c) * 4.2;
  for (Vec2 p : blob(c, 5, 8.0)) add_agent(s, Team::attacker, p, v, 0, Phase::herding);
  add_swarm(s, 0);
  add_group(s, 0, Phase::herding, ring_slots(c, 28.0, 6, 0.3), v, true, 0);
  finish(sc, 30, 2.0);
  return sc;
}

/// Two groups: a closed pentagon herding 5 attackers towards S2 and an open line of 7 seeking
/// a swarm of 7.
inline Scene two_groups() {
  Scene sc{"two_groups", base_scenario(), {}, {}};
  Snapshot& s = sc.snapshot;
  s.t = 171.0;
  const Vec2 c1{-190.0, 210.0};
  const Vec2 v1 = unit(Vec2{-420.0, 330.0} - c1) * 4.2;
  for (Vec2 p : blob(c1, 5, 8.0)) add_agent(s, Team::attacker, p, v1, 0, Phase::herding);
  const Vec2 c2{140.0, 330.0};
  for (Vec2 p : blob(c2, 7, 9.0)) add_agent(s, Team::attacker, p, {-0.8, -5.5}, 1, Phase::seeking);
  add_swarm(s, 0);
  add_swarm(s, 1);
  add_group(s, 0, Phase::herding, ring_slots(c1, 27.0, 5, 0.9), v1, true, 0);
  add_group(s, 1, Phase::seeking, line_slots({110.0, 230.0}, 0.35, 7, 38.0), {2.0, 4.0}, false, 1);
  finish(sc, 30, 1.5);
  return sc;
}

/// The paper run's scale (C20 §V): P (0, 200) r 45, S1/S2 (±1500, 1500) r 150, three groups
/// of 5, 6 and 7 defenders in closed nets herding 18 attackers; 36 agents in all.
inline Scene paper_run() {
  Scene sc{"paper_run", base_scenario(), {}, {}};
  sc.scenario.protected_area = {{0.0, 200.0}, 45.0};
  sc.scenario.safe_areas = {{{1500.0, 1500.0}, 150.0}, {{-1500.0, 1500.0}, 150.0}};
  Snapshot& s = sc.snapshot;
  s.t = 348.21;
  const Vec2 centres[3] = {{-900.0, 1050.0}, {700.0, 980.0}, {950.0, 1200.0}};
  const Vec2 goals[3] = {{-1500.0, 1500.0}, {1500.0, 1500.0}, {1500.0, 1500.0}};
  const int sizes[3] = {5, 6, 7};
  for (int k = 0; k < 3; ++k) {
    const Vec2 v = unit(goals[k] - centres[k]) * 4.2;
    for (Vec2 p : blob(centres[k], sizes[k], 8.0))
      add_agent(s, Team::attacker, p, v, k, Phase::herding);
  }
  for (int k = 0; k < 3; ++k) add_swarm(s, k);
  for (int k = 0; k < 3; ++k) {
    const Vec2 v = unit(goals[k] - centres[k]) * 4.2;
    add_group(s, k, Phase::herding, ring_slots(centres[k], 26.0 + 2.0 * k, sizes[k], 0.2 * k), v,
              true, k);
  }
  finish(sc, 40, 2.0);
  return sc;
}

inline std::vector<Scene> golden_scenes() {
  return {open_line(), closing_net(), closed_herding(), two_groups()};
}

/// The trails of a scene's history (and of the snapshot itself).
inline Trails trails_of(const Scene& sc, int length = 40, double interval = 0.5) {
  Trails t(length, interval);
  for (const Snapshot& s : sc.history) t.push(s);
  t.push(sc.snapshot);
  return t;
}

}  // namespace stringnet::render::scenes
