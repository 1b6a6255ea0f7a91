#include "frame_output.hpp"

#include <cstdio>

#include "stringnet/sandbox/interrupt.hpp"
#include "stringnet/sandbox/simulation.hpp"

namespace stringnet {

FrameOutput::FrameOutput(const std::string& dir, const Scenario& scenario, int width, int height,
                         double fps, bool quiet)
    : dir_(dir),
      sink_(dir, scenario, width, height),
      fps_(fps),
      video_speed_(scenario.render.video_speed),
      frame_dt_(1.0 / fps),
      dt_(scenario.dt),
      quiet_(quiet) {
  if (!sink_.enabled() && !quiet_)
    std::fprintf(stderr, "stringnet: built without OSMesa (STRINGNET_RENDER=OFF): no frames\n");
}

void FrameOutput::maybe_frame(const Simulation& sim) {
  if (render::frame_due(sim.time(), dt_, frames_, frame_dt_, sim.finished())) {
    sink_.add(sim.snapshot());
    ++frames_;
  }
}

void FrameOutput::begin(const Simulation& sim) { maybe_frame(sim); }

void FrameOutput::tick(const Simulation& sim) { maybe_frame(sim); }

void FrameOutput::end(const Simulation& sim, RunRecord& record) {
  const render::FrameStats fs = sink_.finish();
  record.manifest["renderer"] = sink_.renderer();
  const double rate = render::video_frame_rate(fps_, video_speed_);
  record.summary["render"] = {{"frames", fs.frames},
                              {"width", fs.width},
                              {"height", fs.height},
                              {"frames_per_sim_second", fps_},
                              {"frames_written_per_wall_second", fs.frames_per_wall_second},
                              {"video_speed", video_speed_},
                              {"video_frame_rate", rate},
                              {"video_duration_s", fs.frames / rate}};
  // An interrupted run keeps its frames but starts no ffmpeg; a signal during encoding stops it.
  if (!sink_.enabled()) return;
  if (sim.outcome() == Outcome::interrupted) {
    record.summary["render"]["video"] = "";
    return;
  }
  const render::VideoResult v =
      render::encode_video(dir_, fps_, video_speed_, [] { return interrupt_signal() != 0; });
  record.summary["render"]["video"] = v.encoded ? "video.mp4" : "";
  if (!v.encoded && !quiet_) std::fprintf(stderr, "stringnet: no video: %s\n", v.message.c_str());
}

}  // namespace stringnet
