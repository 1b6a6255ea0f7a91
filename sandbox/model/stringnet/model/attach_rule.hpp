#pragma once
// The attach rule, used by the defenders (which request only strings it allows) and by the loop
// (which rejects any other request).
#include "stringnet/model/observation.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

/// Can a string join two defenders in states a and b now? The strict rule is the paper's physical
/// one, ‖r_a − r_b‖ ≤ R̲_s and ‖v_a − v_b‖ ≤ ε [T21 §III]; the default one ‖r_a − r_b‖ ≤ the
/// attach distance [code].
inline bool may_attach(const StringParams& s, const AgentState& a, const AgentState& b) {
  const double d = distance(a.r, b.r);
  if (s.strict_attach)
    return d <= s.strict_attach_distance_or_default() &&
           distance(a.v, b.v) <= s.strict_attach_speed;
  return d <= s.attach_distance_or_default();
}

}  // namespace stringnet
