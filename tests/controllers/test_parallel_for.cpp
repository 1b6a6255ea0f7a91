// The fixed thread pool of chunked loops (controllers/parallel_for.hpp): the chunks cover the
// range in order, each once, on the pool's threads; errors reach the caller; copies have threads
// of their own; bad counts are refused.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "stringnet/controllers/parallel_for.hpp"

using namespace stringnet;

TEST_CASE("the chunks are contiguous, in order and cover the range", "[parallel_for]") {
  for (const int t : {1, 2, 3, 7, 64})
    for (const std::size_t n : {0u, 1u, 2u, 5u, 63u, 64u, 65u, 1000u}) {
      std::size_t next = 0;
      for (int c = 0; c < t; ++c) {
        const auto [begin, end] = ParallelFor::chunk(n, t, c);
        CHECK(begin == next);
        CHECK(end >= begin);
        CHECK(end - begin <= n / static_cast<std::size_t>(t) + 1);
        next = end;
      }
      CHECK(next == n);
    }
}

TEST_CASE("run() calls every chunk once, on its own thread, and returns when all are done",
          "[parallel_for]") {
  for (const int t : {1, 2, 3, 8}) {
    ParallelFor pool(t);
    CHECK(pool.threads() == t);
    for (int loop = 0; loop < 200; ++loop) {  // the same workers, loop after loop
      const std::size_t n = 37 + static_cast<std::size_t>(loop % 5);
      std::vector<int> hits(n, 0);
      std::vector<std::thread::id> who(static_cast<std::size_t>(t));
      std::vector<std::pair<std::size_t, std::size_t>> ranges(static_cast<std::size_t>(t));
      std::atomic<int> calls{0};
      // No assertion inside the chunks (Catch2's are not thread-safe): each writes its own slots.
      pool.run(n, [&](int c, std::size_t begin, std::size_t end) {
        ++calls;
        who[static_cast<std::size_t>(c)] = std::this_thread::get_id();
        ranges[static_cast<std::size_t>(c)] = {begin, end};
        for (std::size_t i = begin; i < end; ++i) ++hits[i];
      });
      REQUIRE(calls == t);
      for (int c = 0; c < t; ++c)
        CHECK(ranges[static_cast<std::size_t>(c)] == ParallelFor::chunk(n, t, c));
      for (const int h : hits) REQUIRE(h == 1);
      CHECK(who[0] == std::this_thread::get_id());  // chunk 0 on the caller
      for (int c = 1; c < t; ++c) CHECK(who[static_cast<std::size_t>(c)] != who[0]);
    }
  }
}

TEST_CASE("an exception of a chunk reaches the caller after every chunk returned",
          "[parallel_for]") {
  ParallelFor pool(3);
  std::atomic<int> done{0};
  CHECK_THROWS_WITH(pool.run(30,
                             [&](int c, std::size_t, std::size_t) {
                               ++done;
                               if (c == 2) throw std::runtime_error("chunk 2");
                             }),
                    "chunk 2");
  CHECK(done == 3);
  // The pool still works.
  std::atomic<int> sum{0};
  pool.run(30,
           [&](int, std::size_t begin, std::size_t end) { sum += static_cast<int>(end - begin); });
  CHECK(sum == 30);
}

TEST_CASE("a copy has threads of its own; bad counts are refused", "[parallel_for]") {
  ParallelFor a(2);
  ParallelFor b = a;  // NOLINT(performance-unnecessary-copy-initialization): the copy is tested
  CHECK(b.threads() == 2);
  std::thread::id wa, wb;
  a.run(2, [&](int c, std::size_t, std::size_t) {
    if (c == 1) wa = std::this_thread::get_id();
  });
  b.run(2, [&](int c, std::size_t, std::size_t) {
    if (c == 1) wb = std::this_thread::get_id();
  });
  CHECK(wa != wb);
  ParallelFor moved = std::move(a);
  CHECK(moved.threads() == 2);
  CHECK_THROWS_AS(ParallelFor(0), std::invalid_argument);
  CHECK_THROWS_AS(ParallelFor(-1), std::invalid_argument);
  CHECK_THROWS_AS(ParallelFor(ParallelFor::kMaxThreads + 1), std::invalid_argument);
  CHECK_NOTHROW(ParallelFor(ParallelFor::kMaxThreads));
}
