#pragma once
// The closed nets of a string graph and the point-in-net test, shared by the attackers'
// in-net behaviour and the loop's "herded" decision.
#include <vector>

#include "stringnet/model/observation.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

/// The closed nets of a string graph: the fundamental cycles of its spanning forest, each as the
/// defender ids in cycle order. A point is enclosed by the strings iff it is inside (even-odd) one
/// of them: every bounded face is a sum (mod 2) of fundamental cycles, so a point inside a face
/// is inside an odd number of them.
std::vector<std::vector<int>> string_cycles(const std::vector<StringLink>& strings,
                                            int num_defenders);

/// Even-odd point-in-polygon test.
bool inside_polygon(Vec2 p, const std::vector<Vec2>& polygon);

}  // namespace stringnet
