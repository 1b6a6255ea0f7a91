#pragma once
// The input files of `stringnet cluster` (POINTS.csv) and `stringnet assign` (PROBLEM.json),
// parsed from their text: every problem is an InputError naming `file` and the line or field.
// (Also the entry points of the fuzz targets, tests/fuzz.)
#include <optional>
#include <string>
#include <vector>

#include "stringnet/controllers/c2gap.hpp"
#include "stringnet/controllers/dbscan.hpp"

namespace stringnet::cli {

/// POINTS.csv: a header `x,y` or `x,y,vx,vy`, then one point per line; blank lines skipped.
std::vector<ClusterPoint> parse_points_csv(const std::string& text, const std::string& file);

/// PROBLEM.json: {"defenders": [[x, y], ...], "swarms": [{"center": [x, y], "size": n}, ...]},
/// with the counts and the memory of a solve by `solver` checked up front (docs/scenario-format.md
/// "Limits"; a solver that is not built in (nullopt) gets the common limits only).
AssignmentProblem parse_assignment_problem(const std::string& text, const std::string& file,
                                           std::optional<AssignmentSolverKind> solver);

}  // namespace stringnet::cli
