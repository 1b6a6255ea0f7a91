// The command-line contract (SPEC "The command line"): exit codes 0/1/2, messages that name the
// file and the field, no output folder on bad input.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

Result run_cli(const std::string& args) {
  const std::string cmd = std::string(STRINGNET_EXE) + " " + args + " 2>&1";
  Result r;
  std::FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

const std::string kFixture =
    std::string(STRINGNET_SOURCE_DIR) + "/tests/sandbox/fixtures/minimal.json";

nlohmann::json fixture() {
  std::ifstream in(kFixture);
  return nlohmann::json::parse(in);
}

std::string write_temp(const std::string& name, const nlohmann::json& doc) {
  const fs::path dir = fs::path(STRINGNET_TEST_RUNS) / "cli";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << doc.dump(2);
  return path;
}

}  // namespace

TEST_CASE("help and version exit 0", "[cli]") {
  CHECK(run_cli("--help").status == 0);
  CHECK(run_cli("run --help").status == 0);
  CHECK(run_cli("sweep --help").status == 0);
  const Result v = run_cli("--version");
  CHECK(v.status == 0);
  CHECK(v.output.find("stringnet") != std::string::npos);
}

TEST_CASE("usage errors are bad input (exit 2)", "[cli]") {
  CHECK(run_cli("").status == 2);
  CHECK(run_cli("frobnicate").status == 2);
  CHECK(run_cli("run").status == 2);
  CHECK(run_cli("run " + kFixture + " --no-such-flag").status == 2);
  const Result missing = run_cli("run /no/such/file.json");
  CHECK(missing.status == 2);
  CHECK(missing.output.find("/no/such/file.json") != std::string::npos);
  CHECK(run_cli("run " + kFixture + " --render --no-render").status == 2);
  CHECK(run_cli("sweep " + kFixture + " --seeds 5..2 --out " + STRINGNET_TEST_RUNS + "/cli/sw")
            .status == 2);
}

TEST_CASE("validate accepts the fixture and the shipped scenarios", "[cli]") {
  CHECK(run_cli("validate " + kFixture).status == 0);
  for (const char* s : {"paper_18v18", "reference_8v6"})
    CHECK(run_cli("validate " + std::string(STRINGNET_SOURCE_DIR) + "/assets/scenarios/" + s +
                  ".json")
              .status == 0);
}

TEST_CASE("a scenario without a required key is bad input naming the key", "[cli]") {
  for (const char* key : {"name", "seed", "time", "world", "protected_area", "safe_areas",
                          "attackers", "defenders", "strings", "herding"}) {
    nlohmann::json doc = fixture();
    doc.erase(key);
    const std::string path = write_temp(std::string("no_") + key + ".json", doc);
    const Result r = run_cli("validate " + path);
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(key) != std::string::npos);
    CHECK(r.output.find(path) != std::string::npos);
  }
  nlohmann::json doc = fixture();
  doc["strings"].erase("max_length");
  const Result r = run_cli("validate " + write_temp("no_max_length.json", doc));
  CHECK(r.status == 2);
  CHECK(r.output.find("strings.max_length") != std::string::npos);
}

TEST_CASE("bad input writes no output folder", "[cli]") {
  nlohmann::json doc = fixture();
  doc["time"]["dt"] = -0.01;
  const std::string path = write_temp("negative_dt.json", doc);
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "negative_dt_out";
  fs::remove_all(out);
  const Result r = run_cli("run " + path + " --out " + out.string());
  CHECK(r.status == 2);
  CHECK(r.output.find("time.dt") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(run_cli("run " + kFixture + " --width 641 --height 360 --out " + out.string()).status == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("run writes every output and a summary that says what happened", "[cli]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "plain_run";
  fs::remove_all(out);
  const Result r =
      run_cli("run " + kFixture + " --controllers plain --t-max 5 --quiet --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const char* f : {"summary.json", "trajectory.csv", "strings.csv", "events.jsonl",
                        "manifest.json", "scenario.json"})
    CHECK(fs::exists(out / f));
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  CHECK(s["outcome"] == "timeout");
  CHECK(s["sim_time_s"].get<double>() == Approx(5.0).margin(1e-6));
  CHECK(s["string_crossings"] == 0);
  std::ifstream tr(out / "trajectory.csv");
  std::string header;
  std::getline(tr, header);
  CHECK(header == "t,id,team,x,y,vx,vy,ux,uy,group,phase");
}

TEST_CASE("run --render: one video timing, and frames of a controller without phases in 0-run",
          "[cli][render]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "plain_render";
  fs::remove_all(out);
  const Result r = run_cli("run " + kFixture +
                           " --controllers plain --t-max 2 --quiet --render --width 160 --height 90"
                           " --fps 2 --video-speed 4 --view groups --out " +
                           out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream in(out / "summary.json");
  const auto render = nlohmann::json::parse(in)["render"];
  INFO(render.dump());
  // Frames every 1/2 simulated s, played 4x real time: 8 frames per video second, and the video
  // lasts the frames over that rate (2 s of simulation plus the frame at t = 0: 0.625 s).
  CHECK(render["frames_per_sim_second"] == 2.0);
  CHECK(render["video_speed"] == 4.0);
  CHECK(render["video_frame_rate"] == 8.0);
  const int frames = render["frames"].get<int>();
  CHECK(render["video_duration_s"].get<double>() == Approx(frames / 8.0));
  CHECK(render["frames_written_per_wall_second"].get<double>() >= 0.0);
  std::ifstream sc(out / "scenario.json");
  const auto doc = nlohmann::json::parse(sc);
  CHECK(doc["render"]["view"] == "groups");  // recorded, so that `render` re-renders it alike
  CHECK(doc["render"]["video_speed"] == 4.0);
  if (frames == 0) {
    WARN("built without OSMesa: no frames to file");
    return;
  }
  CHECK(frames == 5);
  int in_run = 0;
  for (const auto& e : fs::directory_iterator(out / "frames" / "0-run"))
    in_run += e.is_regular_file();
  CHECK(in_run == frames);
  CHECK(fs::is_empty(out / "frames" / "1-gathering"));
  CHECK(run_cli("run " + kFixture + " --t-max 1 --view wide").status == 2);
  CHECK(run_cli("run " + kFixture + " --t-max 1 --video-speed -1").status == 2);
}

TEST_CASE("cluster and assign follow the command-line contract", "[cli]") {
  const fs::path dir = fs::path(STRINGNET_TEST_RUNS) / "cli";
  fs::create_directories(dir);
  // Two clumps 100 m apart and one far point: two clusters and one noise point.
  {
    std::ofstream csv(dir / "points.csv");
    csv << "x,y\n0,0\n1,0\n0,1\n100,0\n101,0\n100,1\n500,500\n";
  }
  const Result c =
      run_cli("cluster --input " + (dir / "points.csv").string() + " --eps 2 --min-pts 3 --stats");
  INFO(c.output);
  REQUIRE(c.status == 0);
  CHECK(c.output.find("index,label,core") != std::string::npos);
  CHECK(c.output.find("6,-1,0") != std::string::npos);
  CHECK(c.output.find("\"clusters\":2") != std::string::npos);
  {
    std::ofstream bad(dir / "bad_points.csv");
    bad << "x,y\n0,0\n1,zero\n";
  }
  const Result cb =
      run_cli("cluster --input " + (dir / "bad_points.csv").string() + " --eps 2 --min-pts 3");
  CHECK(cb.status == 2);
  CHECK(cb.output.find("bad_points.csv") != std::string::npos);

  // Four defenders on a line, a swarm of 1 on the left and one of 3 on the right.
  nlohmann::json problem = {
      {"defenders", {{0, 0}, {10, 0}, {20, 0}, {30, 0}}},
      {"swarms", {{{"center", {30, 10}}, {"size", 3}}, {{"center", {-5, 10}}, {"size", 1}}}}};
  const std::string pj = write_temp("problem.json", problem);
  for (const char* solver : {"exact", "milp", "hierarchical"}) {
    const Result a = run_cli(std::string("assign --input ") + pj + " --solver " + solver);
    INFO(solver << ": " << a.output);
    REQUIRE(a.status == 0);
    const auto out = nlohmann::json::parse(a.output);
    CHECK(out["swarm_of_defender"] == nlohmann::json({1, 0, 0, 0}));
    CHECK(out["status"] == "optimal");
  }
  problem["swarms"][0]["size"] = 2;  // sizes no longer sum to the defenders
  const Result ab =
      run_cli("assign --input " + write_temp("bad_problem.json", problem) + " --solver exact");
  CHECK(ab.status == 2);
  CHECK(run_cli("assign --input " + pj + " --solver simplex").status == 2);
}

TEST_CASE("run --set overrides a scenario key; an unknown key is bad input", "[cli]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "set_run";
  fs::remove_all(out);
  const Result r = run_cli("run " + kFixture +
                           " --controllers plain --quiet --set time.t_max=3 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream in(out / "summary.json");
  CHECK(nlohmann::json::parse(in)["sim_time_s"].get<double>() == Approx(3.0).margin(1e-6));
  std::ifstream sc(out / "scenario.json");
  CHECK(nlohmann::json::parse(sc)["time"]["t_max"] == 3);
  const Result bad =
      run_cli("run " + kFixture + " --set time.t_maxx=3 --out " + out.string() + "_bad");
  CHECK(bad.status == 2);
  CHECK(bad.output.find("time.t_maxx") != std::string::npos);
  CHECK_FALSE(fs::exists(out.string() + "_bad"));
}
