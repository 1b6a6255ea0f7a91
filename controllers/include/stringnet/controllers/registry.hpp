#pragma once
// The controller registry: name → factory, per team. The built-in controllers are registered in
// controllers/src/registry.cpp: defenders "stringnet" (DefenderTeam), "plain" (HoldDefenders) and
// "held_line" (HeldLine); attackers "swarm" (AttackerSwarm), "plain" (PlainAttackers),
// "pushing" (PushingAttackers) and "adaptive" (AdaptiveAttackers). A program adds its own with
// register_controller() before it loads a scenario that names them (scenario keys
// controllers.defenders / controllers.attackers, `run --defenders / --attackers`).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stringnet/controllers/controller.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

using ControllerFactory = std::function<std::unique_ptr<Controller>(const Scenario&)>;

/// Registers `make` under `name` for `team`; false (and nothing changed) when the name is taken.
bool register_controller(Team team, const std::string& name, ControllerFactory make);

/// The controller registered under `name` for `team`, made for `scenario`; nullptr when unknown.
std::unique_ptr<Controller> make_controller(Team team, const std::string& name,
                                            const Scenario& scenario);

/// The names registered for `team`, built-ins first, then in the order registered.
std::vector<std::string> controller_names(Team team);

/// "a | b | c" of controller_names(team), for messages and help texts.
std::string controller_names_list(Team team);

}  // namespace stringnet
