// Fuzz target: a scenario file's text through the loader and the whole validation
// (scenario_from_text), then one `--set` override built from the input's first line.
#include <cstddef>
#include <cstdint>
#include <string>

#include "stringnet/sandbox/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)stringnet::scenario_from_text(text, "fuzz.json");
  } catch (const stringnet::InputError&) {
  }
  // An override `key=value` on a valid document: the first line of the input.
  try {
    nlohmann::json doc = {{"name", "x"}, {"attackers", {{"u_max", 1}}}, {"safe_areas", {{}}}};
    stringnet::apply_override(doc, text.substr(0, text.find('\n')), "fuzz.json");
  } catch (const stringnet::InputError&) {
  }
  return 0;
}
