// The attacker swarm: goal seeking, flocking, repulsion from defenders and strings, the split
// plan and the in-net behaviour (controllers/attacker_swarm.hpp, docs/method.md "Attacker model").
#include "stringnet/controllers/attacker_swarm.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "stringnet/controllers/potentials.hpp"
#include "stringnet/model/terminal_speed.hpp"

namespace stringnet {

namespace {

constexpr double kTimeTolerance = 1e-9;  // a time trigger t fires at the first obs.t ≥ t − this [s]

/// A split part whose side measure (its weight λ, or its waypoint's lateral offset [m]) is within
/// this of 0 is a middle part and keeps heading for P: rounding of an exact 0 (the middle rank of
/// an odd split, a waypoint on the axis) must not pick a side.
constexpr double kMiddleBand = 1e-12;

/// The approach axis when the parent swarm's centre is at P's centre (any unit vector would do).
constexpr Vec2 kFallbackAxis{0.0, 1.0};

/// ê = (r_i − r_o)/R, or a fixed direction when the two points coincide.
Vec2 away(Vec2 delta, double r, Vec2 fallback) {
  return r > kMinDirectionLength ? delta / r : fallback;
}

/// The side a split part goes to: +1 (left of the approach axis), −1, or 0 (a middle part).
int side_of(double measure) {
  return measure > kMiddleBand ? 1 : (measure < -kMiddleBand ? -1 : 0);
}

Vec2 centroid(const std::vector<Vec2>& pts) {
  Vec2 c;
  for (Vec2 p : pts) c += p;
  return pts.empty() ? c : c / static_cast<double>(pts.size());
}

/// A repulsive avoidance band against defenders or strings [C19 eq (10)-(11)], its barrier
/// bounded by ū_a: μν = ū_a.
AvoidanceBand repulsion_band(double r_contact, double range, double band, double gain,
                             double damping, double u_bar) {
  AvoidanceBand b;
  b.R_contact = r_contact;
  b.R_hi = range;
  b.R_lo = range - band;
  b.gains.mu = gain;
  b.gains.zeta = damping;
  b.gains.nu = gain > 0.0 ? u_bar / gain : 0.0;
  return b;
}

}  // namespace

double pair_brake_demand(double R, double w, double R_stop, double u_bar) {
  if (w <= 0.0) return 0.0;
  const double gap = R - R_stop;
  if (gap <= 0.0) return u_bar;
  return std::min(u_bar, w * w / (2.0 * gap));
}

Vec2 saturate_with_brake(Vec2 u, Vec2 b, double u_bar) {
  const Vec2 plain = saturate(u, u_bar);
  const double demand = norm(b);
  if (demand == 0.0) return plain;
  const Vec2 n = b / demand;
  if (dot(plain, n) >= demand) return plain;
  const Vec2 across = u - dot(u, n) * n;
  const double room = std::sqrt(std::max(0.0, u_bar * u_bar - demand * demand));
  return demand * n + saturate(across, room);
}

AttackerSwarm::AttackerSwarm(const Scenario& scenario)
    : p_(scenario.attackers),
      goal_(scenario.protected_area),
      drag_(scenario.drag),
      v_bar_(terminal_speed(scenario.attackers.u_max, scenario.drag)),
      n_(scenario.num_attackers()) {
  assert(scenario.drag > 0.0);
  // W needs R_lo∞ < R̆ [T21 Def. 1]; σ needs a band inside its range.
  auto require = [](bool ok, const char* field, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("attackers.") + field + ": " + what);
  };
  require(p_.attacker_min_distance < p_.separation_distance, "attacker_min_distance",
          "must be below separation_distance");
  require(p_.attacker_min_distance < p_.split_gap, "attacker_min_distance",
          "must be below split_gap");
  require(p_.defender_min_distance < p_.defender_repulsion_range, "defender_min_distance",
          "must be below defender_repulsion_range");
  require(p_.string_min_distance < p_.string_repulsion_range, "string_min_distance",
          "must be below string_repulsion_range");
  require(p_.neighbour_band > 0.0 && p_.repulsion_band > 0.0, "neighbour_band, repulsion_band",
          "must be positive");
  sub_swarm_of_.assign(static_cast<std::size_t>(n_), 0);
  SubSwarm all;
  all.members.resize(static_cast<std::size_t>(n_));
  std::iota(all.members.begin(), all.members.end(), 0);
  swarms_.push_back(std::move(all));
  modes_.assign(static_cast<std::size_t>(n_), Mode::cruise);
  // The plan's sets are compared as sorted sets; check each `into` partitions its `swarm`
  // (the scenario loader reports bad plans to the user; this guards programmatic scenarios).
  for (std::size_t e = 0; e < p_.split_plan.size(); ++e) {
    SplitPlanEntry& entry = p_.split_plan[e];
    const std::string where = "attackers.split_plan[" + std::to_string(e) + "]";
    std::sort(entry.swarm.begin(), entry.swarm.end());
    std::vector<int> all_parts;
    for (auto& part : entry.into) {
      if (part.empty()) throw std::invalid_argument(where + ".into: an empty part");
      std::sort(part.begin(), part.end());
      all_parts.insert(all_parts.end(), part.begin(), part.end());
    }
    std::sort(all_parts.begin(), all_parts.end());
    if (entry.into.empty() || all_parts != entry.swarm ||
        std::adjacent_find(entry.swarm.begin(), entry.swarm.end()) != entry.swarm.end() ||
        entry.swarm.empty() || entry.swarm.front() < 0 || entry.swarm.back() >= n_)
      throw std::invalid_argument(where + ": `into` must split `swarm` (distinct attacker ids " +
                                  "0.." + std::to_string(n_ - 1) + ") into parts");
  }
  fired_.assign(p_.split_plan.size(), false);
  fired_at_.assign(p_.split_plan.size(), std::numeric_limits<double>::quiet_NaN());
  scratch_.resize(1);
  block_pairs_.resize(1);
}

void AttackerSwarm::set_threads(int threads) {
  pool_ = ParallelFor(threads);
  scratch_.resize(static_cast<std::size_t>(threads));
  block_pairs_.resize(static_cast<std::size_t>(pool_.blocks()));
}

std::unique_ptr<Controller> AttackerSwarm::clone() const {
  return std::make_unique<AttackerSwarm>(*this);
}

void AttackerSwarm::drain_events(EventLog& out) {
  out.insert(out.end(), pending_.begin(), pending_.end());
  pending_.clear();
}

bool AttackerSwarm::is_active(const Observation& obs, int i) const {
  return obs.attacker_active.empty() || obs.attacker_active[static_cast<std::size_t>(i)];
}

int AttackerSwarm::find_swarm(const std::vector<int>& sorted_ids) const {
  for (std::size_t k = 0; k < swarms_.size(); ++k)
    if (swarms_[k].members == sorted_ids) return static_cast<int>(k);
  return -1;
}

bool AttackerSwarm::trigger_holds(const SplitPlanEntry& e, int swarm, const Observation& obs) {
  switch (e.trigger.kind) {
    case SplitTrigger::Kind::time: return obs.t >= e.trigger.value - kTimeTolerance;
    case SplitTrigger::Kind::sensed: return false;  // not a plan trigger
    case SplitTrigger::Kind::nearest_defender_within: {
      // Whether a defender is within the distance of an active member. Such a defender is in
      // the grid's cells of the box around the member (with a margin over the rounding), so
      // the exact test below sees every one a pass over all defenders would.
      const double d2 = e.trigger.value * e.trigger.value;
      const double reach = e.trigger.value * (1.0 + 1e-9) + 1e-9;
      trigger_grid_.reset(reach);
      for (std::size_t j = 0; j < obs.defenders.size(); ++j)
        trigger_grid_.insert(static_cast<int>(j), obs.defenders[j].r);
      trigger_grid_.finish();
      for (int i : swarms_[static_cast<std::size_t>(swarm)].members) {
        if (!is_active(obs, i)) continue;
        const Vec2 r = obs.attackers[static_cast<std::size_t>(i)].r;
        for (const int j : trigger_grid_.candidates(r - Vec2{reach, reach}, r + Vec2{reach, reach}))
          if (norm2(obs.defenders[static_cast<std::size_t>(j)].r - r) <= d2) return true;
      }
      return false;
    }
  }
  return false;
}

void AttackerSwarm::fire_split_plan(const Observation& obs) {
  // An entry fires the first tick its trigger holds while its `swarm` exists as a sub-swarm; an
  // entry whose swarm is made by a later-listed entry waits for it, so entries may fire in any
  // order, several in one tick.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t e = 0; e < p_.split_plan.size(); ++e) {
      if (fired_[e]) continue;
      const int k = find_swarm(p_.split_plan[e].swarm);
      if (k < 0 || !trigger_holds(p_.split_plan[e], k, obs)) continue;
      split(static_cast<int>(e), k, obs);
      changed = true;
    }
  }
}

std::vector<Vec2> AttackerSwarm::member_positions(const std::vector<int>& ids,
                                                  const Observation& obs) const {
  // The active members' positions, or all of them when none is active.
  std::vector<Vec2> pts;
  for (int i : ids)
    if (is_active(obs, i)) pts.push_back(obs.attackers[static_cast<std::size_t>(i)].r);
  if (pts.empty())
    for (int i : ids) pts.push_back(obs.attackers[static_cast<std::size_t>(i)].r);
  return pts;
}

std::vector<bool> AttackerSwarm::seen_defenders(int parent, const Observation& obs) const {
  // The defenders the parent swarm sees (its members share what they sense): those within the
  // sensing radius of a member, the two ends of every string within it, and, since a seen barrier
  // is seen to continue, every defender joined to a seen one by strings.
  const int nd = static_cast<int>(obs.defenders.size());
  std::vector<bool> seen(obs.defenders.size(), false);
  for (int i : swarms_[static_cast<std::size_t>(parent)].members) {
    if (!is_active(obs, i)) continue;
    const Vec2 r = obs.attackers[static_cast<std::size_t>(i)].r;
    for (std::size_t j = 0; j < obs.defenders.size(); ++j)
      if (distance(r, obs.defenders[j].r) <= p_.sensing_radius) seen[j] = true;
    for (const StringLink& l : obs.strings) {
      if (l.a < 0 || l.b < 0 || l.a >= nd || l.b >= nd) continue;
      const Vec2 q = closest_point_on_segment(r, obs.defenders[l.a].r, obs.defenders[l.b].r);
      if (distance(r, q) <= p_.sensing_radius) seen[l.a] = seen[l.b] = true;
    }
  }
  for (bool grew = true; grew;) {
    grew = false;
    for (const StringLink& l : obs.strings) {
      if (l.a < 0 || l.b < 0 || l.a >= nd || l.b >= nd) continue;
      if (seen[l.a] != seen[l.b]) {
        seen[l.a] = seen[l.b] = true;
        grew = true;
      }
    }
  }
  return seen;
}

Vec2 AttackerSwarm::detour_waypoint(const SplitFrame& f, Vec2 centre, double lambda, int side,
                                    const std::vector<bool>& seen, const Observation& obs) const {
  // Coordinates along the axis (a) and to the side the part goes (s' = side·lateral).
  const double sd = side;
  const double a_part = dot(centre - f.c_parent, f.axis);
  const double s_part = sd * dot(centre - f.c_parent, f.left);
  // Of the seen defenders ahead of the part, the one farthest out on its side is the end of the
  // defender line it sees.
  bool any = false;
  double s_end = 0.0, a_end = 0.0;
  for (std::size_t j = 0; j < obs.defenders.size(); ++j) {
    const Vec2 rel = obs.defenders[j].r - f.c_parent;
    const double a_d = dot(rel, f.axis);
    const double s_d = sd * dot(rel, f.left);
    if (!seen[j] || a_d <= a_part) continue;
    if (!any || s_d > s_end) {
      any = true;
      s_end = s_d;
      a_end = a_d;
    }
  }
  // split_lateral_offset (scaled by |λ|) beyond the end of the line it sees, alongside that end;
  // with no defender in sight, as far ahead as to the side.
  const double offset = std::abs(lambda) * p_.split_lateral_offset;
  const double s_way = (any ? std::max(s_end, s_part) : s_part) + offset;
  const double a_way = any ? a_end : a_part + offset;
  return f.c_parent + a_way * f.axis + (sd * s_way) * f.left;
}

void AttackerSwarm::split(int entry, int parent, const Observation& obs) {
  const SplitPlanEntry& plan = p_.split_plan[static_cast<std::size_t>(entry)];
  const std::size_t m = plan.into.size();

  // The approach axis: from the parent's centre c_S to P; n̂ points to its left.
  SplitFrame f;
  f.c_parent = centroid(member_positions(swarms_[static_cast<std::size_t>(parent)].members, obs));
  f.axis = unit(goal_.center - f.c_parent);
  if (norm2(f.axis) == 0.0) f.axis = kFallbackAxis;
  f.left = perp(f.axis);
  const std::vector<bool> seen = seen_defenders(parent, obs);

  // Rank the parts by the lateral coordinate of their centres: the leftmost goes left, the
  // rightmost right; with m parts, part of rank q gets the side weight λ = (2q − (m − 1))/(m − 1)
  // (a middle part of an odd split keeps heading for P).
  std::vector<Vec2> centres(m);
  std::vector<double> lateral(m);
  for (std::size_t q = 0; q < m; ++q) {
    centres[q] = centroid(member_positions(plan.into[q], obs));
    lateral[q] = dot(centres[q] - f.c_parent, f.left);
  }
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return lateral[x] < lateral[y]; });

  std::vector<SubSwarm> parts(m);
  for (std::size_t rank = 0; rank < m; ++rank) {
    const std::size_t q = order[rank];
    SubSwarm& part = parts[q];
    part.members = plan.into[q];
    part.entry = entry;
    part.t_split = obs.t;
    const double lambda = m < 2 ? 0.0
                                : (2.0 * static_cast<double>(rank) - static_cast<double>(m - 1)) /
                                      static_cast<double>(m - 1);
    part.side = side_of(lambda);
    if (part.side == 0) continue;
    part.waypoint = detour_waypoint(f, centres[q], lambda, part.side, seen, obs);
    part.detour_direction = unit(part.waypoint - centres[q]);
    part.detour = norm2(part.detour_direction) > 0.0;
  }
  commit_split(entry, parent, std::move(parts), plan.trigger.kind, obs.t);
  fired_[static_cast<std::size_t>(entry)] = true;
  fired_at_[static_cast<std::size_t>(entry)] = obs.t;
}

void AttackerSwarm::split_towards(int parent, const std::vector<std::vector<int>>& into,
                                  const std::vector<Vec2>& waypoints, const Observation& obs) {
  assert(into.size() == waypoints.size() && !into.empty());
  auto centre_of = [&](const std::vector<int>& ids) {
    Vec2 c;
    int m = 0;
    for (int i : ids)
      if (is_active(obs, i)) {
        c += obs.attackers[static_cast<std::size_t>(i)].r;
        ++m;
      }
    return m > 0 ? c / static_cast<double>(m) : c;
  };
  const Vec2 c_parent = centre_of(swarms_[static_cast<std::size_t>(parent)].members);
  const Vec2 left = perp(unit(goal_.center - c_parent));
  std::vector<SubSwarm> parts(into.size());
  for (std::size_t q = 0; q < into.size(); ++q) {
    SubSwarm& part = parts[q];
    part.members = into[q];
    std::sort(part.members.begin(), part.members.end());
    part.entry = into.size() > 1 ? -1 : swarms_[static_cast<std::size_t>(parent)].entry;
    part.t_split = into.size() > 1 ? obs.t : swarms_[static_cast<std::size_t>(parent)].t_split;
    part.waypoint = waypoints[q];
    part.detour_direction = unit(part.waypoint - centre_of(part.members));
    part.detour = norm2(part.detour_direction) > 0.0;
    const double lateral = dot(part.waypoint - c_parent, left);
    part.side = side_of(lateral);
  }
  if (parts.size() == 1)
    swarms_[static_cast<std::size_t>(parent)] = std::move(parts.front());
  else
    commit_split(-1, parent, std::move(parts), SplitTrigger::Kind::sensed, obs.t);
}

void AttackerSwarm::commit_split(int entry, int parent, std::vector<SubSwarm> parts,
                                 SplitTrigger::Kind trigger, double t) {
  const std::size_t m = parts.size();
  // Identity: the part with most members keeps the parent's index (ties: the first listed), the
  // others are appended in the order of `into` (as the defenders' swarm ids, docs/method.md).
  std::size_t keep = 0;
  for (std::size_t q = 1; q < m; ++q)
    if (parts[q].members.size() > parts[keep].members.size()) keep = q;
  std::vector<int> index_of(m);
  for (std::size_t q = 0; q < m; ++q) {
    if (q == keep) {
      index_of[q] = parent;
    } else {
      index_of[q] = static_cast<int>(swarms_.size());
      swarms_.push_back(SubSwarm{});
    }
  }
  AttackerSplitEvent ev;
  ev.entry = entry;
  ev.swarm = swarms_[static_cast<std::size_t>(parent)].members;
  ev.trigger = trigger;
  for (std::size_t q = 0; q < m; ++q) {
    for (int i : parts[q].members) sub_swarm_of_[static_cast<std::size_t>(i)] = index_of[q];
    ev.into.push_back(parts[q].members);
    ev.sub_swarms.push_back(index_of[q]);
    ev.sides.push_back(parts[q].side);
    ev.waypoints.push_back(parts[q].detour ? std::optional<Vec2>(parts[q].waypoint) : std::nullopt);
    swarms_[static_cast<std::size_t>(index_of[q])] = std::move(parts[q]);
  }
  pending_.push_back(Event{t, std::move(ev)});
}

void AttackerSwarm::act(const Observation& obs, Commands& cmd) {
  assert(static_cast<int>(obs.attackers.size()) == n_);
  const std::size_t n = static_cast<std::size_t>(n_);
  if (cmd.u_attackers.size() < n) cmd.u_attackers.resize(n);

  fire_split_plan(obs);
  locate_nets(obs);
  form_flock_groups(obs);
  aim_targets();
  const Terms terms = make_terms();
  index_neighbours(obs, terms);
  pair_attackers(obs, terms);
  // Each attacker's command depends only on what the stages above wrote: the blocks of ids are
  // independent (control() writes modes_[i] and its thread's query buffer).
  pool_.run(n, [&](int thread, int /*block*/, std::size_t begin, std::size_t end) {
    std::vector<int>& found = scratch_[static_cast<std::size_t>(thread)].found;
    for (std::size_t i = begin; i < end; ++i) cmd.u_attackers[i] = control(i, obs, terms, found);
  });
}

// Who is out (breached: inactive inside P), and which closed net each attacker is inside. The
// nets (cycles of the string graph) change only when a string is attached or cut.
void AttackerSwarm::locate_nets(const Observation& obs) {
  const std::size_t n = static_cast<std::size_t>(n_);
  const int nd = static_cast<int>(obs.defenders.size());
  const std::vector<std::vector<int>>& cycles = nets_.cycles(obs.strings, nd);
  const std::size_t nc = cycles.size();
  polygons_.resize(nc);
  net_box_.resize(nc);
  net_velocity_.assign(nc, Vec2{});
  for (std::size_t c = 0; c < nc; ++c) {
    std::vector<Vec2>& poly = polygons_[c];
    net_polygon(cycles[c], obs.defenders, poly);
    NetBox& box = net_box_[c];
    box.lo = box.hi = poly.front();
    for (const Vec2 r : poly) {
      box.lo = {std::min(box.lo.x, r.x), std::min(box.lo.y, r.y)};
      box.hi = {std::max(box.hi.x, r.x), std::max(box.hi.y, r.y)};
    }
    for (int j : cycles[c]) net_velocity_[c] += obs.defenders[static_cast<std::size_t>(j)].v;
    net_velocity_[c] = net_velocity_[c] / static_cast<double>(cycles[c].size());
  }
  out_.assign(n, false);
  net_of_.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 r = obs.attackers[i].r;
    out_[i] = !is_active(obs, static_cast<int>(i)) && goal_.contains(r);
    if (out_[i]) continue;
    for (std::size_t c = 0; c < nc && net_of_[i] < 0; ++c) {
      // Outside the net's y-range no edge straddles the ray (the even-odd test is false
      // exactly); beyond its x-range the ray meets no edge.
      const NetBox& box = net_box_[c];
      if (r.y < box.lo.y || r.y >= box.hi.y || r.x > box.hi.x + kCullSlack) continue;
      if (inside_polygon(r, polygons_[c])) net_of_[i] = static_cast<int>(c);
    }
  }
}

int AttackerSwarm::find_group(std::pair<int, int> key) const {
  for (std::size_t q = 0; q < group_key_.size(); ++q)
    if (group_key_[q] == key) return static_cast<int>(q);
  return -1;
}

// Flock groups: attackers of one sub-swarm in the same closed net (or free), numbered in the
// order of their first member. Their centre is the virtual leader the goal direction and the
// cohesion refer to.
void AttackerSwarm::form_flock_groups(const Observation& obs) {
  const std::size_t n = static_cast<std::size_t>(n_);
  group_key_.clear();
  group_of_.assign(n, -1);
  group_centre_.clear();
  group_size_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (out_[i]) continue;
    const auto key = std::make_pair(sub_swarm_of_[i], net_of_[i]);
    int q = find_group(key);
    if (q < 0) {
      q = static_cast<int>(group_key_.size());
      group_key_.push_back(key);
      group_centre_.emplace_back();
      group_size_.push_back(0);
    }
    group_of_[i] = q;
    group_centre_[static_cast<std::size_t>(q)] += obs.attackers[i].r;
    ++group_size_[static_cast<std::size_t>(q)];
  }
  for (std::size_t g = 0; g < group_centre_.size(); ++g)
    group_centre_[g] = group_centre_[g] / static_cast<double>(group_size_[g]);
}

// Targets: a detouring sub-swarm aims at its waypoint until its free part has passed the line
// through the waypoint normal to the detour direction; then, like every other, at P.
void AttackerSwarm::aim_targets() {
  target_.assign(swarms_.size(), goal_.center);
  for (std::size_t k = 0; k < swarms_.size(); ++k) {
    SubSwarm& s = swarms_[k];
    if (!s.detour) continue;
    const int q = find_group({static_cast<int>(k), -1});
    if (q >= 0 &&
        dot(s.waypoint - group_centre_[static_cast<std::size_t>(q)], s.detour_direction) <= 0.0)
      s.detour = false;
    if (s.detour) target_[k] = s.waypoint;
  }
}

// The T21 potentials W [T21 eq (7)]: between attackers of a flock group, minimum at the nominal
// spacing (only its repulsive side is used); across groups, minimum at the split gap. Defenders
// and strings: avoidance bands whose W has its minimum at the end of the range, so the repulsion
// vanishes there, C¹ with σ.
AttackerSwarm::Terms AttackerSwarm::make_terms() const {
  const double u_bar = p_.u_max;
  const AvoidanceBand band_def =
      repulsion_band(p_.defender_min_distance, p_.defender_repulsion_range, p_.repulsion_band,
                     p_.defender_repulsion_gain, p_.defender_damping, u_bar);
  const AvoidanceBand band_str =
      repulsion_band(p_.string_min_distance, p_.string_repulsion_range, p_.repulsion_band,
                     p_.string_repulsion_gain, p_.string_damping, u_bar);
  return Terms{
      LogBarrierPotential(p_.attacker_min_distance, p_.separation_distance,
                          kPotentialSpan * p_.neighbour_range),
      LogBarrierPotential(p_.attacker_min_distance, p_.split_gap, kPotentialSpan * p_.split_gap),
      p_.separation_gain > 0.0 ? u_bar / p_.separation_gain : 0.0,
      band_def,
      band_str,
      p_.cruise_speed_share * v_bar_,
      std::max(p_.neighbour_range, p_.split_gap),
      std::min(p_.sensing_radius, band_def.R_hi) + kCullSlack,
      std::min(p_.sensing_radius, band_str.R_hi) + kCullSlack,
  };
}

// The grids of this tick's candidates; the terms keep their exact culls and visit the candidates
// in ascending id, as a pass over all of them would.
void AttackerSwarm::index_neighbours(const Observation& obs, const Terms& t) {
  attacker_grid_.reset(t.reach);
  for (std::size_t i = 0; i < obs.attackers.size(); ++i)
    if (!out_[i]) attacker_grid_.insert(static_cast<int>(i), obs.attackers[i].r);
  attacker_grid_.finish();
  defender_grid_.reset(t.cull_def);
  for (std::size_t j = 0; j < obs.defenders.size(); ++j)
    defender_grid_.insert(static_cast<int>(j), obs.defenders[j].r);
  defender_grid_.finish();
  const int nd = static_cast<int>(obs.defenders.size());
  string_grid_.reset(t.cull_str);
  for (std::size_t k = 0; k < obs.strings.size(); ++k) {
    const StringLink& s = obs.strings[k];
    if (s.a < 0 || s.b < 0 || s.a >= nd || s.b >= nd) continue;
    const Vec2 a = obs.defenders[static_cast<std::size_t>(s.a)].r;
    const Vec2 b = obs.defenders[static_cast<std::size_t>(s.b)].r;
    string_grid_.insert(static_cast<int>(k), {std::min(a.x, b.x), std::min(a.y, b.y)},
                        {std::max(a.x, b.x), std::max(a.y, b.y)});
  }
  string_grid_.finish();
}

// Attacker pairs: R, σ(R) and the W′ coefficient are the same seen from either attacker (only ê
// changes sign), so they are evaluated once per pair i < j within reach; pairs with σ = 0 add
// nothing and are dropped. The grid's candidates come cell by cell: those that pass the range
// cull are sorted by j (as ids, before any term is evaluated), so each attacker's pairs are
// listed in increasing order of the other.
void AttackerSwarm::pair_range(std::size_t begin, std::size_t end, const Observation& obs,
                               const Terms& t, Scratch& s, std::vector<AttackerPair>& pairs) const {
  const std::vector<bool>& out = out_;
  const std::vector<int>& group_of = group_of_;
  const double reach = t.reach, nu_a = t.nu_a;
  const LogBarrierPotential& w_flock = t.w_flock;
  const LogBarrierPotential& w_gap = t.w_gap;
  // Within a group only W's repulsive side is used, min(W′, 0): above R̆_a W′ > 0 and the term
  // is zero. W′ is evaluated where its sign could round either way, below R̆_a (1 + 1e-9): there
  // X = (w2 − w1 R)/(R − w0) is below 1 by about 1e-9, far beyond its rounding (a few 1e-16).
  const double flock_repulsive_below = w_flock.rest() * (1.0 + 1e-9);
  // σ = 0 at R ≥ the pair's range. R = norm(delta) = √(norm2(delta)) rounded; a norm2 above
  // range²·(1 + 1e-12) gives R > range whatever the roundings (each a few 1e-16), so those
  // pairs are dropped before the square root, as σ = 0 would drop them after it. The reach is
  // the larger range, so its bound drops them first without the groups.
  const double reach2 = reach * reach * (1.0 + 1e-12);
  for (std::size_t i = begin; i < end; ++i) {
    if (out[i]) continue;
    const Vec2 r = obs.attackers[i].r;
    // The candidates j > i within the reach (the attackers out are not in the grid), written
    // whether kept or not and counted when kept: the test is a coin toss on j > i, which a branch
    // would mispredict half the time.
    std::vector<ReachedAttacker>& reached = s.reached;
    std::size_t kept = 0;
    const int id = static_cast<int>(i);
    attacker_grid_.for_each_candidate(
        r - Vec2{reach, reach}, r + Vec2{reach, reach}, [&](const int c) {
          if (kept == reached.size()) reached.resize(2 * kept + 16);
          const Vec2 delta = r - obs.attackers[static_cast<std::size_t>(c)].r;
          const double d2 = norm2(delta);
          reached[kept] = ReachedAttacker{c, d2, delta};
          // Each test as 0 or 1, joined with & (&& would be the branch this avoids).
          kept += static_cast<std::size_t>(c > id) &
                  static_cast<std::size_t>(std::abs(delta.x) < reach) &
                  static_cast<std::size_t>(std::abs(delta.y) < reach) &
                  static_cast<std::size_t>(d2 <= reach2);
        });
    std::vector<NearAttacker>& near = s.near;
    near.clear();
    for (std::size_t k = 0; k < kept; ++k) {
      const std::size_t j = static_cast<std::size_t>(reached[k].j);
      const bool same_group = group_of[i] == group_of[j];
      const double range = same_group ? p_.neighbour_range : p_.split_gap;
      if (reached[k].d2 > range * range * (1.0 + 1e-12)) continue;
      near.push_back(NearAttacker{j, norm(reached[k].delta), same_group});
    }
    std::sort(near.begin(), near.end(),
              [](const NearAttacker& a, const NearAttacker& b) { return a.j < b.j; });
    for (const NearAttacker& q : near) {
      AttackerPair pr;
      pr.i = i;
      pr.j = q.j;
      pr.same_group = q.same_group;
      pr.dist = q.dist;
      if (pr.same_group) {
        // Separation (the repulsive side of W, below the nominal spacing) and alignment,
        // σ-blended over the neighbour range [T21 eq (8)].
        pr.sigma = blend(pr.dist, p_.neighbour_range - p_.neighbour_band, p_.neighbour_range);
        if (pr.sigma > 0.0 && pr.dist < flock_repulsive_below)
          pr.c = p_.separation_gain * std::min(w_flock.clipped_derivative(pr.dist, nu_a), 0.0);
      } else {
        pr.sigma = blend(pr.dist, p_.split_gap - p_.neighbour_band, p_.split_gap);
        if (pr.sigma > 0.0)
          pr.c = pr.sigma * p_.separation_gain *
                 std::min(w_gap.clipped_derivative(pr.dist, nu_a), 0.0);
      }
      if (pr.sigma > 0.0) pairs.push_back(pr);
    }
  }
}

void AttackerSwarm::pair_attackers(const Observation& obs, const Terms& t) {
  const std::size_t n = static_cast<std::size_t>(n_);
  // Each block of i lists its pairs in (i, j) order in a list of its own; the lists in block
  // order are the list of one pass over all i (read where they are, not joined).
  pool_.run(n, [&](int thread, int block, std::size_t begin, std::size_t end) {
    std::vector<AttackerPair>& out = block_pairs_[static_cast<std::size_t>(block)].pairs;
    out.clear();
    pair_range(begin, end, obs, t, scratch_[static_cast<std::size_t>(thread)], out);
  });
  // The pairs are in (i, j) order, so filling the lists in that order sorts each by the other.
  neighbour_start_.assign(n + 1, 0);
  std::size_t pairs = 0;
  for (const BlockPairs& block : block_pairs_) {
    pairs += block.pairs.size();
    for (const AttackerPair& pr : block.pairs) {
      ++neighbour_start_[pr.i + 1];
      ++neighbour_start_[pr.j + 1];
    }
  }
  for (std::size_t i = 0; i < n; ++i) neighbour_start_[i + 1] += neighbour_start_[i];
  neighbours_.resize(2 * pairs);
  neighbour_fill_.assign(neighbour_start_.begin(), neighbour_start_.end() - 1);
  for (const BlockPairs& block : block_pairs_)
    for (const AttackerPair& pr : block.pairs) {
      neighbours_[neighbour_fill_[pr.i]++] = &pr;
      neighbours_[neighbour_fill_[pr.j]++] = &pr;
    }
}

// One attacker's control: the goal (or the net's motion when in a net), cohesion, flocking and
// repulsion from the other attackers, repulsion from sensed defenders and strings, drag
// compensation, saturation. The terms are summed into u in this order.
Vec2 AttackerSwarm::control(std::size_t i, const Observation& obs, const Terms& t,
                            std::vector<int>& found) {
  if (out_[i]) {
    modes_[i] = Mode::out;
    return {};
  }
  const Vec2 r = obs.attackers[i].r, v = obs.attackers[i].v;
  Vec2 u;
  add_goal(i, obs, t, u);
  // Cohesion towards the group centre.
  u += saturate(p_.cohesion_gain * (group_centre_[static_cast<std::size_t>(group_of_[i])] - r),
                p_.cohesion_max);
  Vec2 brake;
  add_attackers(i, obs, u, p_.pair_braking ? &brake : nullptr);
  add_defenders(r, v, obs, t, found, u);
  add_strings(r, v, obs, t, found, u);
  // Drag compensation, then the saturation Ω_ū_a [T21 eq (6); C19 eq (12)].
  u += drag_ * norm(v) * v;
  u = p_.pair_braking ? saturate_with_brake(u, brake, p_.u_max) : saturate(u, p_.u_max);
  assert(is_finite(u));
  return is_finite(u) ? u : Vec2{};
}

// Attacker i's pair partner j and ê_ij from j to i (a fixed direction by id order when they
// coincide, opposite for the two).
std::pair<std::size_t, Vec2> AttackerSwarm::other_of_pair(std::size_t i, const AttackerPair& pr,
                                                          const Observation& obs) {
  const std::size_t j = pr.i == i ? pr.j : pr.i;
  return {j, away(obs.attackers[i].r - obs.attackers[j].r, pr.dist,
                  j > i ? Vec2{-1.0, 0.0} : Vec2{1.0, 0.0})};
}

void AttackerSwarm::add_goal(std::size_t i, const Observation& obs, const Terms& t, Vec2& u) {
  const std::vector<int>& net_of = net_of_;
  const Vec2 v = obs.attackers[i].v;
  const int g = group_of_[i];
  const int k = sub_swarm_of_[i];
  const bool in_net = net_of[i] >= 0 || !is_active(obs, static_cast<int>(i));
  if (in_net) {
    // Risk-averse in-net attacker: no goal; move with the net (v_net = 0 for a herded attacker
    // found in no net) and let the string and defender repulsion keep it off the strings.
    const Vec2 v_net = net_of[i] >= 0 ? net_velocity_[static_cast<std::size_t>(net_of[i])] : Vec2{};
    u += p_.net_damping * (v_net - v);
    modes_[i] = Mode::in_net;
  } else {
    // Goal: velocity loop on v_c ĝ, ĝ from the group centre to the target [C19 eq (7); code PD].
    const Vec2 g_hat =
        unit(target_[static_cast<std::size_t>(k)] - group_centre_[static_cast<std::size_t>(g)]);
    u += saturate(p_.goal_gain * (t.v_cruise * g_hat - v), p_.goal_u_share * p_.u_max);
    modes_[i] = swarms_[static_cast<std::size_t>(k)].detour ? Mode::detour : Mode::cruise;
  }
}

// Other attackers: flocking within the group, repulsion only across groups (the pair
// coefficients of pair_attackers, in increasing order of j). With `brake`, the pair braking's
// demand on attacker i in the same pass: Σ a_ij ê_ij over the attackers j closing on it whose
// stop before R_lo∞ needs a_ij ≥ kBrakeShare ū_a (pair_brake_demand), ê_ij from j to i, the sum
// clipped at ū_a.
void AttackerSwarm::add_attackers(std::size_t i, const Observation& obs, Vec2& u,
                                  Vec2* brake) const {
  const Vec2 v = obs.attackers[i].v;
  const double share = kBrakeShare * p_.u_max;
  // a_ij = w²/(2(R − R_lo∞)) is below the share for sure when w² is below it by more than the
  // rounding of that quotient: those pairs skip the division (the sum is the same).
  const double surely_below = (1.0 - 1e-9) * 2.0 * share;
  Vec2 b;
  for (std::size_t m = neighbour_start_[i]; m < neighbour_start_[i + 1]; ++m) {
    const AttackerPair& pr = *neighbours_[m];
    const auto [j, e] = other_of_pair(i, pr, obs);
    const Vec2 dv = v - obs.attackers[j].v;
    if (pr.same_group)
      u += pr.sigma * (-p_.alignment_gain * dv - pr.c * e);
    else
      u -= pr.c * e;
    if (!brake) continue;
    const double w = -dot(dv, e);  // closing speed
    const double gap = pr.dist - p_.attacker_min_distance;
    // Not closing, or a_ij < the share: nearly every pair, and w > 0 a coin toss, so the tests
    // are joined without branches and the one branch is on their (rarely true) result.
    const int may_bind =
        static_cast<int>(w > 0.0) &
        (static_cast<int>(gap <= 0.0) | static_cast<int>(w * w >= surely_below * gap));
    if (may_bind == 0) continue;
    const double a = pair_brake_demand(pr.dist, w, p_.attacker_min_distance, p_.u_max);
    if (a >= share) b += a * e;
  }
  if (brake) *brake = saturate(b, p_.u_max);
}

// Sensed defenders [C19 eq (10)]. Beyond min(sensing radius, band range) the term is zero: those
// are skipped on their coordinates.
void AttackerSwarm::add_defenders(Vec2 r, Vec2 v, const Observation& obs, const Terms& t,
                                  std::vector<int>& found, Vec2& u) const {
  const double cull_def = t.cull_def;
  const AvoidanceBand& band_def = t.band_def;
  for (const int j :
       defender_grid_.query(r - Vec2{cull_def, cull_def}, r + Vec2{cull_def, cull_def}, found)) {
    const AgentState& d = obs.defenders[static_cast<std::size_t>(j)];
    const Vec2 delta = r - d.r;
    if (std::abs(delta.x) > cull_def || std::abs(delta.y) > cull_def) continue;
    if (norm2(delta) > p_.sensing_radius * p_.sensing_radius) continue;
    u += avoidance_term(delta, v - d.v, band_def);
  }
}

// Sensed strings, through the attacker's projection on each (a β-agent) [C19 eq (11)]; the
// projection moves with the string's material point, v_a + λ(v_b − v_a). Strings whose bounding
// box is beyond min(sensing radius, band range) give zero and are skipped.
void AttackerSwarm::add_strings(Vec2 r, Vec2 v, const Observation& obs, const Terms& t,
                                std::vector<int>& found, Vec2& u) const {
  const double cull_str = t.cull_str;
  const AvoidanceBand& band_str = t.band_str;
  for (const int k :
       string_grid_.query(r - Vec2{cull_str, cull_str}, r + Vec2{cull_str, cull_str}, found)) {
    const StringLink& s = obs.strings[static_cast<std::size_t>(k)];  // both ends valid (indexed)
    const AgentState& da = obs.defenders[static_cast<std::size_t>(s.a)];
    const AgentState& db = obs.defenders[static_cast<std::size_t>(s.b)];
    if (outside_segment_box(r, da.r, db.r, cull_str)) continue;
    const Vec2 q = closest_point_on_segment(r, da.r, db.r);
    const Vec2 delta = r - q;
    if (norm2(delta) > p_.sensing_radius * p_.sensing_radius) continue;
    const Vec2 v_q = da.v + segment_param(q, da.r, db.r) * (db.v - da.v);
    u += avoidance_term(delta, v - v_q, band_str);
  }
}

}  // namespace stringnet
