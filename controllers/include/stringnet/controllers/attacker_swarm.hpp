#pragma once
// The attackers' demonstration model (docs/method.md "Attacker model": the T21 attacker terms
// [T21 eq 6-8; C19 eq 7, 10-12]), with the split law of this project (the papers give none).
//
// Each active attacker i of flock group g (its sub-swarm, and the closed net it is in, if any)
// gets, before the saturation Ω_ū_a [T21 eq (6)]:
//   u_goal   Ω_{χ_g ū_a}(k_g (v_c ĝ − v_i)): a velocity loop on the cruise velocity
//            v_c = χ_v v̄_a along ĝ, the unit vector from the group's centre to its target (P,
//            or the detour waypoint of a sub-swarm that has just split) [C19 eq (7) γ-agent;
//            code: PD saturated at 0.8 ū_a];
//   u_flock  Σ_{i' in g} σ(R)[−ζ_a (v_i − v_i') − μ_a ê min(W'_a(R), 0)]: the T21 pairwise term
//            [T21 eq (8)] on the T21 potential W [T21 eq (7)] (minimum at the nominal spacing,
//            only its repulsive side), blended by σ [T21 eq (5)] over the neighbour range:
//            separation and alignment within the flock group;
//   u_apart  Σ_{i' not in g} σ(R)[−μ_a ê min(W'_gap(R), 0)]: repulsion only, from attackers of
//            other groups, up to the gap split_gap > ε_nb (no cohesion or alignment across
//            sub-swarms: split attackers never rejoin [T23 Assumption 4]);
//   u_coh    Ω_{ū_coh}(k_c (c_g − r_i)): cohesion towards the group centre, so that a sub-swarm
//            stays one compact swarm [T21 §II-B connectivity region];
//   u_def    Σ_{sensed defenders} σ(R)[−μ_d ê W'_d(R) + ζ_d ċ ê]: repulsion from sensed
//            defenders [C19 eq (10)], ċ the closing speed (damped only while closing, as the
//            code's approach test);
//   u_str    the same on the projection of r_i on each sensed string (a β-agent [C19 §III-A,
//            eq (11)]), λ clamped to [0, 1];
//   + C_D‖v_i‖v_i, drag compensation [C19 eq (12), code].
// Each object's barrier term μ|W'| is clipped at ū_a (the ν clip of [T21 eq (8)]). σ, W and the
// avoidance band are the shared building blocks of potentials.hpp. The saturation gives the pair
// braking (ours, `AttackerParams::pair_braking`; add_attackers, saturate_with_brake)
// priority: an attacker closing fast on another stops at R_lo∞ of W whatever the other terms ask
// (on unless attackers.pair_braking is false, which leaves the papers' saturation alone).
//
// An attacker inside a closed net (inside a cycle of the string graph) drops u_goal and gets
// k_n (v_net − v_i) instead, v_net the mean velocity of the net's defenders: the risk-averse
// attacker keeps away from the strings and moves with the net rather than pressing on it.
// Breached attackers (inactive and inside P) get u = 0; herded ones (inactive elsewhere) keep the
// in-net behaviour.
//
// With set_threads(T > 1) act() evaluates the attacker pairs and the per-attacker control on T
// threads (ParallelFor), in blocks of contiguous attacker ids, each thread with its own scratch
// buffers; every value is computed by the same arithmetic in the same order as with one thread,
// and the blocks' pair lists are concatenated in block order, so the commands are identical for
// any T.
#include <memory>
#include <utility>
#include <vector>

#include "stringnet/controllers/controller.hpp"
#include "stringnet/controllers/net_geometry.hpp"
#include "stringnet/controllers/parallel_for.hpp"
#include "stringnet/controllers/potentials.hpp"
#include "stringnet/controllers/spatial_grid.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

/// The pair braking of the adaptive attackers (docs/method.md "Pair braking"): the deceleration
/// along ê (away from the other attacker) that stops a closing speed w > 0 before the distance R
/// falls to R_stop, a = w²/(2(R − R_stop)), by one attacker alone; ū when R ≤ R_stop, 0 when the
/// pair is not closing (w ≤ 0) [m/s²]. At most ū.
double pair_brake_demand(double R, double w, double R_stop, double u_bar);

/// The saturation Ω_ū with a braking demand b (‖b‖ ≤ ū) given priority: Ω_ū(u) when its part
/// along b̂ is at least ‖b‖ (b = 0 included); otherwise the command with part ‖b‖ along b̂ and u's
/// part across b̂, shortened to sqrt(ū² − ‖b‖²) [m/s²].
Vec2 saturate_with_brake(Vec2 u, Vec2 b, double u_bar);

/// The attacker swarm controller. Deterministic (no random numbers); its whole memory is the
/// split-plan progress and the sub-swarms, copied by clone().
class AttackerSwarm final : public Controller {
 public:
  /// What an attacker is doing this tick.
  enum class Mode {
    cruise,  // flying at P with its flock group
    detour,  // its sub-swarm steers for the waypoint beside the defenders after a split
    in_net,  // inside a closed net: risk-averse, moves with the net
    out,     // breached: u = 0
  };

  /// A sub-swarm: a part of the attackers made by the split plan (index 0 is the whole set at t =
  /// 0).
  struct SubSwarm {
    std::vector<int> members;  // attacker ids, sorted
    int entry = -1;            // the split-plan entry that made it (-1: the initial swarm)
    double t_split = 0.0;      // when it was made [s]
    bool detour = false;       // steering for `waypoint` (else for P)
    Vec2 waypoint;             // the detour waypoint [m]
    Vec2 detour_direction;     // unit vector from its centre to the waypoint when made
    int side = 0;              // +1: went left of the approach axis, −1: right, 0: straight
  };

  explicit AttackerSwarm(const Scenario& scenario);

  /// Writes cmd.u_attackers[i] (‖u‖ ≤ ū_a) for every attacker; fires the split-plan entries whose
  /// trigger holds (events for drain_events).
  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;
  /// {"type": "split", t, data {"entry", "swarm", "into", "sizes", "trigger", "sub_swarms"}} per
  /// fired entry: ground truth of the attackers' plan, for analysis (the defenders never read it).
  void drain_events(EventLog& out) override;
  /// The pair and control loops of act() on `threads` threads (started here, once).
  void set_threads(int threads) override;

  /// Splits sub-swarm `parent` now into the parts `into` (a partition of its members), part q
  /// steering for waypoints[q] and then for P, with the identity and detour rules of the split
  /// plan and a `split` event {entry −1, trigger "sensed"}; a single part only redirects the
  /// sub-swarm (no split, no event). For controllers that decide splits themselves
  /// (attacker_adaptive.hpp).
  void split_towards(int parent, const std::vector<std::vector<int>>& into,
                     const std::vector<Vec2>& waypoints, const Observation& obs);

  /// Current sub-swarm index per attacker.
  const std::vector<int>& sub_swarm_of() const { return sub_swarm_of_; }
  const std::vector<SubSwarm>& sub_swarms() const { return swarms_; }
  /// Mode per attacker at the last act().
  const std::vector<Mode>& modes() const { return modes_; }
  /// Per split-plan entry: fired yet, and when [s] (NaN before).
  const std::vector<bool>& fired() const { return fired_; }
  const std::vector<double>& fired_at() const { return fired_at_; }

 private:
  void fire_split_plan(const Observation& obs);
  void split(int entry, int parent, const Observation& obs);
  /// The stages of split(): the frame of a split (the parent's centre c_S, the approach axis to
  /// P and n̂ to its left), the defenders the parent sees, a side part's detour waypoint.
  struct SplitFrame {
    Vec2 c_parent, axis, left;
  };
  std::vector<Vec2> member_positions(const std::vector<int>& ids, const Observation& obs) const;
  std::vector<bool> seen_defenders(int parent, const Observation& obs) const;
  Vec2 detour_waypoint(const SplitFrame& f, Vec2 centre, double lambda, int side,
                       const std::vector<bool>& seen, const Observation& obs) const;
  void commit_split(int entry, int parent, std::vector<SubSwarm> parts, SplitTrigger::Kind trigger,
                    double t);
  bool trigger_holds(const SplitPlanEntry& e, int swarm, const Observation& obs);
  int find_swarm(const std::vector<int>& sorted_ids) const;
  bool is_active(const Observation& obs, int i) const;

  // The stages of act(), in order.
  void locate_nets(const Observation& obs);
  void form_flock_groups(const Observation& obs);
  void aim_targets();
  /// The potentials, bands and ranges of this tick's terms.
  struct Terms {
    LogBarrierPotential w_flock, w_gap;     // W within a flock group, across groups [T21 eq (7)]
    double nu_a = 0.0;                      // ν of the attacker pair terms (μ_a ν = ū_a)
    AvoidanceBand band_def, band_str;       // defender and string repulsion [C19 eq (10)-(11)]
    double v_cruise = 0.0;                  // v_c [m/s]
    double reach = 0.0;                     // attacker pairs interact below this [m]
    double cull_def = 0.0, cull_str = 0.0;  // terms vanish beyond these [m]
  };
  Terms make_terms() const;
  struct Scratch;
  void pair_attackers(const Observation& obs, const Terms& t);
  struct AttackerPair;
  /// The pairs (i, j), i < j, of the attackers i in [begin, end), appended to `pairs` in (i, j)
  /// order (`s`: the calling thread's buffers).
  void pair_range(std::size_t begin, std::size_t end, const Observation& obs, const Terms& t,
                  Scratch& s, std::vector<AttackerPair>& pairs) const;
  /// Writes modes_[i] and reads only what act() wrote before; `found` is the caller's buffer
  /// of grid queries (one per thread).
  Vec2 control(std::size_t i, const Observation& obs, const Terms& t, std::vector<int>& found);
  void add_goal(std::size_t i, const Observation& obs, const Terms& t, Vec2& u);
  /// Adds the pair terms to u; with `brake`, writes the pair braking's demand there (the same
  /// pass over the pairs).
  void add_attackers(std::size_t i, const Observation& obs, Vec2& u, Vec2* brake) const;
  void index_neighbours(const Observation& obs, const Terms& t);
  void add_defenders(Vec2 r, Vec2 v, const Observation& obs, const Terms& t,
                     std::vector<int>& found, Vec2& u) const;
  void add_strings(Vec2 r, Vec2 v, const Observation& obs, const Terms& t, std::vector<int>& found,
                   Vec2& u) const;
  int find_group(std::pair<int, int> key) const;

  /// Of the pair braking: a pair counts once its demand reaches this share of ū_a (slower
  /// approaches are left to the pair terms), and the stop distance is R_lo∞ of W between
  /// attackers (`attacker_min_distance`), where the papers' barrier is infinite.
  static constexpr double kBrakeShare = 0.5;

  AttackerParams p_;  // the model's parameters (positions, split plan, pair_braking included)
  DiscArea goal_;     // P
  double drag_;       // C_D [1/m], the scenario's (set by the constructor)
  double v_bar_;      // v̄_a = terminal_speed(ū_a, C_D) [m/s] (set by the constructor)
  int n_ = 0;         // N_a
  std::vector<int> sub_swarm_of_;
  std::vector<SubSwarm> swarms_;
  std::vector<Mode> modes_;
  std::vector<bool> fired_;
  std::vector<double> fired_at_;
  EventLog pending_;

  // Working memory of act(), rewritten each tick before it is read (kept so that a tick does not
  // allocate; clone() copying it changes nothing). nets_ memoises the nets of the string graph.
  struct NetBox {
    Vec2 lo, hi;  // bounding box of a net's polygon [m]
  };
  StringCycleCache nets_;
  std::vector<std::vector<Vec2>> polygons_;  // per net: its defenders' positions in cycle order
  std::vector<NetBox> net_box_;
  std::vector<Vec2> net_velocity_;              // per net: mean velocity of its defenders
  std::vector<bool> out_;                       // per attacker: breached
  std::vector<int> net_of_;                     // per attacker: the net it is inside, or -1
  std::vector<std::pair<int, int>> group_key_;  // per flock group: (sub-swarm, net)
  std::vector<int> group_of_;                   // per attacker: its flock group, -1 when out
  std::vector<Vec2> group_centre_;
  std::vector<int> group_size_;
  std::vector<Vec2> target_;  // per sub-swarm: P or its detour waypoint
  struct AttackerPair {
    std::size_t i = 0, j = 0;  // attacker ids, i < j
    double dist = 0.0;         // R = ‖r_i − r_j‖ [m]
    double sigma = 0.0;        // σ(R) of the pair's band (> 0: pairs with σ = 0 are dropped)
    double c = 0.0;            // the coefficient of ê: μ_a min(W′, 0), times σ across groups
    bool same_group = false;   // same flock group (flocking) or not (repulsion only)
  };
  /// Attacker i's partner j in pr and ê_ij (from j to i), as the pair terms and the braking use it.
  static std::pair<std::size_t, Vec2> other_of_pair(std::size_t i, const AttackerPair& pr,
                                                    const Observation& obs);
  struct NearAttacker {
    std::size_t j = 0;
    double dist = 0.0;  // R = ‖r_i − r_j‖ [m]
    bool same_group = false;
  };
  struct ReachedAttacker {
    int j = 0;
    double d2 = 0.0;  // norm2(r_i − r_j)
    Vec2 delta;       // r_i − r_j
  };
  /// Per thread: pair_range's candidates and partners in reach of one attacker and the grid
  /// queries' buffer. A cache line of its own: threads that grow their buffers side by side
  /// would otherwise write one line between them at every push.
  struct alignas(64) Scratch {
    std::vector<ReachedAttacker> reached;
    std::vector<NearAttacker> near;
    std::vector<int> found;
  };
  ParallelFor pool_;              // the threads of act()'s loops (copied: a pool of its own)
  std::vector<Scratch> scratch_;  // one per thread
  // Per block of attacker ids (ParallelFor::blocks): its attacker pairs with a non-zero term.
  struct alignas(64) BlockPairs {  // a cache line of its own, as Scratch
    std::vector<AttackerPair> pairs;
  };
  std::vector<BlockPairs> block_pairs_;
  std::vector<std::size_t> neighbour_start_;     // per attacker: its first entry in neighbours_
  std::vector<const AttackerPair*> neighbours_;  // per attacker, by increasing other id
  std::vector<std::size_t> neighbour_fill_;
  // The candidates of the neighbour terms: attackers (cells of the pair reach), defenders and
  // strings (cells of their cull ranges; a string by its bounding box), rebuilt every tick.
  SpatialGrid attacker_grid_, defender_grid_, string_grid_;
  SpatialGrid trigger_grid_;  // trigger_holds: the defenders, cells of the trigger distance
};

}  // namespace stringnet
