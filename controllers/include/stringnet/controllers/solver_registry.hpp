#pragma once
// The assignment-solver registry: name → factory. The built-in C2GAP solvers are registered
// under their names of model/names.hpp ("exact", "milp", "hierarchical"; c2gap.hpp); a program
// adds its own with register_assignment_solver() before it loads a scenario that names it
// (herding.assignment) or runs `assign --solver NAME` in-process.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stringnet/controllers/c2gap.hpp"

namespace stringnet {

/// Makes a solver; `leaf_swarms` is N̲_ac (only the hierarchical solver uses it).
using AssignmentSolverFactory = std::function<std::unique_ptr<AssignmentSolver>(int leaf_swarms)>;

/// Registers `make` under `name`; false (and nothing changed) when the name is taken.
bool register_assignment_solver(const std::string& name, AssignmentSolverFactory make);

/// The solver registered under `name`; nullptr when unknown.
std::unique_ptr<AssignmentSolver> make_assignment_solver(const std::string& name,
                                                         int leaf_swarms = kDefaultLeafSwarms);

/// The registered names, built-ins first (in the order of model/names.hpp).
std::vector<std::string> assignment_solver_names();

/// "a | b | c" of assignment_solver_names(), for messages and help texts.
std::string assignment_solver_names_list();

}  // namespace stringnet
