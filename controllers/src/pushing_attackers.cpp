#include "stringnet/controllers/pushing_attackers.hpp"

#include <limits>

#include "stringnet/controllers/potentials.hpp"
#include "stringnet/model/terminal_speed.hpp"

namespace stringnet {

PushingAttackers::PushingAttackers(const Scenario& s)
    : goal_(s.protected_area.center),
      u_max_(s.attackers.u_max),
      drag_(s.drag),
      v_bar_(terminal_speed(s.attackers.u_max, s.drag)) {}

void PushingAttackers::act(const Observation& obs, Commands& cmd) {
  for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
    const AgentState& a = obs.attackers[i];
    if (!obs.attacker_active.empty() && !obs.attacker_active[i]) {
      cmd.u_attackers[i] = {};
      continue;
    }
    // The closest point over the strings' chords (a rope's chord stands for its links).
    Vec2 target = goal_;
    double best = std::numeric_limits<double>::infinity();
    for (const StringLink& l : obs.strings) {
      const Vec2 q = closest_point_on_segment(a.r, obs.defenders[l.a].r, obs.defenders[l.b].r);
      if (const double d2 = norm2(q - a.r); d2 < best) {
        best = d2;
        target = q;
      }
    }
    cmd.u_attackers[i] = cruise_control(v_bar_ * unit(target - a.r), a.v, drag_, u_max_);
  }
}

std::unique_ptr<Controller> PushingAttackers::clone() const {
  return std::make_unique<PushingAttackers>(*this);
}

}  // namespace stringnet
