#pragma once
// A small fixed pool of threads that runs a loop over an index range in contiguous chunks, one
// chunk per thread (plain data, std::thread only). The workers are started once, by the
// constructor, and wait between loops; the calling thread runs chunk 0 itself. The chunks depend
// only on the range and the thread count, so a loop whose iterations write only their own results
// computes the same values with any number of threads.
#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>

namespace stringnet {

class ParallelFor {
 public:
  static constexpr int kMaxThreads = 64;

  /// A pool of `threads` (1..kMaxThreads; else std::invalid_argument): threads − 1 workers.
  explicit ParallelFor(int threads = 1);
  /// A copy has its own workers, as many (a copied controller never shares threads).
  ParallelFor(const ParallelFor& other);
  ParallelFor& operator=(const ParallelFor& other);
  ParallelFor(ParallelFor&& other) noexcept;
  ParallelFor& operator=(ParallelFor&& other) noexcept;
  ~ParallelFor();

  int threads() const { return threads_; }

  /// Chunk c (0 ≤ c < threads) of [0, n): [⌊n c / threads⌋, ⌊n (c + 1) / threads⌋).
  static std::pair<std::size_t, std::size_t> chunk(std::size_t n, int threads, int c);

  /// Calls body(c, begin, end) once for every chunk c of [0, n) (empty chunks included), chunk 0
  /// on the calling thread and chunk c on worker c, and returns when all have returned. An
  /// exception thrown by a chunk is rethrown here (the first by chunk number) after all returned.
  /// Not reentrant: one loop at a time per pool.
  template <class Body>
  void run(std::size_t n, Body&& body) {
    using B = std::remove_reference_t<Body>;
    run_chunks(
        n,
        [](void* f, int c, std::size_t begin, std::size_t end) {
          (*static_cast<B*>(f))(c, begin, end);
        },
        const_cast<void*>(static_cast<const void*>(std::addressof(body))));
  }

 private:
  using ChunkFn = void (*)(void*, int, std::size_t, std::size_t);
  void run_chunks(std::size_t n, ChunkFn fn, void* body);
  struct Workers;
  int threads_ = 1;
  std::unique_ptr<Workers> workers_;  // null with one thread
};

}  // namespace stringnet
