// Background PNG writer with a bounded queue (png_writer.hpp).
#include "stringnet/render/png_writer.hpp"

#include <utility>

namespace stringnet::render {

PngWriter::PngWriter(PngOptions options, std::size_t capacity, int threads)
    : options_(options), capacity_(capacity < 1 ? 1 : capacity) {
  for (int i = 0; i < (threads < 1 ? 1 : threads); ++i) workers_.emplace_back([this] { work(); });
}

PngWriter::~PngWriter() {
  {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
    stop_ = true;
  }
  not_empty_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void PngWriter::write(std::filesystem::path path, Image image) {
  std::unique_lock lock(mutex_);
  not_full_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back({std::move(path), std::move(image)});
  lock.unlock();
  not_empty_.notify_one();
}

void PngWriter::flush() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
  if (error_) std::rethrow_exception(error_);
}

Image PngWriter::recycled() {
  std::lock_guard lock(mutex_);
  if (spare_.empty()) return {};
  Image img = std::move(spare_.back());
  spare_.pop_back();
  return img;
}

std::size_t PngWriter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void PngWriter::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      not_empty_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stop_ and nothing left
      job = std::move(queue_.front());
      queue_.pop_front();
      ++busy_;
    }
    not_full_.notify_one();
    std::exception_ptr err;
    try {
      write_png(job.path, job.image, options_);
    } catch (...) {
      err = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      --busy_;
      if (err && !error_) error_ = err;
      if (!err) ++written_;
      if (spare_.size() < capacity_ + workers_.size()) spare_.push_back(std::move(job.image));
    }
    not_full_.notify_all();
    idle_.notify_all();
  }
}

}  // namespace stringnet::render
