#pragma once
// Tessellation: a draw list becomes one triangle list in pixel coordinates, in z-order (the
// painter's algorithm), ready for a single draw call. Curves are split finely enough that the
// polygon is within 0.1 px of the true circle; text becomes textured quads into the font atlas.
#include <cstdint>
#include <vector>

#include "stringnet/render/draw_list.hpp"
#include "stringnet/render/font.hpp"

namespace stringnet::render {

struct Vertex {
  float x = 0, y = 0;          // [px], origin top-left, y down
  float u = -1, v = -1;        // atlas texel coordinates; u < 0: solid colour
  std::uint8_t rgba[4] = {0, 0, 0, 0};
};

struct Mesh {
  std::vector<Vertex> vertices;  // triangles: 3 vertices each
  std::size_t triangles() const { return vertices.size() / 3; }
};

/// Number of segments of a circle of radius r_px (max. deviation 0.1 px; 8 ... 512).
int circle_segments(double r_px);

/// Tessellates `list` into `out` (cleared first). `font` may be null: text is then skipped.
void tessellate(const DrawList& list, Font* font, Mesh& out);

}  // namespace stringnet::render
