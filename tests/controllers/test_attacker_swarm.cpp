// The attacker swarm model (controllers/attacker_swarm.hpp): closed nets, free flight, reaction
// to a line of strings, the split plan, the in-net behaviour, clone() and the same commands on
// any number of threads (set_threads). The attackers are
// integrated here as plain point masses, r' = v, v' = u − C_D‖v‖v with dt = 0.01 s (no Box2D,
// no collisions: whatever keeps them off the strings is the controller).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <vector>

#include "stringnet/controllers/attacker_swarm.hpp"
#include "stringnet/controllers/dbscan.hpp"
#include "stringnet/controllers/potentials.hpp"

using namespace stringnet;

namespace {

// The paper run's sizes [C20 §V]: 18 v 18 and R̄_s = 40 m give ε_nb ≈ 13.3 m [C20 §IV-A].
constexpr int kNa = 18;
constexpr double kStringLength = 40.0;
const double kEps = dbscan_eps(kStringLength, kNa, kNa, 3);

/// Point-mass world: the attackers follow the controller, the defenders move at constant
/// velocity. It records the largest ‖u‖ and speed seen.
struct World {
  Scenario sc;
  Observation obs;
  Commands cmd;
  long steps = 0;
  double max_u = 0.0;
  double max_speed = 0.0;

  explicit World(Scenario s) : sc(std::move(s)) {
    obs.dt = sc.dt;
    for (std::size_t i = 0; i < sc.attackers.positions.size(); ++i)
      obs.attackers.push_back({sc.attackers.positions[i], i < sc.attackers.velocities.size()
                                                              ? sc.attackers.velocities[i]
                                                              : Vec2{}});
    for (Vec2 p : sc.defenders.positions) obs.defenders.push_back({p, {}});
    obs.attacker_active.assign(obs.attackers.size(), true);
    cmd.u_attackers.assign(obs.attackers.size(), {});
    cmd.u_defenders.assign(obs.defenders.size(), {});
  }

  void step(Controller& c) {
    c.act(obs, cmd);
    for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
      const Vec2 u = cmd.u_attackers[i];
      max_u = std::max(max_u, norm(u));
      AgentState& a = obs.attackers[i];
      a.v += sc.dt * (u - sc.drag * norm(a.v) * a.v);
      a.r += sc.dt * a.v;
      max_speed = std::max(max_speed, norm(a.v));
      if (sc.protected_area.contains(a.r)) obs.attacker_active[i] = false;  // breached
    }
    for (AgentState& d : obs.defenders) d.r += sc.dt * d.v;
    ++steps;
    obs.t = static_cast<double>(steps) * sc.dt;
  }

  std::vector<Vec2> positions(const std::vector<int>& ids) const {
    std::vector<Vec2> p;
    p.reserve(ids.size());
    for (int i : ids) p.push_back(obs.attackers[static_cast<std::size_t>(i)].r);
    return p;
  }
  double min_string_distance() const {
    double m = std::numeric_limits<double>::infinity();
    for (const StringLink& s : obs.strings)
      for (const AgentState& a : obs.attackers) {
        const Vec2 p = closest_point_on_segment(a.r, obs.defenders[s.a].r, obs.defenders[s.b].r);
        m = std::min(m, distance(a.r, p));
      }
    return m;
  }
};

std::vector<int> ids(int from, int to) {
  std::vector<int> v(static_cast<std::size_t>(to - from));
  std::iota(v.begin(), v.end(), from);
  return v;
}

/// n positions on a grid of `spacing` around c (rows of 5).
std::vector<Vec2> block(Vec2 c, int n, double spacing) {
  std::vector<Vec2> p;
  p.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {  // the rows centred on c
    const int row = i / 5, col = i % 5;
    p.push_back(c + Vec2{(col - 2.0) * spacing, (row - (n - 1) / 10.0) * spacing});
  }
  return p;
}

/// The paper's layout [C20 §V]: P at (0, 200), radius 45 m; the swarm comes from y ≈ 1000.
Scenario paper_like() {
  Scenario s;
  s.drag = 0.2;
  s.dt = 0.01;
  s.protected_area = {{0.0, 200.0}, 45.0};
  s.attackers.positions = block({0.0, 1000.0}, kNa, 8.0);
  return s;
}

double radius(const std::vector<Vec2>& p) {
  Vec2 c;
  for (Vec2 q : p) c += q;
  c = c / static_cast<double>(p.size());
  double r = 0.0;
  for (Vec2 q : p) r = std::max(r, distance(q, c));
  return r;
}

/// True when DBSCAN(ε, m_pts = 3) on positions sees the points as one cluster: every point has at
/// least two others within ε (so each is a core point) and the ε-graph is connected. (The
/// velocity part of the C20 metric only adds to distances within an aligned swarm; positions are
/// what the split has to change.)
bool one_cluster(const std::vector<Vec2>& p, double eps) {
  const std::size_t n = p.size();
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[static_cast<std::size_t>(x)] != x) x = root[static_cast<std::size_t>(x)];
    return x;
  };
  for (std::size_t i = 0; i < n; ++i) {
    int neighbours = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || distance(p[i], p[j]) > eps) continue;
      ++neighbours;
      root[static_cast<std::size_t>(find(static_cast<int>(i)))] = find(static_cast<int>(j));
    }
    if (n >= 3 && neighbours < 2) return false;
  }
  for (std::size_t i = 1; i < n; ++i)
    if (find(static_cast<int>(i)) != find(0)) return false;
  return true;
}

double gap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double g = std::numeric_limits<double>::infinity();
  for (Vec2 x : a)
    for (Vec2 y : b) g = std::min(g, distance(x, y));
  return g;
}

Vec2 centre(const std::vector<Vec2>& p) {
  Vec2 c;
  for (Vec2 q : p) c += q;
  return c / static_cast<double>(p.size());
}

SplitPlanEntry entry(SplitTrigger::Kind kind, double value, std::vector<int> swarm,
                     std::vector<std::vector<int>> into) {
  SplitPlanEntry e;
  e.trigger = {kind, value};
  e.swarm = std::move(swarm);
  e.into = std::move(into);
  return e;
}

/// A straight line of n defenders at height y joined by strings, centred on x = 0.
void add_line(World& w, int n, double y, double spacing) {
  for (int j = 0; j < n; ++j) w.obs.defenders.push_back({{(j - (n - 1) / 2.0) * spacing, y}, {}});
  for (int j = 0; j + 1 < n; ++j) w.obs.strings.push_back({j, j + 1});
}

}  // namespace

TEST_CASE("the closed nets of a string graph", "[attacker]") {
  // A path has no cycle; a ring has one; a ring with a chord (theta graph) has two.
  std::vector<StringLink> path{{0, 1}, {1, 2}, {2, 3}};
  CHECK(stringnet::string_cycles(path, 4).empty());
  std::vector<StringLink> ring{{0, 1}, {1, 2}, {2, 3}, {0, 3}};
  auto cycles = stringnet::string_cycles(ring, 4);
  REQUIRE(cycles.size() == 1);
  CHECK(cycles[0].size() == 4);
  std::vector<Vec2> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  std::vector<Vec2> poly;
  for (int j : cycles[0]) poly.push_back(square[static_cast<std::size_t>(j)]);
  CHECK(stringnet::inside_polygon({5, 5}, poly));
  CHECK_FALSE(stringnet::inside_polygon({15, 5}, poly));
  std::vector<StringLink> theta{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {2, 3}};
  CHECK(stringnet::string_cycles(theta, 4).size() == 2);
}

TEST_CASE("no defenders: the swarm flies to P at ≤ v̄_a and stays one compact swarm", "[attacker]") {
  Scenario s = paper_like();
  World w(s);
  AttackerSwarm a(s);
  const double v_bar = std::sqrt(s.attackers.u_max / s.drag);
  const double rho_bound = swarm_radius_bound(kStringLength, kNa, kNa, kNa);  // ρ̄_ac ≈ 113 m
  bool compact = true;
  double max_radius = 0.0;
  double cruise = 0.0;
  while (w.obs.attacker_active[0] && w.obs.t < 300.0) {
    w.step(a);
    const auto p = w.positions(ids(0, kNa));
    if (w.obs.t > 5.0 && w.obs.t < 130.0) {
      compact = compact && one_cluster(p, kEps);
      max_radius = std::max(max_radius, radius(p));
    }
    if (w.obs.t > 50.0 && w.obs.t < 100.0) cruise = std::max(cruise, norm(w.obs.attackers[0].v));
  }
  INFO("t = " << w.obs.t << ", max radius " << max_radius << ", cruise " << cruise);
  CHECK_FALSE(w.obs.attacker_active[0]);  // reached P
  CHECK(w.max_u <= s.attackers.u_max * (1 + 1e-12));
  CHECK(w.max_speed <= v_bar);
  CHECK(cruise == Approx(s.attackers.cruise_speed_share * v_bar).epsilon(0.02));
  CHECK(compact);
  CHECK(max_radius < 0.25 * rho_bound);
  for (auto m : a.modes()) CHECK(m != AttackerSwarm::Mode::detour);
}

TEST_CASE("a line of defenders with strings: attackers stay off the strings", "[attacker]") {
  const double margin = 3.0;  // string_min_distance: the barrier's asymptote

  SECTION("an attacker whose path grazes the end of the line turns around the end") {
    Scenario s = paper_like();
    s.attackers.positions = {{200.0, 800.0}};
    s.protected_area.center = {200.0, 200.0};  // straight down, 10 m past the end defender
    World w(s);
    add_line(w, 11, 470.0, 38.0);  // x = −190 … 190
    AttackerSwarm a(s);
    double min_d = std::numeric_limits<double>::infinity();
    double min_defender = min_d, max_x = 0.0;
    while (w.obs.attacker_active[0] && w.obs.t < 400.0) {
      w.step(a);
      min_d = std::min(min_d, w.min_string_distance());
      const Vec2 r = w.obs.attackers[0].r;
      for (const AgentState& d : w.obs.defenders)
        min_defender = std::min(min_defender, distance(r, d.r));
      if (std::abs(r.y - 470.0) < 5.0) max_x = std::max(max_x, r.x);
    }
    INFO("min distance to a string " << min_d << ", to a defender " << min_defender);
    CHECK(min_d > margin);
    CHECK(min_defender > s.attackers.defender_min_distance);
    CHECK(max_x > 200.0);                   // it swerved outwards round the end
    CHECK_FALSE(w.obs.attacker_active[0]);  // and reached P
    CHECK(w.max_u <= s.attackers.u_max * (1 + 1e-12));
  }

  SECTION("an attacker flying obliquely at the middle of the line turns away and stops in front") {
    Scenario s = paper_like();
    s.attackers.positions = {{150.0, 800.0}};
    World w(s);
    add_line(w, 11, 470.0, 38.0);
    AttackerSwarm a(s);
    double min_d = std::numeric_limits<double>::infinity();
    bool crossed = false;
    while (w.obs.t < 300.0) {
      w.step(a);
      min_d = std::min(min_d, w.min_string_distance());
      crossed = crossed || w.obs.attackers[0].r.y < 470.0;
    }
    INFO("min distance to a string " << min_d);
    CHECK(min_d > margin);
    CHECK_FALSE(crossed);
    CHECK(norm(w.obs.attackers[0].v) < 0.05);  // at rest, risk-averse, not pressing on the net
    CHECK(w.max_u <= s.attackers.u_max * (1 + 1e-12));
  }

  SECTION("the whole swarm head-on stops in front of the line, off the strings") {
    Scenario s = paper_like();
    World w(s);
    add_line(w, 18, 470.0, 38.0);
    AttackerSwarm a(s);
    double min_d = std::numeric_limits<double>::infinity();
    while (w.obs.t < 250.0) {
      w.step(a);
      min_d = std::min(min_d, w.min_string_distance());
    }
    double min_y = 1e9;
    for (const AgentState& at : w.obs.attackers) min_y = std::min(min_y, at.r.y);
    INFO("min distance to a string " << min_d);
    CHECK(min_d > margin);
    CHECK(min_y > 470.0);
    CHECK(w.max_u <= s.attackers.u_max * (1 + 1e-12));
    CHECK(one_cluster(w.positions(ids(0, kNa)), kEps));
  }
}

TEST_CASE(
    "split plan with a time trigger: fires on time and the parts separate beyond ε_nb for good",
    "[attacker]") {
  Scenario s = paper_like();
  s.protected_area.center = {0.0, -3000.0};  // far away: the parts do not meet again at P
  // The five leftmost attackers (columns 0 and 1 of rows 0–2) split from the thirteen others.
  const std::vector<int> five{0, 1, 5, 6, 10},
      thirteen{2, 3, 4, 7, 8, 9, 11, 12, 13, 14, 15, 16, 17};
  s.attackers.split_plan = {entry(SplitTrigger::Kind::time, 20.0, ids(0, kNa), {five, thirteen})};
  World w(s);
  AttackerSwarm a(s);
  double separated_at = -1.0;
  bool rejoined = false, compact = true;
  while (w.obs.t < 120.0) {
    const bool before = a.fired()[0];
    w.step(a);
    if (!before && a.fired()[0]) {
      CHECK(a.fired_at()[0] >= 20.0 - 1e-9);
      CHECK(a.fired_at()[0] < 20.0 + s.dt);
    }
    if (!a.fired()[0]) continue;
    const double g = gap(w.positions(five), w.positions(thirteen));
    if (separated_at < 0.0 && g > kEps) separated_at = w.obs.t;
    if (separated_at >= 0.0) rejoined = rejoined || g <= kEps;
    if (w.obs.t > 40.0)
      compact = compact && one_cluster(w.positions(five), kEps) &&
                one_cluster(w.positions(thirteen), kEps);
  }
  INFO("separated at t = " << separated_at);
  REQUIRE(a.fired()[0]);
  CHECK(separated_at > 20.0);
  CHECK(separated_at < 30.0);
  CHECK_FALSE(rejoined);
  CHECK(compact);
  // Sub-swarm indices: the larger part keeps 0.
  for (int i : thirteen) CHECK(a.sub_swarm_of()[static_cast<std::size_t>(i)] == 0);
  for (int i : five) CHECK(a.sub_swarm_of()[static_cast<std::size_t>(i)] == 1);
  // Ground-truth event.
  EventLog events;
  a.drain_events(events);
  REQUIRE(events.size() == 1);
  const auto* split = std::get_if<AttackerSplitEvent>(&events[0].data);
  REQUIRE(split);
  CHECK(events[0].t == Approx(a.fired_at()[0]));
  CHECK(split->entry == 0);
  REQUIRE(split->into.size() == 2);
  CHECK(split->into[0].size() == 5);
  CHECK(split->into[1].size() == 13);
  CHECK(split->into[0] == five);
  CHECK(split->swarm.size() == kNa);
  a.drain_events(events);
  CHECK(events.size() == 1);  // drained once
  // Heading −y, the five on the −x side are on the right of the approach axis.
  CHECK(a.sub_swarms()[1].side == -1);
  CHECK(a.sub_swarms()[0].side == 1);
  CHECK(w.max_u <= s.attackers.u_max * (1 + 1e-12));
}

TEST_CASE(
    "split plan with a nearest_defender_within trigger: fires when the distance first drops to d",
    "[attacker]") {
  Scenario s = paper_like();
  s.attackers.positions = block({30.0, 900.0}, kNa, 8.0);
  s.defenders.positions = {{0.0, 470.0}, {400.0, 900.0 - 200.0}};
  const double d = 150.0;
  s.attackers.split_plan = {
      entry(SplitTrigger::Kind::nearest_defender_within, d, ids(0, kNa), {ids(0, 9), ids(9, kNa)})};
  World w(s);
  AttackerSwarm a(s);
  double first_within = -1.0;
  while (w.obs.t < 150.0 && !a.fired()[0]) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const AgentState& at : w.obs.attackers)
      for (const AgentState& df : w.obs.defenders)
        nearest = std::min(nearest, distance(at.r, df.r));
    if (first_within < 0.0 && nearest <= d) first_within = w.obs.t;
    w.step(a);
    if (first_within < 0.0) CHECK_FALSE(a.fired()[0]);
  }
  REQUIRE(a.fired()[0]);
  CHECK(first_within > 0.0);
  CHECK(a.fired_at()[0] == first_within);
}

TEST_CASE("split plan: nested entries fire in either order", "[attacker]") {
  const std::vector<int> five{0, 1, 5, 6, 10},
      thirteen{2, 3, 4, 7, 8, 9, 11, 12, 13, 14, 15, 16, 17};
  const std::vector<int> six{2, 3, 7, 8, 12, 13}, seven{4, 9, 11, 14, 15, 16, 17};
  Scenario s = paper_like();
  s.protected_area.center = {0.0, -3000.0};

  SECTION("the inner split listed first, triggered after the outer one") {
    s.attackers.split_plan = {entry(SplitTrigger::Kind::time, 30.0, thirteen, {six, seven}),
                              entry(SplitTrigger::Kind::time, 10.0, ids(0, kNa), {five, thirteen})};
    World w(s);
    AttackerSwarm a(s);
    while (w.obs.t < 40.0) w.step(a);
    CHECK(a.fired_at()[1] == Approx(10.0).margin(s.dt));
    CHECK(a.fired_at()[0] == Approx(30.0).margin(s.dt));
    CHECK(a.sub_swarms().size() == 3);
    EventLog events;
    a.drain_events(events);
    REQUIRE(events.size() == 2);
    CHECK(std::get<AttackerSplitEvent>(events[0].data).entry == 1);
    CHECK(std::get<AttackerSplitEvent>(events[1].data).entry == 0);
  }
  SECTION("the inner trigger holds first: it waits for its swarm, then fires in the same tick") {
    s.attackers.split_plan = {entry(SplitTrigger::Kind::time, 5.0, thirteen, {six, seven}),
                              entry(SplitTrigger::Kind::time, 10.0, ids(0, kNa), {five, thirteen})};
    World w(s);
    AttackerSwarm a(s);
    while (w.obs.t < 60.0) w.step(a);
    CHECK(a.fired_at()[1] == Approx(10.0).margin(s.dt));
    CHECK(a.fired_at()[0] == a.fired_at()[1]);
    REQUIRE(a.sub_swarms().size() == 3);
    // Three different sub-swarms, each exactly its part.
    const auto& of = a.sub_swarm_of();
    for (const auto& part : {five, six, seven}) {
      const int k = of[static_cast<std::size_t>(part[0])];
      CHECK(a.sub_swarms()[static_cast<std::size_t>(k)].members == part);
    }
    CHECK(of[0] != of[2]);
    CHECK(of[2] != of[4]);
    CHECK(of[0] != of[4]);
    // All three end up apart.
    CHECK(gap(w.positions(five), w.positions(six)) > kEps);
    CHECK(gap(w.positions(six), w.positions(seven)) > kEps);
    CHECK(gap(w.positions(five), w.positions(seven)) > kEps);
  }
  SECTION("an entry whose swarm never forms never fires") {
    s.attackers.split_plan = {entry(SplitTrigger::Kind::time, 5.0, six, {{2, 3, 7}, {8, 12, 13}})};
    World w(s);
    AttackerSwarm a(s);
    while (w.obs.t < 20.0) w.step(a);
    CHECK_FALSE(a.fired()[0]);
    CHECK(a.sub_swarms().size() == 1);
  }
}

TEST_CASE("split plan: each part steers around the defender line on its own side", "[attacker]") {
  Scenario s = paper_like();
  s.attackers.positions = block({0.0, 800.0}, kNa, 8.0);
  std::vector<int> left_cols, right_cols;  // columns 0–1 (−x) and 2–4 (+x)
  for (int i = 0; i < kNa; ++i) (i % 5 < 2 ? left_cols : right_cols).push_back(i);
  s.attackers.split_plan = {entry(SplitTrigger::Kind::nearest_defender_within, 150.0, ids(0, kNa),
                                  {left_cols, right_cols})};
  World w(s);
  add_line(w, 18, 470.0, 40.0);  // x = −340 … 340
  AttackerSwarm a(s);
  double min_d = std::numeric_limits<double>::infinity();
  bool both_compact = true;
  double max_abs_x_left = 0.0, max_abs_x_right = 0.0;
  while (w.obs.t < 300.0) {
    w.step(a);
    min_d = std::min(min_d, w.min_string_distance());
    if (!a.fired()[0]) continue;
    const Vec2 cl = centre(w.positions(left_cols)), cr = centre(w.positions(right_cols));
    max_abs_x_left = std::max(max_abs_x_left, -cl.x);
    max_abs_x_right = std::max(max_abs_x_right, cr.x);
    if (w.obs.t < 200.0)
      both_compact = both_compact && one_cluster(w.positions(left_cols), kEps) &&
                     one_cluster(w.positions(right_cols), kEps);
  }
  REQUIRE(a.fired()[0]);
  // Heading −y, the −x part is on the right of the axis and goes round the −x end, and v.v.
  const int kl = a.sub_swarm_of()[static_cast<std::size_t>(left_cols[0])];
  const int kr = a.sub_swarm_of()[static_cast<std::size_t>(right_cols[0])];
  CHECK(a.sub_swarms()[static_cast<std::size_t>(kl)].side == -1);
  CHECK(a.sub_swarms()[static_cast<std::size_t>(kr)].side == 1);
  CHECK(a.sub_swarms()[static_cast<std::size_t>(kl)].waypoint.x ==
        Approx(-340.0 - s.attackers.split_lateral_offset).margin(1.0));
  CHECK(a.sub_swarms()[static_cast<std::size_t>(kr)].waypoint.x ==
        Approx(340.0 + s.attackers.split_lateral_offset).margin(1.0));
  CHECK(max_abs_x_left > 340.0);
  CHECK(max_abs_x_right > 340.0);
  CHECK(both_compact);
  CHECK(min_d > 3.0);
  // Around the ends they reach P (the defenders hold still here).
  for (bool active : w.obs.attacker_active) CHECK_FALSE(active);
}

TEST_CASE("inside a closed net the attackers stay inside and off the strings and move with the net",
          "[attacker]") {
  Scenario s = paper_like();
  s.protected_area.center = {0.0, 500.0};  // the goal pulls them out of the net, were it on
  const int nd = 8;
  const double ring = 30.0;  // chord 2·30·sin(π/8) ≈ 23 m < R̄_s
  s.attackers.positions = {{0, 0}, {7, 0}, {-7, 0}, {0, 7}, {0, -7}};
  s.attackers.velocities.assign(5, Vec2{0.0, 4.0});
  const Vec2 v_net = GENERATE(Vec2{0.0, 0.0}, Vec2{3.0, -2.0});
  World w(s);
  for (int j = 0; j < nd; ++j)
    w.obs.defenders.push_back({ring * heading(2 * std::numbers::pi * j / nd), v_net});
  for (int j = 0; j < nd; ++j) w.obs.strings.push_back(make_link(j, (j + 1) % nd));
  std::sort(w.obs.strings.begin(), w.obs.strings.end());
  AttackerSwarm a(s);
  double min_d = std::numeric_limits<double>::infinity();
  bool inside = true;
  while (w.obs.t < 60.0) {
    w.step(a);
    min_d = std::min(min_d, w.min_string_distance());
    std::vector<Vec2> poly;
    for (const AgentState& d : w.obs.defenders) poly.push_back(d.r);
    for (const AgentState& at : w.obs.attackers)
      inside = inside && stringnet::inside_polygon(at.r, poly);
  }
  INFO("net velocity (" << v_net.x << ", " << v_net.y << "), min string distance " << min_d);
  CHECK(inside);
  CHECK(min_d > 8.0);
  for (auto m : a.modes()) CHECK(m == AttackerSwarm::Mode::in_net);
  for (const AgentState& at : w.obs.attackers) CHECK(distance(at.v, v_net) < 0.2);
  CHECK(w.max_u <= s.attackers.u_max * (1 + 1e-12));

  // Herded (inactive outside P): the same in-net behaviour, not zero.
  w.obs.attacker_active.assign(5, false);
  w.obs.attackers[0].v = {1.0, 1.0};
  a.act(w.obs, w.cmd);
  CHECK(a.modes()[0] == AttackerSwarm::Mode::in_net);
  CHECK(norm(w.cmd.u_attackers[0]) > 0.0);
}

TEST_CASE("breached attackers get u = 0", "[attacker]") {
  Scenario s = paper_like();
  s.attackers.positions = {{0.0, 210.0}, {0.0, 400.0}};
  World w(s);
  w.obs.attacker_active = {false, true};
  w.obs.attackers[0].v = {1.0, 0.0};
  AttackerSwarm a(s);
  a.act(w.obs, w.cmd);
  CHECK(w.cmd.u_attackers[0] == Vec2{});
  CHECK(a.modes()[0] == AttackerSwarm::Mode::out);
  CHECK(norm(w.cmd.u_attackers[1]) > 0.0);
}

TEST_CASE("clone() copies the whole memory so continuations are identical", "[attacker]") {
  Scenario s = paper_like();
  const std::vector<int> five{0, 1, 5, 6, 10},
      thirteen{2, 3, 4, 7, 8, 9, 11, 12, 13, 14, 15, 16, 17};
  s.attackers.split_plan = {entry(SplitTrigger::Kind::time, 8.0, ids(0, kNa), {five, thirteen}),
                            entry(SplitTrigger::Kind::nearest_defender_within, 200.0, thirteen,
                                  {{2, 3, 7, 8, 12, 13}, {4, 9, 11, 14, 15, 16, 17}})};
  World w(s);
  add_line(w, 18, 470.0, 38.0);
  AttackerSwarm a(s);
  while (w.obs.t < 5.0) w.step(a);
  auto b = a.clone();
  World w2 = w;
  while (w.obs.t < 300.0) {
    w.step(a);
    w2.step(*b);
    REQUIRE(w.cmd.u_attackers == w2.cmd.u_attackers);
  }
  const auto& bs = dynamic_cast<const AttackerSwarm&>(*b);
  CHECK(a.sub_swarm_of() == bs.sub_swarm_of());
  CHECK(a.fired() == bs.fired());
  CHECK(a.fired()[1]);
  EventLog ea, eb;
  a.drain_events(ea);
  b->drain_events(eb);
  REQUIRE(ea.size() == eb.size());
  for (std::size_t e = 0; e < ea.size(); ++e) {
    const auto& sa = std::get<AttackerSplitEvent>(ea[e].data);
    const auto& sb = std::get<AttackerSplitEvent>(eb[e].data);
    CHECK(sa.entry == sb.entry);
    CHECK(sa.into == sb.into);
    CHECK(sa.sub_swarms == sb.sub_swarms);
  }
}

TEST_CASE("malformed plans and parameters are rejected with the field named", "[attacker]") {
  Scenario s = paper_like();
  s.attackers.split_plan = {
      entry(SplitTrigger::Kind::time, 1.0, ids(0, kNa), {ids(0, 5), ids(4, kNa)})};
  CHECK_THROWS_WITH(AttackerSwarm(s), Catch::Contains("attackers.split_plan[0]"));
  s.attackers.split_plan = {
      entry(SplitTrigger::Kind::time, 1.0, ids(0, 5), {ids(0, 3), {3, 4, 99}})};
  CHECK_THROWS_WITH(AttackerSwarm(s), Catch::Contains("attackers.split_plan[0]"));
  s.attackers.split_plan.clear();
  s.attackers.string_min_distance = s.attackers.string_repulsion_range;
  CHECK_THROWS_WITH(AttackerSwarm(s), Catch::Contains("attackers.string_min_distance"));
}

// The adaptive attackers' pair braking (docs/method.md "Pair braking").
TEST_CASE("pair braking: the demand against its formula", "[attacker_swarm][pair_braking]") {
  const double u = 7.2, R_stop = 3.0;
  // a = w²/(2(R − R_stop)): w = 6 m/s at R = 10 m.
  CHECK(pair_brake_demand(10.0, 6.0, R_stop, u) == Approx(36.0 / 14.0).epsilon(1e-12));
  // Braking at a from R with w reaches w = 0 exactly at R_stop: w² − 2a(R − R_stop) = 0.
  const double a = pair_brake_demand(12.0, 9.0, R_stop, u);
  CHECK(81.0 - 2.0 * a * (12.0 - R_stop) == Approx(0.0).margin(1e-12));
  CHECK(pair_brake_demand(10.0, 0.0, R_stop, u) == 0.0);  // not closing
  CHECK(pair_brake_demand(2.0, -1.0, R_stop, u) == 0.0);  // moving apart, even inside R_stop
  CHECK(pair_brake_demand(2.9, 0.1, R_stop, u) == u);     // closing inside R_stop: all of ū
  CHECK(pair_brake_demand(4.0, 12.0, R_stop, u) == u);    // w²/(2g) = 72 is clipped at ū
}

TEST_CASE("pair braking: the saturation gives the demand priority",
          "[attacker_swarm][pair_braking]") {
  const double u_bar = 7.2;
  // No demand, or a command already braking enough: the plain saturation Ω_ū.
  CHECK(norm(saturate_with_brake({10.0, 0.0}, {}, u_bar) - Vec2{u_bar, 0.0}) < 1e-12);
  CHECK(norm(saturate_with_brake({5.0, 1.0}, {3.0, 0.0}, u_bar) - Vec2{5.0, 1.0}) < 1e-12);
  // The other terms push towards the other attacker: the part along b̂ becomes ‖b‖ ...
  const Vec2 a = saturate_with_brake({-7.2, 0.0}, {3.6, 0.0}, u_bar);
  CHECK(norm(a - Vec2{3.6, 0.0}) < 1e-12);
  // ... and the part across b̂ is kept when it fits, else shortened to sqrt(ū² − ‖b‖²).
  const Vec2 b = saturate_with_brake({-8.0, -5.0}, {0.0, 4.0}, u_bar);  // b̂ = +y
  CHECK(b.y == Approx(4.0));
  CHECK(b.x == Approx(-std::sqrt(u_bar * u_bar - 16.0)));
  CHECK(norm(b) == Approx(u_bar));
  // Ω_ū(u) meets a demand below its own part along b̂ after the clip: unchanged.
  const Vec2 c = saturate_with_brake({20.0, 20.0}, {0.0, 1.0}, u_bar);
  CHECK(norm(c - saturate(Vec2{20.0, 20.0}, u_bar)) < 1e-12);
}

TEST_CASE("pair braking: two split parts flying through each other keep R_lo of W apart",
          "[attacker_swarm][pair_braking]") {
  // Two parts of 8 (blocks 8 m apart), 100 m apart across the axis to P, each steering for a
  // waypoint beyond the other: they meet head-on at 2 v_c (the split parts of the adaptive
  // attackers converging in front of P, docs/method.md "Pair braking").
  Scenario s = paper_like();
  s.attackers.positions = block({-50.0, 1000.0}, 8, 8.0);
  for (Vec2 p : block({50.0, 1000.0}, 8, 8.0)) s.attackers.positions.push_back(p);
  auto closest = [&](bool braking) {
    s.attackers.pair_braking = braking;
    World w(s);
    AttackerSwarm swarm(s);
    swarm.split_towards(0, {ids(0, 8), ids(8, 16)}, {{400.0, 1000.0}, {-400.0, 1000.0}}, w.obs);
    double m = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4000; ++k) {
      w.step(swarm);
      for (std::size_t i = 0; i < 8; ++i)
        for (std::size_t j = 8; j < 16; ++j)
          m = std::min(m, distance(w.obs.attackers[i].r, w.obs.attackers[j].r));
    }
    CHECK(w.max_u <= s.attackers.u_max * (1.0 + 1e-12));
    return m;
  };
  const double with = closest(true), without = closest(false);
  WARN("closest across the parts: with " << with << " m, without " << without << " m");
  CHECK(with >= 0.95 * s.attackers.attacker_min_distance);
  CHECK(without < 2.0 * s.attackers.radius);  // the papers' saturation lets them touch
}

TEST_CASE("the pair and control loops give the same commands on any number of threads",
          "[attacker][threads]") {
  // 156 attackers (above SpatialGrid::kAllItems, so the grids' cells and each thread's query
  // buffer are used) split into two sub-swarms at t = 2 s, flying at a moving line of 64 strung
  // defenders; a moving ring of 10 defenders round the swarm's centre puts some in a net; two are
  // inactive (one inside P: out).
  Scenario s = paper_like();
  s.attackers.positions.clear();
  for (int i = 0; i < 155; ++i) {
    const int row = i / 12, column = i % 12;  // a lattice of 12 columns, 7 m apart
    s.attackers.positions.push_back({(column - 5.5) * 7.0, 900.0 + (row - 6.0) * 7.0});
  }
  s.attackers.positions.push_back(s.protected_area.center);
  s.attackers.split_plan = {
      entry(SplitTrigger::Kind::time, 2.0, ids(0, 156), {ids(0, 78), ids(78, 156)})};
  auto make_world = [&] {
    World w(s);
    add_line(w, 64, 650.0, 9.0);
    for (AgentState& d : w.obs.defenders) d.v = {0.5, -0.2};
    const int first = static_cast<int>(w.obs.defenders.size());
    for (int k = 0; k < 10; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 10.0;
      w.obs.defenders.push_back({{25.0 * std::cos(a), 900.0 + 25.0 * std::sin(a)}, {0.0, -1.0}});
      w.obs.strings.push_back({first + k, first + (k + 1) % 10});
    }
    w.obs.attacker_active[40] = false;
    w.obs.attacker_active[155] = false;  // at P's centre: breached
    return w;
  };
  const std::vector<int> counts{1, 2, 3, 7};
  std::vector<World> worlds;
  std::vector<AttackerSwarm> swarms;
  worlds.reserve(counts.size());
  swarms.reserve(counts.size());
  for (const int t : counts) {
    worlds.push_back(make_world());
    swarms.emplace_back(s);
    swarms.back().set_threads(t);
  }
  std::unique_ptr<Controller> copy;  // a clone of the 3-thread swarm, from t = 3 s
  World copy_world = worlds[0];
  bool in_net = false, out = false, two_groups = false;
  for (int k = 0; k < 800; ++k) {
    if (k == 300) {
      copy = swarms[2].clone();
      copy_world = worlds[2];
    }
    for (std::size_t c = 0; c < counts.size(); ++c) worlds[c].step(swarms[c]);
    if (copy) {
      copy_world.step(*copy);
      REQUIRE(copy_world.cmd.u_attackers == worlds[0].cmd.u_attackers);
    }
    for (std::size_t c = 1; c < counts.size(); ++c) {
      REQUIRE(worlds[c].cmd.u_attackers == worlds[0].cmd.u_attackers);
      REQUIRE(swarms[c].modes() == swarms[0].modes());
      REQUIRE(swarms[c].sub_swarm_of() == swarms[0].sub_swarm_of());
    }
    for (AttackerSwarm::Mode m : swarms[0].modes()) {
      in_net = in_net || m == AttackerSwarm::Mode::in_net;
      out = out || m == AttackerSwarm::Mode::out;
    }
    two_groups = two_groups || swarms[0].sub_swarms().size() == 2;
  }
  CHECK(in_net);
  CHECK(out);
  CHECK(two_groups);
  CHECK(worlds[0].min_string_distance() > 0.0);
}
