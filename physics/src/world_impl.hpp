#pragma once
// Private to physics/: the state behind stringnet::physics::World. The public API speaks in agent
// and string ids; Box2D pointers leave this folder only to a barrier model's physics, through
// the plug-in header stringnet/physics/barrier_model.hpp.
#include <box2d/box2d.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "stringnet/physics/barrier_model.hpp"
#include "stringnet/physics/world.hpp"

namespace stringnet::physics::detail {

// Collision categories. Discs collide with discs; barriers (the ideal segment, the rope links)
// collide with attackers only, so defenders move freely through their own nets.
inline constexpr std::uint16_t attacker_bit = 0x0001;
inline constexpr std::uint16_t defender_bit = 0x0002;
inline constexpr std::uint16_t barrier_bit = 0x0004;

// Fixture user data: (id << 2) | kind, so a contact names the agent or the string it touches.
enum class Kind : std::uintptr_t { none = 0, agent = 1, barrier = 2 };
inline std::uintptr_t make_tag(Kind kind, int id) {
  return (static_cast<std::uintptr_t>(id) << 2) | static_cast<std::uintptr_t>(kind);
}
inline Kind tag_kind(std::uintptr_t tag) { return static_cast<Kind>(tag & 3u); }
inline int tag_id(std::uintptr_t tag) { return static_cast<int>(tag >> 2); }

using physics::from_b2;
using physics::to_b2;

struct Agent {
  b2Body* body = nullptr;
  Team team = Team::attacker;
  double mass = 1.0;   // m [kg]
  double u_max = 1.0;  // ū [m/s²]
  Vec2 u;              // clamped control [m/s²]
  bool inert = false;  // out of play (World::make_inert): no control, no contacts
};

struct String {
  int id = -1;
  StringDef def;
  std::unique_ptr<Barrier> barrier;  // its model's physics (barrier_model.hpp)
  double tension = 0.0;              // after the last substep [N]
  double overload = 0.0;             // how long the tension has stayed above break_tension [s]
};

struct Impl {
  explicit Impl(const WorldDef& d);

  WorldDef def;
  double h = 0.01;  // substep length dt/substeps [s]
  b2World world;
  std::vector<Agent> agents;      // by agent id
  std::map<int, String> strings;  // by string id (ordered: deterministic iteration)
  int next_string_id = 0;
  std::int64_t steps = 0;
  std::vector<BarrierContact> barrier_contacts;
  std::vector<AgentContact> agent_contacts;
  std::vector<BrokenString> broken;  // strings broken during the last step

  const Agent& agent(int id) const;
  String& string(int id);
  const String& string(int id) const;

  void apply_forces();
  void gather_contacts();
  void finish_contacts();
  /// Reads every string's tension after a substep and breaks the overloaded ones.
  void load_strings();
};

// The built-in barrier models' physics (string_barrier.cpp), registered by
// barrier_registry.cpp.
std::unique_ptr<Barrier> build_ideal(const BarrierSite& site);
std::unique_ptr<Barrier> build_elastic(const BarrierSite& site);
std::unique_ptr<Barrier> build_rope(const BarrierSite& site);

/// The factory of a registered model (barrier_registry.cpp).
BarrierFactory barrier_factory(BarrierModel model);

}  // namespace stringnet::physics::detail
