#pragma once
// Plain controllers: attackers that fly straight for P, defenders that hold their station.
// They are the baseline of the physics tests and examples, and what `run` uses with
// `--controllers plain`.
#include "stringnet/controllers/controller.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

/// Each attacker flies at P: u = Ω_ū(k (v̄ ô_P − v) + C_D‖v‖v), a velocity loop on the cruise
/// velocity v̄_a towards P with drag compensation, saturated at ū_a.
class PlainAttackers final : public Controller {
 public:
  explicit PlainAttackers(const Scenario& s);
  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;

 private:
  Vec2 goal_;
  double u_max_, drag_, v_bar_;
};

/// Each defender holds the station it started at: a saturated PD with drag compensation.
class HoldDefenders final : public Controller {
 public:
  explicit HoldDefenders(const Scenario& s);
  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;

 private:
  std::vector<Vec2> station_;
  double u_max_, drag_;
};

}  // namespace stringnet
