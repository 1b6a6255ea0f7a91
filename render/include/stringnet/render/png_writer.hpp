#pragma once
// A background PNG writer: frames are encoded and written on worker threads, through a bounded
// queue (write() blocks when it is full: back-pressure instead of unbounded memory).
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "stringnet/render/image.hpp"
#include "stringnet/render/png_io.hpp"

namespace stringnet::render {

class PngWriter {
 public:
  /// `capacity`: frames that may wait in the queue; `threads`: encoding threads (≥ 1).
  explicit PngWriter(PngOptions options = {}, std::size_t capacity = 4, int threads = 1);
  /// Flushes (errors are dropped here; call flush() to see them).
  ~PngWriter();
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  /// Queues `image` for `path` (temporary name, then rename). Blocks while the queue is full.
  /// Rethrows the first error a worker met.
  void write(std::filesystem::path path, Image image);
  /// Waits until every queued frame is on disk; rethrows the first error a worker met.
  void flush();
  /// A spent image buffer to reuse (saves an allocation per frame), or an empty image.
  Image recycled();
  std::size_t written() const;

 private:
  struct Job {
    std::filesystem::path path;
    Image image;
  };
  void work();

  PngOptions options_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_, not_full_, idle_;
  std::deque<Job> queue_;
  std::vector<Image> spare_;
  std::size_t busy_ = 0;
  std::size_t written_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace stringnet::render
