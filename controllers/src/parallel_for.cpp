// The fixed thread pool of a loop in blocks (controllers/parallel_for.hpp).
#include "stringnet/controllers/parallel_for.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace stringnet {

namespace {

// Calls ready() until it holds or kSpinMicroseconds have passed: a thread that waits for what
// another core will do within a tick waits awake. Asleep on a condition variable it would be
// woken by the kernel, which on a virtual machine can take longer than a block (a halted virtual
// CPU is rescheduled by the host).
template <class Ready>
void spin_until(Ready&& ready) {
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::microseconds(ParallelFor::kSpinMicroseconds);
  for (;;) {
    for (int k = 0; k < 64; ++k) {  // the clock is read once per 64 pauses
      if (ready()) return;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    if (std::chrono::steady_clock::now() >= until) return;
  }
}

}  // namespace

// The loop's description and its counters are guarded by one mutex; a thread takes the next block
// under it and runs the block outside it. The caller returns only when every block has completed,
// so a worker that wakes late finds no block left and touches nothing of a finished loop. The
// workers and the caller first wait awake (spin_until reads the counters, atomics written under
// the mutex), then asleep; the caller wakes the workers through the condition variable only when
// one sleeps.
struct ParallelFor::Workers {
  std::mutex m;
  std::condition_variable start, done;
  std::atomic<std::uint64_t> generation{0};  // loops started
  int sleeping = 0;                          // workers waiting on `start`
  std::atomic<bool> stop{false};
  BlockFn fn = nullptr;
  void* body = nullptr;
  std::size_t n = 0;
  int blocks = 1;
  int next = 0;                            // the next block to take
  std::atomic<int> completed{0};           // blocks returned
  std::vector<std::exception_ptr> errors;  // per block, of the current loop
  std::vector<std::thread> pool;

  explicit Workers(int threads, int block_count) : blocks(block_count) {
    errors.resize(static_cast<std::size_t>(block_count));
    pool.reserve(static_cast<std::size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) pool.emplace_back([this, t] { work(t); });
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

  /// Takes and runs blocks of the current loop until none is left (`lock` held on entry and on
  /// return).
  void take_blocks(int thread, std::unique_lock<std::mutex>& lock) {
    while (next < blocks) {
      const int b = next++;
      const BlockFn f = fn;
      void* const arg = body;
      const auto [begin, end] = chunk(n, blocks, b);
      lock.unlock();
      std::exception_ptr error;
      try {
        f(arg, thread, b, begin, end);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      errors[static_cast<std::size_t>(b)] = error;
      if (++completed == blocks) done.notify_one();
    }
  }

  void work(int thread) {
    std::uint64_t seen = 0;
    for (;;) {
      spin_until([&] { return stop || generation != seen; });
      std::unique_lock<std::mutex> lock(m);
      ++sleeping;
      start.wait(lock, [&] { return stop || generation != seen; });
      --sleeping;
      if (stop) return;
      seen = generation;
      take_blocks(thread, lock);
    }
  }
};

ParallelFor::ParallelFor(int threads) : threads_(threads) {
  if (!accepts(threads))
    throw std::invalid_argument("threads: must be 1.." + std::to_string(kMaxThreads) + ", got " +
                                std::to_string(threads));
  if (threads > 1) workers_ = std::make_unique<Workers>(threads, blocks());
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

std::pair<std::size_t, std::size_t> ParallelFor::chunk(std::size_t n, int blocks, int b) {
  const auto m = static_cast<std::size_t>(blocks);
  const auto k = static_cast<std::size_t>(b);
  return {n * k / m, n * (k + 1) / m};
}

void ParallelFor::run_blocks(std::size_t n, BlockFn fn, void* body) {
  if (!workers_) {
    fn(body, 0, 0, 0, n);
    return;
  }
  Workers& w = *workers_;
  std::unique_lock<std::mutex> lock(w.m);
  w.fn = fn;
  w.body = body;
  w.n = n;
  w.next = 0;
  w.completed = 0;
  ++w.generation;
  const bool wake = w.sleeping > 0;
  lock.unlock();
  if (wake) w.start.notify_all();
  lock.lock();
  w.take_blocks(0, lock);
  if (w.completed != w.blocks) {
    lock.unlock();
    spin_until([&] { return w.completed == w.blocks; });
    lock.lock();
  }
  w.done.wait(lock, [&] { return w.completed == w.blocks; });
  std::exception_ptr first;
  for (std::exception_ptr& e : w.errors) {
    if (!first) first = e;
    e = nullptr;
  }
  lock.unlock();
  if (first) std::rethrow_exception(first);
}

}  // namespace stringnet
