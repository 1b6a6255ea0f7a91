#include "frame_output.hpp"

#include <cstdio>

#include "stringnet/sandbox/simulation.hpp"

namespace stringnet {
namespace {

/// Playback rate of video.mp4: frames are taken every 1/fps simulated seconds, so the video runs
/// at kVideoFps/fps times real time.
constexpr double kVideoFps = 30.0;

}  // namespace

FrameOutput::FrameOutput(const std::string& dir, const Scenario& scenario, int width, int height,
                         double fps, bool quiet)
    : dir_(dir),
      sink_(dir, scenario, width, height),
      frame_dt_(1.0 / fps),
      dt_(scenario.dt),
      quiet_(quiet) {
  if (!sink_.enabled() && !quiet_)
    std::fprintf(stderr, "stringnet: built without OSMesa (STRINGNET_RENDER=OFF): no frames\n");
}

// Ticks are counted, not accumulated, so the frame times do not drift.
void FrameOutput::maybe_frame(const Simulation& sim) {
  if (sim.time() + 0.5 * dt_ >= frames_ * frame_dt_ || sim.finished()) {
    sink_.add(sim.snapshot());
    ++frames_;
  }
}

void FrameOutput::begin(const Simulation& sim) { maybe_frame(sim); }

void FrameOutput::tick(const Simulation& sim) { maybe_frame(sim); }

void FrameOutput::end(const Simulation& /*sim*/, RunRecord& record) {
  const render::FrameStats fs = sink_.finish();
  record.manifest["renderer"] = sink_.renderer();
  record.summary["render"] = {
      {"frames", fs.frames}, {"width", fs.width}, {"height", fs.height}, {"fps", fs.fps}};
  if (!sink_.enabled()) return;
  const render::VideoResult v = render::encode_video(dir_, kVideoFps);
  record.summary["render"]["video"] = v.encoded ? "video.mp4" : "";
  if (!v.encoded && !quiet_) std::fprintf(stderr, "stringnet: no video: %s\n", v.message.c_str());
}

}  // namespace stringnet
