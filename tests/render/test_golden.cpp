// Visual regression: the hand-built scenes rendered at 320×180 against assets/golden/*.png.
// A pixel differs when a channel is off by more than kPixelTolerance; a frame fails when more
// than kShareTolerance of its pixels differ. On failure the actual frame and a diff image are
// written to the build directory and named in the message. STRINGNET_UPDATE_GOLDEN=1 rewrites
// the goldens instead (the test then passes with a note).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "scenes.hpp"
#include "stringnet/render/png_io.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/render/scene.hpp"

using namespace stringnet;
using namespace stringnet::render;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 320, kHeight = 180;
constexpr int kPixelTolerance = 24;       // per channel, 0..255
constexpr double kShareTolerance = 0.005;  // share of differing pixels

struct Comparison {
  long differing = 0;
  int max_delta = 0;
  Image diff;  // differing pixels red on a faded copy of the golden
};

Comparison compare(const Image& golden, const Image& actual) {
  Comparison c;
  c.diff = Image(golden.width, golden.height, 3);
  for (int y = 0; y < golden.height; ++y)
    for (int x = 0; x < golden.width; ++x) {
      const std::uint8_t* g = golden.at(x, y);
      const std::uint8_t* a = actual.at(x, y);
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(g[k]) - int(a[k])));
      c.max_delta = std::max(c.max_delta, d);
      std::uint8_t* o = c.diff.row(y) + 3 * x;
      if (d > kPixelTolerance) {
        ++c.differing;
        o[0] = 255, o[1] = 0, o[2] = 0;
      } else {
        for (int k = 0; k < 3; ++k) o[k] = static_cast<std::uint8_t>(191 + g[k] / 4);
      }
    }
  return c;
}

}  // namespace

TEST_CASE("golden frames of the paper scenes", "[render][golden]") {
  if (!Rasterizer::available()) {
    WARN("built without OSMesa: golden frames not compared");
    return;
  }
  const bool update = [] {
    const char* e = std::getenv("STRINGNET_UPDATE_GOLDEN");
    return e && std::string(e) == "1";
  }();
  const fs::path golden_dir = fs::path(STRINGNET_SOURCE_DIR) / "assets" / "golden";
  const fs::path out_dir = fs::path(STRINGNET_BINARY_DIR) / "golden-out";
  fs::create_directories(out_dir);
  Rasterizer raster(kWidth, kHeight);

  for (const scenes::Scene& sc : scenes::golden_scenes()) {
    SECTION(sc.name) {
      Camera cam = Camera::from_render_params(sc.scenario.render, kWidth, kHeight);
      cam.update(sc.scenario, sc.snapshot);
      const Image actual =
          raster.draw(build_draw_list(sc.scenario, sc.snapshot, paper_style(), cam, scenes::trails_of(sc)));
      const fs::path golden_path = golden_dir / (sc.name + ".png");
      if (update) {
        fs::create_directories(golden_dir);
        write_png(golden_path, actual, PngOptions{9, PngFilter::adaptive, false});
        std::cout << "STRINGNET_UPDATE_GOLDEN=1: wrote " << golden_path.string() << " (not compared)\n";
        WARN("STRINGNET_UPDATE_GOLDEN=1: wrote " << golden_path.string());
        continue;
      }
      REQUIRE(fs::exists(golden_path));
      const Image golden = read_png(golden_path);
      REQUIRE(golden.width == actual.width);
      REQUIRE(golden.height == actual.height);
      const Comparison c = compare(golden, actual);
      const double share = static_cast<double>(c.differing) / (kWidth * kHeight);
      if (share > kShareTolerance) {
        const fs::path a = out_dir / (sc.name + ".actual.png"), d = out_dir / (sc.name + ".diff.png");
        write_png(a, actual);
        write_png(d, c.diff);
        FAIL(sc.name << ": " << c.differing << " pixels (" << 100.0 * share << "%) differ by more than "
                     << kPixelTolerance << " (max " << c.max_delta << "); actual frame " << a.string()
                     << ", diff " << d.string() << ", golden " << golden_path.string()
                     << " (STRINGNET_UPDATE_GOLDEN=1 rewrites the goldens)");
      }
      CHECK(share <= kShareTolerance);
    }
  }
}
