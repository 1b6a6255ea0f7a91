#pragma once
// Interception of stray attackers: who intercepts which stray, and how it flies (docs/method.md
// "Interception"). After T23 (Chipade & Panagou, T-RO 2023, §III-B, §III-C): attackers that
// DBSCAN leaves unclustered (noise, or groups of fewer than m_pts) are intercepted one to one by
// defenders taken from the end of a line ("terminal defenders", T23 rs-MIQCQP, eq 13), the
// defender with the least time to capture first [T23 eq 3-6, C^int]. T23's allocation is a
// MIQCQP with a collision cost; ours is greedy (below) and has no collision term.
#include <limits>
#include <optional>
#include <vector>

#include "stringnet/model/observation.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

class SpatialGrid;

/// The time a defender at r_d flying at speed v_d needs to meet an attacker at r_a moving at the
/// constant velocity v_a: the smallest τ ≥ 0 with ‖r_a + v_a τ − r_d‖ = v_d τ (the time-optimal
/// bounded-speed intercept, acceleration phase neglected); +∞ when the attacker outruns it.
double time_to_intercept(Vec2 r_d, Vec2 r_a, Vec2 v_a, double v_d);

/// Where that intercept happens, r_a + v_a τ; r_a itself when τ is infinite (pure pursuit).
Vec2 intercept_point(Vec2 r_d, Vec2 r_a, Vec2 v_a, double v_d);

/// A stray attacker to intercept.
struct StrayAttacker {
  int attacker = 0;
  double distance_to_p = 0.0;  // ‖r_a − r_P‖ − ρ_P: the priority (nearest to P first) [m]
};

/// Defenders a source can give: free defenders, or a group's spare members.
struct InterceptorSource {
  std::optional<int> group;  // the group they come from (none: free defenders)
  std::vector<int> members;  // defender ids (a group's in line order)
  int spare = 0;             // how many it can give
  bool ends_only = false;    // only its first or last member can go (an open line, T23)
  int rank = 0;              // sources of a lower rank are used first
};

struct InterceptorAssignment {
  int attacker = 0;
  int defender = 0;
  std::optional<int> group;                                      // the source's group
  double t_intercept = std::numeric_limits<double>::infinity();  // [s]
};

/// Greedy allocation: the strays in order of distance to P (nearest first; ties: the smaller id),
/// each given the available defender of the lowest source rank, then the least time to intercept
/// (ties: the smaller id). A source gives at most `spare` defenders, from its ends when
/// `ends_only`. With fewer defenders than strays the strays farthest from P get none (this time).
/// Defenders that cannot catch a stray (τ infinite) are not assigned to it.
std::vector<InterceptorAssignment> assign_interceptors(std::vector<StrayAttacker> strays,
                                                       std::vector<InterceptorSource> sources,
                                                       const std::vector<AgentState>& defenders,
                                                       const std::vector<AgentState>& attackers,
                                                       double v_d);

/// The strays among the positions r of one swarm that no closed net holds (indices into r): its
/// single-link components at `linkage` (ε_nb) are DBSCAN's clusters and noise whatever the
/// velocities (the velocity term of DBSCAN's metric only lengthens distances) [C20 §IV-A].
/// When some component has at least min_pts members, the members of the smaller components are
/// strays (T23's unclustered attackers). When none has, DBSCAN finds no cluster in the swarm, and
/// every member is a stray when the swarm has fewer than min_pts members (C20's clusters have at
/// least m_pts) or is wider than its radius bound ρ̄_ac,k (it has dissolved: no net of its size
/// holds it, C20 §IV-A); a swarm within its bound is kept whole.
std::vector<int> unclustered_members(const std::vector<Vec2>& r, double linkage, int min_pts,
                                     double radius, double radius_bound);
/// The same, on a caller's grid (reused from tick to tick: no allocation once it has grown).
std::vector<int> unclustered_members(const std::vector<Vec2>& r, double linkage, int min_pts,
                                     double radius, double radius_bound, SpatialGrid& grid);

/// The fewest defenders (at least 3) whose circular net of radius rho has chords
/// 2ρ sin(π/m) ≤ chord_max (C20 §III-3: the Closed-StringNet on a circle of ρ_sn).
int defenders_for_net(double rho, double chord_max);

/// The most defenders (at least 2) whose circular net of radius rho keeps chords
/// 2ρ sin(π/m) ≥ chord_min: beyond it the neighbours' slots are closer than chord_min (ours;
/// docs/method.md "Large teams": a net whose slots lie inside the defenders' avoidance band
/// does not close).
int net_capacity(double rho, double chord_min);

}  // namespace stringnet
