// String barriers between two defenders: the `ideal` and `elastic` strings (a collision rod along
// the chord) and the `rope` chain, the built-in barrier models (barrier_model.hpp).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "world_impl.hpp"

namespace stringnet::physics {

b2FixtureDef barrier_fixture(const b2Shape* shape, int string_id) {
  b2FixtureDef fd;
  fd.shape = shape;
  fd.density = 0.0f;  // masses are set explicitly
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  fd.filter.categoryBits = detail::barrier_bit;
  fd.filter.maskBits = detail::attacker_bit;
  fd.userData.pointer = detail::make_tag(detail::Kind::barrier, string_id);
  return fd;
}

}  // namespace stringnet::physics

namespace stringnet::physics::detail {

namespace {

// Mass of the collision rod of an ideal or elastic string [kg]. The string itself is massless;
// the rod needs a mass to be a dynamic body, whose contacts the solver resolves together with
// its joints to the defenders (the push of an attacker reaches them, and they hold it back).
// The rod's inertia rides on the defenders, so it is kept light against the discs (1 kg):
// measured on the paper run, the defenders' largest speed is 1.0018 v̄_d at 0.05 kg and
// 1.0151 v̄_d at 0.2 kg. A lighter rod is stopped less firmly by the iterative solver: an
// attacker hitting it head-on at v̄_a (tests/physics/test_barrier.cpp, dt = 0.01 s) penetrates
// 12.4 cm at 0.05 kg, 6.7 cm at 0.2 kg (0.6 m of radii: no tunnelling).
constexpr double rod_mass = 0.05;

// The distance joint between the two defenders: the limit ‖r_a − r_b‖ ≤ R̄_s (min length 0 —
// Box2D clamps it to b2_linearSlop —, max length R̄_s). Without stiffness it is limits only
// (Box2D 2.4.1 b2_distance_joint.cpp: zero stiffness turns the spring off); with stiffness, a
// spring–damper towards `rest` between the limits.
b2DistanceJoint* make_limit(const BarrierSite& site, double rest) {
  b2DistanceJointDef jd;
  jd.bodyA = site.a;
  jd.bodyB = site.b;
  jd.localAnchorA.SetZero();
  jd.localAnchorB.SetZero();
  jd.minLength = 0.0f;
  jd.maxLength = static_cast<float>(site.def.max_length);
  jd.length = static_cast<float>(rest);
  jd.stiffness = 0.0f;
  jd.damping = 0.0f;
  jd.collideConnected = true;  // the two defender discs still collide with each other
  return static_cast<b2DistanceJoint*>(site.world.CreateJoint(&jd));
}

// An `ideal` or `elastic` string: the distance joint between the defenders and the collision
// rod along their chord.
class RodBarrier final : public Barrier {
 public:
  RodBarrier(const BarrierSite& site, b2DistanceJoint* limit)
      : a_(site.a), b_(site.b), limit_(limit) {}

  // The collision rod: a dynamic body of mass `rod_mass` whose origin is pinned to defender a's
  // centre (a revolute joint) and whose x axis passes through defender b's centre (a wheel joint
  // without spring: b slides freely along the axis, the string's length is free). It carries a
  // two-sided edge of radius `thickness` from a to b, laid onto the chord before every substep.
  // An attacker pushing the rod pushes both defenders through these joints, in the same solve,
  // with their finite masses and thrusts: a moving string shoves an attacker only as hard as its
  // defenders can (a kinematic rod, of infinite mass, shoved attackers up to 10 v̄_a when two of
  // them pinched it; docs/method.md "Speed bounds in contact").
  void build_rod(const BarrierSite& site) {
    b2Body* a = a_;
    b2Body* b = b_;
    thickness_ = site.def.thickness;
    const Vec2 d = from_b2(b->GetPosition()) - from_b2(a->GetPosition());
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.allowSleep = false;
    // Continuous collision against the (non-bullet) attacker discs: the penetration stays at the
    // solver's target depth instead of one tick of relative travel.
    bd.bullet = true;
    bd.position = a->GetPosition();
    bd.angle = static_cast<float>(std::atan2(d.y, d.x));
    segment_ = site.world.CreateBody(&bd);
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(0.0f, 0.0f), b2Vec2(1.0f, 0.0f));
    edge.m_radius = static_cast<float>(site.def.thickness);
    const b2FixtureDef fd = barrier_fixture(&edge, site.string_id);
    b2Fixture* f = segment_->CreateFixture(&fd);
    // b2Fixture::GetShape: "You can modify the child shape, however you should not change the
    // number of vertices": the edge's end point follows the chord length in place.
    edge_ = static_cast<b2EdgeShape*>(f->GetShape());

    b2RevoluteJointDef pin;
    pin.bodyA = a;
    pin.bodyB = segment_;
    pin.localAnchorA.SetZero();
    pin.localAnchorB.SetZero();
    pin.collideConnected = false;
    site.world.CreateJoint(&pin);
    b2WheelJointDef slide;
    slide.bodyA = segment_;
    slide.bodyB = b;
    slide.localAnchorA.SetZero();
    slide.localAnchorB.SetZero();
    slide.localAxisA.Set(1.0f, 0.0f);
    slide.collideConnected = false;
    site.world.CreateJoint(&slide);
    update();
    // It starts with the chord's rigid motion: its origin moves with a, it turns at the chord's
    // rate ω = (d × Δv)/‖d‖² (b slides along it), so its centre moves at v_a + ω × d/2. From then
    // on its velocity is the solver's (resetting it every substep would feed it momentum that
    // the joints pass on to the defenders).
    const Vec2 va = from_b2(a->GetLinearVelocity());
    const Vec2 vb = from_b2(b->GetLinearVelocity());
    const double d2 = norm2(d);
    const double omega = d2 > 1e-18 ? cross(d, vb - va) / d2 : 0.0;
    segment_->SetLinearVelocity(to_b2(va + (0.5 * omega) * perp(d)));
    segment_->SetAngularVelocity(static_cast<float>(omega));
  }

  // `elastic`: the spring–damper of the distance joint beyond `rest` [N/m, N·s/m].
  void set_spring(double rest, float stiffness, float damping) {
    spring_ = true;
    rest_length_ = rest;
    spring_stiffness_ = stiffness;
    spring_damping_ = damping;
  }

  // Lays the rod onto the chord between its defenders (its pose, length and mass distribution;
  // its velocity is the solver's); switches an elastic string's spring on beyond its rest length
  // only (a string pulls, it never pushes).
  void update() override {
    const Vec2 ra = from_b2(a_->GetPosition());
    const Vec2 rb = from_b2(b_->GetPosition());
    const Vec2 d = rb - ra;
    const double length = norm(d);
    const double angle =
        length > 1e-9 ? std::atan2(d.y, d.x) : static_cast<double>(segment_->GetAngle());
    edge_->m_vertex2.Set(static_cast<float>(length), 0.0f);
    edge_->m_vertex3 = edge_->m_vertex2;
    // A uniform rod from a to b; b2MassData::I is about the body origin (a): m l²/12 about the
    // centre plus m (ℓ/2)² (a floor on l keeps the inertia about the centre positive).
    const double l = std::max(length, 2.0 * thickness_);
    b2MassData md;
    md.mass = static_cast<float>(rod_mass);
    md.center.Set(static_cast<float>(0.5 * length), 0.0f);
    md.I = static_cast<float>(rod_mass * (l * l / 12.0 + 0.25 * length * length));
    segment_->SetMassData(&md);
    // SetTransform also refreshes the fixture's broad-phase box from the new end point.
    segment_->SetTransform(to_b2(ra), static_cast<float>(angle));
    if (!spring_) return;
    // A string pulls, it never pushes: the spring acts beyond L_0 only. Switching it off also
    // drops its accumulated impulse (SetLength), which Box2D would otherwise warm-start with.
    const bool on = length > rest_length_;
    if (on == spring_on_) return;
    spring_on_ = on;
    limit_->SetStiffness(on ? spring_stiffness_ : 0.0f);
    limit_->SetDamping(on ? spring_damping_ : 0.0f);
    if (!on) limit_->SetLength(static_cast<float>(rest_length_));
  }

  // F = (impulse + lower − upper)/h along u = (r_b − r_a)/‖r_b − r_a‖, applied to b: a pull
  // on b towards a is a tension.
  double tension(float inv_h) const override {
    const Vec2 u = unit(from_b2(b_->GetPosition()) - from_b2(a_->GetPosition()));
    return std::max(0.0, -dot(from_b2(limit_->GetReactionForce(inv_h)), u));
  }

  // The chord: the two defender centres.
  std::vector<Vec2> polyline() const override {
    return {from_b2(a_->GetPosition()), from_b2(b_->GetPosition())};
  }
  std::vector<Vec2> polyline_velocities() const override {
    return {from_b2(a_->GetLinearVelocity()), from_b2(b_->GetLinearVelocity())};
  }

  std::vector<const b2Body*> bodies() const override { return {segment_}; }

  void destroy(b2World& world) override {
    world.DestroyJoint(limit_);
    // Destroying a body destroys the joints attached to it: the rod's pin and slide.
    world.DestroyBody(segment_);
    limit_ = nullptr;
    segment_ = nullptr;
    edge_ = nullptr;
  }

 private:
  b2Body* a_;
  b2Body* b_;
  // ideal: the limit ‖r_a − r_b‖ ≤ R̄_s; elastic: also the spring beyond the rest length
  b2DistanceJoint* limit_;
  b2Body* segment_ = nullptr;      // the collision rod
  b2EdgeShape* edge_ = nullptr;    // the rod's shape, owned by its fixture (updated in place)
  double thickness_ = 0.0;         // the edge's radius [m]
  bool spring_ = false;            // elastic
  double rest_length_ = 0.0;       // elastic: L_0, the chord at attach time [m]
  float spring_stiffness_ = 0.0f;  // elastic: k [N/m] and c [N·s/m] of the distance joint
  float spring_damping_ = 0.0f;
  bool spring_on_ = false;  // elastic: the spring acts (chord beyond L_0)
};

}  // namespace

// `ideal`: R̄_s is a unilateral limit, ‖r_a − r_b‖ ≤ R̄_s, with no spring; the barrier is the
// collision rod along the chord. The string is massless and does not stretch.
std::unique_ptr<Barrier> build_ideal(const BarrierSite& site) {
  auto s = std::make_unique<RodBarrier>(site, make_limit(site, site.def.max_length));
  s->build_rod(site);
  return s;
}

// `elastic`: a spring–damper string. Its rest length L_0 is the chord at attach time (a string
// tied taut between the two defenders); below L_0 it is slack, beyond it pulls with
// k (ℓ − L_0) + c ℓ', up to the hard limit R̄_s. c = 2 ζ sqrt(k m_ab), m_ab = m_a m_b/(m_a + m_b)
// the pair's reduced mass (b2LinearStiffness at the frequency sqrt(k/m_ab)/2π).
std::unique_ptr<Barrier> build_elastic(const BarrierSite& site) {
  assert(site.def.stiffness > 0.0 && site.def.damping_ratio >= 0.0);
  const double chord = distance(from_b2(site.a->GetPosition()), from_b2(site.b->GetPosition()));
  const double rest = std::min(chord, site.def.max_length);
  auto s = std::make_unique<RodBarrier>(site, make_limit(site, rest));
  const double ma = static_cast<double>(site.a->GetMass());
  const double mb = static_cast<double>(site.b->GetMass());
  const double hz =
      std::sqrt(site.def.stiffness * (ma + mb) / (ma * mb)) / (2.0 * std::numbers::pi);
  float stiffness = 0.0f, damping = 0.0f;
  b2LinearStiffness(stiffness, damping, static_cast<float>(hz),
                    static_cast<float>(site.def.damping_ratio), site.a, site.b);
  s->set_spring(rest, stiffness, damping);
  s->build_rod(site);
  return s;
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

// A `rope`: the links (dynamic bodies, each an edge capsule) from end a to end b, and the
// revolute joints from the pin at a through the link joints to the pin at b.
class RopeBarrier final : public Barrier {
 public:
  explicit RopeBarrier(double link_length) : link_length_(link_length) {}

  std::vector<b2Body*>& links() { return links_; }
  std::vector<b2Joint*>& joints() { return joints_; }

  // The largest joint force along the chain.
  double tension(float inv_h) const override {
    double t = 0.0;
    for (const b2Joint* j : joints_)
      t = std::max(t, static_cast<double>(j->GetReactionForce(inv_h).Length()));
    return t;
  }

  // The rope's joint points: the ends of consecutive links averaged (they coincide up to the
  // joints' stretch), the first and last link's outer ends.
  std::vector<Vec2> polyline() const override {
    const float half = static_cast<float>(0.5 * link_length_);
    std::vector<Vec2> p;
    p.reserve(links_.size() + 1);
    p.push_back(from_b2(links_.front()->GetWorldPoint(b2Vec2(-half, 0.0f))));
    for (std::size_t k = 0; k + 1 < links_.size(); ++k) {
      const Vec2 x = from_b2(links_[k]->GetWorldPoint(b2Vec2(half, 0.0f)));
      const Vec2 y = from_b2(links_[k + 1]->GetWorldPoint(b2Vec2(-half, 0.0f)));
      p.push_back(0.5 * (x + y));
    }
    p.push_back(from_b2(links_.back()->GetWorldPoint(b2Vec2(half, 0.0f))));
    return p;
  }

  // The velocities of the rope's joint points, as polyline()'s points: each link's velocity at
  // its end points, consecutive links' averaged.
  std::vector<Vec2> polyline_velocities() const override {
    const float half = static_cast<float>(0.5 * link_length_);
    auto at = [](const b2Body* link, b2Vec2 local) {
      return from_b2(link->GetLinearVelocityFromLocalPoint(local));
    };
    std::vector<Vec2> v;
    v.reserve(links_.size() + 1);
    v.push_back(at(links_.front(), b2Vec2(-half, 0.0f)));
    for (std::size_t k = 0; k + 1 < links_.size(); ++k)
      v.push_back(0.5 *
                  (at(links_[k], b2Vec2(half, 0.0f)) + at(links_[k + 1], b2Vec2(-half, 0.0f))));
    v.push_back(at(links_.back(), b2Vec2(half, 0.0f)));
    return v;
  }

  std::vector<const b2Body*> bodies() const override { return {links_.begin(), links_.end()}; }

  void destroy(b2World& world) override {
    // Destroying a body destroys the joints attached to it: the revolute joints, the end pins
    // included.
    for (b2Body* link : links_) world.DestroyBody(link);
    links_.clear();
    joints_.clear();
  }

 private:
  double link_length_;  // ℓ [m]
  std::vector<b2Body*> links_;
  std::vector<b2Joint*> joints_;
};

}  // namespace

// `rope`: N links of length ℓ = rope_slack·R̄_s/N and mass rope_link_mass, each a thin rod
// (an edge capsule of radius `thickness`, so consecutive links overlap at the joints and leave
// no gap), joined end to end by revolute joints; the first and the last links are pinned to the
// defenders' centres by revolute joints. Attackers collide with the links; defenders and links
// do not. The rope alone limits the distance between its ends to Nℓ (no distance joint).
std::unique_ptr<Barrier> build_rope(const BarrierSite& site) {
  const StringDef& def = site.def;
  assert(def.rope_links >= 1 && def.rope_link_mass > 0.0 && def.rope_slack > 0.0);
  b2Body* a = site.a;
  b2Body* b = site.b;
  const int n = def.rope_links;
  const double ell = def.rope_slack * def.max_length / n;
  auto s = std::make_unique<RopeBarrier>(ell);
  std::vector<b2Body*>& links = s->links();
  const Vec2 ra = from_b2(a->GetPosition());
  const Vec2 rb = from_b2(b->GetPosition());
  const Vec2 va = from_b2(a->GetLinearVelocity());
  const Vec2 vb = from_b2(b->GetLinearVelocity());
  const std::vector<Vec2> p = rope_layout(ra, rb, n, ell);

  const float half = static_cast<float>(0.5 * ell);
  b2EdgeShape edge;
  edge.SetTwoSided(b2Vec2(-half, 0.0f), b2Vec2(half, 0.0f));
  edge.m_radius = static_cast<float>(def.thickness);
  const b2FixtureDef fd = barrier_fixture(&edge, site.string_id);
  b2MassData md;
  md.mass = static_cast<float>(def.rope_link_mass);
  md.center.SetZero();
  md.I = static_cast<float>(def.rope_link_mass * ell * ell / 12.0);  // thin rod

  links.reserve(static_cast<std::size_t>(n));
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
    bd.linearDamping = static_cast<float>(def.rope_damping);
    bd.angularDamping = static_cast<float>(def.rope_damping);
    b2Body* link = site.world.CreateBody(&bd);
    link->CreateFixture(&fd);
    link->SetMassData(&md);
    links.push_back(link);
  }

  b2RevoluteJointDef jd;
  jd.collideConnected = false;
  auto pin = [&](b2Body* x, b2Vec2 anchor_x, b2Body* y, b2Vec2 anchor_y) {
    jd.bodyA = x;
    jd.bodyB = y;
    jd.localAnchorA = anchor_x;
    jd.localAnchorB = anchor_y;
    jd.referenceAngle = y->GetAngle() - x->GetAngle();
    s->joints().push_back(site.world.CreateJoint(&jd));
  };
  pin(a, b2Vec2(0.0f, 0.0f), links.front(), b2Vec2(-half, 0.0f));
  for (int k = 0; k + 1 < n; ++k)
    pin(links[static_cast<std::size_t>(k)], b2Vec2(half, 0.0f),
        links[static_cast<std::size_t>(k) + 1], b2Vec2(-half, 0.0f));
  pin(links.back(), b2Vec2(half, 0.0f), b, b2Vec2(0.0f, 0.0f));
  return s;
}

}  // namespace stringnet::physics::detail
