#pragma once
// Golden-frame comparison shared by the visual regression tests, with the comparison of
// `stringnet compare` (render/image_compare.hpp) and its default tolerance: a pixel differs when a
// channel is off by more than 24, a frame fails when more than 0.5 % of its pixels differ. On
// failure the actual frame and a diff image are written to the build directory and named in the
// message. STRINGNET_UPDATE_GOLDEN=1 rewrites the goldens instead (the test then passes with a
// note).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "stringnet/render/image_compare.hpp"
#include "stringnet/render/png_io.hpp"

namespace golden {

using stringnet::render::Image;
namespace fs = std::filesystem;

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
  const ImageTolerance tolerance;
  const ImageComparison c = compare_images(golden, actual, tolerance, true);
  const double share = c.differing_share();
  if (!c.within(tolerance)) {
    fs::create_directories(out_dir);
    const fs::path a = out_dir / (name + ".actual.png"), d = out_dir / (name + ".diff.png");
    write_png(a, actual);
    write_png(d, c.diff);
    FAIL(name << ": " << c.differing << " pixels (" << 100.0 * share << "%) differ by more than "
              << tolerance.channel << " (max " << c.max_delta << "); actual frame " << a.string()
              << ", diff " << d.string() << ", golden " << golden_path.string()
              << " (STRINGNET_UPDATE_GOLDEN=1 rewrites the goldens)");
  }
  CHECK(c.within(tolerance));
}

}  // namespace golden
