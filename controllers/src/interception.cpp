// Interception of stray attackers (docs/method.md "Interception"): which attackers are strays,
// who intercepts them [after T23 §III-B, §III-C], the pursuit, and the capture request the loop
// grants within the capture distance.
#include "stringnet/controllers/interception.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>

#include "defender_common.hpp"
#include "stringnet/controllers/dbscan.hpp"
#include "stringnet/controllers/net_geometry.hpp"
#include "stringnet/controllers/spatial_grid.hpp"

namespace stringnet {

double time_to_intercept(Vec2 r_d, Vec2 r_a, Vec2 v_a, double v_d) {
  // ‖d + v_a τ‖² = v_d² τ² with d = r_a − r_d: (‖v_a‖² − v_d²) τ² + 2 (d·v_a) τ + ‖d‖² = 0.
  const Vec2 d = r_a - r_d;
  const double a = norm2(v_a) - v_d * v_d, b = 2.0 * dot(d, v_a), c = norm2(d);
  if (c == 0.0) return 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  if (std::abs(a) < 1e-12) return b < 0.0 ? -c / b : inf;  // equal speeds: only head-on
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return inf;
  const double s = std::sqrt(disc);
  // a < 0 (the defender is faster): one positive root. a > 0: the smaller positive root, if any.
  const double t1 = (-b - s) / (2.0 * a), t2 = (-b + s) / (2.0 * a);
  const double lo = std::min(t1, t2), hi = std::max(t1, t2);
  if (lo >= 0.0) return lo;
  return hi >= 0.0 ? hi : inf;
}

Vec2 intercept_point(Vec2 r_d, Vec2 r_a, Vec2 v_a, double v_d) {
  const double tau = time_to_intercept(r_d, r_a, v_a, v_d);
  return std::isfinite(tau) ? r_a + tau * v_a : r_a;
}

int defenders_for_net(double rho, double chord_max) {
  // 2ρ sin(π/m) ≤ chord_max ⇔ m ≥ π / asin(chord_max / 2ρ) (m ≥ 2 on the branch of asin)
  if (!(chord_max < 2.0 * rho)) return 3;
  const double m = std::ceil(std::numbers::pi / std::asin(chord_max / (2.0 * rho)) - 1e-9);
  return std::max(3, static_cast<int>(std::min(m, 1e9)));
}

int net_capacity(double rho, double chord_min) {
  // 2ρ sin(π/m) ≥ chord_min ⇔ m ≤ π / asin(chord_min / 2ρ) (m ≥ 2 on the branch of asin)
  if (!(chord_min > 0.0)) return std::numeric_limits<int>::max();
  if (!(chord_min < 2.0 * rho)) return 2;
  const double m = std::floor(std::numbers::pi / std::asin(chord_min / (2.0 * rho)) + 1e-9);
  return std::max(2, static_cast<int>(std::min(m, 1e9)));
}

namespace {

// The positions in a source's member list it can give: its two ends when ends_only, else all.
std::vector<std::size_t> offered_members(const InterceptorSource& src) {
  std::vector<std::size_t> offered;
  if (src.ends_only) {
    offered.push_back(0);
    if (src.members.size() > 1) offered.push_back(src.members.size() - 1);
  } else {
    offered.resize(src.members.size());
    std::iota(offered.begin(), offered.end(), std::size_t{0});
  }
  return offered;
}

}  // namespace

std::vector<InterceptorAssignment> assign_interceptors(std::vector<StrayAttacker> strays,
                                                       std::vector<InterceptorSource> sources,
                                                       const std::vector<AgentState>& defenders,
                                                       const std::vector<AgentState>& attackers,
                                                       double v_d) {
  std::sort(strays.begin(), strays.end(), [](const StrayAttacker& a, const StrayAttacker& b) {
    return a.distance_to_p < b.distance_to_p ||
           (a.distance_to_p == b.distance_to_p && a.attacker < b.attacker);
  });
  // The best offer for one stray, and where it sits among the sources.
  struct Pick {
    InterceptorAssignment assignment;
    int rank = 0;
    std::size_t source = 0, index = 0;
  };
  std::vector<InterceptorAssignment> out;
  for (const StrayAttacker& s : strays) {
    const AgentState& a = attackers[s.attacker];
    std::optional<Pick> best;
    for (std::size_t k = 0; k < sources.size(); ++k) {
      const InterceptorSource& src = sources[k];
      if (src.spare <= 0 || src.members.empty()) continue;
      for (const std::size_t idx : offered_members(src)) {
        const int j = src.members[idx];
        const double tau = time_to_intercept(defenders[j].r, a.r, a.v, v_d);
        if (!std::isfinite(tau)) continue;
        const bool better =
            !best || src.rank < best->rank ||
            (src.rank == best->rank &&
             (tau < best->assignment.t_intercept ||
              (tau == best->assignment.t_intercept && j < best->assignment.defender)));
        if (better) best = Pick{{s.attacker, j, src.group, tau}, src.rank, k, idx};
      }
    }
    if (!best) continue;
    InterceptorSource& src = sources[best->source];
    src.members.erase(src.members.begin() + static_cast<std::ptrdiff_t>(best->index));
    --src.spare;
    out.push_back(best->assignment);
  }
  return out;
}

// --- the defender team's interception ------------------------------------------------------

std::vector<int> unclustered_members(const std::vector<Vec2>& r, double linkage, int min_pts,
                                     double radius, double radius_bound) {
  SpatialGrid grid;
  return unclustered_members(r, linkage, min_pts, radius, radius_bound, grid);
}

std::vector<int> unclustered_members(const std::vector<Vec2>& r, double linkage, int min_pts,
                                     double radius, double radius_bound, SpatialGrid& grid) {
  const int n = static_cast<int>(r.size());
  // The candidates of a member's links: the grid's cells around it, within the linkage with a
  // margin over the rounding of √ (≥ 0: N_d ≥ 3, m_pts ≥ 2), so the exact test below decides.
  const double reach = linkage * (1.0 + 1e-9) + 1e-9;
  grid.reset(reach);
  for (int k = 0; k < n; ++k) grid.insert(k, r[k]);
  grid.finish();
  // The components are the same sets whatever order the links are followed in, so the grid's
  // candidates are walked in cell order (a point is listed once).
  std::vector<int> comp(n, -1);
  std::vector<int> sizes;
  std::vector<int> stack;
  for (int k = 0; k < n; ++k) {
    if (comp[k] >= 0) continue;
    const int c = static_cast<int>(sizes.size());
    sizes.push_back(0);
    stack.assign(1, k);
    comp[k] = c;
    while (!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      ++sizes[c];
      for (const int m : grid.candidates(r[q] - Vec2{reach, reach}, r[q] + Vec2{reach, reach}))
        if (comp[m] < 0 && distance(r[q], r[m]) <= linkage) {
          comp[m] = c;
          stack.push_back(m);
        }
    }
  }
  std::vector<int> strays;
  const bool clustered =
      std::any_of(sizes.begin(), sizes.end(), [&](int z) { return z >= min_pts; });
  if (!clustered && n >= min_pts && !(radius > radius_bound)) return strays;
  for (int k = 0; k < n; ++k)
    if (!clustered || sizes[comp[k]] < min_pts) strays.push_back(k);
  return strays;
}

std::vector<int> DefenderTeam::stray_attackers(const Observation& obs) {
  std::vector<int> strays;
  const int min_pts = p_.h.dbscan_min_pts;
  const double linkage =
      p_.num_attackers >= 2 ? dbscan_eps(p_.R_s, p_.num_defenders, p_.num_attackers, min_pts) : 0.0;
  std::vector<Vec2> pts;
  std::vector<Vec2> poly;
  for (const TrackedSwarm& s : tracker_.swarms()) {
    const DefenderGroup* holder = nullptr;
    for (const DefenderGroup& g : groups_)
      if (g.swarm == s.id && net_holds(g)) holder = &g;
    if (holder) {
      // Held in a closed net: the members outside it are strays (the net cannot take them in).
      net_polygon(holder->members, obs.defenders, poly);
      for (int i : s.members)
        if (!inside_polygon(obs.attackers[i].r, poly)) strays.push_back(i);
      continue;
    }
    // Not held: DBSCAN's noise, or every member of a swarm that has dissolved.
    pts.clear();
    for (int i : s.members) pts.push_back(obs.attackers[i].r);
    for (int k : unclustered_members(pts, linkage, min_pts, s.radius,
                                     tracker_.radius_bound(s.size()), stray_grid_))
      strays.push_back(s.members[k]);
  }
  std::sort(strays.begin(), strays.end());
  return strays;
}

void DefenderTeam::allocate_interceptors(const Observation& obs) {
  release_interceptors(obs);
  if (!planned_) return;
  const std::vector<int> found = stray_attackers(obs);
  std::vector<StrayAttacker> strays;
  for (int i : found) {
    if (std::any_of(interceptors_.begin(), interceptors_.end(),
                    [&](const Interceptor& c) { return c.attacker == i; }))
      continue;
    strays.push_back(
        {i, distance(obs.attackers[i].r, p_.protected_area.center) - p_.protected_area.radius});
  }
  if (strays.empty()) return;
  for (const InterceptorAssignment& a : assign_interceptors(strays, interceptor_sources(obs, found),
                                                            obs.defenders, obs.attackers, p_.v_d))
    take_interceptor(obs.t, a);
}

void DefenderTeam::release_interceptors(const Observation& obs) {
  auto in_play = [&](int i) { return obs.attacker_active.empty() || obs.attacker_active[i]; };
  // An interceptor whose stray is out of play (captured or breached) is free again: it stays
  // out of the groups (rejoining would re-plan a net that is being formed or held).
  for (const Interceptor& c : interceptors_)
    if (!in_play(c.attacker)) free_.push_back(c.defender);
  std::erase_if(interceptors_, [&](const Interceptor& c) { return !in_play(c.attacker); });
}

std::vector<InterceptorSource> DefenderTeam::interceptor_sources(
    const Observation& obs, const std::vector<int>& strays) const {
  // In rank order: free defenders (and the members of a group whose swarm is gone); the ends of
  // an open line or net beyond the members its net needs; a closed net's members beyond what its
  // circle needs with one to spare (it re-closes after the gap).
  std::vector<InterceptorSource> sources;
  sources.push_back({std::nullopt, free_, static_cast<int>(free_.size()), false, 0});
  for (const DefenderGroup& g : groups_) {
    const int n = static_cast<int>(g.members.size());
    if (!g.swarm) {
      sources.push_back({g.id, g.members, n, false, 0});
      continue;
    }
    const TrackedSwarm* s = tracker_.find(g.swarm);
    if (!s) continue;
    // The net its swarm needs without the strays (ρ_sn = ρ_ac + b_d + margin, as net_radius).
    std::vector<Vec2> core;
    for (int i : s->members)
      if (!std::binary_search(strays.begin(), strays.end(), i)) core.push_back(obs.attackers[i].r);
    if (core.empty()) {  // every member is a stray: nothing left to net, any member can go
      sources.push_back({g.id, g.members, n, false, 0});
      continue;
    }
    if (g.phase == Phase::gathering) continue;
    const Vec2 c = hull_centroid(core);
    double rho_ac = 0.0;
    for (Vec2 r : core) rho_ac = std::max(rho_ac, distance(r, c));
    const int needed = defenders_for_net(rho_ac + p_.h.b_d + p_.h.net_margin, p_.spacing);
    if (!net_closed(g))
      sources.push_back({g.id, g.members, n - needed, true, 1});
    else
      sources.push_back({g.id, g.members, n - needed - 1, false, 2});
  }
  return sources;
}

void DefenderTeam::leave_group(DefenderGroup& g, int j, double t) {
  std::erase(g.members, j);
  // The net's radius within what its remaining chords allow (as net_radius).
  const int n = static_cast<int>(g.members.size());
  if (n >= 3) g.rho_sn = std::min(g.rho_sn, p_.spacing / (2.0 * std::sin(pi / n)));
  // Fewer than 3 hold no net (only a group whose swarm dissolved into strays gives that
  // many): it drops its swarm, and its members are free for the next strays.
  if (n < 3 && g.swarm) {
    g.swarm.reset();
    set_phase(g, Phase::done, t);
  }
}

void DefenderTeam::take_interceptor(double t, const InterceptorAssignment& a) {
  if (!a.group) {
    std::erase(free_, a.defender);
  } else {
    for (DefenderGroup& g : groups_)
      if (g.id == *a.group) leave_group(g, a.defender, t);
  }
  interceptors_.push_back({a.defender, a.attacker});
  event(t, InterceptEvent{a.attacker, a.defender, a.group, a.t_intercept});
}

// Trapped defenders (ours; docs/method.md "Large teams"): a defender of a group
// whose net is open (or a free one) inside another group's closed net cannot reach its own slots
// (the strings hold it in), and that net's members, keeping the other-group band round it,
// cannot reach theirs: neither net is achieved [C20 §III-3]. It leaves its group (or the free
// defenders) and rides with the net that holds it, as one of that net's own for the avoidance,
// until the net opens or is gone; then it is free. A closed net inside another holds its swarm
// and is left alone.
void DefenderTeam::trap_defenders(const Observation& obs) {
  auto holder = [&](int id) -> const DefenderGroup* {
    for (const DefenderGroup& g : groups_)
      if (g.id == id && net_holds(g)) return &g;
    return nullptr;
  };
  std::erase_if(riders_, [&](const Rider& r) {
    if (holder(r.group)) return false;
    free_.push_back(r.defender);
    return true;
  });
  std::vector<Vec2> poly;
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    if (!holder(groups_[gi].id)) continue;
    const int id = groups_[gi].id;
    net_polygon(groups_[gi].members, obs.defenders, poly);
    auto inside = [&](int j) { return inside_polygon(obs.defenders[j].r, poly); };
    for (DefenderGroup& h : groups_) {
      if (h.id == id || net_closed(h)) continue;  // a closed net inside holds its own swarm
      std::vector<int> held;
      std::copy_if(h.members.begin(), h.members.end(), std::back_inserter(held), inside);
      for (int j : held) {
        leave_group(h, j, obs.t);
        riders_.push_back({j, id});
        event(obs.t, TrappedEvent{j, h.id, id});
      }
    }
    std::vector<int> held_free;
    std::copy_if(free_.begin(), free_.end(), std::back_inserter(held_free), inside);
    for (int j : held_free) {
      std::erase(free_, j);
      riders_.push_back({j, id});
      event(obs.t, TrappedEvent{j, std::nullopt, id});
    }
  }
}

void DefenderTeam::control_riders(const Observation& obs, Commands& cmd) {
  for (const Rider& r : riders_) {
    for (const DefenderGroup& g : groups_) {
      if (g.id != r.group) continue;
      const AgentState& d = obs.defenders[r.defender];
      const TrackedSwarm* s = tracker_.find(g.swarm);
      // The net's velocity (its swarm's, as the net's slots move, C20 §III-3) and the own-group
      // avoidance of the net's members.
      const Vec2 v_net = s ? s->velocity : g.v_df;
      const Vec2 col = saturate(collision_term(g, r.defender, obs, nullptr), p_.u_d);
      cmd.u_defenders[r.defender] = col + cruise_control(v_net, d.v, p_.drag, p_.u_d - norm(col));
    }
  }
}

void DefenderTeam::control_interceptors(const Observation& obs, Commands& cmd) {
  for (int j : free_) cmd.u_defenders[j] = brake(obs.defenders[j], p_.drag, p_.u_d);
  for (const Interceptor& c : interceptors_) {
    const AgentState& d = obs.defenders[c.defender];
    const AgentState& a = obs.attackers[c.attacker];
    // Pursuit of the bounded-speed intercept point at v̄_d: u = C_D‖v‖v + k (v* − v), within ū_d
    // (the drag term holds v* at v̄_d; ‖v‖ ≤ v̄_d as for any agent driven by ū_d and drag).
    const Vec2 aim = intercept_point(d.r, a.r, a.v, p_.v_d) - d.r;
    const double dist = norm(aim);
    const Vec2 v_star = dist > 1e-9 ? (p_.v_d / dist) * aim : Vec2{};
    cmd.u_defenders[c.defender] = cruise_control(v_star, d.v, p_.drag, p_.u_d);
    cmd.capture.push_back({c.attacker, c.defender});
  }
}

}  // namespace stringnet
