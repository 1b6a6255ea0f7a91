#pragma once
// Golden-frame comparison shared by the visual regression tests. A pixel differs when a channel
// is off by more than kPixelTolerance; a frame fails when more than kShareTolerance of its pixels
// differ. On failure the actual frame and a diff image are written to the build directory and
// named in the message. STRINGNET_UPDATE_GOLDEN=1 rewrites the goldens instead (the test then
// passes with a note).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "stringnet/render/png_io.hpp"

namespace golden {

using stringnet::render::Image;
namespace fs = std::filesystem;

constexpr int kPixelTolerance = 24;        // per channel, 0..255
constexpr double kShareTolerance = 0.005;  // share of differing pixels

struct Comparison {
  long differing = 0;
  int max_delta = 0;
  Image diff;  // differing pixels red on a faded copy of the golden
};

inline Comparison compare(const Image& golden, const Image& actual) {
  Comparison c;
  c.diff = Image(golden.width, golden.height, 3);
  for (int y = 0; y < golden.height; ++y)
    for (int x = 0; x < golden.width; ++x) {
      const std::uint8_t* g = golden.at(x, y);
      const std::uint8_t* a = actual.at(x, y);
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(g[k]) - int(a[k])));
      c.max_delta = std::max(c.max_delta, d);
      std::uint8_t* o = c.diff.row(y) + 3 * static_cast<std::ptrdiff_t>(x);
      if (d > kPixelTolerance) {
        ++c.differing;
        o[0] = 255, o[1] = 0, o[2] = 0;
      } else {
        for (int k = 0; k < 3; ++k) o[k] = static_cast<std::uint8_t>(191 + g[k] / 4);
      }
    }
  return c;
}

inline bool updating() {
  const char* e = std::getenv("STRINGNET_UPDATE_GOLDEN");
  return e && std::string(e) == "1";
}

/// Compares `actual` with assets/golden/<name>.png (or rewrites it with STRINGNET_UPDATE_GOLDEN=1).
inline void check(const std::string& name, const Image& actual) {
  using namespace stringnet::render;
  const fs::path golden_dir = fs::path(STRINGNET_SOURCE_DIR) / "assets" / "golden";
  const fs::path out_dir = fs::path(STRINGNET_BINARY_DIR) / "golden-out";
  const fs::path golden_path = golden_dir / (name + ".png");
  if (updating()) {
    fs::create_directories(golden_dir);
    write_png(golden_path, actual, PngOptions{9, PngFilter::adaptive, false});
    std::cout << "STRINGNET_UPDATE_GOLDEN=1: wrote " << golden_path.string() << " (not compared)\n";
    WARN("STRINGNET_UPDATE_GOLDEN=1: wrote " << golden_path.string());
    return;
  }
  REQUIRE(fs::exists(golden_path));
  const Image golden = read_png(golden_path);
  REQUIRE(golden.width == actual.width);
  REQUIRE(golden.height == actual.height);
  const Comparison c = compare(golden, actual);
  const double share = static_cast<double>(c.differing) / (actual.width * actual.height);
  if (share > kShareTolerance) {
    fs::create_directories(out_dir);
    const fs::path a = out_dir / (name + ".actual.png"), d = out_dir / (name + ".diff.png");
    write_png(a, actual);
    write_png(d, c.diff);
    FAIL(name << ": " << c.differing << " pixels (" << 100.0 * share << "%) differ by more than "
              << kPixelTolerance << " (max " << c.max_delta << "); actual frame " << a.string()
              << ", diff " << d.string() << ", golden " << golden_path.string()
              << " (STRINGNET_UPDATE_GOLDEN=1 rewrites the goldens)");
  }
  CHECK(share <= kShareTolerance);
}

}  // namespace golden
