#pragma once
// What the defender team's source files share (an internal header): the helpers on a group and on
// the observation.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "control_constants.hpp"
#include "stringnet/controllers/defender_team.hpp"
#include "stringnet/controllers/formations.hpp"
#include "stringnet/controllers/potentials.hpp"
#include "stringnet/model/terminal_speed.hpp"

namespace stringnet {

inline constexpr double pi = std::numbers::pi;

/// Index of defender j in the group's line order, or -1.
inline int slot_of(const DefenderGroup& g, int j) {
  for (std::size_t l = 0; l < g.members.size(); ++l)
    if (g.members[l] == j) return static_cast<int>(l);
  return -1;
}

inline bool has_string(const Observation& obs, int a, int b) {
  const StringLink l = make_link(a, b);
  return std::binary_search(obs.strings.begin(), obs.strings.end(), l);
}

/// Brakes to rest: u = Ω_ū(C_D‖v‖v − k v), k = kBrakeGain.
inline Vec2 brake(const AgentState& s, double drag, double u_max) {
  return saturate(drag * norm(s.v) * s.v - kBrakeGain * s.v, u_max);
}

}  // namespace stringnet
