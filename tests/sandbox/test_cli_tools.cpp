// The tool commands of the CLI: cluster and assign on the sample inputs (assets/inputs/),
// compare (exit 0 same, 1 different, 2 bad input; the report) and doctor (exit 1 and the Debian
// package when something is missing).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "stringnet/render/png_io.hpp"

namespace fs = std::filesystem;
using stringnet::render::Image;

namespace {

const std::string kInputs = std::string(STRINGNET_SOURCE_DIR) + "/assets/inputs/";

fs::path fresh(const std::string& name) {
  fs::path dir = fs::path(STRINGNET_TEST_RUNS) / "cli_tools" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image flat(int w, int h, std::uint8_t v) {
  Image img(w, h, 3);
  std::fill(img.pixels.begin(), img.pixels.end(), v);
  return img;
}

void put(const fs::path& p, const Image& img) {
  fs::create_directories(p.parent_path());
  stringnet::render::write_png(p, img);
}

}  // namespace

TEST_CASE("cluster on the sample points: the paper run's first split, 13 + 5", "[cli]") {
  const CliResult r =
      run_cli("cluster --input " + kInputs + "points.csv --eps 14 --min-pts 3 --phi 0.1");
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::istringstream lines(r.output);
  std::string line;
  std::getline(lines, line);
  CHECK(line == "index,label,core");
  int count[2] = {0, 0}, rows = 0;
  while (std::getline(lines, line)) {
    const int label = std::stoi(line.substr(line.find(',') + 1));
    REQUIRE((label == 0 || label == 1));
    ++count[label];
    ++rows;
  }
  CHECK(rows == 18);
  CHECK(std::min(count[0], count[1]) == 5);
  CHECK(std::max(count[0], count[1]) == 13);
}

TEST_CASE("assign on the sample problem: the first five defenders take the swarm of 5", "[cli]") {
  for (const char* solver : {"exact", "milp", "hierarchical"}) {
    const CliResult r =
        run_cli("assign --input " + kInputs + "problem.json --solver " + std::string(solver));
    INFO(solver << ": " << r.output);
    REQUIRE(r.status == 0);
    const auto out = nlohmann::json::parse(r.output);
    CHECK(out["status"] == "optimal");
    nlohmann::json expected = nlohmann::json::array();
    for (int j = 0; j < 18; ++j) expected.push_back(j < 5 ? 1 : 0);
    CHECK(out["swarm_of_defender"] == expected);
  }
}

TEST_CASE("compare: exit 0 same, 1 different with a report, 2 bad input", "[cli]") {
  const fs::path root = fresh("compare");
  const fs::path a = root / "a", b = root / "b", report = root / "report";
  put(a / "frames" / "1-gathering" / "frame_00000.png", flat(32, 16, 200));
  put(b / "frames" / "1-gathering" / "frame_00000.png", flat(32, 16, 200));
  const CliResult same = run_cli("compare " + a.string() + " " + b.string());
  INFO(same.output);
  CHECK(same.status == 0);
  CHECK(same.output.find("1 frames: 1 same (1 byte-identical), 0 differ") != std::string::npos);

  Image changed = flat(32, 16, 200);
  for (int x = 0; x < 32; ++x) changed.row(0)[3 * x + 2] = 100;  // one row: 6.25 % of the pixels
  put(b / "frames" / "1-gathering" / "frame_00000.png", changed);
  const CliResult differ =
      run_cli("compare " + a.string() + " " + b.string() + " --report " + report.string());
  INFO(differ.output);
  CHECK(differ.status == 1);
  CHECK(differ.output.find("differs 1-gathering/frame_00000.png: 32 px (6.250 %)") !=
        std::string::npos);
  CHECK(fs::exists(report / "index.html"));
  CHECK(fs::exists(report / "diff" / "1-gathering" / "frame_00000.png"));
  // Within 7 % of the pixels, or a channel tolerance of 100, it is the same.
  CHECK(run_cli("compare " + a.string() + " " + b.string() + " --pixel-tolerance 7").status == 0);
  CHECK(run_cli("compare " + a.string() + " " + b.string() + " --channel-tolerance 100").status ==
        0);

  const CliResult missing = run_cli("compare " + a.string() + " " + (root / "none").string());
  CHECK(missing.status == 2);
  CHECK(missing.output.find("none: is not a folder") != std::string::npos);
  put(b / "frames" / "1-gathering" / "frame_00000.png", flat(30, 16, 200));
  const CliResult sizes = run_cli("compare " + a.string() + " " + b.string());
  CHECK(sizes.status == 2);
  CHECK(sizes.output.find("1-gathering/frame_00000.png: sizes differ: 32x16") != std::string::npos);
  CHECK(run_cli("compare " + a.string() + " " + a.string() + " --channel-tolerance 256").status ==
        2);
}

TEST_CASE("doctor: one line per check, exit 1 and the Debian package when one is missing",
          "[cli]") {
  const fs::path root = fresh("doctor");
  const CliResult all = run_cli("doctor --out " + (root / "out").string());
  INFO(all.output);
  for (const char* check :
       {"OSMesa context", "font", "PNG writing", "output folder", "ffmpeg", "GLPK", "matplotlib"})
    CHECK(all.output.find(check) != std::string::npos);
  CHECK(all.status == (all.output.find("MISSING") == std::string::npos ? 0 : 1));
  CHECK_FALSE(fs::exists(root / "out"));  // made for the check, removed again

  // No ffmpeg on PATH, an output folder under a file: both missing, exit 1.
  std::ofstream(root / "file") << "x";
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent", 1);
  const CliResult broken = run_cli("doctor --out " + (root / "file" / "out").string());
  setenv("PATH", path.c_str(), 1);
  INFO(broken.output);
  CHECK(broken.status == 1);
  CHECK(broken.output.find("MISSING  ffmpeg") != std::string::npos);
  CHECK(broken.output.find("apt-get install ffmpeg") != std::string::npos);
  CHECK(broken.output.find("MISSING  output folder") != std::string::npos);
}

TEST_CASE("plot writes five PNG plots that are not blank; bad input is exit 2", "[cli][plot]") {
  const fs::path root = fresh("plot");
  const fs::path run = root / "run";
  const CliResult r =
      run_cli("run " + std::string(STRINGNET_SOURCE_DIR) +
              "/assets/scenarios/reference_8v6.json --t-max 60 --quiet --out " + run.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  // The CLI runs Debian's /usr/bin/python3 whatever python3 comes first on PATH.
  const CliResult p = run_cli("plot " + run.string() + " --out " + (root / "plots").string());
  INFO(p.output);
  REQUIRE(p.status == 0);
  for (const char* name :
       {"distance_to_p", "string_lengths", "min_distances", "phases", "trajectories"}) {
    INFO(name);
    const Image img = stringnet::render::read_png(root / "plots" / (std::string(name) + ".png"));
    REQUIRE(img.width >= 600);
    REQUIRE(img.height >= 150);
    // Not blank: the grey levels vary (a white page has variance 0) and some pixels are dark
    // (axes, text) and some coloured (the data).
    double sum = 0, sum2 = 0;
    long dark = 0, coloured = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const std::uint8_t* px = img.at(x, y);
        const double g = (px[0] + px[1] + px[2]) / 3.0;
        sum += g;
        sum2 += g * g;
        dark += g < 64;
        coloured += std::max({px[0], px[1], px[2]}) - std::min({px[0], px[1], px[2]}) > 60;
      }
    const double n = double(img.width) * img.height;
    CHECK(sum2 / n - (sum / n) * (sum / n) > 100.0);
    CHECK(dark > 500);
    CHECK(coloured > 500);
  }
  // Without matplotlib (its import blocked in Debian's python3): exit 1 naming the package.
  const std::string script = std::string(STRINGNET_SOURCE_DIR) + "/tools/plot_run.py";
  const std::string blocked =
      "/usr/bin/python3 -c \"import sys; sys.modules['matplotlib'] = None; sys.argv = ['" + script +
      "', '" + run.string() + "', '" + (root / "p1").string() +
      "']; exec(open(sys.argv[0]).read(), {'__name__': '__main__'})\" 2>&1";
  std::FILE* pipe = popen(blocked.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string text;
  for (int c; (c = std::fgetc(pipe)) != EOF;) text += static_cast<char>(c);
  const int raw = pclose(pipe);
  INFO(text);
  CHECK((WIFEXITED(raw) && WEXITSTATUS(raw) == 1));
  CHECK(text.find("apt-get install python3-matplotlib") != std::string::npos);

  const CliResult missing = run_cli("plot " + (root / "none").string());
  CHECK(missing.status == 2);
  CHECK(missing.output.find("none: is not a folder") != std::string::npos);
  {
    std::ofstream bad(run / "trajectory.csv", std::ios::app);
    bad << "1.0,0,attacker,0,0\n";
  }
  const CliResult malformed = run_cli("plot " + run.string() + " --out " + (root / "p2").string());
  CHECK(malformed.status == 2);
  CHECK(malformed.output.find("trajectory.csv: line") != std::string::npos);
}
