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

/// string_cycles memoised on the string graph: the strings change a few times per run, the
/// positions every tick. The memo is a pure function of the last graph asked for, so copying a
/// cache (a controller's clone()) gives the same answers.
class StringCycleCache {
 public:
  /// string_cycles(strings, num_defenders), recomputed only when either differs from the last
  /// call. The reference is valid until the next call.
  const std::vector<std::vector<int>>& cycles(const std::vector<StringLink>& strings,
                                              int num_defenders);

 private:
  bool valid_ = false;
  std::vector<StringLink> strings_;
  int num_defenders_ = 0;
  std::vector<std::vector<int>> cycles_;
};

/// The polygon of a net: its defenders' positions in cycle order (written into `out`, reusing its
/// storage).
void net_polygon(const std::vector<int>& net, const std::vector<AgentState>& defenders,
                 std::vector<Vec2>& out);

/// Even-odd point-in-polygon test.
bool inside_polygon(Vec2 p, const std::vector<Vec2>& polygon);

}  // namespace stringnet
