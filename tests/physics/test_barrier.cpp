// String barriers: impenetrable, never longer than R̄_s, slack below it (docs/method.md
// "Barrier physics"; a chain of joints stretches, Box2D manual "Loose Ends").
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "scene.hpp"
#include "stringnet/model/names.hpp"

using namespace stringnet;
using namespace stringnet::physics;
using namespace stringnet::physics::test;

namespace {

constexpr double r_bar = 40.0;  // R̄_s [m]

StringDef string_def(int a, int b, BarrierModel model) {
  StringDef s;
  s.a = a;
  s.b = b;
  s.max_length = r_bar;
  s.model = model;
  s.rope_damping = 0.0;  // undamped links: the hardest case for the stretch bounds below
  return s;
}

const char* model_name(BarrierModel m) { return name_of(m); }

struct Charge {
  int crossings = 0;           // side flips within the span, or ending on the far side
  double min_clearance = 1e9;  // closest approach of the attacker's centre to the barrier [m]
  int contacts = 0;            // ticks with a barrier contact
};

// One attacker charges the string held at R̄_s (each defender thrusts outwards at ū_d) at
// angle `phi` from the normal, aiming at the point `offset`·R̄_s along it, from `side`, at full
// speed v̄_a and full thrust ū_a for 4 s (24 m: far past the string if it were not there).
// With `cut`, the string is cut before the charge and the same checks run against the chord:
// the control experiment showing that the checks do see crossings.
Charge charge(BarrierModel model, int substeps, double offset, double phi, int side,
              bool cut = false) {
  World w(world_def(substeps));
  const int a = w.add_disc(defender({0, 0}));
  const int b = w.add_disc(defender({r_bar, 0}));
  const int s = w.attach_string(string_def(a, b, model));
  if (cut) w.cut_string(s);
  auto barrier = [&] {
    return cut ? std::vector<Vec2>{w.position(a), w.position(b)} : w.string_polyline(s);
  };
  const Vec2 aim{offset * r_bar, 0.0};
  const Vec2 dir = heading(-side * std::numbers::pi / 2 + phi);  // towards the string
  const double v_bar = std::sqrt(u_attacker / drag);
  const int i = w.add_disc(attacker(aim - 4.0 * dir, v_bar * dir));

  Charge out;
  int last = barrier_side(barrier(), w.position(i)).side;  // 0 if it starts beyond an end
  REQUIRE(last != -side);
  for (int k = 0; k < 400; ++k) {
    w.set_control(a, {-u_defender, 0.0});
    w.set_control(b, {u_defender, 0.0});
    w.set_control(i, u_attacker * dir);
    w.step();
    const BarrierSide now = barrier_side(barrier(), w.position(i));
    if (now.side != 0) {
      out.min_clearance = std::min(out.min_clearance, now.distance);
      if (crossed(last, now.side)) ++out.crossings;
    }
    last = now.side;
    if (!w.barrier_contacts().empty()) ++out.contacts;
  }
  if (crossed(side, last)) ++out.crossings;  // ended on the far side, within the span
  return out;
}

}  // namespace

TEST_CASE("no attacker crosses a string at maximum length", "[physics][barrier]") {
  const double radii = 0.5 + 0.1;  // attacker radius + barrier thickness
  for (BarrierModel model : {BarrierModel::ideal, BarrierModel::rope}) {
    DYNAMIC_SECTION(model_name(model)) {
      std::mt19937_64 rng(20200707);
      std::uniform_real_distribution<double> offset(0.05, 0.95);
      std::uniform_real_distribution<double> angle(-1.3, 1.3);  // ±75° from the normal
      std::bernoulli_distribution left(0.5);
      int crossings = 0, hits = 0;
      double clearance = 1e9;
      for (int n = 0; n < 200; ++n) {
        const Charge c = charge(model, 1, offset(rng), angle(rng), left(rng) ? 1 : -1);
        crossings += c.crossings;
        hits += c.contacts > 0;
        clearance = std::min(clearance, c.min_clearance);
      }
      INFO("smallest clearance " << clearance << " m");
      CHECK(crossings == 0);
      CHECK(hits >= 190);  // the charges do hit the string (some slide off past an end)
      // Penetration (radii − clearance) stays within centimetres. Ideal: the light dynamic rod
      // (0.05 kg) is stopped by the solver within two ticks of travel at v̄_a, 12 cm (measured
      // 12.4 cm). Rope: links are dynamic, without continuous collision against discs, so one
      // tick of travel, 6 cm (measured 5.6 cm).
      CHECK(clearance > radii - (model == BarrierModel::ideal ? 0.13 : 0.08));
    }
  }
  SECTION("control: without the string, the same charges cross") {
    std::mt19937_64 rng(20200707);
    std::uniform_real_distribution<double> offset(0.05, 0.95);
    std::uniform_real_distribution<double> angle(-1.3, 1.3);
    std::bernoulli_distribution left(0.5);
    int crossed = 0;
    for (int n = 0; n < 50; ++n)
      crossed += charge(BarrierModel::ideal, 1, offset(rng), angle(rng), left(rng) ? 1 : -1, true)
                     .crossings > 0;
    CHECK(crossed >= 45);  // all but those aimed so obliquely near an end that they pass beyond
  }
}

TEST_CASE("a string never stretches beyond R̄_s", "[physics][barrier]") {
  // A defender pulls away at full ū_d from a defender that thrusts the opposite way (equal
  // masses) or from a heavy anchor (100:1), starting taut at R̄_s (a steady pull) or from R̄_s/2
  // (the string jerks taut at ≈ v̄_d = 10.5 m/s). 5 s each; the largest chord/R̄_s − 1.
  struct Case {
    BarrierModel model;
    int substeps;
    double anchor_mass;
    double link_mass;
    double start;  // initial distance / R̄_s
  };
  // Rope stretch falls as 1/substeps² (docs/benchmarks.md "Physics"): one substep keeps the
  // steady 100:1 pull within 0.5% but the jerk reaches 1.3%; two substeps keep both under 0.2%.
  // At a 100:1 ratio of a defender to a link (0.01 kg links), four substeps are needed.
  const Case cases[] = {
      {BarrierModel::ideal, 1, 1.0, 0.05, 1.0},   {BarrierModel::ideal, 1, 100.0, 0.05, 1.0},
      {BarrierModel::ideal, 1, 100.0, 0.05, 0.5}, {BarrierModel::rope, 1, 1.0, 0.05, 1.0},
      {BarrierModel::rope, 1, 100.0, 0.05, 1.0},  {BarrierModel::rope, 2, 100.0, 0.05, 0.5},
      {BarrierModel::rope, 4, 1.0, 0.01, 0.5},    {BarrierModel::rope, 4, 100.0, 0.01, 1.0},
      {BarrierModel::rope, 4, 100.0, 0.01, 0.5},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(model_name(c.model)
                    << ", " << c.substeps << " substep(s), anchor " << c.anchor_mass
                    << " kg, links " << c.link_mass << " kg, start " << c.start << " R̄_s") {
      World w(world_def(c.substeps));
      const bool counter = c.anchor_mass == 1.0;
      const int a = w.add_disc(defender({0, 0}, {}, c.anchor_mass));
      const int b = w.add_disc(defender({c.start * r_bar, 0}));
      StringDef sd = string_def(a, b, c.model);
      sd.rope_link_mass = c.link_mass;
      const int s = w.attach_string(sd);
      double stretch = -1.0;
      double chord_end = 0.0;
      for (int k = 0; k < 500; ++k) {
        w.set_control(b, {u_defender, 0.0});
        w.set_control(a, {counter ? -u_defender : 0.0, 0.0});
        w.step();
        stretch = std::max(stretch, w.string_chord(s) / r_bar - 1.0);
        chord_end = w.string_chord(s);
      }
      INFO("largest stretch " << 100 * stretch << "%");
      CHECK(stretch <= 0.01);
      CHECK(chord_end > 0.97 * r_bar);  // and it does hold the pull
    }
  }
}

TEST_CASE("a string is slack below R̄_s", "[physics][barrier]") {
  // Min length ≈ 0 and no stiffness: two defenders drifting towards each other are not
  // pushed apart. The ideal string is massless; its collision rod (0.05 kg) is the only load,
  // its inertia carried by the defenders: free drift under drag, v = v0/(1 + C_D v0 t), within
  // the rod's share of the mass.
  World w(world_def());
  const int a = w.add_disc(defender({0, 0}, {3, 0}));
  const int b = w.add_disc(defender({30, 0}, {-3, 0}));
  const int s = w.attach_string(string_def(a, b, BarrierModel::ideal));
  for (int k = 0; k < 100; ++k) w.step();
  const double v = 3.0 / (1.0 + drag * 3.0 * 1.0);
  CHECK(w.velocity(a).x == Approx(v).epsilon(0.02));
  CHECK(w.velocity(b).x == Approx(-v).epsilon(0.02));
  CHECK(w.string_chord(s) < 30.0 - 2 * 2.0);
  CHECK(w.string_tension(s) == 0.0);
}

TEST_CASE("barrier geometry: polylines and the folded rope", "[physics][barrier]") {
  World w(world_def());
  const int a = w.add_disc(defender({0, 0}));
  const int b = w.add_disc(defender({12, 5}));  // 13 m apart, closer than the 40 m rope
  const int c = w.add_disc(defender({-20, 0}));
  const int ideal = w.attach_string(string_def(a, b, BarrierModel::ideal));
  StringDef odd = string_def(a, c, BarrierModel::rope);
  odd.rope_links = 7;
  const int rope_even = w.attach_string(string_def(b, c, BarrierModel::rope));
  const int rope_odd = w.attach_string(odd);

  const std::vector<Vec2> line = w.string_polyline(ideal);
  REQUIRE(line.size() == 2);
  CHECK(line[0] == w.position(a));
  CHECK(line[1] == w.position(b));
  CHECK(w.string_chord(ideal) == Approx(13.0));

  for (const int s : {rope_even, rope_odd}) {
    const auto [end_a, end_b] = w.string_ends(s);
    const int links = s == rope_odd ? 7 : 20;
    const std::vector<Vec2> p = w.string_polyline(s);
    REQUIRE(p.size() == static_cast<std::size_t>(links) + 1);
    CHECK(distance(p.front(), w.position(end_a)) < 1e-4);
    CHECK(distance(p.back(), w.position(end_b)) < 1e-4);
    // laid folded: every link at its full length, the rope length is R̄_s
    double length = 0.0;
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      CHECK(distance(p[k], p[k + 1]) == Approx(r_bar / links).epsilon(1e-4));
      length += distance(p[k], p[k + 1]);
    }
    CHECK(length == Approx(r_bar).epsilon(1e-4));
  }
  // the layout is a valid rest state: a few ticks later the joints are still closed
  for (int k = 0; k < 50; ++k) w.step();
  for (const int s : {rope_even, rope_odd}) {
    const std::vector<Vec2> p = w.string_polyline(s);
    const auto [end_a, end_b] = w.string_ends(s);
    CHECK(distance(p.front(), w.position(end_a)) < 0.01);
    CHECK(distance(p.back(), w.position(end_b)) < 0.01);
  }
}

TEST_CASE("string ids are never reused and listed in order", "[physics][barrier]") {
  World w(world_def());
  const int a = w.add_disc(defender({0, 0}));
  const int b = w.add_disc(defender({10, 0}));
  const int c = w.add_disc(defender({20, 0}));
  const int s0 = w.attach_string(string_def(a, b, BarrierModel::ideal));
  const int s1 = w.attach_string(string_def(b, c, BarrierModel::rope));
  CHECK(s0 != s1);
  CHECK(w.strings() == std::vector<int>{s0, s1});
  w.cut_string(s0);
  CHECK_FALSE(w.has_string(s0));
  const int s2 = w.attach_string(string_def(a, b, BarrierModel::ideal));
  CHECK(s2 != s0);
  CHECK(s2 > s1);
  CHECK(w.strings() == std::vector<int>{s1, s2});
  CHECK(w.string_ends(s2) == std::pair<int, int>{a, b});
  w.cut_string(s1);
  w.cut_string(s2);
  CHECK(w.strings().empty());
  for (int k = 0; k < 10; ++k) w.step();  // the world runs on without them
}
