#include "py_simulation.hpp"

#include <stdexcept>

#include "stringnet/controllers/registry.hpp"
#include "stringnet/render/frame_sink.hpp"
#include "stringnet/render/scene.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

namespace stringnet::python {

SteerableController::SteerableController(Team team, std::unique_ptr<Controller> inner)
    : team_(team), inner_(std::move(inner)) {}

void SteerableController::act(const Observation& obs, Commands& cmd) {
  if (!next_) {
    inner_->act(obs, cmd);
    return;
  }
  (team_ == Team::attacker ? cmd.u_attackers : cmd.u_defenders) = std::move(*next_);
  next_.reset();
}

std::unique_ptr<Controller> SteerableController::clone() const {
  auto c = std::make_unique<SteerableController>(team_, inner_->clone());
  c->next_ = next_;
  return c;
}

namespace {

/// The scenario with the seed and controller names applied (validated again when changed).
Scenario chosen(const LoadedScenario& s, std::optional<long long> seed,
                const std::string& defenders, const std::string& attackers) {
  if (!seed && defenders.empty() && attackers.empty()) return s.scenario;
  nlohmann::json doc = s.doc;
  if (seed) {
    if (*seed < 0) throw InputError(s.file, "seed", "must be >= 0, got " + std::to_string(*seed));
    doc["seed"] = *seed;
  }
  if (!defenders.empty()) doc["controllers"]["defenders"] = defenders;
  if (!attackers.empty()) doc["controllers"]["attackers"] = attackers;
  return scenario_from_json(doc, s.file);
}

std::unique_ptr<SteerableController> steerable(const Scenario& s, Team team) {
  const std::string& name =
      team == Team::defender ? s.controllers.defenders : s.controllers.attackers;
  return std::make_unique<SteerableController>(team, make_controller(team, name, s));
}

}  // namespace

PySimulation::PySimulation(const LoadedScenario& s, std::optional<long long> seed,
                           const std::string& defenders, const std::string& attackers) {
  const Scenario sc = chosen(s, seed, defenders, attackers);
  auto a = steerable(sc, Team::attacker);
  auto d = steerable(sc, Team::defender);
  attackers_ = a.get();
  defenders_ = d.get();
  sim_ = std::make_unique<Simulation>(sc, std::move(a), std::move(d));
  frame_dt_ = 1.0 / sc.render.fps;
  view(sc.render.width, sc.render.height);  // the run's frame size is tracked from t = 0
  take_frame();
}

void PySimulation::take_frame() {
  if (!render::frame_due(sim_->time(), sim_->scenario().dt, frames_, frame_dt_, sim_->finished()))
    return;
  ++frames_;
  const Snapshot snap = sim_->snapshot();
  for (auto& [size, v] : views_) {
    v.camera.update(sim_->scenario(), snap);
    v.trails.push(snap);
    v.t = snap.t;
  }
}

void PySimulation::step(int n) {
  std::lock_guard lock(mutex_);
  for (int i = 0; i < n && !sim_->finished(); ++i) {
    sim_->tick();
    const EventLog& e = sim_->tick_events();
    events_.insert(events_.end(), e.begin(), e.end());
    take_frame();
  }
}

double PySimulation::time() const {
  std::lock_guard lock(mutex_);
  return sim_->time();
}

Outcome PySimulation::outcome() const {
  std::lock_guard lock(mutex_);
  return sim_->outcome();
}

Snapshot PySimulation::snapshot() const {
  std::lock_guard lock(mutex_);
  return sim_->snapshot();
}

EventLog PySimulation::take_events() {
  std::lock_guard lock(mutex_);
  EventLog out;
  out.swap(events_);
  return out;
}

int PySimulation::team_size(Team team) const {
  const Scenario& s = sim_->scenario();
  return static_cast<int>(team == Team::attacker ? s.attackers.positions.size()
                                                 : s.defenders.positions.size());
}

void PySimulation::set_controls(Team team, std::vector<Vec2> u) {
  std::lock_guard lock(mutex_);
  (team == Team::attacker ? attackers_ : defenders_)->set_next(std::move(u));
}

PySimulation::View& PySimulation::view(int width, int height) {
  render::check_frame_size(width, height);
  const auto key = std::make_pair(width, height);
  auto it = views_.find(key);
  if (it != views_.end()) return it->second;
  const render::FrameSinkOptions defaults;  // the frames of a run
  View v{
      render::Camera::from_render_params(sim_->scenario().render, width, height, defaults.camera),
      render::Trails(defaults.trail_length, defaults.trail_interval_s), nullptr};
  return views_.emplace(key, std::move(v)).first->second;
}

render::Image PySimulation::render(int width, int height) {
  std::lock_guard lock(mutex_);
  View& v = view(width, height);
  const render::FrameSinkOptions defaults;
  if (!v.raster)
    v.raster = std::make_unique<render::Rasterizer>(
        width, height, render::RasterizerOptions{defaults.samples, 3, ""});
  const Snapshot snap = sim_->snapshot();
  // A frame time of the run: the camera and trails hold this snapshot already. Any other time:
  // a copy takes it, so the run's frame sequence stays as `stringnet run` renders it.
  if (v.t == snap.t)
    return v.raster->draw(
        build_draw_list(sim_->scenario(), snap, defaults.style, v.camera, v.trails));
  render::Camera camera = v.camera;
  render::Trails trails = v.trails;
  camera.update(sim_->scenario(), snap);
  trails.push(snap);
  return v.raster->draw(build_draw_list(sim_->scenario(), snap, defaults.style, camera, trails));
}

}  // namespace stringnet::python
