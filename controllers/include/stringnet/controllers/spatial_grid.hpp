// A uniform grid (cell list) over axis-aligned boxes, rebuilt every tick: the candidates of the
// neighbour terms and checks without a pass over every pair (plain data, no Box2D).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "stringnet/model/vec2.hpp"

namespace stringnet {

/// Each item is listed in every cell its box [lo, hi] overlaps (a point is a box of size zero).
/// query(lo, hi) lists, ascending and once each, the items listed in the cells the query box
/// overlaps: a superset of the items whose boxes overlap it (the cell of a coordinate is
/// floor(x / cell), monotone in x), so a caller that keeps its own exact cull and walks the
/// candidates in ascending id sums the same terms in the same order as a pass over all items.
/// With few items (kAllItems or fewer) every query lists them all: below that a pass over all is
/// cheaper than the cells.
class SpatialGrid {
 public:
  static constexpr std::size_t kAllItems = 48;
  /// Starts a grid of square cells of side `cell` [m] (> 0).
  void reset(double cell) {
    cell_ = cell;
    entries_.clear();
    ids_.clear();
  }
  /// Inserts item `id`; the ids must be inserted in ascending order.
  void insert(int id, Vec2 lo, Vec2 hi) {
    ids_.push_back(id);
    const std::int64_t x0 = index(lo.x), x1 = index(hi.x);
    const std::int64_t y0 = index(lo.y), y1 = index(hi.y);
    for (std::int64_t cx = x0; cx <= x1; ++cx)
      for (std::int64_t cy = y0; cy <= y1; ++cy) entries_.push_back(Entry{cx, cy, id});
  }
  void insert(int id, Vec2 p) { insert(id, p, p); }
  /// Sorts the cells; call after the inserts and before the queries.
  void finish() {
    if (ids_.size() <= kAllItems) return;
    std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
      return a.cx != b.cx ? a.cx < b.cx : (a.cy != b.cy ? a.cy < b.cy : a.id < b.id);
    });
  }
  /// The candidates for the box [lo, hi], ascending (valid until the next query or reset).
  const std::vector<int>& query(Vec2 lo, Vec2 hi) {
    if (ids_.size() <= kAllItems) return ids_;
    std::vector<int>& out = found_;
    out.clear();
    const std::int64_t x0 = index(lo.x), x1 = index(hi.x);
    const std::int64_t y0 = index(lo.y), y1 = index(hi.y);
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      // The entries of one column with cy in [y0, y1] are contiguous.
      auto it = std::lower_bound(
          entries_.begin(), entries_.end(), Entry{cx, y0, -1},
          [](const Entry& a, const Entry& b) { return a.cx != b.cx ? a.cx < b.cx : a.cy < b.cy; });
      for (; it != entries_.end() && it->cx == cx && it->cy <= y1; ++it) out.push_back(it->id);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  struct Entry {
    std::int64_t cx, cy;
    int id;
  };
  /// The cell of a coordinate, clamped so that far coordinates share the end cells (NaN: the
  /// lowest).
  std::int64_t index(double x) const {
    constexpr double kMaxCell = 1e15;
    const double c = std::floor(x / cell_);
    return static_cast<std::int64_t>(c >= -kMaxCell ? std::min(c, kMaxCell) : -kMaxCell);
  }
  double cell_ = 1.0;
  std::vector<Entry> entries_;
  std::vector<int> ids_;    // the items, ascending
  std::vector<int> found_;  // the last query's candidates
};

}  // namespace stringnet
