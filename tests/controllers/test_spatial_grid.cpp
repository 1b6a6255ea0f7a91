// SpatialGrid: every query lists, ascending and once each, a superset of the items whose boxes
// overlap the query box (checked against a pass over all items), on the cell and all-items paths;
// candidates() lists the same items (a point item once), unsorted, and for_each_candidate() visits
// them in its order.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "stringnet/controllers/spatial_grid.hpp"

using namespace stringnet;

namespace {

struct Box {
  Vec2 lo, hi;
};

bool overlaps(const Box& a, const Box& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y;
}

}  // namespace

TEST_CASE("SpatialGrid queries hold every overlapping item, ascending, once") {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> pos(-500.0, 500.0), len(0.0, 40.0);
  for (const int n : {5, 48, 49, 400}) {
    std::vector<Box> items(static_cast<std::size_t>(n));
    SpatialGrid grid;
    grid.reset(30.0);
    for (int k = 0; k < n; ++k) {
      const Vec2 lo{pos(g), pos(g)};
      // Half points, half boxes (strings by their bounding boxes).
      const Vec2 hi = k % 2 ? lo : lo + Vec2{len(g), len(g)};
      items[static_cast<std::size_t>(k)] = {lo, hi};
      grid.insert(k, lo, hi);
    }
    grid.finish();
    for (int q = 0; q < 200; ++q) {
      const Vec2 c{pos(g), pos(g)};
      const double r = q % 3 == 0 ? 30.0 : len(g);
      const Box query{c - Vec2{r, r}, c + Vec2{r, r}};
      // candidates(): the same items, in cell order; a point item once.
      std::vector<int> cand = grid.candidates(query.lo, query.hi);
      // for_each_candidate(): the same list, visited in the same order.
      std::vector<int> visited;
      grid.for_each_candidate(query.lo, query.hi, [&](int k) { visited.push_back(k); });
      REQUIRE(visited == cand);
      for (const int k : cand)
        if (k % 2) REQUIRE(std::count(cand.begin(), cand.end(), k) == 1);
      std::sort(cand.begin(), cand.end());
      cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
      const std::vector<int> found = grid.query(query.lo, query.hi);
      REQUIRE(found == cand);
      INFO("n = " << n << ", query " << q);
      REQUIRE(std::is_sorted(found.begin(), found.end()));
      REQUIRE(std::adjacent_find(found.begin(), found.end()) == found.end());
      for (int k = 0; k < n; ++k)
        if (overlaps(items[static_cast<std::size_t>(k)], query))
          REQUIRE(std::binary_search(found.begin(), found.end(), k));
      if (n > static_cast<int>(SpatialGrid::kAllItems))  // the cells are a real cull
        REQUIRE(found.size() < static_cast<std::size_t>(n));
    }
  }
}
