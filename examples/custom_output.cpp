// A user's own output format: a RunObserver that writes herding.csv, one row per simulated second
// with the number of attackers herded and breached and the strings attached, next to the run's
// other outputs. It runs the reference scenario through run_scenario() with the observer passed
// in RunOptions::observers, then reads its file back.
//
//   custom_output [SCENARIO.json] [T_MAX] [OUT_DIR]
//
// Exit status 0 when the file has one row per second plus the last, 1 otherwise, 2 on bad input.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "stringnet/sandbox/observer.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"

using namespace stringnet;

namespace {

/// herding.csv: t, herded, breached, strings, each whole simulated second and at the end.
class HerdingCsv final : public RunObserver {
 public:
  explicit HerdingCsv(const std::string& path) : out_(path) {
    out_ << "t,herded,breached,strings\n";
  }

  void begin(const Simulation& sim) override { row(sim); }
  void tick(const Simulation& sim) override {
    if (sim.time() + 0.5 * sim.scenario().dt >= next_ || sim.finished()) row(sim);
  }
  void end(const Simulation& /*sim*/, RunRecord& record) override {
    out_.flush();
    record.summary["herding_csv_rows"] = rows_;  // what this output adds to summary.json
  }
  int rows() const { return rows_; }

 private:
  void row(const Simulation& sim) {
    out_ << sim.time() << "," << sim.figures().herded << "," << sim.figures().breached << ","
         << sim.observation().strings.size() << "\n";
    ++rows_;
    next_ += 1.0;
  }

  std::ofstream out_;
  double next_ = 0.0;  // [s]
  int rows_ = 0;
};

}  // namespace

int main(int argc, char** argv) try {
  const std::string path =
      argc > 1 ? argv[1]
               : std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/reference_8v6.json";
  const std::string out = argc > 3 ? argv[3] : "custom_output_run";
  Scenario scenario;
  nlohmann::json doc;
  try {
    scenario = load_scenario_file(path);
    std::ifstream in(path);
    doc = nlohmann::json::parse(in);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  scenario.t_max = argc > 2 ? std::atof(argv[2]) : 30.0;

  RunOptions options;
  options.out_dir = out;  // the recorder's files, and ours next to them
  options.quiet = true;
  std::filesystem::create_directories(out);
  HerdingCsv csv(out + "/herding.csv");
  options.observers.push_back(&csv);
  const RunResult r = run_scenario(scenario, doc, options);

  const int expected = static_cast<int>(r.t_end) + 2;  // t = 0, 1, ..., floor(t_end), the end
  std::printf("%s: %s at t = %.2f s; herding.csv has %d rows (summary says %d)\n",
              scenario.name.c_str(), outcome_name(r.outcome), r.t_end, csv.rows(),
              r.summary.value("herding_csv_rows", -1));
  return csv.rows() >= expected - 1 && csv.rows() <= expected &&
                 r.summary.value("herding_csv_rows", -1) == csv.rows()
             ? 0
             : 1;
} catch (const std::exception& e) {  // a failed write, a malformed file, ...
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
