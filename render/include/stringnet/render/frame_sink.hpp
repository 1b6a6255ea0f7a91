#pragma once
// The frame sink of a run: the simulation loop hands it snapshots, it renders each into
// DIR/frames/<folder>/frame_NNNNN.png (the four phase folders of phase.hpp, or 0-run for
// snapshots without StringNet groups; numbered from 0 within each folder) on its own render
// thread, with PNG encoding on a writer thread; then encode_video() joins the folders into
// DIR/video.mp4 with ffmpeg when it is on PATH, at the rate video_frame_rate gives.
#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "stringnet/model/phase.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/snapshot.hpp"
#include "stringnet/render/camera.hpp"
#include "stringnet/render/png_io.hpp"
#include "stringnet/render/style.hpp"

namespace stringnet::render {

struct FrameSinkOptions {
  Style style = paper_style();
  CameraParams camera;
  int samples = 4;        // MSAA
  PngOptions png;         // level 1, no filter
  int trail_length = 40;  // positions per agent
  double trail_interval_s = 0.5;
  std::size_t queue = 4;  // snapshots waiting for the render thread (back-pressure)
  int png_threads = 1;
};

struct FrameStats {
  int frames = 0;  // frames written
  int width = 0, height = 0;
  double frames_per_wall_second = 0.0;  // from the first add() to finish() (rendering,
                                        // encoding and writing included)
  double wall_s = 0.0;
};

/// The phase of a frame: the earliest phase still running among the groups (groups that are
/// done do not count unless all are done); gathering when there are no groups.
Phase frame_phase(const Snapshot& snapshot);

/// The frame folders, in video order: 0-run (frames of a controller that reports no StringNet
/// groups, e.g. a custom one), then the four phase folders of phase.hpp.
inline constexpr std::array<const char*, 5> kFrameFolders = {"0-run", "1-gathering", "2-seeking",
                                                             "3-enclosing", "4-herding"};

/// The folder a frame goes to: 0-run when the snapshot has no groups, else the folder of
/// frame_phase (done frames go to 4-herding).
const char* frame_folder(const Snapshot& snapshot);

/// Whether a run takes a frame of the state at time t [s] after `taken` frames, one every
/// frame_dt [s], with ticks of dt [s]: frame times are counted, not accumulated, so they do not
/// drift; the final state (finished) always gets a frame.
inline bool frame_due(double t, double dt, int taken, double frame_dt, bool finished) {
  return t + 0.5 * dt >= taken * frame_dt || finished;
}

/// Throws std::invalid_argument unless width and height are even (H.264 yuv420p needs even
/// sizes), in [2, limits::kMaxFrameSide] and of at most limits::kMaxFramePixels pixels.
void check_frame_size(int width, int height);

class FrameSink {
 public:
  /// Frames of width × height for `scenario` (its render.view, view_center, view_width pick
  /// the camera), into run_dir/frames/. Old frame_*.png files in the frame folders are
  /// removed, so that a re-render never mixes two runs. Throws std::invalid_argument for an odd
  /// size, std::runtime_error when the folders or the GL context cannot be made.
  FrameSink(std::filesystem::path run_dir, const Scenario& scenario, int width, int height,
            FrameSinkOptions options = {});
  /// Finishes (flushes) if finish() was not called.
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  /// Queues one frame of `snapshot` (copied); blocks while `queue` frames are already waiting.
  /// Rethrows an error of the render or writer thread.
  void add(const Snapshot& snapshot);
  /// Waits until every frame is on disk and returns the statistics. Idempotent.
  FrameStats finish();

  /// False with the null renderer (built without OSMesa): add() then writes nothing.
  bool enabled() const;
  /// The GL renderer string (for the manifest), "null" without OSMesa.
  std::string renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct VideoResult {
  bool encoded = false;
  std::filesystem::path path;  // run_dir/video.mp4 when encoded
  std::string message;         // why not, or ffmpeg's failure
};

/// True when an executable `ffmpeg` is on PATH.
bool ffmpeg_available();

/// The frame rate of video.mp4 [frames per video second] for frames taken every
/// 1/frames_per_sim_second simulated seconds and played `video_speed` times faster than real
/// time: the video lasts (simulated time) / video_speed.
double video_frame_rate(double frames_per_sim_second, double video_speed);

/// Joins the non-empty run_dir/frames/<kFrameFolders>/frame_%05d.png sequences, in that order,
/// into run_dir/video.mp4 (H.264, yuv420p, at video_frame_rate(frames_per_sim_second,
/// video_speed)). Without ffmpeg on PATH it prints one notice line on stderr and returns
/// encoded = false; an ffmpeg failure is returned the same way (its log is
/// run_dir/ffmpeg.log). Never leaves a partial video.mp4. When `stop` returns true (polled while
/// ffmpeg runs) ffmpeg is ended and nothing is kept; ffmpeg dies with this process.
VideoResult encode_video(const std::filesystem::path& run_dir, double frames_per_sim_second,
                         double video_speed, const std::function<bool()>& stop = {});

}  // namespace stringnet::render
