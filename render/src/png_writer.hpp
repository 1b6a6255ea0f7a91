#pragma once
// A background PNG writer: frames are encoded and written on worker threads, through a bounded
// queue (write() blocks when it is full: back-pressure instead of unbounded memory).
#include <cstddef>
#include <filesystem>
#include <memory>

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
  struct Pool;  // the queue and the worker threads (png_writer.cpp)
  std::unique_ptr<Pool> pool_;
};

}  // namespace stringnet::render
