#pragma once
// Insets: when the view is too wide for a net to be seen (the box of a group's defenders and
// its swarm's circle is under Style::inset_min_net_px across), the group gets a zoomed view of
// its net and swarm (when that view enlarges it at least Style::inset_min_zoom times). The insets
// sit in a row at the top of the frame, in the band CameraParams::inset_band (the groups view keeps
// its box below it), centred and right of the HUD, one per group by id; each has a title strip
// (group, phase, swarm size) over its picture.
#include <string>
#include <vector>

#include "stringnet/model/scenario.hpp"
#include "stringnet/model/snapshot.hpp"
#include "stringnet/render/camera.hpp"
#include "stringnet/render/style.hpp"

namespace stringnet::render {

struct Inset {
  int group = 0;  // GroupSnapshot::id
  Phase phase = Phase::gathering;
  View view;          // the picture: the zoomed view and its rectangle (origin, size) [px]
  Vec2 lo, hi;        // the whole inset, title strip included [px]
  std::string title;  // "D1 herding · A1 (6)"
};

/// Radius of the dashed circle drawn around an identified swarm: ρ_ac,k (between centres) plus
/// the attacker radius plus style.swarm_margin_m, so it encloses the discs [m].
double swarm_circle_radius(const Scenario& scenario, const SwarmSnapshot& swarm,
                           const Style& style);

/// The world box of a group's net: its defenders' discs and its assigned swarm's circle.
Box net_box(const Scenario& scenario, const Snapshot& snapshot, const GroupSnapshot& group,
            const Style& style);

/// The insets of a frame seen through `view` (ui scale `s`): one per group whose net_box spans
/// less than style.inset_min_net_px · s pixels and whose inset would show it at least
/// style.inset_min_zoom times larger, in a row in the top `band` share of the frame, starting
/// right of `left_px` (the HUD's right edge), by group id. Empty when style.insets is false.
std::vector<Inset> plan_insets(const Scenario& scenario, const Snapshot& snapshot, const View& view,
                               const Style& style, double s, double band, double left_px);

}  // namespace stringnet::render
