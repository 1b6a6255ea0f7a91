// The video of a run: ffmpeg joins the frame folders into video.mp4 (frame_sink.hpp).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "stringnet/render/frame_sink.hpp"

extern char** environ;

namespace stringnet::render {

namespace {

std::string frame_name(int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05d.png", i);
  return buf;
}

/// Frames 0, 1, ... present without a gap in `folder`.
int count_frames(const std::filesystem::path& folder) {
  int n = 0;
  while (std::filesystem::exists(folder / frame_name(n))) ++n;
  return n;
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
                         double video_speed) {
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
  std::vector<std::string> args = {"ffmpeg",    "-nostdin", "-hide_banner",
                                   "-loglevel", "error",    "-y"};
  int inputs = 0;
  for (const char* name : kFrameFolders) {
    const std::filesystem::path folder = run_dir / "frames" / name;
    if (count_frames(folder) == 0) continue;
    args.insert(args.end(), {"-framerate", rate, "-start_number", "0", "-i",
                             (folder / "frame_%05d.png").string()});
    ++inputs;
  }
  if (inputs == 0) {
    r.message = "no frames in " + (run_dir / "frames").string() + ": no video";
    return r;
  }
  // The phase folders in order, one stream; yuv420p so that every player can show it.
  std::string graph;
  for (int i = 0; i < inputs; ++i) graph += "[" + std::to_string(i) + ":v]";
  graph += "concat=n=" + std::to_string(inputs) + ":v=1:a=0,format=yuv420p[v]";
  const std::filesystem::path tmp = run_dir / "video.mp4.tmp";
  const std::filesystem::path log = run_dir / "ffmpeg.log";
  args.insert(args.end(), {"-filter_complex", graph, "-map", "[v]", "-c:v", "libx264", "-preset",
                           "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-r", rate, "-movflags",
                           "+faststart", "-f", "mp4", tmp.string()});

  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  std::error_code ec;
  if (rc != 0) {
    r.message = "cannot start ffmpeg";
    return r;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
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
