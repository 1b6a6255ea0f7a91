// The output sink registry (sandbox/sink_registry.hpp): the built-in sinks on as the options call
// for them, a sink registered by name and chosen in RunOptions::sinks, an unknown name as bad
// input (in RunOptions and on the command line: `run --sink`), no folder made for it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/scenario_file.hpp"
#include "stringnet/sandbox/simulation.hpp"
#include "stringnet/sandbox/sink_registry.hpp"

#include "run_cli.hpp"
#include "sandbox_files.hpp"

using namespace stringnet;
namespace fs = std::filesystem;

namespace {

using Names = std::vector<std::string>;

/// Counts its calls, writes ticks.txt into the run's folder and adds its counts to the summary.
class CountingSink final : public RunObserver {
 public:
  explicit CountingSink(const std::string& dir) : out_(dir + "/ticks.txt") {}
  void begin(const Simulation& /*sim*/) override { ++begins_; }
  void tick(const Simulation& /*sim*/) override { ++ticks_; }
  void end(const Simulation& /*sim*/, RunRecord& record) override {
    out_ << ticks_ << "\n";
    out_.close();
    record.summary["counting_sink"] = {{"begins", begins_}, {"ticks", ticks_}};
  }

 private:
  std::ofstream out_;
  int begins_ = 0, ticks_ = 0;
};

}  // namespace

TEST_CASE("the built-in sinks are registered and on as the options call for them", "[sandbox]") {
  const Names names = output_sink_names();
  REQUIRE(names.size() >= 4);
  CHECK(Names(names.begin(), names.begin() + 4) ==
        Names{"summary", "progress", "frames", "recorder"});
  CHECK(output_sink_names_list().rfind("summary | progress | frames | recorder", 0) == 0);
  CHECK_FALSE(register_output_sink("recorder", nullptr));  // a name is taken once

  RunOptions o;
  CHECK(run_sink_names(o) == Names{"summary", "progress"});  // no folder: no files
  o.out_dir = "some/folder";
  CHECK(run_sink_names(o) == Names{"summary", "progress", "recorder"});
  o.quiet = true;
  o.render = true;
  CHECK(run_sink_names(o) == Names{"summary", "frames", "recorder"});
  o.render = false;
  o.sinks = {"recorder", "frames", "progress", "frames", "summary"};  // each once, recorder last
  CHECK(run_sink_names(o) == Names{"summary", "frames", "progress", "recorder"});
  o.sinks = {"no_such_sink"};
  try {
    run_sink_names(o);
    FAIL("an unknown sink name was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "sinks");
    CHECK(std::string(e.what()).find("no_such_sink") != std::string::npos);
    CHECK(std::string(e.what()).find("summary | progress | frames | recorder") !=
          std::string::npos);
  }
}

TEST_CASE("a sink registered by name runs in its run's folder and ends before the recorder",
          "[sandbox]") {
  REQUIRE(
      register_output_sink("counting", [](const SinkContext& c) -> std::unique_ptr<RunObserver> {
        if (c.dir.empty()) return nullptr;
        return std::make_unique<CountingSink>(c.dir);
      }));
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "sinks" / "counting";
  fs::remove_all(out);
  Scenario sc = load_scenario_file(kMinimal);
  sc.t_max = 1.0;
  RunOptions opt;
  opt.out_dir = out.string();
  opt.quiet = true;
  opt.sinks = {"counting"};
  const RunResult r = run_scenario(sc, minimal_doc(), opt);
  REQUIRE(r.summary.contains("counting_sink"));
  CHECK(r.summary["counting_sink"]["begins"] == 1);
  const int ticks = r.summary["counting_sink"]["ticks"].get<int>();
  CHECK(ticks > 0);
  // The recorder wrote the summary after the sink added to it; the sink's file moved in with it.
  std::ifstream in(out / "summary.json");
  CHECK(nlohmann::json::parse(in)["counting_sink"] == r.summary["counting_sink"]);
  CHECK(slurp(out / "ticks.txt") == std::to_string(ticks) + "\n");

  const fs::path bad = fs::path(STRINGNET_TEST_RUNS) / "sinks" / "unknown";
  fs::remove_all(bad);
  opt.out_dir = bad.string();
  opt.sinks = {"counting", "no_such_sink"};
  CHECK_THROWS_AS(run_scenario(sc, minimal_doc(), opt), InputError);
  CHECK_FALSE(fs::exists(bad));  // bad input before any folder is made
}

TEST_CASE("run --sink and sweep --sink: a built-in name adds it, an unknown one is bad input",
          "[sandbox][cli]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "sinks" / "cli_unknown";
  fs::remove_all(out);
  const CliResult bad = run_cli("run " + kMinimal + " --sink no_such_sink --out " + out.string());
  CHECK(bad.status == 2);
  CHECK(bad.output.find("--sink") != std::string::npos);
  CHECK(bad.output.find("summary | progress | frames | recorder") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(run_cli("run " + kMinimal + " --sink frames --no-render --out " + out.string()).status ==
        2);
  CHECK_FALSE(fs::exists(out));

  const fs::path ok = fs::path(STRINGNET_TEST_RUNS) / "sinks" / "cli_recorder";
  fs::remove_all(ok);
  const CliResult r = run_cli("run " + kMinimal + " --t-max 1 --quiet --sink recorder --sink " +
                              "summary --out " + ok.string());
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(fs::exists(ok / "summary.json"));
  CHECK_FALSE(fs::exists(ok / "frames"));

  // sweep --sink: the same names, for every kept run.
  const fs::path sw = fs::path(STRINGNET_TEST_RUNS) / "sinks" / "sweep";
  fs::remove_all(sw);
  const CliResult sw_bad = run_cli(
      "sweep " + kMinimal + " --seeds 1 --keep-runs --sink no_such_sink --out " + sw.string());
  CHECK(sw_bad.status == 2);
  CHECK(sw_bad.output.find("--sink") != std::string::npos);
  CHECK(run_cli("sweep " + kMinimal + " --seeds 1 --sink frames --out " + sw.string()).status == 2);
  CHECK_FALSE(fs::exists(sw));
}
