// The World: discs moving as damped double integrators on Box2D, string barriers, contacts.
#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <numbers>

#include "stringnet/model/fnv.hpp"
#include "stringnet/model/limits.hpp"
#include "world_impl.hpp"

namespace stringnet::physics {

// The limits table states Box2D's constants (docs/scenario-format.md "Limits"): they must be the
// engine's.
static_assert(static_cast<float>(limits::kBox2dLinearSlop) == b2_linearSlop);
static_assert(static_cast<float>(limits::kBox2dMaxTranslation) == b2_maxTranslation);

namespace detail {

Impl::Impl(const WorldDef& d)
    : def(d), h(d.dt / static_cast<double>(d.substeps)), world(b2Vec2(0.0f, 0.0f)) {
  // Agents are under drag and control forces all the time: sleeping would buy nothing and
  // would freeze a disc whose control is momentarily zero.
  world.SetAllowSleeping(false);
}

const Agent& Impl::agent(int id) const {
  assert(id >= 0 && id < static_cast<int>(agents.size()) && "unknown agent id");
  return agents[static_cast<std::size_t>(id)];
}

String& Impl::string(int id) {
  auto it = strings.find(id);
  assert(it != strings.end() && "unknown or cut string id");
  return it->second;
}

const String& Impl::string(int id) const {
  auto it = strings.find(id);
  assert(it != strings.end() && "unknown or cut string id");
  return it->second;
}

// v' = u − C_D‖v‖v [T21 eq (1)-(3)]: the force m·u − m·C_D‖v‖v, with v read at this substep.
void Impl::apply_forces() {
  const double c_d = def.drag;
  for (Agent& a : agents) {
    const Vec2 v = from_b2(a.body->GetLinearVelocity());
    const double speed = std::sqrt(norm2(v));
    const Vec2 force = a.mass * (a.u - c_d * speed * v);  // [N]
    a.body->ApplyForceToCenter(to_b2(force), false);
  }
}

// Reads the touching contacts after a substep (never inside a Box2D callback).
void Impl::gather_contacts() {
  for (b2Contact* c = world.GetContactList(); c != nullptr; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const std::uintptr_t ta = c->GetFixtureA()->GetUserData().pointer;
    const std::uintptr_t tb = c->GetFixtureB()->GetUserData().pointer;
    const Kind ka = tag_kind(ta);
    const Kind kb = tag_kind(tb);
    if (ka == Kind::agent && kb == Kind::agent) {
      const int i = tag_id(ta);
      const int j = tag_id(tb);
      agent_contacts.push_back({std::min(i, j), std::max(i, j)});
    } else if ((ka == Kind::barrier && kb == Kind::agent) ||
               (ka == Kind::agent && kb == Kind::barrier)) {
      b2WorldManifold m;
      c->GetWorldManifold(&m);
      const int string_id = tag_id(ka == Kind::barrier ? ta : tb);
      const int agent_id = tag_id(ka == Kind::agent ? ta : tb);
      const b2Manifold* manifold = c->GetManifold();
      double impulse = 0.0;  // the normal impulses the solver applied in this substep [N·s]
      for (int k = 0; k < manifold->pointCount; ++k) impulse += manifold->points[k].normalImpulse;
      barrier_contacts.push_back({string_id, agent_id, from_b2(m.points[0]), impulse});
    }
  }
}

// One entry per (string, attacker) and per pair of agents, in increasing order: the first one
// met (earliest substep, then Box2D's contact order, which is deterministic) gives the point,
// the normal impulses of all substeps are summed.
void Impl::finish_contacts() {
  std::stable_sort(barrier_contacts.begin(), barrier_contacts.end(),
                   [](const BarrierContact& x, const BarrierContact& y) {
                     return x.string_id != y.string_id ? x.string_id < y.string_id
                                                       : x.agent < y.agent;
                   });
  std::size_t n = 0;
  for (const BarrierContact& c : barrier_contacts) {
    if (n > 0 && barrier_contacts[n - 1].string_id == c.string_id &&
        barrier_contacts[n - 1].agent == c.agent)
      barrier_contacts[n - 1].normal_impulse += c.normal_impulse;
    else
      barrier_contacts[n++] = c;
  }
  barrier_contacts.resize(n);
  std::sort(agent_contacts.begin(), agent_contacts.end(),
            [](const AgentContact& x, const AgentContact& y) {
              return x.a != y.a ? x.a < y.a : x.b < y.b;
            });
  agent_contacts.erase(std::unique(agent_contacts.begin(), agent_contacts.end(),
                                   [](const AgentContact& x, const AgentContact& y) {
                                     return x.a == y.a && x.b == y.b;
                                   }),
                       agent_contacts.end());
}

// Tension after the substep; a string above its break tension for its break duration breaks
// (is destroyed) and is listed in `broken`.
void Impl::load_strings() {
  const float inv_h = static_cast<float>(1.0 / h);
  for (auto it = strings.begin(); it != strings.end();) {
    String& s = it->second;
    s.tension = s.barrier->tension(inv_h);
    s.overload = s.tension > s.def.break_tension ? s.overload + h : 0.0;
    // "for break_duration": the substeps above it add up to the duration (up to rounding)
    if (s.overload > 0.0 && s.overload >= s.def.break_duration - 1e-9 * h) {
      s.barrier->destroy(world);
      broken.push_back({it->first, s.tension});
      it = strings.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace detail

struct World::Impl : detail::Impl {
  using detail::Impl::Impl;
};

World::World(const WorldDef& def) {
  assert(def.dt > 0.0 && def.substeps >= 1 && def.drag >= 0.0);
  assert(def.velocity_iterations >= 1 && def.position_iterations >= 0);
  impl_ = std::make_unique<Impl>(def);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

int World::add_disc(const DiscDef& def) {
  assert(def.radius > 0.0 && def.mass > 0.0 && def.u_max >= 0.0);
  detail::Impl& w = *impl_;
  const int id = static_cast<int>(w.agents.size());

  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = detail::to_b2(def.position);
  bd.linearVelocity = detail::to_b2(def.velocity);
  bd.fixedRotation = true;  // discs do not spin: the agent model is a point mass
  bd.allowSleep = false;
  b2Body* body = w.world.CreateBody(&bd);

  b2CircleShape circle;
  circle.m_radius = static_cast<float>(def.radius);
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = static_cast<float>(def.mass / (std::numbers::pi * def.radius * def.radius));
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  fd.filter.categoryBits = def.team == Team::attacker ? detail::attacker_bit : detail::defender_bit;
  fd.filter.maskBits = def.team == Team::attacker
                           ? (detail::attacker_bit | detail::defender_bit | detail::barrier_bit)
                           : (detail::attacker_bit | detail::defender_bit);
  fd.userData.pointer = detail::make_tag(detail::Kind::agent, id);
  body->CreateFixture(&fd);
  // The density gives m only up to float rounding of π r²: set the mass exactly.
  b2MassData md;
  md.mass = static_cast<float>(def.mass);
  md.center.SetZero();
  md.I = 0.0f;
  body->SetMassData(&md);

  detail::Agent a;
  a.body = body;
  a.team = def.team;
  a.mass = static_cast<double>(body->GetMass());
  a.u_max = def.u_max;
  w.agents.push_back(a);
  return id;
}

int World::num_agents() const { return static_cast<int>(impl_->agents.size()); }

int World::attach_string(const StringDef& def) {
  detail::Impl& w = *impl_;
  assert(def.a != def.b && "a string joins two different defenders");
  assert(w.agent(def.a).team == Team::defender && w.agent(def.b).team == Team::defender);
  assert(def.max_length > 0.0 && def.thickness > 0.0);
  assert(def.break_tension > 0.0 && def.break_duration >= 0.0);
  const int id = w.next_string_id++;
  detail::String s;
  s.id = id;
  s.def = def;
  const BarrierFactory build = detail::barrier_factory(def.model);
  assert(build && "a string's model is a handle of the barrier-model registry");
  s.barrier = build(BarrierSite{w.world, w.agent(def.a).body, w.agent(def.b).body, s.def, id});
  w.strings.emplace(id, std::move(s));
  return id;
}

void World::cut_string(int string_id) {
  detail::Impl& w = *impl_;
  w.string(string_id).barrier->destroy(w.world);
  w.strings.erase(string_id);
}

bool World::has_string(int string_id) const { return impl_->strings.count(string_id) != 0; }

std::vector<int> World::strings() const {
  std::vector<int> ids;
  ids.reserve(impl_->strings.size());
  for (const auto& [id, s] : impl_->strings) ids.push_back(id);
  return ids;
}

std::pair<int, int> World::string_ends(int string_id) const {
  const detail::String& s = impl_->string(string_id);
  return {s.def.a, s.def.b};
}

double World::string_chord(int string_id) const {
  const detail::String& s = impl_->string(string_id);
  return distance(position(s.def.a), position(s.def.b));
}

std::vector<Vec2> World::string_polyline(int string_id) const {
  return impl_->string(string_id).barrier->polyline();
}

std::vector<Vec2> World::string_polyline_velocities(int string_id) const {
  return impl_->string(string_id).barrier->polyline_velocities();
}

double World::string_length(int string_id) const {
  const std::vector<Vec2> p = string_polyline(string_id);
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) length += distance(p[k], p[k + 1]);
  return length;
}

double World::string_tension(int string_id) const { return impl_->string(string_id).tension; }

const std::vector<BrokenString>& World::broken_strings() const { return impl_->broken; }

void World::set_control(int agent, Vec2 u) {
  assert(is_finite(u) && "control must be finite");
  detail::Impl& w = *impl_;
  assert(agent >= 0 && agent < static_cast<int>(w.agents.size()) && "unknown agent id");
  detail::Agent& a = w.agents[static_cast<std::size_t>(agent)];
  if (a.inert) return;
  // ‖u‖ ≤ ū [T21 eq (3)] (the square root only when clamping: this runs for every agent)
  const double n2 = norm2(u);
  if (n2 <= a.u_max * a.u_max) {
    a.u = u;
    return;
  }
  a.u = u * (a.u_max / std::sqrt(n2));
  // The rescaled vector can come out an ulp above ū; shrink it until ‖u‖ ≤ ū holds exactly as
  // computed (the summary's max control and the invariant checks compare with ū itself).
  while (norm(a.u) > a.u_max) a.u *= 1.0 - 0x1.0p-52;
}

Vec2 World::control(int agent) const { return impl_->agent(agent).u; }

void World::make_inert(int agent) {
  detail::Impl& w = *impl_;
  assert(agent >= 0 && agent < static_cast<int>(w.agents.size()) && "unknown agent id");
  detail::Agent& a = w.agents[static_cast<std::size_t>(agent)];
  a.inert = true;
  a.u = {};
  a.body->SetLinearVelocity(b2Vec2_zero);
  a.body->SetEnabled(false);
}

bool World::inert(int agent) const { return impl_->agent(agent).inert; }

void World::step() {
  detail::Impl& w = *impl_;
  w.barrier_contacts.clear();
  w.agent_contacts.clear();
  w.broken.clear();
  const float h = static_cast<float>(w.h);
  for (int k = 0; k < w.def.substeps; ++k) {
    w.apply_forces();
    for (auto& [id, s] : w.strings) s.barrier->update();
    w.world.Step(h, w.def.velocity_iterations, w.def.position_iterations);
    w.gather_contacts();
    w.load_strings();
  }
  w.finish_contacts();
  ++w.steps;
}

double World::time() const { return static_cast<double>(impl_->steps) * impl_->def.dt; }
std::int64_t World::steps() const { return impl_->steps; }

Vec2 World::position(int agent) const {
  return detail::from_b2(impl_->agent(agent).body->GetPosition());
}

Vec2 World::velocity(int agent) const {
  return detail::from_b2(impl_->agent(agent).body->GetLinearVelocity());
}

AgentState World::state(int agent) const { return {position(agent), velocity(agent)}; }

const std::vector<BarrierContact>& World::barrier_contacts() const {
  return impl_->barrier_contacts;
}
const std::vector<AgentContact>& World::agent_contacts() const { return impl_->agent_contacts; }

namespace {

// FNV-1a (model/fnv.hpp) of the bodies' float bits, low byte first.
struct Fnv1a {
  std::uint64_t value = kFnvOffsetBasis;
  void add(float x) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    for (int i = 0; i < 4; ++i)
      value = fnv1a_byte(value, static_cast<unsigned char>((bits >> (8 * i)) & 0xffu));
  }
  void add(const b2Body* b) {
    add(b->GetPosition().x);
    add(b->GetPosition().y);
    add(b->GetAngle());
    add(b->GetLinearVelocity().x);
    add(b->GetLinearVelocity().y);
    add(b->GetAngularVelocity());
  }
};

}  // namespace

std::uint64_t World::state_hash() const {
  Fnv1a f;
  for (const detail::Agent& a : impl_->agents) f.add(a.body);
  for (const auto& [id, s] : impl_->strings)
    for (const b2Body* body : s.barrier->bodies()) f.add(body);
  return f.value;
}

}  // namespace stringnet::physics

// Box2D's profile clock, stopped (docs/benchmarks.md "Box2D's profile clock"). Box2D 2.4.1 times
// every step and every island's solve for b2Profile with b2Timer, which reads the clock
// (gettimeofday) at each Reset and GetMilliseconds. Agents never sleep and seldom touch, so each
// disc is an island of its own, and at 1000 v 1000 reading the clock was half of the step (0.64
// → 0.30 ms per tick without it). Nothing here reads b2Profile (`--profile` has its own clocks).
// The library calls these three through its PLT, so the program's definitions take the place of its
// own (ELF symbol interposition); b2Profile then reads 0 ms. The simulation does not depend on
// them.
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
