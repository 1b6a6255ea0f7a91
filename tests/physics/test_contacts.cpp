// Contacts are collected after the step: barrier–attacker and agent–agent events.
#include <catch2/catch.hpp>

#include "scene.hpp"

using namespace stringnet;
using namespace stringnet::physics;
using namespace stringnet::physics::test;

TEST_CASE("an attacker pushed into a barrier is reported, and passes once the string is cut",
          "[physics][contacts]") {
  for (BarrierModel model : {BarrierModel::ideal, BarrierModel::rope}) {
    DYNAMIC_SECTION((model == BarrierModel::ideal ? "ideal" : "rope")) {
      World w(world_def());
      const int a = w.add_disc(defender({0, 0}));
      const int b = w.add_disc(defender({20, 0}));
      StringDef sd;
      sd.a = a;
      sd.b = b;
      sd.max_length = 20.0;
      sd.model = model;
      const int s = w.attach_string(sd);
      const int i = w.add_disc(attacker({10, -3}));
      auto hold = [&] {
        w.set_control(a, {-u_defender, 0.0});
        w.set_control(b, {u_defender, 0.0});
        w.set_control(i, {0.0, u_attacker});
      };
      int touching = 0;
      for (int k = 0; k < 300; ++k) {
        hold();
        w.step();
        for (const BarrierContact& c : w.barrier_contacts()) {
          CHECK(c.string_id == s);
          CHECK(c.agent == i);
          // where it pushes, on the string (a rope bulges and drags its ends along)
          const BarrierSide on = barrier_side(w.string_polyline(s), c.point);
          CHECK(on.distance < sd.thickness + 0.02);
          CHECK(distance(c.point, w.position(i)) == Approx(0.5).margin(0.05));  // on its rim
          ++touching;
        }
        CHECK(w.agent_contacts().empty());  // the attacker touches only the string
      }
      CHECK(touching > 150);  // pushed against it, touching most of the time
      CHECK(barrier_side(w.string_polyline(s), w.position(i)).side == -1);  // still on its side
      const double y_cut = w.position(i).y;
      // the push reaches the defenders (they thrust along the string, not against the push):
      // the string drags its ends along
      CHECK(w.position(a).y > 0.1);
      CHECK(w.position(b).y > 0.1);

      w.cut_string(s);
      CHECK_FALSE(w.has_string(s));
      for (int k = 0; k < 200; ++k) {
        hold();
        w.step();
        CHECK(w.barrier_contacts().empty());
      }
      CHECK(w.position(i).y > y_cut + 5.0);  // the attacker passes where the string was
      // and the defenders are free: nothing holds them at 20 m any more
      CHECK(distance(w.position(a), w.position(b)) > 25.0);
    }
  }
}

TEST_CASE("agents touching each other are reported once, in order", "[physics][contacts]") {
  World w(world_def());
  const int x = w.add_disc(attacker({0, 0}));
  const int y = w.add_disc(attacker({3, 0}));
  const int d = w.add_disc(defender({20, 0}));
  int steps_touching = 0;
  for (int k = 0; k < 300; ++k) {
    w.set_control(x, {u_attacker, 0.0});
    w.set_control(y, {-u_attacker, 0.0});
    w.step();
    const auto& c = w.agent_contacts();
    REQUIRE(c.size() <= 1);
    if (!c.empty()) {
      CHECK(c[0].a == x);
      CHECK(c[0].b == y);
      ++steps_touching;
    }
  }
  CHECK(steps_touching > 200);
  CHECK(distance(w.position(x), w.position(y)) == Approx(1.0).margin(0.02));  // discs touch
  CHECK(w.position(d) == Vec2{20.0, 0.0});
}
