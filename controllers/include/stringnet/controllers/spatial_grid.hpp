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
/// candidates(lo, hi) lists the items listed in the cells the query box overlaps: a superset of
/// the items whose boxes overlap it (the cell of a coordinate is floor(x / cell), monotone in x),
/// cell by cell, ascending within a cell, an item once per cell (a point item once). query(lo, hi)
/// lists the same items ascending and once each, so a caller that keeps its own exact cull and
/// walks them in order sums the same terms in the same order as a pass over all items; a caller
/// that sorts what survives its cull (or takes a minimum) can walk candidates() instead.
/// With few items (kAllItems or fewer) every query lists them all: below that a pass over all is
/// cheaper than the cells.
///
/// The entries are sorted into buckets by a counting sort (stable: ascending ids within a
/// bucket): one bucket per cell of the items' extent, column by column, when the extent has at
/// most kDenseCells cells per entry (a column's cells are then one run of entries), else the cells
/// hashed into twice as many buckets as entries. Building is O(entries) and a query O(cells of the
/// box + their entries), whatever the extent of the items.
class SpatialGrid {
 public:
  static constexpr std::size_t kAllItems = 48;
  static constexpr std::int64_t kDenseCells = 4;
  /// Starts a grid of square cells of side `cell` [m] (> 0).
  void reset(double cell) {
    cell_ = cell;
    entries_.clear();
    ids_.clear();
    lo_ = {INT64_MAX, INT64_MAX};
    hi_ = {INT64_MIN, INT64_MIN};
  }
  /// Inserts item `id`; the ids must be inserted in ascending order.
  void insert(int id, Vec2 lo, Vec2 hi) {
    const Cell a = cell_of(lo), b = cell_of(hi);
    add_item(id, a, b);
    for (std::int64_t cx = a.x; cx <= b.x; ++cx)
      for (std::int64_t cy = a.y; cy <= b.y; ++cy) entries_.push_back(Entry{{cx, cy}, id});
  }
  void insert(int id, Vec2 p) {
    const Cell c = cell_of(p);
    add_item(id, c, c);
    entries_.push_back(Entry{c, id});
  }
  /// Fills the buckets; call after the inserts and before the queries.
  void finish() {
    if (ids_.size() <= kAllItems) return;
    const auto n = static_cast<std::int64_t>(entries_.size());
    // The extent in cells, compared without overflow (the cells are clamped to ±1e15).
    const double nx = static_cast<double>(hi_.x) - static_cast<double>(lo_.x) + 1.0;
    const double ny = static_cast<double>(hi_.y) - static_cast<double>(lo_.y) + 1.0;
    dense_ = nx * ny <= static_cast<double>(kDenseCells * n);
    std::size_t buckets = 1;
    if (dense_) {
      ny_ = static_cast<std::int64_t>(ny);
      buckets = static_cast<std::size_t>(nx * ny);
    } else {
      while (buckets < 2 * entries_.size()) buckets *= 2;
      mask_ = buckets - 1;
    }
    start_.assign(buckets + 1, 0);
    for (const Entry& e : entries_) ++start_[bucket(e.cell) + 1];
    for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
    sorted_.resize(entries_.size());
    sorted_ids_.resize(entries_.size());
    fill_.assign(start_.begin(), start_.end() - 1);
    for (const Entry& e : entries_) {
      const std::size_t at = fill_[bucket(e.cell)]++;
      sorted_[at] = e;
      sorted_ids_[at] = e.id;
    }
  }
  /// The candidates for the box [lo, hi] in cell order (valid until the next query or reset).
  const std::vector<int>& candidates(Vec2 lo, Vec2 hi) { return candidates(lo, hi, found_); }
  /// The candidates for the box [lo, hi], ascending and once each (valid until the next query
  /// or reset).
  const std::vector<int>& query(Vec2 lo, Vec2 hi) { return query(lo, hi, found_); }
  /// The same lists built in the caller's buffer `out` (returned, or the grid's list of all items
  /// when there are few): a finished grid is only read, so threads may query it at once, each
  /// with its own buffer (valid until that buffer's next use or the grid's reset).
  const std::vector<int>& candidates(Vec2 lo, Vec2 hi, std::vector<int>& out) const {
    if (ids_.size() <= kAllItems) return ids_;
    out.clear();
    for_each_run(lo, hi,
                 [&](const int* first, const int* last) { out.insert(out.end(), first, last); });
    return out;
  }
  const std::vector<int>& query(Vec2 lo, Vec2 hi, std::vector<int>& out) const {
    if (ids_.size() <= kAllItems) return ids_;
    candidates(lo, hi, out);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  /// Calls f(id) for the items of candidates(lo, hi), in the same order, without a list.
  template <class F>
  void for_each_candidate(Vec2 lo, Vec2 hi, F&& f) const {
    if (ids_.size() <= kAllItems) {
      for (const int id : ids_) f(id);
      return;
    }
    for_each_run(lo, hi, [&](const int* first, const int* last) {
      for (const int* id = first; id < last; ++id) f(*id);
    });
  }

 private:
  struct Cell {
    std::int64_t x, y;
  };
  struct Entry {
    Cell cell;
    int id;
  };
  /// The cell of a coordinate, clamped so that far coordinates share the end cells (NaN: the
  /// lowest).
  std::int64_t index(double x) const {
    constexpr double kMaxCell = 1e15;
    const double c = std::floor(x / cell_);
    return static_cast<std::int64_t>(c >= -kMaxCell ? std::min(c, kMaxCell) : -kMaxCell);
  }
  Cell cell_of(Vec2 p) const { return {index(p.x), index(p.y)}; }
  /// The candidates of the box [lo, hi] (a grid with more than kAllItems items), cell by cell, as
  /// runs of ids: run(first, last) per column of dense cells, per entry of a hashed cell.
  template <class Run>
  void for_each_run(Vec2 lo, Vec2 hi, Run&& run) const {
    const Cell a = cell_of(lo), b = cell_of(hi);
    const std::int64_t x0 = std::max(a.x, lo_.x), x1 = std::min(b.x, hi_.x);
    const std::int64_t y0 = std::max(a.y, lo_.y), y1 = std::min(b.y, hi_.y);
    if (y0 > y1) return;
    const int* ids = sorted_ids_.data();
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      if (dense_) {  // the column's cells y0..y1 are one run of entries
        run(ids + start_[bucket({cx, y0})], ids + start_[bucket({cx, y1}) + 1]);
        continue;
      }
      for (std::int64_t cy = y0; cy <= y1; ++cy) {
        const std::size_t k = bucket({cx, cy});
        for (std::size_t e = start_[k]; e < start_[k + 1]; ++e)
          if (sorted_[e].cell.x == cx && sorted_[e].cell.y == cy) run(ids + e, ids + e + 1);
      }
    }
  }
  /// Records item `id`, whose box covers the cells a..b, in the extent.
  void add_item(int id, Cell a, Cell b) {
    ids_.push_back(id);
    lo_ = {std::min(lo_.x, a.x), std::min(lo_.y, a.y)};
    hi_ = {std::max(hi_.x, b.x), std::max(hi_.y, b.y)};
  }
  std::size_t bucket(Cell c) const {
    if (dense_) return static_cast<std::size_t>((c.x - lo_.x) * ny_ + (c.y - lo_.y));
    const std::uint64_t h = static_cast<std::uint64_t>(c.x) * 0x9E3779B97F4A7C15ULL ^
                            static_cast<std::uint64_t>(c.y) * 0xC2B2AE3D27D4EB4FULL;
    return static_cast<std::size_t>(h ^ (h >> 29)) & mask_;
  }
  double cell_ = 1.0;
  std::vector<Entry> entries_;      // in insertion order
  std::vector<Entry> sorted_;       // by bucket, ascending ids within one
  std::vector<int> sorted_ids_;     // sorted_[e].id (a run of ids scans 4 bytes per entry)
  std::vector<std::size_t> start_;  // sorted_[start_[b], start_[b + 1]) is bucket b
  std::vector<std::size_t> fill_;   // counting sort's cursors
  bool dense_ = false;              // a bucket per cell of the extent (else hashed cells)
  std::int64_t ny_ = 0;             // dense: the extent's cells per column
  std::size_t mask_ = 0;            // hashed: buckets − 1 (a power of two)
  Cell lo_{}, hi_{};                // the cells the items occupy, lowest and highest
  std::vector<int> ids_;            // the items, ascending
  std::vector<int> found_;          // the last query's candidates
};

}  // namespace stringnet
