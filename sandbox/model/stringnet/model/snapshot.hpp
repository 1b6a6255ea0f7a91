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
  int group = -1;              // defenders: group id; attackers: identified swarm id (-1: none)
  std::optional<Phase> phase;  // defenders: own group's phase (none outside a group);
                               // attackers: none (a phase is a defender group's)
};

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
  int swarm = -1;              // assigned swarm id
  bool closed = false;         // Closed-StringNet formed
  Vec2 formation_center;       // r_df [m]
};

struct Snapshot {
  double t = 0.0;
  std::vector<AgentSnapshot> agents;  // attackers first (by id), then defenders (by id)
  std::vector<StringLink> strings;
  std::vector<SwarmSnapshot> swarms;
  std::vector<GroupSnapshot> groups;
};

}  // namespace stringnet
