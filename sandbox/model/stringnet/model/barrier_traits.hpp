#pragma once
// The handle of a barrier model and its traits: what the loop, the controllers and the loader
// ask about a string's model (StringParams::model, model/scenario.hpp). The models themselves,
// their names and their Box2D physics are the barrier-model registry's
// (physics/barrier_model.hpp).

namespace stringnet {

/// What a barrier model is, physically: every question the code outside the model's own physics
/// asks about it (the rod's use as the barrier line, the sensed rope paths, the contact speed
/// rule, the loader's checks). Each registered model declares its traits
/// (physics/barrier_model.hpp); the predicates below read them.
struct BarrierTraits {
  /// The barrier is one straight collision rod laid along the chord between the two defenders
  /// (ideal, elastic): the chord is the barrier line and the string's length is the chord.
  bool collision_rod = false;
  /// The string is a chain of rigid links (rope): it bends and sags off its chord, its path and
  /// length are the links' polyline, and its ends reach apart up to the links' total length
  /// rope_slack·R̄_s.
  bool link_chain = false;
  /// The string pulls its ends with a spring–damper beyond its rest length (elastic; it needs
  /// strings.stiffness > 0); the other models pull only at their hard limit.
  bool spring = false;
  friend constexpr bool operator==(const BarrierTraits&, const BarrierTraits&) = default;
};

/// A barrier model: the handle of a model registered by name (physics/barrier_model.hpp), its
/// index in the registry and its traits, so that the questions asked per tick and per contact
/// are a read, not a look-up. The built-in models are the constants below (the first three
/// rows of the registry; their names are in model/names.hpp); a program's own models get their
/// handles from physics::register_barrier_model() (or physics::find_barrier_model() by name). A
/// default-constructed handle names no model (the World asserts on it): StringParams' default is
/// BarrierModel::ideal.
struct BarrierModel {
  int index = 0;
  BarrierTraits traits;
  static const BarrierModel ideal, elastic, rope;
  friend constexpr bool operator==(const BarrierModel&, const BarrierModel&) = default;
};
inline constexpr BarrierModel BarrierModel::ideal{0, {.collision_rod = true}};
inline constexpr BarrierModel BarrierModel::elastic{1, {.collision_rod = true, .spring = true}};
inline constexpr BarrierModel BarrierModel::rope{2, {.link_chain = true}};

/// BarrierTraits::collision_rod of the model.
constexpr bool has_collision_rod(BarrierModel m) { return m.traits.collision_rod; }
/// BarrierTraits::link_chain of the model.
constexpr bool is_link_chain(BarrierModel m) { return m.traits.link_chain; }
/// BarrierTraits::spring of the model.
constexpr bool has_spring(BarrierModel m) { return m.traits.spring; }

}  // namespace stringnet
