#pragma once
// Scenario files (JSON; docs/scenario-format.md): load and validate.
#include <string>

#include <nlohmann/json.hpp>

#include "stringnet/model/scenario.hpp"
#include "stringnet/sandbox/input_error.hpp"

namespace stringnet {

/// Reads, parses and validates a scenario file. Throws InputError naming the file, the field
/// path (e.g. "attackers.split_plan[1].into") and the problem.
Scenario load_scenario_file(const std::string& path);

/// Validates an already parsed document; `file` is used in messages.
Scenario scenario_from_json(const nlohmann::json& doc, const std::string& file);

/// Applies one `key=value` override (sweep --set, dotted path into the document) before
/// validation. Throws InputError when the key path does not exist or the value is not JSON.
void apply_override(nlohmann::json& doc, const std::string& assignment, const std::string& file);

}  // namespace stringnet
