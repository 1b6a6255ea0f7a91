// A user's own barrier model, registered by name and chosen by the scenario: "hinged", two rigid
// rods of length rope_slack·R̄_s/2 (R̄_s/2 by default), each a capsule of radius `thickness`,
// pinned to the two defenders' centres and to each other at a middle hinge: a barrier that can
// bend once. It is a chain of two links (traits link_chain: it bends off its chord, so the
// defenders sense its path and the loop judges it by breaches, as a rope), with no spring; the
// two rods alone limit the distance between the defenders (no distance joint). Each rod carries
// half the mass of the scenario's rope (rope_links·rope_link_mass/2) and the rope's damping.
//
// It registers "hinged", loads the barrier lab's rope scene (8 held_line defenders holding 7
// strings at 0.95 R̄_s, 20 pushing attackers driving into them for 30 s) with strings.model =
// "hinged" set as an override of the scenario document (the loader checks the name against the
// registry), runs it, and prints one line: crossings, largest stretch, peak tension, ticks in
// contact. Its peak tension (940 N, against the rope's 109 N in examples/barrier_lab.cpp) is the
// first impact's: two rigid rods pass an attacker's impulse to their joints within one substep,
// where the rope's 20 light links spread it.
//
//   custom_barrier [SCENARIO.json]
//
// Exit status 0 when strings were attached, no attacker crossed an unbroken string and no string
// grew beyond R̄_s by more than 1%; 1 otherwise; 2 on bad input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stringnet/physics/barrier_model.hpp"
#include "stringnet/physics/barrier_side.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

using namespace stringnet;
using namespace stringnet::physics;

namespace {

class HingedBarrier final : public Barrier {
 public:
  explicit HingedBarrier(const BarrierSite& site) {
    const StringDef& def = site.def;
    half_ = static_cast<float>(0.25 * def.rope_slack * def.max_length);  // half a rod [m]
    const double rod = 2.0 * static_cast<double>(half_);
    // The hinge on the chord's middle normal, at the rods' reach (on the chord when the chord is
    // as long as both rods, or longer: the joints then pull the defenders in).
    const Vec2 ra = from_b2(site.a->GetPosition()), rb = from_b2(site.b->GetPosition());
    const Vec2 chord = rb - ra;
    const double d = norm(chord);
    const Vec2 e = d > 1e-9 ? chord / d : Vec2{1.0, 0.0};
    const double lateral = std::sqrt(std::max(0.0, rod * rod - 0.25 * d * d));
    const Vec2 hinge = ra + 0.5 * chord + lateral * perp(e);
    const Vec2 va = from_b2(site.a->GetLinearVelocity()), vb = from_b2(site.b->GetLinearVelocity());

    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(-half_, 0.0f), b2Vec2(half_, 0.0f));
    edge.m_radius = static_cast<float>(def.thickness);
    const b2FixtureDef fd = barrier_fixture(&edge, site.string_id);  // attackers collide with it
    const double mass = 0.5 * def.rope_links * def.rope_link_mass;
    b2MassData md;
    md.mass = static_cast<float>(mass);
    md.center.SetZero();
    md.I = static_cast<float>(mass * rod * rod / 12.0);  // a thin rod
    const Vec2 ends[3] = {ra, hinge, rb};
    for (int k = 0; k < 2; ++k) {
      const Vec2 p0 = ends[k], p1 = ends[k + 1];
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      bd.allowSleep = false;
      bd.position = to_b2(0.5 * (p0 + p1));
      bd.angle = static_cast<float>(std::atan2(p1.y - p0.y, p1.x - p0.x));
      bd.linearVelocity = to_b2(va + (0.25 + 0.5 * k) * (vb - va));
      bd.linearDamping = static_cast<float>(def.rope_damping);
      bd.angularDamping = static_cast<float>(def.rope_damping);
      rods_[k] = site.world.CreateBody(&bd);
      rods_[k]->CreateFixture(&fd);
      rods_[k]->SetMassData(&md);
    }
    b2RevoluteJointDef jd;
    jd.collideConnected = false;
    auto pin = [&](int j, b2Body* x, b2Vec2 anchor_x, b2Body* y, b2Vec2 anchor_y) {
      jd.bodyA = x;
      jd.bodyB = y;
      jd.localAnchorA = anchor_x;
      jd.localAnchorB = anchor_y;
      jd.referenceAngle = y->GetAngle() - x->GetAngle();
      joints_[j] = site.world.CreateJoint(&jd);
    };
    pin(0, site.a, b2Vec2(0.0f, 0.0f), rods_[0], b2Vec2(-half_, 0.0f));
    pin(1, rods_[0], b2Vec2(half_, 0.0f), rods_[1], b2Vec2(-half_, 0.0f));  // the hinge
    pin(2, rods_[1], b2Vec2(half_, 0.0f), site.b, b2Vec2(0.0f, 0.0f));
  }

  // The largest of the three joints' forces.
  double tension(float inv_h) const override {
    double t = 0.0;
    for (const b2Joint* j : joints_)
      t = std::max(t, static_cast<double>(j->GetReactionForce(inv_h).Length()));
    return t;
  }
  // End a, the hinge (the two rods' ends averaged), end b.
  std::vector<Vec2> polyline() const override {
    return {point(0, -half_), 0.5 * (point(0, half_) + point(1, -half_)), point(1, half_)};
  }
  std::vector<Vec2> polyline_velocities() const override {
    return {velocity(0, -half_), 0.5 * (velocity(0, half_) + velocity(1, -half_)),
            velocity(1, half_)};
  }
  std::vector<const b2Body*> bodies() const override { return {rods_[0], rods_[1]}; }
  // Destroying the rods destroys the three joints.
  void destroy(b2World& world) override {
    for (b2Body*& rod : rods_) {
      world.DestroyBody(rod);
      rod = nullptr;
    }
  }

 private:
  Vec2 point(int k, float x) const { return from_b2(rods_[k]->GetWorldPoint(b2Vec2(x, 0.0f))); }
  Vec2 velocity(int k, float x) const {
    return from_b2(rods_[k]->GetLinearVelocityFromLocalPoint(b2Vec2(x, 0.0f)));
  }

  float half_ = 0.0f;
  b2Body* rods_[2] = {nullptr, nullptr};
  b2Joint* joints_[3] = {nullptr, nullptr, nullptr};
};

}  // namespace

int main(int argc, char** argv) try {
  const std::string path =
      argc > 1 ? argv[1]
               : std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/barrier_rope.json";
  // Registered before the scenario that names it is loaded.
  const std::optional<BarrierModel> hinged = register_barrier_model(
      "hinged", {.link_chain = true},
      [](const BarrierSite& site) { return std::make_unique<HingedBarrier>(site); });
  if (!hinged) return 1;
  Scenario sc;
  try {
    std::ifstream in(path);
    nlohmann::json doc = nlohmann::json::parse(in);
    apply_override(doc, "strings.model=\"hinged\"", path);
    sc = scenario_from_json(doc, path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }

  // As examples/barrier_lab.cpp: each attacker's side of each string's polyline after every
  // tick, the strings' lengths and tensions.
  Simulation sim(sc);
  World& w = sim.world();
  std::map<int, std::vector<int>> side;  // side[string id][attacker]: last side seen
  int crossings = 0, contact_ticks = 0, attached = 0;
  double stretch = -1.0, tension = 0.0;
  while (!sim.finished()) {
    sim.tick();
    const Observation& obs = sim.observation();
    for (const int id : w.strings()) {
      const std::vector<Vec2> line = w.string_polyline(id);
      auto [it, fresh] = side.try_emplace(id, obs.attackers.size(), 0);
      attached += fresh;
      for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
        const int now = barrier_side(line, obs.attackers[i].r).side;
        crossings += !fresh && crossed(it->second[i], now);
        it->second[i] = now;
      }
    }
    for (const StringLoad& l : sim.string_loads()) {
      stretch = std::max(stretch, l.length / sc.strings.max_length - 1.0);
      tension = std::max(tension, l.tension);
    }
    contact_ticks += !sim.string_contacts().empty();
  }
  const bool ok = sc.strings.model == *hinged && attached > 0 && crossings == 0 && stretch <= 0.01;
  std::printf(
      "%s with strings.model = %s: %s at t = %.1f s, %d strings, %d crossings, largest stretch "
      "%+.3f%%, peak tension %.1f N, %d ticks in contact: %s\n",
      sc.name.c_str(), barrier_model_name(sc.strings.model).c_str(), outcome_name(sim.outcome()),
      sim.time(), attached, crossings, 100.0 * stretch, tension, contact_ticks,
      ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
} catch (const std::exception& e) {  // a malformed file, ...
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
