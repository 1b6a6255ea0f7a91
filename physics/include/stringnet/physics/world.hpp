#pragma once
// The physics layer: the only code of the project that includes Box2D.
//
// A World owns one b2World with no gravity. Agents are dynamic discs moving as damped double
// integrators, r' = v, v' = u − C_D‖v‖v [T21 eq (1)-(3)]: every (sub)step the world applies the
// force m·u − m·C_D‖v‖v to each disc, with ‖u‖ ≤ ū (the control is clamped here: the speed bound
// v̄ = sqrt(ū/C_D) then emerges from the drag, there is no velocity clamp).
//
// String barriers join two defenders:
//  - `ideal`: a Box2D distance joint (min length 0, max length R̄_s, no spring) plus a thin
//    collision rod along the chord between the two defenders, which attackers cannot pass. The
//    rod is a light dynamic body pinned to one defender and sliding through the other, laid onto
//    the chord every substep: an attacker pushing it pushes the defenders, which hold it back
//    with their own mass and thrust (the string itself is massless and does not stretch);
//  - `elastic`: the same rod, and a spring–damper beyond the rest length (the chord at attach
//    time) with stiffness k and damping ratio ζ, up to the hard limit R̄_s;
//  - `rope`:  a chain of small links joined by revolute joints (mass and stretch), pinned to the
//    two defenders; attackers collide with the links and pull on the defenders through them. The
//    rope alone limits the distance (no distance joint); its stretch falls as 1/substeps², use
//    WorldDef::substeps = 4 for ≤ 1% under heavy loads (docs/benchmarks.md "Physics").
// These are the built-in models of the barrier-model registry (barrier_model.hpp), where a
// program registers its own by name, with its traits and its Box2D physics.
// Every string may break: when its tension stays above a break tension for a duration.
// Collision filtering: discs collide with discs; barriers collide with attackers only.
// Nothing outside physics/ sees a Box2D pointer (but a registered barrier model's physics):
// agents and strings are integer ids.
// Contacts are collected after each step (never state changes inside a Box2D callback).
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "stringnet/model/observation.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet::physics {

/// The defaults are the scenario's (model/scenario.hpp), the one place of these numbers.
struct WorldDef {
  double dt = Scenario{}.dt;           // tick length [s]
  double drag = Scenario{}.drag;       // C_D [1/m]
  int substeps = Scenario{}.substeps;  // Box2D steps per tick, each of dt/substeps
  int velocity_iterations = Scenario{}.velocity_iterations;  // Box2D solver iterations
  int position_iterations = Scenario{}.position_iterations;
};

struct DiscDef {
  Team team = Team::attacker;
  Vec2 position;        // [m]
  Vec2 velocity;        // [m/s]
  double radius = 0.5;  // [m]
  double mass = 1.0;    // [kg]
  double u_max = 1.0;   // ū [m/s²]: controls are clamped to this norm
};

/// The defaults are the scenario's StringParams (model/scenario.hpp).
struct StringDef {
  int a = -1;  // defender agent ids (World ids, see add_disc)
  int b = -1;
  double max_length = StringParams{}.max_length;  // R̄_s [m]
  BarrierModel model = StringParams{}.model;      // a handle of the registry (barrier_model.hpp)
  double thickness = StringParams{}.thickness;    // collision radius of the barrier [m]
  int rope_links = StringParams{}.rope_links;     // rope only
  double rope_link_mass = StringParams{}.rope_link_mass;  // [kg], rope only
  double rope_slack = StringParams{}.rope_slack;          // rope length / max_length, rope only
  double rope_damping = StringParams{}.rope_damping;      // link damping [1/s], rope only
  double stiffness = StringParams{}.stiffness;            // k [N/m], elastic only (> 0)
  double damping_ratio = StringParams{}.damping_ratio;    // ζ of the spring–damper, elastic only
  // The string breaks when its tension stays above break_tension [N] for break_duration [s]
  // (0: the first substep above it); StringParams' unset break_tension is infinity here.
  double break_tension = std::numeric_limits<double>::infinity();
  double break_duration = StringParams{}.break_duration;
};

/// An attacker touching a string barrier during the last step (in any of its substeps); one per
/// (string, attacker), sorted by string id then agent id.
struct BarrierContact {
  int string_id = -1;
  int agent = -1;               // World agent id of the attacker
  Vec2 point;                   // contact point [m] (the first substep's)
  double normal_impulse = 0.0;  // normal impulse on the attacker over the step [N·s]
};

/// A string the World broke during the last step.
struct BrokenString {
  int string_id = -1;
  double tension = 0.0;  // its tension at the substep it broke [N]
};

/// Two agents touching during the last step (any substep); a < b, sorted, one per pair.
struct AgentContact {
  int a = -1;
  int b = -1;
};

class World {
 public:
  explicit World(const WorldDef& def);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Adds a disc; returns its agent id (0, 1, 2, ... in creation order).
  int add_disc(const DiscDef& def);
  int num_agents() const;

  /// Attaches a string between two defenders; returns a string id that is never reused.
  int attach_string(const StringDef& def);
  /// Cuts (destroys) a string. Cutting an unknown or cut id is a programmer error (asserts).
  void cut_string(int string_id);
  bool has_string(int string_id) const;
  /// Ids of the strings attached now, in increasing order.
  std::vector<int> strings() const;
  /// End agents of a string (a, b) as given at attach time.
  std::pair<int, int> string_ends(int string_id) const;
  /// Distance between the two end discs' centres [m].
  double string_chord(int string_id) const;
  /// Polyline of the barrier (2 points for `ideal`: the two defender centres; links + 1 for
  /// `rope`: the joint points, from end a to end b) [m].
  std::vector<Vec2> string_polyline(int string_id) const;
  /// Velocities of string_polyline's points [m/s]: the two defenders' (ideal, elastic), the
  /// links' at their joint points (rope).
  std::vector<Vec2> string_polyline_velocities(int string_id) const;
  /// Length of the string [m]: the polyline's length, so the chord (ideal, elastic), the links'
  /// path (rope, its stretch included).
  double string_length(int string_id) const;
  /// Tension after the last step [N], from Box2D's joint reaction forces at its last substep:
  /// the distance joint's pull (ideal: the limit at R̄_s; elastic: the spring and the limit),
  /// the largest joint force along the chain (rope).
  double string_tension(int string_id) const;
  /// Strings broken during the last step (their tension stayed above break_tension for
  /// break_duration), in the order they broke: already destroyed (has_string is false).
  const std::vector<BrokenString>& broken_strings() const;

  /// Sets the control acceleration of an agent for the next step; clamped to ‖u‖ ≤ ū.
  void set_control(int agent, Vec2 u);
  /// The clamped control that will be (was) applied.
  Vec2 control(int agent) const;
  /// Takes an agent out of play for good: its velocity and control become zero and its body is
  /// disabled (no contacts with agents or strings; it stays where it is, and set_control has no
  /// effect on it any more).
  void make_inert(int agent);
  bool inert(int agent) const;

  /// Advances the world by dt (in `substeps` Box2D steps), applying drag and control forces,
  /// then gathers contacts, reads the strings' tensions and breaks the overloaded ones.
  void step();

  double time() const;
  std::int64_t steps() const;
  Vec2 position(int agent) const;
  Vec2 velocity(int agent) const;
  AgentState state(int agent) const;

  const std::vector<BarrierContact>& barrier_contacts() const;
  const std::vector<AgentContact>& agent_contacts() const;

  /// FNV-1a hash over every body's position, angle and velocity bits (float bit patterns):
  /// agents in id order, then each string's bodies (segment or links) in string-id order.
  /// The determinism check.
  std::uint64_t state_hash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The version of the Box2D library linked in ("2.4.1").
const char* box2d_version();

}  // namespace stringnet::physics
