// The extension module stringnet._stringnet (docs/python.md); the package's __init__.py
// re-exports it. Scenario files and overrides, the simulation with numpy state, the run driver.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <fstream>

#include "py_simulation.hpp"
#include "stringnet/model/terminal_speed.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/sandbox/event_json.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

namespace py = pybind11;
using namespace stringnet;
using stringnet::python::LoadedScenario;
using stringnet::python::PySimulation;

namespace {

// JSON crosses the boundary as text through Python's json module: one converter each way.
nlohmann::json to_json(const py::handle& obj) {
  return nlohmann::json::parse(py::module_::import("json").attr("dumps")(obj).cast<std::string>());
}
py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

/// The scenario of a path or a dict, with `key=value` overrides (dotted keys, JSON values) applied
/// before validation, as `stringnet run --set` does.
LoadedScenario load(const py::object& path_or_dict, const py::dict& overrides) {
  LoadedScenario s;
  if (py::isinstance<py::dict>(path_or_dict)) {
    s.file = "<dict>";
    s.doc = to_json(path_or_dict);
    s.scenario = scenario_from_json(s.doc, s.file);
  } else {
    s.file = py::str(py::module_::import("os").attr("fspath")(path_or_dict)).cast<std::string>();
    s.scenario = load_scenario_file(s.file);  // the CLI's messages for a bad file
    std::ifstream in(s.file);
    s.doc = nlohmann::json::parse(in);
  }
  if (overrides.empty()) return s;
  for (const auto& [key, value] : overrides)
    apply_override(s.doc, py::str(key).cast<std::string>() + "=" + to_json(value).dump(), s.file);
  s.scenario = scenario_from_json(s.doc, s.file);
  return s;
}

Team team_of(const std::string& name) {
  if (name == "attackers" || name == "attacker") return Team::attacker;
  if (name == "defenders" || name == "defender") return Team::defender;
  throw py::value_error("team must be \"attackers\" or \"defenders\", got \"" + name + "\"");
}

template <class T>
py::array_t<T> array(std::vector<py::ssize_t> shape) {
  return py::array_t<T>(shape);
}

py::array_t<double> points(const std::vector<Vec2>& p) {
  auto out = array<double>({static_cast<py::ssize_t>(p.size()), 2});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i) {
    o(static_cast<py::ssize_t>(i), 0) = p[i].x;
    o(static_cast<py::ssize_t>(i), 1) = p[i].y;
  }
  return out;
}

py::tuple disc(const DiscArea& d) { return py::make_tuple(d.center.x, d.center.y, d.radius); }

/// sim.state(): one copy of the snapshot into fresh numpy arrays.
py::dict state_dict(const Snapshot& snap) {
  const auto n = static_cast<py::ssize_t>(snap.agents.size());
  auto pos = array<double>({n, 2}), vel = array<double>({n, 2}), u = array<double>({n, 2});
  auto team = array<std::int8_t>({n}), phase = array<std::int8_t>({n});
  auto group = array<std::int32_t>({n});
  auto P = pos.mutable_unchecked<2>(), V = vel.mutable_unchecked<2>(), U = u.mutable_unchecked<2>();
  auto T = team.mutable_unchecked<1>(), F = phase.mutable_unchecked<1>();
  auto G = group.mutable_unchecked<1>();
  int n_attackers = 0;
  for (py::ssize_t i = 0; i < n; ++i) {
    const AgentSnapshot& a = snap.agents[static_cast<std::size_t>(i)];
    P(i, 0) = a.r.x, P(i, 1) = a.r.y, V(i, 0) = a.v.x, V(i, 1) = a.v.y;
    U(i, 0) = a.u.x, U(i, 1) = a.u.y;
    T(i) = a.team == Team::attacker ? 0 : 1;
    G(i) = a.group.value_or(-1);
    F(i) = a.phase ? static_cast<std::int8_t>(*a.phase) : std::int8_t{-1};
    n_attackers += a.team == Team::attacker;
  }
  const auto m = static_cast<py::ssize_t>(snap.strings.size());
  auto strings = array<std::int32_t>({m, 2});
  auto S = strings.mutable_unchecked<2>();
  auto length = array<double>({m}), tension = array<double>({m});
  auto L = length.mutable_unchecked<1>(), N = tension.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < m; ++k) {  // defender ids -> rows of positions
    const auto s = static_cast<std::size_t>(k);
    S(k, 0) = n_attackers + snap.strings[s].a;
    S(k, 1) = n_attackers + snap.strings[s].b;
    L(k) = snap.string_loads[s].length;
    N(k) = snap.string_loads[s].tension;
  }
  py::dict d;
  d["t"] = snap.t;
  d["positions"] = pos;
  d["velocities"] = vel;
  d["controls"] = u;
  d["team"] = team;
  d["group"] = group;
  d["phase"] = phase;
  d["strings"] = strings;
  d["string_lengths"] = length;
  d["string_tensions"] = tension;
  return d;
}

std::vector<Vec2> controls(const py::object& obj, int n_team) {
  auto u = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!u || u.ndim() != 2 || u.shape(0) != n_team || u.shape(1) != 2) {
    std::string got = "a non-numeric value";
    if (u) {
      got = "(";
      for (py::ssize_t k = 0; k < u.ndim(); ++k)
        got += (k ? ", " : "") + std::to_string(u.shape(k));
      got += ")";
    }
    throw py::value_error("controls must have shape (" + std::to_string(n_team) + ", 2), got " +
                          got);
  }
  std::vector<Vec2> out(static_cast<std::size_t>(n_team));
  const auto r = u.unchecked<2>();
  for (py::ssize_t i = 0; i < n_team; ++i) {
    if (!std::isfinite(r(i, 0)) || !std::isfinite(r(i, 1)))
      throw py::value_error("controls must be finite (row " + std::to_string(i) + ")");
    out[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1)};
  }
  return out;
}

const char* kSimulationDoc = R"(A simulation of a scenario, stepped from Python.

Simulation(scenario, seed=None, defenders=None, attackers=None): the controllers by their
registered names (None: the scenario's controllers.defenders / controllers.attackers).

Thread safety: every method locks the simulation, so calls on one Simulation from several
threads are serialised (never interleaved within a tick); step() and render() release the GIL,
so different Simulation objects step in parallel. state() returns fresh arrays (a copy): they
stay valid and unchanged while the simulation goes on.)";

}  // namespace

PYBIND11_MODULE(_stringnet, m) {
  m.doc() = "stringnet: a Box2D sandbox for multi-swarm StringNet herding (docs/python.md)";

  static py::exception<InputError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  // NOLINTNEXTLINE(performance-unnecessary-value-param): pybind11's translator signature
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const py::object cls = scenario_error;
      py::object err = cls(e.what());
      err.attr("file") = e.file();
      err.attr("field") = e.field();
      err.attr("problem") = e.problem();
      PyErr_SetObject(scenario_error.ptr(), err.ptr());
    }
  });

  py::class_<LoadedScenario>(m, "Scenario", "A validated scenario (stringnet.load_scenario).")
      .def_property_readonly("name", [](const LoadedScenario& s) { return s.scenario.name; })
      .def_property_readonly("file", [](const LoadedScenario& s) { return s.file; })
      .def_property_readonly("dt", [](const LoadedScenario& s) { return s.scenario.dt; })
      .def_property_readonly("t_max", [](const LoadedScenario& s) { return s.scenario.t_max; })
      .def_property_readonly("seed", [](const LoadedScenario& s) { return s.scenario.seed; })
      .def_property_readonly(
          "n_attackers",
          [](const LoadedScenario& s) { return s.scenario.attackers.positions.size(); })
      .def_property_readonly(
          "n_defenders",
          [](const LoadedScenario& s) { return s.scenario.defenders.positions.size(); })
      .def_property_readonly("u_max_attackers",
                             [](const LoadedScenario& s) { return s.scenario.attackers.u_max; })
      .def_property_readonly("u_max_defenders",
                             [](const LoadedScenario& s) { return s.scenario.defenders.u_max; })
      .def_property_readonly("drag", [](const LoadedScenario& s) { return s.scenario.drag; })
      .def_property_readonly(
          "attacker_positions",
          [](const LoadedScenario& s) { return points(s.scenario.attackers.positions); },
          "The attackers' initial positions (n_attackers, 2) [m], as the scenario gives them.")
      .def_property_readonly(
          "defender_positions",
          [](const LoadedScenario& s) { return points(s.scenario.defenders.positions); },
          "The defenders' initial positions (n_defenders, 2) [m], as the scenario gives them.")
      .def_property_readonly(
          "v_max_attackers",
          [](const LoadedScenario& s) {
            return terminal_speed(s.scenario.attackers.u_max, s.scenario.drag);
          },
          "Terminal speed v̄_a = sqrt(ū_a / C_D) [m/s].")
      .def_property_readonly(
          "v_max_defenders",
          [](const LoadedScenario& s) {
            return terminal_speed(s.scenario.defenders.u_max, s.scenario.drag);
          },
          "Terminal speed v̄_d = sqrt(ū_d / C_D) [m/s].")
      .def_property_readonly(
          "protected_area", [](const LoadedScenario& s) { return disc(s.scenario.protected_area); },
          "P as (x, y, radius) [m].")
      .def_property_readonly(
          "safe_areas",
          [](const LoadedScenario& s) {
            py::list out;
            for (const DiscArea& d : s.scenario.safe_areas) out.append(disc(d));
            return out;
          },
          "The safe areas S_m as a list of (x, y, radius) [m].")
      .def_property_readonly(
          "document", [](const LoadedScenario& s) { return to_python(s.doc); },
          "The scenario document (a dict) with the overrides applied.");

  m.def("load_scenario", &load, py::arg("path_or_dict"), py::arg("overrides") = py::dict(),
        "Loads and validates a scenario file (or a dict of its document); overrides are "
        "{\"dotted.key\": value} applied before validation. Raises ScenarioError (.file, .field, "
        ".problem) with the message `stringnet run` prints.");

  py::class_<PySimulation>(m, "Simulation", kSimulationDoc)
      .def(py::init([](const LoadedScenario& s, std::optional<long long> seed,
                       const std::optional<std::string>& defenders,
                       const std::optional<std::string>& attackers) {
             return std::make_unique<PySimulation>(s, seed, defenders.value_or(""),
                                                   attackers.value_or(""));
           }),
           py::arg("scenario"), py::kw_only(), py::arg("seed") = py::none(),
           py::arg("defenders") = py::none(), py::arg("attackers") = py::none())
      .def(
          "step",
          [](PySimulation& s, int n) {
            if (n < 0) throw py::value_error("n must be >= 0");
            py::gil_scoped_release release;
            s.step(n);
          },
          py::arg("n") = 1, "Advances n ticks (fewer once the outcome is decided); GIL released.")
      .def_property_readonly("time", &PySimulation::time, "Simulated time [s].")
      .def_property_readonly(
          "outcome", [](const PySimulation& s) { return std::string(outcome_name(s.outcome())); },
          "\"running\", \"herded\", \"breached\" or \"timeout\".")
      .def_property_readonly("finished",
                             [](const PySimulation& s) { return s.outcome() != Outcome::running; })
      .def_property_readonly("dt", [](const PySimulation& s) { return s.scenario().dt; })
      .def(
          "state",
          [](PySimulation& s) {
            Snapshot snap;
            {
              py::gil_scoped_release release;
              snap = s.snapshot();
            }
            return state_dict(snap);
          },
          "The state as numpy arrays: t; positions, velocities, controls (N, 2) [m, m/s, m/s²] "
          "with attackers first (by id) then defenders; team (0 attacker, 1 defender); "
          "group (-1 none); phase (0 gathering .. 4 done, -1 none: attackers); "
          "strings (M, 2) as rows of positions; "
          "string_lengths [m] and string_tensions [N] (M,).")
      .def(
          "events",
          [](PySimulation& s) {
            py::list out;
            for (const Event& e : s.take_events()) out.append(to_python(event_json(e)));
            return out;
          },
          "The events raised since the last call, as the dicts of events.jsonl.")
      .def(
          "set_controls",
          [](PySimulation& s, const std::string& team, const py::object& u) {
            const Team t = team_of(team);
            s.set_controls(t, controls(u, s.team_size(t)));
          },
          py::arg("team"), py::arg("u"),
          "Drives team (\"attackers\" or \"defenders\") with u of shape (n_team, 2) [m/s²] on "
          "the next tick (clamped to ū by the loop); ValueError for another shape.")
      .def(
          "render",
          [](PySimulation& s, std::optional<int> width, std::optional<int> height) {
            const RenderParams& r = s.scenario().render;
            render::Image img;
            {
              py::gil_scoped_release release;
              img = s.render(width.value_or(r.width), height.value_or(r.height));
            }
            auto out = array<std::uint8_t>({img.height, img.width, 3});
            std::copy(img.pixels.begin(), img.pixels.end(), out.mutable_data());
            return out;
          },
          py::kw_only(), py::arg("width") = py::none(), py::arg("height") = py::none(),
          "The frame of the current state, uint8 (H, W, 3): the PNG frame `stringnet run "
          "--render` writes at this time (default size: the scenario's render size). GIL "
          "released.");

  m.def(
      "run",
      [](const py::object& path, const std::optional<std::string>& out, bool render, bool quiet,
         const py::dict& overrides) {
        const LoadedScenario s = load(path, overrides);
        RunOptions opt;
        opt.out_dir = out.value_or("out/" + s.scenario.name);
        opt.render = render || s.scenario.render.enabled;
        opt.width = s.scenario.render.width;
        opt.height = s.scenario.render.height;
        opt.fps = s.scenario.render.fps;
        opt.quiet = quiet;
        opt.command_line = "stringnet.run(" + s.file + ")";
        const RunResult r = [&] {
          py::gil_scoped_release release;
          return run_scenario(s.scenario, s.doc, opt);
        }();
        py::dict d;
        d["outcome"] = outcome_name(r.outcome);
        d["t_end"] = r.t_end;
        d["steps"] = r.steps;
        d["wall_s"] = r.wall_s;
        d["out"] = opt.out_dir;
        d["summary"] = to_python(r.summary);
        return d;
      },
      py::arg("path"), py::kw_only(), py::arg("out") = py::none(), py::arg("render") = false,
      py::arg("quiet") = true, py::arg("overrides") = py::dict(),
      "`stringnet run`: runs the scenario to its end into out (default out/<name>); returns "
      "the outcome, t_end, steps, wall_s, out and the summary.json document.");

  m.attr("render_available") = render::Rasterizer::available();
  py::list phases;  // state()["phase"] indexes this
  for (Phase p : {Phase::gathering, Phase::seeking, Phase::enclosing, Phase::herding, Phase::done})
    phases.append(phase_name(p));
  m.attr("PHASES") = py::tuple(phases);
}
