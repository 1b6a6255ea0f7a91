#include "summary_collector.hpp"

#include <cmath>
#include <variant>

#include "stringnet/sandbox/event_json.hpp"

namespace stringnet {
namespace {

double round_to(double x, double q) { return std::round(x / q) * q; }

/// The summary's entry of an event: its fields as in events.jsonl, with the summary's t.
nlohmann::json entry(const Event& e) {
  nlohmann::json j = event_json(e);
  j.erase("type");
  j["t"] = round_to(e.t, 1e-3);
  return j;
}

}  // namespace

SummaryCollector::SummaryCollector()
    : splits_(nlohmann::json::array()),
      attacker_splits_(nlohmann::json::array()),
      assignments_(nlohmann::json::array()),
      timings_(nlohmann::json::array()) {}

void SummaryCollector::event(const Event& e) {
  if (const auto* split = std::get_if<SwarmSplitEvent>(&e.data)) {
    nlohmann::json j = entry(e);
    j["sizes"] = nlohmann::json::array();
    for (const auto& c : split->children) j["sizes"].push_back(c.size);
    splits_.push_back(j);
  } else if (std::holds_alternative<AttackerSplitEvent>(e.data)) {
    attacker_splits_.push_back(entry(e));
  } else if (const auto* a = std::get_if<AssignmentEvent>(&e.data)) {
    assignments_.push_back(entry(e));
    timings_.push_back(
        {{"t", round_to(e.t, 1e-3)}, {"solver", a->solver}, {"solve_ms", a->solve_ms}});
  }
}

void SummaryCollector::end(const Simulation& /*sim*/, RunRecord& record) {
  record.summary["splits"] = splits_;
  record.summary["attacker_splits"] = attacker_splits_;
  record.summary["assignments"] = assignments_;
  record.summary["timings"]["assignments"] = timings_;
}

}  // namespace stringnet
