// `stringnet render RUN_DIR` on a hand-written recorded run: frames per phase folder, positions
// interpolated between logged times, and bad input (status 2, message naming file and line).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "skip.hpp"
#include "stringnet/render/frame_sink.hpp"
#include "stringnet/render/png_io.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/sandbox/cli.hpp"

namespace fs = std::filesystem;
using stringnet::render::Image;
using stringnet::render::read_png;

namespace {

const char* kScenario = R"({
  "name": "render-cmd-test",
  "seed": 1,
  "time": {"dt": 0.01, "t_max": 1.0, "log_every": 50},
  "world": {"drag": 0.2},
  "protected_area": {"center": [0.0, -60.0], "radius": 20.0},
  "safe_areas": [{"center": [150.0, 60.0], "radius": 30.0}],
  "attackers": {"radius": 0.5, "u_max": 7.2, "sensing_radius": 150.0,
                "positions": [[-100.0, 0.0], [0.0, 60.0], [10.0, 60.0]]},
  "defenders": {"radius": 0.5, "u_max": 22.14,
                "positions": [[-40.0, 30.0], [-10.0, 30.0], [20.0, 30.0], [50.0, 30.0]]},
  "strings": {"max_length": 40.0, "model": "ideal"},
  "herding": {"assignment": "exact", "dbscan_phi": 0.1},
  "render": {"width": 320, "height": 180, "fps": 4, "view": "follow",
             "view_center": [0.0, 0.0], "view_width": 400.0}
})";

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

/// Three logged times (2 Hz). Attacker 0 crosses the view centre: x = −100 at t = 0, +100 at
/// t = 0.5 (so x = 0 at t = 0.25). Defenders: group 0 gathering at t = 0, seeking at 0.5,
/// enclosing at 1.0; with `groups` false, never in a group (a custom controller's log).
fs::path make_run(const std::string& name, bool groups = true) {
  fs::path dir = fs::path(STRINGNET_BINARY_DIR) / "test-output" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  write(dir / "scenario.json", kScenario);
  std::ostringstream tr;
  tr << "t,id,team,x,y,vx,vy,ux,uy,group,phase\n";
  const double ax[3] = {-100.0, 100.0, 100.0};
  const char* phase[3] = {"gathering", "seeking", "enclosing"};
  for (int k = 0; k < 3; ++k) {
    const double t = 0.5 * k;
    char line[160];
    std::snprintf(line, sizeof line, "%.3f,0,attacker,%.4f,0.0000,400.0,0,0,0,%d,gathering\n", t,
                  ax[k], k ? 0 : -1);
    tr << line;
    for (int i = 1; i < 3; ++i) {
      std::snprintf(line, sizeof line, "%.3f,%d,attacker,%.4f,60.0000,0,0,0,0,%d,gathering\n", t, i,
                    10.0 * (i - 1), k ? 0 : -1);
      tr << line;
    }
    for (int j = 0; j < 4; ++j) {
      std::snprintf(line, sizeof line, "%.3f,%d,defender,%.4f,30.0000,0,0,0,0,%d,%s\n", t, j,
                    -40.0 + 30.0 * j, groups ? 0 : -1, groups ? phase[k] : "gathering");
      tr << line;
    }
  }
  write(dir / "trajectory.csv", tr.str());
  write(dir / "strings.csv",
        "t,a,b,length,tension\n0.500,0,1,30.0000,0.000\n0.500,1,2,30.0000,0.000\n"
        "1.000,0,1,30.0000,0.000\n1.000,1,2,30.0000,12.500\n1.000,2,3,30.0000,0.000\n");
  return dir;
}

/// Runs `stringnet ARGS...` through the CLI registration and returns (status, stderr text).
std::pair<int, std::string> run_cli(const std::vector<std::string>& args) {
  CLI::App app{"stringnet"};
  app.require_subcommand(1);
  int status = -1;
  stringnet::cli::register_render(app, status);
  std::vector<const char*> argv = {"stringnet"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  // One file per process: ctest runs the test cases of this file in parallel processes.
  const fs::path log = fs::path(STRINGNET_BINARY_DIR) / "test-output" /
                       ("cmd_render_stderr_" + std::to_string(getpid()) + ".txt");
  std::fflush(stderr);
  const int saved = dup(2);
  std::FILE* f = std::fopen(log.c_str(), "w");
  dup2(fileno(f), 2);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    status = 2;
  }
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::fclose(f);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {status, text.str()};
}

int count_pngs(const fs::path& dir) {
  int n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

}  // namespace

TEST_CASE("stringnet render re-renders a recorded run into the phase folders", "[render][cli]") {
  if (!stringnet::render::Rasterizer::available()) STRINGNET_SKIP("built without OSMesa");
  const fs::path run = make_run("cmd_render_run");
  const fs::path out = run.parent_path() / "cmd_render_out";
  fs::remove_all(out);
  const auto [status, err] =
      run_cli({"render", run.string(), "--out", out.string(), "--view", "fixed"});
  INFO(err);
  REQUIRE(status == 0);
  // fps 4 over t = 0 ... 1: frames at 0, 0.25 (gathering), 0.5, 0.75 (seeking), 1.0 (enclosing).
  CHECK(count_pngs(out / "frames" / "1-gathering") == 2);
  CHECK(count_pngs(out / "frames" / "2-seeking") == 2);
  CHECK(count_pngs(out / "frames" / "3-enclosing") == 1);
  CHECK(count_pngs(out / "frames" / "4-herding") == 0);
  CHECK_FALSE(fs::exists(run / "frames"));  // --out elsewhere leaves the run folder alone

  // t = 0.25 lies between the logs at 0 and 0.5: attacker 0 interpolated to x = 0, the centre of
  // the fixed view (320×180 over 400 m).
  const Image f = read_png(out / "frames" / "1-gathering" / "frame_00001.png");
  REQUIRE(f.width == 320);
  const std::uint8_t* c = f.at(160, 90);
  CHECK(int(c[0]) > 150);
  CHECK(int(c[1]) < 100);
  const Image f0 = read_png(out / "frames" / "1-gathering" / "frame_00000.png");
  const std::uint8_t* first = f0.at(160, 90);
  CHECK(int(first[1]) > 200);  // at t = 0 it was 100 m to the left: background there

  // --width/--height/--fps override the scenario's render block.
  const auto [s2, e2] = run_cli({"render", run.string(), "--out", out.string(), "--width", "160",
                                 "--height", "90", "--fps", "2"});
  INFO(e2);
  REQUIRE(s2 == 0);
  CHECK(count_pngs(out / "frames" / "1-gathering") == 1);
  CHECK(count_pngs(out / "frames" / "2-seeking") == 1);
  CHECK(count_pngs(out / "frames" / "3-enclosing") == 1);
  CHECK(read_png(out / "frames" / "2-seeking" / "frame_00000.png").width == 160);
}

TEST_CASE("stringnet render: a log without StringNet groups goes to frames/0-run",
          "[render][cli]") {
  if (!stringnet::render::Rasterizer::available()) STRINGNET_SKIP("built without OSMesa");
  const fs::path run = make_run("cmd_render_custom", false);
  const auto [status, err] = run_cli({"render", run.string(), "--view", "groups"});
  INFO(err);
  REQUIRE(status == 0);
  CHECK(count_pngs(run / "frames" / "0-run") == 5);
  for (const char* f : {"1-gathering", "2-seeking", "3-enclosing", "4-herding"})
    CHECK(count_pngs(run / "frames" / f) == 0);
  // 5 frames at 4 per simulated second, played 10x faster: 40 frames per video second.
  if (stringnet::render::ffmpeg_available())
    CHECK(err.find("(0.1 s at 10x, 40 frames/s)") != std::string::npos);
  const auto [s2, e2] = run_cli({"render", run.string(), "--video-speed", "0.5"});
  INFO(e2);
  REQUIRE(s2 == 0);
  if (stringnet::render::ffmpeg_available())
    CHECK(e2.find("(2.5 s at 0.5x, 2 frames/s)") != std::string::npos);
  CHECK(run_cli({"render", run.string(), "--view", "wide"}).first == 2);
  CHECK(run_cli({"render", run.string(), "--video-speed", "0"}).first == 2);
}

TEST_CASE("stringnet render: bad input is status 2 with the file and line", "[render][cli]") {
  const fs::path run = make_run("cmd_render_bad");
  {
    const auto [status, err] = run_cli({"render", (run / "nothing").string()});
    CHECK(status == 2);
    CHECK(err.find("is not a directory") != std::string::npos);
  }
  {
    const auto [status, err] = run_cli({"render", run.string(), "--width", "321"});
    CHECK(status == 2);
    CHECK(err.find("even") != std::string::npos);
  }
  {
    std::ofstream(run / "trajectory.csv", std::ios::app) << "1.500,0,attacker,1.0,2.0,0,0,0,0,-1\n";
    const auto [status, err] = run_cli({"render", run.string()});
    CHECK(status == 2);
    CHECK(err.find("trajectory.csv: line 23: has 10 fields, expected 11") != std::string::npos);
  }
  {
    make_run("cmd_render_bad");
    std::ofstream(run / "trajectory.csv", std::ios::app)
        << "1.500,0,attacker,1.0,abc,0,0,0,0,-1,gathering\n";
    const auto [status, err] = run_cli({"render", run.string()});
    CHECK(status == 2);
    CHECK(err.find("line 23: column y: \"abc\" is not a finite number") != std::string::npos);
  }
  {
    make_run("cmd_render_bad");
    write(run / "strings.csv", "t,a,b,length,tension\n0.700,0,1,30.0000,0.000\n");
    const auto [status, err] = run_cli({"render", run.string()});
    CHECK(status == 2);
    CHECK(err.find("strings.csv: line 2: time 0.700 is not a logged time") != std::string::npos);
  }
  {
    make_run("cmd_render_bad");
    write(run / "strings.csv", "t,a,b\n0.500,0,1\n");  // a log of before the tension columns
    const auto [status, err] = run_cli({"render", run.string()});
    CHECK(status == 2);
    CHECK(err.find("strings.csv: line 1: header is \"t,a,b\", expected "
                   "\"t,a,b,length,tension\"") != std::string::npos);
  }
  {
    make_run("cmd_render_bad");
    write(run / "strings.csv", "t,a,b,length,tension\n0.500,0,1,30.0000,strong\n");
    const auto [status, err] = run_cli({"render", run.string()});
    CHECK(status == 2);
    CHECK(err.find("line 2: column tension: \"strong\" is not a finite number") !=
          std::string::npos);
  }
  {
    make_run("cmd_render_bad");
    fs::remove(run / "scenario.json");
    const auto [status, err] = run_cli({"render", run.string()});
    CHECK(status == 2);
    CHECK(err.find("scenario.json") != std::string::npos);
  }
  {
    make_run("cmd_render_bad");
    write(run / "trajectory.csv", "t,id,team,x,y\n");
    const auto [status, err] = run_cli({"render", run.string()});
    CHECK(status == 2);
    CHECK(err.find("line 1: header is") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(run / "frames"));  // bad input leaves no partial output
}
