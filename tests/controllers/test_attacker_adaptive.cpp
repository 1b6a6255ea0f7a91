// The adaptive attackers (controllers/attacker_adaptive.hpp): the gap finder against the formula
// of its blocked arcs, and the split decision (nothing sensed: no split; one gap: the swarm heads
// for it; two gaps: one part for each, split again when a net comes across a part's path).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <variant>
#include <vector>

#include "stringnet/controllers/attacker_adaptive.hpp"

using namespace stringnet;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Defenders on an arc of radius d around c (bearing 0 along +y, positive to the left: −x), one
/// every `step` degrees from `from` to `to`, consecutive ones joined by strings.
void arc(Observation& obs, Vec2 c, double d, double from, double to, double step) {
  const int first = static_cast<int>(obs.defenders.size());
  for (double b = from; b <= to + 1e-9; b += step)
    obs.defenders.push_back({c + d * Vec2{-std::sin(b * kDeg), std::cos(b * kDeg)}, {}});
  for (int j = first; j + 1 < static_cast<int>(obs.defenders.size()); ++j)
    obs.strings.push_back({j, j + 1});
}

/// 12 attackers in a 4 × 3 block around (0, 0), P far ahead at (0, 2000).
Scenario scenario() {
  Scenario s;
  s.drag = 0.2;
  s.dt = 0.02;
  s.protected_area = {{0.0, 2000.0}, 45.0};
  for (int i = 0; i < 12; ++i) {
    const int row = i / 4, col = i % 4;
    s.attackers.positions.push_back({(col - 1.5) * 8.0, (row - 1.0) * 8.0});
  }
  return s;
}

Observation observe(const Scenario& s) {
  Observation obs;
  obs.dt = s.dt;
  for (Vec2 p : s.attackers.positions) obs.attackers.push_back({p, {}});
  obs.attacker_active.assign(obs.attackers.size(), true);
  return obs;
}

double bearing_of(Vec2 c, Vec2 p) { return std::atan2(-(p - c).x, (p - c).y); }

}  // namespace

TEST_CASE("the gap finder: the free bearings between the blocked arcs, widest first",
          "[attacker][adaptive]") {
  // A strung line from −60° to +20° at 150 m: its ends block ±asin(R_lo∞ / 150) beyond them.
  Observation obs;
  arc(obs, {}, 150.0, -60.0, 20.0, 10.0);
  const SensedFormation f = sense_formation({{0.0, 0.0}}, obs, 150.0 + 1e-6);
  REQUIRE(f.defenders.size() == 9);
  REQUIRE(f.strings.size() == 8);
  const double clearance = 8.4, half = std::asin(clearance / 150.0);
  const std::vector<BearingGap> gaps = find_gaps({}, {0.0, 1.0}, f, clearance, 10.0 * kDeg);
  REQUIRE(gaps.size() == 2);
  CHECK(gaps[0].lo == Approx(20.0 * kDeg + half).margin(1e-9));  // left of the line: 70° − δ
  CHECK(gaps[0].hi == Approx(90.0 * kDeg));
  CHECK(gaps[1].lo == Approx(-90.0 * kDeg));
  CHECK(gaps[1].hi == Approx(-60.0 * kDeg - half).margin(1e-9));  // right: 30° − δ
  CHECK(bearing_blocked({}, {0.0, 1.0}, f, clearance, 0.0));
  CHECK_FALSE(bearing_blocked({}, {0.0, 1.0}, f, clearance, 45.0 * kDeg));
  // Gaps narrower than the minimum width are not gaps; a defender out of range is not sensed.
  CHECK(find_gaps({}, {0.0, 1.0}, f, clearance, 40.0 * kDeg).size() == 1);
  CHECK(sense_formation({{0.0, 0.0}}, obs, 149.0).defenders.empty());
}

TEST_CASE("the adaptive swarm does not split while it senses no defender", "[attacker][adaptive]") {
  const Scenario s = scenario();
  Observation obs = observe(s);
  arc(obs, {}, 400.0, -60.0, 60.0, 5.0);  // beyond ϱ_a = 150 m of every attacker
  AdaptiveAttackers c(s);
  Commands cmd;
  EventLog events;
  for (int k = 0; k < 50; ++k) {
    obs.t = k * s.dt;
    c.act(obs, cmd);
  }
  c.drain_events(events);
  CHECK(events.empty());
  REQUIRE(c.swarm().sub_swarms().size() == 1);
  CHECK_FALSE(c.swarm().sub_swarms()[0].detour);
}

TEST_CASE("a formation with one wide gap: the swarm heads for it whole", "[attacker][adaptive]") {
  // A strung arc at 120 m from −90° to +90° but for an opening from 25° to 65°.
  const Scenario s = scenario();
  Observation obs = observe(s);
  arc(obs, {}, 120.0, -90.0, 25.0, 5.0);
  arc(obs, {}, 120.0, 65.0, 90.0, 5.0);
  AdaptiveAttackers c(s);
  Commands cmd;
  c.act(obs, cmd);
  EventLog events;
  c.drain_events(events);
  CHECK(events.empty());  // one gap: no split
  REQUIRE(c.swarm().sub_swarms().size() == 1);
  const AttackerSwarm::SubSwarm& whole = c.swarm().sub_swarms()[0];
  REQUIRE(whole.detour);
  // The waypoint is on the bisector (45°), 120 m + split_lateral_offset out.
  CHECK(bearing_of({}, whole.waypoint) == Approx(45.0 * kDeg).margin(1e-9));
  CHECK(norm(whole.waypoint) == Approx(120.0 + s.attackers.split_lateral_offset));
}

TEST_CASE("two gaps: one part for each, and a part splits again when a net crosses its path",
          "[attacker][adaptive]") {
  // The strung line of the gap-finder test: gaps left (70° − δ) and right (30° − δ).
  const Scenario s = scenario();
  Observation obs = observe(s);
  arc(obs, {}, 150.0, -60.0, 20.0, 10.0);
  AdaptiveAttackers c(s);
  Commands cmd;
  c.act(obs, cmd);
  EventLog events;
  c.drain_events(events);
  REQUIRE(events.size() == 1);
  const auto& split = std::get<AttackerSplitEvent>(events[0].data);
  CHECK(split.entry == -1);
  CHECK(split.trigger == SplitTrigger::Kind::sensed);
  REQUIRE(split.into.size() == 2);
  CHECK(split.into[0].size() == 6);
  CHECK(split.into[1].size() == 6);
  // The right part (the attackers at x > 0, lateral < 0) takes the right gap, the left the left.
  const double half = std::asin(s.attackers.defender_min_distance / 150.0);
  const double right_mid = 0.5 * (-90.0 * kDeg + (-60.0 * kDeg - half));
  const double left_mid = 0.5 * ((20.0 * kDeg + half) + 90.0 * kDeg);
  const auto& parts = c.swarm().sub_swarms();
  REQUIRE(parts.size() == 2);
  for (std::size_t q = 0; q < 2; ++q) {
    const AttackerSwarm::SubSwarm& part = parts[static_cast<std::size_t>(split.sub_swarms[q])];
    REQUIRE(part.detour);
    const bool right = obs.attackers[static_cast<std::size_t>(part.members[0])].r.x > 0.0;
    for (int i : part.members)
      CHECK((obs.attackers[static_cast<std::size_t>(i)].r.x > 0.0) == right);
    CHECK(bearing_of({}, part.waypoint) == Approx(right ? right_mid : left_mid).margin(1e-9));
  }
  // Re-split: a strung line 60 m (< 0.5 ϱ_a) ahead of the left part, across its path, after the
  // cooldown: the 6 split again into 3 + 3. The right part, its path free, keeps going.
  const int left_part = parts[static_cast<std::size_t>(split.sub_swarms[0])].side > 0
                            ? split.sub_swarms[0]
                            : split.sub_swarms[1];
  const std::vector<int> left_members = parts[static_cast<std::size_t>(left_part)].members;
  Vec2 c_left;
  for (int i : left_members) c_left += obs.attackers[static_cast<std::size_t>(i)].r / 6.0;
  const Vec2 wp = parts[static_cast<std::size_t>(left_part)].waypoint;
  Observation near = observe(s);
  const double across = bearing_of(c_left, wp) / kDeg;
  arc(near, c_left, 60.0, across - 10.0, across + 10.0, 5.0);  // free on both sides
  near.t = AdaptiveAttackers::kResplitCooldown - 1.0;
  c.act(near, cmd);
  c.drain_events(events);
  CHECK(events.size() == 1);  // not before the cooldown
  near.t = AdaptiveAttackers::kResplitCooldown;
  c.act(near, cmd);
  c.drain_events(events);
  REQUIRE(events.size() == 2);
  const auto& again = std::get<AttackerSplitEvent>(events[1].data);
  CHECK(again.swarm == left_members);
  REQUIRE(again.into.size() == 2);
  CHECK(again.into[0].size() == 3);
  CHECK(again.into[1].size() == 3);
}
