// The OSMesa rasteriser and the frame sink (skipped in a build without OSMesa, the video without
// ffmpeg on PATH: skip.hpp).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "scenes.hpp"
#include "skip.hpp"
#include "stringnet/render/frame_sink.hpp"
#include "stringnet/render/png_io.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/render/scene.hpp"

using namespace stringnet;
using namespace stringnet::render;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::path(STRINGNET_BINARY_DIR) / "test-output" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bool same_rgb(const std::uint8_t* p, Rgba c) { return p[0] == c.r && p[1] == c.g && p[2] == c.b; }

Image render_scene(Rasterizer& r, const scenes::Scene& sc) {
  Camera cam(r.width(), r.height());
  cam.update(sc.scenario, sc.snapshot);
  return r.draw(
      build_draw_list(sc.scenario, sc.snapshot, paper_style(), cam, scenes::trails_of(sc)));
}

}  // namespace

TEST_CASE("the rasteriser draws discs where the view puts them, top row first",
          "[render][raster]") {
  if (!Rasterizer::available()) STRINGNET_SKIP("built without OSMesa");
  Rasterizer r(200, 100);
  CHECK(r.samples() == 4);
  CHECK(r.renderer().find("OpenGL") != std::string::npos);
  DrawList dl;
  dl.view = View{{0.0, 0.0}, 200.0, 200, 100, {}};  // 1 m per pixel
  Disc d;
  d.center = {-70.0, 30.0};  // pixel (30, 20): upper left
  d.radius = 10.0;
  d.fill = rgb(0xFF0000);
  dl.add(0, d);
  Disc e = d;
  e.space = Space::pixel;
  e.center = {150.0, 80.0};
  e.radius = 6.0;
  e.fill = rgb(0x0000FF);
  dl.add(0, e);
  const Image img = r.draw(dl);
  REQUIRE(img.width == 200);
  REQUIRE(img.height == 100);
  REQUIRE(img.channels == 3);
  CHECK(same_rgb(img.at(30, 20), rgb(0xFF0000)));
  CHECK(same_rgb(img.at(150, 80), rgb(0x0000FF)));
  CHECK(same_rgb(img.at(30, 80), rgb(0xFFFFFF)));
  CHECK(same_rgb(img.at(0, 0), rgb(0xFFFFFF)));
  CHECK(same_rgb(img.at(30, 31), rgb(0xFFFFFF)));  // just outside the red disc (r = 10)
  CHECK(same_rgb(img.at(30, 29), rgb(0xFF0000)));  // just inside
  // 4× MSAA: the disc's rim has partial coverage, i.e. colours between red and white.
  std::set<int> greens;
  for (int x = 15; x < 45; ++x) greens.insert(img.at(x, 20 - 9)[1]);
  CHECK(greens.size() > 2);
}

TEST_CASE("text is rasterised from the font atlas", "[render][raster]") {
  if (!Rasterizer::available()) STRINGNET_SKIP("built without OSMesa");
  Rasterizer r(160, 40);
  DrawList dl;
  dl.view = View{{0.0, 0.0}, 160.0, 160, 40, {}};
  Text t;
  t.pos = {10.0, 28.0};
  t.text = "S1 herding";
  t.size_px = 16.0;
  t.color = rgb(0x000000);
  dl.add(0, t);
  const Image img = r.draw(dl);
  int dark = 0, outside = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 160; ++x) {
      const bool ink = img.at(x, y)[0] < 128;
      if (ink && x >= 9 && x < 120 && y >= 10 && y < 33)
        ++dark;
      else if (ink)
        ++outside;
    }
  CHECK(dark > 60);
  CHECK(outside == 0);
}

TEST_CASE("two renders of the same scene are byte-identical PNGs", "[render][raster]") {
  if (!Rasterizer::available()) STRINGNET_SKIP("built without OSMesa");
  const scenes::Scene sc = scenes::two_groups();
  Rasterizer a(320, 180);
  Rasterizer b(320, 180);
  const Image ia = render_scene(a, sc);
  const Image ia2 = render_scene(a, sc);
  const Image ib = render_scene(b, sc);
  CHECK(encode_png(ia) == encode_png(ia2));
  CHECK(encode_png(ia) == encode_png(ib));
}

TEST_CASE("the frame sink writes numbered frames into the phase folders", "[render][frames]") {
  if (!Rasterizer::available()) STRINGNET_SKIP("built without OSMesa");
  const fs::path dir = fresh_dir("frame_sink");
  // A stale frame from an earlier render is removed.
  fs::create_directories(dir / "frames" / "3-enclosing");
  write_png(dir / "frames" / "3-enclosing" / "frame_00042.png", Image(2, 2, 3));

  scenes::Scene sc = scenes::two_groups();
  FrameSink sink(dir, sc.scenario, 320, 180);
  CHECK(sink.enabled());
  CHECK(sink.renderer().find("llvmpipe") != std::string::npos);
  Snapshot s = sc.snapshot;
  s.groups.clear();  // no StringNet groups (a custom controller): 0-run
  for (int i = 0; i < 3; ++i, s.t += 0.1) sink.add(s);
  s.groups = sc.snapshot.groups;  // herding + seeking: seeking
  for (int i = 0; i < 2; ++i, s.t += 0.1) sink.add(s);
  s.groups[1].phase = Phase::enclosing;
  sink.add(s);
  s.groups[1].phase = Phase::done;  // herding is the earliest still running
  for (int i = 0; i < 4; ++i, s.t += 0.1) sink.add(s);
  const FrameStats st = sink.finish();
  CHECK(st.frames == 10);
  CHECK(st.width == 320);
  CHECK(st.height == 180);
  CHECK(st.frames_per_wall_second > 0.0);
  CHECK(sink.finish().frames == 10);  // idempotent

  auto count = [&](const char* folder) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir / "frames" / folder)) {
      CHECK(e.path().extension() == ".png");
      ++n;
    }
    return n;
  };
  CHECK(count("0-run") == 3);
  CHECK(count("1-gathering") == 0);
  CHECK(count("2-seeking") == 2);
  CHECK(count("3-enclosing") == 1);
  CHECK(count("4-herding") == 4);
  CHECK(fs::exists(dir / "frames" / "0-run" / "frame_00000.png"));
  CHECK(fs::exists(dir / "frames" / "0-run" / "frame_00002.png"));
  CHECK(fs::exists(dir / "frames" / "4-herding" / "frame_00003.png"));
  CHECK_FALSE(fs::exists(dir / "frames" / "3-enclosing" / "frame_00042.png"));
  const Image f = read_png(dir / "frames" / "2-seeking" / "frame_00001.png");
  CHECK(f.width == 320);
  CHECK(f.height == 180);
}

TEST_CASE("the video is H.264 from the frame folders in order", "[render][frames]") {
  if (!Rasterizer::available()) STRINGNET_SKIP("built without OSMesa");
  if (!ffmpeg_available()) STRINGNET_SKIP("no ffmpeg on PATH");
  const fs::path dir = fresh_dir("video");
  scenes::Scene sc = scenes::two_groups();
  FrameSink sink(dir, sc.scenario, 320, 180);
  Snapshot s = sc.snapshot;
  for (int i = 0; i < 5; ++i, s.t += 0.1) sink.add(s);
  CHECK(sink.finish().frames == 5);
  const VideoResult v = encode_video(dir, 10.0, 1.0);
  CHECK(v.encoded);
  CHECK(fs::exists(dir / "video.mp4"));
  CHECK(fs::file_size(dir / "video.mp4") > 1000);
  CHECK_FALSE(fs::exists(dir / "video.mp4.tmp"));
}

TEST_CASE("without ffmpeg on PATH the video is skipped with a notice, not an error",
          "[render][frames]") {
  const fs::path dir = fresh_dir("no_ffmpeg");
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", "/nonexistent", 1);
  const VideoResult v = encode_video(dir, 10.0, 1.0);
  setenv("PATH", saved.c_str(), 1);
  CHECK_FALSE(v.encoded);
  CHECK(v.message.find("ffmpeg") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "video.mp4"));
}

TEST_CASE("the frame sink rejects odd frame sizes", "[render][frames]") {
  const scenes::Scene sc = scenes::open_line();
  const fs::path dir = fresh_dir("odd");
  CHECK_THROWS_AS(FrameSink(dir, sc.scenario, 321, 180), std::invalid_argument);
  CHECK_THROWS_WITH(FrameSink(dir, sc.scenario, 320, 179), Catch::Contains("even"));
}
