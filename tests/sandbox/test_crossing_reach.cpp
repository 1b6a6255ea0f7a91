// crossing_reach: every attacker that changes side of a string within its span at both times (the
// loop's crossing test) starts within the bound of the string's segment; and the bound is small
// for the small motions of one tick (a cull that keeps few attackers).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "crossing_reach.hpp"
#include "stringnet/controllers/potentials.hpp"

using namespace stringnet;

namespace {

bool crosses(Vec2 a0, Vec2 b0, Vec2 a1, Vec2 b1, Vec2 p0, Vec2 p1) {
  if ((cross(b0 - a0, p0 - a0) >= 0) == (cross(b1 - a1, p1 - a1) >= 0)) return false;
  const double l0 = segment_param(p0, a0, b0), l1 = segment_param(p1, a1, b1);
  return l0 >= 0 && l0 <= 1 && l1 >= 0 && l1 <= 1;
}

}  // namespace

TEST_CASE("crossing_reach bounds the distance of every crossing attacker") {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto disc = [&](double r) {  // a point uniform in the disc of radius r
    for (;;) {
      const Vec2 q{u(g), u(g)};
      if (norm2(q) <= 1.0) return r * q;
    }
  };
  int found = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const double L = 1.0 + 30.0 * (u(g) + 1.0);
    const Vec2 a0 = disc(100.0), b0 = a0 + L * Vec2{std::cos(3.0 * u(g)), std::sin(3.0 * u(g))};
    // String ends moving up to 0.45 L (a rotation of up to ~50° in one step), attackers up to 20 m.
    const double delta = 0.45 * L * (u(g) + 1.0) / 2.0, moved = 20.0 * (u(g) + 1.0) / 2.0;
    const Vec2 a1 = a0 + disc(delta), b1 = b0 + disc(delta);
    const Vec2 p0 = a0 + (u(g) + 0.5) * (b0 - a0) + disc(2.0 * L + 3.0 * (delta + moved));
    const Vec2 p1 = p0 + disc(moved);
    if (!crosses(a0, b0, a1, b1, p0, p1)) continue;
    ++found;
    const double d = distance(p0, closest_point_on_segment(p0, a0, b0));
    const double reach = crossing_reach(a0, b0, a1, b1, moved);
    INFO("trial " << trial << ": d = " << d << ", reach = " << reach);
    REQUIRE(d <= reach);
  }
  CHECK(found > 200);  // the test sees crossings
  // One tick of the paper run: ends and attackers move ≤ 0.3 m, a 25 m string.
  CHECK(crossing_reach({0, 0}, {25, 0}, {0.3, 0}, {25, 0.3}, 0.3) < 1.5);
  // Unbounded: the ends move by half the string or more, or a motion that is not finite.
  CHECK(std::isinf(crossing_reach({0, 0}, {10, 0}, {0, 5}, {10, 0}, 1.0)));
  CHECK(std::isinf(crossing_reach({0, 0}, {10, 0}, {0, 0}, {10, 0}, INFINITY)));
}
