#pragma once
// The state the defender team's stages and phases share: a group's state (controller memory) and
// the team's parameters.
#include <optional>
#include <vector>

#include "stringnet/model/observation.hpp"
#include "stringnet/model/phase.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

/// When a group entered each of its phases.
struct PhaseStart {
  Phase phase = Phase::gathering;
  double t = 0.0;  // [s]
};

/// The state of one defender group (controller memory).
struct DefenderGroup {
  int id = 0;
  Phase phase = Phase::gathering;
  std::vector<int> members;  // defender ids in Open-StringNet order: member l takes slot l
  std::optional<int> swarm;  // assigned swarm id (none: no swarm)
  // Virtual formation centre r_df with the agents' dynamics [T21 eq 13], and heading φ. While
  // gathering: the line's centre and heading, at rest (nothing moves them until seeking).
  Vec2 r_df, v_df;
  double phi = 0.0, phi_dot = 0.0;
  // Gathering.
  std::vector<Vec2> gather_slots;    // ξ^g per member
  std::vector<bool> gather_handoff;  // member switched from bang-bang to the tracking law
  double gather_start = 0.0, gather_deadline = 0.0;  // [s]
  bool regathered = false;  // the line was re-planned near the swarm (regather): avoid its circle
  bool restring = false;    // cut the group's strings this tick (the re-planned line re-attaches)
  // Stall rule (phase_stall.cpp): the smallest progress measure since the phase (or enclosing
  // stage) began, and when it was last improved.
  std::optional<double> progress_best;  // [m] (none: not measured yet)
  double progress_t = 0.0;              // [s]
  // Enclosing / herding.
  int enclose_stage = 1;         // 1: semicircle (Open-StringNet), 2: circle (Closed-StringNet)
  double rho_sn = 0.0;           // ρ_sn,k [m]
  double phi_e = 0.0;            // θ^{e*}_df,k: φ at the start of enclosing [rad]
  bool closed = false;           // closing string attached
  std::optional<int> safe_area;  // ς(k) (none: not chosen yet)
  double herd_start = 0.0;       // [s]
  Vec2 hold_point;               // where a done group's net holds [m]
  std::vector<PhaseStart> timeline;
};

/// A group whose net is closed: its closing string is attached, or it herds (or holds) the swarm
/// in the closed net [T21 §III-D].
inline bool net_closed(const DefenderGroup& g) { return net_closed(g.closed, g.phase); }

/// A closed net that encloses an area (a polygon of 3 defenders or more): it holds the attackers
/// inside it and traps the defenders of other groups inside it.
inline bool net_holds(const DefenderGroup& g) { return net_closed(g) && g.members.size() >= 3; }

/// The team's parameters, copied from the scenario (the team does not refer to it after
/// construction) and derived from it by defender_team_params(); no field has a default of its own.
struct DefenderTeamParams {
  HerdingParams h;
  StringParams strings;  // R̄_s and the attach rule
  double drag = 0.0;     // C_D [1/m]
  double dt = 0.0;       // [s]
  double u_d = 0.0;      // ū_d [m/s²]
  double v_d = 0.0;      // v̄_d [m/s]
  double u_a = 0.0;      // ū_a [m/s²]
  double v_a = 0.0;      // v̄_a [m/s]
  double rho_d = 0.0;    // ρ_d [m]
  double R_s = 0.0;      // R̄_s [m]
  DiscArea protected_area;
  std::vector<DiscArea> safe_areas;
  int num_attackers = 0, num_defenders = 0;
  // Derived.
  double spacing = 0.0;   // line slot spacing [m]
  double u_gather = 0.0;  // along-track bound of the gathering bang-bang [m/s²]
  double u_df = 0.0;      // ū^s1_df = ū^s2_df [m/s²]
  double v_df = 0.0;      // v̄^s_df [m/s]
  double k1_df = 0.0;     // centre gains (seeking) [1/s², 1/s]
  double k2_df = 0.0;
  double u_rot = 0.0;         // rotational share of the seeking budget [m/s²]
  double u_track_seek = 0.0;  // ū1 + ū2 in seeking [m/s²]
  double u_h = 0.0;           // ū^h1_df [m/s²]
};

/// The parameters of a team for the scenario, with the derived ones.
DefenderTeamParams defender_team_params(const Scenario& s);

}  // namespace stringnet
