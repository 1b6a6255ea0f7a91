#pragma once
// Reading an input file whole (scenarios, cluster points, assignment problems): a directory, a
// missing or an unreadable file is an InputError naming it and saying what is wrong. Reading a
// JSON file (families, a sweep's sweep.json).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "stringnet/sandbox/input_error.hpp"

namespace stringnet {

inline std::string read_input_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "cannot open file (it is a directory)");
  if (!std::filesystem::exists(path, ec))
    throw InputError(path, "", "cannot open file (no such file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file (permission denied or not a file)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read file");
  return text.str();
}

/// Parses a JSON file; InputError naming it when it cannot be opened or is not valid JSON.
inline nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "", std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace stringnet
