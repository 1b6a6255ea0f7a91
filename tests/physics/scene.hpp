#pragma once
// Shared set-ups for the physics tests (plain API, no Box2D).
#include "stringnet/physics/barrier_side.hpp"
#include "stringnet/physics/world.hpp"

namespace stringnet::physics::test {

// The project's parameters [T21 §V-A, code]: ū_a = 7.2, ū_d = 22.14, C_D = 0.2, dt = 0.01.
inline constexpr double u_attacker = 7.2;
inline constexpr double u_defender = 22.14;
inline constexpr double drag = 0.2;
inline constexpr double dt = 0.01;

inline WorldDef world_def(int substeps = 1) {
  WorldDef d;
  d.dt = dt;
  d.drag = drag;
  d.substeps = substeps;
  return d;
}

inline DiscDef attacker(Vec2 r, Vec2 v = {}) {
  DiscDef d;
  d.team = Team::attacker;
  d.position = r;
  d.velocity = v;
  d.u_max = u_attacker;
  return d;
}

inline DiscDef defender(Vec2 r, Vec2 v = {}, double mass = 1.0) {
  DiscDef d;
  d.team = Team::defender;
  d.position = r;
  d.velocity = v;
  d.mass = mass;
  d.u_max = u_defender;
  return d;
}

}  // namespace stringnet::physics::test
