// Barrier lab: a line of 8 defenders holds 7 strings at 0.95 R̄_s while 20 attackers charge it
// head-on at full thrust ū_a for 30 s. For each barrier model (ideal, elastic, rope) prints a
// Markdown table: peak tension, largest stretch, deepest penetration, energy absorbed, crossings;
// exits 1 if any attacker crosses a string or a string stretches beyond R̄_s by more than 1%.
//
// Uses only the physics API (stringnet/physics) and the model headers.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "stringnet/model/scenario.hpp"
#include "stringnet/physics/barrier_side.hpp"
#include "stringnet/physics/world.hpp"

using namespace stringnet;
using namespace stringnet::physics;

namespace {

struct Result {
  double tension = 0.0;      // peak tension over strings and ticks [N]
  double stretch = -1.0;     // largest string length/R̄_s − 1
  double penetration = 0.0;  // deepest overlap of an attacker's disc with a barrier [m]
  double energy = 0.0;       // work of the attackers' contact forces on the barriers [J]
  int crossings = 0;
  int contact_ticks = 0;  // ticks with at least one attacker on a string
};

// Station keeping for a defender: a PD on its position with drag compensation [code, as the
// authors add C_D‖v‖v before saturating], saturated at ū_d by the world.
Vec2 hold(const World& w, int id, Vec2 station, double c_d) {
  const Vec2 r = w.position(id);
  const Vec2 v = w.velocity(id);
  const double k_p = 4.0, k_d = 4.0;
  return k_p * (station - r) - k_d * v + c_d * norm(v) * v;
}

Result run(const Scenario& sc, BarrierModel model) {
  WorldDef wd;
  wd.dt = sc.dt;
  wd.drag = sc.drag;
  wd.substeps = sc.substeps;
  wd.velocity_iterations = sc.velocity_iterations;
  wd.position_iterations = sc.position_iterations;
  World w(wd);

  const double r_bar = sc.strings.max_length;
  const double spacing = 0.95 * r_bar;
  std::vector<int> defenders;
  std::vector<Vec2> stations;
  for (int j = 0; j < 8; ++j) {
    DiscDef d;
    d.team = Team::defender;
    d.position = {j * spacing, 0.0};
    d.radius = sc.defenders.radius;
    d.mass = sc.defenders.mass;
    d.u_max = sc.defenders.u_max;
    defenders.push_back(w.add_disc(d));
    stations.push_back(d.position);
  }
  std::vector<int> strings;
  for (int j = 0; j + 1 < 8; ++j) {
    StringDef s;
    s.a = defenders[static_cast<std::size_t>(j)];
    s.b = defenders[static_cast<std::size_t>(j) + 1];
    s.max_length = r_bar;
    s.model = model;
    s.thickness = sc.strings.thickness;
    s.stiffness = sc.strings.stiffness;  // elastic; the rope keeps StringDef's 20 links of 0.05 kg
    s.damping_ratio = sc.strings.damping_ratio;
    strings.push_back(w.attach_string(s));
  }
  // 20 attackers in a 5 × 4 block facing the middle of the line, 20–35 m away, at rest.
  std::vector<int> attackers;
  const double centre = 3.5 * spacing;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 5; ++col) {
      DiscDef a;
      a.team = Team::attacker;
      a.position = {centre + (col - 2) * 6.0 + (row % 2) * 3.0, -20.0 - 5.0 * row};
      a.radius = sc.attackers.radius;
      a.mass = sc.attackers.mass;
      a.u_max = sc.attackers.u_max;
      attackers.push_back(w.add_disc(a));
    }

  // side[i][s]: the last side of attacker i relative to string s (0: beyond its span)
  std::vector<std::vector<int>> side(attackers.size(), std::vector<int>(strings.size(), 0));
  const double radii = sc.attackers.radius + sc.strings.thickness;
  auto observe = [&](Result& out) {
    for (std::size_t s = 0; s < strings.size(); ++s) {
      const std::vector<Vec2> line = w.string_polyline(strings[s]);
      for (std::size_t i = 0; i < attackers.size(); ++i) {
        const BarrierSide now = barrier_side(line, w.position(attackers[i]));
        if (crossed(side[i][s], now.side)) ++out.crossings;
        side[i][s] = now.side;
        out.penetration = std::max(out.penetration, radii - now.distance);
      }
      out.stretch = std::max(out.stretch, w.string_length(strings[s]) / r_bar - 1.0);
      out.tension = std::max(out.tension, w.string_tension(strings[s]));
    }
    // The barrier pushes attacker i with J n (n from the contact point to its centre); the
    // attacker does −J n·v_i on the barrier over the step.
    for (const BarrierContact& c : w.barrier_contacts()) {
      const Vec2 n = unit(w.position(c.agent) - c.point);
      out.energy += -c.normal_impulse * dot(n, w.velocity(c.agent));
    }
  };

  Result out;
  observe(out);
  const int ticks = static_cast<int>(std::lround(30.0 / sc.dt));
  for (int k = 0; k < ticks; ++k) {
    for (std::size_t j = 0; j < defenders.size(); ++j)
      w.set_control(defenders[j], hold(w, defenders[j], stations[j], sc.drag));
    for (int a : attackers) w.set_control(a, {0.0, sc.attackers.u_max});  // head-on, full ū_a
    w.step();
    observe(out);
    out.contact_ticks += !w.barrier_contacts().empty();
  }
  return out;
}

const char* name(BarrierModel m) {
  switch (m) {
    case BarrierModel::ideal: return "ideal";
    case BarrierModel::elastic: return "elastic";
    case BarrierModel::rope: return "rope";
  }
  return "?";
}

}  // namespace

int main() {
  Scenario sc;  // the project's defaults: ū_a = 7.2, ū_d = 22.14, C_D = 0.2, dt = 0.01
  sc.strings.max_length = 10.0;
  sc.strings.stiffness = 200.0;  // elastic: 200 N/m, ζ = 0.5
  sc.strings.damping_ratio = 0.5;
  bool ok = true;
  std::printf(
      "8 defenders holding 7 strings (R̄_s = %.0f m at 0.95 R̄_s), 20 attackers charging at "
      "ū_a = %.1f m/s² for 30 s\n\n",
      sc.strings.max_length, sc.attackers.u_max);
  std::printf(
      "| model | substeps | peak tension [N] | largest stretch | deepest penetration [cm] | "
      "energy absorbed [J] | crossings | ticks in contact | check |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const BarrierModel model :
       {BarrierModel::ideal, BarrierModel::elastic, BarrierModel::rope}) {
    // The rope wants substeps: under this load its largest stretch is 2.2% at 1 substep, 0.83%
    // at 2, 0.31% at 4 (docs/benchmarks.md "Physics").
    sc.substeps = model == BarrierModel::rope ? 4 : 1;
    const Result r = run(sc, model);
    const bool pass = r.crossings == 0 && r.stretch <= 0.01;
    ok = ok && pass;
    std::printf("| %s | %d | %.1f | %+.3f%% | %.1f | %.1f | %d | %d | %s |\n", name(model),
                sc.substeps, r.tension, 100.0 * r.stretch, 100.0 * r.penetration, r.energy,
                r.crossings, r.contact_ticks, pass ? "ok" : "FAILED");
  }
  return ok ? 0 : 1;
}
