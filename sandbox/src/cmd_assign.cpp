// `stringnet assign --input PROBLEM.json --solver exact|milp|hierarchical [--leaf-swarms N]
//                   [--budget S] [--stats]` (README.md "Using it"): one C2GAP solve [C20 eq
//                   (2)].
//
// PROBLEM.json: {"defenders": [[x, y], ...] in Open-StringNet order,
//                "swarms": [{"center": [x, y], "size": n}, ...]}   (sizes sum to the defenders)
// Prints {"status", "cost", "swarm_of_defender", "solve_ms"} (and "message" when the solver gave
// one) on stdout; with --stats the same object plus the solver, counts and leaf size on stderr.
// Bad input (unreadable file, invalid JSON, a missing or malformed field, an unknown key, sizes
// that do not sum to the defenders) gives a message naming the file, the field and the problem,
// and exit status 2. A solver error is exit status 1; every other status (optimal, feasible,
// time_limit, infeasible) is a completed run, exit status 0.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "stringnet/controllers/c2gap.hpp"
#include "stringnet/controllers/solver_registry.hpp"
#include "stringnet/model/limits.hpp"
#include "stringnet/model/names.hpp"
#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/cli_inputs.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/input_file.hpp"

namespace stringnet::cli {
namespace {

using nlohmann::json;

/// A value for a message: compact, at most 80 characters, invalid UTF-8 replaced.
std::string shown(const json& v) {
  return v.dump(-1, ' ', false, json::error_handler_t::replace).substr(0, 80);
}

Vec2 read_point(const json& v, const std::string& file, const std::string& field) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw InputError(file, field, "must be [x, y] with two numbers, got " + shown(v));
  const Vec2 p{v[0].get<double>(), v[1].get<double>()};
  if (!is_finite(p)) throw InputError(file, field, "is not finite");
  // The costs ‖r_ac,k − r_dj‖ [C20 eq (2a)] and their sums must be finite.
  if (std::max(std::abs(p.x), std::abs(p.y)) > limits::kMaxMagnitude)
    throw InputError(file, field,
                     "has a coordinate beyond ±1e12 m (the costs ‖r_ac,k − r_dj‖ and their sums "
                     "would not be finite)");
  return p;
}

/// Counts and the memory of a solve, before anything is allocated for it.
void check_assignment_limits(std::int64_t n, std::int64_t k,
                             std::optional<AssignmentSolverKind> solver, const std::string& file) {
  using namespace limits;
  if (n > kMaxAssignDefenders)
    throw InputError(file, "defenders",
                     "has " + std::to_string(n) + " defenders, more than the limit " +
                         std::to_string(kMaxAssignDefenders));
  std::int64_t bytes = n * k * kBytesPerCostPair;
  if (solver == AssignmentSolverKind::milp) bytes += n * k * kBytesPerMilpPair;
  if (solver == AssignmentSolverKind::exact) bytes += k * k * kBytesPerExactSwarmPair;
  if (bytes > kMaxMemoryBytes)
    throw InputError(file, "swarms",
                     std::to_string(k) + " swarms and " + std::to_string(n) +
                         " defenders would need about " + std::to_string(bytes >> 20) +
                         " MiB, more than the limit " + std::to_string(kMaxMemoryBytes >> 20) +
                         " MiB");
}

void reject_unknown_keys(const json& obj, std::initializer_list<const char*> known,
                         const std::string& file, const std::string& where) {
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (ok) continue;
    std::string field = where;  // where.key
    if (!field.empty()) field += '.';
    field += key;
    throw InputError(file, field, "is not a known key");
  }
}

}  // namespace

AssignmentProblem parse_assignment_problem(const std::string& text, const std::string& path,
                                           std::optional<AssignmentSolverKind> solver) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(path, "", std::string("is not valid JSON: ") + e.what());
  }
  if (!doc.is_object())
    throw InputError(path, "", "must be a JSON object with \"defenders\" and \"swarms\"");
  reject_unknown_keys(doc, {"defenders", "swarms"}, path, "");
  for (const char* key : {"defenders", "swarms"}) {
    if (!doc.contains(key)) throw InputError(path, key, "is missing");
    if (!doc[key].is_array()) throw InputError(path, key, "must be an array");
  }
  check_assignment_limits(static_cast<std::int64_t>(doc["defenders"].size()),
                          static_cast<std::int64_t>(doc["swarms"].size()), solver, path);
  AssignmentProblem p;
  for (std::size_t j = 0; j < doc["defenders"].size(); ++j)
    p.defenders.push_back(
        read_point(doc["defenders"][j], path, "defenders[" + std::to_string(j) + "]"));
  for (std::size_t k = 0; k < doc["swarms"].size(); ++k) {
    const json& s = doc["swarms"][k];
    const std::string where = "swarms[" + std::to_string(k) + "]";
    if (!s.is_object())
      throw InputError(path, where, "must be an object {\"center\": [x, y], \"size\": n}");
    reject_unknown_keys(s, {"center", "size"}, path, where);
    if (!s.contains("center")) throw InputError(path, where + ".center", "is missing");
    if (!s.contains("size")) throw InputError(path, where + ".size", "is missing");
    AssignmentProblem::Swarm swarm;
    swarm.center = read_point(s["center"], path, where + ".center");
    const json& size = s["size"];
    if (!size.is_number_integer() || size.get<long long>() < 1 ||
        size.get<long long>() > 1'000'000'000)
      throw InputError(path, where + ".size", "must be a positive integer, got " + shown(size));
    swarm.size = size.get<int>();
    p.swarms.push_back(swarm);
  }
  if (const std::string why = check_problem(p); !why.empty()) throw InputError(path, "swarms", why);
  return p;
}

namespace {

struct AssignArgs {
  std::string input;
  std::string solver;
  int leaf_swarms = kDefaultLeafSwarms;
  double budget = 60.0;
  bool stats = false;
};

int do_assign(const AssignArgs& a) {
  try {
    auto solver = make_assignment_solver(a.solver, a.leaf_swarms);
    if (!solver)
      throw InputError(
          "command line", "--solver",
          "must be one of " + assignment_solver_names_list() + ", got \"" + a.solver + "\"");
    if (a.leaf_swarms < kMinLeafSwarms)
      throw InputError("command line", "--leaf-swarms",
                       "must be at least " + std::to_string(kMinLeafSwarms) + ", got " +
                           std::to_string(a.leaf_swarms));
    if (!(a.budget > 0.0) || !std::isfinite(a.budget))
      throw InputError("command line", "--budget", "must be a positive number of seconds");
    // The built-in solvers' memory is estimated up front; a registered user solver gets the
    // common limits only.
    const std::optional<AssignmentSolverKind> builtin = value_of<AssignmentSolverKind>(a.solver);
    const AssignmentProblem problem =
        parse_assignment_problem(read_input_file(a.input), a.input, builtin);
    const AssignmentSolver::Outcome out = solver->solve(problem, Budget{a.budget});
    nlohmann::ordered_json result = {{"status", status_name(out.status)},
                                     {"cost", nullptr},
                                     {"swarm_of_defender", out.result.swarm_of_defender},
                                     {"solve_ms", out.result.solve_ms}};
    // No assignment (time limit before any, infeasible, error): no cost either.
    if (!out.result.swarm_of_defender.empty() || problem.defenders.empty())
      result["cost"] = out.result.cost;
    if (!out.message.empty()) result["message"] = out.message;
    std::cout << result.dump() << std::endl;
    if (a.stats) {
      nlohmann::ordered_json stats = result;
      stats.erase("swarm_of_defender");
      stats["solver"] = solver->name();
      stats["defenders"] = problem.defenders.size();
      stats["swarms"] = problem.swarms.size();
      if (a.solver == name_of(AssignmentSolverKind::hierarchical))
        stats["leaf_swarms"] = a.leaf_swarms;
      std::cerr << stats.dump() << "\n";
    }
    if (out.status == SolveStatus::error) {
      std::cerr << "stringnet assign: solver error: " << out.message << "\n";
      return 1;
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "stringnet assign: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void register_assign(CLI::App& app, int& status) {
  CLI::App* sub = app.add_subcommand(
      "assign",
      "Defender-swarm assignment (C2GAP): contiguous runs of the defender line per swarm");
  auto args = std::make_shared<AssignArgs>();
  sub->add_option("--input", args->input,
                  "PROBLEM.json: {\"defenders\": [[x,y],...], \"swarms\": [{\"center\": [x,y], "
                  "\"size\": n},...]}")
      ->required();
  sub->add_option("--solver", args->solver, assignment_solver_names_list())->required();
  sub->add_option("--leaf-swarms", args->leaf_swarms,
                  "N̲_ac: largest group the hierarchical solver solves exactly (default " +
                      std::to_string(kDefaultLeafSwarms) + ", at least " +
                      std::to_string(kMinLeafSwarms) + ")");
  sub->add_option("--budget", args->budget, "time budget of the solve [s] (default 60)");
  sub->add_flag("--stats", args->stats,
                "print the result (without the assignment) and the solver on stderr");
  sub->callback([args, &status] { status = do_assign(*args); });
}

}  // namespace stringnet::cli
