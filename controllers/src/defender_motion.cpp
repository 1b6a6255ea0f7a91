// What the defenders' phases share: the tracking gains of T21 eq 17-18, string requests under the
// attach rule, collision avoidance, braking, and the virtual centre's dynamics [T21 eq 13].
#include <algorithm>
#include <cmath>
#include "defender_common.hpp"
#include "stringnet/controllers/potentials.hpp"
#include "stringnet/model/attach_rule.hpp"

namespace stringnet {

TrackingGains DefenderTeam::gains(double eta_bar, double u_track) const {
  TrackingGains k;
  k.alpha2 = p_.h.alpha2;
  k.k0 = p_.h.k0
             ? *p_.h.k0
             : tracking_gain(p_.drag, p_.v_d, std::min(eta_bar, kSlotSpeedCap * p_.v_d), k.alpha2);
  k.u1 = p_.h.u_pos_share * u_track;
  k.u2 = (1.0 - p_.h.u_pos_share) * u_track;
  k.k1 = p_.h.pd_k1;
  k.k2 = p_.h.pd_k2;
  k.near = p_.h.ft_radius;
  k.far = 2.0 * p_.h.ft_radius;
  return k;
}

void DefenderTeam::request_attach(const Observation& obs, Commands& cmd, int a, int b) const {
  // Requested only while missing and while the attach rule holds, so the loop never has to
  // reject it; re-requested every tick while wanted. And only while the contact speed rule would
  // already hold for it (docs/method.md "Speed bounds in contact").
  if (!has_string(obs, a, b) && may_attach(p_.strings, obs.defenders[a], obs.defenders[b]) &&
      chord_may_attach(obs, a, b, contact_.params()))
    cmd.attach.push_back(make_link(a, b));
}

DefenderTeam::AvoidBands DefenderTeam::avoid_bands() const {
  const double contact = 2.0 * p_.rho_d + kContactMargin;
  AvoidanceBand dd;  // defender–defender [T21 eq 18: Σ σ^{dj′} u_p]
  dd.R_contact = contact;
  dd.R_hi = std::max(p_.h.avoid_distance, contact + 1.0);
  dd.R_lo = 0.5 * (dd.R_contact + dd.R_hi);
  dd.gains = {1.0, 1.0, 20.0};
  AvoidanceBand other = dd;  // other groups' defenders and strings [C20 §III-2]
  other.R_hi = std::max(p_.h.group_avoid_distance, contact + 1.0);
  other.R_lo = 0.5 * (other.R_contact + other.R_hi);
  return {dd, other};
}

// Both bands vanish beyond R_hi: the grids list the defenders within the larger R_hi and the
// strings whose bounding box is within the other groups' band (plus kCullSlack).
void DefenderTeam::index_neighbours(const Observation& obs) {
  const AvoidBands b = avoid_bands();
  defender_grid_.reset(std::max(b.own.R_hi, b.other.R_hi));
  for (std::size_t k = 0; k < obs.defenders.size(); ++k)
    defender_grid_.insert(static_cast<int>(k), obs.defenders[k].r);
  defender_grid_.finish();
  string_grid_.reset(b.other.R_hi + kCullSlack);
  for (std::size_t k = 0; k < obs.strings.size(); ++k) {
    const Vec2 a = obs.defenders[obs.strings[k].a].r, c = obs.defenders[obs.strings[k].b].r;
    string_grid_.insert(static_cast<int>(k), {std::min(a.x, c.x), std::min(a.y, c.y)},
                        {std::max(a.x, c.x), std::max(a.y, c.y)});
  }
  string_grid_.finish();
}

Vec2 DefenderTeam::collision_term(const DefenderGroup& g, int j, const Observation& obs,
                                  const TrackedSwarm* swarm) {
  const AgentState& me = obs.defenders[j];
  const AvoidBands bands = avoid_bands();
  const AvoidanceBand &dd = bands.own, &other = bands.other;
  Vec2 u;
  // Defender k is in g iff owner_[k] == g.id (owner_ is filled by act() for this tick).
  auto mine = [&](int k) { return owner_[static_cast<std::size_t>(k)] == g.id; };
  const double reach = std::max(dd.R_hi, other.R_hi);
  for (const int c : defender_grid_.query(me.r - Vec2{reach, reach}, me.r + Vec2{reach, reach})) {
    const std::size_t k = static_cast<std::size_t>(c);
    if (static_cast<int>(k) == j) continue;
    const Vec2 rel = me.r - obs.defenders[k].r;
    const AvoidanceBand& band = mine(static_cast<int>(k)) ? dd : other;
    if (norm2(rel) >= band.R_hi * band.R_hi) continue;
    u += avoidance_term(rel, me.v - obs.defenders[k].v, band);
  }
  // Other groups' strings; one whose bounding box is beyond the band gives zero and is skipped.
  const double cull = other.R_hi + kCullSlack;
  for (const int c : string_grid_.query(me.r - Vec2{cull, cull}, me.r + Vec2{cull, cull})) {
    const StringLink& l = obs.strings[static_cast<std::size_t>(c)];
    if (mine(l.a) || mine(l.b)) continue;  // own net (and strings being cut from it)
    const Vec2 a = obs.defenders[l.a].r, b = obs.defenders[l.b].r;
    if (outside_segment_box(me.r, a, b, cull)) continue;
    const Vec2 q = closest_point_on_segment(me.r, a, b);
    const Vec2 rel = me.r - q;
    if (norm2(rel) >= other.R_hi * other.R_hi) continue;
    const double lam = std::clamp(segment_param(q, a, b), 0.0, 1.0);
    const Vec2 vq = (1.0 - lam) * obs.defenders[l.a].v + lam * obs.defenders[l.b].v;
    u += avoidance_term(rel, me.v - vq, other);
  }
  if (swarm && swarm->size() > 0) {
    // The attackers' connectivity circle (δ_j,c of T21 eq 18): keeps the defender out of the
    // disc of radius ρ_ac around the swarm centre, acting in the band up to b_d outside it.
    const Vec2 d = me.r - swarm->center;
    const double b = std::max(p_.h.b_d, 1.0);
    // Signed distance to the circle shifted by b so that W's contact point sits b inside it.
    const double R = norm(d) - swarm->radius + b;
    AvoidanceBand c;
    c.R_contact = 0.0;
    c.R_lo = b;
    c.R_hi = 2.0 * b;
    c.gains = {1.0, 1.0, 20.0};
    if (R < c.R_hi) {
      const Vec2 n = norm(d) > 1e-9 ? d / norm(d) : Vec2{1.0, 0.0};
      u += avoidance_term(std::max(R, 1e-3) * n, dot(me.v - swarm->velocity, n) * n, c);
    }
  }
  return u;
}

void DefenderTeam::hold(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  for (int j : g.members) cmd.u_defenders[j] = brake(obs.defenders[j], p_.drag, p_.u_d);
}

void DefenderTeam::integrate_centre(DefenderGroup& g, Vec2 u_df) const {
  // ṙ = v, v̇ = u − C_D‖v‖v [T21 eq 13], RK4 with u held over the tick (as the MATLAB reference).
  const double h = p_.dt, cd = p_.drag;
  auto acc = [&](Vec2 v) { return u_df - cd * norm(v) * v; };
  const Vec2 r0 = g.r_df, v0 = g.v_df;
  const Vec2 k1r = v0, k1v = acc(v0);
  const Vec2 k2r = v0 + 0.5 * h * k1v, k2v = acc(v0 + 0.5 * h * k1v);
  const Vec2 k3r = v0 + 0.5 * h * k2v, k3v = acc(v0 + 0.5 * h * k2v);
  const Vec2 k4r = v0 + h * k3v, k4v = acc(v0 + h * k3v);
  g.r_df = r0 + (h / 6.0) * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
  g.v_df = v0 + (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

}  // namespace stringnet
