// The video of a run: ffmpeg joins the frame folders into video.mp4 (frame_sink.hpp).
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "stringnet/render/frame_sink.hpp"

namespace stringnet::render {

namespace {

std::string frame_name(int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05d.png", i);
  return buf;
}

/// Starts ffmpeg with `argv`, stdin from /dev/null, stdout and stderr into `log`. The child is
/// killed when this process dies (PR_SET_PDEATHSIG), even by kill -9. Returns -1 on failure.
pid_t start_ffmpeg(std::vector<char*>& argv, const std::filesystem::path& log) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // The child: only async-signal-safe calls until exec.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(127);
  const int in = ::open("/dev/null", O_RDONLY);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || ::dup2(in, STDIN_FILENO) < 0 || ::dup2(out, STDOUT_FILENO) < 0 ||
      ::dup2(out, STDERR_FILENO) < 0)
    ::_exit(127);
  ::execvp("ffmpeg", argv.data());
  ::_exit(127);
}

/// Frames 0, 1, ... present without a gap in `folder`.
int count_frames(const std::filesystem::path& folder) {
  int n = 0;
  while (std::filesystem::exists(folder / frame_name(n))) ++n;
  return n;
}

/// ffmpeg's arguments: every non-empty phase folder of run_dir/frames as an input at `rate`,
/// joined in order into one stream written to `out`; `inputs` is set to the folders used.
std::vector<std::string> ffmpeg_args(const std::filesystem::path& run_dir, const char* rate,
                                     const std::filesystem::path& out, int& inputs) {
  std::vector<std::string> args = {"ffmpeg",    "-nostdin", "-hide_banner",
                                   "-loglevel", "error",    "-y"};
  inputs = 0;
  for (const char* name : kFrameFolders) {
    const std::filesystem::path folder = run_dir / "frames" / name;
    if (count_frames(folder) == 0) continue;
    args.insert(args.end(), {"-framerate", rate, "-start_number", "0", "-i",
                             (folder / "frame_%05d.png").string()});
    ++inputs;
  }
  // The phase folders in order, one stream; yuv420p so that every player can show it.
  std::string graph;
  for (int i = 0; i < inputs; ++i) graph.append("[").append(std::to_string(i)).append(":v]");
  graph += "concat=n=" + std::to_string(inputs) + ":v=1:a=0,format=yuv420p[v]";
  args.insert(args.end(), {"-filter_complex", graph, "-map", "[v]", "-c:v", "libx264", "-preset",
                           "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-r", rate, "-movflags",
                           "+faststart", "-f", "mp4", out.string()});
  return args;
}

/// How ffmpeg ended.
struct FfmpegEnd {
  bool stopped = false;  // `stop` asked and ffmpeg was sent SIGTERM
  bool ok = false;       // it exited with status 0
};

/// Waits for ffmpeg, polled, so that a stop request (SIGINT/SIGTERM in the caller) ends it at
/// once.
FfmpegEnd wait_ffmpeg(pid_t pid, const std::function<bool()>& stop) {
  int status = 0;
  FfmpegEnd end;
  pid_t done = 0;
  while ((done = ::waitpid(pid, &status, WNOHANG)) == 0 || (done < 0 && errno == EINTR)) {
    if (stop && !end.stopped && stop()) {
      ::kill(pid, SIGTERM);
      end.stopped = true;
    }
    ::usleep(20000);
  }
  end.ok = done >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return end;
}

}  // namespace

bool ffmpeg_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::filesystem::path exe =
        std::filesystem::path(dir.empty() ? std::string(1, '.') : dir) / "ffmpeg";
    if (::access(exe.c_str(), X_OK) == 0 && !std::filesystem::is_directory(exe)) return true;
  }
  return false;
}

double video_frame_rate(double frames_per_sim_second, double video_speed) {
  return frames_per_sim_second * video_speed;
}

VideoResult encode_video(const std::filesystem::path& run_dir, double frames_per_sim_second,
                         double video_speed, const std::function<bool()>& stop) {
  const double fps = video_frame_rate(frames_per_sim_second, video_speed);
  VideoResult r;
  if (!ffmpeg_available()) {
    r.message = "ffmpeg is not on PATH: frames written, no video.mp4";
    std::cerr << "stringnet: note: " << r.message << "\n";
    return r;
  }
  if (!(fps > 0.0)) {
    r.message = "the video frame rate (frames per simulated second x video speed) must be positive";
    return r;
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const std::filesystem::path tmp = run_dir / "video.mp4.tmp";
  const std::filesystem::path log = run_dir / "ffmpeg.log";
  int inputs = 0;
  std::vector<std::string> args = ffmpeg_args(run_dir, rate, tmp, inputs);
  if (inputs == 0) {
    r.message = "no frames in " + (run_dir / "frames").string() + ": no video";
    return r;
  }
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = start_ffmpeg(argv, log);
  std::error_code ec;
  if (pid < 0) {
    r.message = "cannot start ffmpeg";
    return r;
  }
  const FfmpegEnd end = wait_ffmpeg(pid, stop);
  if (end.stopped) {
    std::filesystem::remove(tmp, ec);
    std::filesystem::remove(log, ec);
    r.message = "stopped";
    return r;
  }
  if (!end.ok) {
    std::filesystem::remove(tmp, ec);
    r.message = "ffmpeg failed (see " + log.string() + ")";
    return r;
  }
  std::filesystem::rename(tmp, run_dir / "video.mp4", ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    r.message = "cannot rename " + tmp.string();
    return r;
  }
  std::filesystem::remove(log, ec);  // nothing worth keeping after a success
  r.encoded = true;
  r.path = run_dir / "video.mp4";
  return r;
}

}  // namespace stringnet::render
