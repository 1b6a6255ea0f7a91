#pragma once
// Scenario families (docs/scenario-format.md "Scenario families"): distributions over scenarios.
// A family file declares ranges for the team sizes, where the attackers start, the swarms at
// t = 0, a random split plan, the string length, the safe areas, the barrier model and the
// solver; (family, seed) gives one scenario document, drawn from named random streams
// (model/random.hpp) with uniform01 only, so the same on every machine.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stringnet/model/names.hpp"
#include "stringnet/sandbox/input_error.hpp"

namespace stringnet {

/// A closed interval [lo, hi] of a real quantity.
struct RealRange {
  double lo = 0.0, hi = 0.0;
};
/// A closed interval {lo, ..., hi} of an integer quantity.
struct IntRange {
  int lo = 0, hi = 0;
};

struct Family {
  std::string name;
  std::string source_path;
  nlohmann::json base;  // the scenario keys every member shares ("scenario" of the family file)

  // Attackers: a hexagonal pack per swarm [m], centred at distance/bearing from P's centre.
  IntRange attackers;           // N_a
  RealRange attacker_distance;  // distance of a swarm's centre from P's centre [m]
  RealRange attacker_bearing;  // bearing of the first swarm from P, counter-clockwise from +x [deg]
  double attacker_spacing = 8.0;  // spacing of the hexagonal pack [m]
  IntRange swarms{1, 1};          // swarms at t = 0 (a split-plan entry at t = 0 when > 1)
  RealRange swarm_bearing_spread{0.0, 0.0};  // bearing of each further swarm from the first [deg]

  // Defenders: N_d = N_a (defender_ratio absent) or round(ratio·N_a), at least 3.
  bool defenders_equal = true;
  RealRange defender_ratio{1.0, 1.0};
  RealRange defender_distance;  // uniform in the annulus around P's centre [m]
  double defender_min_separation =
      30;  // draws closer than this to another defender are redrawn [m]

  // Split plan: each entry splits one current part (at least 2 attackers) into `parts` parts.
  IntRange splits{0, 0};               // entries (0..4)
  double time_trigger_share = 0.5;     // probability that an entry has a time trigger
  RealRange split_time{0.0, 0.0};      // {time: t} [s]
  RealRange split_distance{0.0, 0.0};  // {nearest_defender_within: d} [m]
  IntRange parts{2, 2};                // parts per entry
  IntRange part_size{1, 1};            // attackers of each part cut off (the rest stays) [ids]

  // Areas, strings, solver.
  IntRange safe_areas{1, 1};
  RealRange safe_distance;  // from P's centre [m]
  RealRange safe_bearing;   // [deg]
  RealRange safe_radius;    // [m]
  RealRange string_length;  // R̄_s [m]
  std::vector<std::string> barrier_models{name_of(BarrierModel::ideal)};
  std::vector<std::string> solvers{name_of(AssignmentSolverKind::exact)};
};

/// Reads and validates a family file. Throws InputError naming the file, the field path and the
/// problem (also when the family's base scenario keys are invalid: a member is generated and
/// validated as a scenario).
Family load_family_file(const std::string& path);
Family family_from_json(const nlohmann::json& doc, const std::string& file);

/// The scenario document of (family, seed): base keys, then the drawn ones. Valid by
/// construction for a validated family (scenario_from_json accepts it).
nlohmann::json generate_scenario(const Family& family, std::uint64_t seed);

}  // namespace stringnet
