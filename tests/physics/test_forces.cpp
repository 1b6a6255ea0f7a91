// String forces: tension from Box2D's joint reactions, the elastic string's stretch, breaking,
// and what a moving string does to the attacker it pushes.
#include <catch2/catch.hpp>

#include <cmath>

#include "scene.hpp"

using namespace stringnet;
using namespace stringnet::physics;
using namespace stringnet::physics::test;

namespace {

StringDef string_def(int a, int b, BarrierModel model, double max_length) {
  StringDef s;
  s.a = a;
  s.b = b;
  s.max_length = max_length;
  s.model = model;
  s.stiffness = 50.0;  // elastic only
  s.damping_ratio = 1.0;
  return s;
}

// Two defenders at rest pulled apart by ±F (controls F/m along the string, m = 1 kg): at rest
// there is no drag, so the string holds exactly F.
void pull(World& w, int a, int b, double f) {
  w.set_control(a, {-f, 0.0});
  w.set_control(b, {f, 0.0});
}

}  // namespace

TEST_CASE("a static string holding a known load reports it as its tension", "[physics][forces]") {
  const double load = 12.5;  // [N]
  for (BarrierModel model : {BarrierModel::ideal, BarrierModel::elastic, BarrierModel::rope}) {
    DYNAMIC_SECTION("model " << model.index) {
      World w(world_def(model == BarrierModel::rope ? 4 : 1));
      const int a = w.add_disc(defender({0, 0}));
      const int b = w.add_disc(defender({20, 0}));
      const int s = w.attach_string(string_def(a, b, model, 20.0));
      for (int k = 0; k < 1000; ++k) {  // 10 s: the elastic string settles (ζ = 1)
        pull(w, a, b, load);
        w.step();
      }
      INFO("tension " << w.string_tension(s) << " N, speed " << norm(w.velocity(b)));
      CHECK(norm(w.velocity(b)) < 1e-2);  // static
      CHECK(w.string_tension(s) == Approx(load).epsilon(0.01));
      CHECK(w.string_length(s) == Approx(w.string_chord(s)).epsilon(1e-3));  // taut
    }
  }
  SECTION("a slack string carries nothing") {
    World w(world_def());
    const int a = w.add_disc(defender({0, 0}));
    const int b = w.add_disc(defender({10, 0}));
    const int s = w.attach_string(string_def(a, b, BarrierModel::ideal, 20.0));
    w.step();
    CHECK(w.string_tension(s) == 0.0);
  }
}

TEST_CASE("an elastic string stretches by F/k under a constant pull", "[physics][forces]") {
  // Attached at 30 m (its rest length L_0), R̄_s = 40 m: the spring alone holds the pull.
  for (const double k : {20.0, 50.0, 200.0}) {
    for (const double f : {2.0, 10.0}) {
      DYNAMIC_SECTION("k " << k << " N/m, F " << f << " N") {
        World w(world_def());
        const int a = w.add_disc(defender({0, 0}));
        const int b = w.add_disc(defender({30, 0}));
        StringDef sd = string_def(a, b, BarrierModel::elastic, 40.0);
        sd.stiffness = k;
        const int s = w.attach_string(sd);
        for (int k_step = 0; k_step < 2000; ++k_step) {
          pull(w, a, b, f);
          w.step();
        }
        CHECK(w.string_chord(s) - 30.0 == Approx(f / k).epsilon(0.02));
        CHECK(w.string_tension(s) == Approx(f).epsilon(0.02));
      }
    }
  }
  SECTION("below its rest length it is slack (it never pushes)") {
    World w(world_def());
    const int a = w.add_disc(defender({0, 0}));
    const int b = w.add_disc(defender({30, 0}));
    const int s = w.attach_string(string_def(a, b, BarrierModel::elastic, 40.0));
    for (int k = 0; k < 100; ++k) {
      pull(w, a, b, -5.0);  // pushed together
      w.step();
    }
    CHECK(w.string_chord(s) < 29.0);
    CHECK(w.string_tension(s) == 0.0);
  }
}

TEST_CASE("a string breaks at its break tension", "[physics][forces]") {
  const double limit = 15.0;  // [N]
  for (BarrierModel model : {BarrierModel::ideal, BarrierModel::elastic, BarrierModel::rope}) {
    DYNAMIC_SECTION("model " << model.index << ", a pull ramped up at 2 N/s") {
      World w(world_def(model == BarrierModel::rope ? 4 : 1));
      const int a = w.add_disc(defender({0, 0}));
      const int b = w.add_disc(defender({20, 0}));
      StringDef sd = string_def(a, b, model, 20.0);
      sd.break_tension = limit;
      const int s = w.attach_string(sd);
      double f = 0.0, tension_before = 0.0;
      int breaks = 0;
      for (int k = 0; k < 1000 && w.has_string(s); ++k) {
        f += 0.02;  // 2 N/s from 0: quasi-static
        tension_before = w.string_tension(s);
        pull(w, a, b, f);
        w.step();
        breaks += static_cast<int>(w.broken_strings().size());
        if (!w.broken_strings().empty()) {
          REQUIRE(w.broken_strings().size() == 1);
          CHECK(w.broken_strings()[0].string_id == s);
          CHECK(w.broken_strings()[0].tension > limit);  // the tension it broke at
        }
      }
      CHECK(breaks == 1);
      CHECK_FALSE(w.has_string(s));
      CHECK(w.strings().empty());
      CHECK(f == Approx(limit).epsilon(0.01));  // it gave way at the set tension
      CHECK(tension_before <= limit);
      for (int k = 0; k < 100; ++k) {
        pull(w, a, b, f);
        w.step();
        CHECK(w.broken_strings().empty());  // reported once
      }
      CHECK(w.position(b).x - w.position(a).x > 25.0);  // nothing holds them any more
    }
  }
  SECTION("a load above it breaks the string after break_duration, one below it never") {
    for (const double load : {14.0, 16.0}) {
      World w(world_def());
      const int a = w.add_disc(defender({0, 0}));
      const int b = w.add_disc(defender({20, 0}));
      StringDef sd = string_def(a, b, BarrierModel::ideal, 20.0);
      sd.break_tension = limit;
      sd.break_duration = 0.5;
      const int s = w.attach_string(sd);
      int broke_at = -1;
      for (int k = 0; k < 300 && broke_at < 0; ++k) {
        pull(w, a, b, load);
        w.step();
        if (!w.broken_strings().empty()) broke_at = k + 1;
      }
      if (load < limit) {
        CHECK(broke_at == -1);
        CHECK(w.has_string(s));
      } else {
        CHECK(broke_at == 50);  // 0.5 s above the limit from the first step
      }
    }
  }
}

TEST_CASE("a moving string is held back by its defenders' thrust", "[physics][forces]") {
  // Two defenders drive a string held at 0.95 R̄_s into an attacker. The string is no
  // infinite-mass pusher: attacker and defenders end at the speed where thrusts and drags
  // balance, F_push − m C_D v² (per body) summed to zero.
  const double r_bar = 40.0;
  auto run = [&](double u_pushers, double u_attacker_along) {
    World w(world_def());
    DiscDef da = defender({0, 0});
    DiscDef db = defender({0.95 * r_bar, 0});
    da.u_max = db.u_max = u_pushers;
    const int a = w.add_disc(da);
    const int b = w.add_disc(db);
    w.attach_string(string_def(a, b, BarrierModel::ideal, r_bar));
    const int i = w.add_disc(attacker({0.475 * r_bar, 5.0}));  // at the middle
    double top = 0.0;
    for (int k = 0; k < 400; ++k) {  // 4 s: the balance is reached within ~1 s
      w.set_control(a, {0.0, u_pushers});
      w.set_control(b, {0.0, u_pushers});
      w.set_control(i, {0.0, u_attacker_along});
      w.step();
      top = std::max(top, norm(w.velocity(i)));
    }
    return std::pair{top, norm(w.velocity(i))};
  };
  const double v_bar_a = std::sqrt(u_attacker / drag);
  SECTION("pushers as strong as the attacker, which flees: never above v̄_a") {
    const auto [top, end] = run(u_attacker, u_attacker);
    CHECK(top <= 1.02 * v_bar_a);
    CHECK(end == Approx(v_bar_a).epsilon(0.02));  // (2ū + ū)/(3 C_D) = v̄_a²
  }
  SECTION("full-thrust defenders against a resisting attacker: the three-body balance") {
    const auto [top, end] = run(u_defender, -u_attacker);
    const double v_star = std::sqrt((2.0 * u_defender - u_attacker) / (3.0 * drag));
    INFO("v* = " << v_star << " m/s, v̄_d = " << std::sqrt(u_defender / drag) << " m/s");
    CHECK(end == Approx(v_star).epsilon(0.02));
    CHECK(top <= 1.02 * v_star);  // a kinematic string would carry it at v̄_d = 10.5 m/s
  }
}
