// The bang-bang minimum time under quadratic drag [A21 eq 12: Zhang, Chipade & Panagou, ACC 2021]
// against a Box2D disc driven open loop by the same bang-bang profile (the physics of a run):
// within 3%.
#include <catch2/catch.hpp>

#include <cmath>

#include "stringnet/controllers/min_time.hpp"
#include "stringnet/physics/world.hpp"

using namespace stringnet;

namespace {

/// Drives one disc from rest over `distance` with +ū until t_switch, then −ū until it stops,
/// and returns {time at rest, distance covered}.
std::pair<double, double> simulate(double distance, double u_max, double drag, double dt) {
  physics::World world(physics::WorldDef{dt, drag, 1, 8, 3});
  physics::DiscDef d;
  d.team = Team::defender;
  d.u_max = u_max;
  const int id = world.add_disc(d);
  const BangBangProfile p = bang_bang_profile(distance, u_max, drag);
  for (int k = 0; k < 1000000; ++k) {
    const bool accelerating = world.time() + 0.5 * dt < p.t_switch;
    world.set_control(id, {accelerating ? u_max : -u_max, 0.0});
    world.step();
    if (!accelerating && world.velocity(id).x <= 0.0) break;
  }
  return {world.time(), world.position(id).x};
}

}  // namespace

TEST_CASE("bang-bang minimum time matches a Box2D disc within 3%", "[physics][min_time]") {
  for (double u : {7.2, 22.14}) {
    for (double dist : {20.0, 100.0, 400.0, 900.0}) {
      for (double dt : {0.01, 0.02}) {
        const double T = min_time_straight(dist, u, 0.2);
        const auto [t_sim, x_sim] = simulate(dist, u, 0.2, dt);
        INFO("u = " << u << ", distance = " << dist << ", dt = " << dt << ": T = " << T
                    << " s, Box2D " << t_sim << " s over " << x_sim << " m");
        CHECK(std::abs(t_sim - T) <= 0.03 * T);
        CHECK(std::abs(x_sim - dist) <= 0.03 * dist);
      }
    }
  }
}
