// Seeking [T21 §III-B; C20 §III-2]: the line on a bounded virtual centre, turned towards the
// swarm, and the net radius the enclosing will use.
#include <algorithm>
#include <cmath>
#include "defender_common.hpp"
#include "stringnet/controllers/formations.hpp"

namespace stringnet {

double DefenderTeam::needed_net_radius(double rho_ac) const {
  // ρ_sn ≥ ρ_ac + b_d + margin [C20 §III-3: ρ̄_ac,k + b_d < ρ_sn,k] ...
  return rho_ac + p_.h.b_d + p_.h.net_margin;
}

double DefenderTeam::max_net_radius(int n) const {
  // ... with chords 2ρ_sn sin(π/n) below R̄_s (kept at the line spacing, line_spacing·R̄_s).
  return p_.spacing / (2.0 * std::sin(pi / n));
}

double DefenderTeam::net_radius(const DefenderGroup& g, double rho_ac, double t, bool log) {
  const int n = static_cast<int>(g.members.size());
  const double required = needed_net_radius(rho_ac);
  const double rho_max = n >= 2 ? max_net_radius(n) : required;
  if (required <= rho_max) return required;
  if (log) event(t, NetRadiusLimitedEvent{g.id, required, rho_max, rho_ac});
  return rho_max;
}

// Seeking [T21 §III-B; C20 §III-2]: the line on a virtual centre with bounded dynamics
// [T21 eq 13-14] and a bounded heading loop towards the swarm, tracked with T21 eq 17-18.
void DefenderTeam::control_seeking(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  const TrackedSwarm* s = tracker_.find(g.swarm);
  if (!s) {
    hold(g, obs, cmd);
    return;
  }
  const int n = static_cast<int>(g.members.size());
  const Vec2 d = s->center - g.r_df;
  const double dist = norm(d);
  const double theta = std::atan2(d.y, d.x);
  // Transition [T21 §III-B]: ‖r_df − r_ac‖ < E^s_trans and |φ − θ| < E^s_rot (both).
  const double rho_now = net_radius(g, s->radius, obs.t, false);
  const double e_trans = p_.h.seek_distance.value_or(2.0 * rho_now);
  if (dist < e_trans && std::abs(wrap_angle(g.phi - theta)) < p_.h.seek_heading) {
    g.rho_sn = net_radius(g, s->radius, obs.t, true);
    g.phi_e = g.phi;  // θ^{e*}_df,k = φ_k at the start of enclosing [C20 eq 3]
    g.enclose_stage = 1;
    g.closed = false;
    set_phase(g, Phase::enclosing, obs.t);
    control_enclosing(g, obs, cmd);
    return;
  }
  // Centre [T21 eq 14]: u_df = Ω_ū1(−k1(r_df − r_ac)) + Ω_ū2(C_D‖v_df‖v_df − k2(v_df − v_ac)).
  const Vec2 u_df =
      saturate(-p_.k1_df * (g.r_df - s->center), p_.u_df) +
      saturate(p_.drag * norm(g.v_df) * g.v_df - p_.k2_df * (g.v_df - s->velocity), p_.u_df);
  const Vec2 a_df = u_df - p_.drag * norm(g.v_df) * g.v_df;  // v̇_df: the slots' feed-forward
  // Heading: φ turns towards θ with bounded φ̇ and φ̈, sized so that the line's end slots stay
  // within the rotation budget: R_max(φ̈_max + φ̇_max²) ≤ u_rot and v̄_df + R_max φ̇_max ≤ η̄.
  const double R_max = std::max(0.5 * (n - 1) * p_.spacing, 1.0);
  const double eta_cap = p_.h.slot_speed_share * p_.v_d;
  const double phi_ddot_max = kRotationSplit * p_.u_rot / R_max;
  const double phi_dot_max =
      std::max(kMinHeadingRate,
               std::min(std::sqrt(kRotationSplit * p_.u_rot / R_max), (eta_cap - p_.v_df) / R_max));
  const double theta_dot = dist > 1e-6 ? cross(d, s->velocity - g.v_df) / (dist * dist) : 0.0;
  const double e = wrap_angle(g.phi - theta);
  const double w = p_.h.heading_omega;
  // A PD on the heading error with a braking-curve shaping of the rate reference, so that the
  // bounded angular acceleration does not overshoot: φ̇_ref = θ̇ − sign(e)·min(ω|e|, sqrt(φ̈_max|e|)).
  const double rate = std::min(w * std::abs(e), std::sqrt(phi_ddot_max * std::abs(e)));
  const double phi_dot_ref =
      std::clamp(theta_dot - std::copysign(rate, e), -phi_dot_max, phi_dot_max);
  const double phi_ddot =
      std::clamp(kHeadingInnerLoop * w * (phi_dot_ref - g.phi_dot), -phi_ddot_max, phi_ddot_max);

  FormationFrame f{g.r_df, g.v_df, a_df, g.phi, g.phi_dot, phi_ddot};
  const TrackingGains k = gains(std::min(p_.v_df + R_max * phi_dot_max, eta_cap), p_.u_track_seek);
  for (int l = 0; l < n; ++l) {
    const int j = g.members[l];
    const Slot slot = line_slot(f, n, l, p_.spacing);  // ξ_l = r_df + R_l ô(φ + π/2) [C20]
    cmd.u_defenders[j] = slot_tracking(obs.defenders[j].r, obs.defenders[j].v, slot,
                                       collision_term(g, j, obs, s), k, p_.drag, p_.u_d);
  }
  for (int l = 0; l + 1 < n; ++l) request_attach(obs, cmd, g.members[l], g.members[l + 1]);
  integrate_centre(g, u_df);
  g.phi_dot = std::clamp(g.phi_dot + phi_ddot * p_.dt, -phi_dot_max, phi_dot_max);
  g.phi = wrap_angle(g.phi + g.phi_dot * p_.dt);
}

}  // namespace stringnet
