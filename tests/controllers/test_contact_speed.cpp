// The contact speed rule (controllers/contact_speed.hpp): its bounds against their formulas and
// the dynamics they come from, and the rule on a defender's disc and on a string.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "stringnet/controllers/contact_speed.hpp"

namespace stringnet {
namespace {

// The paper_like family's agents: C_D = 0.2, ū_a = 7.2 (v̄_a = 6), ū_d = 22.14, dt = 0.02.
ContactSpeedParams params() {
  ContactSpeedParams p;
  p.drag = 0.2;
  p.dt = 0.02;
  p.u_d = 22.14;
  p.v_d = std::sqrt(22.14 / 0.2);
  p.v_a = 6.0;
  p.rho_a = 0.5;
  p.rho_d = 0.5;
  p.thickness = 0.1;
  p.max_length = 44.0;
  return p;
}

TEST_CASE("the push bound keeps a pushed attacker within κ v̄_a", "[controllers][contact]") {
  const double k = kContactSpeedShare, v_a = 6.0;
  // Head-on (nothing across the normal): pushed at κ v̄_a.
  CHECK(contact_push_bound(v_a, 0.0) == Approx(k * v_a).margin(1e-12));
  // Across the normal at v_t: b² + v_t² = κ²v̄_a².
  CHECK(contact_push_bound(v_a, 3.0) == Approx(std::sqrt(k * k * 36.0 - 9.0)).margin(1e-12));
  // The floor: an attacker thrusting wholly across the normal (ū_a = C_D v̄_a²) pushed at b settles
  // where C_D‖v‖v_t = ū_a, ‖v‖² = b² + v_t²; there ‖v‖ = κ v̄_a exactly.
  const double b = contact_push_bound(v_a, v_a);
  CHECK(b == Approx(v_a * std::sqrt((k * k * k * k - 1.0) / (k * k))).margin(1e-12));
  const double cd = 0.2, u_a = cd * v_a * v_a;
  double lo = 0.0, hi = v_a;  // C_D sqrt(b² + v_t²) v_t − ū_a is increasing in v_t
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (cd * std::sqrt(b * b + m * m) * m < u_a ? lo : hi) = m;
  }
  CHECK(std::sqrt(b * b + lo * lo) == Approx(k * v_a).margin(1e-9));
  // And it is the floor for every faster sideways motion too.
  CHECK(contact_push_bound(v_a, 1.5 * v_a) == Approx(b));
}

TEST_CASE("the approach bound brakes to the push bound at contact", "[controllers][contact]") {
  const double u_d = 22.14;
  CHECK(contact_approach_bound(1.2, 0.0, 6.0, u_d) == Approx(1.2).margin(1e-12));
  CHECK(contact_approach_bound(1.2, 0.0, 0.0, u_d) == Approx(1.2).margin(1e-12));
  // Braking at ū_d from the bound at gap g while the attacker closes at w: the speed reaches b as
  // the gap closes (integrated in small steps).
  for (const double w : {0.0, 3.0, 6.0}) {
    const double b = 1.2, g0 = 4.0;
    double v = contact_approach_bound(b, g0, w, u_d), gap = g0;
    const double h = 1e-6;
    while (v > b) {
      gap -= h * (v + w);
      v -= h * u_d;
    }
    INFO("w = " << w);
    CHECK(gap == Approx(0.0).margin(1e-4));
  }
  // The margin: beyond it the bound is at least v̄_d for every b ≥ 0 and w ≤ v̄_a.
  const ContactSpeedParams p = params();
  const double m = contact_margin(p), closing = p.v_d + p.v_a;
  CHECK(contact_approach_bound(0.0, m - closing * p.dt, p.v_a, p.u_d) ==
        Approx(p.v_d).margin(1e-9));
  CHECK(contact_approach_bound(0.0, m - closing * p.dt, 0.0, p.u_d) > p.v_d);
}

// limit_speeds with the one limit (n, v_max).
Vec2 limit_one(Vec2 u, Vec2 v, Vec2 n, double v_max, const ContactSpeedParams& p) {
  const SpeedLimit l{n, v_max};
  return limit_speeds(u, v, std::span<const SpeedLimit>(&l, 1), p);
}

TEST_CASE("limit_speeds bounds the normal speed after one tick", "[controllers][contact]") {
  const ContactSpeedParams p = params();
  const Vec2 n{1.0, 0.0};
  const Vec2 v{8.0, 3.0};
  const Vec2 u{10.0, 15.0};
  const double v_max = 7.9;
  const Vec2 out = limit_one(u, v, n, v_max, p);
  // v_n after the tick: v_n + dt(u_n − C_D‖v‖v_n) = v_max.
  CHECK(v.x + p.dt * (out.x - p.drag * norm(v) * v.x) == Approx(v_max).margin(1e-12));
  CHECK(out.y == Approx(u.y));  // within ū_d, the part across n is kept
  // A bound that needs more braking than ū_d: the normal part is −ū_d, nothing across n is left.
  const Vec2 hard = limit_one(u, v, n, 0.0, p);
  CHECK(hard.x == Approx(-p.u_d).margin(1e-12));
  CHECK(hard.y == Approx(0.0).margin(1e-12));
  // Partial budget: the normal part has priority, ‖u‖ = ū_d.
  const Vec2 part = limit_one({0.0, 22.0}, {6.0, 0.0}, n, 5.8, p);
  CHECK(part.x == Approx(p.drag * 36.0 + (5.8 - 6.0) / p.dt).margin(1e-12));
  CHECK(norm(part) == Approx(p.u_d).margin(1e-9));
  CHECK(part.y > 0.0);
  // Not binding: unchanged.
  const Vec2 free = limit_one(u, {1.0, 0.0}, n, 7.0, p);
  CHECK(free.x == u.x);
  CHECK(free.y == u.y);
  // Two limits at right angles: the command where both lines meet, both met with equality.
  const SpeedLimit two[] = {{{1.0, 0.0}, 7.9}, {{0.0, 1.0}, 2.9}};
  const Vec2 both = limit_speeds(u, v, two, p);
  CHECK(v.x + p.dt * (both.x - p.drag * norm(v) * v.x) == Approx(7.9));
  CHECK(v.y + p.dt * (both.y - p.drag * norm(v) * v.y) == Approx(2.9));
}

TEST_CASE("the pinch bound keeps a pinched attacker within v_max", "[controllers][contact]") {
  const double V = 6.06;
  // Normals at right angles: s² + s_o² ≤ V².
  CHECK(contact_pinch_bound(0.0, 3.0, V) == Approx(std::sqrt(V * V - 9.0)));
  // Opposed normals (a sandwich): the pusher may only follow the other one's retreat.
  CHECK(contact_pinch_bound(-1.0, 2.0, V) == Approx(-2.0));
  // The other contact still (s_o = 0) with normals at an acute angle: a push at V never reaches it.
  CHECK(contact_pinch_bound(0.5, 0.0, V) == Approx(V));
  // A V of 15° (normals at 165°) closing at 1.2 m/s each squeezes the attacker out at
  // 1.2/sin(7.5°) = 9.2 m/s; at the bound the forced velocity is exactly V.
  const double c = std::cos(165.0 * 3.14159265358979323846 / 180.0);
  const double s = contact_pinch_bound(c, 1.2, V);
  CHECK(s < 1.2);
  const Vec2 n1{1.0, 0.0}, n2{c, std::sqrt(1.0 - c * c)};
  // v·n1 = s, v·n2 = 1.2
  const double vx = s, vy = (1.2 - c * s) / n2.y;
  CHECK(std::hypot(vx, vy) == Approx(V));
  CHECK(dot(Vec2{vx, vy}, n1) == Approx(s));
}

Observation two_defenders_one_attacker(Vec2 attacker, Vec2 attacker_v) {
  Observation obs;
  obs.dt = 0.02;
  obs.defenders = {{{0.0, 0.0}, {10.0, 0.0}}, {{0.0, 40.0}, {10.0, 0.0}}};
  obs.attackers = {{attacker, attacker_v}};
  obs.attacker_active = {true};
  return obs;
}

TEST_CASE("the rule on a defender disc and on a string", "[controllers][contact]") {
  const ContactSpeedParams p = params();
  const double u_d = p.u_d;
  // Defender 0 at v̄_d·0.95 towards an attacker 1.5 m ahead (gap 0.5 m), the attacker still.
  Observation obs = two_defenders_one_attacker({1.5, -0.1}, {0.0, 0.0});
  std::vector<Vec2> u = {{u_d, 0.0}, {u_d, 0.0}};
  ContactSpeedRule rule(p);
  rule.apply(obs, u);
  CHECK(u[0].x < 0.0);   // brakes
  CHECK(u[1].x == u_d);  // 40 m away: untouched
  // A disc does not push (push bound 0): following an attacker that flies away at 6 m/s, 0.1 m
  // from its surface less the stop gap, at 1.8 m/s, the defender's speed towards it after the
  // tick is the approach bound at b = 0, sqrt(2ū_d g) for the gap g left after the tick (with
  // the push bound κ v̄_a of a string it would not bind).
  obs = two_defenders_one_attacker({1.1 + kDefenderStopGap, 0.0}, {6.0, 0.0});
  obs.defenders[0].v = {1.8, 0.0};
  u = {{u_d, 0.0}, {u_d, 0.0}};
  rule.apply(obs, u);
  const double g_disc = 0.1 - p.dt * 1.8;
  CHECK(1.8 + p.dt * (u[0].x - p.drag * 1.8 * 1.8) ==
        Approx(std::sqrt(2.0 * u_d * g_disc)).margin(1e-9));
  CHECK(contact_approach_bound(kContactSpeedShare * p.v_a, g_disc, 0.0, u_d) > 1.8 + p.dt * u_d);
  // The same attacker 20 m ahead: beyond the margin, untouched.
  obs = two_defenders_one_attacker({20.0, 0.0}, {0.0, 0.0});
  u = {{u_d, 0.0}, {u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(u[0].x == u_d);
  // With the string 0–1 (x = 0, y in [0, 40]) swept at 5 m/s into an attacker 1 m ahead of its
  // middle: both ends are held to the approach bound along +x, at the impact bound (the
  // attacker at rest: half the push bound) at contact.
  obs = two_defenders_one_attacker({1.0, 20.0}, {0.0, 0.0});
  obs.defenders[0].v = obs.defenders[1].v = {5.0, 0.0};
  obs.strings = {make_link(0, 1)};
  u = {{u_d, 0.0}, {u_d, 0.0}};
  rule.apply(obs, u);
  const double gap = 1.0 - (p.thickness + p.rho_a) - p.dt * 5.0;
  const double v_max = contact_approach_bound(contact_impact_bound(kContactSpeedShare * p.v_a, 0.0),
                                              gap, 0.0, p.u_d);
  CHECK(v_max < 5.0);
  for (int j = 0; j < 2; ++j) {
    INFO("end " << j);
    CHECK(5.0 + p.dt * (u[j].x - p.drag * 5.0 * 5.0) == Approx(v_max).margin(1e-9));
  }
  // At 10 m/s the same bound needs more than ū_d: both ends brake with all of it.
  obs.defenders[0].v = obs.defenders[1].v = {10.0, 0.0};
  u = {{u_d, 0.0}, {u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(u[0].x == Approx(-u_d));
  CHECK(u[1].x == Approx(-u_d));
  // A V: strings 0–1 and 0–2 from defender 0 at ±7.5° about −x; the vertex moves along −x at
  // 9 m/s into an attacker inside the V (0.5 m from each string), which it would squeeze out at
  // 9 m/s. Each string's normal speed there is 9 sin 7.5° = 1.17 m/s, within the push floor, but
  // the pinch bound holds the vertex.
  {
    const double h = 7.5 * 3.14159265358979323846 / 180.0;
    Observation v;
    v.dt = p.dt;
    v.defenders = {{{0.0, 0.0}, {-9.0, 0.0}},
                   {{-40.0 * std::cos(h), 40.0 * std::sin(h)}, {-9.0, 0.0}},
                   {{-40.0 * std::cos(h), -40.0 * std::sin(h)}, {-9.0, 0.0}}};
    v.strings = {make_link(0, 1), make_link(0, 2)};
    v.attackers = {{{-(0.6 + 0.01) / std::sin(h), 0.0}, {-9.0, 0.0}}};
    v.attacker_active = {true};
    std::vector<Vec2> uv = {{-u_d, 0.0}, {-u_d, 0.0}, {-u_d, 0.0}};
    rule.apply(v, uv);
    CHECK(uv[0].x > 0.0);  // the vertex brakes with all it has
    CHECK(uv[0].x == Approx(u_d));
  }
  // An attacker out of play is no obstacle.
  obs.attacker_active = {false};
  u = {{u_d, 0.0}, {u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(u[0].x == u_d);
}

TEST_CASE("the impact bound and the solver's lead", "[controllers][contact]") {
  // Elastic worst case: the attacker leaves at 2s − v_n, so s ≤ (b + v_n)/2.
  CHECK(contact_impact_bound(6.0, 0.0) == Approx(3.0));
  CHECK(contact_impact_bound(6.0, 4.0) == Approx(5.0));
  CHECK(contact_impact_bound(6.0, 7.0) == Approx(6.0));   // flying away faster than b
  CHECK(contact_impact_bound(2.0, -5.0) == Approx(0.0));  // never below 0
  for (const double v_n : {-1.0, 0.0, 2.5, 5.9}) {
    INFO("v_n " << v_n);
    const double s = contact_impact_bound(6.0, v_n);
    CHECK(2.0 * s - v_n == Approx(6.0));  // an elastic answer leaves it exactly at b
  }
  // The lead counts only while the attacker touches the string, and only ahead of the chord.
  CHECK(contact_solver_lead(5.3, 5.1, -0.01) == Approx(0.2));
  CHECK(contact_solver_lead(5.3, 5.1, 0.0) == Approx(0.2));
  CHECK(contact_solver_lead(4.9, 5.1, -0.01) == 0.0);
  CHECK(contact_solver_lead(5.3, 5.1, 0.01) == 0.0);
}

TEST_CASE("a string brakes by the lead of an attacker running ahead of its chord",
          "[controllers][contact]") {
  // String 0–1 on x = 0 pushing along +x at 5 m/s; the attacker touches it (gap −0.01 m) at
  // its middle, moving at 5.2 m/s along +x (its rod carried it 0.2 m/s ahead of the chord)
  // and 3 m/s along the string. The push bound is sqrt(κ²v̄_a² − 3²); each end's normal speed
  // after the tick is that bound less the lead 0.2 m/s (without the lead it would be the bound).
  const ContactSpeedParams p = params();
  const double u_d = p.u_d;
  Observation obs = two_defenders_one_attacker({p.thickness + p.rho_a - 0.01, 20.0}, {5.2, 3.0});
  obs.defenders[0].v = obs.defenders[1].v = {5.0, 0.0};
  obs.strings = {make_link(0, 1)};
  std::vector<Vec2> u = {{u_d, 0.0}, {u_d, 0.0}};
  ContactSpeedRule rule(p);
  rule.apply(obs, u);
  const double b = contact_push_bound(p.v_a, 3.0) - 0.2;
  REQUIRE(b < 5.0 + p.dt * (u_d - p.drag * 25.0));  // the rule binds
  for (int j = 0; j < 2; ++j) {
    INFO("end " << j);
    CHECK(5.0 + p.dt * (u[j].x - p.drag * 5.0 * 5.0) == Approx(b).margin(1e-9));
  }
  // The attacker on the chord's speed (no lead): the ends may reach the push bound itself.
  obs.attackers[0].v = {5.0, 3.0};
  u = {{u_d, 0.0}, {u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(5.0 + p.dt * (u[0].x - p.drag * 5.0 * 5.0) ==
        Approx(contact_push_bound(p.v_a, 3.0)).margin(1e-9));
}

TEST_CASE("a disc gives way to an attacker closing on it", "[controllers][contact]") {
  const ContactSpeedParams p = params();
  ContactSpeedRule rule(p);
  // The brake: ū_d less the drag C_D w² of moving away at w.
  const double w = 4.0, u_b = disc_brake(p.u_d, p.drag, w);
  CHECK(u_b == Approx(p.u_d - p.drag * w * w).margin(1e-12));
  // The disc's margin: beyond it the bound sqrt(2ū_b g) − w is at least v̄_d for w ≤ v̄_a.
  const double closing = p.v_d + p.v_a, m = disc_margin(p);
  const double u_b_max = disc_brake(p.u_d, p.drag, p.v_a);
  CHECK(m == Approx(closing * closing / (2.0 * u_b_max) + closing * p.dt).margin(1e-12));
  CHECK(contact_approach_bound(-p.v_a, m - closing * p.dt, p.v_a, u_b_max) ==
        Approx(p.v_d).margin(1e-9));
  CHECK(contact_approach_bound(-w, m - closing * p.dt, w, u_b) > p.v_d);
  // Defender 0 at rest, asked for nothing; an attacker 0.45 m from its surface less the stop gap
  // closing at w = 4 m/s: after the tick the defender moves towards it at sqrt(2ū_b g) − w (< 0:
  // away), g the gap left after the tick, where a bound of 0 would leave it standing to be hit.
  Observation obs = two_defenders_one_attacker({1.45 + kDefenderStopGap, 0.0}, {-w, 0.0});
  obs.defenders[0].v = {};
  std::vector<Vec2> u = {{}, {}};
  rule.apply(obs, u);
  const double g = 0.45 - p.dt * w, bound = std::sqrt(2.0 * u_b * g) - w;
  CHECK(bound < 0.0);
  CHECK(p.dt * u[0].x == Approx(bound).margin(1e-9));
  // Point masses (v̇ = u − C_D‖v‖v, semi-implicit Euler at dt as Box2D): the attacker flies at the
  // defender at w from 6 m; the defender, asked to stay, gives way and their discs never touch: it
  // keeps about kDefenderStopGap from the attacker's surface.
  obs = two_defenders_one_attacker({7.0, 0.0}, {-w, 0.0});
  obs.defenders[0].v = {};
  double closest = 7.0;
  for (int k = 0; k < 500; ++k) {
    u = {{}, {}};
    rule.apply(obs, u);
    for (std::size_t j = 0; j < 2; ++j) {
      AgentState& d = obs.defenders[j];
      d.v += p.dt * (u[j] - p.drag * norm(d.v) * d.v);
      d.r += p.dt * d.v;
    }
    obs.attackers[0].r += p.dt * obs.attackers[0].v;
    closest = std::min(closest, distance(obs.attackers[0].r, obs.defenders[0].r));
  }
  CHECK(closest > p.rho_a + p.rho_d + 0.9 * kDefenderStopGap);
  CHECK(obs.defenders[0].v.x == Approx(-w).margin(0.05));  // moving away at the attacker's w
}

TEST_CASE("a string attaches only when the rule already holds for it", "[controllers][contact]") {
  const ContactSpeedParams p = params();
  const double reach = p.thickness + p.rho_a, range = contact_margin(p) + reach;
  // The chord 0–1 on x = 0, y in [0, 40], its ends moving at 10 m/s along +x.
  // An attacker at rest beyond the margin from the chord's middle: it attaches.
  Observation obs = two_defenders_one_attacker({range + 0.01, 20.0}, {0.0, 0.0});
  CHECK(chord_may_attach(obs, 0, 1, p));
  // Inside the margin, the ends faster than the approach bound at its gap: not yet.
  const double x = 1.5;  // gap x − reach, after the tick x − reach − 10 dt
  obs = two_defenders_one_attacker({x, 20.0}, {0.0, 0.0});
  const double bound =
      contact_approach_bound(kContactSpeedShare * p.v_a, x - reach - 10.0 * p.dt, 0.0, p.u_d);
  CHECK(bound < 10.0);
  CHECK_FALSE(chord_may_attach(obs, 0, 1, p));
  // The same attacker, the ends at the approach bound (and just below it): it attaches.
  obs.defenders[0].v = obs.defenders[1].v = {bound - 1e-6, 0.0};
  CHECK(chord_may_attach(obs, 0, 1, p));
  // Ends moving away from the attacker: it attaches, however close the attacker is.
  obs = two_defenders_one_attacker({reach + 0.05, 20.0}, {0.0, 0.0});
  obs.defenders[0].v = obs.defenders[1].v = {-10.0, 0.0};
  CHECK(chord_may_attach(obs, 0, 1, p));
  // A chord that would pass through an attacker never attaches, whatever the speeds.
  obs = two_defenders_one_attacker({0.5 * reach, 20.0}, {0.0, 0.0});
  obs.defenders[0].v = obs.defenders[1].v = {-10.0, 0.0};
  CHECK_FALSE(chord_may_attach(obs, 0, 1, p));
  // The attacker closing on the chord at w = 5 m/s: the bound at the gap is
  // sqrt((b + w)² + 2ū_d g) − w, lower than at rest. Ends at 7.5 m/s lie between the two.
  const double b = kContactSpeedShare * p.v_a, w = 5.0, s = 7.5;
  const double g_w = x - reach - p.dt * (s + w), g_0 = x - reach - p.dt * s;
  const double bound_w = std::sqrt((b + w) * (b + w) + 2.0 * p.u_d * g_w) - w;
  const double bound_0 = std::sqrt(b * b + 2.0 * p.u_d * g_0);
  REQUIRE(bound_w < s);
  REQUIRE(s < bound_0);
  obs = two_defenders_one_attacker({x, 20.0}, {-w, 0.0});
  obs.defenders[0].v = obs.defenders[1].v = {s, 0.0};
  CHECK_FALSE(chord_may_attach(obs, 0, 1, p));
  obs.attackers[0].v = {0.0, 0.0};
  CHECK(chord_may_attach(obs, 0, 1, p));
  // The attacker sliding along the chord at 6 m/s (across the normal): the push bound is its
  // floor β v̄_a, so the same ends at the bound for b = κ v̄_a may not attach.
  obs.attackers[0].v = {0.0, 6.0};
  obs.defenders[0].v = obs.defenders[1].v = {bound - 1e-6, 0.0};
  CHECK_FALSE(chord_may_attach(obs, 0, 1, p));
  // Beyond the chord's end (the nearest point is an end defender) and out of play: no obstacle.
  obs = two_defenders_one_attacker({0.0, 40.0 + range + 0.01}, {0.0, 0.0});
  CHECK(chord_may_attach(obs, 0, 1, p));
  obs = two_defenders_one_attacker({0.5 * reach, 20.0}, {0.0, 0.0});
  obs.attacker_active = {false};
  CHECK(chord_may_attach(obs, 0, 1, p));
}

TEST_CASE("the ends of a near-taut string stop separating", "[controllers][contact]") {
  const ContactSpeedParams p = params();
  // Margin: separating at 2v̄_d, one end braking at ū_d stops the growth within the margin.
  CHECK(contact_approach_bound(0.0, taut_margin(p) - 2.0 * p.v_d * p.dt, 0.0, p.u_d) ==
        Approx(2.0 * p.v_d).margin(1e-9));
  // Defender 0 at rest, defender 1 43.9 m from it on x (slack 0.1 m) leaving at 2 m/s, both
  // thrusting apart: each is held so that the chord grows at most at the rate after the tick.
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 0.0}, {0.0, 0.0}}, {{43.9, 0.0}, {2.0, 0.0}}};
  obs.strings = {make_link(0, 1)};
  std::vector<Vec2> u = {{-p.u_d, 0.0}, {p.u_d, 0.0}};
  ContactSpeedRule rule(p);
  rule.apply(obs, u);
  const double rate = contact_approach_bound(0.0, 0.1 - p.dt * 2.0, 0.0, p.u_d);
  CHECK(rate < 2.0);
  CHECK(2.0 + p.dt * (u[1].x - p.drag * 4.0) == Approx(rate).margin(1e-9));
  CHECK(p.dt * u[0].x == Approx(2.0 - rate).margin(1e-9));
  // Separating faster than ū_d can stop in one tick: both brake with all of ū_d.
  obs.defenders = {{{0.0, 0.0}, {-5.0, 0.0}}, {{43.9, 0.0}, {5.0, 0.0}}};
  u = {{-p.u_d, 3.0}, {p.u_d, 3.0}};
  rule.apply(obs, u);
  CHECK(u[0].x == Approx(p.u_d));
  CHECK(u[1].x == Approx(-p.u_d));
  CHECK(u[1].y == Approx(0.0).margin(1e-12));
  // Moving together along the string (no growth): untouched.
  obs.defenders = {{{0.0, 0.0}, {5.0, 0.0}}, {{43.5, 0.0}, {5.0, 0.0}}};
  u = {{3.0, 1.0}, {3.0, 1.0}};
  rule.apply(obs, u);
  CHECK(u[0].x == 3.0);
  CHECK(u[1].x == 3.0);
  // Slack beyond the margin: untouched whatever the growth.
  obs.defenders = {{{0.0, 0.0}, {-5.0, 0.0}}, {{30.0, 0.0}, {5.0, 0.0}}};
  u = {{-p.u_d, 0.0}, {p.u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(u[1].x == p.u_d);
}

TEST_CASE("a rope's sag is a contact where its path is, not its chord", "[controllers][contact]") {
  const ContactSpeedParams p = params();
  // A rope between defenders 20 m apart on x sagging 12 m below its chord, both ends moving at
  // 8 m/s in −y and thrusting on; an attacker at rest 0.6 m below the sag's lowest point (gap
  // 0.6 m − thickness − ρ_a), 13.2 m from the chord: beyond the chord's margin.
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 0.0}, {0.0, -8.0}}, {{20.0, 0.0}, {0.0, -8.0}}};
  obs.attackers = {{{10.0, -12.6 - p.thickness - p.rho_a}, {0.0, 0.0}}};
  obs.strings = {make_link(0, 1)};
  ContactSpeedRule rule(p);
  std::vector<Vec2> u = {{0.0, -p.u_d}, {0.0, -p.u_d}};
  rule.apply(obs, u);  // the chord: untouched
  CHECK(u[0].y == -p.u_d);
  CHECK(u[1].y == -p.u_d);
  // The path: each end's speed along n = −y is held to the approach bound at the gap after
  // the tick of latency.
  obs.string_paths = {{{0.0, 0.0}, {5.0, -6.0}, {10.0, -12.0}, {15.0, -6.0}, {20.0, 0.0}}};
  const double gap = 0.6 - p.dt * 8.0;
  const double bound = contact_approach_bound(contact_push_bound(p.v_a, 0.0), gap, 0.0, p.u_d);
  REQUIRE(bound < 8.0);
  u = {{0.0, -p.u_d}, {0.0, -p.u_d}};
  rule.apply(obs, u);
  for (const Vec2 c : u) {
    CHECK(std::abs(c.y) < p.u_d);  // not saturated: the bound is met exactly
    CHECK(8.0 + p.dt * (-c.y - p.drag * 64.0) == Approx(bound).margin(1e-9));
  }
}

TEST_CASE("a rope's point moving faster than its ends lowers their bound by its own speed",
          "[controllers][contact]") {
  const ContactSpeedParams p = params();
  // The sag of the test above, both ends moving at 6 m/s in −y and thrusting on: at the ends'
  // speed alone the sag's lowest point is within the approach bound (untouched). Its lowest point
  // swinging at 6 + 2 m/s (the rope's own motion, sensed at its joint points): each end's bound
  // is the approach bound less the point's 2 m/s beyond the ends, the gap after the tick closing
  // at the point's speed.
  const double v = 6.0, own = 2.0;
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 0.0}, {0.0, -v}}, {{20.0, 0.0}, {0.0, -v}}};
  obs.attackers = {{{10.0, -12.6 - p.thickness - p.rho_a}, {0.0, 0.0}}};
  obs.strings = {make_link(0, 1)};
  obs.string_paths = {{{0.0, 0.0}, {5.0, -6.0}, {10.0, -12.0}, {15.0, -6.0}, {20.0, 0.0}}};
  ContactSpeedRule rule(p);
  std::vector<Vec2> u = {{0.0, -p.u_d}, {0.0, -p.u_d}};
  rule.apply(obs, u);  // no velocities sensed: the ends' alone
  CHECK(u[0].y == -p.u_d);
  CHECK(u[1].y == -p.u_d);
  obs.string_path_velocities = {
      {{0.0, -v}, {0.0, -v - 0.5 * own}, {0.0, -v - own}, {0.0, -v - 0.5 * own}, {0.0, -v}}};
  const double gap = 0.6 - p.dt * (v + own);
  const double bound =
      contact_approach_bound(contact_push_bound(p.v_a, 0.0), gap, 0.0, p.u_d) - own;
  REQUIRE(bound < v);
  rule.apply(obs, u);
  for (const Vec2 c : u) {
    CHECK(std::abs(c.y) < p.u_d);  // not saturated: the bound is met exactly
    CHECK(v + p.dt * (-c.y - p.drag * v * v) == Approx(bound).margin(1e-9));
  }
  // The point lagging its ends (at 6 − 2 m/s): the ends' bound is not raised (untouched).
  for (std::vector<Vec2>& path : obs.string_path_velocities)
    for (Vec2& w : path) w.y = -2.0 * v - w.y;  // mirrored about the ends' −6 m/s
  u = {{0.0, -p.u_d}, {0.0, -p.u_d}};
  rule.apply(obs, u);
  CHECK(u[0].y == -p.u_d);
  CHECK(u[1].y == -p.u_d);
}

TEST_CASE("a rope folded round an attacker is a contact at each of its nearest points",
          "[controllers][contact]") {
  const ContactSpeedParams p = params();
  // A hairpin along x, its legs 1.4 m apart (y = ±0.7) from x = 10 to its tip at x = 20 and its
  // ends at (0, ±8) (beyond each other's pair margin); an attacker between the legs at x = 10
  // flying along them at 5 m/s: both legs touch it (gap 0.7 − thickness − ρ_a).
  // The ends move at 4 m/s in +y and thrust on: the lower leg pushes the attacker along +y, and
  // each end's speed along +y is held to the approach bound at that gap (the push bound for the
  // attacker's 5 m/s across the normal). The upper leg, the nearest point (the only contact
  // before), has its normal along −y and does not hold them.
  const double v = 4.0;
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 8.0}, {0.0, v}}, {{0.0, -8.0}, {0.0, v}}};
  obs.attackers = {{{10.0, 0.0}, {5.0, 0.0}}};
  obs.strings = {make_link(0, 1)};
  // From a along the upper leg (a hair nearer the attacker) to the tip, back along the lower leg
  // to b.
  obs.string_paths = {
      {{0.0, 8.0}, {10.0, 0.699}, {20.0, 0.7}, {20.0, -0.7}, {10.0, -0.7}, {0.0, -8.0}}};
  const double gap = 0.7 - p.thickness - p.rho_a - p.dt * v;
  const double bound = contact_approach_bound(contact_push_bound(p.v_a, 5.0), gap, 0.0, p.u_d);
  REQUIRE(bound < v + p.dt * (p.u_d - p.drag * v * v));
  REQUIRE(bound > v - p.dt * (p.u_d + p.drag * v * v));
  ContactSpeedRule rule(p);
  std::vector<Vec2> u = {{0.0, p.u_d}, {0.0, p.u_d}};
  rule.apply(obs, u);
  for (const Vec2 c : u) CHECK(v + p.dt * (c.y - p.drag * v * v) == Approx(bound).margin(1e-9));
}

TEST_CASE("a rope pulling at its taut tension stops separating whatever its chord",
          "[controllers][contact]") {
  ContactSpeedParams p = params();
  p.taut_tension = rope_taut_tension(1.0, p.u_d);
  p.tension_tows = false;  // a rope's tension is not taken as a tow (contact_speed_params)
  CHECK(p.taut_tension == Approx(0.25 * p.u_d));
  // A rope bowed by its motion: chord 30 m of 44 m (slack beyond the taut margin), the
  // ends separating at 0.2 m/s and thrusting apart.
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 0.0}, {0.0, 0.0}}, {{30.0, 0.0}, {0.2, 0.0}}};
  obs.strings = {make_link(0, 1)};
  REQUIRE(p.max_length - 30.0 > taut_margin(p));
  ContactSpeedRule rule(p);
  // Below the taut tension (or with no tension sensed) the chord decides: untouched.
  for (const std::vector<double>& t : {std::vector<double>{}, {0.99 * p.taut_tension}}) {
    obs.string_tensions = t;
    std::vector<Vec2> u = {{-p.u_d, 0.0}, {p.u_d, 0.0}};
    rule.apply(obs, u);
    CHECK(u[0].x == -p.u_d);
    CHECK(u[1].x == p.u_d);
  }
  // Pulling at it: no slack left, each end held so that the chord stops growing after the tick
  // (1 brakes to 0's speed, 0 keeps up with 1's).
  obs.string_tensions = {p.taut_tension};
  std::vector<Vec2> u = {{-p.u_d, 0.0}, {p.u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(0.2 + p.dt * (u[1].x - p.drag * 0.04) == Approx(0.0).margin(1e-9));
  CHECK(p.dt * u[0].x == Approx(0.2).margin(1e-9));
  // Without a taut tension (ideal strings: infinite) the tension is ignored.
  ContactSpeedRule ideal(params());
  u = {{-p.u_d, 0.0}, {p.u_d, 0.0}};
  ideal.apply(obs, u);
  CHECK(u[1].x == p.u_d);
}

TEST_CASE("a taut string's ends follow each other as they would move untowed",
          "[controllers][contact]") {
  const ContactSpeedParams p = params();
  REQUIRE(p.tension_tows);
  // An ideal string at R̄_s along x, both ends moving along it at 5 m/s as one: 1 ahead thrusts
  // on along +x at ū_d, 0 thrusts across (+y). Each end's limit keeps the chord from growing
  // after the tick against the other end's velocity less the tow dt·T/m_d the string's tension T
  // gave it (v̇ = u − C_D‖v‖v [T21 eq 1-3] plus T/m_d along the chord).
  const double v = 5.0;
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 0.0}, {v, 0.0}}, {{p.max_length, 0.0}, {v, 0.0}}};
  obs.strings = {make_link(0, 1)};
  for (const double tension : {0.0, 10.0}) {
    obs.string_tensions = {tension};
    const double tow = p.dt * tension / p.mass_d;
    ContactSpeedRule rule(p);
    std::vector<Vec2> u = {{0.0, p.u_d}, {p.u_d, 0.0}};
    rule.apply(obs, u);
    // 1 may gain on 0 only what 0 gains untowed: it keeps up and no more (towing nothing).
    CHECK(v + p.dt * (u[1].x - p.drag * v * v) == Approx(v - tow).margin(1e-9));
    // 0 keeps up with 1 untowed: it takes over the pull the string gave it.
    CHECK(v + p.dt * (u[0].x - p.drag * v * v) >= v + tow - 1e-9);
  }
  // A rope's tension is not a tow: with tension_tows off the tension changes nothing.
  ContactSpeedParams rope = p;
  rope.tension_tows = false;
  ContactSpeedRule rule(rope);
  std::vector<Vec2> u = {{0.0, p.u_d}, {p.u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(v + p.dt * (u[1].x - p.drag * v * v) == Approx(v).margin(1e-9));
}

// Two defenders on x, 0 at the origin and 1 at distance d, both thrusting at each other at ū_d,
// integrated with the Euler step the rule assumes (v̇ = u − C_D‖v‖v [T21 eq 1-3]); returns the
// smallest distance between their centres.
double closest_head_on(const ContactSpeedParams& p, double d, double v0, double v1, bool rule_on) {
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 0.0}, {v0, 0.0}}, {{d, 0.0}, {-v1, 0.0}}};
  ContactSpeedRule rule(p);
  double closest = d;
  for (int tick = 0; tick < 1000; ++tick) {
    std::vector<Vec2> u = {{p.u_d, 0.0}, {-p.u_d, 0.0}};
    if (rule_on) rule.apply(obs, u);
    for (int j = 0; j < 2; ++j) {
      AgentState& s = obs.defenders[static_cast<std::size_t>(j)];
      s.v += p.dt * (u[static_cast<std::size_t>(j)] - p.drag * norm(s.v) * s.v);
      s.r += p.dt * s.v;
    }
    closest = std::min(closest, distance(obs.defenders[0].r, obs.defenders[1].r));
  }
  return closest;
}

TEST_CASE("two defenders closing on each other stop before their discs touch",
          "[controllers][contact]") {
  const ContactSpeedParams p = params();
  // Margin: beyond it each may approach at v̄_d (sqrt(kPairBrakeShare·ū_d·g) = v̄_d at
  // g = 1/(kPairBrakeShare·C_D) = 10 m of gap, plus the stop gap and a tick at 2v̄_d).
  const double u_b = kPairBrakeShare * p.u_d;
  const double margin = defender_pair_margin(p);
  CHECK(margin == Approx(10.0 + kDefenderStopGap + 2.0 * p.v_d * p.dt).margin(1e-12));
  CHECK(contact_approach_bound(0.0, 0.5 * (margin - kDefenderStopGap - 2.0 * p.v_d * p.dt), 0.0,
                               u_b) == Approx(p.v_d).margin(1e-9));
  // One tick: defender 0 approaches at 5.5 m/s, defender 1 at 3 m/s, 4 m apart (gap 3 m). Each
  // is held to sqrt(kPairBrakeShare·ū_d·g), g the gap short of the stop gap after the tick
  // (2.58 m): 5.34 m/s, which binds defender 0 and not defender 1 (its command untouched).
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 0.0}, {5.5, 0.0}}, {{4.0, 0.0}, {-3.0, 0.0}}};
  std::vector<Vec2> u = {{p.u_d, 0.0}, {-p.u_d, 0.0}};
  ContactSpeedRule rule(p);
  rule.apply(obs, u);
  const double gap = 4.0 - 2.0 * p.rho_d - kDefenderStopGap - p.dt * 8.5;
  const double b = std::sqrt(u_b * gap);
  CHECK(b == Approx(5.34).margin(0.01));
  CHECK(contact_approach_bound(0.0, 0.5 * gap, 0.0, u_b) == Approx(b).margin(1e-12));
  CHECK(5.5 + p.dt * (u[0].x - p.drag * 5.5 * 5.5) == Approx(b).margin(1e-9));
  CHECK(u[1].x == -p.u_d);
  // Moving apart, or beyond the margin: untouched.
  obs.defenders = {{{0.0, 0.0}, {-6.0, 0.0}}, {{3.0, 0.0}, {6.0, 0.0}}};
  u = {{-p.u_d, 0.0}, {p.u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(u[0].x == -p.u_d);
  CHECK(u[1].x == p.u_d);
  obs.defenders = {{{0.0, 0.0}, {p.v_d, 0.0}},
                   {{2.0 * p.rho_d + margin + 0.01, 0.0}, {-p.v_d, 0.0}}};
  u = {{p.u_d, 0.0}, {-p.u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(u[0].x == p.u_d);
  CHECK(u[1].x == -p.u_d);
  // Whole approaches: head-on at v̄_d each from 30 m, one at v̄_d into one at rest, both driven
  // at each other all the way. Without the rule they meet; with it they stop short of contact.
  for (const auto& [v0, v1] : {std::pair{p.v_d, p.v_d}, std::pair{p.v_d, 0.0}}) {
    INFO("v0 " << v0 << " v1 " << v1);
    CHECK(closest_head_on(p, 30.0, v0, v1, false) < 2.0 * p.rho_d);
    const double closest = closest_head_on(p, 30.0, v0, v1, true);
    CHECK(closest > 2.0 * p.rho_d);
    CHECK(closest < 2.0 * p.rho_d + kDefenderStopGap + 0.05);
  }
}

TEST_CASE("a taut string's limit yields to a defender pair's", "[controllers][contact]") {
  const ContactSpeedParams p = params();
  // Defender 0 at the origin moving at 5 m/s along +x; its neighbour 1 on the same line 43.9 m
  // ahead (slack 0.1 m of R̄_s = 44 m) leaving at 7 m/s; defender 2 of another group 1.5 m ahead
  // of 0 at rest. The taut string asks 0 to keep up with 1 (≥ about 7 m/s), the pair limit asks it
  // to stop short of 2: no command meets both, and 0 brakes along the pair's normal with all of
  // ū_d instead of being driven into 2.
  Observation obs;
  obs.dt = p.dt;
  obs.defenders = {{{0.0, 0.0}, {5.0, 0.0}}, {{43.9, 0.0}, {7.0, 0.0}}, {{1.5, 0.0}, {0.0, 0.0}}};
  obs.strings = {make_link(0, 1)};
  std::vector<Vec2> u = {{0.0, 0.0}, {p.u_d, 0.0}, {0.0, 0.0}};
  ContactSpeedRule rule(p);
  rule.apply(obs, u);
  CHECK(u[0].x == Approx(-p.u_d));
  CHECK(u[0].y == Approx(0.0).margin(1e-9));
  // Without defender 2 the string's limit holds: 0 is driven along +x.
  obs.defenders.pop_back();
  u = {{0.0, 0.0}, {p.u_d, 0.0}};
  rule.apply(obs, u);
  CHECK(u[0].x > 0.0);
}
}  // namespace
}  // namespace stringnet
