#pragma once
// The barrier-model registry: name → traits and physics. A barrier model is Box2D-level by
// nature (its bodies, fixtures and joints live in the World's b2World), so this plug-in header,
// unlike world.hpp, includes Box2D. The built-in models `ideal`, `elastic` and `rope`
// (physics/src/string_barrier.cpp) are registered under their handles BarrierModel::ideal,
// ::elastic, ::rope (model/barrier_traits.hpp) and names (model/names.hpp) by the same add as a
// program's own; a program registers its model with register_barrier_model() before it loads
// a scenario that names it (strings.model). Example: examples/custom_barrier.cpp.
#include <box2d/box2d.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stringnet/model/barrier_traits.hpp"
#include "stringnet/model/vec2.hpp"
#include "stringnet/physics/world.hpp"

namespace stringnet::physics {

/// What a barrier is built on, at World::attach_string (valid during the factory's call: keep the
/// bodies, copy what you need of `def`).
struct BarrierSite {
  b2World& world;
  b2Body* a = nullptr;  // the disc of end a (StringDef::a)
  b2Body* b = nullptr;  // the disc of end b
  const StringDef& def;
  int string_id = -1;  // give its fixtures barrier_fixture(shape, string_id)
};

/// One string's physics, made by its model's factory when the string is attached and owned by
/// the World until the string is cut or breaks. It may keep the end bodies of its site (they
/// outlive it).
class Barrier {
 public:
  virtual ~Barrier() = default;
  /// Before every substep, before Box2D steps (the rod of `ideal` and `elastic` is laid onto the
  /// chord here). Default: nothing.
  virtual void update() {}
  /// The tension after the last substep [N], from Box2D's joint reactions; `inv_h` is
  /// 1/substep length (b2Joint::GetReactionForce's argument). The World breaks the string when
  /// this stays above StringDef::break_tension for break_duration.
  virtual double tension(float inv_h) const = 0;
  /// The barrier's polyline from end a to end b [m] (World::string_polyline); its length is the
  /// string's length (World::string_length).
  virtual std::vector<Vec2> polyline() const = 0;
  /// The velocities of polyline()'s points [m/s].
  virtual std::vector<Vec2> polyline_velocities() const = 0;
  /// The bodies it created, in a fixed order: World::state_hash hashes them.
  virtual std::vector<const b2Body*> bodies() const = 0;
  /// Destroys what it created in `world` (bodies and joints), when the string is cut or breaks.
  virtual void destroy(b2World& world) = 0;
};

/// Builds one string's barrier in site.world.
using BarrierFactory = std::function<std::unique_ptr<Barrier>(const BarrierSite& site)>;

/// Registers a model under `name` with its traits (what the loop, the controllers and the
/// loader ask about it) and its physics; returns its handle (set it as StringParams::model or
/// StringDef::model), or nothing (and nothing changed) when the name is taken or empty, or
/// `build` is empty.
std::optional<BarrierModel> register_barrier_model(const std::string& name, BarrierTraits traits,
                                                   BarrierFactory build);

/// The model registered under `name`; nothing when unknown.
std::optional<BarrierModel> find_barrier_model(const std::string& name);

/// The name of a registered model.
std::string barrier_model_name(BarrierModel model);

/// The registered names, built-ins first (in the order of model/names.hpp).
std::vector<std::string> barrier_model_names();

/// "a | b | c" of barrier_model_names(), for messages and help texts.
std::string barrier_model_names_list();

// Helpers for a model's physics.

/// A fixture definition for a barrier's shape: massless (set the body's mass explicitly),
/// frictionless, colliding with the attackers only, and tagged with the string's id so that
/// World::barrier_contacts reports the attackers touching it.
b2FixtureDef barrier_fixture(const b2Shape* shape, int string_id);

inline b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
inline Vec2 from_b2(b2Vec2 v) { return {static_cast<double>(v.x), static_cast<double>(v.y)}; }

}  // namespace stringnet::physics
