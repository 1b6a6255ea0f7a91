#pragma once
// Scenario files (JSON; docs/scenario-format.md): load and validate.
#include <array>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "stringnet/model/scenario.hpp"
#include "stringnet/sandbox/input_error.hpp"

namespace stringnet {

/// Reads, parses and validates a scenario file. Throws InputError naming the file, the field
/// path (e.g. "attackers.split_plan[1].into") and the problem.
Scenario load_scenario_file(const std::string& path);

/// Reads, parses and validates a scenario file once (errors as load_scenario_file): the model and
/// the parsed document (the base that `run` and `sweep` apply their overrides to).
std::pair<Scenario, nlohmann::json> load_scenario_document(const std::string& path);

/// Parses and validates the text of a scenario file; `file` is used in messages.
Scenario scenario_from_text(const std::string& text, const std::string& file);

/// Validates an already parsed document; `file` is used in messages.
Scenario scenario_from_json(const nlohmann::json& doc, const std::string& file);

/// Frame size and rate within docs/scenario-format.md "Limits"; `fields` name width, height and
/// fps in messages (render.width... in a file, --width... on the command line).
void check_frame_limits(int width, int height, double fps, const std::string& file,
                        const std::array<std::string, 3>& fields);

/// Applies one `key=value` override (sweep --set, dotted path into the document) before
/// validation. Throws InputError when the key path does not exist or the value is not JSON.
void apply_override(nlohmann::json& doc, const std::string& assignment, const std::string& file);

}  // namespace stringnet
