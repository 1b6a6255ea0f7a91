#pragma once
// A feasibility label per scenario, computed before the run (docs/evaluation.md "Feasibility"):
// a necessary condition for the StringNet defenders to form their gathering line ahead of the
// attackers. Scenarios that fail it are lost before the herding starts, whatever the method.
#include "stringnet/model/scenario.hpp"

namespace stringnet {

struct Feasibility {
  bool feasible = true;
  double gamma = 0.0;  // γ*: distance of the gathering line from r_ac(0) the bisection picks [m]
  double t_gather_min = 0.0;  // the defenders' minimum time to their slots at γ* under full ū_d [s]
  double t_attackers = 0.0;  // earliest time an attacker can reach the line at γ* [s]
};

/// The label from the initial state (after the seed's position jitter): feasible when
/// t_gather_min ≤ t_attackers = (γ* − max_i ‖r_ai − r_ac‖)/v̄_a.
Feasibility feasibility(const Scenario& scenario);

}  // namespace stringnet
