// A user's own output format: a RunObserver that writes herding.csv, one row per simulated second
// with the number of attackers herded and breached and the strings attached, next to the run's
// other outputs. It registers the sink by name (register_output_sink), runs the reference
// scenario through run_scenario() with the name in RunOptions::sinks, then reads its file back.
//
//   custom_output [SCENARIO.json] [T_MAX] [OUT_DIR]
//
// Exit status 0 when the file has one row per second plus the last, 1 otherwise, 2 on bad input.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include "stringnet/sandbox/observer.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"
#include "stringnet/sandbox/sink_registry.hpp"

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
    out_.close();
    record.summary["herding_csv_rows"] = rows_;  // what this output adds to summary.json
  }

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

/// The data rows of a CSV file (its lines but the header); -1 when it cannot be read.
int data_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) return -1;
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines - 1;
}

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

  // The sink by name: its factory gets the folder the run writes into (moved into OUT_DIR at the
  // end with the run's other files), the scenario, the document and the options.
  const bool registered =
      register_output_sink("herding_csv", [](const SinkContext& c) -> std::unique_ptr<RunObserver> {
        if (c.dir.empty()) return nullptr;  // a run without files
        return std::make_unique<HerdingCsv>(c.dir + "/herding.csv");
      });
  if (!registered || register_output_sink("herding_csv", nullptr)) return 1;  // names are unique

  try {  // an unknown name is bad input, thrown before any folder is made
    RunOptions unknown;
    unknown.sinks = {"no_such_sink"};
    run_scenario(scenario, doc, unknown);
    return 1;
  } catch (const InputError& e) {
    std::printf("%s\n", e.what());
  }

  RunOptions options;
  options.out_dir = out;  // the recorder's files, and ours next to them
  options.quiet = true;
  options.sinks = {"herding_csv"};
  const RunResult r = run_scenario(scenario, doc, options);
  const int rows = data_rows(out + "/herding.csv");

  const int expected = static_cast<int>(r.t_end) + 2;  // t = 0, 1, ..., floor(t_end), the end
  std::printf("%s: %s at t = %.2f s; herding.csv has %d rows (summary says %d)\n",
              scenario.name.c_str(), outcome_name(r.outcome), r.t_end, rows,
              r.summary.value("herding_csv_rows", -1));
  return rows >= expected - 1 && rows <= expected && r.summary.value("herding_csv_rows", -1) == rows
             ? 0
             : 1;
} catch (const std::exception& e) {  // a failed write, a malformed file, ...
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
