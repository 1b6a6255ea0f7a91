// The gathering plan: line slots, crossing-free bottleneck slot assignment, bisection on the
// gathering point [T21 §III-A, Alg. 1; C20 §III-1].
#include "stringnet/controllers/gathering.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>

#include "stringnet/controllers/formations.hpp"
#include "stringnet/controllers/min_time.hpp"

namespace stringnet {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// Relative tolerance for comparing arrival times and distances.
bool less_than(double a, double b) { return a < b - 1e-9 * (1.0 + std::abs(b)); }

/// Lexicographic (latest, total) comparison.
bool better(double latest_a, double total_a, double latest_b, double total_b) {
  if (less_than(latest_a, latest_b)) return true;
  if (less_than(latest_b, latest_a)) return false;
  return less_than(total_a, total_b);
}

struct Problem {
  const std::vector<Vec2>& starts;
  const std::vector<Vec2>& goals;
  const std::vector<std::vector<double>>& time;
  std::vector<std::vector<double>> dist;
  int n;
};

void score(const Problem& P, SlotAssignment& a) {
  a.latest = 0.0;
  a.total_distance = 0.0;
  for (int j = 0; j < P.n; ++j) {
    a.latest = std::max(a.latest, P.time[j][a.slot_of_defender[j]]);
    a.total_distance += P.dist[j][a.slot_of_defender[j]];
  }
  a.crossing_free = true;
  for (int j = 0; j < P.n && a.crossing_free; ++j)
    for (int k = j + 1; k < P.n; ++k)
      if (segments_cross(P.starts[j], P.goals[a.slot_of_defender[j]], P.starts[k],
                         P.goals[a.slot_of_defender[k]])) {
        a.crossing_free = false;
        break;
      }
}

/// Swaps the goals of crossing pairs until no pair crosses. Each swap strictly shortens the total
/// distance (for a proper crossing at X: |aB| + |bA| < |aX| + |XB| + |bX| + |XA| = |aA| + |bB|),
/// so the loop ends.
void uncross(const Problem& P, std::vector<int>& slot) {
  bool changed = true;
  int guard = 0;
  const int max_swaps = 4 * P.n * P.n * P.n + 16;
  while (changed && guard < max_swaps) {
    changed = false;
    for (int j = 0; j < P.n; ++j)
      for (int k = j + 1; k < P.n; ++k)
        if (segments_cross(P.starts[j], P.goals[slot[j]], P.starts[k], P.goals[slot[k]])) {
          std::swap(slot[j], slot[k]);
          changed = true;
          ++guard;
        }
  }
}

/// Smallest τ among the time entries such that a perfect assignment exists on {T ≤ τ}
/// (the unconstrained bottleneck), by bisection over the sorted entries with Kuhn's matching.
double bottleneck_value(const Problem& P, const std::vector<double>& sorted) {
  auto feasible = [&](double tau) {
    std::vector<int> match(P.n, -1);  // goal → defender
    for (int j = 0; j < P.n; ++j) {
      std::vector<bool> seen(P.n, false);
      // Iterative-free recursive augmenting path (n is small).
      auto augment = [&](auto&& self, int u) -> bool {
        for (int l = 0; l < P.n; ++l) {
          if (seen[l] || P.time[u][l] > tau) continue;
          seen[l] = true;
          if (match[l] < 0 || self(self, match[l])) {
            match[l] = u;
            return true;
          }
        }
        return false;
      };
      if (!augment(augment, j)) return false;
    }
    return true;
  };
  std::size_t lo = 0, hi = sorted.size() - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (feasible(sorted[mid]))
      hi = mid;
    else
      lo = mid + 1;
  }
  return sorted[lo];
}

SlotAssignment threshold_heuristic(const Problem& P) {
  std::vector<double> sorted;
  sorted.reserve(P.n * P.n);
  for (const auto& row : P.time) sorted.insert(sorted.end(), row.begin(), row.end());
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  const double tau0 = bottleneck_value(P, sorted);

  SlotAssignment best;
  bool have = false;
  std::vector<std::vector<double>> cost(P.n, std::vector<double>(P.n));
  for (auto it = std::lower_bound(sorted.begin(), sorted.end(), tau0); it != sorted.end(); ++it) {
    const double tau = *it;
    if (have && !less_than(tau, best.latest)) break;  // no candidate left below the best
    for (int j = 0; j < P.n; ++j)
      for (int l = 0; l < P.n; ++l) cost[j][l] = P.time[j][l] <= tau ? P.dist[j][l] : inf;
    SlotAssignment a;
    a.slot_of_defender = hungarian(cost);
    uncross(P, a.slot_of_defender);
    score(P, a);
    if (a.crossing_free &&
        (!have || better(a.latest, a.total_distance, best.latest, best.total_distance))) {
      best = a;
      have = true;
    }
  }
  if (!have) {
    // Unreachable for points in general position (τ = max T gives the crossing-free global
    // minimum-distance matching); keep the global minimum-distance matching anyway.
    for (int j = 0; j < P.n; ++j)
      for (int l = 0; l < P.n; ++l) cost[j][l] = P.dist[j][l];
    best.slot_of_defender = hungarian(cost);
    uncross(P, best.slot_of_defender);
    score(P, best);
  }
  return best;
}

/// Exhaustive branch and bound over the crossing-free assignments, seeded with `incumbent`.
SlotAssignment exhaustive(const Problem& P, SlotAssignment incumbent) {
  std::vector<std::vector<int>> order(P.n);
  for (int j = 0; j < P.n; ++j) {
    order[j].resize(P.n);
    std::iota(order[j].begin(), order[j].end(), 0);
    std::stable_sort(order[j].begin(), order[j].end(),
                     [&](int a, int b) { return P.time[j][a] < P.time[j][b]; });
  }
  std::vector<int> slot(P.n, -1);
  std::vector<bool> used(P.n, false);
  double best_latest = incumbent.crossing_free ? incumbent.latest : inf;
  double best_total = incumbent.crossing_free ? incumbent.total_distance : inf;
  std::vector<int> best_slot = incumbent.slot_of_defender;
  auto dfs = [&](auto&& self, int j, double latest, double total) -> void {
    if (j == P.n) {
      if (better(latest, total, best_latest, best_total)) {
        best_latest = latest;
        best_total = total;
        best_slot = slot;
      }
      return;
    }
    for (int l : order[j]) {
      if (used[l]) continue;
      const double m = std::max(latest, P.time[j][l]);
      if (less_than(best_latest, m)) break;  // slots are sorted by time: all later ones are worse
      const double t = total + P.dist[j][l];
      if (!less_than(m, best_latest) && !less_than(t, best_total)) continue;
      bool crosses = false;
      for (int k = 0; k < j && !crosses; ++k)
        crosses = segments_cross(P.starts[j], P.goals[l], P.starts[k], P.goals[slot[k]]);
      if (crosses) continue;
      used[l] = true;
      slot[j] = l;
      self(self, j + 1, m, t);
      used[l] = false;
      slot[j] = -1;
    }
  };
  dfs(dfs, 0, 0.0, 0.0);
  SlotAssignment out;
  out.slot_of_defender = best_slot;
  score(P, out);
  out.exact = true;
  return out;
}

double orientation(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

}  // namespace

bool segments_cross(Vec2 a1, Vec2 a2, Vec2 b1, Vec2 b2) {
  // Proper crossings only: each segment's end points lie strictly on opposite sides of the other.
  // Touching at an end point and collinear overlap (measure-zero cases) are not counted: a
  // swap would not shorten the paths there.
  const double o1 = orientation(a1, a2, b1), o2 = orientation(a1, a2, b2);
  const double o3 = orientation(b1, b2, a1), o4 = orientation(b1, b2, a2);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

SlotAssignment assign_slots(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                            const std::vector<std::vector<double>>& time, int exact_limit) {
  const int n = static_cast<int>(starts.size());
  assert(static_cast<int>(goals.size()) == n && static_cast<int>(time.size()) == n);
  SlotAssignment out;
  if (n == 0) return out;
  Problem P{starts, goals, time, std::vector<std::vector<double>>(n, std::vector<double>(n)), n};
  for (int j = 0; j < n; ++j)
    for (int l = 0; l < n; ++l) P.dist[j][l] = distance(starts[j], goals[l]);
  out = threshold_heuristic(P);
  if (n <= exact_limit) out = exhaustive(P, out);
  return out;
}

GatheringPlan gathering_at(double gamma, const std::vector<AgentState>& defenders, Vec2 acom,
                           Vec2 protected_center, const GatheringParams& p) {
  GatheringPlan plan;
  const int n = static_cast<int>(defenders.size());
  plan.acom = acom;
  const Vec2 to_p = protected_center - acom;
  plan.path_length = norm(to_p);
  plan.path_dir = plan.path_length > 1e-9 ? to_p / plan.path_length : Vec2{0.0, -1.0};
  plan.gamma = gamma;
  plan.center = acom + gamma * plan.path_dir;  // P_ac(γ) on the straight path
  // φ = θ + π: the line's normal faces the attackers [C20 §III-1: θ_dfg = θ*_acm + π].
  plan.phi = std::atan2(-plan.path_dir.y, -plan.path_dir.x);
  FormationFrame frame;
  frame.r = plan.center;
  frame.phi = plan.phi;
  plan.slots.clear();
  for (const Slot& s : formation_slots(FormationShape::line, frame, n, p.spacing))
    plan.slots.push_back(s.r);
  std::vector<Vec2> starts(n);
  std::vector<std::vector<double>> T(n, std::vector<double>(n));
  for (int j = 0; j < n; ++j) {
    starts[j] = defenders[j].r;
    for (int l = 0; l < n; ++l) {
      const Vec2 d = plan.slots[l] - starts[j];
      const double L = norm(d);
      const double v_along = L > 1e-9 ? dot(defenders[j].v, d / L) : 0.0;
      T[j][l] = min_time_straight(L, v_along, p.u_max, p.drag);
    }
  }
  plan.assignment = assign_slots(starts, plan.slots, T, p.exact_limit);
  plan.arrival.resize(n);
  for (int j = 0; j < n; ++j) plan.arrival[j] = T[j][plan.assignment.slot_of_defender[j]];
  plan.t_gather = plan.assignment.latest;
  // T_lead(γ) = γ/v̄_a − T(ř_d(0), ξ^g(γ)) [T21 Alg. 1 step 3]
  plan.lead = gamma / p.attacker_speed - plan.t_gather;
  return plan;
}

GatheringPlan plan_gathering(const std::vector<AgentState>& defenders, Vec2 acom,
                             Vec2 protected_center, const GatheringParams& p) {
  const double Gamma = distance(acom, protected_center);
  double lo = 0.0;
  double hi = std::max(0.0, Gamma - p.protected_radius);  // [0, Γ − ρ_pa] [T21 Alg. 1 step 4]
  GatheringPlan at_hi = gathering_at(hi, defenders, acom, protected_center, p);
  int it = 1;
  if (at_hi.lead < p.margin) {
    at_hi.feasible = false;  // not even the point nearest P gives the lead
    at_hi.iterations = it;
    return at_hi;
  }
  GatheringPlan at_lo = gathering_at(lo, defenders, acom, protected_center, p);
  ++it;
  if (at_lo.lead >= p.margin) {
    at_lo.iterations = it;
    return at_lo;
  }
  // Invariant: lead(lo) < ΔT ≤ lead(hi). A lead below ΔT moves the point towards P (larger γ).
  GatheringPlan best = at_hi;
  while (hi - lo > 1e-3 && std::abs(best.lead - p.margin) > p.lead_tolerance && it < 200) {
    const double mid = 0.5 * (lo + hi);
    GatheringPlan m = gathering_at(mid, defenders, acom, protected_center, p);
    ++it;
    if (m.lead < p.margin) {
      lo = mid;
    } else {
      hi = mid;
      best = std::move(m);
    }
  }
  best.iterations = it;
  return best;  // the end with lead ≥ ΔT, within the tolerance when T_lead is continuous there
}

}  // namespace stringnet
