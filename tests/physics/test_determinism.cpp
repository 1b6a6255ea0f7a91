// Determinism: same creation order and controls give bit-identical states (state_hash).
#include <catch2/catch.hpp>

#include <random>

#include "scene.hpp"

using namespace stringnet;
using namespace stringnet::physics;
using namespace stringnet::physics::test;

namespace {

// 18 defenders in a line joined by strings (ideal and rope alternating) and 18 attackers
// charging them, all under random controls from `seed`; `steps` ticks.
std::uint64_t run(std::uint64_t seed, int steps) {
  World w(world_def(2));
  std::vector<int> defenders, attackers;
  for (int j = 0; j < 18; ++j) defenders.push_back(w.add_disc(defender({j * 9.0, 0.0})));
  for (int j = 0; j < 18; ++j)
    attackers.push_back(w.add_disc(attacker({j * 9.0 + 4.5, -15.0 - (j % 3) * 2.0})));
  for (int j = 0; j + 1 < 18; ++j) {
    StringDef s;
    s.a = defenders[static_cast<std::size_t>(j)];
    s.b = defenders[static_cast<std::size_t>(j) + 1];
    s.max_length = 12.0;
    s.model = j % 2 == 0 ? BarrierModel::ideal : BarrierModel::rope;
    s.rope_links = 8;
    w.attach_string(s);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit_box(-1.0, 1.0);
  for (int k = 0; k < steps; ++k) {
    for (int d : defenders) w.set_control(d, u_defender * Vec2{unit_box(rng), unit_box(rng)});
    for (int a : attackers)  // biased towards the line, so they push on the strings
      w.set_control(a, u_attacker * Vec2{unit_box(rng), 0.5 + 0.5 * unit_box(rng)});
    if (k == steps / 2) w.cut_string(5);  // a cut in the middle of the run
    w.step();
  }
  return w.state_hash();
}

}  // namespace

TEST_CASE("same seed gives the same state hash, another seed another hash",
          "[physics][determinism]") {
  const std::uint64_t h1 = run(7, 10000);
  const std::uint64_t h2 = run(7, 10000);
  const std::uint64_t h3 = run(8, 10000);
  CHECK(h1 == h2);
  CHECK(h1 != h3);
}

TEST_CASE("the state hash sees every body", "[physics][determinism]") {
  World w(world_def());
  const int a = w.add_disc(defender({0, 0}));
  const int b = w.add_disc(defender({5, 0}));
  const std::uint64_t empty = w.state_hash();
  StringDef s;
  s.a = a;
  s.b = b;
  s.max_length = 10.0;
  s.model = BarrierModel::rope;
  w.attach_string(s);
  CHECK(w.state_hash() != empty);  // the rope links are hashed
  const std::uint64_t before = w.state_hash();
  w.set_control(a, {0.0, 1e-3});
  w.step();
  CHECK(w.state_hash() != before);
}

// Box2D's practice: compare the hash after N steps with a committed value. The value was taken
// with Debian 12's libbox2d 2.4.1 and GCC 12 on x86-64 (Release and Debug+sanitizers agree, the
// build has -ffp-contract=off); a change of Box2D, compiler or architecture may change it, any
// change of the physics layer's arithmetic will (last: the ideal string's dynamic collision rod).
TEST_CASE("golden state hash", "[physics][determinism][golden]") {
  World w(world_def(2));
  for (int j = 0; j < 6; ++j) w.add_disc(defender({j * 9.0, 0.0}));
  for (int j = 0; j < 6; ++j) w.add_disc(attacker({j * 9.0 + 4.5, -10.0}));
  for (int j = 0; j < 5; ++j) {
    StringDef s;
    s.a = j;
    s.b = j + 1;
    s.max_length = 12.0;
    s.model = j % 2 == 1 ? BarrierModel::rope : BarrierModel::ideal;
    s.rope_links = 6;
    s.rope_damping = 0.0;  // the golden value was taken with undamped links
    w.attach_string(s);
  }
  for (int k = 0; k < 1000; ++k) {
    for (int i = 0; i < 12; ++i)
      w.set_control(i, i < 6 ? Vec2{0.0, i % 2 == 1 ? 5.0 : -5.0} : Vec2{0.3 * (i - 8), 7.2});
    w.step();
  }
  CHECK(w.state_hash() == 0x7fa4fda8e6b46bbcull);
}
