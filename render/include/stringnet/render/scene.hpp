#pragma once
// The paper scene: turns a scenario and a snapshot into a draw list (no OpenGL involved).
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/snapshot.hpp"
#include "stringnet/render/camera.hpp"
#include "stringnet/render/draw_list.hpp"
#include "stringnet/render/style.hpp"
#include "stringnet/render/trails.hpp"

namespace stringnet::render {

/// Builds the frame of `snapshot`: safe areas and P (filled discs, dark outlines, labels
/// "P", "S1", "S2", ...), fading trails, each identified swarm's red dashed circle, strings
/// (wide blue strokes with white dashes), defenders and attackers (discs of at least
/// style.agent_min_radius_px), then the overlay: time and each group's phase (top left), a
/// scale bar (bottom left) and a legend (bottom right). The view is camera.view().
DrawList build_draw_list(const Scenario& scenario, const Snapshot& snapshot, const Style& style,
                         const Camera& camera, const Trails& trails);

/// The largest "nice" length (1, 2 or 5 × 10^k) not above `max_length` (> 0).
double nice_length(double max_length);

/// "12 m", "200 m", "1 km", "2.5 km"... (for the scale bar).
std::string format_length(double meters);

}  // namespace stringnet::render
