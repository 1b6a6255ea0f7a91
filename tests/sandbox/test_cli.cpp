// The command-line contract (README.md "Using it", docs/outputs.md): exit codes 0/1/2, messages
// that name the file and the field, no output folder on bad input.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "sandbox_files.hpp"
#include "skip.hpp"

namespace fs = std::filesystem;

namespace {

using Result = CliResult;

std::string write_temp(const std::string& name, const nlohmann::json& doc) {
  const fs::path dir = fs::path(STRINGNET_TEST_RUNS) / "cli";
  fs::create_directories(dir);
  std::string path = (dir / name).string();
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
  CHECK(run_cli("run " + kMinimal + " --no-such-flag").status == 2);
  const Result missing = run_cli("run /no/such/file.json");
  CHECK(missing.status == 2);
  CHECK(missing.output.find("/no/such/file.json") != std::string::npos);
  CHECK(run_cli("run " + kMinimal + " --render --no-render").status == 2);
  // Controllers by registered name: an unknown one is bad input naming the option and the names.
  const Result defenders = run_cli("run " + kMinimal + " --defenders nonesuch --quiet");
  CHECK(defenders.status == 2);
  CHECK(defenders.output.find("--defenders") != std::string::npos);
  CHECK(defenders.output.find("stringnet | plain | held_line") != std::string::npos);
  const Result attackers = run_cli("run " + kMinimal + " --attackers stringnet --quiet");
  CHECK(attackers.status == 2);
  CHECK(attackers.output.find("swarm | plain | pushing | adaptive") != std::string::npos);
  CHECK(run_cli("run " + kMinimal + " --controllers nonesuch --quiet").status == 2);
  CHECK(run_cli("sweep " + kMinimal + " --seeds 5..2 --out " + STRINGNET_TEST_RUNS + "/cli/sw")
            .status == 2);
}

TEST_CASE("validate accepts the fixture and the shipped scenarios", "[cli]") {
  CHECK(run_cli("validate " + kMinimal).status == 0);
  // Every file under assets/scenarios (a new one is validated without being listed here).
  int shipped = 0;
  for (const auto& e :
       fs::directory_iterator(fs::path(STRINGNET_SOURCE_DIR) / "assets" / "scenarios")) {
    if (e.path().extension() != ".json") continue;
    INFO(e.path().string());
    CHECK(run_cli("validate " + e.path().string()).status == 0);
    ++shipped;
  }
  CHECK(shipped >= 6);  // paper_18v18, reference_8v6, large_300v300 and the three barrier ones
}

TEST_CASE("a scenario without a required key is bad input naming the key", "[cli]") {
  for (const char* key : {"name", "seed", "time", "world", "protected_area", "safe_areas",
                          "attackers", "defenders", "strings", "herding"}) {
    nlohmann::json doc = minimal_doc();
    doc.erase(key);
    const std::string path = write_temp(std::string("no_") + key + ".json", doc);
    const Result r = run_cli("validate " + path);
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(key) != std::string::npos);
    CHECK(r.output.find(path) != std::string::npos);
  }
  nlohmann::json doc = minimal_doc();
  doc["strings"].erase("max_length");
  const Result r = run_cli("validate " + write_temp("no_max_length.json", doc));
  CHECK(r.status == 2);
  CHECK(r.output.find("strings.max_length") != std::string::npos);
}

TEST_CASE("bad input writes no output folder", "[cli]") {
  nlohmann::json doc = minimal_doc();
  doc["time"]["dt"] = -0.01;
  const std::string path = write_temp("negative_dt.json", doc);
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "negative_dt_out";
  fs::remove_all(out);
  const Result r = run_cli("run " + path + " --out " + out.string());
  CHECK(r.status == 2);
  CHECK(r.output.find("time.dt") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(run_cli("run " + kMinimal + " --width 641 --height 360 --out " + out.string()).status == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("run writes every output and a summary that says what happened", "[cli]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "plain_run";
  fs::remove_all(out);
  const Result r =
      run_cli("run " + kMinimal + " --controllers plain --t-max 5 --quiet --out " + out.string());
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

TEST_CASE("run shows its progress: simulated time of t_max, percent and ETA", "[cli]") {
  // Not a terminal here (a pipe): plain lines, one per 10% of t_max, then the outcome line.
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "progress_run";
  fs::remove_all(out);
  const Result r =
      run_cli("run " + kMinimal + " --controllers plain --t-max 10 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find('\r') == std::string::npos);  // no live line on a pipe
  for (int pct = 10; pct <= 90; pct += 10) {
    char want[64];
    std::snprintf(want, sizeof want, "%.1f/10.0 s %3d%%", pct / 10.0, pct);
    INFO(want);
    CHECK(r.output.find(want) != std::string::npos);
  }
  CHECK(r.output.find("ETA ") != std::string::npos);
  CHECK(r.output.find("timeout at t = 10.00 s") != std::string::npos);
  // --quiet: nothing but errors.
  fs::remove_all(out);
  const Result q =
      run_cli("run " + kMinimal + " --controllers plain --t-max 10 --quiet --out " + out.string());
  CHECK(q.output.find("ETA") == std::string::npos);
}

TEST_CASE("run --render: one video timing, and frames of a controller without phases in 0-run",
          "[cli][render]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "plain_render";
  fs::remove_all(out);
  const Result r = run_cli("run " + kMinimal +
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
  CHECK(run_cli("run " + kMinimal + " --t-max 1 --view wide").status == 2);
  CHECK(run_cli("run " + kMinimal + " --t-max 1 --video-speed -1").status == 2);
  if (frames == 0) STRINGNET_SKIP("built without OSMesa: no frames to file");
  CHECK(frames == 5);
  int in_run = 0;
  for (const auto& e : fs::directory_iterator(out / "frames" / "0-run"))
    in_run += e.is_regular_file();
  CHECK(in_run == frames);
  CHECK(fs::is_empty(out / "frames" / "1-gathering"));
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
  const Result r = run_cli("run " + kMinimal +
                           " --controllers plain --quiet --set time.t_max=3 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream in(out / "summary.json");
  CHECK(nlohmann::json::parse(in)["sim_time_s"].get<double>() == Approx(3.0).margin(1e-6));
  std::ifstream sc(out / "scenario.json");
  CHECK(nlohmann::json::parse(sc)["time"]["t_max"] == 3);
  const Result bad =
      run_cli("run " + kMinimal + " --set time.t_maxx=3 --out " + out.string() + "_bad");
  CHECK(bad.status == 2);
  CHECK(bad.output.find("time.t_maxx") != std::string::npos);
  CHECK_FALSE(fs::exists(out.string() + "_bad"));
}

TEST_CASE("run --set suggests the nearest key and allows annotations, as files do", "[cli]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "set_suggest";
  fs::remove_all(out);
  const Result typo =
      run_cli("run " + kMinimal + " --set herding.asignment=milp --out " + out.string());
  CHECK(typo.status == 2);
  CHECK(typo.output.find("herding.asignment: unknown key (did you mean \"assignment\"?)") !=
        std::string::npos);
  const Result note =
      run_cli("run " + kMinimal +
              " --controllers plain --quiet --t-max 1 --set _note=sweep --out " + out.string());
  INFO(note.output);
  CHECK(note.status == 0);
}

TEST_CASE("seeds are 64-bit integers on the command line", "[cli]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "seed64";
  const auto run_seed = [&](const std::string& seed) {
    fs::remove_all(out);
    return run_cli("run " + kMinimal + " --controllers plain --quiet --t-max 1 --seed " + seed +
                   " --out " + out.string());
  };
  // 2^53 + 1 (a double would make it 2^53), 2^63 − 1 and 2^64 − 1 run with that exact seed.
  for (const std::string seed :
       {"9007199254740993", "9223372036854775807", "18446744073709551615"}) {
    const Result r = run_seed(seed);
    INFO(r.output);
    REQUIRE(r.status == 0);
    std::ifstream in(out / "summary.json");
    CHECK(nlohmann::json::parse(in)["seed"].get<std::uint64_t>() == std::stoull(seed));
  }
  for (const std::string seed : {"18446744073709551616", "-1", "1e3", "7.5", "0x10", "seven"}) {
    const Result r = run_seed(seed);
    INFO(seed << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find("--seed") != std::string::npos);
  }
  const Result sweep = run_cli("sweep " + kMinimal + " --seeds 1..18446744073709551616 --out " +
                               (out.string() + "_sweep"));
  CHECK(sweep.status == 2);
  CHECK(sweep.output.find("--seeds: must be an integer in 0..18446744073709551615") !=
        std::string::npos);
}

TEST_CASE("run --threads takes 1..64 and nothing else", "[cli]") {
  const fs::path out = fs::path(STRINGNET_TEST_RUNS) / "cli" / "threads";
  const auto run_threads = [&](const std::string& threads) {
    fs::remove_all(out);
    return run_cli("run " + kMinimal + " --controllers plain --quiet --t-max 1 --threads " +
                   threads + " --out " + out.string());
  };
  for (const std::string threads : {"1", "2", "64"}) {
    const Result r = run_threads(threads);
    INFO(r.output);
    CHECK(r.status == 0);
  }
  for (const std::string threads : {"0", "-1", "65", "1.5", "2x", "two", "\"\"", "1e1"}) {
    const Result r = run_threads(threads);
    INFO(threads << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find("--threads: must be an integer in 1..64") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("non-finite and out-of-limit command-line numbers are bad input", "[cli]") {
  const std::string out = std::string(STRINGNET_TEST_RUNS) + "/cli/nan_options";
  for (const std::string option :
       {"--t-max nan", "--t-max inf", "--fps nan", "--fps -inf", "--fps 1e9", "--width 100000"}) {
    const Result r = run_cli(
        std::string("run ").append(kMinimal).append(" ").append(option).append(" --out ").append(
            out));
    INFO(option << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(option.substr(0, option.find(' '))) != std::string::npos);
  }
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("cluster, assign and render given a directory say so", "[cli]") {
  const std::string dir = std::string(STRINGNET_SOURCE_DIR) + "/tests";
  const Result c = run_cli("cluster --input " + dir + " --eps 1 --min-pts 2");
  CHECK(c.status == 2);
  CHECK(c.output.find(dir + ": cannot open file (it is a directory)") != std::string::npos);
  const Result a = run_cli("assign --input " + dir + " --solver exact");
  CHECK(a.status == 2);
  CHECK(a.output.find(dir + ": cannot open file (it is a directory)") != std::string::npos);
  // A run folder whose trajectory.csv is a directory.
  const fs::path run = fs::path(STRINGNET_TEST_RUNS) / "cli" / "render_dir";
  fs::remove_all(run);
  fs::create_directories(run / "trajectory.csv");
  fs::copy_file(kMinimal, run / "scenario.json");
  const Result r = run_cli("render " + run.string());
  CHECK(r.status == 2);
  CHECK(r.output.find("trajectory.csv: is a directory") != std::string::npos);
}

TEST_CASE("assign rejects non-finite costs and checks its limits up front", "[cli]") {
  // Coordinates near 1e200: ‖r_ac,k − r_dj‖ overflows.
  const nlohmann::json far = {{"defenders", {{1e200, 0.0}, {0.0, 1.0}, {2.0, 2.0}}},
                              {"swarms", {{{"center", {0.0, 0.0}}, {"size", 3}}}}};
  const Result f = run_cli("assign --input " + write_temp("far.json", far) + " --solver exact");
  CHECK(f.status == 2);
  CHECK(f.output.find("defenders[0]: has a coordinate beyond ±1e12 m") != std::string::npos);
  // K = 100000 swarms of one defender each: refused before anything is allocated.
  nlohmann::json big = {{"defenders", nlohmann::json::array()},
                        {"swarms", nlohmann::json::array()}};
  for (int j = 0; j < 100000; ++j) {
    big["defenders"].push_back({j * 1.0, 0.0});
    big["swarms"].push_back({{"center", {j * 1.0, 10.0}}, {"size", 1}});
  }
  const Result b = run_cli("assign --input " + write_temp("big.json", big) + " --solver exact");
  CHECK(b.status == 2);
  CHECK(b.output.find("defenders: has 100000 defenders, more than the limit 10000") !=
        std::string::npos);
  // 5000 defenders in 5000 swarms: within the count, beyond the memory of a milp solve.
  big["defenders"].erase(big["defenders"].begin() + 5000, big["defenders"].end());
  big["swarms"].erase(big["swarms"].begin() + 5000, big["swarms"].end());
  const Result m = run_cli("assign --input " + write_temp("big.json", big) + " --solver milp");
  CHECK(m.status == 2);
  CHECK(m.output.find("swarms: 5000 swarms and 5000 defenders would need about 12588 MiB") !=
        std::string::npos);
}

TEST_CASE("milp out of budget says so: time_limit, no cost, no assignment", "[cli]") {
  // 300 defenders in 60 swarms: GLPK finds no integer solution within 10 ms.
  nlohmann::json p = {{"defenders", nlohmann::json::array()}, {"swarms", nlohmann::json::array()}};
  for (int j = 0; j < 300; ++j) p["defenders"].push_back({(j * 37 % 200) - 100.0, j * 0.5});
  for (int k = 0; k < 60; ++k)
    p["swarms"].push_back(
        {{"center", {(k * 71 % 1000) - 500.0, (k * 53 % 1000) - 500.0}}, {"size", 5}});
  const Result r = run_cli("assign --input " + write_temp("milp_budget.json", p) +
                           " --solver milp --budget 0.01");
  INFO(r.output);
  CHECK(r.status == 0);
  const nlohmann::json out = nlohmann::json::parse(r.output);
  CHECK(out["status"] != "optimal");
  if (out["status"] == "time_limit") {
    CHECK(out["cost"].is_null());
    CHECK(out["swarm_of_defender"].empty());
    CHECK(out["message"] == "GLPK time limit before any integer solution");
  } else {
    CHECK(out["status"] == "feasible");  // a solution found in time, not proven optimal
    CHECK(out["swarm_of_defender"].size() == 300);
  }
}
