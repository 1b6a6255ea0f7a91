// Faults during a run (docs/outputs.md "Faults"): a write that fails, a non-finite control, a
// second run into a locked folder, a previous run's outputs, inputs that an output would replace.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "stringnet/sandbox/input_error.hpp"
#include "stringnet/sandbox/log_file.hpp"
#include "stringnet/sandbox/recorder.hpp"
#include "stringnet/sandbox/run.hpp"
#include "stringnet/sandbox/run_folder.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

#include "run_cli.hpp"
#include "sandbox_files.hpp"

using namespace stringnet;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  fs::path d = fs::path(STRINGNET_TEST_RUNS) / "faults" / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

/// Log files that fail at the n-th write (counted over all of them), with ENOSPC's reason, as a
/// full disk does; the writes before it go to memory.
struct FailingLogs {
  int fail_at = 1;
  int writes = 0;
  LogFileFactory factory() {
    return [this](const std::string& path) -> std::unique_ptr<LogFile> {
      struct File final : LogFile {
        File(FailingLogs& o, std::string p) : owner(o), path(std::move(p)) {}
        void write(std::string_view) override {
          if (++owner.writes >= owner.fail_at) throw WriteError(path, std::strerror(ENOSPC));
        }
        void close() override {}
        FailingLogs& owner;
        std::string path;
      };
      return std::make_unique<File>(*this, path);
    };
  }
};

/// Attackers that fly at P until t_nan, then command NaN to attacker 1.
class NanAttackers final : public Controller {
 public:
  explicit NanAttackers(double t_nan) : t_nan_(t_nan) {}
  void act(const Observation& obs, Commands& cmd) override {
    for (Vec2& u : cmd.u_attackers) u = {0.0, -1.0};
    if (obs.t >= t_nan_) cmd.u_attackers[1] = {std::nan(""), 0.0};
  }
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<NanAttackers>(*this);
  }

 private:
  double t_nan_;  // [s]
};

}  // namespace

TEST_CASE("a stdio log on a full device fails with the file and the reason", "[sandbox][faults]") {
  // /dev/full answers every write with ENOSPC, as a full disk does.
  std::unique_ptr<LogFile> f = open_stdio_log("/dev/full");
  const std::string block(1 << 16, 'x');
  bool failed = false;
  try {
    for (int k = 0; k < 64; ++k) f->write(block);  // beyond the stdio buffer
    f->close();
  } catch (const WriteError& e) {
    failed = true;
    CHECK_THAT(e.what(), Catch::Contains("/dev/full") && Catch::Contains("No space left"));
  }
  CHECK(failed);
  CHECK_NOTHROW(f->close());  // closed once: no double close, also from the destructor
}

TEST_CASE("a write failing at write N stops the run and leaves the folder's previous run",
          "[sandbox][faults]") {
  const Scenario sc = load_scenario_file(kMinimal);
  const fs::path out = fresh("write_n");
  RunOptions opt;
  opt.out_dir = out.string();
  opt.quiet = true;
  run_scenario(sc, minimal_doc(), opt);  // the previous run, complete
  const std::string summary = slurp(out / "summary.json");
  const std::string trajectory = slurp(out / "trajectory.csv");
  for (int n : {1, 2, 3, 10, 40}) {
    FailingLogs logs;
    logs.fail_at = n;
    opt.log_files = logs.factory();
    CAPTURE(n);
    try {
      run_scenario(sc, minimal_doc(), opt);
      FAIL("no WriteError");
    } catch (const WriteError& e) {
      CHECK_THAT(e.what(), Catch::Contains(out.string()) && Catch::Contains("No space left"));
    }
    CHECK(logs.writes == n);  // stopped at the failing write
    CHECK(slurp(out / "summary.json") == summary);
    CHECK(slurp(out / "trajectory.csv") == trajectory);
    for (const auto& e : fs::directory_iterator(out))
      CHECK(e.path().filename().string().rfind(".run-", 0) != 0);  // no temporary left
  }
}

TEST_CASE("a failing close is reported once and the recorder is destroyed cleanly",
          "[sandbox][faults]") {
  struct ClosingFails final : LogFile {
    explicit ClosingFails(std::string p) : path(std::move(p)) {}
    void write(std::string_view) override {}
    void close() override {
      if (closed++ == 0) throw WriteError(path, std::strerror(EIO));
    }
    std::string path;
    int closed = 0;
  };
  const fs::path out = fresh("close");
  {
    Recorder rec(out.string(), minimal_doc(), 1,
                 [](const std::string& p) { return std::make_unique<ClosingFails>(p); });
    CHECK_THROWS_WITH(rec.finish({}, {}),
                      Catch::Contains("trajectory.csv") && Catch::Contains("Input/output error"));
  }
  CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("a non-finite control stops the run at once with outcome error", "[sandbox][faults]") {
  const Scenario sc = load_scenario_file(kMinimal);
  const fs::path out = fresh("nan");
  RunOptions opt;
  opt.out_dir = out.string();
  opt.quiet = true;
  const RunResult r = run_scenario(sc, minimal_doc(), opt, std::make_unique<NanAttackers>(1.0));
  CHECK(r.outcome == Outcome::error);
  CHECK_THAT(r.error, Catch::Contains("attacker 1") && Catch::Contains("t = 1.000 s") &&
                          Catch::Contains("stage control"));
  CHECK(r.t_end == Approx(1.0));  // the tick that computed it was not stepped
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  CHECK(summary["outcome"] == "error");
  CHECK(summary["error"] == r.error);
}

TEST_CASE("a run folder is locked while a run writes into it", "[sandbox][faults]") {
  const fs::path out = fresh("lock");
  RunFolder first(out.string());
  CHECK_THROWS_AS(RunFolder(out.string()), InputError);
  CHECK_THROWS_WITH(RunFolder(out.string()), Catch::Contains("another run"));
}

TEST_CASE("commit replaces the previous run's outputs and keeps the user's files",
          "[sandbox][faults]") {
  const fs::path out = fresh("commit");
  fs::create_directories(out / "frames" / "1-gathering");
  std::ofstream(out / "frames" / "1-gathering" / "frame_00000.png") << "old";
  std::ofstream(out / "video.mp4") << "old";
  std::ofstream(out / "manifest.json") << "old";
  std::ofstream(out / "notes.txt") << "mine";
  fs::create_directories(out / ".run-999999");  // a killed run's temporary folder
  {
    RunFolder folder(out.string());
    CHECK_FALSE(fs::exists(out / ".run-999999"));
    std::ofstream(fs::path(folder.path()) / "trajectory.csv") << "new";
    std::ofstream(fs::path(folder.path()) / "summary.json") << "new";
    CHECK(slurp(out / "manifest.json") == "old");  // untouched until commit
    folder.commit();
  }
  CHECK_FALSE(fs::exists(out / "frames"));
  CHECK_FALSE(fs::exists(out / "video.mp4"));
  CHECK_FALSE(fs::exists(out / "manifest.json"));
  CHECK(slurp(out / "trajectory.csv") == "new");
  CHECK(slurp(out / "summary.json") == "new");
  CHECK(slurp(out / "notes.txt") == "mine");
  {
    RunFolder uncommitted(out.string());
    std::ofstream(fs::path(uncommitted.path()) / "summary.json") << "newer";
  }
  CHECK(slurp(out / "summary.json") == "new");
  for (const auto& e : fs::directory_iterator(out))
    CHECK(e.path().filename().string().rfind(".run-", 0) != 0);
}

TEST_CASE("run refuses an --out that would overwrite the scenario file", "[sandbox][faults][cli]") {
  const fs::path dir = fresh("input");
  fs::create_directories(dir);
  fs::copy_file(kMinimal, dir / "scenario.json");
  const std::string before = slurp(dir / "scenario.json");
  const CliResult r = run_cli("run " + (dir / "scenario.json").string() + " --out " + dir.string() +
                              " --quiet --controllers plain --t-max 1");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("overwrite this scenario file"));
  CHECK(slurp(dir / "scenario.json") == before);
  // A scenario file under another name is kept beside the outputs.
  fs::copy_file(kMinimal, dir / "mine.json");
  const CliResult ok = run_cli("run " + (dir / "mine.json").string() + " --out " + dir.string() +
                               " --quiet --controllers plain --t-max 1");
  CHECK(ok.status == 0);
  CHECK(slurp(dir / "mine.json") == before);
  CHECK(fs::exists(dir / "summary.json"));
}

TEST_CASE("a scenario name used as the default folder stays inside out/",
          "[sandbox][faults][cli]") {
  const fs::path dir = fresh("name");
  fs::create_directories(dir / "work");
  nlohmann::json doc = minimal_doc();
  doc["name"] = "../../escaped/x";
  std::ofstream(dir / "evil.json") << doc.dump();
  const std::string cmd = "cd " + (dir / "work").string() + " && " + STRINGNET_EXE + " run " +
                          (dir / "evil.json").string() +
                          " --quiet --controllers plain --t-max 1 >/dev/null 2>&1";
  CHECK(std::system(cmd.c_str()) == 0);
  CHECK(fs::exists(dir / "work" / "out" / "______escaped_x" / "summary.json"));
  CHECK_FALSE(fs::exists(dir / "escaped"));
  CHECK(std::distance(fs::directory_iterator(dir / "work" / "out"), fs::directory_iterator()) == 1);
}
