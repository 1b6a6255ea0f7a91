// Swarm identification and tracking [C20 §IV-A; T23 §III-B-1].
#include <catch2/catch.hpp>
#include <limits>

#include "stringnet/controllers/dbscan.hpp"
#include "stringnet/controllers/swarm_tracking.hpp"

using namespace stringnet;

namespace {

/// n attackers on a hexagonal patch of spacing 8 m around c, all with velocity v.
std::vector<AgentState> patch(int n, Vec2 c, Vec2 v) {
  std::vector<AgentState> a;
  int ring = 0;
  a.push_back({c, v});
  while (static_cast<int>(a.size()) < n) {
    ++ring;
    for (int k = 0; k < 6 * ring && static_cast<int>(a.size()) < n; ++k)
      a.push_back({c + 8.0 * ring * heading(2 * 3.14159265358979 * k / (6 * ring)), v});
  }
  return a;
}

Observation obs_of(const std::vector<AgentState>& a) {
  Observation o;
  o.attackers = a;
  o.attacker_active.assign(a.size(), true);
  return o;
}

SwarmTrackingParams params(int na) { return {40.0, na, na, 3, 0.1}; }

}  // namespace

TEST_CASE("hull centroid is the area centroid of the convex hull", "[controllers]") {
  // A square with extra points clustered near one corner: the mean moves, the hull centroid not.
  std::vector<Vec2> p{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {1, 1}, {1.5, 1}, {1, 1.5}};
  const Vec2 c = hull_centroid(p);
  CHECK(c.x == Approx(5.0));
  CHECK(c.y == Approx(5.0));
  CHECK(hull_centroid({{2, 2}}) == Vec2{2, 2});
  const Vec2 line = hull_centroid({{0, 0}, {1, 1}, {2, 2}});  // no area: the mean
  CHECK(line.x == Approx(1.0));
}

TEST_CASE("one compact swarm stays one swarm with id 0", "[controllers]") {
  SwarmTracker tr(params(10));
  const auto splits = tr.update(obs_of(patch(10, {0, 1000}, {0, -6})));
  CHECK(splits.empty());
  REQUIRE(tr.swarms().size() == 1);
  CHECK(tr.swarms()[0].id == 0);
  CHECK(tr.swarms()[0].size() == 10);
  CHECK(tr.swarms()[0].radius < tr.radius_bound(10));
  CHECK(tr.swarms()[0].velocity.y == Approx(-6.0));
}

TEST_CASE("a split is found, ids stay stable, the larger child keeps the id", "[controllers]") {
  const int na = 10;
  SwarmTracker tr(params(na));
  auto a = patch(na, {0, 1000}, {0, -6});
  tr.update(obs_of(a));
  // Attackers 0, 2, 4, 6 move 150 m to the right; the rest stay.
  for (int i : {0, 2, 4, 6}) a[i].r += Vec2{150, 0};
  const auto splits = tr.update(obs_of(a));
  REQUIRE(splits.size() == 1);
  CHECK(splits[0].parent == 0);
  CHECK(splits[0].children == std::vector<int>{0, 1});
  CHECK(splits[0].sizes == std::vector<int>{6, 4});
  REQUIRE(tr.swarms().size() == 2);
  CHECK(tr.find(0)->members == std::vector<int>{1, 3, 5, 7, 8, 9});
  CHECK(tr.find(1)->members == std::vector<int>{0, 2, 4, 6});
  CHECK(tr.descendants(0) == std::vector<int>{0, 1});
  CHECK(tr.descendants(1) == std::vector<int>{1});
  // Again: nothing changes.
  CHECK(tr.update(obs_of(a)).empty());
  CHECK(tr.find(1)->members == std::vector<int>{0, 2, 4, 6});
  const auto of = tr.swarm_of_attacker(na);
  CHECK(of[0] == 1);
  CHECK(of[1] == 0);
}

TEST_CASE("descendants stop at the swarms other groups own", "[controllers]") {
  // Swarm 0 splits into 0 and 1; then 1 splits into 1 and 2. A group that owns 1 owns 2 as well:
  // the group of 0 must not take 2 (docs/method.md "Runs that are not herded").
  const int na = 15;
  SwarmTracker tr(params(na));
  auto a = patch(na, {0, 1000}, {0, -6});
  tr.update(obs_of(a));
  // Attackers 9..14 leave as a compact patch 300 m to the right: swarm 1.
  const auto right = patch(6, {300, 1000}, {0, -6});
  for (int k = 0; k < 6; ++k) a[9 + k] = right[k];
  REQUIRE(tr.update(obs_of(a)).size() == 1);
  REQUIRE(tr.find(1)->members == std::vector<int>{9, 10, 11, 12, 13, 14});
  // Then 12..14 leave swarm 1 for 700 m to the right: swarm 2, split from 1.
  const auto far = patch(3, {700, 1000}, {0, -6});
  for (int k = 0; k < 3; ++k) a[12 + k] = far[k];
  const auto splits = tr.update(obs_of(a));
  REQUIRE(splits.size() == 1);
  REQUIRE(splits[0].parent == 1);
  CHECK(splits[0].children == std::vector<int>{1, 2});
  CHECK(tr.descendants(0) == std::vector<int>{0, 1, 2});
  CHECK(tr.descendants(0, {1}) == std::vector<int>{0});
  CHECK(tr.descendants(1, {0}) == std::vector<int>{1, 2});
  CHECK(tr.descendants(0, {2}) == std::vector<int>{0, 1});
}

TEST_CASE("noise joins the nearest cluster, inactive attackers are dropped, frozen swarms stay",
          "[controllers]") {
  const int na = 12;
  SwarmTracker tr(params(na));
  auto a = patch(na, {0, 0}, {0, 0});
  tr.update(obs_of(a));
  // Two clusters of 5 and 6 far apart, plus attacker 11 alone near the second.
  for (int i = 0; i < 5; ++i) a[i].r = Vec2{0, 0} + 8.0 * i * Vec2{1, 0};
  for (int i = 5; i < 11; ++i) a[i].r = Vec2{500, 0} + 8.0 * (i - 5) * Vec2{0, 1};
  a[11].r = {560, 200};
  Observation o = obs_of(a);
  SwarmTracker frozen = tr;
  CHECK(frozen.update(o, {0}).empty());  // frozen: no split
  const auto splits = tr.update(o);
  REQUIRE(splits.size() == 1);
  REQUIRE(tr.swarms().size() == 2);
  CHECK(tr.find(0)->size() == 7);  // 6 + the noise point
  CHECK(tr.find(1)->size() == 5);
  o.attacker_active[11] = false;
  tr.update(o);
  CHECK(tr.find(0)->size() == 6);
}

TEST_CASE("the divergence trigger splits parts that separate inside the radius bound",
          "[controllers]") {
  // Long strings make the C20 bound of the whole swarm (R̄_s/2)·cot(π/N_d) large: 12 defenders
  // with 100 m strings give 187 m, so parts 60 m apart are not split by the bound.
  const int na = 12;
  SwarmTrackingParams p{100.0, na, na, 3, 0.1};
  SwarmTracker tr(p);
  auto a = patch(na, {0, 0}, {0, 0});
  tr.update(obs_of(a));
  const double compact = tr.swarms()[0].radius;
  const double eps = dbscan_eps(p.max_string_length, na, na, p.min_pts);
  // Attackers 0..5 move left, 6..11 right, d metres each (they start interleaved on the patch).
  auto moved = [&](double d) {
    auto b = a;
    for (int i = 0; i < na; ++i) b[i].r += Vec2{i < 6 ? -d : d, 0};
    return b;
  };
  // Just past the divergence factor the parts still overlap: no split.
  const double d_early = compact;
  REQUIRE(tr.update(obs_of(moved(d_early))).empty());
  CHECK(tr.swarms()[0].radius > p.divergence_factor * compact);
  // Well separated (more than ε_nb between the parts' discs) but inside the bound: split.
  const double d_far = 30.0 + eps;
  const auto splits = tr.update(obs_of(moved(d_far)));
  CHECK(tr.find(0)->radius < tr.radius_bound(na));
  REQUIRE(splits.size() == 1);
  CHECK(splits[0].sizes == std::vector<int>{6, 6});
  CHECK(tr.find(0)->members == std::vector<int>{0, 1, 2, 3, 4, 5});
  CHECK(tr.find(1)->members == std::vector<int>{6, 7, 8, 9, 10, 11});
  // Without the trigger (factor ∞) the same layout is kept whole.
  SwarmTrackingParams off = p;
  off.divergence_factor = std::numeric_limits<double>::infinity();
  SwarmTracker tr_off(off);
  tr_off.update(obs_of(a));
  CHECK(tr_off.update(obs_of(moved(d_far))).empty());
}

TEST_CASE("merge rule: swarms whose discs overlap by more than eps_nb become one",
          "[controllers]") {
  const int na = 20;
  SwarmTracker tr(params(na));
  auto two = [&](Vec2 a, Vec2 b) {
    std::vector<AgentState> x = patch(10, a, {0, -6});
    for (const AgentState& s : patch(10, b, {0, -6})) x.push_back(s);
    return obs_of(x);
  };
  // Far apart: split into two swarms of 10 (the one holding attacker 0 keeps id 0).
  tr.update(two({-400, 1000}, {400, 1000}));
  REQUIRE(tr.swarms().size() == 2);
  CHECK(tr.merges().empty());
  const double eps = dbscan_eps(40.0, na, na, 3);
  const Vec2 c{0, 1000};
  // Discs overlapping by less than eps_nb: kept apart.
  {
    const Observation o = two(c, c + Vec2{0, 20});
    tr.update(o);
    REQUIRE(tr.swarms().size() == 2);
    const TrackedSwarm& a = tr.swarms()[0];
    const TrackedSwarm& b = tr.swarms()[1];
    CHECK(distance(a.center, b.center) < a.radius + b.radius);
    CHECK(distance(a.center, b.center) >= a.radius + b.radius - eps);
    CHECK(tr.merges().empty());
  }
  // Overlapping by more than eps_nb, but one of them frozen (held in a closed net): kept apart.
  const Observation close = two(c, c + Vec2{4, 4});
  tr.update(close, {1});
  REQUIRE(tr.swarms().size() == 2);
  CHECK(tr.merges().empty());
  // ... and free: one swarm of 20 with id 0, the merge recorded.
  tr.update(close);
  REQUIRE(tr.swarms().size() == 1);
  CHECK(tr.swarms()[0].id == 0);
  CHECK(tr.swarms()[0].size() == 20);
  REQUIRE(tr.merges().size() == 1);
  CHECK(tr.merges()[0].kept == 0);
  CHECK(tr.merges()[0].absorbed == 1);
  CHECK(tr.merged_into(1) == 0);
  CHECK(tr.merged_into(0) == 0);
  CHECK(tr.swarms()[0].radius <= tr.radius_bound(20));
  // The merge is reported once; the merged swarm is not split again.
  tr.update(close);
  CHECK(tr.merges().empty());
  CHECK(tr.swarms().size() == 1);
}

TEST_CASE("an identification on request tells swarms apart inside the radius bound (large teams)",
          "[controllers]") {
  // 300 defenders with 40 m strings: the bound of the whole set is (R̄_s/2)·cot(π/300) ≈ 1.9 km,
  // so two packs of 30 600 m apart are inside it, and at the first update nothing has diverged.
  SwarmTrackingParams p{40.0, 300, 60, 3, 0.1};
  SwarmTracker tr(p);
  auto a = patch(30, {-300, 2500}, {0, -6});
  for (const AgentState& s : patch(30, {300, 2500}, {0, -6})) a.push_back(s);
  REQUIRE(tr.update(obs_of(a)).empty());  // inside the bound, not diverged: one swarm
  CHECK(tr.swarms().size() == 1);
  tr.request_identification();
  const auto splits = tr.update(obs_of(a));
  REQUIRE(tr.swarms().size() == 2);
  CHECK(tr.find(0)->members.size() == 30);
  CHECK(tr.find(1)->members.size() == 30);
  REQUIRE(splits.size() == 1);
  // One request, one identification: parts that come apart later (inside the bound, not
  // diverged from the swarm's own compact radius) are not re-clustered by it.
  SwarmTracker one(p);
  auto b = patch(60, {0, 2500}, {0, -6});
  one.request_identification();
  REQUIRE(one.update(obs_of(b)).empty());
  CHECK(one.swarms().size() == 1);
  for (int i = 0; i < 60; ++i) b[i].r += Vec2{i % 2 == 0 ? -10.0 : 10.0, 0};
  CHECK(one.update(obs_of(b)).empty());
}

TEST_CASE("absorb joins a held swarm to the holder's, whatever the union's radius",
          "[controllers]") {
  // docs/method.md "A swarm held in another group's net": two parts of 10 at the split gap, one
  // net round both; the defenders join the second to the first.
  const int na = 20;
  SwarmTracker tr(params(na));
  std::vector<AgentState> x = patch(10, {-400, 1000}, {0, -6});
  for (const AgentState& s : patch(10, {400, 1000}, {0, -6})) x.push_back(s);
  tr.update(obs_of(x));
  REQUIRE(tr.swarms().size() == 2);
  // 800 m apart: a union far over its radius bound, which the merge rule would refuse.
  tr.absorb(1, 0, obs_of(x));
  REQUIRE(tr.swarms().size() == 1);
  const TrackedSwarm& s = tr.swarms()[0];
  CHECK(s.id == 1);
  CHECK(s.size() == 20);
  CHECK(s.radius > tr.radius_bound(20));
  std::vector<Vec2> all;
  all.reserve(x.size());
  for (const AgentState& a : x) all.push_back(a.r);
  const Vec2 c = hull_centroid(all);  // measured afresh: the union's hull
  CHECK(s.center.x == Approx(c.x));
  CHECK(s.center.y == Approx(c.y));
  CHECK(tr.merged_into(0) == 1);
  CHECK(tr.merges().empty());  // not one of the update's merges
  // Frozen, the union is not split again.
  CHECK(tr.update(obs_of(x), {1}).empty());
  CHECK(tr.swarms().size() == 1);
  // An unknown id or the swarm itself changes nothing.
  tr.absorb(1, 7, obs_of(x));
  tr.absorb(1, 1, obs_of(x));
  CHECK(tr.swarms().size() == 1);
  CHECK(tr.find(1)->size() == 20);
}
