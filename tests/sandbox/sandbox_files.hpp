#pragma once
// Files the sandbox tests share: the minimal scenario (tests/sandbox/fixtures/minimal.json) and
// a whole-file read.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

inline const std::string kMinimal =
    std::string(STRINGNET_SOURCE_DIR) + "/tests/sandbox/fixtures/minimal.json";

/// The bytes of the file at p ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The document of kMinimal.
inline nlohmann::json minimal_doc() { return nlohmann::json::parse(slurp(kMinimal)); }
