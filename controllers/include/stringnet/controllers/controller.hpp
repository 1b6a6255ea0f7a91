#pragma once
// The Controller interface: the one seam between the loop and a team's behaviour. Every tick the
// loop calls, for the attackers and then the defenders, perceive(), then allocate(), then act();
// then it drains the events. fill_snapshot() adds the controller's view (groups, swarms,
// per-agent group and phase) to a recorded or rendered state. A simple controller implements act()
// and clone() only.
// Controllers are value-like: clone() copies the controller memory, so a copied simulation
// state steps identically (the determinism test relies on it). A controller may evaluate act() on
// several threads (set_threads), with results identical to one thread's.
#include <memory>

#include "stringnet/model/event.hpp"
#include "stringnet/model/observation.hpp"
#include "stringnet/model/snapshot.hpp"

namespace stringnet {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Updates what the controller knows of the scene (e.g. the tracked swarms).
  virtual void perceive(const Observation& /*obs*/) {}
  /// Decides who does what (e.g. which defenders take which swarm).
  virtual void allocate(const Observation& /*obs*/) {}
  /// Reads the observation, writes this controller's part of `cmd` (and nothing else).
  virtual void act(const Observation& obs, Commands& cmd) = 0;
  virtual std::unique_ptr<Controller> clone() const = 0;
  /// Moves the events raised since the last call into `out` (split fired, phase change, ...).
  virtual void drain_events(EventLog& /*out*/) {}
  /// Adds the controller's view to `snap`, whose agents already hold the physical state
  /// (attackers first by id, then defenders by id).
  virtual void fill_snapshot(Snapshot& /*snap*/) const {}
  /// How many threads act() may use from now on (1..ParallelFor::kMaxThreads, from
  /// `stringnet run --threads`; 1 by default): called before the first tick. The commands, the
  /// events and the memory must not depend on it. The default ignores it (one thread).
  virtual void set_threads(int /*threads*/) {}
};

/// One tick of a controller on its own (tests and examples that drive a controller without the
/// loop): perceive, allocate, act.
inline void control_tick(Controller& c, const Observation& obs, Commands& cmd) {
  c.perceive(obs);
  c.allocate(obs);
  c.act(obs, cmd);
}

}  // namespace stringnet
