// Interception of strays (controllers/interception.hpp): the bounded-speed intercept time, the
// net size a swarm needs, and the allocation (priority nearest to P, fewer defenders than strays,
// terminal defenders of a line, spares, source ranks).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "stringnet/controllers/interception.hpp"

using namespace stringnet;

namespace {

std::vector<AgentState> at(const std::vector<Vec2>& r) {
  std::vector<AgentState> s;
  s.reserve(r.size());
  for (Vec2 p : r) s.push_back({p, {}});
  return s;
}

}  // namespace

TEST_CASE("time to intercept solves |r_a + v_a t - r_d| = v_d t", "[controllers][interception]") {
  // At rest: the distance over the speed.
  CHECK(time_to_intercept({0, 0}, {30, 40}, {0, 0}, 10.0) == Approx(5.0));
  // Flying away along the line of sight: the closing speed is v_d − v_a.
  CHECK(time_to_intercept({0, 0}, {100, 0}, {6, 0}, 10.0) == Approx(25.0));
  // Head-on: v_d + v_a.
  CHECK(time_to_intercept({0, 0}, {160, 0}, {-6, 0}, 10.0) == Approx(10.0));
  // Crossing: the meeting point is on the attacker's path and both arrive together.
  const Vec2 rd{0, 0}, ra{0, 100}, va{6, 0};
  const double t = time_to_intercept(rd, ra, va, 10.0);
  const Vec2 p = intercept_point(rd, ra, va, 10.0);
  CHECK(norm(p - rd) == Approx(10.0 * t));
  CHECK(p.x == Approx(6.0 * t));
  CHECK(p.y == Approx(100.0));
  CHECK(t == Approx(100.0 / 8.0));  // √(10² − 6²) = 8 across the path
  // Outrun: a faster attacker flying away is never caught (and pure pursuit aims at it).
  CHECK(std::isinf(time_to_intercept({0, 0}, {100, 0}, {12, 0}, 10.0)));
  CHECK(intercept_point({0, 0}, {100, 0}, {12, 0}, 10.0) == Vec2{100, 0});
}

TEST_CASE("a net of radius rho needs the fewest defenders whose chords fit",
          "[controllers][interception]") {
  CHECK(defenders_for_net(10.0, 40.0) == 3);  // at least 3 for a closed net
  for (double rho : {25.0, 60.0, 100.0, 333.0}) {
    const int m = defenders_for_net(rho, 38.0);
    CHECK(2.0 * rho * std::sin(M_PI / m) <= 38.0 + 1e-9);
    if (m > 3) CHECK(2.0 * rho * std::sin(M_PI / (m - 1)) > 38.0);
  }
  CHECK(defenders_for_net(100.0, 38.0) == 17);  // 2·100·sin(π/17) = 36.7, sin(π/16)·200 = 39.0
}

TEST_CASE("a net of radius rho holds the most defenders whose chords keep their distance",
          "[controllers][interception]") {
  for (double rho : {12.0, 26.7, 55.0, 333.0}) {
    const int m = net_capacity(rho, 6.0);
    CHECK(2.0 * rho * std::sin(M_PI / m) >= 6.0 - 1e-9);
    CHECK(2.0 * rho * std::sin(M_PI / (m + 1)) < 6.0);
  }
  // docs/method.md "Large teams": 57 round the 55 m net of large dev seed 99 (2·55·sin(π/57) =
  // 6.06 m, sin(π/58)·110 = 5.96 m); 27 round the paper's 26.7 m, above its 18 defenders.
  CHECK(net_capacity(55.0, 6.0) == 57);
  CHECK(net_capacity(26.7, 6.0) == 27);
  CHECK(net_capacity(2.0, 6.0) == 2);  // a chord longer than the diameter: the two ends only
  CHECK(net_capacity(10.0, 0.0) == std::numeric_limits<int>::max());  // no band: no bound
}

TEST_CASE("the stray nearest to P is intercepted first", "[controllers][interception]") {
  // One free defender; stray 0 is next to it but far from P, stray 1 far from it but near P.
  const auto attackers = at({{10, 0}, {400, 0}});
  const auto defenders = at({{0, 0}});
  const std::vector<StrayAttacker> strays{{0, 900.0}, {1, 50.0}};
  const auto a =
      assign_interceptors(strays, {{std::nullopt, {0}, 1, false, 0}}, defenders, attackers, 10.0);
  REQUIRE(a.size() == 1);
  CHECK(a[0].attacker == 1);
  CHECK(a[0].defender == 0);
  CHECK(!a[0].group);
  CHECK(a[0].t_intercept == Approx(40.0));
}

TEST_CASE("with fewer defenders than strays the farthest from P wait",
          "[controllers][interception]") {
  const auto attackers = at({{0, 100}, {0, 200}, {0, 300}});
  const auto defenders = at({{0, 0}, {50, 0}});
  // Distances to P: 2 nearest, then 0, then 1.
  const std::vector<StrayAttacker> strays{{0, 200.0}, {1, 300.0}, {2, 100.0}};
  const auto a = assign_interceptors(strays, {{std::nullopt, {0, 1}, 2, false, 0}}, defenders,
                                     attackers, 10.0);
  REQUIRE(a.size() == 2);
  CHECK(a[0].attacker == 2);
  CHECK(a[1].attacker == 0);
  CHECK(a[0].defender != a[1].defender);
  // Each stray got the remaining defender with the least time to intercept.
  CHECK(a[0].defender == 0);  // (0,0) is 300 m from stray 2, (50,0) is 304 m
}

TEST_CASE("a line gives only its terminal defenders, and at most its spares",
          "[controllers][interception]") {
  // A line of 5 along x; the stray sits above the middle defender.
  const auto defenders = at({{0, 0}, {40, 0}, {80, 0}, {120, 0}, {160, 0}});
  const auto attackers = at({{80, 30}, {85, 30}});
  const std::vector<StrayAttacker> strays{{0, 10.0}, {1, 20.0}};
  const auto a =
      assign_interceptors(strays, {{7, {0, 1, 2, 3, 4}, 1, true, 1}}, defenders, attackers, 10.0);
  REQUIRE(a.size() == 1);  // one spare: the second stray gets none from this group
  CHECK(a[0].attacker == 0);
  CHECK((a[0].defender == 0 || a[0].defender == 4));  // an end, not the nearer middle one
  CHECK(a[0].group == 7);
  // Two spares: the next stray takes an end of what is left (1 is the line's new end).
  const auto b =
      assign_interceptors(strays, {{7, {0, 1, 2, 3, 4}, 2, true, 1}}, defenders, attackers, 10.0);
  REQUIRE(b.size() == 2);
  CHECK(b[0].defender == 0);  // ties on time go to the smaller id
  CHECK(b[1].defender == 1);  // (40,0) is 54 m from (85,30), (160,0) 81 m; 2 and 3 are inner
}

TEST_CASE("free defenders are used before a group's spares", "[controllers][interception]") {
  const auto defenders = at({{0, 0}, {500, 0}});
  const auto attackers = at({{10, 10}});
  const std::vector<InterceptorSource> sources{{3, {0}, 1, true, 1},
                                               {std::nullopt, {1}, 1, false, 0}};
  const auto a = assign_interceptors({{0, 5.0}}, sources, defenders, attackers, 10.0);
  REQUIRE(a.size() == 1);
  CHECK(a[0].defender == 1);  // the free one, though the group's end is much nearer
  // A source with no spare gives nobody; an attacker nobody can catch gets nobody.
  CHECK(
      assign_interceptors({{0, 5.0}}, {{3, {0}, 0, true, 1}}, defenders, attackers, 10.0).empty());
  const std::vector<AgentState> fast{{{10, 10}, {50, 0}}};
  CHECK(assign_interceptors({{0, 5.0}}, sources, defenders, fast, 10.0).size() == 1);  // (500,0)
  const std::vector<AgentState> away{{{600, 0}, {50, 0}}};
  CHECK(assign_interceptors({{0, 5.0}}, sources, defenders, away, 10.0).empty());
}

TEST_CASE("a swarm's strays: DBSCAN noise, or every member once it has dissolved",
          "[controllers][interception]") {
  const double eps = 14.0;  // the linkage ε_nb [m]
  using V = std::vector<int>;
  // A clustered swarm: a chain of 4 at 10 m (one component) and a lone member 50 m off it.
  const std::vector<Vec2> cluster_and_one{{0, 0}, {10, 0}, {20, 0}, {30, 0}, {80, 0}};
  CHECK(unclustered_members(cluster_and_one, eps, 3, 45.0, 60.0) == V{4});
  // Still only the noise when the swarm is wider than its bound: the cluster keeps its net.
  CHECK(unclustered_members(cluster_and_one, eps, 3, 45.0, 20.0) == V{4});
  // Dissolved: two pairs and a single, no component of m_pts = 3. Within its radius bound it is
  // kept whole (no stray); beyond it every member is a stray.
  const std::vector<Vec2> pairs{{0, 0}, {10, 0}, {60, 0}, {70, 0}, {35, 50}};
  CHECK(unclustered_members(pairs, eps, 3, 40.0, 45.0).empty());
  CHECK(unclustered_members(pairs, eps, 3, 40.0, 35.0) == V{0, 1, 2, 3, 4});
  // The bound is strict: a radius equal to it keeps the swarm whole.
  CHECK(unclustered_members(pairs, eps, 3, 35.0, 35.0).empty());
  // Fewer than m_pts members is never a cluster [C20 §IV-A]: strays whatever the radius.
  CHECK(unclustered_members({{0, 0}, {5, 0}}, eps, 3, 2.5, 7.0) == V{0, 1});
  CHECK(unclustered_members({{0, 0}}, eps, 3, 0.0, 0.0) == V{0});
  // Exactly m_pts linked: one cluster, no stray.
  CHECK(unclustered_members({{0, 0}, {14, 0}, {28, 0}}, eps, 3, 14.0, 14.0).empty());
}
