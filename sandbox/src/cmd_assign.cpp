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
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "stringnet/controllers/c2gap.hpp"
#include "stringnet/controllers/solver_registry.hpp"
#include "stringnet/model/names.hpp"
#include "stringnet/sandbox/cli.hpp"
#include "stringnet/sandbox/input_error.hpp"

namespace stringnet::cli {
namespace {

using nlohmann::json;

Vec2 read_point(const json& v, const std::string& file, const std::string& field) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw InputError(file, field, "must be [x, y] with two numbers, got " + v.dump());
  const Vec2 p{v[0].get<double>(), v[1].get<double>()};
  if (!is_finite(p)) throw InputError(file, field, "is not finite");
  return p;
}

void reject_unknown_keys(const json& obj, std::initializer_list<const char*> known,
                         const std::string& file, const std::string& where) {
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) throw InputError(file, where.empty() ? key : where + "." + key, "is not a known key");
  }
}

/// Reads PROBLEM.json; every problem is an InputError naming the file and the field.
AssignmentProblem read_problem(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot be read");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path, "", std::string("is not valid JSON: ") + e.what());
  }
  if (!doc.is_object())
    throw InputError(path, "", "must be a JSON object with \"defenders\" and \"swarms\"");
  reject_unknown_keys(doc, {"defenders", "swarms"}, path, "");
  for (const char* key : {"defenders", "swarms"}) {
    if (!doc.contains(key)) throw InputError(path, key, "is missing");
    if (!doc[key].is_array()) throw InputError(path, key, "must be an array");
  }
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
      throw InputError(path, where + ".size", "must be a positive integer, got " + size.dump());
    swarm.size = size.get<int>();
    p.swarms.push_back(swarm);
  }
  if (const std::string why = check_problem(p); !why.empty()) throw InputError(path, "swarms", why);
  return p;
}

struct AssignArgs {
  std::string input;
  std::string solver;
  int leaf_swarms = 4;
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
    const AssignmentProblem problem = read_problem(a.input);
    const AssignmentSolver::Outcome out = solver->solve(problem, Budget{a.budget});
    nlohmann::ordered_json result = {{"status", status_name(out.status)},
                                     {"cost", out.result.cost},
                                     {"swarm_of_defender", out.result.swarm_of_defender},
                                     {"solve_ms", out.result.solve_ms}};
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
                  "N̲_ac: largest group the hierarchical solver solves exactly (default 4)");
  sub->add_option("--budget", args->budget, "time budget of the solve [s] (default 60)");
  sub->add_flag("--stats", args->stats,
                "print the result (without the assignment) and the solver on stderr");
  sub->callback([args, &status] { status = do_assign(*args); });
}

}  // namespace stringnet::cli
