#pragma once
// The one name table of each named choice of a scenario (the barrier model, the assignment
// solver): the loader, the command line, the summary, the events and the docs use these names.
// Adding a value to one of the enums: add its row here (the row is what makes the name known).
// The barrier models and the assignment solvers are registries that start from their rows here
// (the built-ins) and take a program's own entries by name (physics/barrier_model.hpp,
// controllers/solver_registry.hpp): their names, the programs' included, are the registry's.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stringnet/model/scenario.hpp"

namespace stringnet {

template <class E>
struct NamedValue {
  const char* name;
  E value;
};

/// Names<E>::table lists every value of E with its name.
template <class E>
struct Names;

/// The built-in barrier models, in registration order (BarrierModel::index).
template <>
struct Names<BarrierModel> {
  static constexpr std::array<NamedValue<BarrierModel>, 3> table{
      {{"ideal", BarrierModel::ideal},
       {"elastic", BarrierModel::elastic},
       {"rope", BarrierModel::rope}}};
};

template <>
struct Names<AssignmentSolverKind> {
  static constexpr std::array<NamedValue<AssignmentSolverKind>, 3> table{
      {{"exact", AssignmentSolverKind::exact},
       {"milp", AssignmentSolverKind::milp},
       {"hierarchical", AssignmentSolverKind::hierarchical}}};
};

template <>
struct Names<HerdingMethod> {
  static constexpr std::array<NamedValue<HerdingMethod>, 2> table{
      {{"multi", HerdingMethod::multi}, {"single", HerdingMethod::single}}};
};

/// The name of `value` in its table (a built-in solver's name() is its row's name).
template <class E>
constexpr const char* name_of(E value) {
  for (const auto& row : Names<E>::table)
    if (row.value == value) return row.name;
  return "?";
}

/// The value named `name` in E's table; nothing when the table has no such name.
template <class E>
constexpr std::optional<E> value_of(std::string_view name) {
  for (const auto& row : Names<E>::table)
    if (name == row.name) return row.value;
  return std::nullopt;
}

/// Every name of E's table, in table order.
template <class E>
std::vector<std::string> names_of() {
  std::vector<std::string> out;
  out.reserve(Names<E>::table.size());
  for (const auto& row : Names<E>::table) out.emplace_back(row.name);
  return out;
}

}  // namespace stringnet
