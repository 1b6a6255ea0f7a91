// String barriers between two defenders: the `ideal` segment and the `rope` chain.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "world_impl.hpp"

namespace stringnet::physics::detail {

namespace {

b2Body* end_body(const Impl& w, int agent) { return w.agent(agent).body; }

b2FixtureDef barrier_fixture(const b2Shape* shape, int string_id) {
  b2FixtureDef fd;
  fd.shape = shape;
  fd.density = 0.0f;  // masses are set explicitly
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  fd.filter.categoryBits = barrier_bit;
  fd.filter.maskBits = attacker_bit;
  fd.userData.pointer = make_tag(Kind::barrier, string_id);
  return fd;
}

// The velocity an end disc will have after the coming substep if no constraint acts:
// v + h·F/m (Box2D integrates velocities first, then positions, with this same force).
Vec2 predicted_velocity(const Impl& w, int agent) {
  const Agent& a = w.agent(agent);
  return from_b2(a.body->GetLinearVelocity()) + (w.h / a.mass) * a.force;
}

}  // namespace

// `ideal`: R̄_s is a unilateral limit, ‖r_a − r_b‖ ≤ R̄_s (a b2DistanceJoint with min length 0 —
// Box2D clamps it to b2_linearSlop —, max length R̄_s and zero stiffness, i.e. limits only:
// since Box2D 2.4.1 zero stiffness turns the spring off, b2_distance_joint.cpp). The barrier itself
// is a two-sided edge of radius `thickness` on a kinematic body laid along the chord. A kinematic
// body has infinite mass for the contact solver: the attackers cannot push it, and the defenders
// feel no reaction from it (the ideal string is massless and its reaction on the defenders is
// neglected; the `rope` model is the one with reactions, mass and stretch).
void build_ideal(Impl& w, String& s) {
  b2Body* a = end_body(w, s.def.a);
  b2Body* b = end_body(w, s.def.b);

  b2DistanceJointDef jd;
  jd.bodyA = a;
  jd.bodyB = b;
  jd.localAnchorA.SetZero();
  jd.localAnchorB.SetZero();
  jd.minLength = 0.0f;
  jd.maxLength = static_cast<float>(s.def.max_length);
  jd.length = jd.maxLength;
  jd.stiffness = 0.0f;
  jd.damping = 0.0f;
  jd.collideConnected = true;  // the two defender discs still collide with each other
  s.limit = w.world.CreateJoint(&jd);

  b2BodyDef bd;
  bd.type = b2_kinematicBody;
  bd.allowSleep = false;
  s.segment = w.world.CreateBody(&bd);
  b2EdgeShape edge;
  edge.SetTwoSided(b2Vec2(-0.5f, 0.0f), b2Vec2(0.5f, 0.0f));
  edge.m_radius = static_cast<float>(s.def.thickness);
  const b2FixtureDef fd = barrier_fixture(&edge, s.id);
  b2Fixture* f = s.segment->CreateFixture(&fd);
  // b2Fixture::GetShape: "You can modify the child shape, however you should not change the
  // number of vertices": the edge's end points follow the chord length in place.
  s.edge = static_cast<b2EdgeShape*>(f->GetShape());
  update_ideal(w, s);
}

void update_ideal(Impl& w, String& s) {
  const Vec2 ra = from_b2(end_body(w, s.def.a)->GetPosition());
  const Vec2 rb = from_b2(end_body(w, s.def.b)->GetPosition());
  const Vec2 d = rb - ra;
  const double length = norm(d);
  const double angle =
      length > 1e-9 ? std::atan2(d.y, d.x) : static_cast<double>(s.segment->GetAngle());
  const float half = static_cast<float>(0.5 * length);
  s.edge->m_vertex1.Set(-half, 0.0f);
  s.edge->m_vertex2.Set(half, 0.0f);
  s.edge->m_vertex0 = s.edge->m_vertex1;
  s.edge->m_vertex3 = s.edge->m_vertex2;
  // SetTransform also refreshes the fixture's broad-phase box from the new end points.
  s.segment->SetTransform(to_b2(0.5 * (ra + rb)), static_cast<float>(angle));
  // Rigid motion of the chord over the substep: the midpoint's velocity and the chord's turn
  // rate ω = (d × Δv)/‖d‖². Its stretching is along the edge, where contacts have no friction.
  const Vec2 va = predicted_velocity(w, s.def.a);
  const Vec2 vb = predicted_velocity(w, s.def.b);
  const double omega = length > 1e-9 ? cross(d, vb - va) / (length * length) : 0.0;
  s.segment->SetLinearVelocity(to_b2(0.5 * (va + vb)));
  s.segment->SetAngularVelocity(static_cast<float>(omega));
}

namespace {

// Joint points p_0 = r_a, ..., p_N = r_b of a rope of N links of length ℓ laid between the two
// ends. Taut or over-long chord (d ≥ Nℓ): straight along the chord (if d > Nℓ the joints start
// stretched and Box2D pulls them in). Shorter chord: a zig-zag folded across the chord, every
// link exactly ℓ long and the lateral excursion at most ℓ (a sag would bulge up to ~Nℓ/2 out of
// line): N even, every link advances d/N; N odd, N−1 links zig-zag and the last one lies along
// the chord.
std::vector<Vec2> rope_layout(Vec2 ra, Vec2 rb, int n, double ell) {
  const Vec2 chord = rb - ra;
  const double d = norm(chord);
  const Vec2 e = d > 1e-9 ? chord / d : Vec2{1.0, 0.0};
  const Vec2 nrm = perp(e);
  std::vector<Vec2> p(static_cast<std::size_t>(n) + 1);
  const double rope = n * ell;
  if (d >= rope) {
    for (int k = 0; k <= n; ++k) p[static_cast<std::size_t>(k)] = ra + (k / double(n)) * chord;
    return p;
  }
  const int zig = n % 2 == 0 ? n : n - 1;  // links in the zig-zag
  const double ds = zig > 0 ? (n % 2 == 0 ? d / n : (d - ell) / zig) : 0.0;
  const double lateral = std::sqrt(std::max(0.0, ell * ell - ds * ds));
  for (int k = 0; k <= zig; ++k)
    p[static_cast<std::size_t>(k)] = ra + (k * ds) * e + (k % 2 == 1 ? lateral : 0.0) * nrm;
  if (zig < n) p[static_cast<std::size_t>(n)] = rb;  // the straight last link (N odd)
  return p;
}

}  // namespace

// `rope`: N links of length ℓ = rope_slack·R̄_s/N and mass rope_link_mass, each a thin rod
// (an edge capsule of radius `thickness`, so consecutive links overlap at the joints and leave
// no gap), joined end to end by revolute joints; the first and the last links are pinned to the
// defenders' centres by revolute joints. Attackers collide with the links; defenders and links
// do not. The rope alone limits the distance between its ends to Nℓ (no distance joint).
void build_rope(Impl& w, String& s) {
  b2Body* a = end_body(w, s.def.a);
  b2Body* b = end_body(w, s.def.b);
  const int n = s.def.rope_links;
  const double ell = s.def.rope_slack * s.def.max_length / n;
  s.link_length = ell;
  const Vec2 ra = from_b2(a->GetPosition());
  const Vec2 rb = from_b2(b->GetPosition());
  const Vec2 va = from_b2(a->GetLinearVelocity());
  const Vec2 vb = from_b2(b->GetLinearVelocity());
  const std::vector<Vec2> p = rope_layout(ra, rb, n, ell);

  const float half = static_cast<float>(0.5 * ell);
  b2EdgeShape edge;
  edge.SetTwoSided(b2Vec2(-half, 0.0f), b2Vec2(half, 0.0f));
  edge.m_radius = static_cast<float>(s.def.thickness);
  const b2FixtureDef fd = barrier_fixture(&edge, s.id);
  b2MassData md;
  md.mass = static_cast<float>(s.def.rope_link_mass);
  md.center.SetZero();
  md.I = static_cast<float>(s.def.rope_link_mass * ell * ell / 12.0);  // thin rod

  s.links.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const Vec2 p0 = p[static_cast<std::size_t>(k)];
    const Vec2 p1 = p[static_cast<std::size_t>(k) + 1];
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.allowSleep = false;
    bd.position = to_b2(0.5 * (p0 + p1));
    bd.angle = static_cast<float>(std::atan2(p1.y - p0.y, p1.x - p0.x));
    bd.linearVelocity = to_b2(va + ((k + 0.5) / n) * (vb - va));
    // Damping of the links (air drag on the rope): takes the whip out of a rope jerked taut.
    bd.linearDamping = static_cast<float>(s.def.rope_damping);
    bd.angularDamping = static_cast<float>(s.def.rope_damping);
    b2Body* link = w.world.CreateBody(&bd);
    link->CreateFixture(&fd);
    link->SetMassData(&md);
    s.links.push_back(link);
  }

  b2RevoluteJointDef jd;
  jd.collideConnected = false;
  auto pin = [&](b2Body* x, b2Vec2 anchor_x, b2Body* y, b2Vec2 anchor_y) {
    jd.bodyA = x;
    jd.bodyB = y;
    jd.localAnchorA = anchor_x;
    jd.localAnchorB = anchor_y;
    jd.referenceAngle = y->GetAngle() - x->GetAngle();
    w.world.CreateJoint(&jd);
  };
  pin(a, b2Vec2(0.0f, 0.0f), s.links.front(), b2Vec2(-half, 0.0f));
  for (int k = 0; k + 1 < n; ++k)
    pin(s.links[static_cast<std::size_t>(k)], b2Vec2(half, 0.0f),
        s.links[static_cast<std::size_t>(k) + 1], b2Vec2(-half, 0.0f));
  pin(s.links.back(), b2Vec2(half, 0.0f), b, b2Vec2(0.0f, 0.0f));
}

void destroy_string(Impl& w, String& s) {
  if (s.limit != nullptr) w.world.DestroyJoint(s.limit);
  if (s.segment != nullptr) w.world.DestroyBody(s.segment);
  // Destroying a link destroys the revolute joints attached to it, the end pins included.
  for (b2Body* link : s.links) w.world.DestroyBody(link);
  s.limit = nullptr;
  s.segment = nullptr;
  s.edge = nullptr;
  s.links.clear();
}

// The rope's joint points: the ends of consecutive links averaged (they coincide up to the
// joints' stretch), the first and last link's outer ends.
std::vector<Vec2> rope_polyline(const String& s) {
  const float half = static_cast<float>(0.5 * s.link_length);
  std::vector<Vec2> p;
  p.reserve(s.links.size() + 1);
  p.push_back(from_b2(s.links.front()->GetWorldPoint(b2Vec2(-half, 0.0f))));
  for (std::size_t k = 0; k + 1 < s.links.size(); ++k) {
    const Vec2 x = from_b2(s.links[k]->GetWorldPoint(b2Vec2(half, 0.0f)));
    const Vec2 y = from_b2(s.links[k + 1]->GetWorldPoint(b2Vec2(-half, 0.0f)));
    p.push_back(0.5 * (x + y));
  }
  p.push_back(from_b2(s.links.back()->GetWorldPoint(b2Vec2(half, 0.0f))));
  return p;
}

}  // namespace stringnet::physics::detail
