#pragma once
// Attackers that push: a stress test of the barrier (registered as attackers "pushing"). Each
// attacker drives at the closest point of the nearest attached string, at the cruise velocity
// v̄_a, instead of avoiding it; in contact its velocity loop saturates, so it leans on the string
// with its full thrust ū_a. With no string attached it flies at P, as the plain attackers do.
// The papers give no such behaviour: it is ours, for barrier-physics experiments
// (docs/barrier-physics.md).
#include "stringnet/controllers/controller.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

class PushingAttackers final : public Controller {
 public:
  explicit PushingAttackers(const Scenario& s);
  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;

 private:
  Vec2 goal_;  // centre of P [m]
  double u_max_, drag_, v_bar_;
};

}  // namespace stringnet
