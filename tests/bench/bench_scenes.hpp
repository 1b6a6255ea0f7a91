// The benchmark scene family: the paper run's geometry (C20 §V, Fig. 3: a compact attacker swarm
// coming from above towards P, the defenders scattered around P) scaled to N against N, with
// R̄_s = 25 m strings. Everything but the positions, the strings and the time comes from
// assets/scenarios/paper_18v18.json; no split plan (its ids are the paper run's).
#pragma once

#include <cmath>
#include <random>
#include <string>

#include "stringnet/model/scenario.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

namespace stringnet::bench {

constexpr double kBenchStringLength = 25.0;  // R̄_s [m]
constexpr double kAttackerSpacing = 8.0;     // hexagonal lattice of the swarm [m] (paper run)
constexpr double kDefenderSpacing = 60.0;    // jittered grid of the defenders [m] (paper run:
                                             // at least 60 m apart)
constexpr double kSwarmStandoff = 850.0;     // swarm centre above P's centre [m] (paper: 850)

/// N attackers on the hexagonal lattice nearest the swarm centre, N defenders on a jittered
/// square grid centred on P (fixed seed), both in id order; t_max simulated seconds.
inline Scenario scaled_paper_scene(int n, double t_max) {
  Scenario sc =
      load_scenario_file(std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/paper_18v18.json");
  sc.name = "bench_" + std::to_string(n) + "v" + std::to_string(n);
  sc.t_max = t_max;
  sc.strings.max_length = kBenchStringLength;
  sc.attackers.split_plan.clear();
  sc.attackers.positions.clear();
  sc.defenders.positions.clear();
  const Vec2 centre = sc.protected_area.center + Vec2{0.0, kSwarmStandoff};
  // Hexagonal lattice points by increasing distance from the centre (rings of a hexagon).
  const double h = kAttackerSpacing * std::sqrt(3.0) / 2.0;
  for (int ring = 0; static_cast<int>(sc.attackers.positions.size()) < n; ++ring) {
    for (int row = -ring; row <= ring; ++row) {
      for (int col = -2 * ring; col <= 2 * ring; ++col) {
        if ((col + row) % 2 != 0) continue;  // lattice: col + row even
        const int a = std::abs(row), d = a + std::max(0, (std::abs(col) - a) / 2);
        if (d != ring) continue;  // hexagonal distance in doubled coordinates
        if (static_cast<int>(sc.attackers.positions.size()) == n) break;
        sc.attackers.positions.push_back(centre + Vec2{0.5 * kAttackerSpacing * col, h * row});
      }
    }
  }
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::mt19937_64 rng(20201214);
  std::uniform_real_distribution<double> jitter(-0.25 * kDefenderSpacing, 0.25 * kDefenderSpacing);
  const double half = 0.5 * (side - 1) * kDefenderSpacing;
  for (int k = 0; k < n; ++k) {
    const int row = k / side, col = k % side;
    const Vec2 grid{col * kDefenderSpacing - half, row * kDefenderSpacing - half};
    const double dx = jitter(rng), dy = jitter(rng);
    sc.defenders.positions.push_back(sc.protected_area.center + grid + Vec2{dx, dy});
  }
  return sc;
}

}  // namespace stringnet::bench
