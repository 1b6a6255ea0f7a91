// barrier_side: the crossing geometry used by the barrier tests and the example.
#include <catch2/catch.hpp>

#include "stringnet/physics/barrier_side.hpp"

using namespace stringnet;
using namespace stringnet::physics;

TEST_CASE("side of a straight barrier", "[physics][geometry]") {
  const std::vector<Vec2> p{{0, 0}, {10, 0}};
  CHECK(barrier_side(p, {5, 2}).side == 1);
  CHECK(barrier_side(p, {5, -2}).side == -1);
  CHECK(barrier_side(p, {5, -2}).distance == Approx(2.0));
  CHECK(barrier_side(p, {-1, 1}).side == 0);  // beyond the span
  CHECK(barrier_side(p, {12, -1}).side == 0);
  CHECK(crossed(1, -1));
  CHECK_FALSE(crossed(1, 0));
  CHECK_FALSE(crossed(0, -1));
  CHECK_FALSE(crossed(-1, -1));
}

TEST_CASE("side of a bent barrier", "[physics][geometry]") {
  // a V bulging towards −y: a point in the notch is on the + side, below the tip on the − side
  const std::vector<Vec2> p{{0, 0}, {5, -3}, {10, 0}};
  CHECK(barrier_side(p, {5, -1}).side == 1);
  CHECK(barrier_side(p, {5, -4}).side == -1);
  CHECK(barrier_side(p, {5, -4}).distance == Approx(1.0));
  // close to the vertex, from outside the bend: the pseudo-normal keeps the sign
  CHECK(barrier_side(p, {5.2, -3.5}).side == -1);
  CHECK(barrier_side(p, {4.8, -3.5}).side == -1);
  CHECK(barrier_side(p, {2, 0.5}).side == 1);
}
