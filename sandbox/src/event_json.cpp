#include "stringnet/sandbox/event_json.hpp"

#include <cmath>

namespace stringnet {
namespace {

using nlohmann::json;

json vec(Vec2 v) { return json::array({v.x, v.y}); }

const char* trigger_name(SplitTrigger::Kind k) {
  switch (k) {
    case SplitTrigger::Kind::time: return "time";
    case SplitTrigger::Kind::nearest_defender_within: return "nearest_defender_within";
    case SplitTrigger::Kind::sensed: return "sensed";
  }
  return "?";
}

// The fields of each kind (the keys of a json object are sorted when dumped).
json fields(const PhaseEvent& e) {
  return {{"group", e.group},
          {"from", e.from ? phase_name(*e.from) : "none"},
          {"to", phase_name(e.to)}};
}

json fields(const GatheringPlanEvent& e) {
  json slots = json::array();
  for (Vec2 s : e.slots) slots.push_back(vec(s));
  return {{"center", vec(e.center)},
          {"phi", e.phi},
          {"gamma", e.gamma},
          {"path_length", e.path_length},
          {"t_gather", e.t_gather},
          {"lead", e.lead},
          {"feasible", e.feasible},
          {"iterations", e.iterations},
          {"exact_assignment", e.exact_assignment},
          {"members", e.members},
          {"slots", slots}};
}

json fields(const GatheringTimeoutEvent& e) {
  return {{"group", e.group}, {"all_in_slots", e.all_in_slots}, {"all_strings", e.all_strings}};
}

json fields(const SwarmSplitEvent& e) {
  json children = json::array();
  for (const auto& c : e.children) children.push_back({{"swarm", c.swarm}, {"size", c.size}});
  return {{"parent", e.parent}, {"children", children}};
}

json fields(const SwarmLostEvent& e) { return {{"group", e.group}, {"swarm", e.swarm}}; }

json fields(const SwarmUnassignedEvent& e) {
  return {{"swarm", e.swarm}, {"group", e.group}, {"reason", e.reason}};
}

json fields(const SolverFallbackEvent& e) {
  return {{"solver", e.solver}, {"status", e.status}, {"why", e.why}};
}

json fields(const AssignmentEvent& e) {
  json groups = json::array();
  for (const auto& g : e.groups)
    groups.push_back({{"group", g.group}, {"swarm", g.swarm}, {"members", g.members}});
  return {{"solver", e.solver},
          {"status", e.status},
          {"cost", e.cost},
          {"parent_group", e.parent_group},
          {"groups", groups}};  // solve_ms: summary.json "timings"
}

json fields(const GroupSplitEvent& e) {
  json children = json::array();
  for (const auto& c : e.children) children.push_back({{"group", c.group}, {"size", c.size}});
  return {{"parent", e.parent}, {"children", children}};
}

json fields(const EnclosingStageEvent& e) { return {{"group", e.group}, {"stage", e.stage}}; }

json fields(const NetRadiusLimitedEvent& e) {
  return {{"group", e.group},
          {"required", e.required},
          {"used", e.used},
          {"swarm_radius", e.swarm_radius}};
}

json fields(const NetReplannedEvent& e) {
  return {{"group", e.group}, {"swarm", e.swarm},
          {"stage", e.stage}, {"swarm_radius", e.swarm_radius},
          {"from", e.from},   {"to", e.to}};
}

json fields(const ReserveEvent& e) {
  return {{"group", e.group}, {"swarm", e.swarm}, {"from", e.from}, {"to", e.to}, {"lead", e.lead}};
}

json fields(const TrappedEvent& e) {
  return {{"defender", e.defender}, {"from", e.from ? json(*e.from) : json()}, {"group", e.group}};
}

json fields(const SwarmHeldEvent& e) {
  return {{"group", e.group},
          {"swarm", e.swarm},
          {"absorbed", e.absorbed},
          {"released", e.released ? json(*e.released) : json()},
          {"freed", e.freed}};
}

json fields(const GatheringReplannedEvent& e) {
  return {{"group", e.group},        {"swarm", e.swarm},       {"reason", e.reason},
          {"center", vec(e.center)}, {"phi", e.phi},           {"t_gather", e.t_gather},
          {"lead", e.lead},          {"feasible", e.feasible}, {"members", e.members}};
}

json fields(const EncloseInPlaceEvent& e) {
  return {{"group", e.group},   {"swarm", e.swarm},
          {"reason", e.reason}, {"lead", e.lead ? json(*e.lead) : json()},
          {"rho_sn", e.rho_sn}, {"members", e.members}};
}

json fields(const SwarmMergeEvent& e) { return {{"kept", e.kept}, {"absorbed", e.absorbed}}; }

json fields(const GroupMergeEvent& e) {
  return {{"group", e.group}, {"absorbed", e.absorbed}, {"swarm", e.swarm}};
}

json fields(const StallEvent& e) {
  return {{"group", e.group},
          {"swarm", e.swarm},
          {"phase", phase_name(e.phase)},
          {"progress", e.progress},
          {"since", e.since}};
}

json fields(const InterceptEvent& e) {
  return {{"attacker", e.attacker},
          {"defender", e.defender},
          {"group", e.group ? json(*e.group) : json()},
          {"t_intercept", e.t_intercept}};
}

json fields(const AttackerSplitEvent& e) {
  json sizes = json::array(), waypoints = json::array();
  for (const auto& part : e.into) sizes.push_back(part.size());
  for (const auto& w : e.waypoints) waypoints.push_back(w ? vec(*w) : json());
  return {{"entry", e.entry},
          {"swarm", e.swarm},
          {"into", e.into},
          {"sizes", sizes},
          {"trigger", trigger_name(e.trigger)},
          {"sub_swarms", e.sub_swarms},
          {"sides", e.sides},
          {"waypoints", waypoints}};
}

json fields(const StringAttachEvent& e) { return {{"a", e.a}, {"b", e.b}}; }
json fields(const StringCutEvent& e) { return {{"a", e.a}, {"b", e.b}}; }
json fields(const StringBreakEvent& e) { return {{"a", e.a}, {"b", e.b}, {"tension", e.tension}}; }
json fields(const StringCrossedEvent& e) {
  return {{"attacker", e.attacker}, {"a", e.a}, {"b", e.b}};
}
json fields(const BreachEvent& e) { return {{"attacker", e.attacker}}; }
json fields(const CaptureEvent& e) { return {{"attacker", e.attacker}, {"defender", e.defender}}; }
json fields(const HerdedEvent& e) { return {{"attacker", e.attacker}}; }

}  // namespace

json event_json(const Event& e) {
  json j = std::visit([](const auto& d) { return fields(d); }, e.data);
  j["t"] = std::round(e.t * 1000.0) / 1000.0;
  j["type"] = event_type(e);
  return j;
}

}  // namespace stringnet
