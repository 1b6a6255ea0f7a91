#pragma once
// Which side of a string barrier a point is on: the geometry behind "no attacker crosses a
// string" (`string_crossings` in summary.json, docs/outputs.md). Plain geometry on the barrier's
// polyline (World::string_polyline), no Box2D: a crossing is the side flipping between two
// consecutive observations while the point stays within the span.
#include <limits>
#include <vector>

#include "stringnet/model/vec2.hpp"

namespace stringnet::physics {

struct BarrierSide {
  /// +1 left of the direction p_0 → p_N, −1 right; 0 when the closest point of the polyline is
  /// one of its two ends (the point is beyond the span, e.g. going round an end defender).
  int side = 0;
  /// Distance from the point to the polyline [m].
  double distance = std::numeric_limits<double>::infinity();
};

/// The side of x relative to the polyline p (≥ 2 points). At an interior vertex the side is taken
/// from the mean of the two adjacent unit directions (the vertex pseudo-normal), so it is
/// consistent for points near a bend.
BarrierSide barrier_side(const std::vector<Vec2>& p, Vec2 x);

/// True when a point seen at side `before` and then at side `after` crossed the barrier
/// (both within the span, on opposite sides).
constexpr bool crossed(int before, int after) { return before * after < 0; }

}  // namespace stringnet::physics
