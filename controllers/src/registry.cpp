// The one place where the built-in controllers are registered by name.
#include "stringnet/controllers/registry.hpp"

#include "stringnet/controllers/attacker_adaptive.hpp"
#include "stringnet/controllers/attacker_swarm.hpp"
#include "stringnet/controllers/defender_team.hpp"
#include "stringnet/controllers/held_line.hpp"
#include "stringnet/controllers/plain.hpp"
#include "stringnet/controllers/pushing_attackers.hpp"
#include "stringnet/model/named_registry.hpp"

namespace stringnet {
namespace {

template <class C>
ControllerFactory factory() {
  return [](const Scenario& s) { return std::make_unique<C>(s); };
}

using Registry = NamedRegistry<ControllerFactory>;

Registry& registry(Team team) {
  static Registry defenders({{"stringnet", factory<DefenderTeam>()},  // StringNet herding [C20]
                             {"plain", factory<HoldDefenders>()},
                             {"held_line", factory<HeldLine>()}});  // barrier experiments
  static Registry attackers({{"swarm", factory<AttackerSwarm>()},
                             {"plain", factory<PlainAttackers>()},
                             {"pushing", factory<PushingAttackers>()},      // barrier stress test
                             {"adaptive", factory<AdaptiveAttackers>()}});  // its own split rule
  return team == Team::defender ? defenders : attackers;
}

}  // namespace

bool register_controller(Team team, const std::string& name, ControllerFactory make) {
  return registry(team).add(name, std::move(make)).has_value();
}

std::unique_ptr<Controller> make_controller(Team team, const std::string& name,
                                            const Scenario& scenario) {
  const ControllerFactory make = registry(team).find(name);
  return make ? make(scenario) : nullptr;
}

std::vector<std::string> controller_names(Team team) { return registry(team).names(); }

std::string controller_names_list(Team team) { return registry(team).names_list(); }

}  // namespace stringnet
