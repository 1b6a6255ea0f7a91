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

namespace {

/// The station-keeping PD law u = −k_p (r − r_station) − k_d v (plus drag compensation): a
/// critically damped loop (k_d = 2√k_p) of natural frequency √k_p = 1 rad/s [1/s², 1/s].
constexpr double kHoldStiffness = 1.0;
constexpr double kHoldDamping = 2.0;

}  // namespace

HoldDefenders::HoldDefenders(const Scenario& s)
    : station_(s.defenders.positions), u_max_(s.defenders.u_max), drag_(s.drag) {}

void HoldDefenders::act(const Observation& obs, Commands& cmd) {
  for (std::size_t j = 0; j < obs.defenders.size(); ++j) {
    const AgentState& d = obs.defenders[j];
    const Vec2 u =
        -kHoldStiffness * (d.r - station_[j]) - kHoldDamping * d.v + drag_ * norm(d.v) * d.v;
    cmd.u_defenders[j] = saturate(u, u_max_);
  }
}

std::unique_ptr<Controller> HoldDefenders::clone() const {
  return std::make_unique<HoldDefenders>(*this);
}

}  // namespace stringnet
