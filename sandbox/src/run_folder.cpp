#include "stringnet/sandbox/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <system_error>

#include "stringnet/sandbox/input_error.hpp"

namespace stringnet {

namespace fs = std::filesystem;

namespace {

// summary.json first: a folder without it holds no complete run (docs/outputs.md).
constexpr std::array<const char*, 13> kOutputs = {
    "summary.json", "manifest.json",    "trajectory.csv",   "strings.csv", "contacts.csv",
    "events.jsonl", "scenario.json",    "frames",           "video.mp4",   "video.mp4.tmp",
    "ffmpeg.log",   "summary.json.tmp", "manifest.json.tmp"};
constexpr const char* kLock = ".stringnet.lock";
constexpr const char* kTmpPrefix = ".run-";

}  // namespace

bool is_run_output(const std::string& name) {
  return std::find(kOutputs.begin(), kOutputs.end(), name) != kOutputs.end();
}

RunFolder::RunFolder(const std::string& dir) : dir_(dir) {
  fs::create_directories(dir_);
  const std::string lock = dir_ + "/" + kLock;
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw InputError(dir_, "--out", "cannot create the lock file " + lock);
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError(dir_, "--out",
                     "another run is writing to this folder (locked: " + lock +
                         "); wait for it or choose another --out");
  }
  // Holding the lock, any temporary folder here is a killed run's.
  for (const fs::directory_entry& e : fs::directory_iterator(dir_))
    if (e.path().filename().string().rfind(kTmpPrefix, 0) == 0) fs::remove_all(e.path());
  tmp_ = dir_ + "/" + kTmpPrefix + std::to_string(::getpid());
  fs::create_directory(tmp_);
}

RunFolder::~RunFolder() {
  std::error_code ec;
  if (!tmp_.empty()) fs::remove_all(tmp_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void RunFolder::commit() {
  for (const char* name : kOutputs) fs::remove_all(fs::path(dir_) / name);
  const fs::path summary = fs::path(tmp_) / "summary.json";
  for (const fs::directory_entry& e : fs::directory_iterator(tmp_))
    if (e.path() != summary) fs::rename(e.path(), fs::path(dir_) / e.path().filename());
  if (fs::exists(summary)) fs::rename(summary, fs::path(dir_) / "summary.json");
  fs::remove(tmp_);
  tmp_.clear();
}

}  // namespace stringnet
