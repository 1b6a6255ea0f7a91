// The capture rule of the loop: a requested capture is granted within capture.distance only; the
// captured attacker is inert (no control, velocity 0, no contacts), out of play, counted, logged;
// the outcome is herded when every attacker is herded or captured.
#include <catch2/catch.hpp>

#include <algorithm>
#include <variant>

#include "stringnet/controllers/controller.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

#include "sandbox_files.hpp"

using namespace stringnet;

namespace {

/// Every attacker thrusts towards −y (into P, far below) with ‖u‖ = 1 m/s².
class Drift final : public Controller {
 public:
  void act(const Observation& obs, Commands& cmd) override {
    for (std::size_t i = 0; i < obs.attackers.size(); ++i) cmd.u_attackers[i] = {0.0, -1.0};
  }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<Drift>(*this); }
};

/// Defender j < `chasers` flies at ū_d towards attacker j and requests its capture every tick;
/// the last defender stays where it is and requests the capture of every attacker.
class Chase final : public Controller {
 public:
  explicit Chase(int chasers) : chasers_(chasers) {}
  void act(const Observation& obs, Commands& cmd) override {
    const int nd = static_cast<int>(obs.defenders.size());
    for (int j = 0; j < chasers_; ++j) {
      cmd.u_defenders[j] = 1e3 * (obs.attackers[j].r - obs.defenders[j].r);  // clamped to ū_d
      cmd.capture.push_back({j, j});
    }
    cmd.u_defenders[nd - 1] = -0.2 * norm(obs.defenders[nd - 1].v) * obs.defenders[nd - 1].v;
    for (int i = 0; i < static_cast<int>(obs.attackers.size()); ++i)
      cmd.capture.push_back({i, nd - 1});
  }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<Chase>(*this); }

 private:
  int chasers_;
};

}  // namespace

TEST_CASE("a requested capture is granted within capture.distance, the body becomes inert",
          "[sandbox][capture]") {
  Scenario sc = load_scenario_file(kMinimal);
  sc.attackers.split_plan.clear();
  sc.capture.distance = 3.0;
  const double reach = sc.capture_distance();
  Simulation sim(sc, std::make_unique<Drift>(), std::make_unique<Chase>(3));
  const int na = sc.num_attackers(), nd = sc.num_defenders();
  std::vector<double> captured_at(na, -1.0);
  while (!sim.finished()) {
    const Observation before = sim.observation();
    sim.tick();
    for (const Event& e : sim.tick_events()) {
      const auto* c = std::get_if<CaptureEvent>(&e.data);
      if (!c) continue;
      // The capturing defender asked for it and was within the capture distance at the tick.
      CHECK(c->defender == c->attacker);
      CHECK(distance(before.defenders[c->defender].r, before.attackers[c->attacker].r) <= reach);
      CHECK(captured_at[c->attacker] < 0);
      captured_at[c->attacker] = e.t;
    }
    // Not captured while out of reach: a chaser that was within reach captured at that tick.
    for (int i = 0; i < na; ++i)
      if (before.attacker_active[i] &&
          distance(before.defenders[i].r, before.attackers[i].r) <= reach)
        CHECK(captured_at[i] == Approx(before.t));
    CHECK(distance(before.defenders[nd - 1].r, before.attackers[0].r) > reach);  // never near
  }
  for (int i = 0; i < na; ++i) CHECK(captured_at[i] > 0.0);
  CHECK(sim.figures().captured == na);
  CHECK(sim.figures().breached == 0);
  CHECK(sim.figures().string_crossings == 0);
  // Every attacker captured: herded, long before t_max.
  CHECK(sim.outcome() == Outcome::herded);
  CHECK(sim.time() < 0.5 * sc.t_max);
  // Inert: out of play, at rest, no control, marked in the snapshot.
  const Snapshot snap = sim.snapshot();
  for (int i = 0; i < na; ++i) {
    CHECK_FALSE(sim.observation().attacker_active[i]);
    CHECK(sim.world().inert(i));
    CHECK(norm(sim.observation().attackers[i].v) == 0.0);
    CHECK(norm(sim.world().control(i)) == 0.0);
    CHECK(snap.agents[i].captured);
    CHECK(std::string(logged_phase(snap.agents[i])) == "captured");
  }
}

TEST_CASE("a captured attacker stays where it was caught and has no contacts",
          "[sandbox][capture]") {
  Scenario sc = load_scenario_file(kMinimal);
  sc.attackers.split_plan.clear();
  sc.t_max = 200.0;
  // Chase attacker 0 only: the run goes on with attackers 1 and 2 in play.
  Simulation sim(sc, std::make_unique<Drift>(), std::make_unique<Chase>(1));
  while (!sim.finished() && sim.figures().captured == 0) sim.tick();
  REQUIRE(sim.figures().captured == 1);
  const Vec2 caught = sim.observation().attackers[0].r;
  // The chaser keeps flying at ū_d through the attacker's disc: no contact pushes it.
  for (int k = 0; k < 200 && !sim.finished(); ++k) {
    sim.tick();
    CHECK(sim.observation().attackers[0].r == caught);
    CHECK(norm(sim.observation().attackers[0].v) == 0.0);
  }
  CHECK(sim.figures().ratio_da < 1.0);  // the chaser passed through: it is not counted
  CHECK(sim.observation().attacker_active[1]);
  CHECK(sim.outcome() == Outcome::running);
}
