// The contact speed rule of the StringNet defenders (contact_speed.hpp; docs/method.md "Speed
// bounds in contact").
#include "stringnet/controllers/contact_speed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stringnet/controllers/potentials.hpp"
#include "stringnet/model/terminal_speed.hpp"

namespace stringnet {

ContactSpeedParams contact_speed_params(const Scenario& s) {
  ContactSpeedParams p;
  p.drag = s.drag;
  p.dt = s.dt;
  p.u_d = s.defenders.u_max;
  p.v_d = terminal_speed(p.u_d, p.drag);
  p.v_a = terminal_speed(s.attackers.u_max, p.drag);
  p.rho_a = s.attackers.radius;
  p.rho_d = s.defenders.radius;
  p.thickness = s.strings.thickness;
  p.mass_d = s.defenders.mass;
  // A link chain reaches rope_slack·R̄_s, and pulls (taut) at a chord shorter than that.
  const bool chain = is_link_chain(s.strings.model);
  p.tension_tows = !chain;
  p.max_length = s.strings.max_length * (chain ? s.strings.rope_slack : 1.0);
  if (chain) p.taut_tension = rope_taut_tension(s.defenders.mass, p.u_d);
  return p;
}

double rope_taut_tension(double mass_d, double u_d) { return kRopeTautShare * mass_d * u_d; }

double contact_push_bound(double v_a, double v_t) {
  constexpr double k = kContactSpeedShare;
  const double beta = std::sqrt((k * k * k * k - 1.0) / (k * k));
  const double cap2 = k * k * v_a * v_a - v_t * v_t;
  return std::max(beta * v_a, cap2 > 0.0 ? std::sqrt(cap2) : 0.0);
}

double contact_approach_bound(double b, double gap, double w, double u_d) {
  return std::sqrt((b + w) * (b + w) + 2.0 * u_d * std::max(gap, 0.0)) - w;
}

double contact_margin(const ContactSpeedParams& p) {
  const double closing = p.v_d + p.v_a;
  return (closing * closing - p.v_a * p.v_a) / (2.0 * p.u_d) + closing * p.dt;
}

double disc_brake(double u_d, double drag, double w) { return u_d - drag * w * w; }

double disc_margin(const ContactSpeedParams& p) {
  const double closing = p.v_d + p.v_a;
  return closing * closing / (2.0 * disc_brake(p.u_d, p.drag, p.v_a)) + closing * p.dt;
}

double taut_margin(const ContactSpeedParams& p) {
  const double separating = 2.0 * p.v_d;
  return separating * separating / (2.0 * p.u_d) + separating * p.dt;
}

double defender_pair_margin(const ContactSpeedParams& p) {
  return p.v_d * p.v_d / (kPairBrakeShare * p.u_d) + kDefenderStopGap + 2.0 * p.v_d * p.dt;
}

namespace {
/// Each limit is the half-plane u·n ≤ a of commands, a = C_D‖v‖v_n + (v_max − v_n)/dt.
double command_bound(const SpeedLimit& l, Vec2 v, const ContactSpeedParams& p) {
  const double v_n = dot(v, l.n);
  return p.drag * norm(v) * v_n + (l.v_max - v_n) / p.dt;
}
}  // namespace

bool meets_limits(Vec2 u, Vec2 v, std::span<const SpeedLimit> limits, const ContactSpeedParams& p) {
  for (const SpeedLimit& l : limits)
    if (dot(u, l.n) > command_bound(l, v, p) + kLimitTolerance) return false;
  return true;
}

Vec2 limit_speeds(Vec2 u, Vec2 v, std::span<const SpeedLimit> limits, const ContactSpeedParams& p) {
  auto bound = [&](const SpeedLimit& l) { return command_bound(l, v, p); };
  auto feasible = [&](Vec2 c) { return meets_limits(c, v, limits, p); };
  if (feasible(u)) return u;
  // The feasible command nearest u: on one limit's line, or where two lines meet (2-D).
  Vec2 best;
  double best_d2 = std::numeric_limits<double>::infinity();
  const SpeedLimit* single = nullptr;  // the one active limit, when best is on a single line
  auto consider = [&](Vec2 c, const SpeedLimit* one) {
    if (norm2(c - u) < best_d2 && feasible(c)) {
      best = c;
      best_d2 = norm2(c - u);
      single = one;
    }
  };
  for (const SpeedLimit& l : limits) consider(u - (dot(u, l.n) - bound(l)) * l.n, &l);
  for (std::size_t k = 0; k < limits.size(); ++k)
    for (std::size_t m = k + 1; m < limits.size(); ++m) {
      const Vec2 n1 = limits[k].n, n2 = limits[m].n;
      const double det = cross(n1, n2), a1 = bound(limits[k]), a2 = bound(limits[m]);
      if (std::abs(det) > 1e-12)
        consider({(a1 * n2.y - a2 * n1.y) / det, (n1.x * a2 - n2.x * a1) / det}, nullptr);
    }
  if (!std::isfinite(best_d2)) {  // no command meets them all (opposed limits): brake along all
    Vec2 sum;
    for (const SpeedLimit& l : limits) sum += l.n;
    return norm(sum) > 1e-9 ? (-p.u_d / norm(sum)) * sum : Vec2{};
  }
  if (norm2(best) <= p.u_d * p.u_d) return best;
  if (!single) return (p.u_d / norm(best)) * best;
  // One active limit beyond ū_d: its normal part keeps priority, the part across n is shortened.
  const Vec2 n = single->n;
  const double u_n = std::max(dot(best, n), -p.u_d);
  Vec2 u_t = best - dot(best, n) * n;
  const double t_max2 = p.u_d * p.u_d - u_n * u_n, t2 = norm2(u_t);
  if (t2 > t_max2) u_t = std::sqrt(std::max(t_max2, 0.0) / t2) * u_t;
  return u_t + u_n * n;
}

bool chord_may_attach(const Observation& obs, int a, int b, const ContactSpeedParams& p) {
  const AgentState& da = obs.defenders[static_cast<std::size_t>(a)];
  const AgentState& db = obs.defenders[static_cast<std::size_t>(b)];
  const double reach = p.thickness + p.rho_a;
  const double range = contact_margin(p) + reach;  // beyond it the rule never binds
  for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
    if (!obs.attacker_active.empty() && !obs.attacker_active[i]) continue;
    const AgentState& att = obs.attackers[i];
    if (outside_segment_box(att.r, da.r, db.r, range)) continue;
    const Vec2 rel = att.r - closest_point_on_segment(att.r, da.r, db.r);
    const double d = norm(rel);
    if (d >= range) continue;
    if (d <= reach) return false;  // the chord would pass through the attacker
    const Vec2 n = rel / d;        // from the chord towards the attacker
    const double w = std::max(0.0, -dot(att.v, n));
    const double push = contact_push_bound(p.v_a, std::abs(cross(att.v, n)));
    for (const AgentState* end : {&da, &db}) {
      const double s = dot(end->v, n);
      const double gap = d - reach - p.dt * std::max(0.0, s + w);
      if (s > contact_approach_bound(push, gap, w, p.u_d)) return false;
    }
  }
  return true;
}

double contact_impact_bound(double b, double v_n) {
  return v_n >= b ? b : std::max(0.0, 0.5 * (b + v_n));
}

double contact_solver_lead(double v_n, double s, double gap) {
  return gap <= 0.0 ? std::max(0.0, v_n - s) : 0.0;
}

double contact_pinch_bound(double c, double s_other, double v_max) {
  if (v_max * c >= s_other) return v_max;  // at v_max alone the other contact is not reached
  return s_other * c +
         std::sqrt(std::max(0.0, (1.0 - c * c) * (v_max * v_max - s_other * s_other)));
}

void ContactSpeedRule::limit(const Observation& obs, int j, const Contact& c, double b,
                             double u_brake) {
  const AgentState& me = obs.defenders[static_cast<std::size_t>(j)];
  const AgentState& att = obs.attackers[static_cast<std::size_t>(c.attacker)];
  const double w = std::max(0.0, -dot(att.v, c.n));  // the attacker's own closing speed
  // A rope's point moves at its ends' interpolation plus its own (sensed) velocity; its part
  // towards the attacker is not the ends' to brake, so it comes off their bound.
  const double own = std::max(0.0, c.own);
  // The gap left after the tick of latency, closing at the defender's (plus the rope point's
  // own) and the attacker's speeds.
  const double gap = c.gap - p_.dt * std::max(0.0, dot(me.v, c.n) + own + w);
  limits_.push_back({j, {c.n, contact_approach_bound(b, gap, w, u_brake) - own}});
}

void ContactSpeedRule::add_contact(const Observation& obs, int attacker, int a, int b, Vec2 q,
                                   double lambda, double reach, double margin, Vec2 own) {
  const AgentState& att = obs.attackers[static_cast<std::size_t>(attacker)];
  const Vec2 rel = att.r - q;
  const double d = norm(rel);
  if (d < 1e-9 || d - reach >= margin) return;
  const Vec2 n = rel / d;  // from the disc or string towards the attacker
  Vec2 v = obs.defenders[static_cast<std::size_t>(a)].v;  // the pusher's point
  if (b >= 0) v = (1.0 - lambda) * v + lambda * obs.defenders[static_cast<std::size_t>(b)].v;
  Contact c{attacker, a, b, n, d - reach, dot(v + own, n)};
  c.own = dot(own, n);
  contacts_.push_back(c);
}

void ContactSpeedRule::add_path_contacts(const Observation& obs, const StringLink& l,
                                         std::span<const Vec2> path,
                                         std::span<const Vec2> velocities, Vec2 box, double reach,
                                         double margin) {
  Vec2 lo = path[0], hi = path[0];
  double total = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    lo = {std::min(lo.x, path[k].x), std::min(lo.y, path[k].y)};
    hi = {std::max(hi.x, path[k].x), std::max(hi.y, path[k].y)};
    total += distance(path[k - 1], path[k]);
  }
  const bool sensed = velocities.size() == path.size();
  const Vec2 va = obs.defenders[static_cast<std::size_t>(l.a)].v,
             vb = obs.defenders[static_cast<std::size_t>(l.b)].v;
  for (const int i : attackers_.query(lo - box, hi + box)) {
    const Vec2 p = obs.attackers[static_cast<std::size_t>(i)].r;
    // A contact at every local minimum of the distance along the path (a rope folded round an
    // attacker, in a corner or a hairpin with the attacker between its legs, touches it at more
    // than one point): a segment's nearest point inside it, or a joint point nearest on both of
    // its segments (the path's ends on their one). The point is at the share λ of the path's
    // length from a; it moves at the ends' (1 − λ)v_a + λv_b plus its own velocity, sensed at
    // the joint points (without it, at the ends' alone, as the chord's).
    near_.clear();
    double along = 0.0;
    auto point = [&](std::size_t k, double t, double len) {  // on segment path[k−1], path[k]
      const double lambda = total > 0.0 ? (along + t * len) / total : 0.0;
      const Vec2 own = sensed ? velocities[k - 1] + t * (velocities[k] - velocities[k - 1]) -
                                    ((1.0 - lambda) * va + lambda * vb)
                              : Vec2{};
      near_.push_back({path[k - 1] + t * (path[k] - path[k - 1]), own, lambda});
    };
    double t_prev = 1.0;  // the previous segment's parameter (before the first: its joint counts)
    for (std::size_t k = 1; k < path.size(); ++k) {
      const double len = distance(path[k - 1], path[k]);
      const double t = segment_param(p, path[k - 1], path[k]);
      if (t_prev >= 1.0 && t <= 0.0) point(k, 0.0, len);  // the joint path[k − 1]
      if (t > 0.0 && t < 1.0) point(k, t, len);
      if (k + 1 == path.size() && t >= 1.0) point(k, 1.0, len);  // the end b
      t_prev = t;
      along += len;
    }
    for (const PathPoint& n : near_)
      add_contact(obs, i, l.a, l.b, n.q, n.lambda, reach, margin, n.own);
  }
}

void ContactSpeedRule::add_defender_pairs(const Observation& obs) {
  const double contact = 2.0 * p_.rho_d + kDefenderStopGap;
  const double range = 2.0 * p_.rho_d + defender_pair_margin(p_);
  defenders_.reset(range);
  for (std::size_t j = 0; j < obs.defenders.size(); ++j)
    defenders_.insert(static_cast<int>(j), obs.defenders[j].r);
  defenders_.finish();
  const Vec2 box{range, range};
  for (std::size_t j = 0; j < obs.defenders.size(); ++j) {
    const AgentState& me = obs.defenders[j];
    for (const int k : defenders_.query(me.r - box, me.r + box)) {
      if (static_cast<std::size_t>(k) <= j) continue;  // each pair once
      const AgentState& other = obs.defenders[static_cast<std::size_t>(k)];
      const Vec2 rel = other.r - me.r;
      const double d = norm(rel);
      if (d >= range || d < 1e-9) continue;
      const Vec2 n = rel / d;                                   // from j towards k
      const double s_j = dot(me.v, n), s_k = -dot(other.v, n);  // each one's own approach
      // The gap left after the tick of latency, closing at both approach speeds; each end
      // brakes over its half.
      const double gap = d - contact - p_.dt * std::max(0.0, s_j + s_k);
      const double b = contact_approach_bound(0.0, 0.5 * gap, 0.0, kPairBrakeShare * p_.u_d);
      limits_.push_back({static_cast<int>(j), {n, b}});
      limits_.push_back({k, {-n, b}});
    }
  }
}

namespace {

/// Calls f(k0, k1) for each run [k0, k1) of equal key(v[k]) in v (sorted by that key).
template <class T, class Key, class F>
void for_each_run(const std::vector<T>& v, Key key, F f) {
  for (std::size_t k0 = 0; k0 < v.size();) {
    std::size_t k1 = k0;
    while (k1 < v.size() && key(v[k1]) == key(v[k0])) ++k1;
    f(k0, k1);
    k0 = k1;
  }
}

}  // namespace

void ContactSpeedRule::apply(const Observation& obs, std::vector<Vec2>& u_defenders) {
  contacts_.clear();
  limits_.clear();
  find_contacts(obs);
  add_contact_limits(obs);
  add_taut_limits(obs);
  add_defender_pairs(obs);
  enforce_limits(obs, u_defenders);
}

void ContactSpeedRule::find_contacts(const Observation& obs) {
  const double margin = contact_margin(p_), give_way = disc_margin(p_);
  // A disc comes to rest kDefenderStopGap short of an attacker's surface, as of a defender's.
  const double disc_reach = p_.rho_d + p_.rho_a + kDefenderStopGap,
               rod_reach = p_.thickness + p_.rho_a;
  const double range = std::max(give_way + disc_reach, margin + rod_reach);
  attackers_.reset(range);
  for (std::size_t i = 0; i < obs.attackers.size(); ++i)
    if (obs.attacker_active.empty() || obs.attacker_active[i])
      attackers_.insert(static_cast<int>(i), obs.attackers[i].r);
  attackers_.finish();
  const Vec2 box{range, range};  // the grid lists only the attackers in play
  // Far beyond the margin (with a slack over rounding, so that add_contact's exact test decides
  // every case near it) a disc is skipped without a square root (a small team's grid lists every
  // attacker).
  const double far = (disc_reach + give_way) * (1.0 + 1e-9) + 1e-9;
  for (std::size_t j = 0; j < obs.defenders.size(); ++j) {
    const Vec2 r = obs.defenders[j].r;
    for (const int i : attackers_.query(r - box, r + box))
      if (norm2(obs.attackers[static_cast<std::size_t>(i)].r - r) <= far * far)
        add_contact(obs, i, static_cast<int>(j), -1, r, 0.0, disc_reach, give_way);
  }
  for (std::size_t k = 0; k < obs.strings.size(); ++k) {
    const StringLink& l = obs.strings[k];
    if (k < obs.string_paths.size() && obs.string_paths[k].size() > 2) {
      const std::size_t first = contacts_.size();
      const std::span<const Vec2> vel = k < obs.string_path_velocities.size()
                                            ? std::span<const Vec2>(obs.string_path_velocities[k])
                                            : std::span<const Vec2>();
      add_path_contacts(obs, l, obs.string_paths[k], vel, box, rod_reach, margin);
      for (std::size_t m = first; m < contacts_.size(); ++m) contacts_[m].path = true;
      continue;
    }
    const Vec2 a = obs.defenders[static_cast<std::size_t>(l.a)].r;
    const Vec2 b = obs.defenders[static_cast<std::size_t>(l.b)].r;
    const Vec2 lo{std::min(a.x, b.x), std::min(a.y, b.y)},
        hi{std::max(a.x, b.x), std::max(a.y, b.y)};
    for (const int i : attackers_.query(lo - box, hi + box)) {
      const Vec2 p = obs.attackers[static_cast<std::size_t>(i)].r;
      if (outside_segment_box(p, a, b, range)) continue;
      const double lambda = std::clamp(segment_param(p, a, b), 0.0, 1.0);
      add_contact(obs, i, l.a, l.b, a + lambda * (b - a), lambda, rod_reach, margin);
    }
  }
}

void ContactSpeedRule::add_contact_limits(const Observation& obs) {
  // Per attacker, in the order found: each contact's bound, lowered for every other contact.
  std::stable_sort(contacts_.begin(), contacts_.end(),
                   [](const Contact& x, const Contact& y) { return x.attacker < y.attacker; });
  const double v_cap = kContactSpeedShare * p_.v_a;
  for_each_run(
      contacts_, [](const Contact& c) { return c.attacker; },
      [&](std::size_t k0, std::size_t k1) {
        const AgentState& att = obs.attackers[static_cast<std::size_t>(contacts_[k0].attacker)];
        for (std::size_t k = k0; k < k1; ++k) {
          const Contact& c = contacts_[k];
          double b = contact_push_bound(p_.v_a, std::abs(cross(att.v, c.n)));
          for (std::size_t o = k0; o < k1; ++o)
            if (o != k)
              b = std::min(b, contact_pinch_bound(dot(c.n, contacts_[o].n), contacts_[o].s, v_cap));
          if (c.b >= 0) {  // a string pushes within b
            // The rod's solver lead: an attacker it touches moves ahead of the chord by the
            // lead, so the chord pushes at b less it; before the touch, the chord meets the
            // attacker within the impact bound of b.
            const double v_n = dot(att.v, c.n);
            b = std::max(b, 0.0);
            if (!c.path)
              b = c.gap > 0.0 ? contact_impact_bound(b, v_n)
                              : std::max(b - contact_solver_lead(v_n, c.s, c.gap), 0.0);
            limit(obs, c.a, c, b, p_.u_d);
            limit(obs, c.b, c, b, p_.u_d);
          } else {  // a disc does not push, and moves away from an attacker closing on it
            const double w = std::max(0.0, -dot(att.v, c.n));
            limit(obs, c.a, c, -w, disc_brake(p_.u_d, p_.drag, w));
          }
        }
      });
}

void ContactSpeedRule::add_taut_limits(const Observation& obs) {
  const double taut = taut_margin(p_);
  for (std::size_t k = 0; k < obs.strings.size(); ++k) {
    const StringLink& l = obs.strings[k];
    const AgentState &da = obs.defenders[static_cast<std::size_t>(l.a)],
                     &db = obs.defenders[static_cast<std::size_t>(l.b)];
    // The string's tension after the last step, when the observation has it.
    const bool sensed = k < obs.string_tensions.size();
    const double tension = sensed ? obs.string_tensions[k] : 0.0;
    // Taut: e from a to b; the chord grows at (v_b − v_a)·e. A rope pulling at taut_tension is
    // at its limit whatever its chord (no slack left).
    const double L = distance(da.r, db.r);
    const bool pulling = sensed && tension >= p_.taut_tension;
    const double slack = pulling ? 0.0 : p_.max_length - L;
    if (slack >= taut || L < 1e-9) continue;
    const Vec2 e = (db.r - da.r) / L;
    const double growth = dot(db.v - da.v, e);
    const double rate =
        contact_approach_bound(0.0, slack - p_.dt * std::max(0.0, growth), 0.0, p_.u_d);
    // Each end follows the other as it would move untowed (docs/method.md "Taut strings do not
    // tow"): the tension T of the last step gave each end dt·T/m_d along the chord towards the
    // other, and an end that keeps up with its towed neighbour keeps pulling it.
    const double tow = p_.tension_tows ? p_.dt * std::max(0.0, tension) / p_.mass_d : 0.0;
    limits_.push_back({l.b, {e, dot(da.v, e) - tow + rate, true}});
    limits_.push_back({l.a, {-e, -dot(db.v, e) - tow + rate, true}});
  }
}

void ContactSpeedRule::enforce_limits(const Observation& obs, std::vector<Vec2>& u_defenders) {
  // Per defender, every limit at once; the yielding ones (taut strings) are dropped when the
  // defender cannot meet them all.
  std::stable_sort(limits_.begin(), limits_.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  for_each_run(
      limits_, [](const auto& l) { return l.first; },
      [&](std::size_t k0, std::size_t k1) {
        one_.clear();
        firm_.clear();
        for (std::size_t k = k0; k < k1; ++k) {
          one_.push_back(limits_[k].second);
          if (!limits_[k].second.yields) firm_.push_back(limits_[k].second);
        }
        const std::size_t j = static_cast<std::size_t>(limits_[k0].first);
        const Vec2 v = obs.defenders[j].v, asked = u_defenders[j];
        u_defenders[j] = limit_speeds(asked, v, one_, p_);
        if (firm_.size() < one_.size() && !meets_limits(u_defenders[j], v, firm_, p_))
          u_defenders[j] = limit_speeds(asked, v, firm_, p_);
      });
}

}  // namespace stringnet
