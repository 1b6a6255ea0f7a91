#include "stringnet/sandbox/feasibility.hpp"

#include <algorithm>

#include "stringnet/controllers/gathering.hpp"
#include "stringnet/controllers/min_time.hpp"
#include "stringnet/sandbox/simulation.hpp"

namespace stringnet {

Feasibility feasibility(const Scenario& scenario) {
  // The initial observation, with the jittered positions the run starts from.
  const Simulation sim(scenario);
  const Observation& obs = sim.observation();
  Vec2 acom;
  for (const AgentState& a : obs.attackers) acom += a.r;
  acom = acom / static_cast<double>(std::max<std::size_t>(1, obs.attackers.size()));
  double spread = 0.0;
  for (const AgentState& a : obs.attackers) spread = std::max(spread, distance(a.r, acom));

  // γ* as the defender team plans it (DefenderTeam::start_gathering, T21 Alg. 1).
  const HerdingParams& h = scenario.herding;
  GatheringParams gp;
  gp.spacing = h.line_spacing * scenario.strings.max_length;
  gp.u_max = h.gather_u_share * scenario.defenders.u_max;
  gp.drag = scenario.drag;
  gp.attacker_speed = terminal_speed(scenario.attackers.u_max, scenario.drag);
  gp.margin = h.gather_margin;
  gp.protected_radius = scenario.protected_area.radius;
  const Vec2 P = scenario.protected_area.center;
  const GatheringPlan plan = plan_gathering(obs.defenders, acom, P, gp);

  // The same line under the full bound ū_d: no defender can reach its slot sooner.
  gp.u_max = scenario.defenders.u_max;
  const GatheringPlan fastest = gathering_at(plan.gamma, obs.defenders, acom, P, gp);

  Feasibility f;
  f.gamma = plan.gamma;
  f.t_gather_min = fastest.t_gather;
  f.t_attackers = std::max(0.0, plan.gamma - spread) / gp.attacker_speed;
  f.feasible = f.t_gather_min <= f.t_attackers;
  return f;
}

}  // namespace stringnet
