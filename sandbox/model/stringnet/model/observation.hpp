#pragma once
// What controllers see and what they write: plain arrays indexed by agent id.
// Controllers never see Box2D; they read an Observation and write Commands.
#include <string>
#include <vector>

#include "stringnet/model/vec2.hpp"

namespace stringnet {

enum class Team { attacker, defender };
inline const char* team_name(Team t) { return t == Team::attacker ? "attacker" : "defender"; }

/// State of one disc agent. Ids are indices into the scenario's position lists.
struct AgentState {
  Vec2 r;  // position [m]
  Vec2 v;  // velocity [m/s]
};

/// A string barrier between two defenders (a < b).
struct StringLink {
  int a = -1;
  int b = -1;
  bool operator==(const StringLink&) const = default;
  auto operator<=>(const StringLink&) const = default;
};
inline StringLink make_link(int i, int j) { return i < j ? StringLink{i, j} : StringLink{j, i}; }

/// The observation handed to every controller each tick (sensed by the central system around P:
/// every attacker's position and velocity, the defenders' own states, the attached strings).
struct Observation {
  double t = 0.0;                       // simulated time [s]
  double dt = 0.0;                      // tick length [s]
  std::vector<AgentState> attackers;    // by attacker id
  std::vector<AgentState> defenders;    // by defender id
  std::vector<StringLink> strings;      // attached strings, sorted
  std::vector<double> string_tensions;  // [N] each string's tension after the last step, as in
                                        // `strings` (sensed at its ends; may be empty)
  std::vector<std::vector<Vec2>> string_paths;  // [m] a rope's polyline from a to b (its joint
                                                // points), as in `strings`; empty: the chord
  std::vector<std::vector<Vec2>> string_path_velocities;  // [m/s] the velocities of
                                                          // string_paths' points (a rope's links
                                                          // at its joint points), as in `strings`
  std::vector<bool> attacker_active;  // false once an attacker is out of play (breached or
                                      // captured)
};

/// A defender's request to capture an attacker: the loop grants it when the defender is within
/// the capture distance (capture_distance(), scenario.hpp) of an attacker in play.
struct CaptureRequest {
  int attacker = -1;
  int defender = -1;
};

/// What the controllers write: accelerations (clamped to ū by the loop) and string requests.
struct Commands {
  std::vector<Vec2> u_attackers;        // [m/s²] by attacker id
  std::vector<Vec2> u_defenders;        // [m/s²] by defender id
  std::vector<StringLink> attach;       // strings the defenders want attached (the loop applies
                                        // the attach rule; a request that fails it waits)
  std::vector<StringLink> cut;          // strings to cut
  std::vector<CaptureRequest> capture;  // captures the defenders request (the loop decides)
  void clear_requests() {
    attach.clear();
    cut.clear();
    capture.clear();
  }
};

}  // namespace stringnet
