#pragma once
// The one JSON form of an event: {"t": ..., "type": ..., fields} (one line of events.jsonl).
#include <nlohmann/json.hpp>

#include "stringnet/model/event.hpp"

namespace stringnet {

/// The event as written to events.jsonl (t rounded to 1 ms; wall-clock fields left out).
nlohmann::json event_json(const Event& e);

}  // namespace stringnet
