// The DefenderTeam on plain data (no Box2D): scripted attackers, defenders integrated with
// r' = v, v' = u − C_D‖v‖v (RK4), strings attached by the attach rule of the loop.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "stringnet/controllers/defender_team.hpp"
#include "stringnet/controllers/formations.hpp"

using namespace stringnet;

namespace {

void rk4(AgentState& s, Vec2 u, double cd, double dt) {
  auto acc = [&](Vec2 w) { return u - cd * norm(w) * w; };
  const Vec2 v = s.v;
  const Vec2 k1r = v, k1v = acc(v);
  const Vec2 k2r = v + 0.5 * dt * k1v, k2v = acc(v + 0.5 * dt * k1v);
  const Vec2 k3r = v + 0.5 * dt * k2v, k3v = acc(v + 0.5 * dt * k2v);
  const Vec2 k4r = v + dt * k3v, k4v = acc(v + dt * k3v);
  s.r += (dt / 6) * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
  s.v += (dt / 6) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

bool inside(Vec2 p, const std::vector<Vec2>& poly) {
  bool in = false;
  for (std::size_t i = 0, k = poly.size() - 1; i < poly.size(); k = i++) {
    const Vec2 a = poly[i], b = poly[k];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

/// A plain-data stand-in for the step loop.
struct PlainWorld {
  Scenario sc;
  Observation obs;
  std::set<StringLink> strings;
  // Scripted attacker velocities: (t, attacker id, world) → velocity.
  std::function<Vec2(double, int, const PlainWorld&)> attacker_velocity;
  double max_u = 0.0;
  int rejected = 0;
  std::vector<StringLink> last_attach;

  explicit PlainWorld(const Scenario& s) : sc(s) {
    obs.dt = s.dt;
    for (Vec2 p : s.attackers.positions) obs.attackers.push_back({p, {}});
    for (Vec2 p : s.defenders.positions) obs.defenders.push_back({p, {}});
    obs.attacker_active.assign(obs.attackers.size(), true);
  }

  /// The closed nets as polygons (every member of degree 2 in a cycle).
  std::vector<std::vector<Vec2>> nets() const {
    const int nd = static_cast<int>(obs.defenders.size());
    std::vector<std::vector<int>> adj(nd);
    for (const StringLink& l : strings) {
      adj[l.a].push_back(l.b);
      adj[l.b].push_back(l.a);
    }
    std::vector<bool> seen(nd, false);
    std::vector<std::vector<Vec2>> out;
    for (int s = 0; s < nd; ++s) {
      if (seen[s] || adj[s].size() != 2) continue;
      std::vector<Vec2> poly{obs.defenders[s].r};
      seen[s] = true;
      int prev = s, cur = adj[s][0];
      bool ok = true;
      while (cur != s) {
        if (adj[cur].size() != 2 || seen[cur]) {
          ok = false;
          break;
        }
        seen[cur] = true;
        poly.push_back(obs.defenders[cur].r);
        const int nx = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
        prev = cur;
        cur = nx;
      }
      if (ok && poly.size() >= 3) out.push_back(poly);
    }
    return out;
  }

  bool enclosed(int i) const {
    for (const auto& p : nets())
      if (inside(obs.attackers[i].r, p)) return true;
    return false;
  }

  void step(Controller& team) {
    Commands cmd;
    cmd.u_defenders.assign(obs.defenders.size(), {});
    cmd.u_attackers.assign(obs.attackers.size(), {});
    control_tick(team, obs, cmd);
    for (const Vec2& u : cmd.u_defenders) max_u = std::max(max_u, norm(u));
    for (StringLink l : cmd.cut) strings.erase(make_link(l.a, l.b));
    last_attach = cmd.attach;
    for (StringLink l : cmd.attach) {
      l = make_link(l.a, l.b);
      if (distance(obs.defenders[l.a].r, obs.defenders[l.b].r) <=
          sc.strings.attach_distance_or_default())
        strings.insert(l);
      else
        ++rejected;
    }
    for (std::size_t j = 0; j < obs.defenders.size(); ++j)
      rk4(obs.defenders[j], saturate(cmd.u_defenders[j], sc.defenders.u_max), sc.drag, sc.dt);
    std::vector<Vec2> va(obs.attackers.size());
    for (std::size_t i = 0; i < obs.attackers.size(); ++i)
      va[i] = attacker_velocity(obs.t, static_cast<int>(i), *this);
    for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
      obs.attackers[i].v = va[i];
      obs.attackers[i].r += sc.dt * va[i];
    }
    obs.t += sc.dt;
    obs.strings.assign(strings.begin(), strings.end());
  }

  double nearest_defender(Vec2 p) const {
    double d = 1e18;
    for (const AgentState& s : obs.defenders) d = std::min(d, distance(s.r, p));
    return d;
  }
  Vec2 defender_mean_velocity() const {
    Vec2 v;
    for (const AgentState& s : obs.defenders) v += s.v;
    return v / static_cast<double>(obs.defenders.size());
  }
};

Scenario base_scenario(int nd, int na, Vec2 attackers_at) {
  Scenario s;
  s.name = "plain";
  s.dt = 0.02;
  s.drag = 0.2;
  s.protected_area = {{0, 200}, 45.0};
  s.safe_areas = {{{500, 750}, 108.0}, {{-1500, 1500}, 150.0}};
  s.strings.max_length = 40.0;
  const Vec2 around[] = {{-300, -100}, {250, 0},    {-100, 400}, {400, 300},
                         {0, -200},    {-400, 250}, {150, -300}, {300, -150},
                         {-250, -250}, {100, 150},  {-150, 100}, {450, 50}};
  for (int j = 0; j < nd; ++j) s.defenders.positions.push_back(around[j]);
  // Attackers on a small hexagonal patch (8 m spacing).
  s.attackers.positions.push_back(attackers_at);
  int ring = 0;
  while (static_cast<int>(s.attackers.positions.size()) < na) {
    ++ring;
    for (int k = 0; k < 6 * ring && static_cast<int>(s.attackers.positions.size()) < na; ++k)
      s.attackers.positions.push_back(attackers_at +
                                      8.0 * ring * heading(2 * std::acos(-1.0) * k / (6 * ring)));
  }
  return s;
}

/// Attackers fly at P at v̄_a until a defender is within `stop_range` of them, then brake to a
/// halt (scripted risk-averse attackers); inside a closed net they move with the net.
Vec2 scripted(double t, int i, const PlainWorld& w, Vec2 cruise, double stop_range) {
  const AgentState& a = w.obs.attackers[i];
  if (w.enclosed(i)) return w.defender_mean_velocity();
  if (w.nearest_defender(a.r) < stop_range) return a.v * std::exp(-w.sc.dt / 3.0);
  (void)t;
  return cruise;
}

/// Steps until every group's net is closed (or t_max); the events drained into `ev`.
bool run_until_closed(PlainWorld& w, DefenderTeam& team, EventLog& ev, double t_max) {
  while (w.obs.t < t_max) {
    w.step(team);
    team.drain_events(ev);
    bool all = true;
    for (const DefenderGroup& g : team.group_states()) all = all && g.closed;
    if (all) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("DefenderTeam gathers in time, seeks, encloses, closes and herds one swarm",
          "[controllers]") {
  const Scenario sc = base_scenario(6, 6, {0, 1000});
  PlainWorld w(sc);
  const double v_a = std::sqrt(sc.attackers.u_max / sc.drag);
  const Vec2 to_p = unit(sc.protected_area.center - sc.attackers.positions[0]);
  w.attacker_velocity = [&](double t, int i, const PlainWorld& pw) {
    return scripted(t, i, pw, v_a * to_p, 80.0);
  };
  DefenderTeam team(sc);
  std::map<Phase, double> first;
  double gather_end_lead = -1.0;
  double closed_at = -1.0, herd_dist0 = -1.0, herd_dist_min = 1e18;
  bool checked_net = false;
  for (int k = 0; k < 40000; ++k) {
    w.step(team);
    const DefenderGroup& g = team.group_states().front();
    if (!first.count(g.phase)) first[g.phase] = w.obs.t;
    if (g.phase == Phase::seeking && gather_end_lead < 0) {
      // Lead left when the line is formed: time for the attackers' centre to reach the line.
      Vec2 c;
      for (const AgentState& a : w.obs.attackers) c += a.r;
      c = c / 6.0;
      gather_end_lead = dot(c - team.gathering_plan().center, -to_p) / v_a;
    }
    if (g.phase == Phase::herding && !checked_net) {
      checked_net = true;
      closed_at = w.obs.t;
      // Every member within b_d of its closed-circle slot and the closing string attached.
      CHECK(g.closed);
      CHECK(w.strings.count(make_link(g.members.front(), g.members.back())) == 1);
      const TrackedSwarm* s = team.tracker().find(g.swarm);
      REQUIRE(s);
      FormationFrame f;
      f.r = s->center;
      f.phi = g.phi_e;
      const int n = static_cast<int>(g.members.size());
      for (int l = 0; l < n; ++l)
        CHECK(distance(w.obs.defenders[g.members[l]].r, circle_slot(f, n, l, g.rho_sn).r) <=
              sc.herding.b_d + 0.5);
      for (int i = 0; i < 6; ++i) CHECK(w.enclosed(i));
      herd_dist0 = distance(g.r_df, sc.safe_areas[0].center);
    }
    if (g.phase == Phase::herding || g.phase == Phase::done)
      herd_dist_min = std::min(herd_dist_min, distance(g.r_df, sc.safe_areas[0].center));
    if (g.phase == Phase::done) break;
  }
  const DefenderGroup& g = team.group_states().front();
  INFO("gathering plan lead " << team.gathering_plan().lead << " t_gather "
                              << team.gathering_plan().t_gather);
  REQUIRE(first.count(Phase::seeking));
  REQUIRE(first.count(Phase::enclosing));
  REQUIRE(first.count(Phase::herding));
  CHECK(team.gathering_plan().feasible);
  // Gathered in time: the line was complete before the attackers reached it.
  CHECK(gather_end_lead > 0.25 * sc.herding.gather_margin);
  CHECK(first[Phase::seeking] <= team.gathering_plan().t_gather + sc.herding.gather_margin);
  CHECK(first[Phase::enclosing] > first[Phase::seeking]);
  CHECK(closed_at > first[Phase::enclosing]);
  // Herded to the closest safe area: the centre approached it and the swarm ended inside.
  CHECK(g.safe_area == 0);
  CHECK(herd_dist_min < 0.25 * herd_dist0);
  CHECK(g.phase == Phase::done);
  for (const AgentState& a : w.obs.attackers) CHECK(sc.safe_areas[0].contains(a.r));
  CHECK(w.max_u <= sc.defenders.u_max + 1e-9);
  CHECK(w.rejected == 0);
  // Timeline and snapshot.
  const auto tl = team.timelines();
  REQUIRE(tl.size() == 1);
  CHECK(tl[0].second.size() == 5);
  Snapshot snap;
  for (int i = 0; i < 6; ++i) {
    AgentSnapshot a;
    a.id = i;
    a.team = Team::attacker;
    snap.agents.push_back(a);
  }
  for (int j = 0; j < 6; ++j) {
    AgentSnapshot a;
    a.id = j;
    a.team = Team::defender;
    snap.agents.push_back(a);
  }
  team.fill_snapshot(snap);
  REQUIRE(snap.groups.size() == 1);
  CHECK(snap.groups[0].closed);
  CHECK(snap.swarms.size() == 1);
  for (const AgentSnapshot& a : snap.agents) {
    CHECK(a.group == 0);
    if (a.team == Team::defender)
      CHECK(a.phase == Phase::done);
    else
      CHECK_FALSE(a.phase.has_value());  // a phase is a defender group's, never an attacker's
  }
  EventLog ev;
  team.drain_events(ev);
  int phases = 0;
  for (const Event& e : ev) phases += std::holds_alternative<PhaseEvent>(e.data);
  CHECK(phases == 5);  // none → gathering → seeking → enclosing → herding → done
  EventLog again;
  team.drain_events(again);
  CHECK(again.empty());
}

TEST_CASE("DefenderTeam splits into groups of the swarms' sizes along contiguous runs",
          "[controllers]") {
  const Scenario sc = base_scenario(10, 10, {0, 1000});
  PlainWorld w(sc);
  const double v_a = std::sqrt(sc.attackers.u_max / sc.drag);
  const std::set<int> left{0, 2, 4, 6};
  // The parts move apart from t = 5 s while the defenders gather, then head for P again.
  w.attacker_velocity = [&](double t, int i, const PlainWorld& pw) {
    Vec2 cruise = v_a * Vec2{0, -1};
    if (t > 5.0) cruise = v_a * unit(left.count(i) ? Vec2{-1, -1.2} : Vec2{1, -1.2});
    if (t > 30.0) cruise = v_a * unit(sc.protected_area.center - pw.obs.attackers[i].r);
    return scripted(t, i, pw, cruise, 80.0);
  };
  DefenderTeam team(sc);
  std::vector<int> line_order;
  bool split_seen = false;
  EventLog ev;
  for (int k = 0; k < 20000 && !split_seen; ++k) {
    w.step(team);
    if (team.gathering_planned() && line_order.empty())
      line_order = team.group_states().front().members;
    split_seen = team.group_states().size() >= 2;
    team.drain_events(ev);
  }
  REQUIRE(split_seen);
  const auto& groups = team.group_states();
  REQUIRE(groups.size() == 2);
  const AssignmentEvent* assigned = nullptr;
  std::map<int, std::string> replanned;  // group → reason
  bool group_split = false, swarm_split = false;
  for (const Event& e : ev) {
    if (const auto* a = std::get_if<AssignmentEvent>(&e.data)) assigned = a;
    if (const auto* r = std::get_if<GatheringReplannedEvent>(&e.data))
      replanned[r->group] = r->reason;
    group_split = group_split || std::holds_alternative<GroupSplitEvent>(e.data);
    swarm_split = swarm_split || std::holds_alternative<SwarmSplitEvent>(e.data);
  }
  REQUIRE(assigned);
  CHECK(assigned->status == "optimal");
  REQUIRE(assigned->groups.size() == 2);
  CHECK(group_split);
  CHECK(swarm_split);
  std::vector<int> sizes;
  for (const auto& run : assigned->groups) {
    const DefenderGroup* g = nullptr;
    for (const DefenderGroup& x : groups)
      if (x.id == run.group) g = &x;
    REQUIRE(g);
    const TrackedSwarm* s = team.tracker().find(g->swarm);
    REQUIRE(s);
    CHECK(run.swarm == g->swarm);
    CHECK(static_cast<int>(run.members.size()) == s->size());  // R_d(|A_k|) = |A_k| (N_d = N_a)
    sizes.push_back(static_cast<int>(run.members.size()));
    // The C2GAP run is a contiguous run of the gathering line, in line order.
    auto it = std::find(line_order.begin(), line_order.end(), run.members.front());
    REQUIRE(it != line_order.end());
    for (std::size_t l = 0; l < run.members.size(); ++l, ++it) {
      REQUIRE(it != line_order.end());
      CHECK(*it == run.members[l]);
    }
    // The left swarm went to the run on the left end of the line (slot 1 is on the left of φ,
    // and φ points up towards the attackers, so slot 1 is on the −x side).
    CHECK((run.members.front() == line_order.front()) == (left.count(s->members.front()) > 0));
    // Split while gathering: the run re-plans its own line for its swarm, with the same defenders.
    CHECK(g->phase == Phase::gathering);
    CHECK(replanned[g->id] == "split");
    // (The run may give its ends to intercept strays: interception.cpp.)
    for (int j : g->members) CHECK(std::count(run.members.begin(), run.members.end(), j) == 1);
  }
  std::sort(sizes.begin(), sizes.end());
  CHECK(sizes == std::vector<int>{4, 6});
  // The strings between the two groups are cut on the next tick.
  w.step(team);
  const DefenderGroup& a = groups[0];
  const DefenderGroup& b = groups[1];
  for (int x : a.members)
    for (int y : b.members) CHECK(w.strings.count(make_link(x, y)) == 0);
  // Each group then encloses its own swarm (within 30000 ticks).
  run_until_closed(w, team, ev, w.obs.t + 30000 * sc.dt);
  for (const DefenderGroup& g : team.group_states()) CHECK(g.closed);
  CHECK(w.max_u <= sc.defenders.u_max + 1e-9);
}

TEST_CASE("a cloned DefenderTeam steps identically", "[controllers]") {
  const Scenario sc = base_scenario(6, 6, {0, 1000});
  PlainWorld w(sc);
  const double v_a = std::sqrt(sc.attackers.u_max / sc.drag);
  w.attacker_velocity = [&](double t, int i, const PlainWorld& pw) {
    return scripted(t, i, pw, v_a * Vec2{0, -1}, 80.0);
  };
  DefenderTeam team(sc);
  for (int k = 0; k < 3000; ++k) w.step(team);
  std::unique_ptr<Controller> copy = team.clone();
  PlainWorld w2 = w;
  for (int k = 0; k < 6000; ++k) {
    w.step(team);
    w2.step(*copy);
    for (std::size_t j = 0; j < w.obs.defenders.size(); ++j) {
      REQUIRE(w.obs.defenders[j].r == w2.obs.defenders[j].r);
      REQUIRE(w.obs.defenders[j].v == w2.obs.defenders[j].v);
    }
    REQUIRE(w.strings == w2.strings);
  }
  CHECK(team.group_states().front().phase ==
        static_cast<const DefenderTeam&>(*copy).group_states().front().phase);
}

TEST_CASE("R_d: |A_k| defenders per swarm when the counts match, else proportional with >= 3",
          "[controllers]") {
  CHECK(defenders_per_swarm(18, {5, 13}) == std::vector<int>{5, 13});
  CHECK(defenders_per_swarm(13, {6, 7}) == std::vector<int>{6, 7});
  CHECK(defenders_per_swarm(8, {6}) == std::vector<int>{8});
  CHECK(defenders_per_swarm(12, {4, 4, 8}) == std::vector<int>{3, 3, 6});
  CHECK(defenders_per_swarm(10, {3, 3, 12}) == std::vector<int>{3, 3, 4});
  CHECK(defenders_per_swarm(9, {3, 3, 12}) == std::vector<int>{3, 3, 3});
  CHECK(defenders_per_swarm(20, {5, 10}) == std::vector<int>{7, 13});
  for (int m = 6; m < 30; ++m) {
    const std::vector<int> R = defenders_per_swarm(m, {3, 7});
    CHECK(R[0] + R[1] == m);
    CHECK(R[0] >= 3);
    CHECK(R[1] >= R[0]);
  }
}

TEST_CASE("assignment falls back down the solver chain to contiguous runs in angle order",
          "[controllers]") {
  AssignmentProblem p;
  for (int j = 0; j < 6; ++j) p.defenders.push_back({-100.0 + 40.0 * j, 0.0});
  p.swarms.push_back({{-100, 200}, 3});
  p.swarms.push_back({{100, 200}, 3});
  // Well-formed: the first solver answers.
  const AssignmentChain ok = solve_with_fallback(p, "exact", 4, Budget{1.0}, Vec2{-1, 0});
  CHECK(ok.failures.empty());
  CHECK(ok.solver == "exact");
  CHECK(ok.result.swarm_of_defender == std::vector<int>{0, 0, 0, 1, 1, 1});
  // A non-finite swarm centre makes every solver refuse the problem: milp, exact and hierarchical
  // fail in turn, and the runs follow the order of the centres along the line axis.
  p.swarms[1].center = {std::nan(""), 200.0};
  const AssignmentChain fb = solve_with_fallback(p, "milp", 4, Budget{1.0}, Vec2{-1, 0});
  REQUIRE(fb.failures.size() == 3);
  CHECK(fb.failures[0].solver == "milp");
  CHECK(fb.failures[1].solver == "exact");
  CHECK(fb.failures[2].solver == "hierarchical");
  CHECK(fb.solver == "angle_order");
  CHECK(is_feasible(p, fb.result.swarm_of_defender));
  // Starting lower in the chain skips the solvers above.
  CHECK(solve_with_fallback(p, "hierarchical", 4, Budget{1.0}, Vec2{-1, 0}).failures.size() == 1);
}

TEST_CASE("stall rule: a group that cannot gain on its swarm re-gathers in front of it",
          "[controllers]") {
  Scenario sc = base_scenario(6, 6, {0, 1000});
  sc.herding.stall_window = 20.0;
  PlainWorld w(sc);
  const double v_a = std::sqrt(sc.attackers.u_max / sc.drag);
  const double v_d = std::sqrt(sc.defenders.u_max / sc.drag);
  const Vec2 to_p = unit(sc.protected_area.center - sc.attackers.positions[0]);
  // The attackers fly at P until a defender is within 150 m, then flee from the defenders'
  // centre at v̄_d: no group can gain on them.
  w.attacker_velocity = [&](double, int i, const PlainWorld& pw) {
    const Vec2 r = pw.obs.attackers[i].r;
    if (pw.nearest_defender(r) > 150.0) return v_a * to_p;
    Vec2 c;
    for (const AgentState& d : pw.obs.defenders) c += d.r;
    c = c / static_cast<double>(pw.obs.defenders.size());
    Vec2 a;
    for (const AgentState& s : pw.obs.attackers) a += s.r;
    return v_d * unit(a / static_cast<double>(pw.obs.attackers.size()) - c);
  };
  DefenderTeam team(sc);
  std::optional<StallEvent> stall;
  std::optional<GatheringReplannedEvent> replan;
  double stall_t = -1.0, seek_t = -1.0;
  for (int k = 0; k < 40000 && !replan; ++k) {
    w.step(team);
    const DefenderGroup& g = team.group_states().front();
    if (g.phase == Phase::seeking && seek_t < 0) seek_t = w.obs.t;
    EventLog ev;
    team.drain_events(ev);
    for (const Event& e : ev) {
      if (const auto* s = std::get_if<StallEvent>(&e.data)) {
        stall = *s;
        stall_t = e.t;
      }
      if (const auto* r = std::get_if<GatheringReplannedEvent>(&e.data)) replan = *r;
    }
  }
  REQUIRE(stall);
  REQUIRE(replan);
  CHECK(replan->reason == "stall");
  CHECK(replan->group == stall->group);
  // No progress of more than b_d for a whole window, and not before the group sought.
  CHECK(stall_t - stall->since >= sc.herding.stall_window - 1e-9);
  CHECK(stall->since >= seek_t);
  const DefenderGroup& g = team.group_states().front();
  CHECK(g.phase == Phase::gathering);
  CHECK(g.members == replan->members);
  // The new line lies on the swarm's path to P, across it: its centre on the segment from the
  // swarm's centre to P, its heading facing the swarm.
  const TrackedSwarm* s = team.tracker().find(g.swarm);
  REQUIRE(s);
  const Vec2 path = sc.protected_area.center - s->center;
  const Vec2 off = g.r_df - s->center;
  CHECK(std::abs(cross(unit(path), off)) < 1e-6 * norm(path));
  CHECK(dot(off, path) >= 0.0);
  CHECK(dot(off, path) <= dot(path, path));
  CHECK(std::abs(wrap_angle(g.phi - std::atan2(-path.y, -path.x))) < 1e-9);
  CHECK(w.max_u <= sc.defenders.u_max + 1e-9);
}

namespace {

/// 12 defenders and two patches of 6 attackers at a and b.
Scenario two_swarms(Vec2 a, Vec2 b) {
  Scenario sc = base_scenario(12, 6, a);
  const Scenario other = base_scenario(12, 6, b);
  for (Vec2 p : other.attackers.positions) sc.attackers.positions.push_back(p);
  return sc;
}

/// two_swarms' patches each fly to `meet` (both arrive together, on top of each other), then at P;
/// they stop as `scripted` does.
std::function<Vec2(double, int, const PlainWorld&)> meet_then_p(const Scenario& sc, Vec2 meet) {
  const double v_a = std::sqrt(sc.attackers.u_max / sc.drag);
  const double t_meet = distance(meet, sc.attackers.positions[0]) / v_a;
  return [&sc, meet, v_a, t_meet](double t, int i, const PlainWorld& pw) {
    const Vec2 start = sc.attackers.positions[i < 6 ? 0 : 6];
    const Vec2 cruise =
        t < t_meet ? v_a * unit(meet - start) : v_a * unit(sc.protected_area.center - meet);
    return scripted(t, i, pw, cruise, 80.0);
  };
}

}  // namespace

TEST_CASE("two swarms at t = 0: one gathering line and one closed net each", "[controllers]") {
  const Scenario sc = two_swarms({-400, 1000}, {400, 1000});
  PlainWorld w(sc);
  const double v_a = std::sqrt(sc.attackers.u_max / sc.drag);
  w.attacker_velocity = [&](double t, int i, const PlainWorld& pw) {
    return scripted(t, i, pw, v_a * unit(sc.protected_area.center - pw.obs.attackers[i].r), 80.0);
  };
  DefenderTeam team(sc);
  EventLog ev;
  REQUIRE(run_until_closed(w, team, ev, 800.0));
  REQUIRE(team.group_states().size() == 2);
  int replans = 0;
  for (const Event& e : ev)
    if (const auto* r = std::get_if<GatheringReplannedEvent>(&e.data))
      replans += r->reason == "split";
  CHECK(replans == 2);
  for (const DefenderGroup& g : team.group_states()) {
    const TrackedSwarm* s = team.tracker().find(g.swarm);
    REQUIRE(s);
    CHECK(g.members.size() == 6);
    CHECK(s->size() == 6);
    for (int i : s->members) CHECK(w.enclosed(i));
  }
  CHECK(w.max_u <= sc.defenders.u_max + 1e-9);
}

TEST_CASE("two swarms that meet merge, and so do their groups", "[controllers]") {
  const Scenario sc = two_swarms({-200, 1100}, {200, 1100});
  PlainWorld w(sc);
  w.attacker_velocity = meet_then_p(sc, {0, 900});
  DefenderTeam team(sc);
  EventLog ev;
  REQUIRE(run_until_closed(w, team, ev, 800.0));
  bool swarm_merge = false, group_merge = false, replanned = false;
  for (const Event& e : ev) {
    swarm_merge = swarm_merge || std::holds_alternative<SwarmMergeEvent>(e.data);
    group_merge = group_merge || std::holds_alternative<GroupMergeEvent>(e.data);
    if (const auto* r = std::get_if<GatheringReplannedEvent>(&e.data))
      replanned = replanned || r->reason == "merge";
  }
  CHECK(swarm_merge);
  CHECK(group_merge);
  CHECK(replanned);
  REQUIRE(team.group_states().size() == 1);
  CHECK(team.group_states().front().members.size() == 12);
  for (int i = 0; i < 12; ++i) CHECK(w.enclosed(i));
  CHECK(w.max_u <= sc.defenders.u_max + 1e-9);
}

TEST_CASE("two swarms that merge too near P for a new line are enclosed in place",
          "[controllers]") {
  // The two patches meet 200 m from P's centre: the merged swarm's line would have T_lead < ΔT
  // (docs/method.md "Merged swarms near P"); the joined group encloses it where it is instead.
  const Scenario sc = two_swarms({-250, 600}, {250, 600});
  PlainWorld w(sc);
  w.attacker_velocity = meet_then_p(sc, {0, 400});
  DefenderTeam team(sc);
  EventLog ev;
  std::optional<EncloseInPlaceEvent> in_place;
  bool regathered_merge = false;
  for (int k = 0; k < 40000 && !in_place; ++k) {
    w.step(team);
    team.drain_events(ev);
    for (const Event& e : ev) {
      if (const auto* p = std::get_if<EncloseInPlaceEvent>(&e.data)) in_place = *p;
      if (const auto* r = std::get_if<GatheringReplannedEvent>(&e.data))
        regathered_merge = regathered_merge || r->reason == "merge";
    }
    ev.clear();
  }
  REQUIRE(in_place);
  CHECK(!regathered_merge);
  CHECK(in_place->reason == "merge");
  CHECK(in_place->lead < sc.herding.gather_margin);  // the line could not be formed in time
  REQUIRE(team.group_states().size() == 1);
  const DefenderGroup& g = team.group_states().front();
  CHECK(g.phase == Phase::enclosing);
  CHECK(g.members.size() == 12);
  CHECK(g.members == in_place->members);
  const TrackedSwarm* s = team.tracker().find(g.swarm);
  REQUIRE(s);
  // The semicircle opens away from P: θ^e is the bearing of the swarm from P ...
  const Vec2 away = s->center - sc.protected_area.center;
  CHECK(std::abs(wrap_angle(g.phi_e - std::atan2(away.y, away.x))) < 1e-9);
  // ... and the members take the slots in the order of their bearings round the swarm from θ^e.
  double last = -1.0;
  for (int j : g.members) {
    const Vec2 d = w.obs.defenders[j].r - s->center;
    double a = wrap_angle(std::atan2(d.y, d.x) - g.phi_e);
    if (a < 0.0) a += 2.0 * std::acos(-1.0);
    CHECK(a >= last);
    last = a;
  }
  CHECK(std::abs(g.rho_sn - (s->radius + sc.herding.b_d + sc.herding.net_margin)) < 1e-9);
  // The net then closes round all 12 attackers.
  REQUIRE(run_until_closed(w, team, ev, 800.0));
  for (int i = 0; i < 12; ++i) CHECK(w.enclosed(i));
  CHECK(w.max_u <= sc.defenders.u_max + 1e-9);
}
