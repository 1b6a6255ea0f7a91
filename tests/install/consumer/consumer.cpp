// A user's own attacker controller, built against the installed package: every active attacker
// accelerates at P with half the thrust it has, u = ½ ū_a (r_P − r)/‖r_P − r‖. The scenario runs
// through run_scenario, which writes the usual run folder.
//
//   consumer SCENARIO.json OUT_DIR T_MAX
//
// Exit status 0 when the run completed with the controller's commands applied (the largest
// attacker control is ½ ū_a) and summary.json written; 1 otherwise; 2 for a bad scenario.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "stringnet/controllers/controller.hpp"
#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

using namespace stringnet;

namespace {

class HalfThrust final : public Controller {
 public:
  HalfThrust(Vec2 target, double u) : target_(target), u_(u) {}
  void act(const Observation& obs, Commands& cmd) override {
    for (std::size_t i = 0; i < obs.attackers.size(); ++i) {
      const bool active = obs.attacker_active.empty() || obs.attacker_active[i];
      cmd.u_attackers[i] = active ? u_ * unit(target_ - obs.attackers[i].r) : Vec2{};
    }
  }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<HalfThrust>(*this); }

 private:
  Vec2 target_;  // r_P [m]
  double u_;     // ½ ū_a [m/s²]
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: consumer SCENARIO.json OUT_DIR T_MAX\n");
    return 2;
  }
  nlohmann::json doc;
  Scenario scenario;
  try {
    std::ifstream in(argv[1]);
    doc = nlohmann::json::parse(in);
    scenario = scenario_from_json(doc, argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
  scenario.t_max = std::atof(argv[3]);
  RunOptions options;
  options.out_dir = argv[2];
  options.quiet = true;
  const double u = 0.5 * scenario.attackers.u_max;
  const RunResult r = run_scenario(scenario, doc, options,
                                   std::make_unique<HalfThrust>(scenario.protected_area.center, u));
  std::printf("consumer: outcome %s at t = %.1f s, max |u_a| %.3f of ū_a %.3f m/s^2\n",
              outcome_name(r.outcome), r.t_end, r.figures.max_u_attacker, scenario.attackers.u_max);
  const bool applied = r.figures.max_u_attacker > 0.99 * u && r.figures.max_u_attacker <= 1.01 * u;
  const bool written = std::filesystem::exists(std::filesystem::path(argv[2]) / "summary.json");
  return applied && written && r.figures.nonfinite_states == 0 ? 0 : 1;
}
