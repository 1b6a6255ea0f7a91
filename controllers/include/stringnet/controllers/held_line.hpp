#pragma once
// A held line (registered as defenders "held_line"): each defender holds the station it started
// at, as HoldDefenders do, and asks for a string to each id neighbour (j, j + 1) while it is
// missing; the loop attaches it when the attach rule holds. A string that breaks is so asked
// for again at once. The target of the barrier-physics experiments
// (assets/scenarios/barrier_*.json, docs/barrier-physics.md); ours, not the papers'.
#include "stringnet/controllers/controller.hpp"
#include "stringnet/controllers/plain.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

class HeldLine final : public Controller {
 public:
  explicit HeldLine(const Scenario& s);
  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;

 private:
  HoldDefenders hold_;
};

}  // namespace stringnet
