// The one place where the built-in assignment solvers are registered by name.
#include "stringnet/controllers/solver_registry.hpp"

#include "stringnet/model/named_registry.hpp"
#include "stringnet/model/names.hpp"

namespace stringnet {
namespace {

using Registry = NamedRegistry<AssignmentSolverFactory>;

Registry::Entries builtins() {
  Registry::Entries out;
  for (const auto& row : Names<AssignmentSolverKind>::table) {
    const AssignmentSolverKind kind = row.value;
    out.emplace_back(row.name, [kind](int leaf) { return make_assignment_solver(kind, leaf); });
  }
  return out;
}

Registry& registry() {
  static Registry r(builtins());
  return r;
}

}  // namespace

bool register_assignment_solver(const std::string& name, AssignmentSolverFactory make) {
  return registry().add(name, std::move(make)).has_value();
}

std::unique_ptr<AssignmentSolver> make_assignment_solver(const std::string& name, int leaf_swarms) {
  const AssignmentSolverFactory make = registry().find(name);
  return make ? make(leaf_swarms) : nullptr;
}

std::vector<std::string> assignment_solver_names() { return registry().names(); }

std::string assignment_solver_names_list() { return registry().names_list(); }

}  // namespace stringnet
