// Gathering [T21 §III-A, Alg. 1; C20 §III-1]: the line formation planned across the attackers'
// path, reached by bang-bang moves, its strings attached on arrival.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>
#include "defender_common.hpp"
#include "stringnet/controllers/interception.hpp"
#include "stringnet/controllers/min_time.hpp"

namespace stringnet {

GatheringParams DefenderTeam::gathering_params() const {
  GatheringParams gp;
  gp.spacing = p_.spacing;
  gp.u_max = p_.u_gather;
  gp.drag = p_.drag;
  gp.attacker_speed = p_.v_a;
  gp.margin = p_.h.gather_margin;
  gp.protected_radius = p_.protected_area.radius;
  return gp;
}

void DefenderTeam::start_gathering(const Observation& obs) {
  Vec2 acom;
  int n = 0;
  for (std::size_t i = 0; i < obs.attackers.size(); ++i)
    if (obs.attacker_active.empty() || obs.attacker_active[i]) {
      acom += obs.attackers[i].r;
      ++n;
    }
  if (n > 0) acom = acom / static_cast<double>(n);  // r_ac(0) [T21 Alg. 1 step 1]
  double rho_ac = 0.0;
  for (std::size_t i = 0; i < obs.attackers.size(); ++i)
    if (obs.attacker_active.empty() || obs.attacker_active[i])
      rho_ac = std::max(rho_ac, distance(obs.attackers[i].r, acom));
  planned_ = true;

  DefenderGroup& g = groups_.front();
  g.members.assign(p_.num_defenders, -1);
  std::iota(g.members.begin(), g.members.end(), 0);
  plan_ = plan_line(g, acom, rho_ac, obs, true);
  // A large team (its line of all could not be formed in time): the C20 radius bound grows with
  // N_d, so the swarms are identified once whatever their radius (docs/method.md "Large teams").
  large_team_ = static_cast<int>(g.members.size()) < p_.num_defenders;
  if (large_team_) tracker_.request_identification();
  take_gathering_plan(g, plan_, obs.t);
  event(obs.t, PhaseEvent{g.id, std::nullopt, Phase::gathering});
  g.timeline.front().t = obs.t;
  event(obs.t, GatheringPlanEvent{plan_.center, plan_.phi, plan_.gamma, plan_.path_length,
                                  plan_.t_gather, plan_.lead, plan_.feasible, plan_.iterations,
                                  plan_.assignment.exact, g.members, plan_.slots});
}

GatheringPlan DefenderTeam::plan_line(DefenderGroup& g, Vec2 from, double rho_ac,
                                      const Observation& obs, bool reserve) {
  const GatheringParams gp = gathering_params();
  std::vector<AgentState> team;
  for (int j : g.members) team.push_back(obs.defenders[j]);
  GatheringPlan plan = plan_gathering(team, from, p_.protected_area.center, gp);
  const double rho_sn = rho_ac + p_.h.b_d + p_.h.net_margin;
  const int n_net = defenders_for_net(rho_sn, p_.spacing);
  const int n_fit = net_capacity(rho_sn, avoid_bands().own.R_hi);
  // Large teams' re-plans (ours): once the first line was a part of the team,
  // a re-planned line (split, merge, stall) holds at most kLineNets nets' worth of its swarm
  // too. C20's one defender per attacker puts 50 defenders round a part of radius 20 m: their
  // circle's chords (6 m) are within the defenders' avoidance distance and the 1.9 km line
  // folds into loops of taut strings on the way in, so that net never closes.
  const int size = static_cast<int>(team.size());
  const bool over = large_team_ && size > kLineNets * n_net;
  // Crowded first lines (ours): a team whose net of all would put neighbouring slots inside
  // the defenders' own avoidance band (more than n_fit round ρ_sn) is a large team too, even
  // when its line of all can be formed in time: that net does not close either.
  const bool crowded = reserve && size > n_fit;
  if (!over && !crowded && (plan.feasible || !reserve)) return plan;
  // Large teams (ours): the line of all the group's defenders cannot be formed
  // before the swarm arrives (or its net would be crowded), so the largest team whose line
  // can be gathers, at least the net the swarm needs (chords at most the line spacing around
  // ρ_ac + b_d + margin, C20 §III-3) and at most kLineNets such nets (and n_fit); the others
  // join the reserve (free_: they brake and intercept strays).
  const std::vector<int> chosen = gathering_members(team, from, p_.protected_area.center, gp, n_net,
                                                    std::min(kLineNets * n_net, n_fit));
  if (chosen.size() == team.size()) return plan;
  std::vector<int> members;
  std::vector<AgentState> states;
  for (int k : chosen) {
    members.push_back(g.members[k]);
    states.push_back(team[k]);
  }
  for (std::size_t k = 0, c = 0; k < team.size(); ++k) {
    if (c < chosen.size() && chosen[c] == static_cast<int>(k))
      ++c;
    else
      free_.push_back(g.members[k]);
  }
  std::sort(free_.begin(), free_.end());
  g.members = members;
  event(obs.t, ReserveEvent{g.id, *g.swarm, static_cast<int>(team.size()),
                            static_cast<int>(members.size()), plan.lead});
  return plan_gathering(states, from, p_.protected_area.center, gp);
}

void DefenderTeam::take_gathering_plan(DefenderGroup& g, const GatheringPlan& plan, double t) {
  const std::vector<int> by_index = g.members;  // plan index k is defender by_index[k]
  for (std::size_t k = 0; k < by_index.size(); ++k)
    g.members[plan.assignment.slot_of_defender[k]] = by_index[k];
  g.gather_slots = plan.slots;
  g.gather_handoff.assign(g.members.size(), false);
  // Seeking starts from the gathering formation at rest [T21 Alg. 2 step 2].
  g.r_df = plan.center;
  g.v_df = {};
  g.phi = plan.phi;
  g.phi_dot = 0.0;
  g.gather_start = t;
  // Past this time the attackers are at the line: gathering stops waiting for stragglers.
  g.gather_deadline = t + plan.t_gather + p_.h.gather_margin;
}

// Re-planned gathering (ours): the group's own line across its swarm's
// path to P, planned as the first one [T21 Alg. 1] from the swarm's centre and the group's
// defenders, one formation per swarm as in the multi-cluster gathering [T23 Alg. 1, eq 8-9]
// (which assigns all defenders in one MILP; here each C2GAP run plans its own line).
// Re-planned lines keep their group whole (plan_line without the reserve): on small teams a
// re-plan near P is often short of ΔT and still best formed by all (adaptive_attach_20v20 was
// breached with a reserve there).
void DefenderTeam::regather(DefenderGroup& g, const TrackedSwarm& s, const GatheringPlan& plan,
                            const Observation& obs, const char* reason) {
  take_gathering_plan(g, plan, obs.t);
  // The defenders cross to new slots near the swarm: strung, they would sweep attackers and
  // yank each other, so the strings are cut and attach again at the new slots as on the first
  // line; and they keep out of the swarm's connectivity circle on the way.
  g.regathered = true;
  g.restring = true;
  set_phase(g, Phase::gathering, obs.t);
  event(obs.t, GatheringReplannedEvent{g.id, s.id, reason, plan.center, plan.phi, plan.t_gather,
                                       plan.lead, plan.feasible, g.members});
}

// Gathering [T21 §III-A; C20 §III-1]: each defender runs the straight-line bang-bang towards its
// slot (accelerate at ū_g until the braking distance ln(1 + C_D v²/ū_g)/(2C_D) reaches the
// remaining distance, then brake), with the rest of ū_d killing the sideways velocity; near the
// slot it hands over to the tracking law of T21 eq 17-18 on the static slot.
void DefenderTeam::control_gathering(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  const int n = static_cast<int>(g.members.size());
  const double tol = p_.h.gather_tolerance;
  bool all_in = true;
  for (int l = 0; l < n; ++l)
    all_in = all_in && distance(obs.defenders[g.members[l]].r, g.gather_slots[l]) <= tol;
  bool all_strings = true;
  for (int l = 0; l + 1 < n; ++l)
    all_strings = all_strings && has_string(obs, g.members[l], g.members[l + 1]);
  const bool timeout = obs.t >= g.gather_deadline;
  if ((all_in && all_strings) || timeout) {
    if (timeout && !(all_in && all_strings))
      event(obs.t, GatheringTimeoutEvent{g.id, all_in, all_strings});
    set_phase(g, Phase::seeking, obs.t);
    control_seeking(g, obs, cmd);
    return;
  }
  const double u_lat_max = std::sqrt(std::max(0.0, p_.u_d * p_.u_d - p_.u_gather * p_.u_gather));
  const TrackingGains k = gains(0.0, p_.u_d);
  for (int l = 0; l < n; ++l) {
    const int j = g.members[l];
    const AgentState& s = obs.defenders[j];
    const Vec2 goal = g.gather_slots[l];
    const Vec2 d = goal - s.r;
    const double L = norm(d);
    // Hand over once the remaining distance is about what one tick covers; re-arm the bang-bang
    // if the defender is pushed far away again.
    const double handoff = std::max(kHandoffMin, kHandoffTicks * norm(s.v) * p_.dt);
    if (!g.gather_handoff[l] && L < handoff) g.gather_handoff[l] = true;
    if (g.gather_handoff[l] && L > kRearmFactor * handoff + kRearmSlack)
      g.gather_handoff[l] = false;
    const Vec2 u_col = collision_term(g, j, obs, g.regathered ? tracker_.find(g.swarm) : nullptr);
    Vec2 u;
    if (g.gather_handoff[l]) {
      u = slot_tracking(s.r, s.v, Slot{goal, {}, {}}, u_col, k, p_.drag, p_.u_d);
    } else {
      const Vec2 e = d / L;
      const double v_along = dot(s.v, e);
      const Vec2 v_lat = s.v - v_along * e;
      const double a = bang_bang_accel(L, v_along, p_.u_gather, p_.drag);
      // Avoidance first, the bang-bang and the sideways correction in what is left.
      const Vec2 col = saturate(u_col, p_.u_d);
      u = col + saturate(a * e + saturate(-kBrakeGain * v_lat, u_lat_max), p_.u_d - norm(col));
    }
    cmd.u_defenders[j] = u;
  }
  // Strings attach between line neighbours once both are near their slots (Open-StringNet).
  const double near = std::max(kNearTolerances * tol, kNearSpacing * p_.spacing);
  for (int l = 0; l + 1 < n && !g.restring; ++l) {
    const int a = g.members[l], b = g.members[l + 1];
    if (distance(obs.defenders[a].r, g.gather_slots[l]) <= near &&
        distance(obs.defenders[b].r, g.gather_slots[l + 1]) <= near)
      request_attach(obs, cmd, a, b);
  }
}

}  // namespace stringnet
