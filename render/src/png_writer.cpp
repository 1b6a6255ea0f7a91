// Background PNG writer with a bounded queue (png_writer.hpp).
#include "png_writer.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace stringnet::render {

struct PngWriter::Pool {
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

PngWriter::PngWriter(PngOptions options, std::size_t capacity, int threads)
    : pool_(std::make_unique<Pool>()) {
  Pool& p = *pool_;
  p.options_ = options;
  p.capacity_ = capacity < 1 ? 1 : capacity;
  for (int i = 0; i < (threads < 1 ? 1 : threads); ++i) p.workers_.emplace_back([&p] { p.work(); });
}

PngWriter::~PngWriter() {
  Pool& p = *pool_;
  {
    std::unique_lock lock(p.mutex_);
    p.idle_.wait(lock, [&] { return p.queue_.empty() && p.busy_ == 0; });
    p.stop_ = true;
  }
  p.not_empty_.notify_all();
  for (std::thread& t : p.workers_) t.join();
}

void PngWriter::write(std::filesystem::path path, Image image) {
  Pool& p = *pool_;
  std::unique_lock lock(p.mutex_);
  p.not_full_.wait(lock, [&] { return p.queue_.size() < p.capacity_ || p.error_; });
  if (p.error_) std::rethrow_exception(p.error_);
  p.queue_.push_back({std::move(path), std::move(image)});
  lock.unlock();
  p.not_empty_.notify_one();
}

void PngWriter::flush() {
  Pool& p = *pool_;
  std::unique_lock lock(p.mutex_);
  p.idle_.wait(lock, [&] { return p.queue_.empty() && p.busy_ == 0; });
  if (p.error_) std::rethrow_exception(p.error_);
}

Image PngWriter::recycled() {
  Pool& p = *pool_;
  std::lock_guard lock(p.mutex_);
  if (p.spare_.empty()) return {};
  Image img = std::move(p.spare_.back());
  p.spare_.pop_back();
  return img;
}

std::size_t PngWriter::written() const {
  std::lock_guard lock(pool_->mutex_);
  return pool_->written_;
}

void PngWriter::Pool::work() {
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
