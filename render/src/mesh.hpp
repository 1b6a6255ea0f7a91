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
  float x = 0, y = 0;    // [px], origin top-left, y down
  float u = -1, v = -1;  // atlas texel coordinates; u < 0: solid colour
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

/// A rectangle of pixels [x0, x1) × [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  long area() const { return static_cast<long>(x1 - x0) * (y1 - y0); }
};

/// The pixels a mesh can touch, as few rectangles of whole `tile`-pixel tiles (each triangle's
/// bounding box grown by 1 px, clipped to width × height; tiles merged into row spans, equal spans
/// of consecutive rows into one rectangle). Everything outside them keeps the background, so the
/// rasteriser clears and resolves its multisample buffer only there. When that would take more
/// than `max_rects` rectangles, one rectangle per tile row from its first to its last touched tile
/// is used; and when even that is too many, the whole frame.
std::vector<PixelRect> touched_rects(const Mesh& mesh, int width, int height, int tile = 32,
                                     std::size_t max_rects = 24);

}  // namespace stringnet::render
