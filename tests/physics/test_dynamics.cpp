// Agent dynamics: r' = v, v' = u − C_D‖v‖v with ‖u‖ ≤ ū [T21 eq (1)-(3)].
#include <catch2/catch.hpp>

#include <box2d/box2d.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "scene.hpp"

using namespace stringnet;
using namespace stringnet::physics;
using namespace stringnet::physics::test;

namespace {

struct Team_ {
  const char* name;
  DiscDef (*make)(Vec2, Vec2);
  double u_max;
};

DiscDef make_attacker(Vec2 r, Vec2 v) { return attacker(r, v); }
DiscDef make_defender(Vec2 r, Vec2 v) { return defender(r, v); }

const Team_ teams[] = {{"attacker", make_attacker, u_attacker},
                       {"defender", make_defender, u_defender}};

}  // namespace

TEST_CASE("controls are clamped to the input bound", "[physics][dynamics]") {
  World w(world_def());
  const int a = w.add_disc(attacker({0, 0}));
  w.set_control(a, {30.0, 40.0});
  CHECK(norm(w.control(a)) == Approx(u_attacker));
  CHECK(w.control(a).x / w.control(a).y == Approx(0.75));  // direction kept
  w.set_control(a, {1.0, -2.0});
  CHECK(w.control(a) == Vec2{1.0, -2.0});  // inside the bound: unchanged
}

TEST_CASE("full thrust reaches the speed bound v̄ = sqrt(ū/C_D)", "[physics][dynamics]") {
  for (const Team_& team : teams) {
    SECTION(team.name) {
      World w(world_def());
      const int i = w.add_disc(team.make({0, 0}, {}));
      const Vec2 dir = unit({0.6, 0.8});
      const double v_bar = std::sqrt(team.u_max / drag);  // [T21 §II]
      double v_peak = 0.0;
      for (int k = 0; k < 1000; ++k) {  // 10 s ≫ the time constant 1/sqrt(ū C_D) < 1 s
        w.set_control(i, 100.0 * dir);  // beyond ū: clamped
        w.step();
        v_peak = std::max(v_peak, norm(w.velocity(i)));
      }
      const Vec2 v = w.velocity(i);
      CHECK(norm(v) == Approx(v_bar).epsilon(0.01));
      CHECK(v_peak <= v_bar * 1.01);  // no overshoot: the bound emerges from the drag
      CHECK(dot(unit(v), dir) == Approx(1.0).epsilon(1e-6));
    }
  }
}

// Full braking from v̄: v' = −ū − C_D v² (1-D). Separating variables,
//   time:     t_stop = atan(v0·sqrt(C_D/ū)) / sqrt(ū C_D),
//   distance: S = ln(1 + C_D v0²/ū) / (2 C_D)          [T21 Assumption 3]
// (from v0 = v̄, S = ln 2/(2 C_D) for both teams). Both the time and the distance are tested.
//
// Box2D integrates with symplectic Euler, v_{n+1} = v_n + h·a(v_n), x_{n+1} = x_n + h·v_{n+1}:
// read as leapfrog, v_n is the velocity over the half-open step that ended at x_n, so braking
// that starts with v_0 starts half a step before x_0, at x_0 − h·v_0/2. With h = 0.01 s the
// naive distance from x_0 is short by that half step (2.5% for attackers, 4.3% for defenders),
// the staggered one is within 1.3%; at 4 substeps (h = 2.5 ms) even the naive one is within 2%.
TEST_CASE("full braking from v̄: stopping time and distance", "[physics][dynamics]") {
  struct Case {
    int substeps;
    bool staggered;  // measure the distance from x_0 − h·v_0/2 (leapfrog reading)
  };
  for (const Case c : {Case{1, true}, Case{4, false}}) {
    for (const Team_& team : teams) {
      DYNAMIC_SECTION(team.name << ", " << c.substeps << " substep(s)") {
        World w(world_def(c.substeps));
        const double u = team.u_max;
        const double v0 = std::sqrt(u / drag);
        const int i = w.add_disc(team.make({0, 0}, {v0, 0}));
        const double h = dt / c.substeps;
        const double x0 = w.position(i).x - (c.staggered ? 0.5 * h * v0 : 0.0);

        double t_stop = -1.0, x_stop = 0.0;
        double v_prev = w.velocity(i).x;
        double x_prev = w.position(i).x;
        for (int k = 1; k < 1000 && t_stop < 0; ++k) {
          w.set_control(i, {-u, 0.0});
          w.step();
          const double v = w.velocity(i).x;
          if (v <= 0.0) {
            // zero crossing inside the last tick, linear in v
            t_stop = (k - 1 + v_prev / (v_prev - v)) * dt;
            x_stop = x_prev;  // the farthest point (the last tick moved back by < h·|v| ≈ 0)
          }
          v_prev = v;
          x_prev = w.position(i).x;
        }
        REQUIRE(t_stop > 0.0);
        const double t_exact = std::atan(v0 * std::sqrt(drag / u)) / std::sqrt(u * drag);
        const double s_exact = std::log(1.0 + drag * v0 * v0 / u) / (2.0 * drag);
        CHECK(t_stop == Approx(t_exact).epsilon(0.02));
        CHECK(x_stop - x0 == Approx(s_exact).epsilon(0.02));
        CHECK(s_exact == Approx(std::log(2.0) / (2.0 * drag)));
      }
    }
  }
}

TEST_CASE("time and step counters", "[physics][dynamics]") {
  World w(world_def(3));
  w.add_disc(attacker({0, 0}));
  for (int k = 0; k < 250; ++k) w.step();
  CHECK(w.steps() == 250);
  CHECK(w.time() == Approx(2.5));
  CHECK(w.num_agents() == 1);
  CHECK(std::string(box2d_version()) == "2.4.1");
}

TEST_CASE("Box2D's profile clock is stopped: the program's b2Timer takes the library's place",
          "[physics]") {
  // Box2D times each step and island through b2Timer; the World's definitions (world.cpp, in
  // every program that links the World, as this one does) make it read 0 without the clock
  // (docs/benchmarks.md "Box2D's profile clock"). With Box2D's own, 20 steps of 400 discs read
  // well over 0 ms.
  b2World raw(b2Vec2(0.0f, 0.0f));
  b2BodyDef def;
  def.type = b2_dynamicBody;
  b2CircleShape disc;
  disc.m_radius = 0.5f;
  for (int j = 0; j < 400; ++j) {
    def.position.Set(static_cast<float>(j) * 3.0f, 0.0f);
    raw.CreateBody(&def)->CreateFixture(&disc, 1.0f);
  }
  for (int k = 0; k < 20; ++k) raw.Step(0.02f, 8, 3);
  CHECK(raw.GetProfile().step == 0.0f);
  CHECK(raw.GetProfile().solve == 0.0f);
  const b2Timer t;
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  CHECK(t.GetMilliseconds() == 0.0f);
}
