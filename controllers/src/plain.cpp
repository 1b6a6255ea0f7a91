#include "stringnet/controllers/plain.hpp"

#include <cmath>

#include "stringnet/controllers/potentials.hpp"
#include "stringnet/model/terminal_speed.hpp"

namespace stringnet {

PlainAttackers::PlainAttackers(const Scenario& s)
    : goal_(s.protected_area.center),
      u_max_(s.attackers.u_max),
      drag_(s.drag),
      v_bar_(terminal_speed(s.attackers.u_max, s.drag)) {}

void PlainAttackers::act(const Observation& obs, Commands& cmd) {
  for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
    const AgentState& a = obs.attackers[i];
    if (!obs.attacker_active.empty() && !obs.attacker_active[i]) {
      cmd.u_attackers[i] = {};
      continue;
    }
    cmd.u_attackers[i] = cruise_control(v_bar_ * unit(goal_ - a.r), a.v, drag_, u_max_);
  }
}

std::unique_ptr<Controller> PlainAttackers::clone() const {
  return std::make_unique<PlainAttackers>(*this);
}

HoldDefenders::HoldDefenders(const Scenario& s)
    : station_(s.defenders.positions), u_max_(s.defenders.u_max), drag_(s.drag) {}

void HoldDefenders::act(const Observation& obs, Commands& cmd) {
  for (std::size_t j = 0; j < obs.defenders.size(); ++j) {
    const AgentState& d = obs.defenders[j];
    const Vec2 u = -1.0 * (d.r - station_[j]) - 2.0 * d.v + drag_ * norm(d.v) * d.v;
    cmd.u_defenders[j] = saturate(u, u_max_);
  }
}

std::unique_ptr<Controller> HoldDefenders::clone() const {
  return std::make_unique<HoldDefenders>(*this);
}

}  // namespace stringnet
