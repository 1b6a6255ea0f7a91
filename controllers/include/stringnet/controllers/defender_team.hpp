#pragma once
// The defenders' team controller: multi-swarm StringNet herding [C20; T21].
//
// One group of all defenders gathers on a line across the attackers' expected path (gathering.hpp).
// Afterwards every tick the team tracks the attackers' swarms (swarm_tracking.hpp); when a group's
// swarm has split it solves the C2GAP over the group's line order (c2gap.hpp), cuts the strings
// between the runs and makes one group per run [C20 §IV-B]. Each group runs its own phase machine
// [T21 Alg. 2; C20 §III]:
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
#include "stringnet/controllers/controller.hpp"
#include "stringnet/controllers/gathering.hpp"
#include "stringnet/controllers/swarm_tracking.hpp"
#include "stringnet/controllers/tracking.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

/// R_d per swarm [C20 §IV-B] for a group of m defenders and swarms of the given sizes: |A_k| each
/// when the counts match (C20 assumes N_d = N_a); otherwise proportional to |A_k| by largest
/// remainders, with at least 3 per swarm (a closed net needs 3; requires 3·K ≤ m). Ties go to the
/// earlier swarm.
std::vector<int> defenders_per_swarm(int m, const std::vector<int>& sizes);

/// One C2GAP solve with the fallback chain: `first`, then the solvers below it in the order
/// milp → exact → hierarchical, then contiguous runs in the order of the swarm centres along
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
AssignmentChain solve_with_fallback(const AssignmentProblem& problem, AssignmentSolverKind first,
                                    int leaf_swarms, Budget budget, Vec2 line_axis);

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
  int swarm = -1;            // assigned swarm id (-1: none)
  // Virtual formation centre r_df with the agents' dynamics [T21 eq 13], and heading φ.
  Vec2 r_df, v_df;
  double phi = 0.0, phi_dot = 0.0;
  // Gathering.
  std::vector<Vec2> gather_slots;    // ξ^g per member
  std::vector<bool> gather_handoff;  // member switched from bang-bang to the tracking law
  double gather_start = 0.0, gather_deadline = 0.0;  // [s]
  // Enclosing / herding.
  int enclose_stage = 1;    // 1: semicircle (Open-StringNet), 2: circle (Closed-StringNet)
  double rho_sn = 0.0;      // ρ_sn,k [m]
  double phi_e = 0.0;       // θ^{e*}_df,k: φ at the start of enclosing [rad]
  bool closed = false;      // closing string attached
  int safe_area = -1;       // ς(k)
  double herd_start = 0.0;  // [s]
  Vec2 hold_point;          // where a done group's net holds [m]
  std::vector<PhaseStart> timeline;
};

class DefenderTeam final : public Controller {
 public:
  explicit DefenderTeam(const Scenario& scenario);

  /// perceive + allocate + control.
  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;
  void drain_events(EventLog& out) override;

  /// Swarm tracking: radius check, DBSCAN when violated, stable ids [C20 §IV-A].
  void perceive(const Observation& obs);
  /// On a split of a group's swarm: C2GAP, strings cut between runs, new groups [C20 §IV-B].
  void allocate(const Observation& obs);
  /// Per group phase machine → cmd.u_defenders (‖u‖ ≤ ū_d), cmd.attach, cmd.cut.
  void control(const Observation& obs, Commands& cmd);

  /// Groups, swarms and per-agent group/phase (snap.agents must already hold the agents,
  /// attackers first by id, then defenders by id).
  void fill_snapshot(Snapshot& snap) const;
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
  // Parameters copied from the scenario (the team must not refer to it after construction).
  struct Params {
    HerdingParams h;
    double drag = 0.2;
    double dt = 0.01;
    double u_d = 22.14, v_d = 10.52;  // ū_d, v̄_d
    double u_a = 7.2, v_a = 6.0;      // ū_a, v̄_a
    double rho_d = 0.5;
    double R_s = 40.0;  // R̄_s
    double attach_distance = 40.0;
    bool strict_attach = false;
    double strict_distance = 38.0, strict_speed = 1.0;
    DiscArea protected_area;
    std::vector<DiscArea> safe_areas;
    int num_attackers = 0, num_defenders = 0;
    // Derived.
    double spacing = 38.0;            // line slot spacing [m]
    double u_gather = 21.0;           // along-track bound of the gathering bang-bang [m/s²]
    double u_df = 4.32;               // ū^s1_df = ū^s2_df [m/s²]
    double v_df = 6.57;               // v̄^s_df [m/s]
    double k1_df = 0.1, k2_df = 0.7;  // centre gains (seeking)
    double u_rot = 1.35;              // rotational share of the seeking budget [m/s²]
    double u_track_seek = 12.15;      // ū1 + ū2 in seeking [m/s²]
    double u_h = 5.04;                // ū^h1_df [m/s²]
  };

  void start_gathering(const Observation& obs);
  void set_phase(DefenderGroup& g, Phase to, double t);
  void event(double t, const std::string& type, nlohmann::json data);

  // Per-phase control of one group; they write cmd.u_defenders for the members.
  void control_gathering(DefenderGroup& g, const Observation& obs, Commands& cmd);
  void control_seeking(DefenderGroup& g, const Observation& obs, Commands& cmd);
  void control_enclosing(DefenderGroup& g, const Observation& obs, Commands& cmd);
  void control_herding(DefenderGroup& g, const Observation& obs, Commands& cmd);
  void hold(DefenderGroup& g, const Observation& obs, Commands& cmd);

  /// u_col: avoidance of other defenders, other groups' nets and (optionally) the swarm's
  /// connectivity circle, for defender j of group g.
  Vec2 collision_term(const DefenderGroup& g, int j, const Observation& obs,
                      const TrackedSwarm* swarm) const;
  TrackingGains gains(double eta_bar, double u_track) const;
  /// ρ_sn for a swarm of radius rho_ac enclosed by n defenders; logs when capped.
  double net_radius(const DefenderGroup& g, double rho_ac, double t, bool log);
  /// Re-plans an open net's ρ_sn for the swarm's current radius (enclosure recovery).
  void regrow_net(DefenderGroup& g, const TrackedSwarm& s, double t);
  /// Centre-level avoidance of P and of other groups' footprints (herding).
  Vec2 centre_avoidance(const DefenderGroup& g, Vec2 goal) const;
  double footprint(const DefenderGroup& g) const;
  bool may_attach(const Observation& obs, int a, int b) const;
  void request_attach(const Observation& obs, Commands& cmd, int a, int b) const;
  /// Integrates a virtual agent with drag over one tick (RK4, control held) [T21 eq 13].
  void integrate_centre(DefenderGroup& g, Vec2 u_df) const;
  /// Re-assigns group gi over the given swarms: C2GAP, then one new group per run.
  void split_group(std::size_t gi, const std::vector<int>& swarm_ids, const Observation& obs);

  Params p_;
  SwarmTracker tracker_;
  std::vector<DefenderGroup> groups_;
  GatheringPlan plan_;
  bool planned_ = false;
  std::vector<int> unassigned_;  // swarms no group could take (fewer than 3 defenders each)
  int next_group_id_ = 1;
  EventLog events_;
  // Working memory of control(), rewritten each tick before it is read (kept so that a tick does
  // not allocate; clone() copying it changes nothing).
  std::vector<int> owner_;           // per defender: the id of its group this tick, or -1
  std::vector<StringLink> allowed_;  // the strings the groups keep this tick, sorted
};

}  // namespace stringnet
