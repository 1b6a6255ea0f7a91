// Sweeps: seed lists, combinations, CSV, the interval formulas; families; feasibility.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <set>

#include "stringnet/controllers/solver_registry.hpp"
#include "stringnet/model/limits.hpp"
#include "stringnet/sandbox/family.hpp"
#include "stringnet/sandbox/feasibility.hpp"
#include "stringnet/sandbox/input_file.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"
#include "stringnet/sandbox/sweep.hpp"

using namespace stringnet;

namespace {
const std::string kFamilies = std::string(STRINGNET_SOURCE_DIR) + "/assets/families/";
}

TEST_CASE("seed lists: ranges, lists and mixtures, anything else is bad input", "[sweep]") {
  CHECK(sweep::parse_seeds("3") == std::vector<std::uint64_t>{3});
  CHECK(sweep::parse_seeds("1..3") == std::vector<std::uint64_t>{1, 2, 3});
  CHECK(sweep::parse_seeds("5,2,9") == std::vector<std::uint64_t>{5, 2, 9});
  CHECK(sweep::parse_seeds("1..2,7,10..11") == std::vector<std::uint64_t>{1, 2, 7, 10, 11});
  for (const char* bad : {"", "1-3", "3..1", "1,,2", "a", "1..", "..2", "-1", "1..2,2", "1.5"})
    CHECK_THROWS_AS(sweep::parse_seeds(bad), InputError);
}

TEST_CASE("set values expand into every combination, one axis per key", "[sweep]") {
  const auto axes = sweep::parse_axes({"a=1,2", "b=x", "a=3", "c=[1,2],[3,4]"});
  REQUIRE(axes.size() == 3);
  CHECK(axes[0].values == std::vector<std::string>{"1", "2", "3"});
  CHECK(axes[2].values == std::vector<std::string>{"[1,2]", "[3,4]"});
  const auto combos = sweep::combinations(axes);
  CHECK(combos.size() == 6);
  CHECK(combos.front() ==
        std::vector<std::pair<std::string, std::string>>{{"a", "1"}, {"b", "x"}, {"c", "[1,2]"}});
  CHECK_THROWS_AS(sweep::parse_axes({"a=1,1"}), InputError);
  CHECK_THROWS_AS(sweep::parse_axes({"=1"}), InputError);
}

TEST_CASE("CSV lines round-trip, a line cut short is dropped", "[sweep]") {
  const std::string text = sweep::csv_line({"seed", "cause"}) + "\n" +
                           sweep::csv_line({"1", "error: a, \"b\""}) + "\n" + "2,err";
  const auto [header, rows] = sweep::read_csv(text, "t");
  CHECK(header == std::vector<std::string>{"seed", "cause"});
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].at("cause") == "error: a, \"b\"");
}

TEST_CASE("shards partition the rows", "[sweep]") {
  for (std::size_t k = 0; k < 20; ++k) {
    int hits = 0;
    for (int i = 0; i < 3; ++i) hits += sweep::in_shard(k, i, 3);
    CHECK(hits == 1);
  }
}

TEST_CASE("Wilson interval against its closed form", "[sweep]") {
  // k = 0 of n: [0, z²/(n + z²)].
  const double z = 1.959963984540054;
  const auto [lo0, hi0] = sweep::wilson_interval(0, 10);
  CHECK(lo0 == 0.0);
  CHECK(sweep::wilson_interval(7, 7).second == 1.0);
  CHECK(hi0 == Approx(z * z / (10 + z * z)).epsilon(1e-12));
  // 5 of 10: centre 1/2, half-width z·sqrt(1/40 + z²/400)/(1 + z²/10) = 0.2634.
  const auto [lo, hi] = sweep::wilson_interval(5, 10);
  CHECK(lo == Approx(0.2366).margin(1e-4));
  CHECK(hi == Approx(0.7634).margin(1e-4));
  CHECK(sweep::wilson_interval(0, 0) == std::pair<double, double>{0.0, 1.0});
}

TEST_CASE("Newcombe's paired interval", "[sweep]") {
  // Symmetric tables give symmetric intervals about 0.
  const auto [l0, u0] = sweep::newcombe_paired_interval({6, 2, 2, 10});
  CHECK(l0 < 0.0);
  CHECK(u0 > 0.0);
  CHECK(l0 == Approx(-u0));
  // No discordant pair and φ = 1: the method's interval degenerates to [0, 0]
  // (docs/evaluation.md notes it).
  const auto [ld, ud] = sweep::newcombe_paired_interval({10, 0, 0, 10});
  CHECK(ld == Approx(0.0).margin(1e-12));
  CHECK(ud == Approx(0.0).margin(1e-12));
  // φ = 0 (a·d = b·c): the limits are those of the independent-samples hybrid score interval,
  // θ ∓ sqrt((p2 − l2)² + (u1 − p1)²), θ ± sqrt((u2 − p2)² + (p1 − l1)²).
  const sweep::PairedTable t{4, 4, 6, 6};  // n = 20, p1 = 8/20, p2 = 10/20
  const auto [l1, u1] = sweep::wilson_interval(8, 20);
  const auto [l2, u2] = sweep::wilson_interval(10, 20);
  const double p1 = 0.4, p2 = 0.5;
  const auto [lo, hi] = sweep::newcombe_paired_interval(t);
  CHECK(lo == Approx(0.1 - std::hypot(p2 - l2, u1 - p1)).epsilon(1e-12));
  CHECK(hi == Approx(0.1 + std::hypot(u2 - p2, p1 - l1)).epsilon(1e-12));
  // Positive correlation narrows the interval around the same difference.
  const auto [lc, hc] = sweep::newcombe_paired_interval({8, 0, 2, 10});
  CHECK(lc < 0.1);
  CHECK(hc > 0.1);
  CHECK(hc - lc < hi - lo);
  // All pairs discordant one way: the difference is 1, the upper limit 1.
  CHECK(sweep::newcombe_paired_interval({0, 0, 10, 0}).second == Approx(1.0));
}

TEST_CASE("percentiles interpolate between order statistics", "[sweep]") {
  CHECK(sweep::percentile({4, 1, 3, 2}, 0.5) == Approx(2.5));
  CHECK(sweep::percentile({1, 2, 3, 4, 5}, 0.1) == Approx(1.4));
  CHECK(sweep::percentile({7}, 0.9) == Approx(7));
}

TEST_CASE("summary shares match the rows and the compared pairs are counted", "[sweep]") {
  std::vector<sweep::Row> rows;
  const char* outcomes[2][4] = {{"herded", "breached", "timeout", "herded"},
                                {"herded", "herded", "herded", "breached"}};
  for (int m = 0; m < 2; ++m)
    for (int s = 0; s < 4; ++s) {
      sweep::Row r;
      r["seed"] = std::to_string(s + 1);
      r["herding.method"] = m ? "multi" : "single";
      r["outcome"] = outcomes[m][s];
      const std::string outcome = outcomes[m][s];
      r["feasible"] = std::to_string(s < 3);
      r["cause"] = outcome == "herded"    ? std::string()
                   : outcome == "timeout" ? "timeout"
                                          : "breach_seeking";
      r["t_end"] = std::to_string(100 * (s + 1));
      rows.push_back(r);
    }
  const auto s = sweep::summarize(rows, {"herding.method"}, "herding.method=single,multi", {});
  REQUIRE(s["combinations"].size() == 2);
  const auto& multi = s["combinations"][0];
  CHECK(multi["settings"]["herding.method"] == "multi");
  CHECK(multi["herded"] == 3);
  CHECK(multi["herded_share"].get<double>() == Approx(0.75));
  CHECK(multi["herded_share_feasible"].get<double>() == Approx(1.0));
  CHECK(multi["causes"]["breach_seeking"] == 1);
  CHECK(multi["t_end"]["median"].get<double>() == Approx(250));
  const auto& c = s["comparison"];
  CHECK(c["pairs"] == 4);
  CHECK(c["table"]["both_herded"] == 1);
  CHECK(c["table"]["only_first"] == 1);   // seed 4: single herded, multi breached
  CHECK(c["table"]["only_second"] == 2);  // seeds 2, 3
  CHECK(c["difference"].get<double>() == Approx(0.25));
}

TEST_CASE("families: a seed gives one valid scenario, the same every time", "[family]") {
  for (const char* name : {"paper_like", "many_swarms", "singles", "rope", "large", "adaptive"}) {
    INFO(name);
    const Family f = load_family_file(kFamilies + name + ".json");
    std::set<std::string> distinct;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const nlohmann::json doc = generate_scenario(f, seed);
      CHECK(doc.dump() == generate_scenario(f, seed).dump());
      distinct.insert(doc.dump());
      const Scenario s = scenario_from_json(doc, name);
      CHECK(s.num_attackers() >= f.attackers.lo);
      CHECK(s.num_attackers() <= f.attackers.hi);
      if (f.defenders_equal) CHECK(s.num_defenders() == s.num_attackers());
      CHECK(static_cast<int>(s.safe_areas.size()) >= f.safe_areas.lo);
      CHECK(static_cast<int>(s.safe_areas.size()) <= f.safe_areas.hi);
      CHECK(s.strings.max_length >= f.string_length.lo);
      CHECK(s.strings.max_length <= f.string_length.hi);
      const int t0 = f.swarms.hi > 1 ? 1 : 0;  // the entry at t = 0 for several swarms
      CHECK(static_cast<int>(s.attackers.split_plan.size()) <= f.splits.hi + t0);
    }
    CHECK(distinct.size() == 10);
  }
}

TEST_CASE("the singles family cuts off parts of 1 or 2 attackers", "[family]") {
  const Family f = load_family_file(kFamilies + "singles.json");
  int small = 0, entries = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scenario s = scenario_from_json(generate_scenario(f, seed), "singles");
    for (const SplitPlanEntry& e : s.attackers.split_plan) {
      ++entries;
      for (std::size_t k = 0; k + 1 < e.into.size(); ++k) {
        CHECK(e.into[k].size() <= 2);
        small += e.into[k].size() <= 2;
      }
    }
  }
  CHECK(entries >= 20);
  CHECK(small >= entries);
}

TEST_CASE("families take every barrier model and every registered solver", "[family]") {
  register_assignment_solver("family_test_solver", [](int leaf) {
    return make_assignment_solver(AssignmentSolverKind::exact, leaf);
  });
  nlohmann::json doc = read_json_file(kFamilies + "rope.json");
  doc["strings"]["model"] = {"ideal", "elastic", "rope"};
  doc["herding"]["assignment"] = {"exact", "family_test_solver"};
  // "elastic" needs its stiffness in the base: the member of seed 0 is checked with each model.
  try {
    family_from_json(doc, "f.json");
    FAIL("a family with elastic and no strings.stiffness was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "scenario.strings.stiffness");
  }
  doc["scenario"]["strings"]["stiffness"] = 50.0;
  const Family f = family_from_json(doc, "f.json");
  std::set<std::string> models, solvers;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scenario s = scenario_from_json(generate_scenario(f, seed), "f.json");
    models.insert(name_of(s.strings.model));
    solvers.insert(s.herding.assignment);
  }
  CHECK(models == std::set<std::string>{"ideal", "elastic", "rope"});
  CHECK(solvers == std::set<std::string>{"exact", "family_test_solver"});
  doc["strings"]["model"] = {"wood"};
  CHECK_THROWS_AS(family_from_json(doc, "f.json"), InputError);
}

TEST_CASE("feasibility: the paper run is feasible, far defenders are not", "[feasibility]") {
  Scenario s =
      load_scenario_file(std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/paper_18v18.json");
  const Feasibility f = feasibility(s);
  CHECK(f.feasible);
  CHECK(f.t_gather_min > 0);
  CHECK(f.t_gather_min <= f.t_attackers);
  // The same defenders 3 km behind P: the line cannot be formed before the attackers reach it.
  for (Vec2& p : s.defenders.positions) p.y -= 3000.0;
  const Feasibility g = feasibility(s);
  CHECK_FALSE(g.feasible);
  CHECK(g.t_gather_min > g.t_attackers);
}

TEST_CASE("time.stop_on_breach false: the run goes on and counts every breach", "[sweep]") {
  // The tiny family's seed 1: the far defenders let the swarm into P (first breach near 16 s).
  const Family f = load_family_file(std::string(STRINGNET_SOURCE_DIR) +
                                    "/tests/sandbox/fixtures/tiny_family.json");
  nlohmann::json doc = generate_scenario(f, 1);
  Simulation stop(scenario_from_json(doc, "tiny"));
  stop.run_to_end();
  REQUIRE(stop.outcome() == Outcome::breached);
  CHECK(stop.figures().breached == 1);
  doc["time"]["stop_on_breach"] = false;
  Simulation go_on(scenario_from_json(doc, "tiny"));
  go_on.run_to_end();
  CHECK(go_on.outcome() == Outcome::breached);
  CHECK(go_on.time() > stop.time());
  CHECK(go_on.figures().breached > 1);
}

TEST_CASE("herding.method single: one group, the swarm never re-identified", "[sweep]") {
  nlohmann::json doc = nlohmann::json::parse(
      std::ifstream(std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/paper_18v18.json"));
  auto splits_until = [](const nlohmann::json& d, double t_end) {
    Simulation sim(scenario_from_json(d, "paper"));
    int splits = 0;
    while (!sim.finished() && sim.time() < t_end) {
      sim.tick();
      for (const Event& e : sim.tick_events())
        splits += std::holds_alternative<SwarmSplitEvent>(e.data);
    }
    return std::pair<int, std::size_t>{splits, sim.snapshot().groups.size()};
  };
  const auto multi = splits_until(doc, 200.0);
  CHECK(multi.first == 2);  // 5 + 13, then 6 + 7 (the paper run, docs/method.md)
  CHECK(multi.second == 3);
  doc["herding"]["method"] = "single";
  const auto single = splits_until(doc, 200.0);
  CHECK(single.first == 0);
  CHECK(single.second == 1);
}
