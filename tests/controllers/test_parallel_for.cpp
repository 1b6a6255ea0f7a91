// The fixed thread pool of loops in blocks (controllers/parallel_for.hpp): the blocks cover the
// range in order, each runs once, on the pool's threads; errors reach the caller; copies have
// threads of their own; bad counts are refused.
#include <catch2/catch.hpp>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "stringnet/controllers/parallel_for.hpp"

using namespace stringnet;

TEST_CASE("the blocks are contiguous, in order and cover the range", "[parallel_for]") {
  for (const int m : {1, 2, 3, 7, 64, 256})
    for (const std::size_t n : {0u, 1u, 2u, 5u, 63u, 64u, 65u, 1000u}) {
      std::size_t next = 0;
      for (int b = 0; b < m; ++b) {
        const auto [begin, end] = ParallelFor::chunk(n, m, b);
        CHECK(begin == next);
        CHECK(end >= begin);
        CHECK(end - begin <= n / static_cast<std::size_t>(m) + 1);
        next = end;
      }
      CHECK(next == n);
    }
  CHECK(ParallelFor(1).blocks() == 1);
  CHECK(ParallelFor(3).blocks() == 3 * ParallelFor::kBlocksPerThread);
}

TEST_CASE("run() calls every block once, on the pool's threads, and returns when all are done",
          "[parallel_for]") {
  for (const int t : {1, 2, 3, 8}) {
    ParallelFor pool(t);
    CHECK(pool.threads() == t);
    const int m = pool.blocks();
    std::set<std::thread::id> workers;        // over all loops
    for (int loop = 0; loop < 200; ++loop) {  // the same workers, loop after loop
      const std::size_t n = 37 + static_cast<std::size_t>(loop % 5);
      std::vector<int> hits(n, 0);
      std::vector<std::pair<std::size_t, std::size_t>> ranges(static_cast<std::size_t>(m));
      std::vector<int> runs(static_cast<std::size_t>(m), 0);
      std::vector<std::pair<int, std::thread::id>> who;
      std::mutex who_mutex;
      // No assertion inside the blocks (Catch2's are not thread-safe): each writes its own slots.
      pool.run(n, [&](int thread, int block, std::size_t begin, std::size_t end) {
        ++runs[static_cast<std::size_t>(block)];
        ranges[static_cast<std::size_t>(block)] = {begin, end};
        for (std::size_t i = begin; i < end; ++i) ++hits[i];
        const std::lock_guard<std::mutex> lock(who_mutex);
        who.emplace_back(thread, std::this_thread::get_id());
      });
      for (int b = 0; b < m; ++b) {
        CHECK(runs[static_cast<std::size_t>(b)] == 1);
        CHECK(ranges[static_cast<std::size_t>(b)] == ParallelFor::chunk(n, m, b));
      }
      for (const int h : hits) REQUIRE(h == 1);
      for (const auto& [thread, id] : who) {
        REQUIRE(thread >= 0);
        REQUIRE(thread < t);
        CHECK((thread == 0) == (id == std::this_thread::get_id()));  // 0: the caller
        if (thread > 0) workers.insert(id);
      }
    }
    CHECK(workers.size() <= static_cast<std::size_t>(t - 1));
  }
}

TEST_CASE("an exception of a block reaches the caller after every block returned",
          "[parallel_for]") {
  ParallelFor pool(3);
  std::atomic<int> done{0};
  CHECK_THROWS_WITH(pool.run(30,
                             [&](int, int block, std::size_t, std::size_t) {
                               ++done;
                               if (block == 5 || block == 2)
                                 throw std::runtime_error("block " + std::to_string(block));
                             }),
                    "block 2");
  CHECK(done == pool.blocks());
  // The pool still works.
  std::atomic<int> sum{0};
  pool.run(30, [&](int, int, std::size_t begin, std::size_t end) {
    sum += static_cast<int>(end - begin);
  });
  CHECK(sum == 30);
}

TEST_CASE("a copy has threads of its own; bad counts are refused", "[parallel_for]") {
  ParallelFor a(2);
  ParallelFor b = a;  // NOLINT(performance-unnecessary-copy-initialization): the copy is tested
  CHECK(b.threads() == 2);
  std::set<std::thread::id> ia, ib;
  std::mutex mu;
  for (int loop = 0; loop < 50; ++loop) {
    a.run(64, [&](int thread, int, std::size_t, std::size_t) {
      const std::lock_guard<std::mutex> lock(mu);
      if (thread == 1) ia.insert(std::this_thread::get_id());
    });
    b.run(64, [&](int thread, int, std::size_t, std::size_t) {
      const std::lock_guard<std::mutex> lock(mu);
      if (thread == 1) ib.insert(std::this_thread::get_id());
    });
  }
  CHECK(ia.size() <= 1);
  CHECK(ib.size() <= 1);
  for (const std::thread::id id : ia) CHECK(ib.count(id) == 0);
  ParallelFor moved = std::move(a);
  CHECK(moved.threads() == 2);
  CHECK_THROWS_AS(ParallelFor(0), std::invalid_argument);
  CHECK_THROWS_AS(ParallelFor(-1), std::invalid_argument);
  CHECK_THROWS_AS(ParallelFor(ParallelFor::kMaxThreads + 1), std::invalid_argument);
  CHECK_NOTHROW(ParallelFor(ParallelFor::kMaxThreads));
}
