#pragma once
// The summary's event lists: the defenders' identified swarm splits, the attackers' fired
// split-plan entries, the assignments, and their wall-clock solve times (summary.json "timings").
#include <nlohmann/json.hpp>

#include "stringnet/sandbox/observer.hpp"

namespace stringnet {

class SummaryCollector final : public RunObserver {
 public:
  SummaryCollector();
  void event(const Event& e) override;
  void end(const Simulation& sim, RunRecord& record) override;

 private:
  nlohmann::json splits_, attacker_splits_, assignments_, timings_;
};

}  // namespace stringnet
