// The fixed thread pool of a chunked loop (controllers/parallel_for.hpp).
#include "stringnet/controllers/parallel_for.hpp"

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace stringnet {

// The workers wait for a new loop (generation), run their chunk, and the last to finish wakes the
// caller. One mutex guards the loop's description and the counters.
struct ParallelFor::Workers {
  std::mutex m;
  std::condition_variable start, done;
  std::uint64_t generation = 0;  // loops started
  int pending = 0;               // workers still running the current loop
  bool stop = false;
  ChunkFn fn = nullptr;
  void* body = nullptr;
  std::size_t n = 0;
  int count = 1;                           // chunks (the workers and the caller)
  std::vector<std::exception_ptr> errors;  // per chunk, of the current loop
  std::vector<std::thread> pool;

  explicit Workers(int chunks) : count(chunks) {
    errors.resize(static_cast<std::size_t>(chunks));
    pool.reserve(static_cast<std::size_t>(chunks - 1));
    for (int c = 1; c < chunks; ++c) pool.emplace_back([this, c] { work(c); });
  }
  ~Workers() {
    {
      const std::lock_guard<std::mutex> lock(m);
      stop = true;
    }
    start.notify_all();
    for (std::thread& t : pool) t.join();
  }
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;
  Workers(Workers&&) = delete;
  Workers& operator=(Workers&&) = delete;

  void work(int c) {
    std::uint64_t seen = 0;
    for (;;) {
      std::unique_lock<std::mutex> lock(m);
      start.wait(lock, [&] { return stop || generation != seen; });
      if (stop) return;
      seen = generation;
      const ChunkFn f = fn;
      void* const b = body;
      const auto [begin, end] = chunk(n, count, c);
      lock.unlock();
      std::exception_ptr error;
      try {
        f(b, c, begin, end);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      errors[static_cast<std::size_t>(c)] = error;
      if (--pending == 0) done.notify_one();
    }
  }
};

ParallelFor::ParallelFor(int threads) : threads_(threads) {
  if (threads < 1 || threads > kMaxThreads)
    throw std::invalid_argument("threads: must be 1.." + std::to_string(kMaxThreads) + ", got " +
                                std::to_string(threads));
  if (threads > 1) workers_ = std::make_unique<Workers>(threads);
}

ParallelFor::ParallelFor(const ParallelFor& other) : ParallelFor(other.threads_) {}

ParallelFor& ParallelFor::operator=(const ParallelFor& other) {
  if (this != &other) *this = ParallelFor(other.threads_);
  return *this;
}

ParallelFor::ParallelFor(ParallelFor&& other) noexcept
    : threads_(other.threads_), workers_(std::move(other.workers_)) {
  other.threads_ = 1;
}

ParallelFor& ParallelFor::operator=(ParallelFor&& other) noexcept {
  if (this != &other) {
    workers_ = std::move(other.workers_);
    threads_ = other.threads_;
    other.threads_ = 1;
  }
  return *this;
}

ParallelFor::~ParallelFor() = default;

std::pair<std::size_t, std::size_t> ParallelFor::chunk(std::size_t n, int threads, int c) {
  const auto t = static_cast<std::size_t>(threads);
  const auto k = static_cast<std::size_t>(c);
  return {n * k / t, n * (k + 1) / t};
}

void ParallelFor::run_chunks(std::size_t n, ChunkFn fn, void* body) {
  if (!workers_) {
    fn(body, 0, 0, n);
    return;
  }
  Workers& w = *workers_;
  {
    const std::lock_guard<std::mutex> lock(w.m);
    w.fn = fn;
    w.body = body;
    w.n = n;
    w.pending = threads_ - 1;
    ++w.generation;
  }
  w.start.notify_all();
  std::exception_ptr first;
  try {
    const auto [begin, end] = chunk(n, threads_, 0);
    fn(body, 0, begin, end);
  } catch (...) {
    first = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(w.m);
  w.done.wait(lock, [&] { return w.pending == 0; });
  for (std::size_t c = 1; c < w.errors.size() && !first; ++c) first = w.errors[c];
  for (std::exception_ptr& e : w.errors) e = nullptr;
  lock.unlock();
  if (first) std::rethrow_exception(first);
}

}  // namespace stringnet
