// The adaptive attackers: sensing, the gap finder and the split decision
// (controllers/attacker_adaptive.hpp, docs/method.md "Adaptive attackers").
#include "stringnet/controllers/attacker_adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <utility>

#include "stringnet/controllers/potentials.hpp"

namespace stringnet {

namespace {

constexpr double kHalfWindow = 0.5 * std::numbers::pi;  // the window [−90°, 90°] [rad]

/// The bearing of p from c, 0 along `axis`, positive to its left, in (−π, π].
double bearing(Vec2 c, Vec2 axis, Vec2 p) {
  const Vec2 rel = p - c;
  return std::atan2(cross(axis, rel), dot(axis, rel));
}

/// The blocked bearing intervals of `f` from c (each within [−π, π]).
std::vector<BearingGap> blocked_arcs(Vec2 c, Vec2 axis, const SensedFormation& f,
                                     double clearance) {
  std::vector<BearingGap> arcs;
  for (Vec2 d : f.defenders) {
    const double r = distance(c, d);
    const double half = r > clearance ? std::asin(clearance / r) : std::numbers::pi;
    const double th = bearing(c, axis, d);
    arcs.push_back({th - half, th + half});
  }
  for (const auto& [a, b] : f.strings) {
    double lo = bearing(c, axis, a), hi = bearing(c, axis, b);
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo <= std::numbers::pi) {
      arcs.push_back({lo, hi});
    } else {  // the shorter way round passes behind (through ±π)
      arcs.push_back({hi, std::numbers::pi});
      arcs.push_back({-std::numbers::pi, lo});
    }
  }
  return arcs;
}

}  // namespace

SensedFormation sense_formation(const std::vector<Vec2>& members, const Observation& obs,
                                double sensing_radius) {
  const double r2 = sensing_radius * sensing_radius;
  const std::size_t nd = obs.defenders.size();
  std::vector<bool> seen(nd, false);
  SensedFormation f;
  for (std::size_t j = 0; j < nd; ++j)
    for (Vec2 r : members)
      if (norm2(r - obs.defenders[j].r) <= r2) {
        seen[j] = true;
        break;
      }
  for (const StringLink& l : obs.strings) {
    if (l.a < 0 || l.b < 0 || static_cast<std::size_t>(l.a) >= nd ||
        static_cast<std::size_t>(l.b) >= nd)
      continue;
    const Vec2 a = obs.defenders[static_cast<std::size_t>(l.a)].r;
    const Vec2 b = obs.defenders[static_cast<std::size_t>(l.b)].r;
    for (Vec2 r : members)
      if (norm2(r - closest_point_on_segment(r, a, b)) <= r2) {
        f.strings.emplace_back(a, b);
        seen[static_cast<std::size_t>(l.a)] = seen[static_cast<std::size_t>(l.b)] = true;
        break;
      }
  }
  for (std::size_t j = 0; j < nd; ++j)
    if (seen[j]) f.defenders.push_back(obs.defenders[j].r);
  return f;
}

std::vector<BearingGap> find_gaps(Vec2 centre, Vec2 axis, const SensedFormation& formation,
                                  double clearance, double min_width) {
  std::vector<BearingGap> arcs = blocked_arcs(centre, axis, formation, clearance);
  std::sort(arcs.begin(), arcs.end(),
            [](const BearingGap& x, const BearingGap& y) { return x.lo < y.lo; });
  // Sweep the window: a gap runs from the end of the blocked cover to the next arc's start.
  std::vector<BearingGap> gaps;
  double free_from = -kHalfWindow;
  for (const BearingGap& a : arcs) {
    if (a.lo > free_from && std::min(a.lo, kHalfWindow) - free_from >= min_width)
      gaps.push_back({free_from, std::min(a.lo, kHalfWindow)});
    free_from = std::max(free_from, a.hi);
    if (free_from >= kHalfWindow) break;
  }
  if (kHalfWindow - free_from >= min_width) gaps.push_back({free_from, kHalfWindow});
  std::stable_sort(gaps.begin(), gaps.end(), [](const BearingGap& x, const BearingGap& y) {
    if (x.width() != y.width()) return x.width() > y.width();
    return std::abs(x.mid()) < std::abs(y.mid());
  });
  return gaps;
}

bool bearing_blocked(Vec2 centre, Vec2 axis, const SensedFormation& formation, double clearance,
                     double theta) {
  for (const BearingGap& a : blocked_arcs(centre, axis, formation, clearance))
    if (a.lo <= theta && theta <= a.hi) return true;
  return false;
}

AdaptiveAttackers::AdaptiveAttackers(const Scenario& scenario)
    : swarm_([&] {
        Scenario s = scenario;
        s.attackers.split_plan.clear();  // no scripted plan: the swarm decides
        return s;
      }()),
      p_(scenario.attackers),
      goal_(scenario.protected_area.center) {}

std::unique_ptr<Controller> AdaptiveAttackers::clone() const {
  return std::make_unique<AdaptiveAttackers>(*this);
}

void AdaptiveAttackers::drain_events(EventLog& out) { swarm_.drain_events(out); }

void AdaptiveAttackers::set_threads(int threads) { swarm_.set_threads(threads); }

void AdaptiveAttackers::act(const Observation& obs, Commands& cmd) {
  // The sub-swarms as they are at the start of the tick (splits append new ones, decided later).
  const std::size_t n_swarms = swarm_.sub_swarms().size();
  decided_.resize(n_swarms, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < n_swarms; ++k) decide(static_cast<int>(k), obs);
  swarm_.act(obs, cmd);
}

void AdaptiveAttackers::decide(int k, const Observation& obs) {
  const AttackerSwarm::SubSwarm& s = swarm_.sub_swarms()[static_cast<std::size_t>(k)];
  const std::vector<AttackerSwarm::Mode>& modes = swarm_.modes();
  // Within kResplitCooldown of its last decision: no decision (tested before the sensing).
  const double last = decided_[static_cast<std::size_t>(k)];
  if (!std::isnan(last) && obs.t - last < kResplitCooldown) return;
  // Only a free sub-swarm decides: every active member flying (none in a net).
  std::vector<Vec2> free_members;
  for (int i : s.members) {
    const std::size_t u = static_cast<std::size_t>(i);
    const bool active = obs.attacker_active.empty() || obs.attacker_active[u];
    if (!active) continue;
    if (modes[u] == AttackerSwarm::Mode::in_net) return;
    free_members.push_back(obs.attackers[u].r);
  }
  if (free_members.empty()) return;
  const SensedFormation f = sense_formation(free_members, obs, p_.sensing_radius);
  if (f.defenders.empty()) return;  // nothing sensed: no decision
  Vec2 c;
  for (Vec2 r : free_members) c += r;
  c = c / static_cast<double>(free_members.size());
  Vec2 axis = unit(goal_ - c);
  if (norm2(axis) == 0.0) return;
  const double clearance = p_.defender_min_distance;
  if (!std::isnan(last)) {
    double nearest = std::numeric_limits<double>::infinity();
    for (Vec2 d : f.defenders)
      for (Vec2 r : free_members) nearest = std::min(nearest, distance(r, d));
    const Vec2 target = s.detour ? s.waypoint : goal_;
    if (nearest > kResplitShare * p_.sensing_radius ||
        !bearing_blocked(c, axis, f, clearance, bearing(c, axis, target)))
      return;
  }
  decided_[static_cast<std::size_t>(k)] = obs.t;
  std::vector<BearingGap> gaps = find_gaps(c, axis, f, clearance, kMinGapWidth);
  const int size = static_cast<int>(s.members.size());
  const std::size_t parts =
      std::min({gaps.size(), static_cast<std::size_t>(std::max(1, size / kMinPartSize)),
                static_cast<std::size_t>(kMaxParts)});
  if (parts == 0) return;
  gaps.resize(parts);
  std::sort(gaps.begin(), gaps.end(),
            [](const BearingGap& x, const BearingGap& y) { return x.mid() < y.mid(); });
  // The waypoint: on the gap's bisector, split_lateral_offset beyond the farthest sensed defender
  // (at most as far as P's centre).
  double reach = 0.0;
  for (Vec2 d : f.defenders) reach = std::max(reach, distance(c, d));
  const double dist = std::min(reach + p_.split_lateral_offset, distance(c, goal_));
  const Vec2 left = perp(axis);
  std::vector<Vec2> waypoints;
  waypoints.reserve(gaps.size());
  for (const BearingGap& g : gaps)
    waypoints.push_back(c + dist * (std::cos(g.mid()) * axis + std::sin(g.mid()) * left));
  // Members ranked right to left (ties by id), dealt into near-equal parts in that order.
  std::vector<int> order = s.members;
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return dot(obs.attackers[static_cast<std::size_t>(x)].r - c, left) <
           dot(obs.attackers[static_cast<std::size_t>(y)].r - c, left);
  });
  std::vector<std::vector<int>> into(parts);
  std::size_t next = 0;
  for (std::size_t q = 0; q < parts; ++q) {
    const std::size_t share = order.size() / parts + (q < order.size() % parts ? 1 : 0);
    into[q].assign(order.begin() + static_cast<std::ptrdiff_t>(next),
                   order.begin() + static_cast<std::ptrdiff_t>(next + share));
    next += share;
  }
  swarm_.split_towards(k, into, waypoints, obs);
  decided_.resize(swarm_.sub_swarms().size(), obs.t);  // new parts count as decided now
}

}  // namespace stringnet
