// A user's own attacker controller, registered by name and chosen by the scenario: a "kamikaze"
// swarm in which every attacker flies at P with full thrust, u = ū_a·(r_P − r)/‖r_P − r‖,
// ignoring defenders, strings and the other attackers (the quadratic drag alone caps its speed at
// v̄_a). It registers "kamikaze" for the attackers, then runs the paper scenario twice against the
// same defenders (the StringNet herding team): with the scenario's attackers ("swarm", the
// AttackerSwarm model), then with controllers.attackers = "kamikaze" set as an override of the
// scenario document (the loader checks the name against the registry), and prints what happened.
//
//   custom_controller [SCENARIO.json] [T_MAX]
//
// A controller reads an Observation and writes its part of the Commands (act); perceive, allocate,
// fill_snapshot and drain_events are optional stages. clone() must copy all its memory, so that a
// copied simulation state steps identically.
// Exit status 0 when both runs completed (whatever their outcome), 1 on an invariant broken.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <fstream>

#include "stringnet/controllers/controller.hpp"
#include "stringnet/controllers/registry.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

using namespace stringnet;

namespace {

/// Every active attacker accelerates straight at the centre of P with ‖u‖ = ū_a; the breached
/// and herded ones (attacker_active false) are left alone. It has no memory to clone.
class Kamikaze final : public Controller {
 public:
  explicit Kamikaze(const Scenario& s)
      : target_(s.protected_area.center), u_max_(s.attackers.u_max) {}

  void act(const Observation& obs, Commands& cmd) override {
    for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
      const bool active = obs.attacker_active.empty() || obs.attacker_active[i];
      cmd.u_attackers[i] = active ? u_max_ * unit(target_ - obs.attackers[i].r) : Vec2{};
    }
  }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<Kamikaze>(*this); }

 private:
  Vec2 target_;   // r_P [m]
  double u_max_;  // ū_a [m/s²]
};

struct Summary {
  Outcome outcome = Outcome::running;
  double t_end = 0.0;
  double first_breach = -1.0;  // [s], -1: none
  RunFigures figures;
  int splits = 0;  // split-plan entries fired (the default model's ground-truth events)
};

/// Runs the scenario to its end with the controllers it names.
Summary run(const Scenario& scenario) {
  Simulation sim(scenario);
  Summary s;
  while (!sim.finished()) {
    sim.tick();
    for (const Event& e : sim.tick_events()) {
      if (std::holds_alternative<BreachEvent>(e.data) && s.first_breach < 0.0) s.first_breach = e.t;
      if (std::holds_alternative<AttackerSplitEvent>(e.data)) ++s.splits;
    }
  }
  s.outcome = sim.outcome();
  s.t_end = sim.time();
  s.figures = sim.figures();
  return s;
}

void print(const char* who, const Summary& s, int num_attackers) {
  std::printf(
      "%-13s outcome %-8s at t = %6.1f s: %2d of %d breached, %2d herded, %d splits, "
      "first breach %s%.1f s, string crossings %d, max |u_a| %.2f m/s^2\n",
      who, outcome_name(s.outcome), s.t_end, s.figures.breached, num_attackers, s.figures.herded,
      s.splits,
      s.first_breach < 0.0 ? "none " : "at t = ", s.first_breach < 0.0 ? 0.0 : s.first_breach,
      s.figures.string_crossings, s.figures.max_u_attacker);
}

}  // namespace

int main(int argc, char** argv) try {
  const std::string path =
      argc > 1 ? argv[1] : std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/paper_18v18.json";
  // Registered before the scenario that names it is loaded.
  register_controller(Team::attacker, "kamikaze",
                      [](const Scenario& s) { return std::make_unique<Kamikaze>(s); });
  Scenario scenario, kamikaze_scenario;
  try {
    scenario = load_scenario_file(path);
    std::ifstream in(path);
    nlohmann::json doc = nlohmann::json::parse(in);
    apply_override(doc, "controllers.attackers=\"kamikaze\"", path);
    kamikaze_scenario = scenario_from_json(doc, path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (argc > 2) scenario.t_max = kamikaze_scenario.t_max = std::atof(argv[2]);

  std::printf("%s: %d attackers, %d defenders, t_max %.0f s\n", scenario.name.c_str(),
              scenario.num_attackers(), scenario.num_defenders(), scenario.t_max);
  const Summary model = run(scenario);
  print("AttackerSwarm", model, scenario.num_attackers());
  const Summary kamikaze = run(kamikaze_scenario);
  print("Kamikaze", kamikaze, scenario.num_attackers());

  // The loop clamps every control to ū; the barrier keeps every attacker on its side.
  const double u_bar = scenario.attackers.u_max * (1.0 + 1e-9);
  const bool ok = model.figures.max_u_attacker <= u_bar &&
                  kamikaze.figures.max_u_attacker <= u_bar && model.figures.nonfinite_states == 0 &&
                  kamikaze.figures.nonfinite_states == 0;
  return ok ? 0 : 1;
} catch (const std::exception& e) {  // a failed write, a malformed file, ...
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
