// Allocate: on a split of a group's swarm, the C2GAP assignment of the group's defenders to the
// swarms (with its solver fallback chain), strings cut between the runs, one group per run
// [C20 §IV-B].
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <vector>
#include "defender_common.hpp"
#include "stringnet/controllers/c2gap.hpp"
#include "stringnet/controllers/net_geometry.hpp"
#include "stringnet/controllers/solver_registry.hpp"
#include "stringnet/model/names.hpp"

namespace stringnet {

std::vector<int> defenders_per_swarm(int m, const std::vector<int>& sizes) {
  const int K = static_cast<int>(sizes.size());
  assert(3 * K <= m || K <= 1);
  int N = 0;
  for (int n : sizes) N += n;
  if (N == m) return sizes;  // R_d(|A_k|) = |A_k| [C20 §IV-B]
  std::vector<int> R(K);
  std::vector<double> target(K);
  for (int k = 0; k < K; ++k) {
    target[k] = static_cast<double>(m) * sizes[k] / std::max(N, 1);
    R[k] = std::max(3, static_cast<int>(std::floor(target[k])));
  }
  int sum = 0;
  for (int r : R) sum += r;
  while (sum > m) {  // take from the most over-allocated swarm that can spare one
    int pick = -1;
    for (int k = 0; k < K; ++k)
      if (R[k] > 3 && (pick < 0 || R[k] - target[k] > R[pick] - target[pick])) pick = k;
    assert(pick >= 0);
    --R[pick];
    --sum;
  }
  while (sum < m) {  // give to the largest remainder
    int pick = 0;
    for (int k = 1; k < K; ++k)
      if (target[k] - R[k] > target[pick] - R[pick]) pick = k;
    ++R[pick];
    ++sum;
  }
  return R;
}

AssignmentChain solve_with_fallback(const AssignmentProblem& problem, const std::string& first,
                                    int leaf_swarms, Budget budget, Vec2 line_axis) {
  const std::vector<std::string> builtin{name_of(AssignmentSolverKind::milp),
                                         name_of(AssignmentSolverKind::exact),
                                         name_of(AssignmentSolverKind::hierarchical)};
  std::vector<std::string> chain;
  auto below = std::find(builtin.begin(), builtin.end(), first);
  if (below == builtin.end()) {
    chain.push_back(first);
    below = builtin.begin();
  }
  chain.insert(chain.end(), below, builtin.end());
  AssignmentChain out;
  for (const std::string& name : chain) {
    std::unique_ptr<AssignmentSolver> s = make_assignment_solver(name, leaf_swarms);
    if (!s) {
      out.failures.push_back({name, status_name(SolveStatus::error), "no solver of that name"});
      continue;
    }
    const AssignmentSolver::Outcome o = s->solve(problem, budget);
    if ((o.status == SolveStatus::optimal || o.status == SolveStatus::feasible) &&
        is_feasible(problem, o.result.swarm_of_defender)) {
      out.result = o.result;
      out.solver = name;
      out.status = status_name(o.status);
      return out;
    }
    out.failures.push_back({name, status_name(o.status),
                            o.message.empty() ? std::string("infeasible result") : o.message});
  }
  // Last resort: contiguous runs in the order the swarms appear along the line.
  const int K = static_cast<int>(problem.swarms.size());
  std::vector<int> by_angle(K);
  for (int k = 0; k < K; ++k) by_angle[k] = k;
  auto key = [&](int k) {
    const double d = dot(problem.swarms[k].center, line_axis);
    return std::isfinite(d) ? d : -std::numeric_limits<double>::infinity();
  };
  std::stable_sort(by_angle.begin(), by_angle.end(), [&](int a, int b) { return key(a) > key(b); });
  for (int k : by_angle)
    for (int r = 0; r < problem.swarms[k].size; ++r) out.result.swarm_of_defender.push_back(k);
  out.result.cost = assignment_cost(problem, out.result.swarm_of_defender);
  out.solver = "angle_order";
  out.status = "feasible";
  return out;
}

void DefenderTeam::merge_groups(const Observation& obs) {
  for (std::size_t gi = 0; gi < groups_.size();) {
    DefenderGroup& g = groups_[gi];
    if (!g.swarm || tracker_.merged_into(*g.swarm) == *g.swarm) {
      ++gi;
      continue;
    }
    const int into = tracker_.merged_into(*g.swarm);
    g.swarm = into;  // its swarm joined `into`
    auto owner = std::find_if(groups_.begin(), groups_.end(), [&](const DefenderGroup& o) {
      return o.id != g.id && o.swarm == into;
    });
    if (owner == groups_.end()) {  // nobody herds `into` yet: this group takes it on
      ++gi;
      continue;
    }
    // Both groups' defenders form one line for the merged swarm (merged swarms are never held in
    // a closed net, tracker_ freezes those).
    DefenderGroup& h = *owner;
    h.members.insert(h.members.end(), g.members.begin(), g.members.end());
    event(obs.t, GroupMergeEvent{h.id, g.id, into});
    const int keep_id = h.id;
    groups_.erase(groups_.begin() + static_cast<std::ptrdiff_t>(gi));
    for (DefenderGroup& k : groups_)
      if (k.id == keep_id) renet(k, *tracker_.find(into), obs, "merge");
    gi = 0;
  }
}

// A swarm held in another group's net (ours). The adaptive attackers'
// parts converge in front of P at the split gap R_gap (20 m, beyond the merge rule's overlap), and
// the net that closes round one of them often closes round both. The other group then goes on
// enclosing, re-gathering or herding a swarm that is already held: its slots lie on or inside the
// holding net, whose own slots, centred on the holder's swarm alone, are never all reached (the
// net is not achieved, C20 §III-3), and its net squeezes or drags the held attackers through the
// holder's strings. A swarm whose every attacker is inside a closed net's polygon is held by
// that net [C20 §III-3], so it joins that net's swarm (the tracker then freezes the union and
// the net's slots follow its centre and radius); the group that had it has nothing left to
// net: it is dissolved, its defenders free (those inside the net ride with it, trap_defenders).
// A swarm with a closed net of its own is left alone (nested nets hold their own swarms).
void DefenderTeam::take_held_swarms(const Observation& obs) {
  std::vector<Vec2> poly;
  for (bool again = true; again;) {
    again = false;
    for (const DefenderGroup& h : groups_) {
      if (!net_holds(h) || !h.swarm || !tracker_.find(h.swarm)) continue;
      net_polygon(h.members, obs.defenders, poly);
      for (const TrackedSwarm& s : tracker_.swarms()) {
        if (s.id == *h.swarm || s.members.empty()) continue;
        const auto owner = std::find_if(groups_.begin(), groups_.end(),
                                        [&](const DefenderGroup& o) { return o.swarm == s.id; });
        if (owner != groups_.end() && net_closed(*owner)) continue;
        const bool held = std::all_of(s.members.begin(), s.members.end(), [&](int i) {
          return inside_polygon(obs.attackers[static_cast<std::size_t>(i)].r, poly);
        });
        if (!held) continue;
        SwarmHeldEvent e{h.id, *h.swarm, s.id, std::nullopt, {}};
        if (owner != groups_.end()) {
          e.released = owner->id;
          e.freed = owner->members;
          free_.insert(free_.end(), owner->members.begin(), owner->members.end());
        }
        const int kept = *h.swarm, absorbed = s.id;
        // The erase moves h and the swarms are re-measured: neither is read after this.
        if (owner != groups_.end()) groups_.erase(owner);
        tracker_.absorb(kept, absorbed, obs);
        event(obs.t, std::move(e));
        again = true;
        break;
      }
      if (again) break;
    }
  }
}

void DefenderTeam::allocate(const Observation& obs) {
  if (!planned_) return;  // the first gathering plan takes every defender (act)
  merge_groups(obs);
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    DefenderGroup& g = groups_[gi];
    // In every phase (a group that gathers re-plans its line per swarm) until its net is closed.
    if (net_closed(g) || !g.swarm) continue;
    // The swarms that came out of this group's swarm, not through a swarm another group owns
    // (a part split off from another group's swarm is that group's, even when that swarm had
    // itself split from this group's), nor given up for lack of defenders.
    std::vector<int> owned_elsewhere;
    for (const DefenderGroup& o : groups_)
      if (o.id != g.id && o.swarm) owned_elsewhere.push_back(*o.swarm);
    std::vector<int> desc = tracker_.descendants(*g.swarm, owned_elsewhere);
    desc.erase(std::remove_if(desc.begin(), desc.end(),
                              [&](int id) {
                                return std::count(unassigned_.begin(), unassigned_.end(), id) +
                                           std::count(owned_elsewhere.begin(),
                                                      owned_elsewhere.end(), id) >
                                       0;
                              }),
               desc.end());
    if (desc.empty()) {
      // Nothing left to herd (every attacker of the swarm is out of play).
      event(obs.t, SwarmLostEvent{g.id, *g.swarm});
      g.swarm.reset();
      set_phase(g, Phase::done, obs.t);
      continue;
    }
    if (desc.size() == 1) {
      if (desc[0] != g.swarm) g.swarm = desc[0];  // the swarm's id moved to its only child
      continue;
    }
    split_group(gi, desc, obs);
  }
  // After the splits, so that a part outside the net goes to a group of its own first.
  take_held_swarms(obs);
  join_overlapping_nets(obs);
  trap_defenders(obs);
  for (DefenderGroup& g : groups_) check_stall(g, obs);
  allocate_interceptors(obs);
}

namespace {

/// The runs of a split group's line: one group per run of defenders assigned to one swarm, in
/// line order (ids, phases and centres still to be set).
std::vector<DefenderGroup> runs_of(const DefenderGroup& parent, const std::vector<int>& swarm_of,
                                   const std::vector<int>& swarm_ids) {
  const int m = static_cast<int>(parent.members.size());
  std::vector<DefenderGroup> made;
  int l = 0;
  while (l < m) {
    const int k = swarm_of[l];
    DefenderGroup g;
    g.swarm = swarm_ids[k];
    while (l < m && swarm_of[l] == k) g.members.push_back(parent.members[l++]);
    made.push_back(std::move(g));
  }
  return made;
}

/// The run that keeps the parent's group id: the one of the parent's swarm id, else the largest
/// (the first of the largest).
std::size_t kept_run(const std::vector<DefenderGroup>& made, const DefenderGroup& parent) {
  std::size_t keep = 0;
  bool found = false;
  for (std::size_t r = 0; r < made.size(); ++r)
    if (made[r].swarm == parent.swarm) {
      keep = r;
      found = true;
    }
  if (!found)
    for (std::size_t r = 1; r < made.size(); ++r)
      if (made[r].members.size() > made[keep].members.size()) keep = r;
  return keep;
}

/// A run's group as it starts (its id set): the kept run goes on in the parent's phase with its
/// timeline, a fresh one in `start`; its own formation centre at the midpoint of the run, moving
/// with it, and the parent's heading (the run's defenders are on the parent's line, so its slots
/// start where they are).
void start_run(DefenderGroup& g, const DefenderGroup& parent, bool kept, Phase start,
               const Observation& obs) {
  g.phase = kept ? parent.phase : start;
  g.timeline = kept ? parent.timeline : std::vector<PhaseStart>{{start, obs.t}};
  const Vec2 a = obs.defenders[g.members.front()].r, b = obs.defenders[g.members.back()].r;
  g.r_df = 0.5 * (a + b);
  Vec2 v;
  for (int j : g.members) v += obs.defenders[j].v;
  g.v_df = v / static_cast<double>(g.members.size());
  g.phi = parent.phase == Phase::enclosing ? parent.phi_e : parent.phi;
  g.phi_dot = 0.0;
}

}  // namespace

std::vector<int> DefenderTeam::takeable_swarms(const DefenderGroup& parent,
                                               std::vector<int> swarm_ids, double t) {
  const int m = static_cast<int>(parent.members.size());
  // Swarms by size (largest first, then id) so that, when the group is too small for all of them
  // (3 per swarm), the largest are kept.
  std::stable_sort(swarm_ids.begin(), swarm_ids.end(), [&](int a, int b) {
    return tracker_.find(a)->size() > tracker_.find(b)->size();
  });
  const int K_max = m / 3;
  if (static_cast<int>(swarm_ids.size()) > K_max) {
    for (std::size_t k = std::max(K_max, 1); k < swarm_ids.size(); ++k) {
      event(t, SwarmUnassignedEvent{swarm_ids[k], parent.id, "fewer than 3 defenders per swarm"});
      unassigned_.push_back(swarm_ids[k]);
    }
    swarm_ids.resize(std::max(K_max, 1));
  }
  std::sort(swarm_ids.begin(), swarm_ids.end());
  return swarm_ids;
}

AssignmentChain DefenderTeam::assign_split(const DefenderGroup& parent,
                                           const std::vector<int>& swarm_ids,
                                           const Observation& obs) {
  std::vector<int> sizes;
  sizes.reserve(swarm_ids.size());
  for (int id : swarm_ids) sizes.push_back(tracker_.find(id)->size());
  const std::vector<int> R = defenders_per_swarm(static_cast<int>(parent.members.size()), sizes);
  AssignmentProblem problem;
  for (int j : parent.members) problem.defenders.push_back(obs.defenders[j].r);
  for (std::size_t k = 0; k < swarm_ids.size(); ++k)
    problem.swarms.push_back({tracker_.find(swarm_ids[k])->center, R[k]});
  // The scenario's solver first, then the ones below it (solve_with_fallback).
  AssignmentChain chain =
      solve_with_fallback(problem, p_.h.assignment, p_.h.leaf_swarms,
                          Budget{p_.h.assignment_budget_s}, heading(parent.phi + pi / 2));
  for (const AssignmentChain::Failure& f : chain.failures)
    event(obs.t, SolverFallbackEvent{f.solver, f.status, f.why});
  return chain;
}

void DefenderTeam::split_group(std::size_t gi, const std::vector<int>& swarms,
                               const Observation& obs) {
  const DefenderGroup parent = groups_[gi];
  const std::vector<int> swarm_ids = takeable_swarms(parent, swarms, obs.t);
  if (swarm_ids.size() < 2) {
    groups_[gi].swarm = swarm_ids[0];
    return;
  }
  const AssignmentChain chain = assign_split(parent, swarm_ids, obs);
  const AssignmentResult& result = chain.result;

  // Runs → groups. The run of the swarm that kept the parent's swarm id keeps the group id.
  std::vector<DefenderGroup> made = runs_of(parent, result.swarm_of_defender, swarm_ids);
  const std::size_t keep = kept_run(made, parent);

  AssignmentEvent assigned{chain.solver, chain.status, result.cost, result.solve_ms, parent.id, {}};
  GroupSplitEvent divided{parent.id, {}};
  std::vector<DefenderGroup> fresh;
  // A group that gathers re-plans one line per swarm; otherwise each run seeks its swarm.
  const Phase start = parent.phase == Phase::gathering ? Phase::gathering : Phase::seeking;
  const int first_fresh = next_group_id_;
  for (std::size_t r = 0; r < made.size(); ++r) {
    DefenderGroup& g = made[r];
    g.id = r == keep ? parent.id : next_group_id_++;
    start_run(g, parent, r == keep, start, obs);
    assigned.groups.push_back({g.id, *g.swarm, g.members});
    divided.children.push_back({g.id, static_cast<int>(g.members.size())});
    if (r == keep) {
      set_phase(g, start, obs.t);
      groups_[gi] = g;
    } else {
      event(obs.t, PhaseEvent{g.id, parent.phase, start});
      fresh.push_back(g);
    }
  }
  for (DefenderGroup& g : fresh) groups_.push_back(std::move(g));
  event(obs.t, std::move(assigned));
  event(obs.t, std::move(divided));
  if (start != Phase::gathering) return;
  for (DefenderGroup& g : groups_)
    if (g.id == parent.id || g.id >= first_fresh) {
      const TrackedSwarm& s = *tracker_.find(g.swarm);
      regather(g, s, plan_line(g, s.center, s.radius, obs, false), obs, "split");
    }
}

}  // namespace stringnet
