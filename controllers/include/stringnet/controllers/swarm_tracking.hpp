#pragma once
// Swarm identification and tracking for the defenders [C20 §IV-A; T23 §III-B-1].
//
// The tracker keeps the attackers partitioned into swarms with stable integer ids. Every update
// it recomputes each swarm's centre r̂_ac,k (the centroid of the convex hull of its members, as
// C20 §III-3 uses for the net centre; the mean when the hull is degenerate), its radius
// ρ_ac,k = max_i ‖r_ai − r̂_ac,k‖ and its mean velocity. DBSCAN runs on a swarm only when its radius
// exceeds ρ̄_ac,k = (R̄_s/2)·cot(π/N_d)·(|A_k| − 1)/(N_a − 1) [C20 §IV-A], on x = [r; v] with
// M = diag(1, 1, φ, φ), m_pts and ε_nb = ρ̄_ac (m_pts − 1)/(N_a − 1), or when it has diverged:
// ρ_ac,k above `divergence_factor` times its compact radius (ours), or once on the update after
// request_identification() (ours: the bound grows with N_d, 1.9 km for 300 defenders with 40 m
// strings, so separate swarms at t = 0 would not be seen in a large team); a split found below
// the radius bound is kept only when the parts' discs are more than ε_nb apart.
// - Noise points and clusters smaller than m_pts (C20 assumes none; T23 intercepts them) join the
//   cluster of their nearest clustered attacker (by position), so every attacker has a swarm.
// - Ids: the child with the most members keeps the parent's id (ties: the child holding the
//   smallest attacker id); the others get new ids above every id used so far [T23 §III-B-1].
// - Merge (ours; T23 Assumption 4 says split attackers never rejoin, ours may): two swarms, neither
//   frozen, whose discs overlap by more than ε_nb (‖r̂_a − r̂_b‖ < ρ_a + ρ_b − ε_nb) become one,
//   unless the union is over its radius bound (it would be split again at once). The larger keeps
//   its id (ties: the smaller id). A split needs the discs more than ε_nb apart, so a pair is
//   never split and merged in turn within a band of 2ε_nb.
// - Attackers out of play (Observation::attacker_active false) are dropped from their swarm.
// The defenders read only sensed positions and velocities, never the attackers' split plan.
#include <optional>
#include <vector>

#include "stringnet/model/observation.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

struct TrackedSwarm {
  int id = 0;
  std::optional<int> parent;  // the swarm it split from (none for the initial swarm)
  std::vector<int> members;   // attacker ids, ascending
  Vec2 center;                // r̂_ac,k: centroid of the convex hull of the members [m]
  Vec2 velocity;              // v_ac,k: mean velocity of the members [m/s]
  double radius = 0.0;        // ρ_ac,k = max ‖r_ai − r̂_ac,k‖ [m]
  // The smallest ρ_ac,k measured since the swarm was formed (none before its first measure) [m].
  std::optional<double> compact_radius;
  int size() const { return static_cast<int>(members.size()); }
};

/// One split: the parent id and the resulting swarms (the parent's id first when it was kept).
struct SwarmSplit {
  int parent = -1;
  std::vector<int> children;  // ids
  std::vector<int> sizes;     // members per child
};

/// One merge: `absorbed` joined `kept` (which keeps its id).
struct SwarmMerge {
  int kept = -1, absorbed = -1;
};

struct SwarmTrackingParams {
  double max_string_length = 40.0;  // R̄_s [m]
  int num_defenders = 3;            // N_d
  int num_attackers = 2;            // N_a (all attackers of the scenario)
  int min_pts = 3;                  // m_pts
  double phi = 0.1;                 // φ, velocity weight of the DBSCAN metric
  // Divergence trigger (ours): DBSCAN also runs when ρ_ac,k exceeds this factor times the swarm's
  // compact radius (its smallest radius since it was formed), so parts that move apart are seen
  // long before the whole group's radius bound ρ̄_ac,k (hundreds of metres for long strings).
  double divergence_factor = 1.5;
};

class SwarmTracker {
 public:
  explicit SwarmTracker(SwarmTrackingParams p);

  /// Updates members, centres and radii; re-clusters swarms whose radius exceeds their bound
  /// unless their id is in `frozen` (swarms held inside a closed net), then merges overlapping
  /// swarms (merges()). Returns the splits.
  std::vector<SwarmSplit> update(const Observation& obs, const std::vector<int>& frozen = {});

  /// Joins swarm `absorbed` to swarm `kept` (which keeps its id), whatever the union's radius:
  /// a closed net holds both (docs/method.md "A swarm held in another group's net"). Its members
  /// are measured from `obs`; the compact radius starts afresh, as at a merge. Not recorded in
  /// merges() (those are the update's); merged_into(absorbed) gives `kept`.
  void absorb(int kept, int absorbed, const Observation& obs);
  /// The merges of the last update, in order.
  const std::vector<SwarmMerge>& merges() const { return merges_; }
  /// The current swarm that `id` was merged into (following merges), `id` if it was not merged.
  int merged_into(int id) const;
  /// The current (non-empty) swarms, ordered by id.
  const std::vector<TrackedSwarm>& swarms() const { return swarms_; }
  /// The current swarm `id`; nullptr when there is none (or no id).
  const TrackedSwarm* find(std::optional<int> id) const;
  /// The current swarms that descend from `id` (itself included when it still exists) by a line
  /// that passes through none of `stop` (swarms other groups own: what split from them is theirs).
  std::vector<int> descendants(int id, const std::vector<int>& stop = {}) const;
  /// ρ̄_ac,k for a swarm of `size` attackers [C20 §IV-A].
  double radius_bound(int size) const;
  /// Swarm id per attacker (none for attackers out of play).
  std::vector<std::optional<int>> swarm_of_attacker(int num_attackers) const;
  bool initialised() const { return initialised_; }
  /// The next update with attackers runs DBSCAN on every swarm, whatever its radius (large
  /// teams, docs/method.md "Large teams").
  void request_identification() { identify_ = true; }

 private:
  /// Attacker i is in the observation and in play (Observation::attacker_active).
  static bool in_play(const Observation& obs, int i);
  /// The first update: every attacker in play in one swarm.
  void start(const Observation& obs);
  /// Drops attackers out of play from their swarms, then the empty swarms.
  void drop_out_of_play(const Observation& obs);
  /// The parts a measured swarm splits into: DBSCAN's clusters when the swarm is over its radius
  /// bound or has diverged, kept when over the bound or disjoint(); fewer than 2: no split.
  std::vector<std::vector<int>> split_parts(const TrackedSwarm& s, const Observation& obs) const;
  /// Appends the children of `s` made of `parts` to `next` (ids as in the header comment).
  SwarmSplit split_swarm(const TrackedSwarm& s, const std::vector<std::vector<int>>& parts,
                         const Observation& obs, std::vector<TrackedSwarm>& next);
  void measure(TrackedSwarm& s, const Observation& obs) const;
  /// The union of two swarms: `kept`'s id, both's members, measured afresh (a merge, an absorb).
  TrackedSwarm joined(const TrackedSwarm& kept, const TrackedSwarm& gone,
                      const Observation& obs) const;
  std::vector<std::vector<int>> cluster(const TrackedSwarm& s, const Observation& obs) const;
  /// True when the parts' discs (hull centroid, radius) are pairwise more than ε_nb apart.
  bool disjoint(const std::vector<std::vector<int>>& parts, const Observation& obs) const;
  /// The merge rule on `swarms` (frozen ids excluded); records merges_ and merged_into_.
  void merge(std::vector<TrackedSwarm>& swarms, const Observation& obs,
             const std::vector<int>& frozen);

  SwarmTrackingParams params_;
  std::vector<TrackedSwarm> swarms_;
  std::vector<std::optional<int>> parent_of_;    // parent per id ever used (none: the root)
  std::vector<std::optional<int>> merged_into_;  // per id ever used: the swarm it joined, if any
  std::vector<SwarmMerge> merges_;
  int next_id_ = 0;
  bool initialised_ = false;
  bool identify_ = false;  // the next update with attackers clusters every swarm once
};

/// Centroid of the convex hull (area centroid; the mean of the points when the hull has no area).
Vec2 hull_centroid(const std::vector<Vec2>& points);

}  // namespace stringnet
