#pragma once
// The simulation as Python sees it (docs/python.md): a Simulation whose two controllers can be
// overridden tick by tick from Python, the events gathered since they were last read, and frames
// rendered through the same draw list, camera, trails and rasteriser as the PNG frames of a run.
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "stringnet/render/camera.hpp"
#include "stringnet/render/image.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/render/trails.hpp"
#include "stringnet/sandbox/simulation.hpp"

namespace stringnet::python {

/// A validated scenario with the document it came from (as `stringnet run` keeps it).
struct LoadedScenario {
  Scenario scenario;
  nlohmann::json doc;
  std::string file;  // the path, or "<dict>"
};

/// A team's controller in a Python simulation: the registered controller, except on a tick for
/// which controls were given (set_next), which it replays instead of calling the inner act()
/// (perceive and allocate still run, so the inner controller keeps tracking the scene).
class SteerableController : public Controller {
 public:
  SteerableController(Team team, std::unique_ptr<Controller> inner);
  void perceive(const Observation& obs) override { inner_->perceive(obs); }
  void allocate(const Observation& obs) override { inner_->allocate(obs); }
  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;
  void drain_events(EventLog& out) override { inner_->drain_events(out); }
  void fill_snapshot(Snapshot& snap) const override { inner_->fill_snapshot(snap); }
  /// The controls of the next tick [m/s²] by team id (the loop clamps them to ū).
  void set_next(std::vector<Vec2> u) { next_ = std::move(u); }

 private:
  Team team_;
  std::unique_ptr<Controller> inner_;
  std::optional<std::vector<Vec2>> next_;
};

class PySimulation {
 public:
  /// `seed` and the controller names (empty: the scenario's) are applied to the document, which
  /// is validated again (InputError on a bad name). Frames of width × height are tracked from
  /// t = 0 at the scenario's render.fps, as `stringnet run --render` takes them.
  PySimulation(const LoadedScenario& s, std::optional<long long> seed, const std::string& defenders,
               const std::string& attackers);

  // Every method but scenario() and team_size() (which read what never changes) locks the
  // simulation; the bindings release the GIL before the long ones (step, snapshot, render).
  void step(int n);
  double time() const;
  Outcome outcome() const;
  const Scenario& scenario() const { return sim_->scenario(); }
  Snapshot snapshot() const;
  /// The events raised since the last call, oldest first.
  EventLog take_events();
  /// Drives `team` with `u` (one entry per agent of the team) on the next tick.
  void set_controls(Team team, std::vector<Vec2> u);
  int team_size(Team team) const;
  /// The frame of the current state, width × height (even), RGB.
  render::Image render(int width, int height);

 private:
  /// The camera and trails of one frame size, as a FrameSink keeps them.
  struct View {
    render::Camera camera;
    render::Trails trails;
    std::unique_ptr<render::Rasterizer> raster;
    double t = -1.0;  // time of the last snapshot the camera and trails took [s]
  };
  View& view(int width, int height);
  void take_frame();

  mutable std::mutex mutex_;
  SteerableController* attackers_ = nullptr;  // owned by sim_
  SteerableController* defenders_ = nullptr;
  std::unique_ptr<Simulation> sim_;
  EventLog events_;
  double frame_dt_ = 0.1;  // [s] 1 / render.fps
  int frames_ = 0;         // frames taken on the run's schedule
  std::map<std::pair<int, int>, View> views_;
};

}  // namespace stringnet::python
