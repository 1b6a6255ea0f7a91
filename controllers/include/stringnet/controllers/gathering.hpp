#pragma once
// The gathering plan [T21 §III-A, Algorithm 1; C20 §III-1]: where the defenders form their
// Open-StringNet line on the attackers' expected path, and which defender takes which slot.
//
// - Expected path: the straight line from the attackers' centre of mass (ACoM) to the centre of P
//   (no obstacles), of length Γ. The formation centre at distance γ along it is
//   r_df(γ) = r_ac + γ ê, facing the attackers: φ = θ + π with θ the path heading.
// - Slots: ξ_l = r_df + R_l ô(φ + π/2), R_l = 0.5(n − 2l + 1)·spacing [C20 §III-1].
// - Travel time of defender j to slot l: the straight-line bang-bang minimum time under drag
//   (min_time.hpp), from its current speed along the segment [T21 §III-A, footnote 3].
// - Assignment: minimise the latest arrival (bottleneck), then the total distance, over the
//   assignments whose straight paths do not cross (slot_assignment below). This replaces T21's
//   MIQP with a collision-length penalty and its start-time MILP [T21 §III-A]: crossing-free
//   straight paths cannot meet at a crossing point, and the bottleneck is the gathering time.
// - Bisection on γ over [0, Γ − ρ_p] for T_lead(γ) = γ/v̄_a − T_gather(γ) = ΔT [T21 Alg. 1], with
// the
//   update direction of the intent (lead too small → move towards P), not T23 Alg. 1 as printed
//   [T21 §III-A; T23 Alg. 1].
#include <vector>

#include "stringnet/controllers/linear_assignment.hpp"
#include "stringnet/model/observation.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

/// True when the segments [a1, a2] and [b1, b2] cross properly: each one's end points lie strictly
/// on opposite sides of the other (touching at an end point and collinear overlap do not count).
bool segments_cross(Vec2 a1, Vec2 a2, Vec2 b1, Vec2 b2);

/// Swaps the slots of pairs whose straight paths starts[j] → goals[slot[j]] cross properly, in
/// passes over the pairs (j < k) in order, until a pass finds none; each swap strictly shortens the
/// total distance, so it ends. `crossing_free_base` (optional): an assignment known to be
/// crossing-free; pairs of rows that both have their slots of it are not tested (they cannot
/// cross), which gives the same swaps at O(moved rows · n) per pass. Returns true when the last
/// pass found no crossing.
bool uncross_slots(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                   std::vector<int>& slot, const std::vector<int>& crossing_free_base = {});

/// A defender-to-slot assignment and its figures.
struct SlotAssignment {
  std::vector<int> slot_of_defender;  // β₀⁻¹: slot index per defender
  double latest = 0.0;                // max_j T_j(slot) [s]
  double total_distance = 0.0;        // Σ_j ‖ξ_slot − r_j‖ [m]
  bool crossing_free = true;
  bool exact = false;  // found by the exhaustive search
};

/// Assigns n defenders (straight paths from `starts`) to n slots (`goals`), with travel times
/// time[j][l]: the crossing-free assignment with the smallest latest arrival, ties broken by the
/// smallest total distance.
/// - n ≤ exact_limit: exhaustive branch and bound (exact).
/// - larger n: threshold search. For each candidate bottleneck τ (ascending from the
///   unconstrained bottleneck), the minimum-total-distance assignment on the pairs with T ≤ τ
///   (one Hungarian method kept optimal as τ rises, warm-started: O(n²) per row whose optimum
///   changes instead of O(n³) per τ), then crossing pairs are swapped until none is left. A swap
///   never increases the total distance (triangle inequality through the crossing point), so this
///   terminates with a crossing-free assignment; it can raise the latest arrival, so every
///   candidate is re-scored and the best kept. With τ = max T it is the global minimum-distance
///   matching, which is crossing-free, so a crossing-free result always exists.
SlotAssignment assign_slots(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                            const std::vector<std::vector<double>>& time, int exact_limit = 8);

struct GatheringParams {
  double spacing = 38.0;  // slot spacing = line_spacing·R̄_s [m]
  double u_max =
      20.0;  // ū used for the travel times (the gathering control's along-track bound) [m/s²]
  double drag = 0.2;               // C_D [1/m]
  double attacker_speed = 6.0;     // v̄_a [m/s]
  double margin = 16.0;            // ΔT^g_d [s]
  double protected_radius = 45.0;  // ρ_p [m]
  double lead_tolerance = 0.05;    // bisection stops when |T_lead − ΔT| is below this [s]
  int exact_limit = 8;             // exhaustive slot assignment up to this many defenders
};

struct GatheringPlan {
  Vec2 acom;                 // r_ac(0), mean of the attackers' positions [m]
  Vec2 path_dir;             // ê: unit vector of the expected path towards P
  double path_length = 0.0;  // Γ [m]
  double gamma = 0.0;        // γ*: distance of the gathering centre along the path [m]
  Vec2 center;               // r_df = r_ac + γ ê [m]
  double phi = 0.0;          // formation heading φ = θ + π [rad]
  std::vector<Vec2> slots;   // ξ_l, l = 0..n−1
  SlotAssignment assignment;
  std::vector<double> arrival;  // T_j to its slot [s]
  double t_gather = 0.0;        // T_gather = max_j T_j [s]
  double lead = 0.0;            // T_lead = γ/v̄_a − T_gather [s]
  bool feasible = true;         // T_lead ≥ ΔT could be reached on [0, Γ − ρ_p]
  int iterations = 0;           // bisection steps
};

/// The plan with the gathering centre at distance gamma along the path (no bisection).
GatheringPlan gathering_at(double gamma, const std::vector<AgentState>& defenders, Vec2 acom,
                           Vec2 protected_center, const GatheringParams& p);

/// T21 Algorithm 1 on a straight path: the γ* with T_lead(γ*) = ΔT by bisection. When even the
/// point nearest P gives too little lead, that point is returned with feasible = false; when
/// γ = 0 already gives enough lead, γ = 0 is returned.
GatheringPlan plan_gathering(const std::vector<AgentState>& defenders, Vec2 acom,
                             Vec2 protected_center, const GatheringParams& p);

/// Large teams (ours): the defenders that gather when a team's line cannot be
/// formed in time. The largest n in [n_min, n_max] whose line at the point nearest P
/// (γ = Γ − ρ_p) gives T_lead ≥ ΔT, found by bisection on n (the bang-bang gathering time grows
/// with the line's length (n − 1)·spacing); each candidate team is the n defenders nearest the
/// segment of its line's slots (ties: the smaller index). Returns their indices in ascending
/// order: the n_min nearest when no n is in time.
std::vector<int> gathering_members(const std::vector<AgentState>& defenders, Vec2 acom,
                                   Vec2 protected_center, const GatheringParams& p, int n_min,
                                   int n_max);

}  // namespace stringnet
