// The frame sink (frame_sink.hpp): snapshots -> render thread -> PNG writer thread.
#include "stringnet/render/frame_sink.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "png_writer.hpp"
#include "stringnet/model/limits.hpp"
#include "stringnet/render/rasterizer.hpp"
#include "stringnet/render/scene.hpp"

namespace stringnet::render {

Phase frame_phase(const Snapshot& snapshot) {
  if (snapshot.groups.empty()) return Phase::gathering;
  bool running = false;
  Phase earliest = Phase::done;
  for (const GroupSnapshot& g : snapshot.groups) {
    if (g.phase == Phase::done) continue;
    if (!running || g.phase < earliest) earliest = g.phase;
    running = true;
  }
  return running ? earliest : Phase::done;
}

const char* frame_folder(const Snapshot& snapshot) {
  return snapshot.groups.empty() ? kFrameFolders[0] : phase_folder(frame_phase(snapshot));
}

void check_frame_size(int width, int height) {
  const int side = limits::kMaxFrameSide;
  if (width < 2 || height < 2 || width > side || height > side || width % 2 != 0 ||
      height % 2 != 0 || std::int64_t{width} * height > limits::kMaxFramePixels)
    throw std::invalid_argument("frame size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is invalid: width and height must be " +
                                "even numbers in 2.." + std::to_string(side) +
                                " (H.264 yuv420p video needs even sizes), width × height at most " +
                                std::to_string(limits::kMaxFramePixels) + " pixels");
}

struct FrameSink::Impl {
  std::filesystem::path dir;
  Scenario scenario;
  int width, height;
  FrameSinkOptions options;
  PngWriter writer;
  std::array<int, kFrameFolders.size()> counters{};  // next frame number per folder
  std::string renderer_name = "null";
  bool enabled = false;

  std::mutex mutex;
  std::condition_variable not_empty, not_full;
  std::deque<Snapshot> queue;
  bool stop = false;
  std::exception_ptr error;
  std::thread thread;

  bool started = false, finished = false;
  std::chrono::steady_clock::time_point t_first;
  FrameStats stats;

  Impl(std::filesystem::path d, const Scenario& s, int w, int h, FrameSinkOptions o)
      : dir(std::move(d)),
        scenario(s),
        width(w),
        height(h),
        options(o),
        writer(options.png, options.queue, options.png_threads) {}

  std::filesystem::path folder(const char* name) const { return dir / "frames" / name; }

  /// The render thread: owns the GL context, the camera and the trails.
  void run(std::promise<std::string>& ready) {
    std::unique_ptr<Rasterizer> raster;
    try {
      raster =
          std::make_unique<Rasterizer>(width, height, RasterizerOptions{options.samples, 3, ""});
      ready.set_value(raster->renderer());
    } catch (...) {
      ready.set_exception(std::current_exception());
      return;
    }
    Camera camera = Camera::from_render_params(scenario.render, width, height, options.camera);
    Trails trails(options.trail_length, options.trail_interval_s);
    for (;;) {
      Snapshot snap;
      {
        std::unique_lock lock(mutex);
        not_empty.wait(lock, [&] { return stop || !queue.empty(); });
        if (queue.empty()) return;
        snap = std::move(queue.front());
        queue.pop_front();
      }
      not_full.notify_one();
      try {
        camera.update(scenario, snap);
        trails.push(snap);
        const DrawList list = build_draw_list(scenario, snap, options.style, camera, trails);
        Image img = writer.recycled();
        raster->draw(list, img);
        const std::string_view f = frame_folder(snap);
        const auto k = static_cast<std::size_t>(
            std::find(kFrameFolders.begin(), kFrameFolders.end(), f) - kFrameFolders.begin());
        if (counters.at(k) == 0) std::filesystem::create_directories(folder(kFrameFolders[k]));
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", counters[k]++);
        writer.write(folder(kFrameFolders[k]) / name, std::move(img));
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
      }
      not_full.notify_all();
    }
  }
};

FrameSink::FrameSink(std::filesystem::path run_dir, const Scenario& scenario, int width, int height,
                     FrameSinkOptions options) {
  check_frame_size(width, height);
  impl_ = std::make_unique<Impl>(std::move(run_dir), scenario, width, height, options);
  impl_->stats.width = width;
  impl_->stats.height = height;
  if (!Rasterizer::available()) return;  // the null renderer: no frames
  // The phase folders always exist; 0-run only once a frame goes there (a custom controller).
  for (const char* name : kFrameFolders) {
    const std::filesystem::path f = impl_->folder(name);
    std::error_code ec;
    if (name != kFrameFolders[0]) std::filesystem::create_directories(f, ec);
    if (ec) throw std::runtime_error("cannot create " + f.string() + ": " + ec.message());
    if (!std::filesystem::is_directory(f)) continue;
    // Remove the frames of an earlier render (only our own file names).
    for (const auto& e : std::filesystem::directory_iterator(f)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("frame_", 0) == 0 && (n.ends_with(".png") || n.ends_with(".png.tmp")))
        std::filesystem::remove(e.path());
    }
  }
  std::promise<std::string> ready;
  std::future<std::string> name = ready.get_future();
  impl_->thread = std::thread([this, &ready] { impl_->run(ready); });
  try {
    impl_->renderer_name = name.get();
  } catch (...) {
    impl_->thread.join();
    throw;
  }
  impl_->enabled = true;
}

FrameSink::~FrameSink() {
  try {
    finish();
  } catch (...) {
    // Errors were the caller's to see through finish(); a destructor must not throw.
  }
}

void FrameSink::add(const Snapshot& snapshot) {
  Impl& m = *impl_;
  if (!m.enabled) return;
  if (m.finished) throw std::logic_error("FrameSink::add after finish");
  if (!m.started) {
    m.started = true;
    m.t_first = std::chrono::steady_clock::now();
  }
  std::unique_lock lock(m.mutex);
  m.not_full.wait(lock, [&] { return m.queue.size() < m.options.queue || m.error; });
  if (m.error) std::rethrow_exception(m.error);
  m.queue.push_back(snapshot);
  lock.unlock();
  m.not_empty.notify_one();
}

FrameStats FrameSink::finish() {
  Impl& m = *impl_;
  if (m.finished || !m.enabled) {
    m.finished = true;
    return m.stats;
  }
  m.finished = true;
  {
    std::lock_guard lock(m.mutex);
    m.stop = true;
  }
  m.not_empty.notify_all();
  m.thread.join();
  m.writer.flush();  // rethrows a writer error
  if (m.error) std::rethrow_exception(m.error);
  m.stats.frames = static_cast<int>(m.writer.written());
  if (m.started) {
    m.stats.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m.t_first).count();
    m.stats.frames_per_wall_second = m.stats.wall_s > 0 ? m.stats.frames / m.stats.wall_s : 0.0;
  }
  return m.stats;
}

bool FrameSink::enabled() const { return impl_->enabled; }
std::string FrameSink::renderer() const { return impl_->renderer_name; }

}  // namespace stringnet::render
