#pragma once
// One event of a run (phase change, split, assignment, string attach/cut, breach, herded...).
// Written one per line to events.jsonl as {"t": ..., "type": ..., ...data}.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stringnet {

struct Event {
  double t = 0.0;
  std::string type;     // "phase", "split", "assignment", "string_attach", "string_cut",
                        // "breach", "herded", "swarm_split", "solver_fallback", ...
  nlohmann::json data;  // type-specific fields (an object)
};

using EventLog = std::vector<Event>;

}  // namespace stringnet
