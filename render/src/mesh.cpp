// Tessellation of a draw list into triangles (mesh.hpp).
#include "mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace stringnet::render {

int circle_segments(double r_px) {
  // Largest deviation of an n-gon from its circle: r (1 − cos(π/n)) ≤ 0.1 px.
  if (r_px <= 0.2) return 8;
  const double n = std::ceil(std::numbers::pi / std::acos(1.0 - 0.1 / r_px));
  int k = static_cast<int>(std::clamp(n, 8.0, 512.0));
  return (k + 3) / 4 * 4;  // a multiple of 4: symmetric about both axes
}

namespace {

constexpr double kTau = 2.0 * std::numbers::pi;

struct Emitter {
  std::vector<Vertex>& v;

  void vertex(Vec2 p, Rgba c, float u = -1.0f, float t = -1.0f) {
    Vertex x;
    x.x = static_cast<float>(p.x);
    x.y = static_cast<float>(p.y);
    x.u = u;
    x.v = t;
    x.rgba[0] = c.r;
    x.rgba[1] = c.g;
    x.rgba[2] = c.b;
    x.rgba[3] = c.a;
    v.push_back(x);
  }
  void tri(Vec2 a, Vec2 b, Vec2 c, Rgba col) {
    vertex(a, col);
    vertex(b, col);
    vertex(c, col);
  }
  void quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgba col) {  // a b c d in order around
    tri(a, b, c, col);
    tri(a, c, d, col);
  }

  /// Filled disc as a fan of n triangles.
  void disc(Vec2 c, double r, Rgba col) {
    const int n = circle_segments(r);
    Vec2 prev = c + Vec2{r, 0.0};
    for (int i = 1; i <= n; ++i) {
      const Vec2 p = c + heading(kTau * i / n) * r;
      tri(c, prev, p, col);
      prev = p;
    }
  }

  /// The ring r0 ≤ ρ ≤ r1 between angles a0 and a1 (k steps).
  void ring(Vec2 c, double r0, double r1, double a0, double a1, int k, Rgba col) {
    Vec2 h0 = heading(a0);
    for (int i = 1; i <= k; ++i) {
      const Vec2 h1 = heading(a0 + (a1 - a0) * i / k);
      quad(c + h0 * r0, c + h0 * r1, c + h1 * r1, c + h1 * r0, col);
      h0 = h1;
    }
  }

  /// A stroke of width w from a to b with butt ends.
  void stroke(Vec2 a, Vec2 b, double w, Rgba col) {
    const Vec2 d = unit(b - a);
    if (d == Vec2{}) return;
    const Vec2 n = perp(d) * (0.5 * w);
    quad(a + n, b + n, b - n, a - n, col);
  }
};

/// Strokes thinner than a pixel become one pixel wide with proportionally less alpha (a
/// sub-pixel polygon would flicker between sample positions).
void thin_stroke(double& w, Rgba& c) {
  if (w < 1.0) {
    c = faded(c, w);
    w = 1.0;
  }
}

void emit_disc(Emitter& e, const View& view, const Disc& d) {
  const Vec2 c = to_pixel(view, d.center, d.space);
  const double r = std::max(to_pixels(view, d.radius, d.space), d.min_radius_px);
  if (r <= 0.0) return;
  e.disc(c, r, d.fill);
  if (d.outline_px > 0.0 && d.outline.a > 0) {
    double w = d.outline_px;
    Rgba col = d.outline;
    thin_stroke(w, col);
    const double r0 = std::max(0.0, r - 0.5 * w);
    e.ring(c, r0, r + 0.5 * w, 0.0, kTau, circle_segments(r + 0.5 * w), col);
  }
}

void emit_circle(Emitter& e, const View& view, const Circle& ci) {
  const Vec2 c = to_pixel(view, ci.center, ci.space);
  const double r = to_pixels(view, ci.radius, ci.space);
  if (r <= 0.0) return;
  double w = ci.width_px;
  Rgba col = ci.color;
  thin_stroke(w, col);
  const double r0 = std::max(0.0, r - 0.5 * w), r1 = r + 0.5 * w;
  const int n = circle_segments(r1);
  if (!ci.dash.dashed()) {
    e.ring(c, r0, r1, 0.0, kTau, n, col);
    return;
  }
  // A whole number of dash periods around the circumference, so the pattern closes seamlessly.
  const double period = ci.dash.on_px + ci.dash.off_px;
  const int k = std::max(1, static_cast<int>(std::lround(kTau * r / period)));
  const double step = kTau / k;
  const double on = step * ci.dash.on_px / period;
  const int sub =
      std::max(2, static_cast<int>(std::ceil(static_cast<double>(n) / k * ci.dash.on_px / period)));
  for (int i = 0; i < k; ++i) {
    const double a0 = std::numbers::pi / 2 + i * step - 0.5 * on;  // first dash centred on top
    e.ring(c, r0, r1, a0, a0 + on, sub, col);
  }
}

void emit_segment(Emitter& e, const View& view, const Segment& s) {
  const Vec2 a = to_pixel(view, s.a, s.space), b = to_pixel(view, s.b, s.space);
  double w = s.width_px;
  Rgba col = s.color;
  thin_stroke(w, col);
  const double len = norm(b - a);
  if (len <= 0.0) return;
  if (!s.dash.dashed()) {
    e.stroke(a, b, w, col);
    return;
  }
  // The dashes are centred on the segment (same gap at both ends).
  const Vec2 d = (b - a) / len;
  const double on = s.dash.on_px, off = s.dash.off_px;
  const int k = static_cast<int>(std::floor((len + off) / (on + off)));
  if (k < 1) {
    const double l = 0.5 * len;  // shorter than one dash: one dash of half the length
    e.stroke(a + d * (0.25 * len), a + d * (0.25 * len + l), w, col);
    return;
  }
  const double used = k * on + (k - 1) * off;
  double x = 0.5 * (len - used);
  for (int i = 0; i < k; ++i, x += on + off) e.stroke(a + d * x, a + d * (x + on), w, col);
}

void emit_polygon(Emitter& e, const View& view, const Polygon& p) {
  if (p.points.size() < 3) return;
  std::vector<Vec2> q;
  q.reserve(p.points.size());
  for (Vec2 pt : p.points) q.push_back(to_pixel(view, pt, p.space));
  if (p.fill.a > 0)
    for (std::size_t i = 1; i + 1 < q.size(); ++i) e.tri(q[0], q[i], q[i + 1], p.fill);
  if (p.outline_px > 0.0 && p.outline.a > 0) {
    double w = p.outline_px;
    Rgba col = p.outline;
    thin_stroke(w, col);
    // Edges extended by half the width at both ends, so corners are closed (square joins).
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Vec2 a = q[i], b = q[(i + 1) % q.size()];
      const Vec2 d = unit(b - a) * (0.5 * w);
      e.stroke(a - d, b + d, w, col);
    }
  }
}

void emit_text(Emitter& e, const View& view, const Text& t, Font& font) {
  if (t.text.empty() || t.color.a == 0) return;
  const TextLayout lay = font.layout(t.text, t.size_px);
  const Vec2 p = to_pixel(view, t.pos, t.space);
  double x = p.x, y = p.y;
  if (t.halign == HAlign::center) x -= 0.5 * lay.advance;
  if (t.halign == HAlign::right) x -= lay.advance;
  switch (t.valign) {
    case VAlign::baseline: break;
    case VAlign::middle: y += 0.5 * (lay.ascent - lay.descent); break;
    case VAlign::top: y += lay.ascent; break;
    case VAlign::bottom: y -= lay.descent; break;
  }
  // Whole pixels: glyph texels land exactly on pixels (crisp hinted text).
  const double ox = std::round(x), oy = std::round(y);
  for (const PlacedGlyph& g : lay.glyphs) {
    if (g.w <= 0 || g.h <= 0) continue;
    const double x0 = ox + g.x, y0 = oy + g.y, x1 = x0 + g.w, y1 = y0 + g.h;
    const auto u0 = static_cast<float>(g.atlas_x), v0 = static_cast<float>(g.atlas_y);
    const auto u1 = static_cast<float>(g.atlas_x + g.w), v1 = static_cast<float>(g.atlas_y + g.h);
    e.vertex({x0, y0}, t.color, u0, v0);
    e.vertex({x1, y0}, t.color, u1, v0);
    e.vertex({x1, y1}, t.color, u1, v1);
    e.vertex({x0, y0}, t.color, u0, v0);
    e.vertex({x1, y1}, t.color, u1, v1);
    e.vertex({x0, y1}, t.color, u0, v1);
  }
}

/// The part of polygon `in` on the inner side of the line x_axis = bound (Sutherland–Hodgman
/// step); colour and atlas coordinates are interpolated with the position.
void clip_edge(const std::vector<Vertex>& in, std::vector<Vertex>& out, bool x_axis, float bound,
               bool keep_below) {
  out.clear();
  auto value = [&](const Vertex& v) { return x_axis ? v.x : v.y; };
  auto inside = [&](const Vertex& v) { return keep_below ? value(v) <= bound : value(v) >= bound; };
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vertex& a = in[i];
    const Vertex& b = in[(i + 1) % in.size()];
    if (inside(a)) out.push_back(a);
    if (inside(a) != inside(b)) {
      const float t = (bound - value(a)) / (value(b) - value(a));
      Vertex m = a;
      m.x = a.x + (b.x - a.x) * t;
      m.y = a.y + (b.y - a.y) * t;
      if (a.u >= 0.0f) {
        m.u = a.u + (b.u - a.u) * t;
        m.v = a.v + (b.v - a.v) * t;
      }
      out.push_back(m);
    }
  }
}

/// Clips the triangles from vertex `first` on to the rectangle [lo, hi] (an inset): triangles
/// inside stay as they are, those outside go, the others become fans of their clipped polygon.
void clip_to_rect(std::vector<Vertex>& v, std::size_t first, Vec2 lo, Vec2 hi) {
  const auto x0 = static_cast<float>(lo.x), y0 = static_cast<float>(lo.y);
  const auto x1 = static_cast<float>(hi.x), y1 = static_cast<float>(hi.y);
  std::vector<Vertex> kept, poly, tmp;
  for (std::size_t i = first; i + 2 < v.size(); i += 3) {
    const Vertex* t = &v[i];
    const float ax = std::min({t[0].x, t[1].x, t[2].x}), bx = std::max({t[0].x, t[1].x, t[2].x});
    const float ay = std::min({t[0].y, t[1].y, t[2].y}), by = std::max({t[0].y, t[1].y, t[2].y});
    if (bx <= x0 || ax >= x1 || by <= y0 || ay >= y1) continue;
    if (ax >= x0 && bx <= x1 && ay >= y0 && by <= y1) {
      kept.insert(kept.end(), t, t + 3);
      continue;
    }
    poly.assign(t, t + 3);
    clip_edge(poly, tmp, true, x0, false);
    clip_edge(tmp, poly, true, x1, true);
    clip_edge(poly, tmp, false, y0, false);
    clip_edge(tmp, poly, false, y1, true);
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      kept.insert(kept.end(), {poly[0], poly[k], poly[k + 1]});
  }
  v.resize(first);
  v.insert(v.end(), kept.begin(), kept.end());
}

}  // namespace

void tessellate(const DrawList& list, Font* font, Mesh& out) {
  out.vertices.clear();
  std::vector<std::size_t> order(list.items.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return list.items[a].z < list.items[b].z; });
  Emitter e{out.vertices};
  for (std::size_t i : order) {
    const Primitive& item = list.items[i];
    const bool inset = item.inset.has_value();
    const View& view = inset ? list.insets.at(static_cast<std::size_t>(*item.inset)) : list.view;
    const std::size_t first = out.vertices.size();
    const Shape& s = item.shape;
    if (const auto* d = std::get_if<Disc>(&s))
      emit_disc(e, view, *d);
    else if (const auto* c = std::get_if<Circle>(&s))
      emit_circle(e, view, *c);
    else if (const auto* g = std::get_if<Segment>(&s))
      emit_segment(e, view, *g);
    else if (const auto* p = std::get_if<Polygon>(&s))
      emit_polygon(e, view, *p);
    else if (const auto* t = std::get_if<Text>(&s); t && font)
      emit_text(e, view, *t, *font);
    if (inset)
      clip_to_rect(out.vertices, first, view.origin,
                   view.origin + Vec2{static_cast<double>(view.width_px),
                                      static_cast<double>(view.height_px)});
  }
}

namespace {

/// Row spans of marked tiles -> rectangles (equal spans of consecutive rows merged).
std::vector<PixelRect> merge_rows(const std::vector<std::vector<std::pair<int, int>>>& spans,
                                  int tile, int width, int height) {
  std::vector<PixelRect> done, open;  // open: rectangles that reach the previous row
  const int rows = static_cast<int>(spans.size());
  for (int r = 0; r <= rows; ++r) {
    std::vector<PixelRect> next;
    if (r < rows)
      for (const auto& [a, b] : spans[static_cast<std::size_t>(r)]) {
        const int x0 = a * tile, x1 = std::min(width, b * tile);
        auto it = std::find_if(open.begin(), open.end(),
                               [&](const PixelRect& o) { return o.x0 == x0 && o.x1 == x1; });
        if (it != open.end()) {
          PixelRect g = *it;
          g.y1 = std::min(height, (r + 1) * tile);
          open.erase(it);
          next.push_back(g);
        } else {
          next.push_back({x0, r * tile, x1, std::min(height, (r + 1) * tile)});
        }
      }
    done.insert(done.end(), open.begin(), open.end());
    open = std::move(next);
  }
  return done;
}

}  // namespace

std::vector<PixelRect> touched_rects(const Mesh& mesh, int width, int height, int tile,
                                     std::size_t max_rects) {
  const int tx = (width + tile - 1) / tile, ty = (height + tile - 1) / tile;
  std::vector<std::uint8_t> mark(static_cast<std::size_t>(tx) * static_cast<std::size_t>(ty), 0);
  const auto& v = mesh.vertices;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    const float x0 = std::min({v[i].x, v[i + 1].x, v[i + 2].x}) - 1.0f;
    const float x1 = std::max({v[i].x, v[i + 1].x, v[i + 2].x}) + 1.0f;
    const float y0 = std::min({v[i].y, v[i + 1].y, v[i + 2].y}) - 1.0f;
    const float y1 = std::max({v[i].y, v[i + 1].y, v[i + 2].y}) + 1.0f;
    if (x1 < 0.0f || y1 < 0.0f || x0 >= static_cast<float>(width) ||
        y0 >= static_cast<float>(height))
      continue;
    const int a = std::max(0, static_cast<int>(x0) / tile),
              b = std::min(tx - 1, static_cast<int>(x1) / tile);
    const int c = std::max(0, static_cast<int>(y0) / tile),
              d = std::min(ty - 1, static_cast<int>(y1) / tile);
    for (int y = c; y <= d; ++y)
      std::fill_n(mark.begin() + static_cast<std::ptrdiff_t>(y) * tx + a, b - a + 1,
                  std::uint8_t{1});
  }
  std::vector<std::vector<std::pair<int, int>>> spans(static_cast<std::size_t>(ty)),
      hulls(static_cast<std::size_t>(ty));
  for (int y = 0; y < ty; ++y) {
    const std::uint8_t* row = mark.data() + static_cast<std::ptrdiff_t>(y) * tx;
    for (int x = 0; x < tx;) {
      if (!row[x]) {
        ++x;
        continue;
      }
      int e = x;
      while (e < tx && row[e]) ++e;
      spans[static_cast<std::size_t>(y)].push_back({x, e});
      x = e;
    }
    if (!spans[static_cast<std::size_t>(y)].empty())
      hulls[static_cast<std::size_t>(y)].push_back(
          {spans[static_cast<std::size_t>(y)].front().first,
           spans[static_cast<std::size_t>(y)].back().second});
  }
  std::vector<PixelRect> rects = merge_rows(spans, tile, width, height);
  if (rects.size() > max_rects) rects = merge_rows(hulls, tile, width, height);
  if (rects.size() > max_rects) rects = {{0, 0, width, height}};
  return rects;
}

}  // namespace stringnet::render
