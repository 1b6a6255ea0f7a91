#pragma once
// The events of a run: one struct per kind, held in a std::variant. Each struct names its
// `type` as written to events.jsonl ({"t": ..., "type": ..., fields}); the one JSON writer is
// sandbox/src/event_json.cpp. Controllers raise the controller events (drain_events); the loop
// raises the string, breach and herded events.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "stringnet/model/phase.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

// --- defender team ---------------------------------------------------------------------------

/// A defender group changed phase (`from` unset: the group's first phase).
struct PhaseEvent {
  static constexpr const char* type = "phase";
  int group = 0;
  std::optional<Phase> from;
  Phase to = Phase::gathering;
};

/// The line formation of the gathering phase was planned [T21 §III-A].
struct GatheringPlanEvent {
  static constexpr const char* type = "gathering_plan";
  Vec2 center;               // r_df of the line [m]
  double phi = 0.0;          // line heading [rad]
  double gamma = 0.0;        // [rad]
  double path_length = 0.0;  // [m]
  double t_gather = 0.0;     // [s]
  double lead = 0.0;         // [s]
  bool feasible = false;
  int iterations = 0;
  bool exact_assignment = false;
  std::vector<int> members;  // defender per slot
  std::vector<Vec2> slots;   // [m]
};

/// Gathering ended at its deadline before every defender and string was in place.
struct GatheringTimeoutEvent {
  static constexpr const char* type = "gathering_timeout";
  int group = 0;
  bool all_in_slots = false;
  bool all_strings = false;
};

/// The tracked attackers' swarm `parent` split into `children` [C20 §IV-A].
struct SwarmSplitEvent {
  static constexpr const char* type = "swarm_split";
  struct Child {
    int swarm = 0;
    int size = 0;
  };
  int parent = 0;
  std::vector<Child> children;
};

/// Two tracked swarms whose discs overlap became one (docs/method.md "Merging swarms").
struct SwarmMergeEvent {
  static constexpr const char* type = "swarm_merge";
  int kept = 0;      // the swarm that keeps its id
  int absorbed = 0;  // the swarm that joined it
};

/// The group of an absorbed swarm joined the group of the swarm that kept its id.
struct GroupMergeEvent {
  static constexpr const char* type = "group_merge";
  int group = 0;     // the group that keeps its id
  int absorbed = 0;  // the group that joined it
  int swarm = 0;     // the merged swarm
};

/// A group's swarm has no attacker left in play.
struct SwarmLostEvent {
  static constexpr const char* type = "swarm_lost";
  int group = 0;
  int swarm = 0;
};

/// A swarm no group can take (fewer than 3 defenders per swarm).
struct SwarmUnassignedEvent {
  static constexpr const char* type = "swarm_unassigned";
  int swarm = 0;
  int group = 0;
  std::string reason;
};

/// An assignment solver failed; the next one of the chain is tried.
struct SolverFallbackEvent {
  static constexpr const char* type = "solver_fallback";
  std::string solver, status, why;
};

/// The C2GAP assignment of a split group [C20 §IV-B]. solve_ms is wall-clock: it goes to the
/// summary's timings, never to events.jsonl (which stays byte-identical run to run).
struct AssignmentEvent {
  static constexpr const char* type = "assignment";
  struct Group {
    int group = 0;
    int swarm = 0;
    std::vector<int> members;
  };
  std::string solver, status;
  double cost = 0.0;
  double solve_ms = 0.0;  // [ms] wall-clock
  int parent_group = 0;
  std::vector<Group> groups;
};

/// A group was divided into the groups of an assignment.
struct GroupSplitEvent {
  static constexpr const char* type = "group_split";
  struct Child {
    int group = 0;
    int size = 0;
  };
  int parent = 0;
  std::vector<Child> children;
};

/// The enclosing formation moved to its stage (2: the closed circle) [C20 §III-3].
struct EnclosingStageEvent {
  static constexpr const char* type = "enclosing_stage";
  int group = 0;
  int stage = 2;
};

/// The net radius a swarm needs is more than the string length allows.
struct NetRadiusLimitedEvent {
  static constexpr const char* type = "net_radius_limited";
  int group = 0;
  double required = 0.0;      // [m]
  double used = 0.0;          // [m]
  double swarm_radius = 0.0;  // [m]
};

/// An open net re-planned for its swarm's current radius (enclosure recovery, docs/method.md).
struct NetReplannedEvent {
  static constexpr const char* type = "net_replanned";
  int group = 0;
  int swarm = 0;
  int stage = 1;              // the enclosing stage (1 semicircle, 2 circle)
  double swarm_radius = 0.0;  // ρ_ac [m]
  double from = 0.0;          // ρ_sn before [m]
  double to = 0.0;            // ρ_sn after [m]
};

/// A group's gathering line re-planned for its swarm (docs/method.md "Splits at any time",
/// "Stall rule"): reason "split" (its swarm split while it gathered) or "stall".
struct GatheringReplannedEvent {
  static constexpr const char* type = "gathering_replanned";
  int group = 0;
  int swarm = 0;
  std::string reason;
  Vec2 center;            // r_df of the new line [m]
  double phi = 0.0;       // its heading [rad]
  double t_gather = 0.0;  // [s]
  double lead = 0.0;      // [s]
  bool feasible = false;
  std::vector<int> members;  // defender per slot
};

/// A group that had to re-plan its net for a merged swarm or after a stall, when the gathering
/// line for it could not be formed in time, encloses the swarm from where its defenders are
/// (docs/method.md "Merged swarms near P"): reason "merge" or "stall".
struct EncloseInPlaceEvent {
  static constexpr const char* type = "enclose_in_place";
  int group = 0;
  int swarm = 0;
  std::string reason;
  std::optional<double>
      lead;             // T_lead of the line it did not gather [s] (none: no line, nets_overlap)
  double rho_sn = 0.0;  // ρ_sn of the net [m]
  std::vector<int> members;  // defender per slot
};

/// A seeking or enclosing group made no progress over the stall window (docs/method.md "Stall
/// rule"); it re-gathers (a gathering_replanned or enclose_in_place event follows).
struct StallEvent {
  static constexpr const char* type = "stall";
  int group = 0;
  int swarm = 0;
  Phase phase = Phase::seeking;
  double progress = 0.0;  // the best progress measure over the window [m]
  double since = 0.0;     // when it was reached [s]
};

/// A defender was assigned to intercept a stray attacker (docs/method.md "Interception").
struct InterceptEvent {
  static constexpr const char* type = "intercept";
  int attacker = 0;
  int defender = 0;
  std::optional<int> group;  // the group it left (none: it was free)
  double t_intercept = 0.0;  // its time to intercept when assigned [s]
};

// --- attackers -------------------------------------------------------------------------------

/// A split-plan entry fired (ground truth of the attackers' plan; the defenders never read it).
struct AttackerSplitEvent {
  static constexpr const char* type = "split";
  int entry = 0;
  std::vector<int> swarm;              // the attackers that split
  std::vector<std::vector<int>> into;  // the parts
  SplitTrigger::Kind trigger = SplitTrigger::Kind::time;
  std::vector<int> sub_swarms;                 // sub-swarm index per part
  std::vector<int> sides;                      // +1 left, −1 right, 0 straight, per part
  std::vector<std::optional<Vec2>> waypoints;  // detour waypoint per part [m]
};

// --- the loop --------------------------------------------------------------------------------

struct StringAttachEvent {
  static constexpr const char* type = "string_attach";
  int a = 0, b = 0;  // defender ids
};

struct StringCutEvent {
  static constexpr const char* type = "string_cut";
  int a = 0, b = 0;
};

/// String a–b broke: its tension stayed above strings.break_tension for strings.break_duration.
struct StringBreakEvent {
  static constexpr const char* type = "string_break";
  int a = 0, b = 0;      // defender ids
  double tension = 0.0;  // at the substep it broke [N]
};

/// An attacker crossed the chord of string a–b (ideal strings).
struct StringCrossedEvent {
  static constexpr const char* type = "string_crossed";
  int attacker = 0;
  int a = 0, b = 0;
};

/// An attacker's centre entered P.
struct BreachEvent {
  static constexpr const char* type = "breach";
  int attacker = 0;
};

/// A defender captured an attacker (it requested it and was within the capture distance): the
/// attacker is out of play, its body inert.
struct CaptureEvent {
  static constexpr const char* type = "capture";
  int attacker = 0;
  int defender = 0;
};

/// A defender inside another group's closed net left its group (or the free defenders) to ride
/// with that net (docs/method.md "Large teams").
struct TrappedEvent {
  static constexpr const char* type = "trapped";
  int defender = 0;
  std::optional<int> from;  // the group it left, or none when it was free
  int group = 0;            // the group whose closed net holds it
};

/// A swarm held in another group's closed net became that group's: `absorbed` joined `swarm`
/// (the swarm of `group`, whose net holds it); the group that had `absorbed` (`released`, none
/// when no group had it) gave up and its defenders are free (`freed`), docs/method.md "A swarm
/// held in another group's net".
struct SwarmHeldEvent {
  static constexpr const char* type = "swarm_held";
  int group = 0;
  int swarm = 0;
  int absorbed = 0;
  std::optional<int> released;
  std::vector<int> freed;
};

/// A group's line of all its defenders could not be formed in time: only `to` of its `from`
/// defenders gather, the others join the reserve (docs/method.md "Large teams").
struct ReserveEvent {
  static constexpr const char* type = "reserve";
  int group = 0;
  int swarm = 0;
  int from = 0;       // the group's defenders before
  int to = 0;         // the defenders of its line
  double lead = 0.0;  // T_lead of the line of all `from` at the point nearest P [s]
};

/// An attacker is now inside a closed net inside a safe area.
struct HerdedEvent {
  static constexpr const char* type = "herded";
  int attacker = 0;
};

using EventData =
    std::variant<PhaseEvent, GatheringPlanEvent, GatheringTimeoutEvent, SwarmSplitEvent,
                 SwarmLostEvent, SwarmUnassignedEvent, SolverFallbackEvent, AssignmentEvent,
                 GroupSplitEvent, EnclosingStageEvent, NetRadiusLimitedEvent, NetReplannedEvent,
                 GatheringReplannedEvent, EncloseInPlaceEvent, StallEvent, SwarmMergeEvent,
                 GroupMergeEvent, InterceptEvent, ReserveEvent, TrappedEvent, SwarmHeldEvent,
                 AttackerSplitEvent, StringAttachEvent, StringCutEvent, StringBreakEvent,
                 StringCrossedEvent, BreachEvent, CaptureEvent, HerdedEvent>;

struct Event {
  double t = 0.0;  // [s]
  EventData data;
};

/// The event's "type" in events.jsonl.
inline const char* event_type(const Event& e) {
  return std::visit([](const auto& d) -> const char* { return d.type; }, e.data);
}

using EventLog = std::vector<Event>;

}  // namespace stringnet
