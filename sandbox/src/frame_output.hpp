#pragma once
// The rendered outputs of a run: a PNG frame every 1/fps simulated seconds (the first at t = 0,
// the last at the end) and, when ffmpeg is there, video.mp4 at render.video_speed times real time
// (render::FrameSink does the work).
#include <string>

#include "stringnet/model/scenario.hpp"
#include "stringnet/render/frame_sink.hpp"
#include "stringnet/sandbox/observer.hpp"

namespace stringnet {

class FrameOutput final : public RunObserver {
 public:
  FrameOutput(const std::string& dir, const Scenario& scenario, int width, int height, double fps,
              bool quiet);
  void begin(const Simulation& sim) override;
  void tick(const Simulation& sim) override;
  void end(const Simulation& sim, RunRecord& record) override;

 private:
  void maybe_frame(const Simulation& sim);

  std::string dir_;
  render::FrameSink sink_;
  double fps_ = 10.0;          // frames per simulated second
  double video_speed_ = 10.0;  // simulated seconds per second of video
  double frame_dt_ = 0.1;      // [s] of simulated time between frames
  double dt_ = 0.01;           // the tick [s]
  bool quiet_ = false;
  int frames_ = 0;  // frames taken so far
};

}  // namespace stringnet
