// The gathering plan [T21 §III-A, Alg. 1; C20 §III-1]: Hungarian, crossing-free bottleneck slot
// assignment against brute force, and the bisection on the gathering point.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "stringnet/controllers/gathering.hpp"
#include "stringnet/controllers/min_time.hpp"

using namespace stringnet;

namespace {

double uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(g() >> 11) * 0x1.0p-53);
}

struct Instance {
  std::vector<Vec2> starts, goals;
  std::vector<std::vector<double>> T;
};

/// I.T[j][l]: the minimum time from start j to goal l along the straight segment.
void fill_times(Instance& I, double u = 21.03, double cd = 0.2) {
  const std::size_t n = I.starts.size();
  I.T.assign(n, std::vector<double>(I.goals.size()));
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t l = 0; l < I.goals.size(); ++l)
      I.T[j][l] = min_time_straight(distance(I.starts[j], I.goals[l]), u, cd);
}

/// n defenders scattered in a box below a horizontal line of n slots (as around P).
Instance make_instance(int n, std::mt19937_64& g) {
  Instance I;
  for (int j = 0; j < n; ++j) I.starts.push_back({uniform(g, -400, 400), uniform(g, -400, 300)});
  for (int l = 0; l < n; ++l) I.goals.push_back({0.5 * (n - 2 * l - 1) * 38.0, 450.0});
  fill_times(I);
  return I;
}

bool crossing_free(const Instance& I, const std::vector<int>& slot) {
  for (std::size_t j = 0; j < slot.size(); ++j)
    for (std::size_t k = j + 1; k < slot.size(); ++k)
      if (segments_cross(I.starts[j], I.goals[slot[j]], I.starts[k], I.goals[slot[k]]))
        return false;
  return true;
}

}  // namespace

TEST_CASE("Hungarian method returns the minimum-cost assignment (brute force)", "[controllers]") {
  std::mt19937_64 g(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 1 + trial % 7;
    std::vector<std::vector<double>> C(n, std::vector<double>(n));
    for (auto& row : C)
      for (double& c : row) c = uniform(g, 0, 100);
    if (n > 2) C[0][1] = std::numeric_limits<double>::infinity();  // a forbidden pair
    const std::vector<int> a = hungarian(C);
    double cost = 0;
    for (int i = 0; i < n; ++i) cost += C[i][a[i]];
    std::vector<int> p(n);
    std::iota(p.begin(), p.end(), 0);
    double best = std::numeric_limits<double>::infinity();
    do {
      double c = 0;
      for (int i = 0; i < n; ++i) c += C[i][p[i]];
      best = std::min(best, c);
    } while (std::next_permutation(p.begin(), p.end()));
    CHECK(cost == Approx(best));
  }
}

TEST_CASE("warm-started Hungarian: lowered costs, released rows re-assigned, the optimum again",
          "[controllers]") {
  std::mt19937_64 g(31);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 12;
    std::vector<std::vector<double>> C(n, std::vector<double>(n));
    for (auto& row : C)
      for (double& c : row) c = uniform(g, 10, 100);
    std::vector<double> flat = finite_costs(C);
    HungarianState state(n);
    for (int i = 0; i < n; ++i) state.add_row(flat, i);
    for (int round = 0; round < 5; ++round) {
      std::vector<char> release(n, 0);
      for (int k = 0; k < n; ++k) {  // lower n random entries
        const int i = static_cast<int>(g() % n), j = static_cast<int>(g() % n);
        C[i][j] = uniform(g, 0, C[i][j]);
        flat[i * n + j] = C[i][j];
        if (state.reduced_cost(flat, i, j) < 0.0) release[i] = 1;
      }
      for (int i = 0; i < n; ++i)
        if (release[i]) state.release_row(i);
      for (int i = 0; i < n; ++i)
        if (release[i]) state.add_row(flat, i);
      const std::vector<int> warm = state.col_of_row(), cold = hungarian(C);
      double warm_cost = 0, cold_cost = 0;
      for (int i = 0; i < n; ++i) {
        warm_cost += C[i][warm[i]];
        cold_cost += C[i][cold[i]];
      }
      std::vector<int> cols = warm;
      std::sort(cols.begin(), cols.end());
      for (int i = 0; i < n; ++i) REQUIRE(cols[i] == i);
      INFO("trial " << trial << " round " << round);
      CHECK(warm_cost == Approx(cold_cost).epsilon(1e-12));
      // Dual feasibility: no reduced cost below zero (up to rounding).
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) CHECK(state.reduced_cost(flat, i, j) >= -1e-9);
    }
  }
}

TEST_CASE("segment crossing test", "[controllers]") {
  CHECK(segments_cross({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  CHECK_FALSE(segments_cross({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  CHECK_FALSE(segments_cross({0, 0}, {1, 1}, {2, 2}, {3, 0}));
  CHECK_FALSE(segments_cross({0, 0}, {2, 0}, {2, 0}, {3, 5}));  // touching at an end point
}

TEST_CASE("slot assignment: crossing-free and the smallest latest arrival (brute force, n <= 7)",
          "[controllers]") {
  std::mt19937_64 g(2024);
  int heuristic_optimal = 0, total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + trial % 6;  // 2..7
    const Instance I = make_instance(n, g);
    // Brute force over all permutations: crossing-free, then (latest, total distance).
    std::vector<int> p(n);
    std::iota(p.begin(), p.end(), 0);
    double best_latest = std::numeric_limits<double>::infinity(), best_total = best_latest;
    double unconstrained = best_latest;
    do {
      double latest = 0, tot = 0;
      for (int j = 0; j < n; ++j) {
        latest = std::max(latest, I.T[j][p[j]]);
        tot += distance(I.starts[j], I.goals[p[j]]);
      }
      unconstrained = std::min(unconstrained, latest);
      if (!crossing_free(I, p)) continue;
      if (latest < best_latest - 1e-9 || (latest < best_latest + 1e-9 && tot < best_total)) {
        best_latest = latest;
        best_total = tot;
      }
    } while (std::next_permutation(p.begin(), p.end()));
    const SlotAssignment a = assign_slots(I.starts, I.goals, I.T);
    INFO("trial " << trial << " n " << n);
    REQUIRE(a.exact);
    CHECK(a.crossing_free);
    CHECK(crossing_free(I, a.slot_of_defender));
    CHECK(a.latest == Approx(best_latest).epsilon(1e-9));
    CHECK(a.total_distance == Approx(best_total).epsilon(1e-9));
    CHECK(a.latest >= unconstrained - 1e-9);
    // The threshold heuristic alone (used above the exhaustive limit) is crossing-free too.
    const SlotAssignment h = assign_slots(I.starts, I.goals, I.T, 0);
    CHECK_FALSE(h.exact);
    CHECK(crossing_free(I, h.slot_of_defender));
    CHECK(h.latest >= best_latest - 1e-9);
    heuristic_optimal += h.latest < best_latest + 1e-9;
    ++total;
  }
  // Measured: the heuristic finds the optimum in all of these instances; require most of them.
  CHECK(heuristic_optimal >= 0.9 * total);
}

namespace {

/// The threshold search as first written, the oracle of the one in gathering.cpp: a Hungarian
/// solve from scratch for every distinct time τ, the τ below the bottleneck recognised by their
/// minimum using a forbidden pair.
SlotAssignment threshold_oracle(const Instance& I) {
  const int n = static_cast<int>(I.starts.size());
  std::vector<double> taus;
  for (const auto& row : I.T) taus.insert(taus.end(), row.begin(), row.end());
  std::sort(taus.begin(), taus.end());
  taus.erase(std::unique(taus.begin(), taus.end()), taus.end());
  auto tie = [](double a, double b) { return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(b)); };
  SlotAssignment best;
  bool have = false;
  std::vector<std::vector<double>> cost(n, std::vector<double>(n));
  for (double tau : taus) {
    if (have && !(tau < best.latest - 1e-9 * (1.0 + std::abs(best.latest)))) break;
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l)
        cost[j][l] = I.T[j][l] <= tau ? distance(I.starts[j], I.goals[l]) : HUGE_VAL;
    std::vector<int> slot = hungarian(cost);
    bool perfect = true;
    for (int j = 0; j < n; ++j) perfect = perfect && I.T[j][slot[j]] <= tau;
    if (!perfect) continue;  // τ below the bottleneck
    uncross_slots(I.starts, I.goals, slot);
    SlotAssignment a;
    a.slot_of_defender = slot;
    for (int j = 0; j < n; ++j) {
      a.latest = std::max(a.latest, I.T[j][slot[j]]);
      a.total_distance += distance(I.starts[j], I.goals[slot[j]]);
    }
    if (!crossing_free(I, slot)) continue;
    const bool lower = a.latest < best.latest - 1e-9 * (1.0 + std::abs(best.latest));
    if (!have || lower ||
        (tie(a.latest, best.latest) &&
         a.total_distance < best.total_distance - 1e-9 * (1.0 + best.total_distance))) {
      best = a;
      have = true;
    }
  }
  return best;
}

}  // namespace

TEST_CASE("threshold search equals a Hungarian solve per threshold (random instances)",
          "[controllers]") {
  std::mt19937_64 g(4711);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 9 + trial;  // 9..48, above the exhaustive limit
    Instance I = make_instance(n, g);
    if (trial % 2 == 1) {  // a jittered grid around P, as the benchmark scene
      const int side = static_cast<int>(std::ceil(std::sqrt(n)));
      for (int j = 0; j < n; ++j) {
        const int row = j / side, col = j % side;
        I.starts[j] = {col * 60.0 - 30.0 * side + uniform(g, -15, 15),
                       row * 60.0 - 30.0 * side + uniform(g, -15, 15)};
      }
      fill_times(I);
    }
    const SlotAssignment oracle = threshold_oracle(I);
    const SlotAssignment a = assign_slots(I.starts, I.goals, I.T, 0);
    INFO("trial " << trial << " n " << n);
    CHECK(a.slot_of_defender == oracle.slot_of_defender);
    CHECK(a.latest == oracle.latest);
    CHECK(a.total_distance == oracle.total_distance);
    CHECK(a.crossing_free);
  }
}

TEST_CASE("slot assignment for 18 defenders is a crossing-free permutation", "[controllers]") {
  std::mt19937_64 g(99);
  for (int trial = 0; trial < 5; ++trial) {
    const Instance I = make_instance(18, g);
    const SlotAssignment a = assign_slots(I.starts, I.goals, I.T);
    std::vector<int> s = a.slot_of_defender;
    std::sort(s.begin(), s.end());
    for (int l = 0; l < 18; ++l) CHECK(s[l] == l);
    CHECK(crossing_free(I, a.slot_of_defender));
    double latest = 0;
    for (int j = 0; j < 18; ++j) latest = std::max(latest, I.T[j][a.slot_of_defender[j]]);
    CHECK(a.latest == Approx(latest));
  }
}

namespace {

// The paper's agents (ū_d = 22.14, C_D = 0.2, v̄_a = 6, ρ_P = 45) planning at 0.95 ū_d, ΔT = 16 s.
GatheringParams paper_gathering(double spacing) {
  GatheringParams gp;
  gp.spacing = spacing;
  gp.u_max = 0.95 * 22.14;
  gp.drag = 0.2;
  gp.attacker_speed = 6.0;
  gp.margin = 16.0;
  gp.protected_radius = 45.0;
  return gp;
}

}  // namespace

TEST_CASE("gathering bisection returns a lead within 0.5 s of the margin [T21 Alg. 1]",
          "[controllers]") {
  std::mt19937_64 g(5);
  const Vec2 P{0, 200};
  const GatheringParams gp = paper_gathering(39.9);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = trial % 2 == 0 ? 6 : 18;
    std::vector<AgentState> d;
    d.reserve(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) d.push_back({{uniform(g, -500, 500), uniform(g, -400, 500)}, {}});
    const Vec2 acom{uniform(g, -300, 300), 1050.0};
    const GatheringPlan plan = plan_gathering(d, acom, P, gp);
    INFO("trial " << trial);
    REQUIRE(plan.feasible);
    CHECK(std::abs(plan.lead - gp.margin) < 0.5);
    CHECK(plan.lead >= gp.margin - 1e-9);  // the returned end keeps the lead
    // The centre is on the expected path, the line perpendicular to it and facing the attackers.
    const Vec2 e = (P - acom) / distance(P, acom);
    CHECK(distance(plan.center, acom + plan.gamma * e) < 1e-9);
    CHECK(std::cos(plan.phi) == Approx(-e.x).margin(1e-12));
    CHECK(std::sin(plan.phi) == Approx(-e.y).margin(1e-12));
    for (int l = 0; l + 1 < n; ++l) {
      CHECK(distance(plan.slots[l], plan.slots[l + 1]) == Approx(gp.spacing));
      CHECK(dot(plan.slots[l + 1] - plan.slots[l], e) == Approx(0.0).margin(1e-9));
    }
    CHECK(plan.lead == Approx(plan.gamma / gp.attacker_speed - plan.t_gather));
    CHECK(plan.gamma <= plan.path_length - gp.protected_radius + 1e-9);
  }
}

TEST_CASE("gathering plan: infeasible when the attackers are too close", "[controllers]") {
  GatheringParams gp;
  std::vector<AgentState> d{{{-900, -900}, {}}, {{900, -900}, {}}, {{0, -1000}, {}}};
  const GatheringPlan plan = plan_gathering(d, {0, 400}, {0, 200}, gp);
  CHECK_FALSE(plan.feasible);
  CHECK(plan.gamma == Approx(200.0 - gp.protected_radius));
}

TEST_CASE("large teams: the largest team whose line is formed in time gathers (ours)",
          "[controllers]") {
  std::mt19937_64 g(11);
  const Vec2 P{0, 200};
  const GatheringParams gp = paper_gathering(38.0);
  // 120 defenders within 1.2 km of P, a swarm 1.1 km out: the line of all of them is 4.5 km
  // long and its end slots are out of reach before the swarm arrives.
  std::vector<AgentState> d;
  d.reserve(120);
  for (int j = 0; j < 120; ++j)
    d.push_back({{uniform(g, -1200, 1200), uniform(g, -1000, 1200)}, {}});
  const Vec2 acom{100.0, 1300.0};
  const double hi = distance(acom, P) - gp.protected_radius;
  auto lead_of = [&](const std::vector<int>& ids) {
    std::vector<AgentState> s;
    s.reserve(ids.size());
    for (int j : ids) s.push_back(d[j]);
    return gathering_at(hi, s, acom, P, gp).lead;
  };
  REQUIRE_FALSE(plan_gathering(d, acom, P, gp).feasible);
  const int n_min = 10;
  const std::vector<int> team = gathering_members(d, acom, P, gp, n_min, 120);
  const int n = static_cast<int>(team.size());
  INFO("team of " << n);
  REQUIRE(n > n_min);
  REQUIRE(n < 120);
  CHECK(std::is_sorted(team.begin(), team.end()));
  CHECK(std::adjacent_find(team.begin(), team.end()) == team.end());
  // In time at the point nearest P, so the bisection of T21 Alg. 1 finds a feasible plan.
  CHECK(lead_of(team) >= gp.margin);
  std::vector<AgentState> chosen;
  chosen.reserve(team.size());
  for (int j : team) chosen.push_back(d[j]);
  CHECK(plan_gathering(chosen, acom, P, gp).feasible);
  // The next larger team (the n + 1 nearest its own line) is not in time: n is the largest of
  // the bisection's bracket.
  const Vec2 e = (P - acom) / distance(P, acom);
  const Vec2 c = acom + hi * e;
  const Vec2 half = (0.5 * n * gp.spacing) * Vec2{-e.y, e.x};
  std::vector<int> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  auto seg_dist = [&](Vec2 r) {
    const Vec2 a = c - half, b = c + half;
    const double lam = std::clamp(dot(r - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
    return distance(r, a + lam * (b - a));
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return seg_dist(d[a].r) < seg_dist(d[b].r); });
  order.resize(static_cast<std::size_t>(n) + 1);
  CHECK(lead_of(order) < gp.margin);

  // A team in time at n_max is returned whole; with no team in time, the n_min nearest.
  const std::vector<AgentState> few(d.begin(), d.begin() + 6);
  CHECK(gathering_members(few, {0, 1800}, P, gp, 3, 6).size() == 6);
  const std::vector<int> late = gathering_members(d, {0, 400}, P, gp, n_min, 120);
  CHECK(static_cast<int>(late.size()) == n_min);
  // The cap: a team in time at the cap is the cap's nearest.
  CHECK(gathering_members(d, acom, P, gp, 3, n_min).size() == static_cast<std::size_t>(n_min));
}
