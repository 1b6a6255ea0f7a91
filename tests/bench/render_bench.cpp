// render_bench: the frame pipeline at the paper run's scale (36 agents, 3 closed nets, areas,
// trails, text) at 1280×720 with 4× MSAA.
//   1. end to end: FrameSink (draw list, raster, readback on its render thread; PNG encoding and
//      writing on the writer thread) -> frames written per wall second;
//   2. the stages alone, one thread: draw list, tessellation, raster (incl. MSAA resolve),
//      readback, PNG encode;
//   3. the PNG encoder (level 1, no filter) against libpng's defaults (level 6, adaptive
//      filters) on the same rendered frames: time per frame and size;
//   4. the grid of zlib levels and row filters behind that choice.
// Usage: render_bench [frames=300] [width=1280] [height=720] [samples=4]
// (set LP_NUM_THREADS to choose llvmpipe's raster threads). Prints a table and one JSON line.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "scenes.hpp"
#include "stringnet/render/frame_sink.hpp"
#include "stringnet/render/png_io.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/render/scene.hpp"

using namespace stringnet;
using namespace stringnet::render;
using Clock = std::chrono::steady_clock;

namespace {

/// CPU time of the whole process (all threads, llvmpipe's included) [ms].
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/// The paper-run scene moved on by i frames of 0.1 s (every agent along its velocity).
Snapshot frame(const scenes::Scene& sc, int i) {
  Snapshot s = sc.snapshot;
  s.t += 0.1 * i;
  for (AgentSnapshot& a : s.agents) a.r += a.v * (0.1 * i);
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 300;
  const int width = argc > 2 ? std::atoi(argv[2]) : 1280;
  const int height = argc > 3 ? std::atoi(argv[3]) : 720;
  const int samples = argc > 4 ? std::atoi(argv[4]) : 4;
  if (!Rasterizer::available()) {
    std::fprintf(stderr, "render_bench: built without OSMesa\n");
    return 1;
  }
  const scenes::Scene sc = scenes::paper_run();
  const std::filesystem::path dir = std::filesystem::path(STRINGNET_BINARY_DIR) / "render-bench";
  std::filesystem::remove_all(dir);
  const char* lp = std::getenv("LP_NUM_THREADS");

  // 1. End to end through the FrameSink.
  FrameSinkOptions opt;
  opt.samples = samples;
  FrameStats stats;
  std::string renderer;
  double cpu_per_frame = 0.0;
  {
    const double cpu0 = cpu_ms();
    FrameSink sink(dir, sc.scenario, width, height, opt);
    renderer = sink.renderer();
    sink.add(frame(sc, 0));  // warm up: shader JIT, glyph atlas (counted: it is part of a run)
    for (int i = 1; i < frames; ++i) sink.add(frame(sc, i));
    stats = sink.finish();
    cpu_per_frame = (cpu_ms() - cpu0) / frames;
  }

  // 2. The stages alone, on this thread.
  Rasterizer raster(width, height, RasterizerOptions{samples, 3, ""});
  Camera camera(width, height, opt.camera);
  Trails trails(opt.trail_length, opt.trail_interval_s);
  std::vector<double> t_list, t_tess, t_raster, t_read, t_png;
  std::vector<Image> kept;  // frames for the encoder comparison
  Image img;
  const int stage_frames = std::min(frames, 120);
  for (int i = 0; i < stage_frames; ++i) {
    const Snapshot s = frame(sc, i);
    const auto a = Clock::now();
    camera.update(sc.scenario, s);
    trails.push(s);
    const DrawList list = build_draw_list(sc.scenario, s, opt.style, camera, trails);
    const auto b = Clock::now();
    raster.draw(list, img);
    const auto c = Clock::now();
    const std::vector<std::uint8_t> png = encode_png(img, opt.png);
    const auto d = Clock::now();
    if (i < 3) continue;  // warm-up frames
    t_list.push_back(ms(a, b));
    t_tess.push_back(raster.last_timings().tessellate_ms);
    t_raster.push_back(raster.last_timings().raster_ms);
    t_read.push_back(raster.last_timings().readback_ms);
    t_png.push_back(ms(c, d));
    if (i % 10 == 0) kept.push_back(img);
  }

  // 2b. The raster stage with the whole multisample buffer cleared and resolved every frame.
  std::vector<double> t_full;
  {
    RasterizerOptions full{samples, 3, ""};
    full.resolve_touched_only = false;
    Rasterizer rf(width, height, full);
    Camera cf(width, height, opt.camera);
    Trails tf(opt.trail_length, opt.trail_interval_s);
    for (int i = 0; i < stage_frames; ++i) {
      const Snapshot s = frame(sc, i);
      cf.update(sc.scenario, s);
      tf.push(s);
      rf.draw(build_draw_list(sc.scenario, s, opt.style, cf, tf), img);
      if (i >= 3) t_full.push_back(rf.last_timings().raster_ms);
    }
  }

  // 3. PNG: ours vs libpng defaults on the same frames (best of 3 passes).
  auto encode_pass = [&](const PngOptions& o, std::size_t& bytes) {
    double best = 1e300;
    for (int rep = 0; rep < 3; ++rep) {
      bytes = 0;
      const auto a = Clock::now();
      for (const Image& f : kept) bytes += encode_png(f, o).size();
      best = std::min(best, ms(a, Clock::now()) / static_cast<double>(kept.size()));
    }
    bytes /= kept.size();
    return best;
  };
  std::size_t fast_bytes = 0, default_bytes = 0;
  const double fast_ms = encode_pass(opt.png, fast_bytes);
  const double default_ms = encode_pass(PngOptions::libpng_defaults(), default_bytes);

  std::printf("render_bench: %dx%d, %d× MSAA, %s, LP_NUM_THREADS=%s\n", width, height,
              raster.samples(), renderer.c_str(), lp ? lp : "(default)");
  std::printf(
      "  end to end (FrameSink, %d frames): %.1f frames/s (%.2f ms/frame), CPU %.2f ms/frame "
      "(all threads)\n",
      stats.frames, stats.frames_per_wall_second, 1000.0 / stats.frames_per_wall_second,
      cpu_per_frame);
  std::printf(
      "  stages, median ms/frame: draw list %.2f, tessellate %.2f, raster+resolve %.2f, readback "
      "%.2f, "
      "PNG encode %.2f (sum %.2f)\n",
      median(t_list), median(t_tess), median(t_raster), median(t_read), median(t_png),
      median(t_list) + median(t_tess) + median(t_raster) + median(t_read) + median(t_png));
  std::printf(
      "  raster+resolve with the whole MSAA buffer cleared and resolved: %.2f ms (touched tiles "
      "only: %.2f)\n",
      median(t_full), median(t_raster));
  std::printf(
      "  PNG on %zu frames: level %d/no filter %.2f ms, %zu B; libpng defaults %.2f ms, %zu B; "
      "time ratio %.3f, size ratio %.2f\n",
      kept.size(), opt.png.compression_level, fast_ms, fast_bytes, default_ms, default_bytes,
      fast_ms / default_ms, static_cast<double>(fast_bytes) / static_cast<double>(default_bytes));
  std::printf(
      "{\"width\":%d,\"height\":%d,\"samples\":%d,\"frames\":%d,\"fps\":%.2f,\"cpu_ms_per_frame\":%"
      ".3f,\"list_ms\":%.3f,"
      "\"tess_ms\":%.3f,\"raster_ms\":%.3f,\"raster_full_resolve_ms\":%.3f,\"readback_ms\":%.3f,"
      "\"png_ms\":%.3f,\"png_fast_ms\":%.3f,"
      "\"png_default_ms\":%.3f,\"png_time_ratio\":%.3f,\"png_size_ratio\":%.3f}\n",
      width, height, raster.samples(), stats.frames, stats.frames_per_wall_second, cpu_per_frame,
      median(t_list), median(t_tess), median(t_raster), median(t_full), median(t_read),
      median(t_png), fast_ms, default_ms, fast_ms / default_ms,
      static_cast<double>(fast_bytes) / static_cast<double>(default_bytes));

  // 4. The choice of level and filter: the grid on the same frames.
  std::printf("  PNG grid (ms per frame, size vs libpng defaults):\n");
  const char* filter_names[] = {"none", "sub", "up", "avg", "paeth", "adaptive"};
  for (int level : {1, 2, 3, 6})
    for (PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::adaptive}) {
      std::size_t bytes = 0;
      const double t = encode_pass(PngOptions{level, f, false}, bytes);
      std::printf("    level %d %-8s %6.2f ms (%.3fx)  %7zu B (%.2fx)\n", level,
                  filter_names[static_cast<int>(f)], t, t / default_ms, bytes,
                  static_cast<double>(bytes) / static_cast<double>(default_bytes));
    }
  std::filesystem::remove_all(dir);
  return 0;
}
