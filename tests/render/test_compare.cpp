// Frame comparison for visual regression (image_compare.hpp, frame_compare.hpp): the channel and
// pixel tolerances at their edges, trees compared by relative path, the report, and bad input.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "stringnet/render/frame_compare.hpp"
#include "stringnet/render/image_compare.hpp"
#include "stringnet/render/png_io.hpp"

namespace fs = std::filesystem;
using namespace stringnet::render;

namespace {

/// A 20 × 10 RGB image: a horizontal gradient.
Image gradient(int w = 20, int h = 10) {
  Image img(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k) img.row(y)[3 * x + k] = static_cast<std::uint8_t>(10 * x + k);
  return img;
}

fs::path fresh(const std::string& name) {
  fs::path dir = fs::path(STRINGNET_BINARY_DIR) / "test-output" / "compare" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void put(const fs::path& path, const Image& img, PngOptions options = {}) {
  fs::create_directories(path.parent_path());
  write_png(path, img, options);
}

}  // namespace

TEST_CASE("compare_images: a pixel differs beyond the channel tolerance, alpha ignored") {
  const Image a = gradient();
  Image b = a;
  b.row(3)[3 * 5 + 1] += 24;  // green of (5, 3) off by 24: within the tolerance of 24
  ImageComparison c = compare_images(a, b, {24, 0.0});
  CHECK(c.pixels == 200);
  CHECK(c.differing == 0);
  CHECK(c.max_delta == 24);
  CHECK(c.within({24, 0.0}));
  b.row(3)[3 * 5 + 1] += 1;  // off by 25
  c = compare_images(a, b, {24, 0.0}, true);
  CHECK(c.differing == 1);
  CHECK(c.differing_share() == Approx(1.0 / 200));
  CHECK_FALSE(c.within({24, 0.0}));
  CHECK(c.within({24, 0.005}));  // 1 of 200 pixels is 0.5 %
  CHECK_FALSE(c.within({24, 0.0049}));
  // The diff marks that pixel red and fades the others: 191 + v/4.
  CHECK(c.diff.at(5, 3)[0] == 255);
  CHECK(c.diff.at(5, 3)[1] == 0);
  CHECK(c.diff.at(2, 0)[0] == 191 + 20 / 4);

  Image rgba(20, 10, 4);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x)
      for (int k = 0; k < 4; ++k)
        rgba.row(y)[4 * x + k] = k == 3 ? 7 : a.at(x, y)[k];  // alpha 7: not compared
  CHECK(compare_images(a, rgba, {0, 0.0}).differing == 0);

  CHECK_THROWS_AS(compare_images(a, gradient(20, 12)), std::invalid_argument);
}

TEST_CASE("compare_frame_trees: same, re-encoded, differing, missing and extra frames") {
  const fs::path root = fresh("trees");
  const fs::path a = root / "a", b = root / "b" / "frames", report = root / "report";
  const Image img = gradient();
  Image changed = img;
  for (int x = 0; x < 20; ++x)
    changed.row(4)[3 * static_cast<std::ptrdiff_t>(x)] ^=
        0x80;  // one row (20 px, 10 %), red off by 128
  put(a / "1-gathering" / "frame_00000.png", img);
  put(b / "1-gathering" / "frame_00000.png", img);  // same bytes
  put(a / "1-gathering" / "frame_00001.png", img);
  put(b / "1-gathering" / "frame_00001.png", img, PngOptions::libpng_defaults());  // other bytes
  put(a / "2-seeking" / "frame_00000.png", img);
  put(b / "2-seeking" / "frame_00000.png", changed);
  put(a / "2-seeking" / "frame_00001.png", img);    // only in a
  put(b / "3-enclosing" / "frame_00000.png", img);  // only in b

  // b is given as the run folder: its frames/ tree is compared.
  FrameCompareOptions opt;
  opt.report_dir = report;
  const FrameTreeComparison cmp = compare_frame_trees(a, root / "b", opt);
  CHECK(cmp.actual_dir == b);
  REQUIRE(cmp.frames.size() == 5);
  CHECK(cmp.frames[0].name == "1-gathering/frame_00000.png");
  CHECK(cmp.frames[0].identical_file);
  CHECK(cmp.frames[1].verdict == FrameVerdict::same);
  CHECK_FALSE(cmp.frames[1].identical_file);
  CHECK(cmp.frames[2].name == "2-seeking/frame_00000.png");
  CHECK(cmp.frames[2].verdict == FrameVerdict::differs);
  CHECK(cmp.frames[2].differing == 20);
  CHECK(cmp.frames[2].max_delta == 128);
  CHECK(cmp.frames[3].verdict == FrameVerdict::missing);
  CHECK(cmp.frames[4].name == "3-enclosing/frame_00000.png");
  CHECK(cmp.frames[4].verdict == FrameVerdict::extra);
  CHECK_FALSE(cmp.same());
  CHECK(cmp.count(FrameVerdict::same) == 2);

  // The report: the differing frame's three images and a page naming it; nothing of the others.
  const Image diff = read_png(report / "diff" / "2-seeking" / "frame_00000.png");
  CHECK(diff.at(0, 4)[0] == 255);
  CHECK(read_png(report / "actual" / "2-seeking" / "frame_00000.png") == changed);
  CHECK(fs::exists(report / "expected" / "2-seeking" / "frame_00000.png"));
  CHECK_FALSE(fs::exists(report / "diff" / "1-gathering"));
  std::ifstream html(report / "index.html");
  const std::string page{std::istreambuf_iterator<char>(html), {}};
  CHECK(page.find("<img src=\"diff/2-seeking/frame_00000.png\"") != std::string::npos);
  CHECK(page.find("2-seeking/frame_00001.png<br>missing") != std::string::npos);

  // Within a pixel tolerance of 10 % the changed frame is the same.
  FrameCompareOptions loose;
  loose.tolerance.pixel_share = 0.10;
  CHECK(compare_frame_trees(a, b, loose).count(FrameVerdict::differs) == 0);
}

TEST_CASE("compare_frame_trees: bad input names the folder or each frame") {
  const fs::path root = fresh("bad");
  const Image img = gradient();
  put(root / "a" / "x.png", img);
  put(root / "a" / "y.png", img);
  put(root / "b" / "x.png", gradient(22, 10));
  put(root / "b" / "y.png", gradient(20, 12));
  try {
    compare_frame_trees(root / "a", root / "b");
    FAIL("frames of different sizes were compared");
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    CHECK(m.find("2 frame(s)") != std::string::npos);
    CHECK(m.find("x.png: sizes differ: 20x10") != std::string::npos);
    CHECK(m.find("y.png: sizes differ: 20x10") != std::string::npos);
  }
  CHECK_THROWS_WITH(compare_frame_trees(root / "a", root / "none"),
                    Catch::Contains("none: is not a folder"));
  fs::create_directories(root / "empty");
  CHECK_THROWS_WITH(compare_frame_trees(root / "a", root / "empty"),
                    Catch::Contains("has no PNG frames"));
  fs::create_directories(root / "c");
  std::ofstream(root / "c" / "x.png") << "not a png";
  put(root / "c" / "y.png", img);
  CHECK_THROWS_WITH(compare_frame_trees(root / "a", root / "c"),
                    Catch::Contains("x.png: is not a readable PNG"));
}
