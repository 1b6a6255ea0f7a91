#pragma once
// A small fixed pool of threads that runs a loop over an index range in contiguous blocks (plain
// data, std::thread only). The workers are started once, by the constructor, and wait for the
// next loop awake for kSpinMicroseconds, then asleep. The range is cut into a fixed number of
// blocks (kBlocksPerThread per thread; one block with one thread), which the calling thread and the
// workers take in turn until none is left, so a worker that the machine's load keeps off a core
// delays a loop by one block at most. The blocks depend only on the range and the thread count,
// never on which thread runs which: a loop whose iterations write only their own results (and whose
// blocks write their own lists, joined in block order) computes the same values with any number of
// threads.
#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>

namespace stringnet {

class ParallelFor {
 public:
  static constexpr int kMaxThreads = 64;
  static constexpr int kBlocksPerThread = 4;
  /// How long a worker waits awake for the next loop, and the caller for the last block, before
  /// it sleeps [µs]: longer than a tick of 1,000 against 1,000 (about 1.3 ms), so the workers of
  /// a running simulation stay awake (a second core busy) and sleep once it stops.
  static constexpr int kSpinMicroseconds = 2000;
  /// The thread counts a pool takes: 1..kMaxThreads (the one rule the options check against).
  static constexpr bool accepts(int threads) { return threads >= 1 && threads <= kMaxThreads; }

  /// A pool of `threads` (1..kMaxThreads; else std::invalid_argument): threads − 1 workers.
  explicit ParallelFor(int threads = 1);
  /// A copy has its own workers, as many (a copied controller never shares threads).
  ParallelFor(const ParallelFor& other);
  ParallelFor& operator=(const ParallelFor& other);
  ParallelFor(ParallelFor&& other) noexcept;
  ParallelFor& operator=(ParallelFor&& other) noexcept;
  ~ParallelFor();

  int threads() const { return threads_; }
  /// The blocks of every loop: 1 with one thread, else kBlocksPerThread · threads.
  int blocks() const { return threads_ == 1 ? 1 : kBlocksPerThread * threads_; }

  /// Block b (0 ≤ b < blocks) of [0, n): [⌊n b / blocks⌋, ⌊n (b + 1) / blocks⌋).
  static std::pair<std::size_t, std::size_t> chunk(std::size_t n, int blocks, int b);

  /// Calls body(thread, block, begin, end) once for every block of [0, n) (empty blocks
  /// included), `thread` the index of the thread that runs it (0: the caller, 1..threads − 1: the
  /// workers; for per-thread scratch), and returns when every block has returned. An exception
  /// thrown by a block is rethrown here (the first by block number) after all returned. Not
  /// reentrant: one loop at a time per pool.
  template <class Body>
  void run(std::size_t n, Body&& body) {
    using B = std::remove_reference_t<Body>;
    run_blocks(
        n,
        [](void* f, int thread, int block, std::size_t begin, std::size_t end) {
          (*static_cast<B*>(f))(thread, block, begin, end);
        },
        const_cast<void*>(static_cast<const void*>(std::addressof(body))));
  }

 private:
  using BlockFn = void (*)(void*, int, int, std::size_t, std::size_t);
  void run_blocks(std::size_t n, BlockFn fn, void* body);
  struct Workers;
  int threads_ = 1;
  std::unique_ptr<Workers> workers_;  // null with one thread
};

}  // namespace stringnet
