// Barrier lab: for each barrier model (assets/scenarios/barrier_ideal.json, barrier_elastic.json,
// barrier_rope.json) 8 defenders hold a line of 7 strings at 0.95 R̄_s (the "held_line"
// defenders) while 20 "pushing" attackers drive into it at full thrust ū_a for 30 s. Prints a
// Markdown table: peak tension, largest stretch, deepest penetration, energy absorbed,
// crossings; exits 1 if any attacker crosses an unbroken string or a string stretches beyond
// R̄_s by more than 1%.
//
// Runs the scenarios through the loop (stringnet/sandbox) and reads the strings' loads, the
// contacts and the barriers' polylines after every tick.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "stringnet/physics/barrier_side.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

using namespace stringnet;

namespace {

struct Result {
  int substeps = 1;
  double tension = 0.0;      // peak tension over strings and ticks [N]
  double stretch = -1.0;     // largest string length/R̄_s − 1
  double penetration = 0.0;  // deepest overlap of an attacker's disc with a barrier [m]
  double energy = 0.0;       // work of the attackers' contact forces on the barriers [J]
  int crossings = 0;
  int contact_ticks = 0;  // ticks with at least one attacker on a string
};

Result run(const Scenario& sc) {
  Simulation sim(sc);
  physics::World& w = sim.world();
  Result out;
  out.substeps = sc.substeps;
  // side[string id][attacker]: the last side seen (0: beyond the span)
  std::map<int, std::vector<int>> side;
  const double radii = sc.attackers.radius + sc.strings.thickness;
  while (!sim.finished()) {
    sim.tick();
    const Observation& obs = sim.observation();
    for (const int id : w.strings()) {
      const std::vector<Vec2> line = w.string_polyline(id);
      auto [it, fresh] = side.try_emplace(id, obs.attackers.size(), 0);
      for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
        const physics::BarrierSide now = physics::barrier_side(line, obs.attackers[i].r);
        out.crossings += !fresh && physics::crossed(it->second[i], now.side);
        it->second[i] = now.side;
        out.penetration = std::max(out.penetration, radii - now.distance);
      }
    }
    for (const StringLoad& l : sim.string_loads()) {
      out.stretch = std::max(out.stretch, l.length / sc.strings.max_length - 1.0);
      out.tension = std::max(out.tension, l.tension);
    }
    // The barrier pushes attacker i with J n (n from the contact point to its centre); the
    // attacker does −J n·v_i on the barrier over the tick.
    for (const StringContact& c : sim.string_contacts()) {
      const AgentState& a = obs.attackers[static_cast<std::size_t>(c.attacker)];
      out.energy += -c.normal_impulse * dot(unit(a.r - c.point), a.v);
    }
    out.contact_ticks += !sim.string_contacts().empty();
  }
  return out;
}

}  // namespace

int main() {
  bool ok = true;
  std::printf(
      "| model | substeps | peak tension [N] | largest stretch | deepest penetration [cm] | "
      "energy absorbed [J] | crossings | ticks in contact | check |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const std::string model : {"ideal", "elastic", "rope"}) {
    const Scenario sc = load_scenario_file(std::string(STRINGNET_SOURCE_DIR) +
                                           "/assets/scenarios/barrier_" + model + ".json");
    const Result r = run(sc);
    const bool pass = r.crossings == 0 && r.stretch <= 0.01;
    ok = ok && pass;
    std::printf("| %s | %d | %.1f | %+.3f%% | %.1f | %.1f | %d | %d | %s |\n", model.c_str(),
                r.substeps, r.tension, 100.0 * r.stretch, 100.0 * r.penetration, r.energy,
                r.crossings, r.contact_ticks, pass ? "ok" : "FAILED");
  }
  return ok ? 0 : 1;
}
