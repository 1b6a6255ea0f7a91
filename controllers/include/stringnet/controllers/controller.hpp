#pragma once
// The Controller interface: observation in, accelerations (and string requests) out.
// Controllers are value-like: clone() copies the controller memory, so a copied simulation
// state steps identically (the determinism test relies on it).
#include <memory>

#include "stringnet/model/event.hpp"
#include "stringnet/model/observation.hpp"
#include "stringnet/model/snapshot.hpp"

namespace stringnet {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Reads the observation, writes this controller's part of `cmd` (and nothing else).
  virtual void act(const Observation& obs, Commands& cmd) = 0;
  virtual std::unique_ptr<Controller> clone() const = 0;
  /// Moves the events raised since the last call into `out` (split fired, phase change, ...).
  virtual void drain_events(EventLog& out) {}
};

}  // namespace stringnet
