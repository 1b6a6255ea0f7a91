// Barrier physics in the loop: string loads and contacts in the logs, broken strings (the event
// and the defenders' reaction, docs/method.md "Broken strings"), attackers that push
// (assets/scenarios/barrier_*.json, docs/barrier-physics.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "stringnet/model/terminal_speed.hpp"
#include "stringnet/physics/barrier_side.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

using namespace stringnet;
namespace fs = std::filesystem;

namespace {

Scenario barrier_scenario(const std::string& model) {
  return load_scenario_file(std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/barrier_" +
                            model + ".json");
}

template <class E>
std::vector<E> events_of(const EventLog& log) {
  std::vector<E> out;
  for (const Event& e : log)
    if (const auto* d = std::get_if<E>(&e.data)) out.push_back(*d);
  return out;
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("pushing attackers load the strings but never cross an unbroken one",
          "[sandbox][barrier]") {
  for (const std::string model : {"ideal", "elastic", "rope"}) {
    DYNAMIC_SECTION("model " << model) {
      const Scenario sc = barrier_scenario(model);
      Simulation sim(sc);
      // side[string id][attacker]: the last side seen within the span (0: beyond it)
      std::map<int, std::vector<int>> side;
      int crossings = 0, contact_ticks = 0;
      double peak = 0.0;
      while (!sim.finished()) {
        sim.tick();
        physics::World& w = sim.world();
        const std::vector<int> ids = w.strings();
        for (auto it = side.begin(); it != side.end();)  // a string that went is forgotten
          it = std::binary_search(ids.begin(), ids.end(), it->first) ? std::next(it)
                                                                     : side.erase(it);
        for (const int id : ids) {
          const auto line = w.string_polyline(id);
          auto [it, fresh] = side.try_emplace(id, sc.num_attackers(), 0);
          for (int i = 0; i < sc.num_attackers(); ++i) {
            const int now = physics::barrier_side(line, sim.observation().attackers[i].r).side;
            crossings += !fresh && physics::crossed(it->second[i], now);
            it->second[i] = now;
          }
        }
        contact_ticks += !sim.string_contacts().empty();
        for (const StringLoad& l : sim.string_loads()) peak = std::max(peak, l.tension);
      }
      CHECK(crossings == 0);
      CHECK(sim.figures().string_crossings == 0);
      CHECK(sim.figures().breached == 0);
      CHECK(sim.figures().string_breaks == 0);
      CHECK(sim.observation().strings.size() == 7);  // the whole line still holds
      // They push: in contact for much of the 30 s, and the strings carry a load.
      CHECK(contact_ticks > sim.steps() / 3);
      CHECK(peak > 10.0);
      // Speeds within v̄ (2%), controls within ū.
      CHECK(sim.figures().max_speed_ratio_attacker <= 1.02);
      CHECK(sim.figures().max_u_attacker <= sc.attackers.u_max * (1 + 1e-9));
      CHECK(sim.figures().max_speed_ratio_defender <= 1.02);
    }
  }
}

TEST_CASE("the logs carry each string's length and tension and each contact's impulse",
          "[sandbox][barrier]") {
  Scenario sc = barrier_scenario("ideal");
  sc.t_max = 6.0;
  std::ifstream in(sc.source_path);
  const auto doc = nlohmann::json::parse(in);
  RunOptions opt;
  opt.out_dir = (fs::path(STRINGNET_TEST_RUNS) / "barrier_logs").string();
  opt.quiet = true;
  const RunResult r = run_scenario(sc, doc, opt);
  const fs::path dir = opt.out_dir;

  const auto strings = lines(dir / "strings.csv");
  REQUIRE(strings.size() > 1);
  CHECK(strings[0] == "t,a,b,length,tension");
  double logged_peak = 0.0;
  for (std::size_t k = 1; k < strings.size(); ++k) {
    double t = 0, length = 0, tension = 0;
    int a = 0, b = 0;
    REQUIRE(std::sscanf(strings[k].c_str(), "%lf,%d,%d,%lf,%lf", &t, &a, &b, &length, &tension) ==
            5);
    CHECK(b == a + 1);                                      // the held line's neighbours
    CHECK(length <= sc.strings.max_length * (1.0 + 1e-3));  // never beyond R̄_s
    CHECK(length >= 0.9 * sc.strings.max_length);
    CHECK(tension >= 0.0);
    logged_peak = std::max(logged_peak, tension);
  }
  // The summary's peaks are over every tick: at least the logged ones, and one per string.
  const nlohmann::json& peaks = r.summary["peak_tension"];
  REQUIRE(peaks.size() == 7);
  double peak = 0.0;
  for (const auto& p : peaks) {
    peak = std::max(peak, p["tension"].get<double>());
    CHECK(p["t"].get<double>() >= 0.0);
    CHECK(p["t"].get<double>() <= 6.0);
  }
  CHECK(peak >= logged_peak - 1e-3);
  CHECK(peak > 0.0);

  const auto contacts = lines(dir / "contacts.csv");
  REQUIRE(contacts.size() > 100);
  CHECK(contacts[0] == "t,attacker,a,b,x,y,normal_impulse");
  for (std::size_t k = 1; k < contacts.size(); ++k) {
    double t = 0, x = 0, y = 0, j = 0;
    int i = 0, a = 0, b = 0;
    REQUIRE(std::sscanf(contacts[k].c_str(), "%lf,%d,%d,%d,%lf,%lf,%lf", &t, &i, &a, &b, &x, &y,
                        &j) == 7);
    CHECK(i >= 0);
    CHECK(i < sc.num_attackers());
    CHECK(b == a + 1);
    CHECK(x > -1.0);  // on the line, from x = 0 to 7 × 0.95 R̄_s (the charge bends it to +y)
    CHECK(x < 7 * 0.95 * sc.strings.max_length + 1.0);
    CHECK(y > -1.0);
    CHECK(j >= 0.0);  // a string pushes, it never pulls an attacker
  }
}

namespace {

/// Runs `sc` to its first string break; checks the event, then that the defenders re-attach the
/// string at the first tick at which the attach rule holds, and not before.
void check_break_and_reattach(const Scenario& sc) {
  const double limit = *sc.strings.break_tension;
  Simulation sim(sc);
  std::vector<StringBreakEvent> breaks;
  while (!sim.finished() && breaks.empty()) {
    sim.tick();
    breaks = events_of<StringBreakEvent>(sim.tick_events());
  }
  REQUIRE(!breaks.empty());
  const StringBreakEvent b = breaks.front();
  CHECK(b.tension > limit);
  const StringLink l = make_link(b.a, b.b);
  CHECK_FALSE(
      std::binary_search(sim.observation().strings.begin(), sim.observation().strings.end(), l));
  CHECK(sim.figures().string_breaks == static_cast<int>(breaks.size()));
  // The defenders ask for it again every tick; the loop attaches it at the first tick at
  // which the attach rule holds, and not before.
  bool attached = false;
  while (!sim.finished() && !attached) {
    const bool rule = sim.may_attach(l.a, l.b);
    sim.tick();
    for (const auto& e : events_of<StringAttachEvent>(sim.tick_events()))
      attached = attached || make_link(e.a, e.b) == l;
    CHECK(attached == rule);
  }
  CHECK(attached);
}

}  // namespace

TEST_CASE("a string that breaks is logged and its defenders re-attach it under the attach rule",
          "[sandbox][barrier]") {
  for (const std::string model : {"ideal", "elastic", "rope"}) {
    DYNAMIC_SECTION("held line, model " << model) {
      Scenario sc = barrier_scenario(model);
      sc.strings.break_tension = 20.0;  // [N] below the peak of every model under this charge
      check_break_and_reattach(sc);
    }
  }
  SECTION("StringNet defenders, the paper run with rope strings") {
    // The defenders' own pull on the ropes peaks at 47 N (docs/barrier-physics.md); the first
    // string over 30 N breaks at 23.36 s, in gathering.
    Scenario sc = load_scenario_file(std::string(STRINGNET_SOURCE_DIR) +
                                     "/assets/scenarios/paper_18v18.json");
    sc.strings.model = BarrierModel::rope;
    sc.substeps = 4;
    sc.strings.break_tension = 30.0;
    check_break_and_reattach(sc);
  }
}
