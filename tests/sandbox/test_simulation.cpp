// The step loop: determinism, the geometry of closed nets, the attach rule, the invariants.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "stringnet/controllers/net_geometry.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

#include "sandbox_files.hpp"

using namespace stringnet;
namespace fs = std::filesystem;

namespace {

const std::string kPaper = std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/paper_18v18.json";
constexpr double kThreadsTMax = 240.0;  // [s] of the crowded run compared across thread counts

}  // namespace

TEST_CASE("closed nets are the cycles of the string graph", "[sandbox]") {
  // 0-1-2-0 is a triangle; 3-4-5 is an open line; 6-7-8-9-6 a square.
  std::vector<StringLink> s = {make_link(0, 1), make_link(1, 2), make_link(2, 0),
                               make_link(3, 4), make_link(4, 5), make_link(6, 7),
                               make_link(7, 8), make_link(8, 9), make_link(9, 6)};
  const auto nets = string_cycles(s, 10);
  REQUIRE(nets.size() == 2);
  CHECK(nets[0].size() == 3);
  CHECK(nets[1].size() == 4);
  CHECK(string_cycles({make_link(0, 1), make_link(1, 2)}, 3).empty());
}

TEST_CASE("the same scenario and seed give the same state, step for step",
          "[sandbox][determinism]") {
  const Scenario sc = load_scenario_file(kPaper);
  Simulation a(sc), b(sc);
  for (int k = 0; k < 1500; ++k) {
    a.tick();
    b.tick();
  }
  CHECK(a.state_hash() == b.state_hash());
  CHECK(a.snapshot().strings == b.snapshot().strings);
  Scenario other = sc;
  other.seed = sc.seed + 1;
  other.attackers.position_jitter = 1.0;
  Simulation c(other);
  for (int k = 0; k < 1500; ++k) c.tick();
  CHECK(c.state_hash() != a.state_hash());
}

TEST_CASE("two runs write bit-identical logs", "[sandbox][determinism]") {
  // Past the first split of the paper run (t = 87.18 s): its assignment event is in the log,
  // and the solve's wall time is not (it is in summary.json "timings").
  Scenario sc = load_scenario_file(kPaper);
  sc.t_max = 90.0;
  std::ifstream in(kPaper);
  const auto doc = nlohmann::json::parse(in);
  const fs::path root = fs::path(STRINGNET_TEST_RUNS) / "determinism";
  for (const char* d : {"a", "b"}) {
    RunOptions opt;
    opt.out_dir = (root / d).string();
    opt.quiet = true;
    run_scenario(sc, doc, opt);
  }
  for (const char* f : {"trajectory.csv", "strings.csv", "events.jsonl"})
    CHECK(slurp(root / "a" / f) == slurp(root / "b" / f));
  const std::string events = slurp(root / "a" / "events.jsonl");
  CHECK(events.find("\"type\":\"assignment\"") != std::string::npos);
  CHECK(events.find("solve_ms") == std::string::npos);
  std::ifstream summary(root / "a" / "summary.json");
  const auto timings = nlohmann::json::parse(summary).at("timings").at("assignments");
  REQUIRE(timings.size() == 1);
  CHECK(timings[0].at("solver") == "exact");
  CHECK(timings[0].at("solve_ms").get<double>() >= 0.0);
}

TEST_CASE("any number of controller threads writes the same logs", "[sandbox][determinism]") {
  // 100 a side (above the grids' all-items size): within the first kThreadsTMax s of
  // tests/sandbox/fixtures/crowded_100v100.json the attackers' split plan fires (105 s), the
  // defenders split, intercept, attach strings (152 s) and capture.
  const std::string path =
      std::string(STRINGNET_SOURCE_DIR) + "/tests/sandbox/fixtures/crowded_100v100.json";
  Scenario sc = load_scenario_file(path);
  sc.t_max = kThreadsTMax;
  const auto doc = nlohmann::json::parse(slurp(path));
  const fs::path root = fs::path(STRINGNET_TEST_RUNS) / "threads";
  for (const int threads : {1, 2, 3}) {
    RunOptions opt;
    opt.out_dir = (root / std::to_string(threads)).string();
    opt.quiet = true;
    opt.threads = threads;
    run_scenario(sc, doc, opt);
  }
  const std::string events = slurp(root / "1" / "events.jsonl");
  CHECK(events.find("\"type\":\"string_attach\"") != std::string::npos);
  CHECK(events.find("\"type\":\"split\"") != std::string::npos);
  for (const char* t : {"2", "3"}) {
    INFO(t << " threads");
    for (const char* f :
         {"trajectory.csv", "strings.csv", "contacts.csv", "events.jsonl", "manifest.json"})
      CHECK(slurp(root / "1" / f) == slurp(root / t / f));
    auto summary = [&](const char* d) {
      auto j = nlohmann::json::parse(slurp(root / d / "summary.json"));
      j.erase("wall_time_s");
      j.erase("timings");
      return j;
    };
    CHECK(summary("1") == summary(t));
  }
  RunOptions bad;
  bad.threads = 0;
  CHECK_THROWS_AS(run_scenario(sc, doc, bad), InputError);
  bad.threads = 65;
  CHECK_THROWS_AS(run_scenario(sc, doc, bad), InputError);
}

TEST_CASE("strings attach only within the attach distance", "[sandbox]") {
  Scenario sc = load_scenario_file(kMinimal);
  Simulation sim(sc, nullptr, nullptr);
  const auto& d = sim.observation().defenders;
  for (int a = 0; a < sc.num_defenders(); ++a)
    for (int b = a + 1; b < sc.num_defenders(); ++b)
      CHECK(sim.may_attach(a, b) ==
            (distance(d[a].r, d[b].r) <= sc.strings.attach_distance_or_default()));
}
