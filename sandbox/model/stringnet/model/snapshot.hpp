#pragma once
// A snapshot of the simulation for logging and rendering: plain data, no Box2D.
// The recorder writes it to trajectory.csv / strings.csv; the renderer draws it;
// `stringnet render` rebuilds it from the logs.
#include <optional>
#include <vector>

#include "stringnet/model/observation.hpp"
#include "stringnet/model/phase.hpp"

namespace stringnet {

struct AgentSnapshot {
  int id = 0;
  Team team = Team::attacker;
  Vec2 r, v, u;                // position [m], velocity [m/s], applied control [m/s²]
  std::optional<int> group;    // defenders: group id; attackers: identified swarm id (none:
                               // outside every group, in no identified swarm)
  std::optional<Phase> phase;  // defenders: own group's phase (none outside a group);
                               // attackers: none (a phase is a defender group's)
  bool captured = false;       // attackers: captured (trajectory.csv phase "captured")
};

/// The `phase` column of trajectory.csv for a captured attacker (docs/outputs.md).
inline constexpr const char* kCapturedPhase = "captured";
/// The `phase` column of trajectory.csv for an agent: kCapturedPhase for a captured attacker,
/// else its phase, empty when it has none (an attacker, a defender outside a group).
inline const char* logged_phase(const AgentSnapshot& a) {
  if (a.captured) return kCapturedPhase;
  return a.phase ? phase_name(*a.phase) : "";
}

/// An identified swarm of attackers (drawn as a red dashed circle).
struct SwarmSnapshot {
  int id = 0;
  Vec2 center;          // r_ac,k: centroid of the convex hull [m]
  double radius = 0.0;  // ρ_ac,k = max ‖r_ai − r_ac,k‖ [m]
  int size = 0;
};

/// A defender group (an Open- or Closed-StringNet).
struct GroupSnapshot {
  int id = 0;
  Phase phase = Phase::gathering;
  std::vector<int> defenders;  // in Open-StringNet order
  std::optional<int> swarm;    // assigned swarm id (none: no swarm)
  bool closed = false;         // Closed-StringNet formed
  Vec2 formation_center;       // r_df [m]
};

/// The load on a string at the snapshot's time (World::string_length, World::string_tension).
struct StringLoad {
  double length = 0.0;   // [m]
  double tension = 0.0;  // [N]
};

struct Snapshot {
  double t = 0.0;
  std::vector<AgentSnapshot> agents;  // attackers first (by id), then defenders (by id)
  std::vector<StringLink> strings;
  std::vector<StringLoad> string_loads;  // per strings[k] (empty when not known)
  std::vector<SwarmSnapshot> swarms;
  std::vector<GroupSnapshot> groups;
};

}  // namespace stringnet
