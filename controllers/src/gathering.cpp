// The gathering plan: line slots, crossing-free bottleneck slot assignment, bisection on the
// gathering point [T21 §III-A, Alg. 1; C20 §III-1].
#include "stringnet/controllers/gathering.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "stringnet/controllers/formations.hpp"
#include "stringnet/controllers/min_time.hpp"
#include "stringnet/controllers/potentials.hpp"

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

/// Latest arrival and total distance of `a`; crossing_free from a test of every pair unless
/// `known_crossing_free` (uncross_slots ended without a crossing).
void score(const Problem& P, SlotAssignment& a, bool known_crossing_free = false) {
  a.latest = 0.0;
  a.total_distance = 0.0;
  for (int j = 0; j < P.n; ++j) {
    a.latest = std::max(a.latest, P.time[j][a.slot_of_defender[j]]);
    a.total_distance += P.dist[j][a.slot_of_defender[j]];
  }
  a.crossing_free = true;
  if (known_crossing_free) return;
  for (int j = 0; j < P.n && a.crossing_free; ++j)
    for (int k = j + 1; k < P.n; ++k)
      if (segments_cross(P.starts[j], P.goals[a.slot_of_defender[j]], P.starts[k],
                         P.goals[a.slot_of_defender[k]])) {
        a.crossing_free = false;
        break;
      }
}

/// Maximum bipartite matching by Hopcroft–Karp (O(E √V)) between n defenders and n goals, the
/// edges of defender j in `adj[j]`; the buffers are kept from one call to the next.
class HopcroftKarp {
 public:
  explicit HopcroftKarp(int n)
      : adj(n), n_(n), goal_of_(n), defender_of_(n), level_(n), next_edge_(n), queue_(n) {}

  std::vector<std::vector<int>> adj;  // goals per defender

  /// True when every defender can be matched to a goal over `adj`.
  bool perfect() {
    std::fill(goal_of_.begin(), goal_of_.end(), -1);
    std::fill(defender_of_.begin(), defender_of_.end(), -1);
    // Phases: BFS levels from the free defenders, then vertex-disjoint shortest augmenting paths.
    int matched = 0;
    while (level_free_defenders()) {
      std::fill(next_edge_.begin(), next_edge_.end(), 0);
      for (int j = 0; j < n_; ++j)
        if (goal_of_[j] < 0 && augment(j)) ++matched;
    }
    return matched == n_;
  }

 private:
  /// BFS levels from the free defenders; true when a free goal is reachable.
  bool level_free_defenders() {
    int head = 0, tail = 0;
    for (int j = 0; j < n_; ++j) {
      level_[j] = goal_of_[j] < 0 ? 0 : -1;
      if (goal_of_[j] < 0) queue_[tail++] = j;
    }
    bool found = false;
    while (head < tail) {
      const int j = queue_[head++];
      for (int l : adj[j]) {
        const int k = defender_of_[l];
        if (k < 0)
          found = true;
        else if (level_[k] < 0) {
          level_[k] = level_[j] + 1;
          queue_[tail++] = k;
        }
      }
    }
    return found;
  }

  /// An augmenting path from defender j along rising levels.
  bool augment(int j) {
    for (; next_edge_[j] < static_cast<int>(adj[j].size()); ++next_edge_[j]) {
      const int l = adj[j][next_edge_[j]], k = defender_of_[l];
      if (k < 0 || (level_[k] == level_[j] + 1 && augment(k))) {
        goal_of_[j] = l;
        defender_of_[l] = j;
        ++next_edge_[j];
        return true;
      }
    }
    level_[j] = -1;  // dead end in this phase
    return false;
  }

  int n_;
  std::vector<int> goal_of_, defender_of_, level_, next_edge_, queue_;
};

/// Smallest τ among the time entries such that a perfect assignment exists on {T ≤ τ}
/// (the unconstrained bottleneck), by bisection over the sorted entries with a maximum bipartite
/// matching on {T ≤ τ} (Hopcroft–Karp, O(n^2.5)) as the feasibility test.
double bottleneck_value(const Problem& P, const std::vector<double>& sorted) {
  HopcroftKarp matching(P.n);
  auto perfect = [&](double tau) {
    for (int j = 0; j < P.n; ++j) {
      matching.adj[j].clear();
      for (int l = 0; l < P.n; ++l)
        if (P.time[j][l] <= tau) matching.adj[j].push_back(l);
    }
    return matching.perfect();
  };
  std::size_t lo = 0, hi = sorted.size() - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (perfect(sorted[mid]))
      hi = mid;
    else
      lo = mid + 1;
  }
  return sorted[lo];
}

/// The distinct entries of the time matrix, ascending.
std::vector<double> distinct_times(const Problem& P) {
  std::vector<double> sorted;
  sorted.reserve(static_cast<std::size_t>(P.n) * P.n);
  for (const auto& row : P.time) sorted.insert(sorted.end(), row.begin(), row.end());
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  return sorted;
}

/// The minimum-total-distance assignment on {T ≤ τ} while τ rises from τ0, kept by one
/// warm-started HungarianState (threshold_heuristic).
class ThresholdMinimum {
 public:
  ThresholdMinimum(const Problem& P, double tau0) : P_(P), state_(P.n), release_(P.n, 0) {
    const int n = P.n;
    std::vector<std::vector<double>> cost(n, std::vector<double>(n, inf));
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l)
        if (P.time[j][l] <= tau0) cost[j][l] = P.dist[j][l];
    flat_ = finite_costs(cost);
    for (int j = 0; j < n; ++j) state_.add_row(flat_, j);
    // The pairs not yet allowed, by ascending time.
    for (int e = 0; e < n * n; ++e)
      if (!(time(e) <= tau0)) entering_.push_back(e);
    std::stable_sort(entering_.begin(), entering_.end(),
                     [&](int a, int b) { return time(a) < time(b); });
  }

  /// Admits the pairs with T ≤ tau; true when rows were assigned again (the minimum may differ).
  bool raise_to(double tau) {
    const int n = P_.n;
    bool reassigned = false;
    for (; next_ < entering_.size() && time(entering_[next_]) <= tau; ++next_) {
      const int j = entering_[next_] / n, l = entering_[next_] % n;
      flat_[entering_[next_]] = P_.dist[j][l];
      if (state_.reduced_cost(flat_, j, l) < 0.0) {
        release_[j] = 1;
        reassigned = true;
      }
    }
    if (!reassigned) return false;
    for (int j = 0; j < n; ++j)
      if (release_[j]) state_.release_row(j);
    for (int j = 0; j < n; ++j)
      if (release_[j]) {
        state_.add_row(flat_, j);
        release_[j] = 0;
      }
    return true;
  }

  std::vector<int> minimum() const { return state_.col_of_row(); }

 private:
  double time(int e) const { return P_.time[e / P_.n][e % P_.n]; }  // pair e = j·n + l

  const Problem& P_;
  std::vector<double> flat_;  // the costs: distance where T ≤ τ, forbidden elsewhere
  HungarianState state_;
  std::vector<int> entering_;  // pairs with T > τ0, by ascending time
  std::size_t next_ = 0;       // the first of entering_ not yet admitted
  std::vector<char> release_;  // rows to assign again
};

/// The threshold search: for each distinct time τ ascending from the unconstrained bottleneck, the
/// minimum-total-distance assignment on {T ≤ τ}, uncrossed and scored; the best crossing-free one
/// is kept. Raising τ only lowers the costs of the pairs whose time enters (from the forbidden cost
/// to their distance), so the minimum is kept by one warm-started HungarianState: a pair entering
/// with a non-negative reduced cost leaves the optimum as it is (complementary slackness), and only
/// the rows with a negative one are released and assigned again (O(n²) each). When the minimum is
/// unchanged the candidate is the previous one: it is compared with the best again, not rebuilt.
/// Over all τ this is O(n² log n + (rows re-assigned)·n² + (distinct minima)·(uncrossing)), where
/// a Hungarian solve per τ was O(n³) per candidate.
SlotAssignment threshold_heuristic(const Problem& P) {
  const std::vector<double> sorted = distinct_times(P);
  const double tau0 = bottleneck_value(P, sorted);
  ThresholdMinimum search(P, tau0);

  SlotAssignment best, candidate;
  bool have = false, have_candidate = false;
  std::vector<int> minimum;
  for (auto it = std::lower_bound(sorted.begin(), sorted.end(), tau0); it != sorted.end(); ++it) {
    const double tau = *it;
    if (have && !less_than(tau, best.latest)) break;  // no candidate left below the best
    const bool reassigned = search.raise_to(tau);
    if (!have_candidate || (reassigned && search.minimum() != minimum)) {
      minimum = search.minimum();
      // The previous candidate, when crossing-free, is the base of the uncrossing.
      if (!(have_candidate && candidate.crossing_free)) candidate.slot_of_defender.clear();
      const std::vector<int> base = std::move(candidate.slot_of_defender);
      candidate.slot_of_defender = minimum;
      score(P, candidate, uncross_slots(P.starts, P.goals, candidate.slot_of_defender, base));
      have_candidate = true;
    }
    if (candidate.crossing_free && (!have || better(candidate.latest, candidate.total_distance,
                                                    best.latest, best.total_distance))) {
      best = candidate;
      have = true;
    }
  }
  if (!have) {
    // Unreachable for points in general position (τ = max T gives the crossing-free global
    // minimum-distance matching); keep the global minimum-distance matching anyway.
    best.slot_of_defender = hungarian(P.dist);
    score(P, best, uncross_slots(P.starts, P.goals, best.slot_of_defender));
  }
  return best;
}

/// Exhaustive branch and bound over the crossing-free assignments, seeded with `incumbent`.
SlotAssignment exhaustive(const Problem& P, const SlotAssignment& incumbent) {
  std::vector<std::vector<int>> order(P.n);
  for (int j = 0; j < P.n; ++j) {
    order[j].resize(P.n);
    std::iota(order[j].begin(), order[j].end(), 0);
    std::stable_sort(order[j].begin(), order[j].end(),
                     [&](int a, int b) { return P.time[j][a] < P.time[j][b]; });
  }
  std::vector<int> slot(P.n, -1);
  std::vector<bool> used(P.n, false);
  double best_latest = inf, best_total = inf;
  if (incumbent.crossing_free) {
    best_latest = incumbent.latest;
    best_total = incumbent.total_distance;
  }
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

}  // namespace

bool segments_cross(Vec2 a1, Vec2 a2, Vec2 b1, Vec2 b2) {
  // Proper crossings only: each segment's end points lie strictly on opposite sides of the other.
  // Touching at an end point and collinear overlap (measure-zero cases) are not counted: a
  // swap would not shorten the paths there.
  const double o1 = orientation(a1, a2, b1), o2 = orientation(a1, a2, b2);
  const double o3 = orientation(b1, b2, a1), o4 = orientation(b1, b2, a2);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

namespace {

/// The state of uncross_slots: the slots, which rows moved from the crossing-free base, and the
/// bounding boxes of the paths.
class Uncrossing {
 public:
  Uncrossing(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
             std::vector<int>& slot, const std::vector<int>& crossing_free_base)
      : starts_(starts),
        goals_(goals),
        slot_(slot),
        n_(static_cast<int>(slot.size())),
        moved_(n_, 1),
        lo_(n_),
        hi_(n_) {
    for (int j = 0; j < n_; ++j) {
      if (!crossing_free_base.empty()) moved_[j] = slot[j] != crossing_free_base[j] ? 1 : 0;
      if (moved_[j]) moved_rows_.push_back(j);
      bound(j);
    }
  }

  /// One pass over the pairs (j, k), j < k, in the order of a test of all of them, skipping the
  /// pairs of two rows that both keep their base paths; returns whether a pair was swapped.
  bool pass() {
    bool changed = false;
    for (int j = 0; j < n_; ++j) {
      int k = j + 1;
      if (!moved_[j]) {  // only the moved rows after j, until row j itself moves
        auto m = std::upper_bound(moved_rows_.begin(), moved_rows_.end(), j);
        for (; m != moved_rows_.end() && !moved_[j]; ++m) {
          k = *m;
          changed |= test(j, k);
        }
        if (!moved_[j]) continue;
        ++k;  // row j moved at the pair (j, k): every later row is tested
      }
      for (; k < n_; ++k) changed |= test(j, k);
    }
    return changed;
  }

  std::int64_t swaps() const { return swaps_; }

 private:
  void bound(int j) {
    const Vec2 a = starts_[j], b = goals_[slot_[j]];
    lo_[j] = {std::min(a.x, b.x), std::min(a.y, b.y)};
    hi_[j] = {std::max(a.x, b.x), std::max(a.y, b.y)};
  }
  void mark(int j) {
    if (moved_[j]) return;
    moved_[j] = 1;
    moved_rows_.insert(std::lower_bound(moved_rows_.begin(), moved_rows_.end(), j), j);
  }
  /// Swaps the slots of rows j and k when their paths cross properly. A proper crossing lies
  /// inside both bounding boxes, so disjoint boxes do not cross (the same test as
  /// segments_cross, in fewer operations).
  bool test(int j, int k) {
    if (hi_[j].x < lo_[k].x || hi_[k].x < lo_[j].x || hi_[j].y < lo_[k].y || hi_[k].y < lo_[j].y)
      return false;
    if (!segments_cross(starts_[j], goals_[slot_[j]], starts_[k], goals_[slot_[k]])) return false;
    std::swap(slot_[j], slot_[k]);
    bound(j);
    bound(k);
    ++swaps_;
    mark(j);
    mark(k);
    return true;
  }

  const std::vector<Vec2>& starts_;
  const std::vector<Vec2>& goals_;
  std::vector<int>& slot_;
  int n_;
  std::vector<char> moved_;      // row j's path is not its path in the base
  std::vector<int> moved_rows_;  // ascending
  std::vector<Vec2> lo_, hi_;    // bounding boxes of the paths
  std::int64_t swaps_ = 0;
};

}  // namespace

bool uncross_slots(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                   std::vector<int>& slot, const std::vector<int>& crossing_free_base) {
  // Each swap strictly shortens the total distance (for a proper crossing at X:
  // |aB| + |bA| < |aX| + |XB| + |bX| + |XA| = |aA| + |bB|), so the loop ends. Two rows that
  // keep their base paths do not cross, so a pair is tested only when one of its rows moved; the
  // pairs are visited in the same order as a test of all of them, so the swaps are the same.
  const std::int64_t n = static_cast<std::int64_t>(slot.size());
  const std::int64_t max_swaps = 4 * n * n * n + 16;
  Uncrossing u(starts, goals, slot, crossing_free_base);
  bool changed = true;
  while (changed && u.swaps() < max_swaps) changed = u.pass();
  return !changed;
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

namespace {

/// The n defenders nearest the segment of the n-slot line at γ (ties: the smaller index), in
/// ascending index order.
std::vector<int> nearest_to_line(const std::vector<AgentState>& defenders, int n, double gamma,
                                 Vec2 acom, Vec2 protected_center, const GatheringParams& p) {
  const Vec2 to_p = protected_center - acom;
  const double L = norm(to_p);
  const Vec2 e = L > 1e-9 ? to_p / L : Vec2{0.0, -1.0};
  const Vec2 c = acom + gamma * e;
  const Vec2 half = (0.5 * (n - 1) * p.spacing) * Vec2{-e.y, e.x};  // the line is normal to ê
  const int m = static_cast<int>(defenders.size());
  std::vector<double> d(m);
  for (int j = 0; j < m; ++j)
    d[j] = distance(defenders[j].r, closest_point_on_segment(defenders[j].r, c - half, c + half));
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b]; });
  order.resize(n);
  std::sort(order.begin(), order.end());
  return order;
}

std::vector<AgentState> subset(const std::vector<AgentState>& defenders,
                               const std::vector<int>& ids) {
  std::vector<AgentState> out;
  out.reserve(ids.size());
  for (int j : ids) out.push_back(defenders[j]);
  return out;
}

}  // namespace

std::vector<int> gathering_members(const std::vector<AgentState>& defenders, Vec2 acom,
                                   Vec2 protected_center, const GatheringParams& p, int n_min,
                                   int n_max) {
  const double hi = std::max(0.0, distance(acom, protected_center) - p.protected_radius);
  auto team = [&](int n) { return nearest_to_line(defenders, n, hi, acom, protected_center, p); };
  auto in_time = [&](const std::vector<int>& ids) {
    return gathering_at(hi, subset(defenders, ids), acom, protected_center, p).lead >= p.margin;
  };
  n_max = std::clamp(n_max, 1, static_cast<int>(defenders.size()));
  n_min = std::clamp(n_min, 1, n_max);
  std::vector<int> whole = team(n_max);
  if (in_time(whole)) return whole;
  // Invariant: the line of `lo` defenders is in time (or lo = n_min), that of `up` is not.
  int lo = n_min, up = n_max;
  std::vector<int> best = team(n_min);
  if (n_min == n_max || !in_time(best)) return best;
  while (up - lo > 1) {
    const int mid = lo + (up - lo) / 2;
    std::vector<int> ids = team(mid);
    if (in_time(ids)) {
      lo = mid;
      best = std::move(ids);
    } else {
      up = mid;
    }
  }
  return best;
}

}  // namespace stringnet
