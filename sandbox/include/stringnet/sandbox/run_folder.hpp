#pragma once
// A run's folder DIR (docs/outputs.md "Faults"). The run holds a lock on DIR/.stringnet.lock
// (flock) from start to end, so a second run into DIR stops at once (InputError: exit 2). It
// writes into the temporary folder DIR/.run-PID (inside DIR: the same file system, so the files
// move by rename); commit() then removes the previous run's outputs from DIR (summary.json
// first) and moves the new ones in (summary.json last). Until commit DIR holds the previous run
// untouched; after it, only this run's outputs and the user's own files. A temporary folder left
// by a killed run is removed by the next run into DIR.
#include <string>

namespace stringnet {

/// True for the names of the files and folders a run writes into its folder (summary.json,
/// trajectory.csv, frames, video.mp4, ...).
bool is_run_output(const std::string& name);

class RunFolder {
 public:
  /// Creates DIR (and parents), takes the lock, makes the temporary folder.
  explicit RunFolder(const std::string& dir);
  /// Removes the temporary folder (what an uncommitted run wrote) and releases the lock.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// Where the run writes its outputs until commit().
  const std::string& path() const { return tmp_; }
  /// Replaces the previous run's outputs in DIR with the temporary folder's.
  void commit();

 private:
  std::string dir_, tmp_;
  int lock_fd_ = -1;
};

}  // namespace stringnet
