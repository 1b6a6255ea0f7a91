// Enclosing [C20 §III-3]: the Open-StringNet semicircle, then the Closed-StringNet circle around
// the swarm.
#include <cmath>
#include <limits>
#include "defender_common.hpp"
#include "stringnet/controllers/formations.hpp"

namespace stringnet {

// Enclosing [C20 §III-3]: stage 1 the semicircle ξ = r̂_ac + ρ_sn ô(φ_e + π/2 + π(l−1)/(n−1)),
// stage 2 the circle ξ = r̂_ac + ρ_sn ô(φ_e + π(2l−1)/n), both moving with the swarm (η = v_ac);
// tracked with T21 eq 17-18 (C20 keeps the finite-time law here).
// Enclosure re-plan (ours): while the net is open, ρ_sn follows the swarm's
// current radius. C20 fixes ρ_sn at the start of enclosing; the semicircle then pushes the swarm,
// attackers slip round its ends and the measured radius grows past ρ_sn: the slots lie inside the
// swarm's connectivity circle (which the defenders avoid), the net never closes, or closes with
// attackers outside. The net is re-planned when the swarm needs b_d more than it has (the margin
// net_margin is then down to net_margin − b_d); it only grows (a shrinking net would squeeze the
// swarm). One `net_replanned` event per re-plan.
void DefenderTeam::regrow_net(DefenderGroup& g, const TrackedSwarm& s, double t) {
  const double needed = net_radius(g, s.radius, t, false);
  if (needed <= g.rho_sn + p_.h.b_d) return;
  event(t, NetReplannedEvent{g.id, s.id, g.enclose_stage, s.radius, g.rho_sn, needed});
  g.rho_sn = needed;
}

namespace {

// The slots' frame: centred on the swarm and moving with it (η = v_ac), opening at φ_e [C20
// §III-3].
FormationFrame enclosing_frame(const DefenderGroup& g, const TrackedSwarm& s) {
  FormationFrame f;
  f.r = s.center;
  f.v = s.velocity;
  f.phi = g.phi_e;
  return f;
}

FormationShape enclosing_shape(const DefenderGroup& g) {
  return g.enclose_stage == 1 ? FormationShape::semicircle : FormationShape::circle;
}

// ‖r_j − ξ_l‖: member l's distance to its slot of the current stage.
double slot_error(const DefenderGroup& g, const Observation& obs, const FormationFrame& f, int l) {
  const int n = static_cast<int>(g.members.size());
  return distance(obs.defenders[g.members[l]].r,
                  formation_slot(enclosing_shape(g), f, n, l, g.rho_sn).r);
}

// ς(k) [C20 §III-4]: the safe area closest to the swarm's centre.
int closest_safe_area(const std::vector<DiscArea>& areas, Vec2 r) {
  int best_m = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < areas.size(); ++m) {
    const double dm = distance(r, areas[m].center);
    if (dm < best) {
      best = dm;
      best_m = static_cast<int>(m);
    }
  }
  return best_m;
}

}  // namespace

void DefenderTeam::control_enclosing(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  const TrackedSwarm* s = tracker_.find(g.swarm);
  if (!s) {
    hold(g, obs, cmd);
    return;
  }
  regrow_net(g, *s, obs.t);
  const FormationFrame f = enclosing_frame(g, *s);
  advance_enclose_stage(g, obs, f);
  if (g.enclose_stage == 2 && close_net(g, obs, cmd, f)) {
    start_herding(g, *s, obs.t);
    control_herding(g, obs, cmd);
    return;
  }
  track_enclosing_slots(g, *s, obs, cmd, f);
}

void DefenderTeam::advance_enclose_stage(DefenderGroup& g, const Observation& obs,
                                         const FormationFrame& f) {
  const int n = static_cast<int>(g.members.size());
  if (g.enclose_stage != 1 || n < 3) return;
  if (slot_error(g, obs, f, 0) < p_.h.b_d && slot_error(g, obs, f, n - 1) < p_.h.b_d) {
    g.enclose_stage = 2;  // both ends within b_d of their stage-1 slots [C20 §III-3]
    g.progress_best.reset();
    event(obs.t, EnclosingStageEvent{g.id, 2});
  }
}

bool DefenderTeam::close_net(DefenderGroup& g, const Observation& obs, Commands& cmd,
                             const FormationFrame& f) {
  const int n = static_cast<int>(g.members.size());
  const int first = g.members.front(), last = g.members.back();
  if (slot_error(g, obs, f, 0) <= p_.h.b_d && slot_error(g, obs, f, n - 1) <= p_.h.b_d) {
    request_attach(obs, cmd, first, last);
  }
  g.closed = has_string(obs, first, last);
  bool all_in = g.closed;
  for (int l = 0; l < n && all_in; ++l) all_in = slot_error(g, obs, f, l) <= p_.h.b_d;
  return all_in;  // StringNet achieved [C20 §III-3]
}

void DefenderTeam::start_herding(DefenderGroup& g, const TrackedSwarm& s, double t) {
  // Herd from the swarm's centre [T21 §III-D] to the closest safe area [C20 §III-4].
  g.r_df = s.center;
  g.v_df = s.velocity;
  g.phi = g.phi_e;
  g.phi_dot = 0.0;
  g.herd_start = t;
  g.safe_area = closest_safe_area(p_.safe_areas, g.r_df);
  set_phase(g, Phase::herding, t);
}

void DefenderTeam::track_enclosing_slots(DefenderGroup& g, const TrackedSwarm& s,
                                         const Observation& obs, Commands& cmd,
                                         const FormationFrame& f) {
  const int n = static_cast<int>(g.members.size());
  g.r_df = s.center;
  g.v_df = s.velocity;
  // η̇ = 0 (the swarm's acceleration is unknown, a bounded disturbance): the whole ū_d is left
  // for the two channels.
  const TrackingGains k = gains(std::min(p_.v_a, p_.h.slot_speed_share * p_.v_d), p_.u_d);
  for (int l = 0; l < n; ++l) {
    const int j = g.members[l];
    const Slot slot = formation_slot(enclosing_shape(g), f, n, l, g.rho_sn);
    cmd.u_defenders[j] = slot_tracking(obs.defenders[j].r, obs.defenders[j].v, slot,
                                       collision_term(g, j, obs, &s), k, p_.drag, p_.u_d);
  }
  for (int l = 0; l + 1 < n; ++l) request_attach(obs, cmd, g.members[l], g.members[l + 1]);
}

}  // namespace stringnet
