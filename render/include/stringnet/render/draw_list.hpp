#pragma once
// The draw list: what a frame shows, as plain primitives (discs, circles, segments, convex
// polygons, text) with colours and a z-order. Geometry is in world coordinates [m] (y up) or in
// pixel coordinates (origin at the top-left corner, y down); line widths and dash lengths are
// always in pixels, so strokes look the same at every zoom. Built by build_draw_list (scene.hpp)
// without OpenGL; tessellated by mesh.hpp and drawn by the Rasterizer.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "stringnet/model/vec2.hpp"
#include "stringnet/render/color.hpp"

namespace stringnet::render {

/// Which coordinates a primitive's geometry is in.
enum class Space { world, pixel };

/// A dash pattern along a stroke, in pixels; on_px = 0 means a solid stroke.
struct Dash {
  double on_px = 0.0;
  double off_px = 0.0;
  bool dashed() const { return on_px > 0.0 && off_px > 0.0; }
};

/// A filled disc with an optional outline. Its radius never drops below min_radius_px on screen,
/// so that agents stay visible at any zoom.
struct Disc {
  Vec2 center;
  double radius = 0.0;  // [m] in world space, [px] in pixel space
  Space space = Space::world;
  double min_radius_px = 0.0;
  Rgba fill;
  Rgba outline;
  double outline_px = 0.0;  // 0: no outline
};

/// A circle outline (solid or dashed), e.g. an identified swarm's connectivity region.
struct Circle {
  Vec2 center;
  double radius = 0.0;  // [m] or [px]
  Space space = Space::world;
  Rgba color;
  double width_px = 1.0;
  Dash dash;
};

/// A straight stroke (solid or dashed) from a to b.
struct Segment {
  Vec2 a, b;
  Space space = Space::world;
  Rgba color;
  double width_px = 1.0;
  Dash dash;
};

/// A filled convex polygon (points in order, either winding) with an optional outline.
struct Polygon {
  std::vector<Vec2> points;
  Space space = Space::pixel;
  Rgba fill;
  Rgba outline;
  double outline_px = 0.0;
};

enum class HAlign { left, center, right };
enum class VAlign { baseline, middle, top, bottom };

/// A line of UTF-8 text anchored at `pos` (alignment relative to the anchor).
struct Text {
  Vec2 pos;
  Space space = Space::pixel;
  std::string text;
  double size_px = 13.0;  // em size
  Rgba color;
  HAlign halign = HAlign::left;
  VAlign valign = VAlign::baseline;
};

using Shape = std::variant<Disc, Circle, Segment, Polygon, Text>;

/// One primitive and its z-order: higher z is drawn later (on top); equal z keep insertion order.
/// `inset` k puts it in DrawList::insets[k]: world geometry is mapped by that view and the
/// triangles are clipped to its rectangle; none is the frame's own view, unclipped.
struct Primitive {
  int z = 0;
  Shape shape;
  std::optional<int> inset = std::nullopt;
};

/// The mapping from world coordinates to a rectangle of the image: `width_m` metres across
/// `width_px` pixels, centred on `center`, square pixels. The rectangle's top-left corner is
/// image pixel `origin` ({0, 0} for a whole frame, elsewhere for an inset).
struct View {
  Vec2 center;           // [m]
  double width_m = 1.0;  // [m] across the rectangle
  int width_px = 1;
  int height_px = 1;
  Vec2 origin;  // [px]

  double meters_per_pixel() const { return width_m / width_px; }
  double height_m() const { return meters_per_pixel() * height_px; }
  /// World point [m] -> image pixel coordinates (x right, y down, pixel (i, j) spans [i, i+1)).
  Vec2 to_pixel(Vec2 w) const {
    const double s = 1.0 / meters_per_pixel();
    return {(w.x - center.x) * s + 0.5 * width_px + origin.x,
            0.5 * height_px - (w.y - center.y) * s + origin.y};
  }
  /// Image pixel coordinates -> world point [m].
  Vec2 to_world(Vec2 p) const {
    const double s = meters_per_pixel();
    return {(p.x - origin.x - 0.5 * width_px) * s + center.x,
            (0.5 * height_px - (p.y - origin.y)) * s + center.y};
  }
};

/// Z-orders of the paper scene, bottom to top.
namespace layer {
inline constexpr int areas = 0;
inline constexpr int area_labels = 10;
inline constexpr int trails = 20;
inline constexpr int swarms = 30;
inline constexpr int strings = 40;
inline constexpr int string_dashes = 41;
inline constexpr int agents = 50;
inline constexpr int group_labels = 60;    // "D1", "D2", ... by each net
inline constexpr int inset_panel = 100;    // an inset's background and frame
inline constexpr int inset_scene = 110;    // + the layer above: an inset's zoomed scene
inline constexpr int inset_title = 170;    // its label
inline constexpr int overlay = 200;        // legend box, HUD background
inline constexpr int overlay_items = 201;  // legend symbols, scale bar
inline constexpr int overlay_text = 202;
}  // namespace layer

struct DrawList {
  View view;
  std::vector<View> insets;  // the zoomed views of the insets (Primitive::inset)
  Rgba background{255, 255, 255, 255};
  std::vector<Primitive> items;

  void add(int z, Shape s, std::optional<int> inset = std::nullopt) {
    items.push_back({z, std::move(s), inset});
  }

  /// The primitives of type T, in insertion order (for tests and tools).
  template <class T>
  std::vector<const T*> all() const {
    std::vector<const T*> out;
    for (const Primitive& p : items)
      if (const T* t = std::get_if<T>(&p.shape)) out.push_back(t);
    return out;
  }
};

/// Pixel position of a point given in `space`.
inline Vec2 to_pixel(const View& v, Vec2 p, Space space) {
  return space == Space::world ? v.to_pixel(p) : p;
}
/// Pixel length of a length given in `space`.
inline double to_pixels(const View& v, double len, Space space) {
  return space == Space::world ? len / v.meters_per_pixel() : len;
}

}  // namespace stringnet::render
