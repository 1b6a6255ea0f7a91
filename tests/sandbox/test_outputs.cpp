// What a run writes against what docs/outputs.md says it writes (README "A five-minute tour"):
// every event type and every summary field is documented, an attacker carries no defender
// phase in trajectory.csv, and the group whose swarm is herded on the run's last tick logs its
// `done` on that tick.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <variant>

#include "stringnet/model/event.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

#include "sandbox_files.hpp"

using namespace stringnet;
namespace fs = std::filesystem;

namespace {

const std::string& outputs_doc() {
  static const std::string doc = slurp(fs::path(STRINGNET_SOURCE_DIR) / "docs" / "outputs.md");
  return doc;
}

bool documented(const std::string& name) {
  return outputs_doc().find("`" + name + "`") != std::string::npos;
}

template <std::size_t... I>
std::vector<std::string> event_types(std::index_sequence<I...>) {
  return {std::variant_alternative_t<I, EventData>::type...};
}

/// The paper run, once for the test cases below (herded at its last tick).
const fs::path& paper_run() {
  static const fs::path dir = [] {
    const std::string file =
        std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/paper_18v18.json";
    std::ifstream in(file);
    const auto doc = nlohmann::json::parse(in);
    RunOptions opt;
    opt.out_dir = (fs::path(STRINGNET_TEST_RUNS) / "outputs_paper").string();
    opt.quiet = true;
    run_scenario(load_scenario_file(file), doc, opt);
    return fs::path(opt.out_dir);
  }();
  return dir;
}

}  // namespace

TEST_CASE("docs/outputs.md names every event type", "[sandbox][docs]") {
  REQUIRE(!outputs_doc().empty());
  for (const std::string& type :
       event_types(std::make_index_sequence<std::variant_size_v<EventData>>())) {
    INFO("event type " << type);
    CHECK(documented(type));
  }
}

// One test case (its sections share one paper run; ctest runs each case in its own process).
TEST_CASE("the paper run's outputs are those docs/outputs.md describes", "[sandbox][docs]") {
  SECTION("docs/outputs.md names every summary.json field") {
    std::ifstream in(paper_run() / "summary.json");
    const auto summary = nlohmann::json::parse(in);
    for (const auto& [key, value] : summary.items()) {
      CHECK(documented(key));
      if (value.is_object() && key != "phase_timeline")  // phase_timeline: keyed by group id
        for (const auto& [sub, v] : value.items()) {
          INFO(key << "." << sub);
          CHECK(documented(sub));
        }
    }
  }
  SECTION("trajectory.csv: attackers carry no phase, defenders their group's") {
    std::ifstream in(paper_run() / "trajectory.csv");
    std::string line;
    std::getline(in, line);
    REQUIRE(line == "t,id,team,x,y,vx,vy,ux,uy,group,phase");
    const std::set<std::string> phases = {"gathering", "seeking", "enclosing", "herding", "done"};
    std::size_t attackers = 0, defenders = 0;
    while (std::getline(in, line)) {
      const std::string phase = line.substr(line.rfind(',') + 1);
      if (line.find(",attacker,") != std::string::npos) {
        ++attackers;
        CHECK(phase.empty());
      } else {
        ++defenders;
        CHECK(phases.count(phase) == 1);  // every StringNet defender is in a group
      }
    }
    CHECK(attackers > 0);
    CHECK(defenders > 0);
  }
  SECTION("a run that ends herded logs every group's done, the last on its final tick") {
    std::ifstream in(paper_run() / "summary.json");
    const auto summary = nlohmann::json::parse(in);
    REQUIRE(summary.at("outcome") == "herded");
    const double t_end = summary.at("sim_time_s").get<double>();
    double last_done = -1.0;
    for (const auto& [group, marks] : summary.at("phase_timeline").items()) {
      INFO("group " << group);
      REQUIRE(!marks.empty());
      CHECK(marks.back().at("phase") == "done");
      last_done = std::max(last_done, marks.back().at("t").get<double>());
    }
    CHECK(last_done == Approx(t_end).margin(1e-3));
    // ... and in events.jsonl, after the last attacker's `herded`.
    const std::string events = slurp(paper_run() / "events.jsonl");
    CHECK(events.rfind("\"to\":\"done\"") > events.rfind("\"type\":\"herded\""));
  }
}
