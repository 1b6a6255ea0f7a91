// Herding [T21 §III-D, eq 23-25; C20 §III-4]: the closed net on a virtual centre driven to the
// closest safe area, avoiding P and the other groups; done once the swarm is inside.
#include <algorithm>
#include <cmath>
#include "defender_common.hpp"
#include "stringnet/controllers/formations.hpp"
#include "stringnet/controllers/potentials.hpp"

namespace stringnet {

double DefenderTeam::footprint(const DefenderGroup& g) const {
  switch (g.phase) {
    case Phase::gathering: return 0.0;
    case Phase::seeking: return 0.5 * (static_cast<double>(g.members.size()) - 1.0) * p_.spacing;
    default: return g.rho_sn;
  }
}

Vec2 DefenderTeam::centre_avoidance(const DefenderGroup& g, Vec2 goal) const {
  // δ-agent avoidance of the herding centre [T21 eq 23]: the projection of r_df on the disc of P
  // (and on the footprints of the other groups) inflated by ρ_sn. A tangential part turns the
  // centre round the disc towards its goal (the radial term alone can stall it in front of P).
  AvoidanceBand band;
  band.R_contact = 0.0;
  band.R_hi = std::max(2.0 * p_.h.group_avoid_distance, g.rho_sn);
  band.R_lo = 0.25 * band.R_hi;
  band.gains = {0.5, p_.u_h, 2.0};
  auto disc = [&](Vec2 c, double radius, Vec2 v_other) {
    const Vec2 dv = g.r_df - c;
    const double dn = norm(dv);
    const Vec2 n = dn > 1e-9 ? dv / dn : Vec2{1.0, 0.0};
    const double R = dn - radius - g.rho_sn;
    if (R >= band.R_hi) return Vec2{};
    const Vec2 rel = std::max(R, 1e-3) * n;
    Vec2 t = perp(n);
    if (dot(t, goal - g.r_df) < 0) t = -t;
    return avoidance_term(rel, g.v_df - v_other, band) +
           blend(R, band.R_lo, band.R_hi) * p_.u_h * t;
  };
  Vec2 u = disc(p_.protected_area.center, p_.protected_area.radius, {});
  for (const DefenderGroup& o : groups_) {
    if (o.id == g.id || o.phase == Phase::gathering) continue;
    u += disc(o.r_df, footprint(o), o.v_df);
  }
  return u;
}

// Herding [T21 §III-D, eq 23-25; C20 §III-4]: the closed circle ξ = r_df + ρ_sn ô(φ + π(2l−1)/n)
// on a virtual centre driven to the closest safe area, tracked with T21 eq 17-18 (s → h).
void DefenderTeam::control_herding(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  const int n = static_cast<int>(g.members.size());
  if (!g.safe_area || n == 0) {
    hold(g, obs, cmd);
    return;
  }
  const DiscArea& S = p_.safe_areas[static_cast<std::size_t>(*g.safe_area)];
  if (g.phase == Phase::herding) {
    const TrackedSwarm* s = tracker_.find(g.swarm);
    bool all_safe = true;
    if (s)
      for (int i : s->members) all_safe = all_safe && S.contains(obs.attackers[i].r);
    if (all_safe) {
      // Done: the net holds where it is, moved in just enough for the whole net (ρ_sn + b_d)
      // to lie inside the safe area, leaving the rest of it to other groups.
      g.hold_point =
          S.center + saturate(g.r_df - S.center, std::max(0.0, S.radius - g.rho_sn - p_.h.b_d));
      set_phase(g, Phase::done, obs.t);
    }
  }
  const Vec2 goal = g.phase == Phase::done ? g.hold_point : S.center;
  // u_df = Ω_ū^h1(−k1(r_df − r_sa) + avoidance) [T21 eq 23], plus damping once in the linear
  // zone of the attraction [code: within 3ρ_sn], the bound ramped up over herd_ramp [code].
  // The avoidance has priority over the attraction (T21 eq 23 saturates their sum, where the
  // attraction, k1‖r_df − r_s‖ ≫ ū^h1_df far from S, swamps it and the net is dragged across P).
  const Vec2 e = g.r_df - goal;
  Vec2 attraction = -p_.h.herd_k1 * e;
  if (norm(e) * p_.h.herd_k1 < p_.u_h) attraction -= p_.h.herd_k2 * g.v_df;
  const double ramp =
      p_.h.herd_ramp > 0 ? std::min(1.0, (obs.t - g.herd_start) / p_.h.herd_ramp) : 1.0;
  const double bound = ramp * p_.u_h;
  const Vec2 col = saturate(centre_avoidance(g, goal), bound);
  const Vec2 u_df = col + saturate(attraction, bound - norm(col));
  const Vec2 a_df = u_df - p_.drag * norm(g.v_df) * g.v_df;
  FormationFrame f{g.r_df, g.v_df, a_df, g.phi, 0.0, 0.0};
  // The feed-forward η̇ + C_D‖η‖η is exactly u_df here (η = v_df), at most ū^h1_df: the rest of
  // ū_d is the tracking budget.
  const TrackingGains k = gains(
      std::min(terminal_speed(p_.u_h, p_.drag), p_.h.slot_speed_share * p_.v_d), p_.u_d - p_.u_h);
  for (int l = 0; l < n; ++l) {
    const int j = g.members[l];
    const Slot slot = circle_slot(f, n, l, g.rho_sn);
    cmd.u_defenders[j] = slot_tracking(obs.defenders[j].r, obs.defenders[j].v, slot,
                                       collision_term(g, j, obs, nullptr), k, p_.drag, p_.u_d);
  }
  for (int l = 0; l + 1 < n; ++l) request_attach(obs, cmd, g.members[l], g.members[l + 1]);
  if (n >= 3) request_attach(obs, cmd, g.members.front(), g.members.back());
  integrate_centre(g, u_df);
}

}  // namespace stringnet
