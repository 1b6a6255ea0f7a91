#pragma once
// The defenders' team controller: multi-swarm StringNet herding [C20; T21].
//
// One group of all defenders gathers on a line across the attackers' expected path (gathering.hpp).
// Afterwards every tick the team tracks the attackers' swarms (swarm_tracking.hpp); when a group's
// swarm has split it solves the C2GAP over the group's line order (c2gap.hpp), cuts the strings
// between the runs and makes one group per run [C20 §IV-B] (a group that still gathers re-plans
// one gathering line per run; swarms that merge merge their groups; a seeking or enclosing group
// that stalls re-gathers in front of its swarm: docs/method.md). Each group runs its own phase
// machine [T21 Alg. 2; C20 §III]:
//   gathering  → bang-bang to the slots, then the tracking law; line strings attach on arrival;
//   seeking    → line slots on a virtual centre with bounded dynamics [T21 eq 13-14] and a
//                bounded heading PD towards the swarm, tracked with T21 eq 17-18;
//   enclosing  → semicircular Open-StringNet around the swarm, then the circular Closed-StringNet
//                [C20 §III-3]; the closing string is requested when both ends are within b_d;
//   herding    → the closed circle on a virtual centre driven to the closest safe area
//                [T21 eq 23; C20 §III-4];
//   done       → every attacker of the swarm is inside the safe area; the net holds there.
// Controllers are values: copying a DefenderTeam copies all its memory (clone()).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "stringnet/controllers/c2gap.hpp"
#include "stringnet/controllers/contact_speed.hpp"
#include "stringnet/controllers/controller.hpp"
#include "stringnet/controllers/defender_group.hpp"
#include "stringnet/controllers/formations.hpp"
#include "stringnet/controllers/gathering.hpp"
#include "stringnet/controllers/interception.hpp"
#include "stringnet/controllers/potentials.hpp"
#include "stringnet/controllers/spatial_grid.hpp"
#include "stringnet/controllers/swarm_tracking.hpp"
#include "stringnet/controllers/tracking.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

/// R_d per swarm [C20 §IV-B] for a group of m defenders and swarms of the given sizes: |A_k| each
/// when the counts match (C20 assumes N_d = N_a); otherwise proportional to |A_k| by largest
/// remainders, with at least 3 per swarm (a closed net needs 3; requires 3·K ≤ m). Ties go to the
/// earlier swarm.
std::vector<int> defenders_per_swarm(int m, const std::vector<int>& sizes);

/// One C2GAP solve with the fallback chain: `first` (a registered solver, solver_registry.hpp),
/// then the built-in solvers below it in the order milp → exact → hierarchical (all three when
/// `first` is not one of them), then contiguous runs in the order of the swarm centres along
/// `line_axis` (slot 1 on its + side), which is always feasible. A solver fails when its status is
/// not optimal/feasible or its result is not a feasible assignment.
struct AssignmentChain {
  AssignmentResult result;
  std::string solver;  // the one that produced `result` ("angle_order" for the last resort)
  std::string status;  // its status
  struct Failure {
    std::string solver, status, why;
  };
  std::vector<Failure> failures;  // the solvers tried before, in order
};
AssignmentChain solve_with_fallback(const AssignmentProblem& problem, const std::string& first,
                                    int leaf_swarms, Budget budget, Vec2 line_axis);

class DefenderTeam final : public Controller {
 public:
  explicit DefenderTeam(const Scenario& scenario);

  /// Swarm tracking: radius check, DBSCAN when violated, stable ids [C20 §IV-A].
  void perceive(const Observation& obs) override;
  /// Merges, then on a split of a group's swarm: C2GAP, strings cut between runs, new groups
  /// [C20 §IV-B]; then the stall rule.
  void allocate(const Observation& obs) override;
  /// Per group phase machine → cmd.u_defenders (‖u‖ ≤ ū_d), cmd.attach, cmd.cut.
  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;
  void drain_events(EventLog& out) override;
  /// Groups, swarms and per-agent group/phase.
  void fill_snapshot(Snapshot& snap) const override;
  std::vector<GroupSnapshot> groups() const;
  std::vector<SwarmSnapshot> swarms() const;
  /// Phase timeline per group id (a group made by a split starts with its seeking phase).
  std::vector<std::pair<int, std::vector<PhaseStart>>> timelines() const;
  /// The gathering plan (empty until gathering has started).
  const GatheringPlan& gathering_plan() const { return plan_; }
  bool gathering_planned() const { return planned_; }
  const std::vector<DefenderGroup>& group_states() const { return groups_; }
  const SwarmTracker& tracker() const { return tracker_; }

 private:
  void start_gathering(const Observation& obs);
  GatheringParams gathering_params() const;
  /// Sets the group's line order (members by the plan's slot assignment; `members` holds the
  /// plan's defenders in its index order on entry), slots, centre and deadline from `plan`.
  void take_gathering_plan(DefenderGroup& g, const GatheringPlan& plan, double t);
  /// The plan of g's line across the path from `from` (a swarm of radius rho_ac [m]) to P
  /// [T21 Alg. 1]; when the line of all of g's members cannot be formed in time, the plan of the
  /// largest team whose line can (gathering_members), the others leaving g for the reserve (only
  /// when `reserve`: the team's first plan).
  GatheringPlan plan_line(DefenderGroup& g, Vec2 from, double rho_ac, const Observation& obs,
                          bool reserve);
  /// Takes `plan` (plan_line for its swarm `s`) as the group's re-planned gathering line (a split
  /// while gathering, a merge, a stall).
  void regather(DefenderGroup& g, const TrackedSwarm& s, const GatheringPlan& plan,
                const Observation& obs, const char* reason);
  /// A merged or stalled group's new net for its swarm `s`: the re-planned gathering line when it
  /// can be formed in time, else enclose_in_place (docs/method.md "Merged swarms near P").
  void renet(DefenderGroup& g, const TrackedSwarm& s, const Observation& obs, const char* reason);
  /// Encloses `s` from where g's defenders are: the semicircle opening away from P, the members
  /// in the order of their bearings round the swarm; `lead` is the line's T_lead it replaces [s]
  /// (none: no line was planned).
  void enclose_in_place(DefenderGroup& g, const TrackedSwarm& s, const Observation& obs,
                        const char* reason, std::optional<double> lead);
  /// Merge rule: the group of a swarm merged into another joins that swarm's group (one new net,
  /// renet), or takes the merged swarm on when no group has it.
  void merge_groups(const Observation& obs);
  /// A swarm held in another group's closed net (every one of its attackers inside that net's
  /// polygon, no closed net of its own) joins that net's swarm; the group that had it gives up
  /// and its defenders are free (docs/method.md "A swarm held in another group's net").
  void take_held_swarms(const Observation& obs);
  /// Overlapping nets: two enclosing groups whose formation circles overlap join (their swarms
  /// one swarm, their defenders one group enclosing it in place) when the union fits one net
  /// (overlapping_nets.cpp; docs/method.md "Overlapping nets").
  void join_overlapping_nets(const Observation& obs);
  /// Stall rule: a seeking or enclosing group whose progress measure has not improved by b_d
  /// over herding.stall_window re-gathers in front of its swarm, or encloses it in place (renet;
  /// phase_stall.cpp).
  void check_stall(DefenderGroup& g, const Observation& obs);
  /// The stall rule's progress measure [m]: seeking, the distance from the defenders' mean
  /// position to the swarm's centre; enclosing, the end defenders' distances to their slots.
  double progress(const DefenderGroup& g, const TrackedSwarm& s, const Observation& obs) const;
  void set_phase(DefenderGroup& g, Phase to, double t);
  void event(double t, EventData e);

  // Per-phase control of one group; they write cmd.u_defenders for the members.
  void control_gathering(DefenderGroup& g, const Observation& obs, Commands& cmd);
  void control_seeking(DefenderGroup& g, const Observation& obs, Commands& cmd);
  void control_enclosing(DefenderGroup& g, const Observation& obs, Commands& cmd);
  // control_enclosing's stages (phase_enclosing.cpp) [C20 §III-3].
  /// Stage 1 → 2 when both end defenders are within b_d of their semicircle slots.
  void advance_enclose_stage(DefenderGroup& g, const Observation& obs, const FormationFrame& f);
  /// Stage 2: attaches the closing string once both ends are at their slots; true when the net
  /// is closed and every member within b_d of its slot (StringNet achieved).
  bool close_net(DefenderGroup& g, const Observation& obs, Commands& cmd, const FormationFrame& f);
  /// Enters herding from the swarm's centre, towards the closest safe area.
  void start_herding(DefenderGroup& g, const TrackedSwarm& s, double t);
  /// The members track their slots of the current stage (T21 eq 17-18) and string their neighbours.
  void track_enclosing_slots(DefenderGroup& g, const TrackedSwarm& s, const Observation& obs,
                             Commands& cmd, const FormationFrame& f);
  void control_herding(DefenderGroup& g, const Observation& obs, Commands& cmd);
  // Interception (interception.cpp, docs/method.md "Interception").
  /// The strays: attackers of a swarm held in a closed net that are outside it; members of a
  /// swarm's single-link components at ε_nb with fewer than m_pts attackers.
  std::vector<int> stray_attackers(const Observation& obs);
  /// Frees the interceptors whose stray is out of play; assigns the strays that have none.
  void allocate_interceptors(const Observation& obs);
  /// Frees the interceptors whose stray is out of play (captured or breached).
  void release_interceptors(const Observation& obs);
  /// Who can give interceptors, given this tick's strays (sorted ids), in rank order.
  std::vector<InterceptorSource> interceptor_sources(const Observation& obs,
                                                     const std::vector<int>& strays) const;
  /// Takes an assigned interceptor out of its source and logs the intercept event.
  void take_interceptor(double t, const InterceptorAssignment& a);
  /// Interceptors pursue and request the capture; free defenders brake.
  void control_interceptors(const Observation& obs, Commands& cmd);
  /// Trapped defenders (docs/method.md "Large teams"): a defender of a group whose net is open,
  /// or a free one, inside another group's closed net leaves its group and rides with that net
  /// until it opens (a `trapped` event).
  void trap_defenders(const Observation& obs);
  /// Removes member j from g (an interceptor or a trapped defender): the net's radius within its
  /// remaining chords; a group left with fewer than 3 drops its swarm.
  void leave_group(DefenderGroup& g, int j, double t);
  void control_riders(const Observation& obs, Commands& cmd);
  void hold(DefenderGroup& g, const Observation& obs, Commands& cmd);

  /// u_col: avoidance of other defenders, other groups' nets and (optionally) the swarm's
  /// connectivity circle, for defender j of group g.
  Vec2 collision_term(const DefenderGroup& g, int j, const Observation& obs,
                      const TrackedSwarm* swarm);
  /// collision_term's bands: against its own group's defenders, and against other groups'
  /// defenders and strings.
  struct AvoidBands {
    AvoidanceBand own, other;
  };
  AvoidBands avoid_bands() const;
  /// The grids of collision_term's candidates for this tick.
  void index_neighbours(const Observation& obs);
  TrackingGains gains(double eta_bar, double u_track) const;
  /// ρ_sn for a swarm of radius rho_ac enclosed by n defenders; logs when capped.
  double net_radius(const DefenderGroup& g, double rho_ac, double t, bool log);
  /// The largest ρ_sn of a net of n ≥ 2 defenders (its chords at the line spacing).
  double max_net_radius(int n) const;
  /// The ρ_sn a swarm of radius rho_ac needs: ρ_ac + b_d + margin.
  double needed_net_radius(double rho_ac) const;
  /// Re-plans an open net's ρ_sn for the swarm's current radius (enclosure recovery).
  void regrow_net(DefenderGroup& g, const TrackedSwarm& s, double t);
  /// Centre-level avoidance of P and of other groups' footprints (herding).
  Vec2 centre_avoidance(const DefenderGroup& g, Vec2 goal) const;
  double footprint(const DefenderGroup& g) const;
  void request_attach(const Observation& obs, Commands& cmd, int a, int b) const;
  /// Integrates a virtual agent with drag over one tick (RK4, control held) [T21 eq 13].
  void integrate_centre(DefenderGroup& g, Vec2 u_df) const;
  /// Re-assigns group gi over the given swarms: C2GAP, then one new group per run.
  void split_group(std::size_t gi, const std::vector<int>& swarm_ids, const Observation& obs);
  /// The C2GAP of a split: the parent's defenders over the swarms (defenders_per_swarm each), by
  /// the scenario's solver and its fallbacks (a solver_fallback event per failure).
  AssignmentChain assign_split(const DefenderGroup& parent, const std::vector<int>& swarm_ids,
                               const Observation& obs);
  /// The swarms a group of its size can take (3 defenders each), the largest first; the others
  /// are given up (swarm_unassigned). Sorted by id.
  std::vector<int> takeable_swarms(const DefenderGroup& parent, std::vector<int> swarm_ids,
                                   double t);

  /// A defender out of the groups intercepting a stray attacker (interception.cpp).
  struct Interceptor {
    int defender = -1;
    int attacker = -1;
  };

  DefenderTeamParams p_;
  SwarmTracker tracker_;
  std::vector<DefenderGroup> groups_;
  GatheringPlan plan_;
  bool planned_ = false;
  bool large_team_ = false;      // the first line was formed by a part of the team (plan_line)
  std::vector<int> unassigned_;  // swarms no group could take (fewer than 3 defenders each)
  std::vector<Interceptor> interceptors_;  // in the order they were assigned
  std::vector<int> free_;                  // defenders out of the groups, with no stray (brake)
  struct Rider {
    int defender = 0;
    int group = 0;  // the group whose closed net holds it
  };
  std::vector<Rider> riders_;  // defenders inside another group's closed net (trap_defenders)
  int next_group_id_ = 1;
  EventLog events_;
  // Working memory of act(), rewritten each tick before it is read (kept so that a tick does
  // not allocate; clone() copying it changes nothing).
  std::vector<int> owner_;                   // per defender: the id of its group this tick, or -1
  std::vector<StringLink> allowed_;          // the strings the groups keep this tick, sorted
  SpatialGrid defender_grid_, string_grid_;  // collision_term's candidates (a string by its box)
  SpatialGrid stray_grid_;                   // unclustered_members' links, reused (stray_attackers)
  // The contact speed rule: the last word on every command (docs/method.md "Speed bounds in
  // contact").
  ContactSpeedRule contact_;
};

}  // namespace stringnet
