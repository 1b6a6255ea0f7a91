// Merged swarms near P (ours): a group that needs a new net for its
// swarm (two groups merged, or it stalled) gathers a new line only when that line can be formed
// before the swarm arrives; otherwise it encloses the swarm from where its defenders are.
// docs/method.md "Merged swarms near P" gives the rule, why, and its measured effect.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include "defender_common.hpp"

namespace stringnet {

void DefenderTeam::renet(DefenderGroup& g, const TrackedSwarm& s, const Observation& obs,
                         const char* reason) {
  const GatheringPlan plan = plan_line(g, s.center, s.radius, obs, false);
  // T_lead < ΔT even at the point nearest P [T21 Alg. 1]: the swarm reaches the line before it
  // is formed (and senses it forming, docs/method.md "Adaptive attackers").
  if (plan.feasible)
    regather(g, s, plan, obs, reason);
  else
    enclose_in_place(g, s, obs, reason, plan.lead);
}

void DefenderTeam::enclose_in_place(DefenderGroup& g, const TrackedSwarm& s, const Observation& obs,
                                    const char* reason, std::optional<double> lead) {
  // θ^e: the bearing of the swarm's centre from P's, so the semicircle's middle slot, at
  // θ^e + π [C20 §III-3], lies between the swarm and P and its open side faces away from P.
  const Vec2 away = s.center - p_.protected_area.center;
  g.phi_e = std::atan2(away.y, away.x);
  // Slot l of the semicircle is at the bearing θ^e + π/2 + π l/(n − 1) round the swarm: the
  // members in the order of their own bearings from θ^e (in [0, 2π), ties by id) take the slots
  // on their side, so their paths do not cross each other round the swarm.
  std::vector<std::pair<double, int>> by_bearing;
  by_bearing.reserve(g.members.size());
  for (int j : g.members) {
    const Vec2 d = obs.defenders[j].r - s.center;
    double a = wrap_angle(std::atan2(d.y, d.x) - g.phi_e);
    if (a < 0.0) a += 2.0 * pi;
    by_bearing.emplace_back(a, j);
  }
  std::sort(by_bearing.begin(), by_bearing.end());
  for (std::size_t l = 0; l < by_bearing.size(); ++l) g.members[l] = by_bearing[l].second;
  // Enclosing as from seeking [C20 §III-3]: ρ_sn for the swarm's current radius, stage 1; the
  // strings between members that are no longer line neighbours are cut (DefenderTeam::act).
  g.rho_sn = net_radius(g, s.radius, obs.t, true);
  g.phi = g.phi_e;
  g.phi_dot = 0.0;
  g.enclose_stage = 1;
  g.closed = false;
  g.regathered = false;
  set_phase(g, Phase::enclosing, obs.t);
  g.progress_best.reset();  // also when it was enclosing already (a stall)
  event(obs.t, EncloseInPlaceEvent{g.id, s.id, reason, lead, g.rho_sn, g.members});
}

}  // namespace stringnet
