#pragma once
// Private to physics/: the state behind stringnet::physics::World. Box2D pointers never leave
// this folder; the public API speaks in agent and string ids.
#include <box2d/box2d.h>

#include <cstdint>
#include <map>
#include <vector>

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

inline b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
inline Vec2 from_b2(b2Vec2 v) { return {static_cast<double>(v.x), static_cast<double>(v.y)}; }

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
  // ideal: the limit ‖r_a − r_b‖ ≤ R̄_s; elastic: also the spring beyond the rest length
  b2DistanceJoint* limit = nullptr;
  // ideal, elastic: the collision capsule, a light dynamic rod carrying a two-sided edge of
  // radius `thickness` from end a to end b, pinned at a and sliding through b
  b2Body* segment = nullptr;
  b2EdgeShape* edge = nullptr;  // the segment's shape, owned by its fixture (updated in place)
  // rope: the links (dynamic bodies, each an edge capsule) from end a to end b, and the
  // revolute joints from the pin at a through the link joints to the pin at b
  std::vector<b2Body*> links;
  std::vector<b2Joint*> joints;
  double link_length = 0.0;       // ℓ [m]
  double rest_length = 0.0;       // elastic: L_0, the chord at attach time [m]
  float spring_stiffness = 0.0f;  // elastic: k [N/m] and c [N·s/m] of the distance joint
  float spring_damping = 0.0f;
  bool spring_on = false;  // elastic: the spring acts (chord beyond L_0)
  double tension = 0.0;    // after the last substep [N]
  double overload = 0.0;   // how long the tension has stayed above break_tension [s]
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

// String barriers (string_barrier.cpp).
void build_elastic(Impl& w, String& s);
void build_ideal(Impl& w, String& s);
void build_rope(Impl& w, String& s);
void destroy_string(Impl& w, String& s);
/// Lays an ideal or elastic barrier's rod onto the chord between its defenders (its pose, length
/// and mass distribution; its velocity is the solver's); switches an elastic string's spring on
/// beyond its rest length only (a string pulls, it never pushes).
void update_capsule(Impl& w, String& s);
/// The tension of a string after the last substep [N]: the distance joint's reaction (ideal,
/// elastic), the largest joint force along the chain (rope).
double string_tension(const Impl& w, const String& s);
std::vector<Vec2> rope_polyline(const String& s);
std::vector<Vec2> rope_polyline_velocities(const String& s);

}  // namespace stringnet::physics::detail
